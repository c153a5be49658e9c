"""The named run sets of config/config.yaml: `run=thesis` runs every shipped scenario, the
default run names the thesis scenarios it leaves out, an unknown set stops before any job."""
import subprocess
import sys

import yaml
from conftest import ROOT

CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def snakemake(tmp_path, *args):
    command = [sys.executable, "-m", "snakemake", "--cores", "1", "--nolock", *args]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)


def test_the_thesis_set_holds_every_shipped_scenario_and_the_default_set():
    thesis, default = CONFIG["run_sets"]["thesis"], CONFIG["run_sets"]["default"]
    shipped = {path.stem for path in (ROOT / "config" / "scenarios").glob("*.yaml")}
    assert set(thesis) == shipped and len(thesis) == len(shipped)
    assert set(default) < set(thesis) and CONFIG["run"] == "default"


def test_the_thesis_run_resolves_every_scenario_of_the_set(tmp_path):
    done = snakemake(tmp_path, "-n", "--config", "run=thesis", f"results={tmp_path}")
    assert done.returncode == 0, done.stderr
    for name in ("ch3_rolling_smooth__load.interference_ratio-9", "ch5_jamari_rolling_sliding", "ch3_hertz_line"):
        assert f"{tmp_path}/{name}/summary.json" in done.stdout + done.stderr


def test_an_unknown_run_set_stops_before_any_job_naming_the_sets(tmp_path):
    done = snakemake(tmp_path, "-n", "--config", "run=thesys", f"results={tmp_path}")
    assert done.returncode != 0
    assert "thesys" in done.stderr and "default, thesis" in done.stderr


def test_a_run_of_the_default_set_names_the_thesis_scenarios_it_left_out(tmp_path):
    target = f"{tmp_path}/ch3_hertz_line/resolved.yaml"
    done = snakemake(tmp_path, target, "--config", "profile=quick", f"results={tmp_path}")
    assert done.returncode == 0, done.stderr
    left_out = [name for name in CONFIG["run_sets"]["thesis"] if name not in CONFIG["run_sets"]["default"]]
    message = next(line for line in (done.stdout + done.stderr).splitlines() if "left out" in line)
    assert all(name in message for name in left_out) and "ch3_hertz_line" not in message
    assert "--config run=thesis" in message
