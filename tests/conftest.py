"""Shared fixtures: workflow runs into temporary results folders (quick profile unless a
test needs the default mesh), run once per session and read by many tests."""
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

# A user's case with only the CONTRACT keys it needs: every other setting is derived.
MINIMAL_SCENARIO = {
    "model": "static_contact", "dimension": "plane_strain",
    "geometry": {"kind": "cylinder_on_flat", "radius": "2 mm"},
    "material": {"E": "210 GPa", "nu": 0.3},
    "load": {"normal_force": "50 N/mm"},
}


#: Fixtures that run the workflow over many scenarios or at full resolution (minutes each):
#: every test that uses one is marked `slow` (pytest -m "not slow" leaves it out).
SLOW_FIXTURES = {"quick_results", "pin_results", "rolling_sliding_results", "rough_rolling_sliding_results",
                 "rough_pin_results", "rough_rolling2d_results", "ball_rough3d_results", "full_results",
                 "rough_indentation_results",
                 "finished_copy"}


#: Fixtures built once and read by many tests (the slow ones, the smoke run, and the module
#: fixtures of test_docs and test_studies): under pytest-xdist (pytest.ini: -n 2) the tests
#: that share one run in the same worker, so that no run is built twice.
SHARED_FIXTURES = SLOW_FIXTURES | {"smoke_results", "rendered", "dry_run"}


def fixture_groups(items) -> dict[str, str]:
    """Each shared fixture's group: the fixtures that one test uses together (as the halving
    test of the pin uses pin_results and quick_results) are one group, named after them."""
    parent = {name: name for name in SHARED_FIXTURES}

    def root(name):
        while parent[name] != name:
            name = parent[name]
        return name

    for item in items:
        used = sorted(SHARED_FIXTURES & set(getattr(item, "fixturenames", ())))
        for other in used[1:]:
            parent[root(other)] = root(used[0])
    members: dict[str, list[str]] = {}
    for name in sorted(SHARED_FIXTURES):
        members.setdefault(root(name), []).append(name)
    return {name: "+".join(members[root(name)]) for name in SHARED_FIXTURES}


@pytest.hookimpl(tryfirst=True)  # before xdist's own hook reads the xdist_group marks
def pytest_collection_modifyitems(config, items):
    groups = fixture_groups(items)
    for item in items:
        used = SHARED_FIXTURES & set(getattr(item, "fixturenames", ()))
        if SLOW_FIXTURES & used:
            item.add_marker(pytest.mark.slow)
        if used:
            item.add_marker(pytest.mark.xdist_group(groups[min(used)]))


#: Every test run uses the direct solver that repeats to the last bit, so that runs compare exactly.
BITWISE = "direct_solver=umfpack"

#: Jobs at a time in the tests' workflow runs: pytest runs two workers (pytest.ini), so one
#: job each keeps two CPU-bound processes on a two-core machine. Two each (four processes)
#: cost a quarter more CPU time over the suite (1840 against 1460 CPU seconds, measured).
WORKFLOW_CORES = "1"

#: The scenarios of the quick fixture: every model, at the quick profile. The sliding wear
#: loop runs as resumable_pin, three blocks of ch4_pin_podra; ch4_pin_hegadekatte has a
#: fixture of its own (pin_results), because its 3D friction twin took 170 s of the fixture's
#: 220 s on UMFPACK (17 s on MUMPS).
QUICK_RUN = ["ch3_hertz_line", "ch3_repeated_static", "user_minimal", "ch4_giwm_aisi52100", "ch5_lubricated_case1",
             "resumable_pin", "ch5_giwm_table51", "user_rolling"]
#: ch4_pin_podra's wear loop in three blocks (the quick fixture's pin: the killed wear loop
#: of test_robustness resumes it).
RESUMABLE_PIN = ("ch4_pin_podra", {"solver.wear_blocks": 3})


def half_wear_steps() -> dict:
    """ch4_pin_hegadekatte with both bounds of the wear increment halved (quick profile)."""
    raw = yaml.safe_load((ROOT / "config" / "scenarios" / "ch4_pin_hegadekatte.yaml").read_text())
    raw["solver"] = {"stability_factor": 0.25, "wear_step_fraction": 0.02}
    raw.pop("friction")  # the friction solves are the pin's own; the twin compares wear only
    return raw


def run_workflow(results: Path, run: list[str], profile: str = "quick", configfile: Path | None = None,
                 bitwise: bool = True):
    """Run Snakemake on `run` into `results` (with the workflow's default direct solver where
    not `bitwise`); returns the CompletedProcess."""
    command = [sys.executable, "-m", "snakemake", "--cores", WORKFLOW_CORES, "--nolock", "-q", "rules",
               "--config", f"profile={profile}", f"results={results}", f"run=[{','.join(run)}]"]
    if bitwise:
        command.append(BITWISE)
    if configfile is not None:
        command[3:3] = ["--configfile", str(configfile)]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)


class Results:
    def __init__(self, folder: Path):
        self.folder = folder

    def summary(self, name: str) -> dict:
        return json.loads((self.folder / name / "summary.json").read_text())

    def metrics(self, name: str) -> dict:
        return self.summary(name)["metrics"]

    def path(self, name: str, file: str) -> Path:
        return self.folder / name / file

    def assert_rows_pass(self, name: str, count: int):
        """The run's validation rows of scenario `name` (and of its sweep members): `count` of
        them, every one passed, at the tolerances runin.validation states."""
        import pandas as pd

        table = pd.read_csv(self.folder / "validation.csv")
        rows = table[table["scenario"].str.split("__").str[0] == name]
        assert len(rows) == count, rows
        assert rows["pass"].all(), rows[~rows["pass"]][["scenario", "quantity", "pipeline", "reference", "criterion"]]


def _checked_run(folder, run, profile, configfile=None, bitwise=True) -> Results:
    done = run_workflow(folder, run, profile, configfile, bitwise)
    assert done.returncode == 0, f"workflow failed:\n{done.stdout[-3000:]}\n{done.stderr[-6000:]}"
    return Results(folder)


@pytest.fixture(scope="session")
def quick_results(tmp_path_factory) -> Results:
    """The static scenarios at the quick profile, plus a minimal user scenario."""
    folder = tmp_path_factory.mktemp("quick")
    extra = folder / "extra.yaml"
    from runin.checks import johnson_case

    extra.write_text(yaml.safe_dump({"scenarios": {"user_minimal": MINIMAL_SCENARIO,
                                                   "resumable_pin": shipped(RESUMABLE_PIN[0], **RESUMABLE_PIN[1]),
                                                   "user_rolling": johnson_case(3.6)}}))
    return _checked_run(folder, QUICK_RUN, "quick", extra)


@pytest.fixture(scope="session")
def pin_results(tmp_path_factory) -> Results:
    """ch4_pin_hegadekatte at the quick profile with the 3D solves of its friction twin, and
    its frictionless twin with the wear increment halved (wear_half_steps), on MUMPS: no test
    compares their runs to the last bit (and the wear loop's compliance is UMFPACK's on
    either setting)."""
    folder = tmp_path_factory.mktemp("pin")
    extra = folder / "extra.yaml"
    extra.write_text(yaml.safe_dump({"scenarios": {"wear_half_steps": half_wear_steps()}}))
    return _checked_run(folder, ["ch4_pin_hegadekatte", "wear_half_steps"], "quick", extra, bitwise=False)


def shipped(name: str, **overrides) -> dict:
    """The shipped scenario `name` (config/scenarios) with dotted-key overrides."""
    from runin.scenario import put

    raw = yaml.safe_load((ROOT / "config" / "scenarios" / f"{name}.yaml").read_text())
    for key, value in overrides.items():
        put(raw, key, value)
    return raw


def table51(**overrides) -> dict:
    """ch5_fe_table51 with dotted-key overrides."""
    return shipped("ch5_fe_table51", **overrides)


@pytest.fixture(scope="session")
def rolling_sliding_results(tmp_path_factory) -> Results:
    """The 3D FE rolling-sliding loop at the quick profile's increments: Table 5.1 on its
    full-resolution mesh (12 elements per contact semi-axis) in one block, on the quick mesh with
    the increment bounds as they are and halved, and the rigid-cylinder variant as
    shipped. MUMPS: the full mesh's 3D compliance takes 25 s per block with it and 130 s
    with UMFPACK, and no test here compares runs to the last bit."""
    folder = tmp_path_factory.mktemp("rolling_sliding")
    extra = folder / "extra.yaml"
    halved = {"solver.stability_factor": 0.25, "solver.wear_step_fraction": 0.02, "solver.increment_fraction": 0.02}
    extra.write_text(yaml.safe_dump({"scenarios": {
        "table51": table51(**{"mesh.elements_per_contact": 12, "output.saved_revolutions": [1000]}),
        "table51_quick": table51(),
        "table51_quick_half_steps": table51(**halved)}}))
    return _checked_run(folder, ["table51", "table51_quick", "table51_quick_half_steps", "ch5_fe_table51_rigid"],
                        "quick", extra, bitwise=False)


def rough_ball(**overrides) -> dict:
    """ch5_rough_artificial with dotted-key overrides."""
    return shipped("ch5_rough_artificial", **overrides)


@pytest.fixture(scope="session")
def rough_rolling_sliding_results(tmp_path_factory) -> Results:
    """The rough ball's wear loop at the quick profile (6 grid spacings per asperity pitch),
    with the increment bounds as they are and halved (MUMPS: no test here compares runs to
    the last bit)."""
    folder = tmp_path_factory.mktemp("rough_rolling_sliding")
    extra = folder / "extra.yaml"
    halved = {"solver.stability_factor": 0.25, "solver.wear_step_fraction": 0.02, "solver.increment_fraction": 0.02}
    extra.write_text(yaml.safe_dump({"scenarios": {"rough_half_steps": rough_ball(**halved)}}))
    return _checked_run(folder, ["ch5_rough_artificial", "rough_half_steps"], "quick", extra, bitwise=False)


def rough_pin(**overrides) -> dict:
    """ch4_rough_pin_artificial with dotted-key overrides."""
    return shipped("ch4_rough_pin_artificial", **overrides)


@pytest.fixture(scope="session")
def rough_pin_results(tmp_path_factory) -> Results:
    """Both rough pins at the quick profile (one block), the artificial one also with its
    increment bounds halved in two blocks (the state carried from block to block), and its
    fresh summit on a grid of 40 spacings per pitch (1 m)."""
    folder = tmp_path_factory.mktemp("rough_pins")
    extra = folder / "extra.yaml"
    halved = rough_pin(**{"solver.stability_factor": 0.25, "solver.wear_step_fraction": 0.02,
                          "solver.increment_fraction": 0.02, "solver.wear_blocks": 2})
    fine = rough_pin(**{"mesh.elements_per_pitch": 40, "mesh.zone_half_width": "12 um",
                        "motion.sliding_distance": "1 m", "solver.wear_blocks": 1})
    extra.write_text(yaml.safe_dump({"scenarios": {"rough_pin_half_steps": halved, "rough_pin_fine_summit": fine}}))
    return _checked_run(folder, ["ch4_rough_pin_artificial", "ch4_rough_pin_real", "rough_pin_half_steps",
                                 "rough_pin_fine_summit"], "quick", extra, bitwise=False)


#: ch3_rolling_rough2d coarsened for the tests: rolling steps of one contact width estimate
#: (quick: half of one) and, per interference ratio, 3 (omega* = 1, whose small contacts make the
#: most elements) or 4 elements per asperity contact (quick: 6).
ROUGH2D_SMALL = {"solver.rolling_step_fraction": 1.0}
ROUGH2D_ELEMENTS = {1: 3, 9: 4}


@pytest.fixture(scope="session")
def rough_rolling2d_results(tmp_path_factory) -> Results:
    """ch3_rolling_rough2d as ROUGH2D_SMALL at omega* = 1 and 9, three passes over one asperity
    pitch, at the quick profile (MUMPS: no test here compares runs to the last bit)."""
    folder = tmp_path_factory.mktemp("rough_rolling2d")
    extra = folder / "extra.yaml"
    members = {}
    for name, ratio in (("rough2d_light", 1), ("rough2d_heavy", 9)):
        members[name] = shipped("ch3_rolling_rough2d", **ROUGH2D_SMALL, **{
            "load.interference_ratio": ratio, "mesh.elements_per_contact": ROUGH2D_ELEMENTS[ratio]})
        members[name].pop("sweep")
    extra.write_text(yaml.safe_dump({"scenarios": members}))
    return _checked_run(folder, list(members), "quick", extra, bitwise=False)


#: ch5_jamari_rolling_sliding shortened for the tests: three revolutions over a 0.06 mm track,
#: with a k_D a thousand times the assumed one, so that the wear is well above round-off.
JAMARI_SMALL = {"motion.revolutions": 3, "motion.rolling_distance": "0.06 mm",
                "wear.specific_wear_rate": "1e-3 mm^3/(N*m)"}


@pytest.fixture(scope="session")
def ball_rough3d_results(tmp_path_factory) -> Results:
    """ch3_ball_rough3d at 0.05 N and 0.5 N over a 0.08 mm track, two passes, and
    ch5_jamari_rolling_sliding as JAMARI_SMALL, at the quick profile (MUMPS: no test here
    compares runs to the last bit)."""
    folder = tmp_path_factory.mktemp("ball_rough3d")
    extra = folder / "extra.yaml"
    members = {}
    for name, force in (("rough3d_light", "0.05 N"), ("rough3d_heavy", "0.5 N")):
        members[name] = shipped("ch3_ball_rough3d", **{"load.normal_force": force, "load.passes": 2,
                                                       "motion.rolling_distance": "0.08 mm"})
        members[name].pop("sweep")
    members["jamari_small"] = shipped("ch5_jamari_rolling_sliding", **JAMARI_SMALL)
    extra.write_text(yaml.safe_dump({"scenarios": members}))
    return _checked_run(folder, list(members), "quick", extra, bitwise=False)


#: appB_rough_indentation on a smoother surface for the tests: its rough zone, which must hold
#: every summit the ball can reach, is 0.15 mm instead of 0.275 mm to each side of the apex.
ROUGH_INDENTATION_SMALL = {"roughness.Ra": "0.2 um"}


@pytest.fixture(scope="session")
def rough_indentation_results(tmp_path_factory) -> Results:
    """appB_rough_indentation at the quick profile on a smoother surface, Ra 0.2 um, whose zone
    is half as wide (ROUGH_INDENTATION_SMALL; MUMPS: no test here compares runs to the last bit)."""
    folder = tmp_path_factory.mktemp("rough_indentation")
    extra = folder / "extra.yaml"
    extra.write_text(yaml.safe_dump({"scenarios": {"rough_indentation_small": shipped(
        "appB_rough_indentation", **ROUGH_INDENTATION_SMALL)}}))
    return _checked_run(folder, ["rough_indentation_small"], "quick", extra, bitwise=False)


@pytest.fixture(scope="session")
def full_results(tmp_path_factory) -> Results:
    """The static scenarios whose rows docs/validation.md publishes, at the profile it
    publishes (full), with the workflow's default
    direct solver (MUMPS): the solver users run, and no test here compares runs to the last bit."""
    folder = tmp_path_factory.mktemp("full")
    return _checked_run(folder, ["ch3_hertz_line", "ch3_critical_line", "ch3_repeated_static", "val_sphere_on_flat",
                                 "val_sphere_on_flat_3d", "val_pin_on_flat", "val_kogut_etsion", "val_jackson_green"],
                        "full",
                        bitwise=False)


#: One small case of every model family at the quick profile, shortened where a loop is long:
#: what the fast subset runs end to end (pytest -m "not slow").
SMOKE_CASES = {
    "ch3_hertz_line": None, "ch4_giwm_aisi52100": None,
    "smoke_pin": ("ch4_pin_podra", {"solver.wear_blocks": 2}),
    "smoke_rough_pin": ("ch4_rough_pin_artificial", {"motion.sliding_distance": "2 m"}),
    "smoke_ball": ("ch5_fe_table51", {"motion.revolutions": 200, "output.saved_revolutions": [200]}),
    "smoke_rough_ball": ("ch5_rough_artificial", {"motion.revolutions": 200, "output.saved_revolutions": [200]}),
    "smoke_lubricated_options": ("ch5_lubricated_case2", {
        "asperity_model": "greenwood_tripp", "roughness.summit_offset": "mccool", "lubricant.film_formula": "moes",
        "wear.law": "film_defect"}),
}


@pytest.fixture(scope="session")
def smoke_results(tmp_path_factory) -> Results:
    """SMOKE_CASES and one pass of a rolling cylinder (Johnson's limit case at 3.6 k) in one
    quick run (the lubricated family: smoke_lubricated_options)."""
    from runin.checks import johnson_case

    folder = tmp_path_factory.mktemp("smoke")
    extra = folder / "extra.yaml"
    scenarios = {name: shipped(spec[0], **spec[1]) for name, spec in SMOKE_CASES.items() if spec}
    rolling = johnson_case(3.6)
    scenarios["smoke_rolling"] = {**rolling, "load": {**rolling["load"], "passes": 1}}
    extra.write_text(yaml.safe_dump({"scenarios": scenarios}))
    return _checked_run(folder, [*SMOKE_CASES, "smoke_rolling"], "quick", extra, bitwise=False)
