"""A rigid ball pressed onto a rough elastic-plastic block in 3D (thesis Appendix B,
appB_rough_indentation; runin.models.static_contact with roughness): the rough zone's size,
the real contact area's nodal areas, and a real run at the quick profile."""
import math

import numpy as np
import pandas as pd
import pytest
from conftest import shipped
from runin import validation
from runin.models.static_contact.solve import rough_top
from runin.resolve import resolve
from runin.scenario import ScenarioError

CASE, SMALL = "appB_rough_indentation", "rough_indentation_small"


def _resolved(profile: str = "quick", **overrides):
    return resolve("rough_indentation", shipped(CASE, **overrides), profile)


def test_the_zone_holds_every_summit_the_ball_can_reach_and_both_profiles_draw_one_surface():
    """At the zone's edge the ball has risen 8 Rq (Rq = Ra sqrt(pi/2)), the peak-to-valley
    height of the Gaussian surface; the zone is whole quick elements, the full profile's
    elements half the quick ones, on the same height map."""
    case, derived = _resolved()
    w, R, rq = case["mesh"]["zone_half_width"], case["geometry"]["radius"], 0.7e-3 * math.sqrt(math.pi / 2)
    assert w**2 / (2 * R) >= 8 * rq > 0.6 * w**2 / (2 * R)
    assert w / case["mesh"]["contact_size"] == pytest.approx(round(w / case["mesh"]["contact_size"]))
    full_case, _ = _resolved("full")
    assert full_case["mesh"]["contact_size"] == pytest.approx(0.5 * case["mesh"]["contact_size"])
    z, x0, y0, s = rough_top(case)
    assert np.array_equal(rough_top(full_case)[0], z) and x0 == y0 == pytest.approx(-w - s)
    inner = z[1:-1, 1:-1]
    assert inner.max() == 0.0 and z[0].max() < inner.min()


def test_a_rough_static_contact_outside_its_model_is_refused_naming_the_key():
    raw = shipped(CASE, dimension="axisymmetric")
    with pytest.raises(ScenarioError, match="roughness.*sphere_on_flat in 3d"):
        resolve("rough_axisymmetric", raw, "quick")
    raw = shipped(CASE, **{"roughness": {"kind": "synthetic", "Ra": "1 um", "hurst": 0.8, "seed": 1}})
    with pytest.raises(ScenarioError, match="correlation_length"):
        resolve("rough_self_affine", raw, "quick")


def test_the_rough_indentation_runs_end_to_end(rough_indentation_results):
    """The quick run on the smoother surface (conftest.ROUGH_INDENTATION_SMALL): the force
    reached in every load step with exact contact, the real area growing with the force and
    below the smooth sphere's Hertz area, the contact inside the zone (the table's row), a
    permanent sinking after the lift-off, and the maps."""
    m = rough_indentation_results.metrics(SMALL)
    history = pd.read_csv(rough_indentation_results.path(SMALL, "history.csv"))
    loading = history[history["loaded"]].iloc[:4]
    assert np.allclose(loading["normal_force_N"], [0.25, 0.5, 0.75, 1.0], rtol=1e-9)
    assert (np.diff(loading["real_contact_area_mm2"]) >= 0).all() and loading["real_contact_area_mm2"].iloc[0] > 0
    assert m["max_penetration_ratio"] < 1e-3 and m["max_force_balance_error"] < 1e-6
    assert 0 < m["real_contact_area_mm2"] < m["hertz_contact_area_mm2"]
    assert m["real_mean_pressure_MPa"] == pytest.approx(1.0 / m["real_contact_area_mm2"], rel=1e-9)
    assert m["max_sinking_um"] > 0.05 and m["max_equivalent_plastic_strain"] > 0
    rows = validation.static_rows(CASE, m)
    assert len(rows) == 2 and all(row["pass"] for row in rows)
    table = pd.read_csv(rough_indentation_results.path(SMALL, "topography.csv"))
    assert (table["p_MPa"] > 0).sum() * 0.025**2 == pytest.approx(m["real_contact_area_mm2"], rel=1e-9)
    for plot in ("contact_map", "residual_topography", "contact_area"):
        assert rough_indentation_results.path(SMALL, f"{plot}.png").stat().st_size > 10_000


def test_tamaas_epic_finds_the_fe_contact_and_sinking_on_the_same_surface(rough_indentation_results):
    """The peer cross-check (rule rough_epic, runin.epic) on the quick run's heights and grid:
    it meets each load step's force, its real contact area is within the table row's 8 % of
    the FE's (asserted above), it leaves a permanent sinking, and its time is the scenario's
    cross-check time."""
    m = rough_indentation_results.metrics(SMALL)
    steps = pd.read_csv(rough_indentation_results.path(SMALL, "epic.csv"))
    assert steps["converged"].all() and len(steps) == 5
    assert np.allclose(steps["normal_force_N"].iloc[:4], [0.25, 0.5, 0.75, 1.0], rtol=1e-6)
    assert m["epic_real_contact_area_mm2"] > 0 and m["epic_max_sinking_um"] > 0.05
    assert rough_indentation_results.summary(SMALL)["runtime_s"]["cross_check"] > 0

