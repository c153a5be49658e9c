"""Rolling contact through the workflow (user_rolling: runin.checks.johnson_case at
p0 = 3.6 k, between first yield and shakedown). Johnson's three regimes are model checks
(tests/test_model_checks.py)."""
import pandas as pd


def test_pipeline_writes_the_rolling_results(quick_results):
    metrics = quick_results.metrics("user_rolling")
    assert len(metrics["passes"]) == 3 and metrics["running_in_end"] == 2
    profiles = pd.read_csv(quick_results.path("user_rolling", "profiles.csv"))
    assert set(profiles["pass"]) == {1, 2, 3}
    assert quick_results.path("user_rolling", "rolling.png").exists()
