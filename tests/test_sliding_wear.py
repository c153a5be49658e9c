"""The FE sliding wear loop (thesis Fig. 4.1): blocks, increment control, the worn-pin asymptote."""
import json

import numpy as np
import pandas as pd
import pytest
from runin import wear

PIN = "ch4_pin_hegadekatte"


def test_the_pin_meets_the_published_tolerances_of_its_rows(pin_results):
    """The fresh pin's Hertz p0, the worn-pin asymptote's depth and mean pressure, the 3D
    pin's von Mises stress down the axis and the stable integration's bound, at the
    tolerances docs/validation.md publishes for the full profile (tests/test_validation_rows.py):
    the quick profile meets them too."""
    pin_results.assert_rows_pass(PIN, 5)


def test_the_fresh_pin_is_hertzian(pin_results):
    m = pin_results.metrics(PIN)
    assert m["initial_contact_radius_mm"] == pytest.approx(m["hertz_contact_radius_mm"], rel=0.03)


def test_worn_far_beyond_its_elastic_approach_the_pin_follows_the_asymptote(pin_results):
    """Worn well past its elastic approach, the pin meets h^2 = k_D F s / (pi R) and
    F / (2 pi R h) (eq. 2.10; the table's rows) and wears as the GIWM does."""
    m = pin_results.metrics(PIN)
    assert m["wear_to_elastic_approach"] > 8
    assert abs(m["giwm_wear_depth_difference"]) < 0.05


def test_the_pressure_starts_hertzian_and_flattens(pin_results):
    history = pd.read_csv(pin_results.path(PIN, "history.csv"))
    first, last = history.iloc[0], history.iloc[-1]
    assert first["max_pressure_MPa"] / first["mean_pressure_MPa"] == pytest.approx(1.5, rel=0.05)  # Hertz: 3/2
    assert last["max_pressure_MPa"] / last["mean_pressure_MPa"] < 1.1
    assert (np.diff(history["wear_depth_um"]) >= 0).all() and history["wear_depth_um"].iloc[0] == 0


def test_remeshing_moves_the_pressure_little_and_keeps_the_mesh_sound(pin_results):
    m = pin_results.metrics(PIN)
    assert m["remesh_max_pressure_change"] < 0.03
    assert m["mesh_min_quality"] > 0.3
    assert m["blocks"] == 8 and m["increments"] > 1000


def test_halving_the_increments_changes_the_wear_by_under_1_percent(pin_results):
    coarse, fine = pin_results.metrics(PIN), pin_results.metrics("wear_half_steps")
    assert fine["increments"] > 1.8 * coarse["increments"]
    assert fine["wear_depth_um"] == pytest.approx(coarse["wear_depth_um"], rel=0.01)
    assert fine["mean_pressure_MPa"] == pytest.approx(coarse["mean_pressure_MPa"], rel=0.02)


def test_each_block_reads_only_the_previous_one(pin_results):
    blocks = sorted((pin_results.folder / PIN / "work" / "wear").glob("block_*"))
    assert len(blocks) == 8
    distances = [json.loads((b / "state.json").read_text())["sliding_distance_mm"] for b in blocks]
    assert distances == sorted(distances) and distances[-1] == pytest.approx(1e6)
    assert all((b / "fe" / "field_0001.vtu").exists() for b in blocks)


def test_beyond_the_stability_bound_the_pressure_turns_into_a_checkerboard(pin_results):
    """The same block with 8 times the stable increment: node-to-node pressure oscillation."""
    block = pin_results.folder / PIN / "work" / "wear" / "block_03"
    comp = wear.Compliance.read(block / "fe" / "compliance.txt")
    before = np.interp(comp.x, *pd.read_csv(block.parent / "block_02" / "worn.csv").to_numpy().T, right=0.0)
    args = (comp, before, 0.2, 13.5e-12, 15625.0, 31250.0, 1.03e-4)
    stable = wear.run_block(*args, wear.WearControl(0.5, 1.0), 0)[0]
    unstable = wear.run_block(*args, wear.WearControl(4.0, 1.0), 0)[0]
    assert stable["pressure_jump_ratio"].iloc[1:].max() < 0.10
    assert unstable["pressure_jump_ratio"].max() > 0.5


def test_friction_raises_and_lifts_the_stresses_of_the_pin_and_barely_moves_its_pressure(pin_results):
    """mu = 0.45 on the fresh pin in 3D: the von Mises maximum grows and leaves the
    depth of the Hertz maximum for the surface, the trailing edge turns strongly tensile
    (Hamilton 1983: 0.17 p0 without friction, 0.92 p0 with it); the pressure keeps its
    maximum within the Dundurs coupling of one elastic body and shifts a little along x."""
    f = pin_results.metrics(PIN)["friction"]
    table = pd.read_csv(pin_results.path(PIN, "friction.csv")).set_index("friction_coefficient")
    assert f["applied"] and list(table.index) == [0.0, 0.45]
    assert table.loc[0.45, "normal_force_N"] == pytest.approx(table.loc[0.0, "normal_force_N"], rel=1e-9)
    assert f["max_von_mises_change"] > 0.15
    depth = f["axis_max_von_mises_depth_to_a"]
    assert depth["with_friction"] < 0.5 * depth["frictionless"]
    assert table.loc[0.45, "trailing_edge_sigma_xx_MPa"] > 1.8 * table.loc[0.0, "trailing_edge_sigma_xx_MPa"]
    assert abs(f["max_pressure_change"]) < f["dundurs_beta_equivalent_body"] * f["friction_coefficient"] / 2
    assert -0.15 < f["pressure_centroid_shift_to_a"] < 0.0
    rates = f["initial_max_wear_rate_um_per_m"]
    assert rates["with_friction"] / rates["frictionless"] - 1 == pytest.approx(f["max_pressure_change"], abs=1e-12)


def test_the_frictionless_3d_pin_follows_hertz_down_the_axis(pin_results):
    """Von Mises stress below the centre of the fresh pin (3D, 12 elements per contact radius
    at every profile) against Johnson (1985) eq. 3.46: the maximum is a row of the validation
    table (test_the_pin_meets_the_published_tolerances_of_its_rows), its depth within 0.05 a."""
    f = pin_results.metrics(PIN)["friction"]
    assert f["axis_max_von_mises_depth_to_a"]["frictionless"] == pytest.approx(
        f["hertz_axis_max_von_mises_depth_to_a"], abs=0.05)
