"""The model registry decides each scenario's family in one place, and every rule's code input
is what its job runs (runin.code_deps): the fast companions of tests/test_reruns.py."""
from pathlib import Path

import pytest
from conftest import ROOT
from runin import models
from runin import scenario as scn
from runin.code_deps import code_of

JOBS = ROOT / "scripts" / "runin" / "models"


def shipped_cases():
    raw = scn.expand_sweeps(scn.load_scenario_files(ROOT / "config" / "scenarios"))
    return {name: scn.validate(name, spec) for name, spec in raw.items() if not spec.get("sweep")}


def test_every_shipped_scenario_has_a_family_with_a_package_and_a_rules_file():
    families = {models.family(case) for case in shipped_cases().values()}
    assert families == set(models.FAMILIES)
    for family in families:
        package = models.package(family)
        assert callable(package.defaults) and family in package.PLOTS
    for rules_file in models.rules_files():
        assert (ROOT / rules_file).is_file(), rules_file


@pytest.mark.parametrize("name, family", [("ch5_jamari_rolling_sliding", "rolling_contact"),
                                          ("ch5_rough_artificial", "rough_rolling_sliding_wear"),
                                          ("ch4_rough_pin_real", "rough_sliding_wear"),
                                          ("ch4_pin_podra", "sliding_wear"), ("ch5_fe_table52", "rolling_sliding_wear")])
def test_the_family_follows_the_geometry_and_the_roughness(name, family):
    assert models.family(shipped_cases()[name]) == family


def _short(files):
    return {str(Path(f).relative_to(ROOT)) for f in files}


def test_a_plot_job_runs_no_freefem_and_a_solve_job_does():
    plot = _short(code_of("scripts/runin/models/static_contact/jobs/plot.py"))
    solve = _short(code_of("scripts/runin/models/static_contact/jobs/solve.py"))
    assert "scripts/runin/models/static_contact/plots.py" in plot
    assert not any(f.startswith("freefem/") for f in plot)
    assert {"freefem/include/newton.idp", "freefem/plugins/RuninSolver.cpp", "scripts/runin/solver_io.py"} <= solve
    assert "scripts/runin/models/static_contact/plots.py" not in solve


def test_resolving_runs_no_freefem():
    files = _short(code_of("runin.resolve", *models.resolve_modules("static_contact")))
    assert "scripts/runin/models/static_contact/defaults.py" in files
    assert not any(f.startswith("freefem/") for f in files)
