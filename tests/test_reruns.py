"""Reruns follow what changed: each rule depends on the code it runs (runin.code_deps), so a
change to a plot module reruns plots and no solve or wear block, and a change to a FreeFEM
include file reruns the solves. Snakemake compares input files' times, and code and
parameters by content: a comment line is enough to make a file changed.

The workflow runs in a copy of the repository (its tracked files and the compiled plugin),
so that the test edits no file of the checkout."""
import re
import shutil
import subprocess
import sys

import pytest
import yaml
from conftest import ROOT, WORKFLOW_CORES

#: A static case, a wear loop of two blocks and a closed-form model, at the quick profile.
RUN = ["ch3_hertz_line", "short_pin", "ch4_giwm_aisi52100"]
SOLVES = {"solve_primary", "solve_secondary", "sliding_wear_block", "mesh_study_level", "friction_effect"}


def _copy_checkout(target):
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    for name in files:
        source = ROOT / name
        if source.is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / name)
    build = ROOT / "freefem" / "plugins" / "build"
    if build.is_dir():
        shutil.copytree(build, target / "freefem" / "plugins" / "build", dirs_exist_ok=True)


def _snakemake(repo, extra, *args):
    command = [sys.executable, "-m", "snakemake", "--cores", WORKFLOW_CORES, "--nolock", "--configfile", str(extra),
               "--config", "profile=quick", "results=results", f"run=[{','.join(RUN)}]", *args]
    done = subprocess.run(command, cwd=repo, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done.stdout + done.stderr


def _planned(repo, extra) -> set[str]:
    """The rules of the jobs that a dry run plans (its job-stats table)."""
    text = _snakemake(repo, extra, "-n")
    if "Nothing to be done" in text:
        return set()
    table = text.split("Job stats:", 1)[1].split("total", 1)[0]
    return set(re.findall(r"^(\w+)\s+\d+\s*$", table, re.M))


def _append_comment(path, comment):
    text = path.read_text()
    path.write_text(text + comment)


@pytest.fixture(scope="module")
def finished_copy(tmp_path_factory):
    repo = tmp_path_factory.mktemp("repo")
    _copy_checkout(repo)
    pin = yaml.safe_load((ROOT / "config" / "scenarios" / "ch4_pin_podra.yaml").read_text())
    pin.setdefault("solver", {})["wear_blocks"] = 2
    extra = repo / "extra.yaml"
    extra.write_text(yaml.safe_dump({"scenarios": {"short_pin": pin}}))
    _snakemake(repo, extra, "-q", "rules")
    assert _planned(repo, extra) == set()
    return repo, extra


def test_a_plot_module_change_reruns_plots_and_no_solve(finished_copy):
    repo, extra = finished_copy
    _append_comment(repo / "scripts" / "runin" / "models" / "static_contact" / "plots.py", "# a comment\n")
    _append_comment(repo / "scripts" / "runin" / "models" / "sliding_wear" / "plots.py", "# a comment\n")
    planned = _planned(repo, extra)
    assert {"plot", "plot_wear"} <= planned
    assert not planned & (SOLVES | {"collect", "collect_wear", "resolve"})
    _snakemake(repo, extra, "-q", "rules")


def test_a_newton_change_reruns_the_solves(finished_copy):
    repo, extra = finished_copy
    _append_comment(repo / "freefem" / "include" / "newton.idp", "// a comment\n")
    planned = _planned(repo, extra)
    assert {"solve_primary", "sliding_wear_block"} <= planned
    assert "giwm" not in planned and "resolve" not in planned
