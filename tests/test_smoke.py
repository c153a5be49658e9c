"""Contract checks (not validation) on one small run of every model family: each scenario
gives the files, columns and plots CONTRACT.md fixes, with its run times, whichever chain of
rules its family takes. The fast subset's end-to-end run (pytest -m "not slow")."""
import pandas as pd
import pytest
import yaml
from conftest import SMOKE_CASES
from runin import models
from runin.resolve import load_resolved

NAMES = [*SMOKE_CASES, "smoke_rolling"]


def test_every_family_runs_once(smoke_results):
    families = {models.family(load_resolved(smoke_results.path(name, "resolved.yaml"))[1]) for name in NAMES}
    assert families == set(models.FAMILIES) - {"giwm_rolling_sliding"}


@pytest.mark.parametrize("name", NAMES)
def test_summary_history_and_plots_follow_the_contract(smoke_results, name):
    summary = smoke_results.summary(name)
    assert summary["scenario"] == name and summary["metrics"]
    assert {"total", "freefem", "meshing", "solves"} <= set(summary["runtime_s"])
    history = pd.read_csv(smoke_results.path(name, "history.csv"))
    assert len(history) >= 2 and history["step"].iloc[0] == 0
    assert all(not column.endswith("_mm_mm") for column in history.columns)
    case = load_resolved(smoke_results.path(name, "resolved.yaml"))[1]
    for plot in models.figures(case):
        assert smoke_results.path(name, f"{plot}.png").stat().st_size > 10_000, plot


@pytest.mark.parametrize("name", NAMES)
def test_resolved_yaml_is_a_scenario_and_its_solver_units(smoke_results, name):
    document = yaml.safe_load(smoke_results.path(name, "resolved.yaml").read_text())
    assert document["profile"] == "quick" and document["name"] == name
    assert document["scenario"]["model"] == document["solver_units"]["case"]["model"]
    assert document["solver_units"]["units"]["length"] == "mm"


def test_the_validation_table_has_every_scenario_row(smoke_results):
    table = pd.read_csv(smoke_results.folder / "validation.csv")
    assert {"scenario", "quantity", "pipeline", "reference", "error", "tolerance", "pass"} <= set(table.columns)
    assert "ch3_hertz_line" in set(table["scenario"])
