"""Bad input stops the workflow before any job runs, naming scenario and key."""
import subprocess
import sys

import pytest
import yaml
from conftest import MINIMAL_SCENARIO, ROOT, run_workflow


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


@pytest.mark.slow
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


def dry_run(results, run: list[str], scenarios: dict, tmp_path):
    """`snakemake -n` of `run` with `scenarios` added through --configfile; the CompletedProcess."""
    extra = tmp_path / "extra.yaml"
    extra.write_text(yaml.safe_dump({"scenarios": scenarios}))
    command = [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "--nolock", "-q", "rules",
               "--configfile", str(extra), "--config", "profile=quick", f"results={results}",
               f"run=[{','.join(run)}]"]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)


@pytest.mark.parametrize("name, scenarios", [
    ("../x", {}),  # a run entry that is a path
    ("../x", {"../x": MINIMAL_SCENARIO}),  # ... and a scenario of that name (once MissingInput)
    ("two words", {"two words": MINIMAL_SCENARIO}),
])
def test_a_name_that_is_no_identifier_stops_before_any_job(tmp_path, name, scenarios):
    results = tmp_path / "results"
    done = dry_run(results, [name], scenarios, tmp_path)
    assert done.returncode != 0
    assert f"runin: invalid input: scenario '{name}'" in done.stderr and "letters, digits" in done.stderr
    assert "MissingInput" not in done.stderr + done.stdout
    assert not results.exists() and not (tmp_path / "x").exists()


def test_a_bad_name_among_the_added_scenarios_stops_the_run_of_others(tmp_path):
    """Every scenario name given is checked, not only those of the run list."""
    done = dry_run(tmp_path / "results", ["ch3_hertz_line"], {"a/b": MINIMAL_SCENARIO}, tmp_path)
    assert done.returncode != 0
    assert "scenario 'a/b': name = 'a/b'" in done.stderr and "MissingInput" not in done.stderr
