"""Every module of the runin package imports, and every Snakemake job script compiles: the
fast subset touches all of them even where its one small run of each model (test_smoke)
does not call them (the friction twin, the studies, the full-profile model checks)."""
import importlib
import pkgutil
import py_compile

import pytest
import runin
from conftest import ROOT

MODULES = sorted(m.name for m in pkgutil.walk_packages(runin.__path__, "runin."))
SCRIPTS = sorted(p for p in (ROOT / "scripts").rglob("*.py") if "jobs" in p.parts or p.parent.name in ("scripts", "studies"))


@pytest.mark.parametrize("name", MODULES)
def test_the_module_imports_and_says_what_it_is(name):
    assert importlib.import_module(name).__doc__, f"{name} has no docstring"


def test_every_job_script_compiles(tmp_path):
    assert len(SCRIPTS) > 20
    for path in SCRIPTS:
        py_compile.compile(str(path), cfile=str(tmp_path / "x.pyc"), doraise=True)
