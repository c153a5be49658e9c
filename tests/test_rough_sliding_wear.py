"""The rough pin's sliding wear on asperity level (thesis section 4.3): Archard's balance, the
fresh summit against Hertz, neighbours entering where the gap closes, increment halving,
the measured-like tip, the asperity labels, refused inputs."""
import numpy as np
import pandas as pd
import pytest
from conftest import rough_pin
from runin import scenario as scn
from runin.models.rough_sliding_wear import loop as rough
from runin.resolve import load_resolved, resolve

PINS = ("ch4_rough_pin_artificial", "ch4_rough_pin_real", "rough_pin_half_steps", "rough_pin_fine_summit")


def test_the_worn_tip_holds_the_volume_of_archards_law(rough_pin_results):
    """The worn tip written by the last block, integrated over the grid (trapezoid rule),
    holds k_D F s (thesis eq. 4.1): the wear lands on the nodes whose pressure made it, with
    their areas; and the FE solve at each block start gives the compliance solve's pressure."""
    for name in PINS:
        _, case, _ = load_resolved(rough_pin_results.path(name, "resolved.yaml"))
        metrics = rough_pin_results.metrics(name)
        worn = pd.read_csv(sorted(rough_pin_results.path(name, "work/wear").glob("block_*/worn.csv"))[-1])
        h = case["mesh"]["contact_size"]
        n = int(round(np.sqrt(len(worn))))
        edge = np.where((np.arange(n) == 0) | (np.arange(n) == n - 1), 0.5, 1.0)
        weights = h * h * np.outer(edge, edge).ravel()
        volume = float(weights @ (1e-3 * worn["wear_um"].to_numpy()))
        expected = case["wear"]["specific_wear_rate"] * case["load"]["normal_force"] * 1e3 * metrics["sliding_distance_m"]
        assert volume == pytest.approx(expected, rel=1e-9), name
        assert metrics["fe_start_max_pressure_change"] < 1e-6, name


def test_tamaas_wears_the_same_tip_alike(rough_pin_results):
    """The same tip, wear law and increments on Tamaas' half-space at the full profile's
    spacing, half the quick FE grid's: the final wear within 5 % (measured +2.0 % and -3.7 %),
    and every asperity the FE loop enters enters Tamaas' too, on the same summit. The quick
    grid's entries come later than Tamaas' (5.97 against 4.75 m, 2.63 against 1.15 m):
    summits two spacings wide wear slower there."""
    for name in ("ch4_rough_pin_artificial", "ch4_rough_pin_real"):
        metrics = rough_pin_results.metrics(name)
        assert abs(metrics["bem_wear_depth_difference"]) < 0.05, name
        for entry in metrics["asperities"]:
            assert entry["bem_entered_at_m"] is not None, (name, entry["asperity"])
            assert entry["bem_entered_at_m"] <= entry["entered_at_m"] + 1e-9, (name, entry)


def test_the_fresh_summit_carries_the_hertz_contact(rough_pin_results):
    """Alone in contact, the summit at the apex is a Hertz contact of 1/R' = 1/R + 1/R_as
    (measured at 40 spacings per pitch: mean pressure on nodal areas +0.65 %, largest nodal
    pressure +5.7 %, approach -4.7 % (P1 elements over a contact of four spacings' radius);
    Tamaas' largest pressure on the same grid -0.49 %)."""
    metrics = rough_pin_results.metrics("rough_pin_fine_summit")
    hertz = metrics["summit_hertz"]
    assert metrics["initial_asperities_in_contact"] == 1
    assert abs(hertz["mean_pressure_difference"]) < 0.02
    assert abs(hertz["max_pressure_difference"]) < 0.08
    assert abs(hertz["approach_difference"]) < 0.07
    assert abs(hertz["bem_max_pressure_difference"]) < 0.02


def test_the_neighbours_enter_when_the_centre_has_worn_down_to_them(rough_pin_results):
    """The four caps next to the centre one lie pitch^2 / (2 R) lower on the sphere: they
    enter the contact, together, in the increment where the approach (interference plus the
    centre's wear) passes that plus the sinking of the flat's surface under them due to the
    centre's load (a point load's F / (pi E* r), 2.4 % of it; measured: the step before
    0.75 % below, the entry 0.22 % below); the centre cap carries less from then on."""
    _, case, derived = load_resolved(rough_pin_results.path("ch4_rough_pin_artificial", "resolved.yaml"))
    history = pd.read_csv(rough_pin_results.path("ch4_rough_pin_artificial", "history.csv"))
    asperities = pd.read_csv(rough_pin_results.path("ch4_rough_pin_artificial", "asperities.csv"))
    pitch, R, F = case["roughness"]["pitch"], case["geometry"]["radius"], case["load"]["normal_force"]
    level = pitch**2 / (2.0 * R) + F / (np.pi * derived["contact_modulus"] * pitch)
    approach = 1e-3 * (history["interference_um"] + history["wear_depth_um"])
    entry = int(np.flatnonzero(history["asperities_entered"].to_numpy() > 1)[0])
    assert approach[entry - 1] < level * 1.01 and approach[entry] > level * 0.99
    assert int(history["asperities_entered"].iloc[-1]) == 5
    entered = asperities.groupby("asperity")["sliding_distance_m"].min()
    assert entered.loc[2:5].max() - entered.loc[2:5].min() <= entered.loc[2:5].min() * 0.15
    centre = asperities[asperities["asperity"] == 1]
    assert centre["normal_force_N"].iloc[-1] < 0.6 * F


def test_halving_the_increments_changes_the_wear_by_under_one_percent(rough_pin_results):
    base = rough_pin_results.metrics("ch4_rough_pin_artificial")
    half = rough_pin_results.metrics("rough_pin_half_steps")
    assert half["increments"] > 1.8 * base["increments"]
    assert half["wear_depth_um"] == pytest.approx(base["wear_depth_um"], rel=0.01)


def test_the_measured_like_tip_flattens(rough_pin_results):
    """Asperities enter the contact as the highest wear, Ra falls and the pressure on the
    real contact area falls."""
    metrics = rough_pin_results.metrics("ch4_rough_pin_real")
    assert metrics["asperities_entered"] > metrics["initial_asperities_in_contact"]
    assert metrics["Ra_um"] < metrics["initial_Ra_um"]
    assert metrics["mean_pressure_MPa"] < 0.5 * metrics["initial_mean_pressure_MPa"]


def test_the_ascent_finds_each_cap_and_leaves_the_base_out():
    """Two caps on a flat base: every node of a cap leads to its summit, the base to none."""
    x = np.linspace(-1.0, 1.0, 41)
    z = np.maximum(0.2 - (x[:, None] + 0.5) ** 2 - x[None, :] ** 2, 0.0)
    z += np.maximum(0.2 - (x[:, None] - 0.5) ** 2 - x[None, :] ** 2, 0.0)
    labels = rough.summit_labels(z, 1e-12).reshape(z.shape)
    left, right = np.ravel_multi_index((10, 20), z.shape), np.ravel_multi_index((30, 20), z.shape)
    assert set(np.unique(labels)) == {-1, left, right}
    cap = z > 1e-12
    assert np.all(labels[cap & (x[:, None] < 0)] == left) and np.all(labels[~cap] == -1)


def test_the_ascent_splits_two_joined_summits_at_their_saddle():
    """Two overlapping Gaussian bumps, one higher, joined by a saddle: the nodes on each side
    of the saddle line lead to their own summit, and no node to a third."""
    x = np.linspace(-1.0, 1.0, 81)
    X, Y = np.meshgrid(x, x, indexing="ij")
    z = np.exp(-((X + 0.35) ** 2 + Y**2) / 0.08) + 0.8 * np.exp(-((X - 0.35) ** 2 + (Y - 0.1) ** 2) / 0.08)
    labels = rough.summit_labels(z, None).reshape(z.shape)
    high, low = np.unravel_index(np.argmax(np.where(X < 0, z, -1)), z.shape), np.unravel_index(
        np.argmax(np.where(X > 0, z, -1)), z.shape)
    assert set(np.unique(labels)) == {np.ravel_multi_index(high, z.shape), np.ravel_multi_index(low, z.shape)}
    saddle = high[0] + np.argmin(z[high[0]:low[0], 45])  # the lowest point between them, along x at y = 0.125
    assert np.all(labels[high[0]:saddle - 1, 45] == np.ravel_multi_index(high, z.shape))
    assert np.all(labels[saddle + 2:low[0] + 1, 45] == np.ravel_multi_index(low, z.shape))


def test_a_rough_pin_refuses_what_it_cannot_model(tmp_path):
    """A plastic rough pin, a height map file and contradicting cap sizes stop with the key."""
    with pytest.raises(scn.ScenarioError, match="material.yield_stress"):
        resolve("p", rough_pin(**{"material.yield_stress": "1 GPa"}), "quick")
    grid = tmp_path / "tip.txt"
    grid.write_text("0 1 0\n1 2 1\n0 1 0\n")
    with pytest.raises(scn.ScenarioError, match="roughness.kind"):
        resolve("p", rough_pin(roughness={"kind": "file", "path": str(grid), "spacing": "1 um"}), "quick")
    with pytest.raises(scn.ScenarioError, match="roughness.edge_spacing"):
        resolve("p", rough_pin(**{"roughness.pitch": "40 um"}), "quick")
    with pytest.raises(scn.ScenarioError, match="no cap height"):
        resolve("p", rough_pin(**{"roughness.Ra": "50 um"}), "quick")
