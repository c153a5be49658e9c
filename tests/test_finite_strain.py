"""Finite strain (`kinematics: finite_strain`, the updated Lagrangian of
freefem/include/finite_strain.idp): closed forms of uniaxial compression, the scenarios that
may ask for it, and the full hemisphere against small strain and Jackson & Green (2005)."""
import copy
from pathlib import Path

import pytest
import yaml
from runin import checks
from runin.resolve import resolve
from runin.scenario import ScenarioError

SCENARIOS = Path(__file__).resolve().parents[1] / "config" / "scenarios"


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
    order = rows["error at 80 steps / error at 40 steps"]
    assert order["pipeline"] == pytest.approx(0.5, abs=0.0025)  # first order in the step
    assert all(row["pass"] for row in rows.values())


def test_small_strain_is_the_default_and_finite_strain_is_static_2d_only():
    case, _ = resolve("hertz", _scenario("ch3_hertz_line"))
    assert case["kinematics"] == "small_strain"
    case, _ = resolve("finite", _scenario("val_finite_strain", kinematics="finite_strain"))
    assert case["kinematics"] == "finite_strain"
    for name, changes in (("val_finite_strain", {"dimension": "3d"}), ("ch3_rolling_smooth", {}),
                          ("ch4_giwm_aisi52100", {})):
        with pytest.raises(ScenarioError, match="kinematics = 'finite_strain': not implemented"):
            resolve(name, _scenario(name, kinematics="finite_strain", **changes))
    with pytest.raises(ScenarioError, match="kinematics"):
        resolve("typo", _scenario("val_finite_strain", kinematics="large_strain"))


@pytest.mark.slow
def test_the_full_hemisphere_under_finite_strain(full_results):
    member = "val_finite_strain__kinematics-{}__load.interference_ratio-{}"
    small, finite = (full_results.metrics(member.format(k, 5)) for k in ("small_strain", "finite_strain"))
    assert finite["normal_force_N"] == pytest.approx(small["normal_force_N"], rel=0.01)
    m = full_results.metrics(member.format("finite_strain", 150))
    assert m["normal_force_N"] == pytest.approx(m["jackson_green_force_N"], rel=0.05)
    assert 2.5 < m["mean_pressure_MPa"] / m["yield_stress_MPa"] < 3.0  # fully plastic: about 2.8 (Kogut & Etsion)
    assert m["max_force_balance_error"] < 1e-6 and m["max_penetration_ratio"] < 1e-3
    full_results.assert_rows_pass("val_finite_strain", 4)
