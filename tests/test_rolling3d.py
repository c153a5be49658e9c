"""A rigid ball rolling over a rough elastic-plastic strip in 3D (runin.models.rolling.solve, 3D branch;
ch3_ball_rough3d), and with slip and wear (ch5_jamari_rolling_sliding): the strip's surface,
and small real runs through the workflow at the quick profile (ball_rough3d_results): 0.05 N
and 0.5 N over a 0.08 mm track, two passes; the Jamari ball over 0.06 mm, three revolutions."""
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from conftest import shipped
from runin import histories
from runin.models.rolling import solve as rolling
from runin.resolve import resolve


def _rough3d(force: str, profile: str = "quick"):
    raw = shipped("ch3_ball_rough3d", **{"load.normal_force": force})
    raw.pop("sweep")
    return resolve("rough3d", raw, profile)


def test_the_strip_is_the_seeded_surface_at_its_ra_and_both_profiles_draw_the_same_one():
    case, derived = _rough3d("0.5 N")
    z, x0, y0, s = rolling.strip_map(case, derived)
    inner = z[1:-1, 1:-1]
    assert s == pytest.approx(0.020 / 8) and inner.max() == 0.0
    assert np.mean(np.abs(inner - inner.mean())) == pytest.approx(1e-3, rel=0.02)
    assert x0 == pytest.approx(-derived["zone_length"] - s) and y0 == pytest.approx(-case["mesh"]["zone_half_width"] - s)
    assert z[0].max() < inner.min() and z[:, -1].max() < inner.min()
    full_case, full_derived = _rough3d("0.5 N", "full")
    assert np.array_equal(rolling.strip_map(full_case, full_derived)[0], z)
    assert case["mesh"]["contact_size"] == pytest.approx(2 * full_case["mesh"]["contact_size"])
    assert case["mesh"]["zone_half_width"] == pytest.approx(max(2 * derived["hertz_radius"], 0.060))


def test_the_ball_rolls_at_the_prescribed_force_and_keeps_its_plastic_strain(ball_rough3d_results):
    for name, force in (("rough3d_light", 0.05), ("rough3d_heavy", 0.5)):
        history = pd.read_csv(ball_rough3d_results.path(name, "history.csv"))
        rolled = history[(history["step"] > 0) & history["residual_depth_um"].isna()]
        full = rolled[np.isclose(rolled["normal_force_N"], force, rtol=1e-6)]
        assert len(full) >= 12 and np.abs(full["normal_force_N"] / force - 1).max() < 1e-8
        passes = pd.DataFrame(ball_rough3d_results.metrics(name)["passes"])
        assert (np.diff(passes["max_equivalent_plastic_strain"]) >= 0).all()
        profiles = pd.read_csv(ball_rough3d_results.path(name, "profiles.csv"))
        assert {"x_mm", "y_mm", "z_um"} <= set(profiles.columns) and set(profiles["pass"]) == {0, 1, 2}
        assert sorted(p.name for p in ball_rough3d_results.path(name, "fields").glob("step_*.vtu"))
        assert ball_rough3d_results.path(name, "rolling.png").exists()


def test_the_light_ball_leaves_the_strip_as_it_was_and_the_heavy_one_flattens_its_summits(ball_rough3d_results):
    """The thesis' trend of Fig. 3.30-3.32 (0.05 N: no visible change; 5 N: the highest
    asperities flatten, mostly in pass 1), here between 0.05 N and 0.5 N on a short track:
    the light ball's change is under a quarter of the heavy one's (measured: 18 %; the
    thesis' 5 % holds between 0.05 N and 5 N, whose run takes 15 min at the quick profile:
    README), the heavy ball's highest summits sink more than three times as far as its
    track, Ra falls, and pass 1 holds over 70 % of the change."""
    light = pd.DataFrame(ball_rough3d_results.metrics("rough3d_light")["passes"])
    heavy_metrics = ball_rough3d_results.metrics("rough3d_heavy")
    heavy = pd.DataFrame(heavy_metrics["passes"])
    change = "profile_change_from_fresh_rms_um"
    assert light[change].iloc[-1] < 0.25 * heavy[change].iloc[-1]
    assert len(heavy_metrics["summits"]["x_mm"]) >= 1
    assert (heavy["summit_lowering_um"] > 3 * heavy["residual_depth_um"]).all()
    assert heavy["Ra_um"].iloc[-1] < 0.98 * heavy_metrics["fresh_Ra_um"]
    assert heavy["profile_change_rms_um"].iloc[0] > 0.7 * heavy["profile_change_rms_um"].sum()


def test_the_rolling_ball_wears_the_strip_by_archards_law_and_keeps_its_plastic_state(ball_rough3d_results):
    """Every rolling step wears each contact node by k_D p slip dx, so the worn volume after n
    passes over a track of length L is k_D slip F n L (the nodal forces p w sum to F; the
    zone's interior nodes weigh h^2); the plastic strain carries through the wear updates."""
    from conftest import JAMARI_SMALL
    name = "jamari_small"
    metrics = ball_rough3d_results.metrics(name)
    case, derived = resolve(name, shipped("ch5_jamari_rolling_sliding", **JAMARI_SMALL), "quick")
    run = ball_rough3d_results.path(name, "work/rolling")
    last = pd.read_csv(run / "steps.tsv", sep="\t")["step"].iloc[-1]
    nodes = pd.read_csv(run / f"surface_{last:04d}.txt", sep=r"\s+")
    worn = nodes[nodes["wear_mm"] > 0]
    h, w = case["mesh"]["contact_size"], case["mesh"]["zone_half_width"]
    assert (worn["x_mm"].abs() < derived["zone_length"] - 0.5 * h).all() and (worn["y_mm"].abs() < w - 0.5 * h).all()
    F, L, n = case["load"]["normal_force"], case["motion"]["rolling_distance"], case["load"]["passes"]
    expected = case["wear"]["specific_wear_rate"] * derived["slip"] * F * n * L
    assert h * h * worn["wear_mm"].sum() == pytest.approx(expected, rel=1e-6)
    history = pd.read_csv(ball_rough3d_results.path(name, "history.csv"))
    assert history["sliding_distance_m"].iloc[-1] == pytest.approx(1e-3 * derived["slip"] * n * L, rel=1e-9)
    assert (np.diff(history["wear_depth_um"]) >= 0).all() and history["revolutions"].iloc[-1] == n
    assert metrics["wear_depth_um"] == pytest.approx(1e3 * worn["wear_mm"].max(), rel=1e-6)
    passes = pd.DataFrame(metrics["passes"])
    assert (np.diff(passes["max_equivalent_plastic_strain"]) >= 0).all() and passes["wear_depth_um"].iloc[0] > 0


def test_the_bordered_cg_corrections_reach_the_factorised_solution(ball_rough3d_results, tmp_path, monkeypatch):
    """The heavy ball's run takes CG corrections across active-set changes (newton.idp:
    borderActiveSet, pcgSolve); solved again with a factorisation for every correction
    (-pcgTol 0) it reaches the same states, to the Newton tolerance, with more
    factorisations."""
    name = "rough3d_heavy"
    raw = shipped("ch3_ball_rough3d", **{"load.normal_force": "0.5 N", "load.passes": 2,
                                         "motion.rolling_distance": "0.08 mm"})
    raw.pop("sweep")
    case, derived = resolve(name, raw, "quick")
    run_freefem = rolling.run_freefem
    monkeypatch.setattr(rolling, "run_freefem",
                        lambda script, options, log: run_freefem(script, replace(options, pcgTol=0.0), log))
    rolling.solve(case, derived, tmp_path, tmp_path / "freefem.log")
    cg_run = ball_rough3d_results.path(name, "work/rolling")
    cg, factorised = histories.read_solver_profile(cg_run), histories.read_solver_profile(tmp_path)
    assert int(cg["border_columns"]) > 0 and int(cg["pcg_solves"]) > 0
    assert int(factorised["pcg_solves"]) == 0
    assert int(cg["factorisations"]) < 0.7 * int(factorised["factorisations"])
    steps = [pd.read_csv(run / "steps.tsv", sep="\t") for run in (cg_run, tmp_path)]
    assert len(steps[0]) == len(steps[1])
    np.testing.assert_allclose(steps[0]["delta_mm"], steps[1]["delta_mm"], rtol=1e-7)
    last = steps[1]["step"].iloc[-1]
    surfaces = [pd.read_csv(run / f"surface_{last:04d}.txt", sep=r"\s+") for run in (cg_run, tmp_path)]
    scale = surfaces[1]["uz_mm"].abs().max()
    assert np.abs(surfaces[0]["uz_mm"] - surfaces[1]["uz_mm"]).max() < 1e-6 * scale
