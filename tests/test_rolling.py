"""Rolling contact through the workflow (user_rolling: runin.checks.johnson_case at
p0 = 3.6 k, between first yield and shakedown), and the rough block of ch3_rolling_rough2d
(its mesh, the thesis' trends on a coarsened run: rough_rolling2d_results, and the cutback
of a step whose active set cycles).
Johnson's three regimes are model checks (tests/test_model_checks.py)."""
import numpy as np
import pandas as pd
import pytest
import yaml
from runin import histories
from runin import scenario as scn
from runin.resolve import load_resolved, resolve


def test_pipeline_writes_the_rolling_results(quick_results):
    metrics = quick_results.metrics("user_rolling")
    assert len(metrics["passes"]) == 3 and metrics["running_in_end"] == 2
    profiles = pd.read_csv(quick_results.path("user_rolling", "profiles.csv"))
    assert set(profiles["pass"]) == {0, 1, 2, 3} and set(profiles["loaded"]) == {True, False}
    passes = pd.DataFrame(metrics["passes"])
    assert passes["profile_change_from_fresh_rms_um"].iloc[-1] >= passes["profile_change_rms_um"].iloc[0] * 0.99
    assert metrics["fresh_Ra_um"] == pytest.approx(0.0, abs=1e-9) and (passes["Ra_um"] >= 0).all()
    assert quick_results.path("user_rolling", "rolling.png").exists()
    # The reported step: the scenario's fraction of the contact half width, and the
    # counterface's move between the rolling steps of the history.
    case = load_resolved(quick_results.path("user_rolling", "resolved.yaml"))[1]
    assert metrics["rolling_step_to_contact_half_width"] == pytest.approx(case["solver"]["rolling_step_fraction"])
    history = pd.read_csv(quick_results.path("user_rolling", "history.csv"))
    moves = history.groupby("pass")["counterface_x_mm"].diff().abs()
    assert moves[moves > 0].median() == pytest.approx(metrics["rolling_step_mm"], rel=1e-9)
    # The middle half's first and last quarters: the residual sinking of the saved profiles there.
    fresh = profiles[profiles["pass"] == 0].set_index("x_mm")["z_um"]
    last = profiles[(profiles["pass"] == 3) & ~profiles["loaded"]].set_index("x_mm")["z_um"]
    sinking = fresh - last
    quarter = 0.25 * (sinking.index.max() - sinking.index.min())
    for key, part in (("residual_depth_first_quarter_um", sinking[sinking.index <= sinking.index.min() + quarter]),
                      ("residual_depth_last_quarter_um", sinking[sinking.index >= sinking.index.max() - quarter])):
        assert passes[key].iloc[-1] == pytest.approx(part.mean(), rel=0.05) and part.mean() > 0


@pytest.mark.parametrize("ratio", [1, 9])
def test_the_rough_block_has_its_asperity_rows_and_elements_that_resolve_one_asperity(ratio):
    """ch3_rolling_rough2d: cylindrical asperities (R_as 0.24 mm, 0.2 mm high, pitch 0.5 mm)
    with a summit at the track middle and the summit plane at y = 0; elements a sixth (quick)
    of the contact of one asperity, 0.7 sqrt(2 R' omega) with 1/R' = 1/R + 1/R_as."""
    raw = yaml.safe_load((scn.ROOT / "config" / "scenarios" / "ch3_rolling_rough2d.yaml").read_text())
    raw.pop("sweep")
    raw["load"]["interference_ratio"] = ratio
    case, derived = resolve("rough", raw, "quick")
    x, z = derived["body_profile"]
    assert z.max() == pytest.approx(0.0, abs=1e-15) and z.min() == pytest.approx(-0.2, abs=1e-12)
    summits = x[np.flatnonzero((z[1:-1] > z[:-2]) & (z[1:-1] >= z[2:])) + 1]
    assert np.min(np.abs(summits)) < 1e-9 and np.diff(summits) == pytest.approx(0.5, abs=2 * np.median(np.diff(x)))
    r_eff = 1 / (1 / 4.76 + 1 / 0.24)
    contact = 0.7 * np.sqrt(2 * r_eff * case["load"]["interference"])
    assert derived["contact_size_estimate"] == pytest.approx(contact, rel=1e-12)
    assert case["mesh"]["contact_size"] == pytest.approx(contact / 6, rel=1e-12)


def test_the_rough_rows_run_in_as_the_thesis_shows(rough_rolling2d_results):
    """ch3_rolling_rough2d, three passes over the asperity at the track middle (thesis section
    3.4, Fig. 3.20-3.27), measured on the middle half of the track: most of the change
    happens in pass 1 (over 70 % of the three passes' rms profile change), omega* = 9
    flattens the summit (it sinks more than the profile's mean, and Ra falls by over a
    third), and omega* = 1 changes the profile by under 5 % of what omega* = 9 does."""
    results = rough_rolling2d_results
    light, heavy = (pd.DataFrame(results.metrics(name)["passes"]) for name in ("rough2d_light", "rough2d_heavy"))
    for passes in (light, heavy):
        assert passes["profile_change_rms_um"].iloc[0] > 0.7 * passes["profile_change_rms_um"].sum()
    change = {name: p["profile_change_from_fresh_rms_um"].iloc[-1] for name, p in (("light", light), ("heavy", heavy))}
    assert 0 < change["light"] < 0.05 * change["heavy"]
    assert heavy["Ra_um"].iloc[-1] < (2 / 3) * results.metrics("rough2d_heavy")["fresh_Ra_um"]
    profiles = pd.read_csv(results.path("rough2d_heavy", "profiles.csv"))
    fresh = profiles[profiles["pass"] == 0].set_index("x_mm")["z_um"]
    last = profiles[(profiles["pass"] == 3) & ~profiles["loaded"]].set_index("x_mm")["z_um"]
    sinking = (fresh - last).dropna()
    summit = sinking.index[np.argmin(np.abs(sinking.index))]  # the summit sits at x = 0
    assert sinking[summit] > 1.5 * sinking.mean() > 0


def test_force_controlled_rolling_keeps_its_translated_starts(tmp_path):
    """ch3_rolling_smooth's hardening aluminium rolled at a prescribed 350 N/mm in steps of
    half a contact half width (4 elements per half width) on the thesis' 20 mm block without
    a lead-in: every step of the pass ends at the prescribed force, and no translated start
    (newton.idp) is abandoned. From the translated state alone the second rolling step cycled
    in its active set and was solved again untranslated; the compliance correction of the
    translated state closes the contact gaps that made it cycle."""
    from runin.models.rolling import solve as rolling
    from runin.studies import THESIS_BLOCK
    raw = yaml.safe_load((scn.ROOT / "config" / "scenarios" / "ch3_rolling_smooth.yaml").read_text())
    raw.pop("sweep")
    raw.pop("quick")  # this test's own mesh and step
    raw.update(THESIS_BLOCK)
    raw["load"] = {"normal_force": "350 N/mm", "passes": 1}
    raw["mesh"] = {"elements_per_contact": 4}
    raw["solver"] = {"rolling_step_fraction": 0.5}
    case, derived = resolve("force_rolling", raw, "quick")
    case["motion"]["rolling_distance"] = 6.0 * derived["contact_size_estimate"]
    rolling.solve(case, derived, tmp_path, tmp_path / "freefem.log")
    steps = pd.read_csv(tmp_path / "steps.tsv", sep="\t")
    loaded = steps[steps["control"] == 1]
    assert len(steps) == len(rolling.program(case, derived))
    rolled = loaded[loaded["counterface_x_mm"] != loaded["counterface_x_mm"].iloc[0]]
    assert len(rolled) >= 12 and np.abs(rolled["force"] / 350.0 - 1.0).max() < 1e-8
    profile = histories.read_solver_profile(tmp_path)
    assert int(profile["translated_starts_abandoned"]) == 0


def _roll_rough_row(fraction: float, folder) -> tuple[dict, int]:
    """ch3_rolling_rough2d at omega* = 9 on 3 elements per asperity contact, one pass in steps
    of `fraction` contact half widths, in `folder`: the pass's metrics, the steps cut back."""
    from runin.models.rolling import solve as rolling
    raw = yaml.safe_load((scn.ROOT / "config" / "scenarios" / "ch3_rolling_rough2d.yaml").read_text())
    raw.pop("sweep")
    raw["load"].update(interference_ratio=9, passes=1)
    raw.update(mesh={"elements_per_contact": 3}, solver={"rolling_step_fraction": fraction})
    case, derived = resolve("rough_cutback", raw, "quick")
    rolling.solve(case, derived, folder, folder / "freefem.log")
    profile = histories.read_solver_profile(folder)
    return rolling.collect(case, derived, folder)[2]["passes"][0], int(profile["cut_back_steps"])


def test_a_step_whose_active_set_cycles_is_cut_back_to_the_result_of_a_finer_step(tmp_path):
    """ch3_rolling_rough2d at omega* = 9 on 3 elements per asperity contact, one pass: in
    steps of half a contact half width the active set of one step cycles as the contact
    jumps between asperities (no convergence within 60 iterations); the program solves that
    step in two substeps (program.idp, cutBack) and the pass ends as it does in steps of a
    quarter, which need no cutback: the same residual depth and profile change."""
    from concurrent.futures import ProcessPoolExecutor
    fractions = (0.5, 0.25)
    with ProcessPoolExecutor(max_workers=2) as pool:  # one FreeFEM run per core
        (coarse, cut_coarse), (fine, cut_fine) = pool.map(_roll_rough_row, fractions,
                                                          [tmp_path / str(f) for f in fractions])
    assert (cut_coarse, cut_fine) == (1, 0)
    for key in ("residual_depth_um", "profile_change_from_fresh_rms_um"):
        assert coarse[key] == pytest.approx(fine[key], rel=0.005)


def _smooth(**motion) -> tuple[dict, dict]:
    """ch3_rolling_smooth at omega* = 9, one pass over its 15 mm track, with `motion` added."""
    raw = yaml.safe_load((scn.ROOT / "config" / "scenarios" / "ch3_rolling_smooth.yaml").read_text())
    raw.pop("sweep")
    raw["load"].update(interference_ratio=9, passes=1)
    raw["motion"] = {"rolling_distance": "15 mm", **motion}
    return resolve("lead_in", raw, "quick")


def test_a_lead_in_starts_each_pass_before_the_track_on_the_track_steps():
    """The lead-in (whole rolling steps, rounded up) moves where the pass starts; the track's
    own steps, its middle and the windows its metrics read stay where they are without one."""
    from runin.models.rolling import solve as rolling
    plain, derived = _smooth()
    led, _ = _smooth(lead_in_half_widths=15)
    b, (x0, x1, dx) = derived["contact_size_estimate"], rolling.track(plain, derived)
    assert plain["motion"]["lead_in_distance"] == 0.0 and rolling.track(led, derived) == (x0, x1, dx)
    lead = x0 - rolling.rolled_from(led, derived)
    assert 15 * b <= lead < 15 * b + dx and lead / dx == pytest.approx(round(lead / dx), abs=1e-9)
    start = [step.x for step in rolling.program(led, derived)]
    assert start[0] == pytest.approx(x0 - lead) and start[-1] == x1
    positions, middle = rolling.rolled_positions(plain, derived)
    led_positions, led_middle = rolling.rolled_positions(led, derived)
    assert led_positions[led_middle] == pytest.approx(positions[middle], abs=1e-9)
    assert np.allclose(led_positions[-len(positions):], positions, atol=1e-9)


def test_a_lead_in_that_leaves_no_room_on_the_block_is_refused_naming_the_key():
    raw = yaml.safe_load((scn.ROOT / "config" / "scenarios" / "ch3_rolling_smooth.yaml").read_text())
    raw.pop("sweep")
    raw["load"].update(interference_ratio=9)
    raw["geometry"]["width"] = "20 mm"
    raw["motion"]["lead_in_half_widths"] = 15
    with pytest.raises(scn.ScenarioError) as error:
        resolve("lead_in", raw, "quick")
    assert error.value.key == "motion.rolling_distance" and "lead-in" in str(error.value)
    raw["motion"]["lead_in_distance"] = "1 mm"
    with pytest.raises(scn.ScenarioError) as error:
        resolve("lead_in", raw, "quick")
    assert error.value.key == "motion.lead_in_half_widths"
