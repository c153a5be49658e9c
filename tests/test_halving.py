"""Halving studies (runin.halving, `--config halving=true`): the variants a model declares,
the refusals, and a real run's table."""
import subprocess
import sys

import pandas as pd
import pytest
import yaml
from conftest import ROOT, WORKFLOW_CORES

from runin import halving
from runin import scenario as scn
from runin.resolve import resolve


def shipped(name: str) -> dict:
    return yaml.safe_load((ROOT / "config" / "scenarios" / f"{name}.yaml").read_text())


def test_a_plastic_static_scenario_halves_its_element_size_and_its_load_steps():
    raw = shipped("ch3_repeated_static")
    case, _ = resolve("ch3_repeated_static", raw, "full")
    found = halving.variants("ch3_repeated_static", raw, case)
    assert set(found) == {"ch3_repeated_static__halved_mesh", "ch3_repeated_static__halved_step"}
    mesh, _ = resolve("m", found["ch3_repeated_static__halved_mesh"], "full")
    step, _ = resolve("s", found["ch3_repeated_static__halved_step"], "full")
    assert mesh["mesh"]["contact_size"] == pytest.approx(case["mesh"]["contact_size"] / 2)
    assert step["solver"]["load_steps"] == 2 * case["solver"]["load_steps"]
    assert step["mesh"] == case["mesh"] and mesh["solver"] == case["solver"]


def test_a_quick_override_of_a_halved_key_does_not_undo_the_halving():
    """ch3_rolling_smooth's quick profile sets mesh.elements_per_contact (6 against 4): its
    variant at the quick profile has twice the quick value, and half the rolling step."""
    raw = shipped("ch3_rolling_smooth")
    raw.pop("sweep")
    raw["load"]["interference_ratio"] = 9
    case, _ = resolve("ch3_rolling_smooth", raw, "quick")
    found = halving.variants("ch3_rolling_smooth", raw, case)
    mesh, _ = resolve("m", found["ch3_rolling_smooth__halved_mesh"], "quick")
    step, _ = resolve("s", found["ch3_rolling_smooth__halved_step"], "quick")
    assert case["mesh"]["elements_per_contact"] == 6 and mesh["mesh"]["elements_per_contact"] == 12
    assert step["solver"]["rolling_step_fraction"] == case["solver"]["rolling_step_fraction"] / 2


def test_an_elastic_static_scenario_has_no_step_to_halve():
    raw = shipped("ch3_hertz_line")
    case, _ = resolve("ch3_hertz_line", raw, "full")
    assert list(halving.variants("ch3_hertz_line", raw, case)) == ["ch3_hertz_line__halved_mesh"]


def test_a_model_without_a_halving_study_is_refused_naming_the_scenario():
    raw = shipped("ch4_rough_pin_artificial")
    case, _ = resolve("ch4_rough_pin_artificial", raw, "full")
    with pytest.raises(scn.ScenarioError, match="ch4_rough_pin_artificial.*no halving study"):
        halving.variants("ch4_rough_pin_artificial", raw, case)


def test_every_headline_metric_names_a_shipped_scenario_with_a_halving_study():
    """A sweep's entry: each of its members has the study."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    for name in config["headline"]:
        expanded = scn.expand_sweeps({name: shipped(name)})
        for member in scn.sweep_members(expanded, name) or [name]:
            case, _ = resolve(member, expanded[member], "quick")
            assert halving.variants(member, expanded[member], case), member


@pytest.mark.slow
def test_a_halving_run_tabulates_the_headline_of_each_scenario_and_its_variants(tmp_path):
    """ch3_critical_line (plastic: mesh and load steps) and the GIWM pin (step only) at the
    quick profile, through the workflow: the table's values are those of the runs'
    summaries, the halved mesh has more DOFs, and both headlines move by under 3 %."""
    command = [sys.executable, "-m", "snakemake", "--cores", WORKFLOW_CORES, f"{tmp_path}/halving.csv", "--nolock",
               "--config", "profile=quick", f"results={tmp_path}", "halving=true",
               "run=[ch3_critical_line,ch4_giwm_hegadekatte]"]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr
    table = pd.read_csv(tmp_path / "halving.csv").set_index("scenario")
    critical = table.loc["ch3_critical_line"]
    summary = yaml.safe_load((tmp_path / "ch3_critical_line__halved_mesh" / "summary.json").read_text())
    assert critical["mesh_halved"] == summary["metrics"]["contact_half_width_mm"]
    assert critical["mesh_dofs"] > critical["dofs"] and critical["step_dofs"] == critical["dofs"]
    assert pd.isna(table.loc["ch4_giwm_hegadekatte", "mesh_change"])
    assert table["converged"].all() and (table[["mesh_change", "step_change"]].abs().max(axis=1) < 0.03).all()


def test_an_unknown_headline_scenario_stops_before_any_job(tmp_path):
    command = [sys.executable, "-m", "snakemake", "--cores", "1", "--nolock", "-n", "--config", "halving=true",
               "headline={ch9_nothing: wear_depth_um}", f"results={tmp_path}", "run=[ch4_giwm_hegadekatte]"]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert done.returncode != 0 and "ch9_nothing" in done.stderr and "no such scenario" in done.stderr


def test_publishing_a_run_replaces_its_scenarios_rows_and_keeps_the_others_with_their_commit():
    """runin.halving.merge: a run of two scenarios, one already published; rows published before
    the commit column take the file's stamp."""
    published = pd.DataFrame({"scenario": ["a", "b"], "metric": ["m", "m"], "value": [1.0, 2.0]})
    new = pd.DataFrame({"scenario": ["b", "c"], "metric": ["m", "m"], "value": [2.5, 3.0],
                        "commit": ["new", "new"], "date": ["2026-12-21", "2026-12-21"]})
    merged = halving.merge(published, new, {"commit": "old", "date": "2026-12-20"})
    assert list(merged["scenario"]) == ["a", "b", "c"] and list(merged["value"]) == [1.0, 2.5, 3.0]
    assert list(merged["commit"]) == ["old", "new", "new"] and list(merged.columns) == list(new.columns)
    assert halving.merge(None, new, None) is new
