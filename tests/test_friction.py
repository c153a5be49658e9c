"""Coulomb friction with stick and slip (freefem/include/friction.idp) on Cattaneo's partial
slip of a cylinder (runin.solver_checks.cattaneo): the stick zone against the closed form,
full sliding at Q = mu P, and no sticking node beyond the friction cone; and on Carter's
tractive rolling (runin.solver_checks.carter_run): the creep ratio at a held tangential force;
and in 3D on a sphere (runin.solver_checks.sphere_friction_run): stick, partial slip and sliding
in the same Newton, its slip directions linearised."""
import math
from pathlib import Path

import pandas as pd
import pytest
import yaml
from runin import histories, solver_checks
from runin.models.static_contact import solve as static_contact
from runin.models.static_contact.metrics import friction_metrics
from runin.resolve import resolve
from runin.scenario import ScenarioError

SCENARIO = Path(__file__).resolve().parents[1] / "config" / "scenarios" / "val_cattaneo.yaml"


def test_cattaneo_stick_zone_within_a_node_of_the_closed_form(tmp_path):
    """At 20 elements per half width (the model check runs 40): c/a within one P2 node
    spacing, 1/40, of sqrt(1 - Q/(mu P)) at Q/(mu P) of about 0.3 and 0.7, and c'/a of
    Mindlin-Deresiewicz after Q has fallen from 0.7 mu P to about 0.3 mu P."""
    rows = solver_checks.cattaneo(tmp_path, elements_per_a=20)
    partial = [row for row in rows if row["quantity"].startswith("stick half width")]
    assert len(partial) == 3
    for row in partial:
        assert abs(row["pipeline"] - row["reference"]) <= 1.0 / 40, row
    ratios = [float(row["quantity"].split("= ")[-1]) for row in partial]
    assert abs(ratios[0] - 0.3) < 0.03 and abs(ratios[1] - 0.7) < 0.03 and abs(ratios[2] - 0.3) < 0.05
    steps = pd.read_csv(tmp_path / "steps.tsv", sep="\t")
    loaded = steps.iloc[5:]  # the tangential steps, at the full normal force
    assert ((loaded["force"] - solver_checks.CATTANEO_P).abs() <= 1e-8 * solver_checks.CATTANEO_P).all()
    turn = 5 + solver_checks.CATTANEO_ROWS[-1]  # the step from which the counterface moves back
    assert steps["tangential_force"].iloc[5:turn + 1].is_monotonic_increasing
    assert steps["tangential_force"].iloc[turn:solver_checks.CATTANEO_UNLOADED + 6].is_monotonic_decreasing
    assert steps["stick_dofs"].iloc[5:turn + 1].is_monotonic_decreasing and loaded["stick_dofs"].iloc[-1] == 0
    full = loaded["tangential_force"].iloc[-1] / (solver_checks.CATTANEO_MU * solver_checks.CATTANEO_P)
    assert math.isclose(full, 1.0, rel_tol=1e-9)
    assert (steps["friction_violation"] <= 1e-9).all()


def test_a_sphere_sticks_slips_and_slides_in_3d(tmp_path):
    """A rigid sphere on a 3D half block (nu 0.45, 6 elements per Hertz radius) pressed by P, then
    moved along x: every step converges within 25 Newton iterations (8 to 20 measured: the slip
    direction is linearised), no sticking node leaves the cone, the stick zone shrinks as Q
    grows and is gone at full sliding, where Q comes to mu P as the slip turns to x (the lateral
    slip of the step that starts the sliding leaves Q 6e-5 short, the next step 2e-6)."""
    shifts = [2.35e-4, 6.1e-4, 3e-3, 3.5e-3]
    run = solver_checks.sphere_friction_run(tmp_path, 0.45, 6, shifts)
    P, mu, n = solver_checks.CATTANEO_P, solver_checks.CATTANEO_MU, solver_checks.CATTANEO_LOAD_STEPS
    assert run["iterations"].max() <= 25 and (run["friction_violation"] <= 1e-9).all()
    moved = run.iloc[n:]
    assert ((moved["force"] - P).abs() <= 1e-8 * P).all()
    ratio = moved["tangential_force"] / (mu * P)
    assert ratio.is_monotonic_increasing and 0.25 < ratio.iloc[0] < 0.35 and 0.65 < ratio.iloc[1] < 0.75
    stick = moved["stick_radius_mm"] / moved["hertz_radius_mm"]
    assert stick.is_monotonic_decreasing and 0.0 < stick.iloc[1] < stick.iloc[0] < 1.0
    assert (moved["stick_dofs"].iloc[2:] == 0).all() and abs(ratio.iloc[-1] - 1.0) < 1e-5


def test_tractive_rolling_holds_its_tangential_force_at_carters_creep(tmp_path):
    """Carter's rolling at Q = 0.5 mu P, 10 elements per half width (the model check runs 20):
    every rolling step holds Q to 1e-9 of mu P by the turn of the cylinder, whose creep ratio
    is Carter's within 2 %; the stick zone reaches the leading edge within two node spacings
    (a/20) and its half width is a sqrt(1 - Q/(mu P)) within one."""
    run = solver_checks.carter_run(tmp_path, 0.5, 10)
    steps = pd.read_csv(tmp_path / "steps.tsv", sep="\t")
    rolling = steps[steps["counterface_x_mm"] != steps["counterface_x_mm"].iloc[0]]
    mu_P = solver_checks.CATTANEO_MU * solver_checks.CATTANEO_P
    assert len(rolling) == solver_checks.CARTER_TRACK * solver_checks.CARTER_STEPS_PER_A
    assert (rolling["control"] == 4).all() and ((rolling["tangential_force"] - 0.5 * mu_P).abs() <= 1e-9 * mu_P).all()
    a = solver_checks.cylinder_half_width(run["P"])
    assert run["creep"] == pytest.approx(solver_checks.carter_creep(run["ratio"], a), rel=0.02)
    assert 1.0 - 2.0 / 20 <= run["leading"] <= 1.0 + 1.0 / 20
    assert abs(run["half"] - math.sqrt(1.0 - run["ratio"])) <= 1.0 / 20
    assert (steps["friction_violation"] <= 1e-9).all()


#: The tractive rolling of the scenario tests: an elastic block of Dundurs' beta 0 (nu 0.4995),
#: friction 0.5, one pass over 6 half widths at the quick profile in steps of b/4.
TRACTIVE = {"model": "rolling_contact", "dimension": "plane_strain", "friction": 0.5,
            "geometry": {"kind": "cylinder_on_flat", "radius": "5 mm", "width": "4 mm", "depth": "2 mm"},
            "material": {"E": "200 GPa", "nu": 0.4995}, "motion": {"rolling_half_widths": 6},
            "load": {"normal_force": "100 N/mm", "passes": 1},
            "mesh": {"elements_per_contact": 4, "grading": 0.3}, "solver": {"rolling_step_fraction": 0.25}}


def tractive_run(folder: Path, load: dict, motion: dict):
    """TRACTIVE with `load` and `motion` added, solved and collected: (case, derived, history, metrics)."""
    from runin.models.rolling import solve as rolling
    from runin.models.rolling.metrics import rolling_metrics
    raw = {**TRACTIVE, "load": {**TRACTIVE["load"], **load}, "motion": {**TRACTIVE["motion"], **motion}}
    case, derived = resolve("tractive", raw, "quick")
    rolling.solve(case, derived, folder, folder / "freefem.log")
    history, _, per_pass = rolling.collect(case, derived, folder)
    return case, derived, history, rolling_metrics(case, derived, per_pass)


@pytest.mark.slow
def test_a_rolling_scenario_holds_its_traction_at_carters_creep(tmp_path):
    """TRACTIVE at traction ratio 0.3 through the model's own program and history: every
    rolling step holds Q, the creep ratio of the track's middle half is Carter's within 5 %,
    the lift-off leaves no traction, and no sticking node carries more than mu p."""
    _, derived, history, m = tractive_run(tmp_path, {"traction_ratio": 0.3}, {})
    rolled = history[history["creep_ratio"].notna()]
    assert len(rolled) == 24 and (rolled["tangential_force_N_per_mm"] - 30.0).abs().max() <= 1e-9 * 50.0
    b = derived["hertz_half_width"]
    assert m["creep_ratio"] == pytest.approx(0.5 * b / 5.0 * (1.0 - math.sqrt(1.0 - 0.6)), rel=0.05)
    assert history["tangential_force_N_per_mm"].iloc[-1] == 0.0 and (history["friction_violation"] <= 1e-9).all()


@pytest.mark.slow
def test_a_rolling_scenario_at_a_creep_beyond_carters_slides(tmp_path):
    """TRACTIVE at a prescribed creep ratio of 0.02, four times Carter's at full slip (mu b / R):
    every rolling step rolls at that creep; Q builds as the surface is carried along (by about
    Cattaneo's full-slip shift, three steps here), then the whole contact slides, Q = mu P."""
    _, derived, history, m = tractive_run(tmp_path, {}, {"creep_ratio": 0.02})
    rolled = history[history["creep_ratio"].notna()]
    assert len(rolled) == 24 and (rolled["creep_ratio"] - 0.02).abs().max() <= 1e-9
    assert rolled["tangential_force_N_per_mm"].iloc[:3].is_monotonic_increasing
    assert (rolled["tangential_force_N_per_mm"].iloc[3:] - 50.0).abs().max() <= 1e-6 * 50.0
    assert (rolled["stick_dofs"].iloc[3:] == 0).all() and m["tangential_force_N_per_mm"] == pytest.approx(50.0)


def test_a_static_scenario_takes_a_tangential_force_with_friction(tmp_path):
    """val_cattaneo at the quick profile (20 elements per half width) through the model's own
    solve and history: the tangential force reached exactly, the stick half width within a
    node spacing (b/40) of Cattaneo's, the contact slides nowhere beyond mu p."""
    raw = yaml.safe_load(SCENARIO.read_text())
    raw.pop("sweep")
    raw["load"]["traction_ratio"] = 0.21
    case, derived = resolve("cattaneo", raw, "quick")
    static_contact.solve(case, derived, tmp_path, *static_contact.peak_load(case))
    history = histories.step_history(tmp_path, case["dimension"], friction=True)
    m = friction_metrics(case, derived, history)
    assert m["tangential_force_N_per_mm"] == pytest.approx(21.0, rel=1e-9)
    b = derived["hertz_half_width"]
    assert abs(m["stick_half_width_mm"] - m["cattaneo_stick_half_width_mm"]) <= b / 40
    steps = pd.read_csv(tmp_path / "steps.tsv", sep="\t")
    assert list(steps["control"]) == [1, 3, 2] and (steps["friction_violation"] <= 1e-9).all()


@pytest.mark.slow
def test_a_3d_static_scenario_takes_a_tangential_force_with_friction(tmp_path):
    """val_sphere_on_flat_3d (nu 0.32) with friction 0.3 and Q = 0.15 P at the quick profile,
    through the model's own solve and history: a half block, Q reached exactly, no sticking node
    beyond mu p, a stick radius between 0 and the Hertz radius that shrinks as Q grows, and
    below Mindlin's, which this contact's coupling (Dundurs' beta 0.26) lowers (docs/method.md)."""
    raw = yaml.safe_load((SCENARIO.parent / "val_sphere_on_flat_3d.yaml").read_text())
    raw.pop("sweep", None)
    raw["friction"] = 0.3
    raw["load"]["traction_ratio"] = 0.15
    case, derived = resolve("mindlin", raw, "quick")
    static_contact.solve(case, derived, tmp_path, *static_contact.peak_load(case))
    history = histories.step_history(tmp_path, case["dimension"], friction=True)
    m = friction_metrics(case, derived, history)
    P = case["load"]["normal_force"]
    assert m["tangential_force_N"] == pytest.approx(0.15 * P, rel=1e-9)
    assert 0.0 < m["stick_radius_mm"] < m["mindlin_stick_radius_mm"] < derived["hertz_radius"]
    steps = pd.read_csv(tmp_path / "steps.tsv", sep="\t")
    loaded = history[history["tangential_force_N"] > 0.0]
    assert (steps["control"] == 3).sum() == case["solver"]["load_steps"] and loaded["stick_radius_mm"].is_monotonic_decreasing
    assert (steps["friction_violation"] <= 1e-9).all()
    assert (histories.read_surface_3d(tmp_path / "surface_0001.txt")["x_mm"] < 0.0).any()  # the half block


def test_friction_keys_are_refused_where_they_do_not_apply():
    raw = yaml.safe_load(SCENARIO.read_text())
    raw.pop("sweep")
    with pytest.raises(ScenarioError, match="beyond it the contact slides"):
        resolve("gross", {**raw, "load": {"normal_force": "100 N/mm", "traction_ratio": 0.3}})
    with pytest.raises(ScenarioError, match="with friction"):
        resolve("none", {key: value for key, value in raw.items() if key != "friction"})
    with pytest.raises(ScenarioError, match="needs load.normal_force"):
        resolve("ratio", {**raw, "load": {"interference": "1 um", "traction_ratio": 0.1}})
    axi = {**raw, "dimension": "axisymmetric", "geometry": {"kind": "sphere_on_flat", "radius": "5 mm"},
           "load": {"normal_force": "10 N"}}
    with pytest.raises(ScenarioError, match="axisymmetric"):
        resolve("axi", axi)
    pin = {**axi, "dimension": "3d", "geometry": {"kind": "pin_on_flat", "radius": "5 mm"},
           "load": {"normal_force": "10 N", "traction_ratio": 0.1}}
    with pytest.raises(ScenarioError, match="presses a sphere_on_flat"):
        resolve("pin", pin)
    ball = {"model": "rolling_contact", "dimension": "3d", "friction": 0.3,
            "geometry": {"kind": "sphere_on_flat", "radius": "5 mm"}, "material": {"E": "200 GPa", "nu": 0.3},
            "load": {"normal_force": "10 N"}, "motion": {"rolling_distance": "0.5 mm"}}
    with pytest.raises(ScenarioError, match="rolls a cylinder in plane_strain"):
        resolve("ball", ball)
    with pytest.raises(ScenarioError, match="prescribed creep ratio or tangential force"):
        resolve("creep", {**{k: v for k, v in TRACTIVE.items() if k != "friction"},
                          "motion": {**TRACTIVE["motion"], "creep_ratio": 0.01}})
