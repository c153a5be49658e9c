"""The studies are workflow targets (rules/studies.smk, config/studies.yaml, scripts/studies/):
`studies` and `studies_quick` plan every study rule, `publish_studies` copies only the cited
tables, and the quick set's solve scaling runs for real."""
import json
import re
import subprocess
import sys

import pandas as pd
import pytest
import yaml

from conftest import ROOT, WORKFLOW_CORES

STUDY_RULES = {"solve_scaling", "rolling_steps", "rolling_step_row", "rolling_step_study", "rolling_track_row",
               "rolling_track_study", "rough_grid_study", "rolling_3d_steps", "ehl_check",
               "lubrication_sensitivity", "rolling_steadiness_row", "rolling_steadiness", "rolling_shakedown_row",
               "rolling_shakedown_traction_row", "rolling_shakedown", "friction_steps"}
#: The files of benchmarks/ that the studies produce (the others: whole-run timings).
PUBLISHED = {"solve_scaling.csv", "solve_scaling.png", "rolling_steps.csv", "rolling_step_study.csv",
             "rolling_step_study_rough2d.csv", "rolling_step_study_rough3d.csv", "rolling_step_study_jamari.csv",
             "rolling_track_study.csv", "rolling_track_profiles.csv", "rough_grid_study.csv", "ehl_check.csv",
             "lubrication_sensitivity.csv", "lubrication_sensitivity.png", "rolling_steadiness.csv",
             "rolling_steadiness_profiles.csv", "rolling_steadiness.png", "rolling_shakedown.csv",
             "rolling_shakedown_profiles.csv", "rolling_shakedown.png", "friction_steps.csv"}


def snakemake(results, *args):
    """Snakemake on `args` with a small run list (the studies do not depend on it)."""
    command = [sys.executable, "-m", "snakemake", "--cores", WORKFLOW_CORES, "--nolock", *args, "--config", "profile=quick",
               f"results={results}", "run=[ch3_hertz_line]"]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done.stdout + done.stderr


def planned(text):
    """Rule -> job count of a dry run's job stats."""
    stats = text[text.index("Job stats:"):]
    return {rule: int(count) for rule, count in re.findall(r"^(\w+)\s+(\d+)$", stats, re.M) if rule != "total"}


@pytest.fixture(scope="module")
def dry_run(tmp_path_factory):
    """One dry run of the three targets (one parse of the workflow): its text and results folder."""
    results = tmp_path_factory.mktemp("studies")
    return snakemake(results, "-n", "studies", "studies_quick", "publish_studies"), results


def test_studies_targets_plan_every_study(dry_run):
    jobs = planned(dry_run[0])
    assert set(jobs) == STUDY_RULES | {"studies", "studies_quick", "publish_studies"}
    sets = yaml.safe_load((ROOT / "config" / "studies.yaml").read_text())
    assert set(sets["studies"]) == set(sets["studies_quick"])  # the quick set has every study
    tables = [t for studies in sets.values() for t in studies["rolling_step_study"].values()]
    assert jobs["rolling_step_row"] == sum(len(run["fractions"]) for t in tables for run in t["runs"])
    assert jobs["rolling_step_study"] == len(tables)
    assert jobs["rolling_track_row"] == sum(2 * len(studies["rolling_track_study"]["ratios"])
                                            for studies in sets.values())
    assert jobs["solve_scaling"] == jobs["rough_grid_study"] == jobs["rolling_3d_steps"] == jobs["ehl_check"] == 2
    assert jobs["rolling_steadiness_row"] == sum(len(studies["rolling_steadiness"]["runs"]) for studies in sets.values())
    assert jobs["rolling_shakedown_row"] == sum(len(studies["rolling_shakedown"]["load_ratios"])
                                                for studies in sets.values())
    assert jobs["rolling_shakedown_traction_row"] == sum(len(studies["rolling_shakedown"]["traction"]["load_ratios"])
                                                         for studies in sets.values())


def test_publish_copies_the_cited_tables_only(dry_run):
    text, results = dry_run
    inputs = re.search(r"rule publish_studies:\n\s+input: (.*)", text).group(1).split(", ")
    assert {name.rsplit("/", 1)[-1] for name in inputs} == PUBLISHED
    assert all(name.startswith(f"{results}/studies/") for name in inputs)
    assert PUBLISHED <= {path.name for path in (ROOT / "benchmarks").iterdir()}


def test_no_script_tweaks_the_import_path():
    for path in [*(ROOT / "benchmarks").glob("*.py"), *(ROOT / "scripts" / "studies").glob("*.py")]:
        assert "sys.path" not in path.read_text(), path.name


@pytest.mark.slow
def test_quick_solve_scaling_runs(tmp_path):
    """Two small solves of ch3_hertz_line: the table of benchmarks/solve_scaling.csv and its figure."""
    table = tmp_path / "studies_quick" / "solve_scaling.csv"
    snakemake(tmp_path, str(table))
    found = pd.read_csv(table)
    assert list(found.columns) == list(pd.read_csv(ROOT / "benchmarks" / "solve_scaling.csv").columns)
    assert list(found["elements_per_contact"]) == [4, 8]
    assert found["dofs"].is_monotonic_increasing and (found["freefem_s"] > 0).all()
    assert (found["load_steps"] == 2).all()
    assert (tmp_path / "studies_quick" / "solve_scaling.png").stat().st_size > 0


def test_quick_friction_steps_rolls_the_same_mesh_with_and_without_friction(tmp_path):
    """The friction step study's quick configuration (p0 = 1.5 k, one pass): the table of
    benchmarks/friction_steps.csv, a frictionless and a tractive run on the same mesh and track,
    both elastic, the tractive one holding its traction with the step time ratio reported."""
    table = tmp_path / "studies_quick" / "friction_steps.csv"
    snakemake(tmp_path, str(table))
    found = pd.read_csv(table)
    assert list(found.columns) == list(pd.read_csv(ROOT / "benchmarks" / "friction_steps.csv").columns)
    assert list(found["friction"]) == [0.0, 0.6] and list(found["traction_ratio"]) == [0.0, 0.3]
    assert found["dofs"].nunique() == 1 and found["rolling_steps"].nunique() == 1 and found["rolling_steps"].iloc[0] > 0
    assert (found["max_eq_plastic_strain"] == 0.0).all() and (found["newton_iterations_per_step"] == 1.0).all()
    ratio = found["seconds_per_step"].iloc[1] / found["seconds_per_step"].iloc[0]
    assert found["to_frictionless"].iloc[1] == pytest.approx(ratio, rel=1e-12) and pd.isna(found["to_frictionless"].iloc[0])


@pytest.mark.slow
def test_quick_steadiness_study_changes_one_thing_per_run(tmp_path):
    """The quick set's three runs: the force-controlled run rolls at the force the
    interference run carried at its track middle, the lead-in run starts before the track,
    and every run reports the plastic depth beside the sinking."""
    table = tmp_path / "studies_quick" / "rolling_steadiness.csv"
    snakemake(tmp_path, str(table))
    found = pd.read_csv(table).set_index("run")
    forced, plain = found.loc["long_block_force_control"], found.loc["long_block"]
    assert forced["control"] == "force" and plain["control"] == "interference"
    assert forced["force_at_track_start_N_per_mm"] == pytest.approx(plain["force_at_track_middle_N_per_mm"], rel=1e-6)
    assert plain["lead_in_mm"] == 0.0 and found.loc["long_block_lead_in", "lead_in_mm"] > 0.0
    assert (found["plastic_depth_um"] > 0).all() and (found["residual_depth_um"] > 0).all()
    profiles = pd.read_csv(tmp_path / "studies_quick" / "rolling_steadiness_profiles.csv")
    assert set(profiles["quantity"]) == {"residual_sinking_um", "plastic_depth_um", "force_N_per_mm"}
    assert (tmp_path / "studies_quick" / "rolling_steadiness.png").stat().st_size > 0


@pytest.mark.slow
def test_quick_shakedown_study_shakes_down_below_johnsons_limit_and_ratchets_above(tmp_path):
    """Validation on a coarse mesh (3 elements per a, steps of a/2, three passes): at
    p0 = 3.5 k the plastic shear profile stops changing (Bhargava, Hahn & Rubin 1985 saw
    shakedown there; Johnson's limit is 4 k); at 5.0 k every pass changes it (their steady
    ratchet), most around z = 0.5 a where Hertz' |tau_xz| peaks, and the surface moves
    against the load's travel over the body: forward flow in the sense of Merwin & Johnson.
    With the traction Q/P = 0.5 held (friction 0.6) p0 = 2.4 k lies above Johnson's surface
    limit k/mu = 2.0 k: the second pass changes the profile by over 30 % of the first, most
    at the surface (surface ratcheting)."""
    table = tmp_path / "studies_quick" / "rolling_shakedown.csv"
    snakemake(tmp_path, str(table))
    found = pd.read_csv(table)
    tractive = found[found["traction_coefficient"] > 0]
    assert list(tractive["expected"]) == list(tractive["found"]) == ["ratchet", "ratchet"]
    assert tractive["change_to_previous_pass"].iloc[-1] > 0.3
    found = found[found["traction_coefficient"] == 0]
    last = found[found["pass"] == 3].set_index("p0_to_k")
    assert list(last["expected"]) == list(last["found"]) == ["shakedown", "ratchet"]
    assert last.loc[3.5, "change_to_first_pass"] < 1e-3 and last.loc[5.0, "change_to_first_pass"] > 0.2
    assert last.loc[5.0, "surface_shift_um"] < -0.05 and abs(last.loc[3.5, "surface_shift_um"]) < 1e-3
    profiles = pd.read_csv(tmp_path / "studies_quick" / "rolling_shakedown_profiles.csv")
    shear = profiles[profiles["p0_to_k"] == 5.0].pivot(index="depth_to_a", columns="pass",
                                                        values="plastic_shear_strain")
    assert (shear[3] - shear[2]).abs().idxmax() == pytest.approx(0.5, abs=0.2)
    surface = profiles[profiles["traction_coefficient"] > 0].pivot(index="depth_to_a", columns="pass",
                                                                   values="plastic_shear_strain")
    assert (surface[2] - surface[1]).abs().idxmax() < 0.2
    assert (tmp_path / "studies_quick" / "rolling_shakedown.png").stat().st_size > 0


def test_rolling_passes_reads_each_pass_and_counts_an_elastic_pass_as_steady(tmp_path):
    """rolling_passes.csv's rows from a summary.json: the quarters' change, 0 for round-off
    depths of an elastic pass; a 3D scenario (no plastic depth) gives no rows."""
    from studies.rolling_passes import pass_rows
    record = {"pass": 1, "residual_depth_um": 2.0, "residual_depth_first_quarter_um": 2.0,
              "residual_depth_last_quarter_um": 1.9, "plastic_depth_um": 1.0, "plastic_depth_first_quarter_um": 1e-14,
              "plastic_depth_last_quarter_um": 3e-14, "plastic_strain_increment": 0.1}
    summary = {"scenario": "s", "metrics": {"passes": [record], "dofs": 10}, "reference": {"interference_ratio": 9.0}}
    (tmp_path / "summary.json").write_text(json.dumps(summary))
    row, = pass_rows(tmp_path / "summary.json")
    assert row["last_to_first_quarter_change"] == pytest.approx(-0.05)
    assert row["plastic_depth_last_to_first_quarter_change"] == 0.0 and row["interference_ratio"] == 9.0
    record.pop("plastic_depth_um")
    (tmp_path / "summary.json").write_text(json.dumps(summary))
    assert pass_rows(tmp_path / "summary.json") == []


def test_no_run_of_a_study_draws_a_figure():
    """A study with a job per run draws its figure in the job that gathers them: the code of
    each run's job (rule *_row) holds no plotting, so that a change to a figure redraws it and
    rolls no run again (runin.code_deps)."""
    from runin.code_deps import code_of
    rules = re.findall(r"^rule (\w+_row):\n(?:.*\n)*?    script:\n\s+\"\.\./(\S+)\"", (ROOT / "rules" / "studies.smk").read_text(), re.M)
    text = (ROOT / "rules" / "studies.smk").read_text()
    derived = set(re.findall(r"^use rule \w+_row as (\w+_row) with:", text, re.M))  # the script of the rule they use
    assert {rule for rule, _ in rules} == {rule for rule in STUDY_RULES if rule.endswith("_row")} - derived
    for rule, script in rules:
        assert not [path for path in code_of(script) if path.endswith("/runin/plotting.py")], rule
