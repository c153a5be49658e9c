"""Finite strain (`kinematics: finite_strain`, the updated Lagrangian of
freefem/include/finite_strain.idp): closed forms of uniaxial compression, the scenarios that
may ask for it, and the full hemisphere against small strain and Jackson & Green (2005)."""
import copy
from pathlib import Path

import pandas as pd
import pytest
import yaml
from runin import checks, histories
from runin.models.static_contact import solve as static_contact
from runin.models.static_contact.metrics import static_metrics
from runin.resolve import resolve
from runin.scenario import ScenarioError

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "config" / "scenarios"


def _scenario(name: str, **changes) -> dict:
    raw = yaml.safe_load((SCENARIOS / f"{name}.yaml").read_text())
    raw.pop("sweep", None)
    return {**copy.deepcopy(raw), **changes}


def test_uniaxial_compression_meets_its_closed_forms(tmp_path):
    rows = {row["quantity"]: row for row in checks.finite_strain(tmp_path)}
    perfect = rows["perfectly plastic F / (pi r^2) at half height (MPa)"]
    assert abs(perfect["error"]) <= 1e-6 and perfect["kind"] == "validation"
    hardened = rows["hardened stress at half height, extrapolated (MPa)"]
    assert abs(hardened["error"]) <= 1e-4 and hardened["kind"] == "validation"
    cube = rows["perfectly plastic 3D F / A at half height (MPa)"]
    assert abs(cube["error"]) <= 1e-6 and cube["kind"] == "validation"
    hardened = rows["hardened stress at half height, extrapolated, cube (3D) (MPa)"]
    assert abs(hardened["error"]) <= 1e-4 and hardened["kind"] == "validation"
    order = rows["error at 80 steps / error at 40 steps"]
    assert order["pipeline"] == pytest.approx(0.5, abs=0.0025)  # first order in the step
    assert all(row["pass"] for row in rows.values())


def test_small_strain_is_the_default_and_finite_strain_is_static_only():
    case, _ = resolve("hertz", _scenario("ch3_hertz_line"))
    assert case["kinematics"] == "small_strain"
    for dimension in ("axisymmetric", "3d"):
        case, _ = resolve("finite", _scenario("val_finite_strain", kinematics="finite_strain", dimension=dimension))
        assert case["kinematics"] == "finite_strain"
    for name, changes in (("ch3_rolling_smooth", {}), ("ch4_giwm_aisi52100", {})):
        with pytest.raises(ScenarioError, match="kinematics = 'finite_strain': not implemented"):
            resolve(name, _scenario(name, kinematics="finite_strain", **changes))
    with pytest.raises(ScenarioError, match="kinematics"):
        resolve("typo", _scenario("val_finite_strain", kinematics="large_strain"))


@pytest.mark.slow
def test_the_full_hemisphere_under_finite_strain(tmp_path):
    """The members of val_finite_strain at the full profile (the published one), solved and
    measured by the model's own functions: at omega* = 5 finite and small strain within 1 % in
    force; at 150 finite strain within 5 % of Jackson & Green at 2.5-3.0 sigma_Y; and the
    published rows (docs/data/validation.csv) are these numbers, every one passed."""
    found = {}
    for kinematics, ratio in (("small_strain", 5), ("finite_strain", 5), ("finite_strain", 150)):
        raw = _scenario("val_finite_strain", kinematics=kinematics, load={"interference_ratio": ratio})
        case, derived = resolve("hemisphere", raw, "full")
        folder = tmp_path / f"{kinematics}_{ratio}"
        static_contact.solve(case, derived, folder, *static_contact.peak_load(case))
        history = histories.step_history(folder, case["dimension"], current=kinematics == "finite_strain")
        found[kinematics, ratio] = static_metrics(case, derived, history)
    assert found["finite_strain", 5]["normal_force_N"] == pytest.approx(found["small_strain", 5]["normal_force_N"], rel=0.01)
    m = found["finite_strain", 150]
    assert m["normal_force_N"] == pytest.approx(m["jackson_green_force_N"], rel=0.05)
    assert 2.5 < m["mean_pressure_MPa"] / m["yield_stress_MPa"] < 3.0  # fully plastic: about 2.8 (Kogut & Etsion)
    assert m["max_force_balance_error"] < 1e-6 and m["max_penetration_ratio"] < 1e-3
    published = pd.read_csv(ROOT / "docs" / "data" / "validation.csv")
    rows = published[published["scenario"].str.startswith("val_finite_strain__")]
    assert len(rows) == 4 and rows["pass"].all()
    for (kinematics, ratio), metrics in found.items():
        row = rows[rows["scenario"] == f"val_finite_strain__kinematics-{kinematics}__load.interference_ratio-{ratio}"]
        force_ratio = metrics["normal_force_N"] / metrics["critical_force"]
        assert row["pipeline"].iloc[0] == pytest.approx(force_ratio, rel=1e-6)


@pytest.mark.slow
def test_finite_and_small_strain_agree_on_a_3d_hemisphere_at_omega_5(tmp_path):
    """The hemisphere of val_finite_strain in 3D (a quarter, P1 tetrahedra, a coarse mesh) at
    omega* = 5, where the strains are small: the two kinematics within 1 % in force, each
    within 5 % of Jackson & Green, and the finite-strain steps' configurations converged."""
    found = {}
    for kinematics in ("small_strain", "finite_strain"):
        raw = _scenario("val_finite_strain", dimension="3d", kinematics=kinematics,
                        mesh={"elements_per_contact": 4}, solver={"load_steps": 3, "unload_steps": 1})
        case, derived = resolve("hemisphere_3d", raw, "quick")
        folder = tmp_path / kinematics
        static_contact.solve(case, derived, folder, *static_contact.peak_load(case))
        history = histories.step_history(folder, case["dimension"], current=kinematics == "finite_strain")
        found[kinematics] = static_metrics(case, derived, history)
        assert found[kinematics]["normal_force_N"] == pytest.approx(found[kinematics]["jackson_green_force_N"], rel=0.05)
    assert found["finite_strain"]["normal_force_N"] == pytest.approx(found["small_strain"]["normal_force_N"], rel=0.01)
    steps = pd.read_csv(tmp_path / "finite_strain" / "steps.tsv", sep="\t")
    assert steps["configurations"].max() > 1 and found["finite_strain"]["max_force_balance_error"] < 1e-6
