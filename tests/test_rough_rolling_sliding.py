"""The rough ball's rolling-sliding wear on asperity level (thesis section 5.3): Archard's
global balance, the Tamaas cross-check, the thesis' asperity trends, increment halving."""
import math

import numpy as np
import pandas as pd
import pytest
from conftest import rough_ball
from runin import bem
from runin import scenario as scn
from runin.models.rough_rolling_sliding import loop as rough
from runin.resolve import load_resolved, resolve
from runin.wear import Compliance

CASE = "ch5_rough_artificial"


def fresh_loop(results):
    """The fresh ball's loop on the compliance of the run's first block."""
    _, case, derived = load_resolved(results.path(CASE, "resolved.yaml"))
    block = results.path(CASE, "work/wear/block_01/fe/compliance.npz")
    comp = Compliance(**dict(np.load(block)))
    loop = rough.loop_of(case, derived, rough.fe_nodes(comp, case["mesh"]["contact_size"]))
    return case, derived, comp, loop


def test_a_revolution_wears_the_volume_of_archards_law(rough_rolling_sliding_results):
    """Over one pitch of the circumference the ball loses k_D F slip pitch per revolution
    (Archard: volume = k_D F times the sliding distance, slip times the rolled length): the
    sweep's sum over phases, its factor h and the mirrored rows' widths, on the FE
    compliance; and the pipeline's first wear rate is this sweep's."""
    case, derived, comp, loop = fresh_loop(rough_rolling_sliding_results)
    _, per_rev, _ = loop.sweep(rough.fe_solver(comp, loop.load), np.zeros((loop.m, loop.n_rows)), [None] * loop.m)
    h = loop.nodes.spacing
    widths = np.where(np.arange(loop.n_rows) == 0, h, 2.0 * h)  # row 0 and its mirror-paired rows
    volume = float((per_rev * h * widths[None, :]).sum())
    expected = case["wear"]["specific_wear_rate"] * loop.load * derived["slip"] * case["roughness"]["pitch"]
    assert volume == pytest.approx(expected, rel=1e-9)
    history = pd.read_csv(rough_rolling_sliding_results.path(CASE, "history.csv"))
    assert history["wear_rate_um_per_rev"].iloc[0] == pytest.approx(1e3 * per_rev.max(), rel=1e-9)


def test_the_sweep_wears_the_body_point_under_the_pressure():
    """A stub contact that loads one grid node at one phase only: the wear lands on the ball's
    point there, column (ix - j) mod m of the cell, as k_D slip h p (x = xi + j h)."""
    m, rows, ix0, j0, p0 = 6, 3, 3, 2, 100.0
    ix, row = (a.ravel() for a in np.meshgrid(np.arange(-9, 10), np.arange(rows), indexing="ij"))
    nodes = rough.Nodes(ix, row, 0.02 * row.astype(float), np.ones(ix.size), 0.02, mirrored=False)
    loop = rough.Loop(nodes, rough.Lattice(0.05, 0.025, 0.12), np.zeros(ix.size), 1.0, 1e-8, 0.1, 1e5)
    calls = []
    def stub(gap, active):
        p = np.zeros(ix.size)
        if len(calls) == j0:
            p[(ix == ix0) & (row == 1)] = p0
        calls.append(gap)
        return rough.Phase(p, p, p > 0, 0.0)
    _, per_rev, path = loop.sweep(stub, np.zeros((m, rows)), [None] * m)
    expected = np.zeros((m, rows))
    expected[(ix0 - j0) % m, 1] = 1e-8 * 0.1 * 0.02 * p0
    assert np.array_equal(per_rev, expected) and path.sum() == pytest.approx(0.02)
    summits = [np.flatnonzero((gap == gap.min()) & (row == 0)) for gap in calls]
    assert all(set(ix[s] % m) == {j} for j, s in enumerate(summits))  # the lattice moves by h a phase


def test_the_fe_block_solve_matches_the_compliance_solve(rough_rolling_sliding_results):
    m = rough_rolling_sliding_results.metrics(CASE)
    assert m["fe_start_max_pressure_change"] < 1e-6  # FreeFEM's height map is the loop's gap
    assert m["blocks"] == 4 and m["phases_per_revolution"] == 6


def test_tamaas_agrees_on_the_wear_and_ra(rough_rolling_sliding_results):
    m = rough_rolling_sliding_results.metrics(CASE)
    assert abs(m["bem_wear_depth_difference"]) < 0.03
    assert abs(m["bem_Ra_difference"]) < 0.03
    for number in (1, 4):
        asperity = m[f"asperity_{number}"]
        assert asperity["wear_depth_um"] == pytest.approx(asperity["bem_wear_depth_um"], rel=0.03)


def test_the_asperities_wear_flat_and_share_the_load_as_in_the_thesis(rough_rolling_sliding_results):
    """Fig. 5.20-5.21: asperities 1-3 (the centre row) wear most; their pressure falls; Ra falls."""
    m = rough_rolling_sliding_results.metrics(CASE)
    one, four = m["asperity_1"], m["asperity_4"]
    assert one["wear_depth_um"] > four["wear_depth_um"] > 0.0
    assert one["mean_pressure_MPa"] < 0.8 * one["initial_mean_pressure_MPa"]
    assert four["normal_force_N"] > 1.05 * four["initial_normal_force_N"]  # the row beside takes load
    assert m["Ra_um"] < 0.95 * m["initial_Ra_um"]
    assert m["running_in_end"] is not None
    table = pd.read_csv(rough_rolling_sliding_results.path(CASE, "asperities.csv"))
    assert {1, 2, 3, 4, 5} <= set(table[table["step"] == 0]["asperity"])
    profiles = pd.read_csv(rough_rolling_sliding_results.path(CASE, "profiles.csv"))
    summit = profiles[(profiles["x_mm"] == 0.0) & (profiles["y_mm"] == 0.0)].sort_values("revolutions")
    assert summit["z_um"].iloc[-1] == pytest.approx(-m["wear_depth_um"], rel=1e-9)


def test_halving_the_increments_changes_the_wear_by_under_1_percent(rough_rolling_sliding_results):
    coarse = rough_rolling_sliding_results.metrics(CASE)
    fine = rough_rolling_sliding_results.metrics("rough_half_steps")
    assert fine["increments"] > 1.7 * coarse["increments"]
    assert fine["wear_depth_um"] == pytest.approx(coarse["wear_depth_um"], rel=0.01)
    assert fine["asperity_4"]["wear_depth_um"] == pytest.approx(coarse["asperity_4"]["wear_depth_um"], rel=0.01)


def test_a_rough_ball_needs_spherical_asperities():
    raw = rough_ball(**{"roughness.shape": "cylindrical"})
    with pytest.raises(scn.ScenarioError, match="roughness.*spherical"):
        resolve("rough_ridges", raw, "quick")



def test_a_fresh_summit_is_hertzian_at_its_own_load():
    """Asperity 1 of the fresh ball, one phase-0 solve on Tamaas' grid of 24 points per pitch
    (5 um): its largest pressure and its contact area against Hertz for the summit's
    curvatures at the load it carries (the other asperities change its load, not its shape).
    The area counts whole grid cells, about half a cell too many round its edge."""
    raw = rough_ball(**{"mesh.elements_per_pitch": 24})
    case, derived = resolve("fine_summits", raw, "full")
    loop, solve = bem.rough_model(case, derived)
    fresh = np.zeros((loop.m, loop.n_rows))
    table = rough.asperity_table(loop, solve(loop.gap(0, fresh), None), fresh)
    summit = table[table["asperity"] == 1].iloc[0]
    hertz = rough.summit_hertz(case, derived, summit["normal_force_N"])
    assert summit["max_pressure_MPa"] == pytest.approx(hertz.max_pressure, rel=0.03)
    area = math.pi * hertz.semi_axis_x * hertz.semi_axis_y
    assert area < summit["contact_area_mm2"] < 1.10 * area
