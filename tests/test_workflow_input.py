"""Bad input stops the workflow before any job runs, naming scenario and key."""
import yaml
from conftest import MINIMAL_SCENARIO, run_workflow


def test_invalid_scenario_stops_before_any_job(tmp_path):
    bad = dict(MINIMAL_SCENARIO, material={"E": "210 mm", "nu": 0.3})
    extra = tmp_path / "extra.yaml"
    extra.write_text(yaml.safe_dump({"scenarios": {"bad_case": bad}}))
    results = tmp_path / "results"
    done = run_workflow(results, ["bad_case"], configfile=extra)
    assert done.returncode != 0
    assert "bad_case" in done.stderr and "material.E" in done.stderr and "MPa" in done.stderr
    assert not (results / "bad_case" / "summary.json").exists()
    assert not results.exists()  # nothing ran


def test_unknown_scenario_name_is_reported(tmp_path):
    done = run_workflow(tmp_path / "results", ["no_such_case"])
    assert done.returncode != 0 and "no_such_case" in done.stderr


def test_a_solve_that_does_not_converge_fails_its_job_naming_the_log(tmp_path):
    hard = dict(MINIMAL_SCENARIO, material={"E": "210 GPa", "nu": 0.3, "yield_stress": "1 GPa"},
                load={"interference_ratio": 50}, solver={"max_iterations": 2})
    extra = tmp_path / "extra.yaml"
    extra.write_text(yaml.safe_dump({"scenarios": {"hard_case": hard}}))
    results = tmp_path / "results"
    done = run_workflow(results, ["hard_case"], configfile=extra)
    assert done.returncode != 0
    log = results / "hard_case" / "logs" / "primary.freefem.log"
    assert str(log) in done.stderr + done.stdout
    assert "NOT CONVERGED" in log.read_text()
    assert not (results / "hard_case" / "summary.json").exists()
    assert not (results / "hard_case" / "work" / "primary").exists()  # no partial result kept
