"""`snakemake --lint` passes but for the warnings docs/workflow.md lists with their reasons:
a new kind of warning fails here until it is fixed or documented."""
import re
import subprocess
import sys

from conftest import ROOT

#: The lint titles docs/workflow.md explains (the line numbers of the envvars ones vary).
DOCUMENTED = ("Specify a conda environment or container for each rule.", "No log directive defined",
              "Environment variable PYTHONPATH used but not asserted with envvars directive",
              "Environment variable RUNIN_DIRECT_SOLVER used but not asserted with envvars directive")


def test_lint_warnings_are_the_documented_ones():
    done = subprocess.run([sys.executable, "-m", "snakemake", "--lint", "--config", "profile=quick"], cwd=ROOT,
                          capture_output=True, text=True, stdin=subprocess.DEVNULL)
    text = done.stdout + done.stderr
    titles = set(re.findall(r"^\s+\* (.+?)(?: in line \d+\.)?:$", text, re.M))
    assert titles, f"no lint output parsed:\n{text[-2000:]}"
    assert titles <= set(DOCUMENTED), f"undocumented lint warnings: {titles - set(DOCUMENTED)}"
    page = (ROOT / "docs" / "workflow.md").read_text()
    for title in DOCUMENTED:
        assert title in page, f"docs/workflow.md does not explain '{title}'"
