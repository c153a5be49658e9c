"""The rough pin's sliding wear on asperity level (thesis section 4.3): Archard's balance, the
fresh summit against Hertz, neighbours entering where the gap closes, increment halving,
the measured-like tip, refused inputs."""
import numpy as np
import pandas as pd
import pytest
from conftest import rough_pin

from runin import rough_sliding_wear as rough
from runin import scenario as scn

PINS = ("ch4_rough_pin_artificial", "ch4_rough_pin_real", "rough_pin_half_steps", "rough_pin_fine_summit")


def test_the_pin_loses_the_volume_of_archards_law(rough_pin_results):
    """Worn volume (wear times the nodes' boundary weights) = k_D F s (thesis eq. 4.1): the
    pressures, the weights and the increments agree; the FE solve at each block start gives
    the compliance solve's pressure."""
    for name in PINS:
        metrics = rough_pin_results.metrics(name)
        assert abs(metrics["archard_volume_difference"]) < 1e-9, name
        assert metrics["fe_start_max_pressure_change"] < 1e-6, name


def test_the_fresh_summit_carries_the_hertz_contact(rough_pin_results):
    """Alone in contact, the summit at the apex is a Hertz contact of 1/R' = 1/R + 1/R_as
    (measured at 40 spacings per pitch: mean pressure +5.3 %, largest nodal pressure +10 %,
    approach -8.4 %; P1 elements are stiff over a contact of four spacings' radius)."""
    metrics = rough_pin_results.metrics("rough_pin_fine_summit")
    hertz = metrics["summit_hertz"]
    assert metrics["initial_asperities_in_contact"] == 1
    assert abs(hertz["mean_pressure_difference"]) < 0.08
    assert abs(hertz["max_pressure_difference"]) < 0.15
    assert abs(hertz["approach_difference"]) < 0.12


def test_the_neighbours_enter_when_the_centre_has_worn_down_to_them(rough_pin_results):
    """The four caps next to the centre one lie pitch^2 / (2 R) lower on the sphere: they
    enter the contact, together, once the approach (interference plus the centre's wear)
    reaches that, and the centre cap carries less from then on."""
    _, case, _ = scn.load_resolved(rough_pin_results.path("ch4_rough_pin_artificial", "resolved.yaml"))
    history = pd.read_csv(rough_pin_results.path("ch4_rough_pin_artificial", "history.csv"))
    asperities = pd.read_csv(rough_pin_results.path("ch4_rough_pin_artificial", "asperities.csv"))
    pitch, R = case["roughness"]["pitch"], case["geometry"]["radius"]
    entry = history[history["asperities_entered"] > 1].iloc[0]
    approach = 1e-3 * (entry["interference_um"] + entry["wear_depth_um"])
    assert approach == pytest.approx(pitch**2 / (2.0 * R), rel=0.05)
    assert int(history["asperities_entered"].iloc[-1]) == 5
    entered = asperities.groupby("asperity")["sliding_distance_m"].min()
    assert entered.loc[2:5].max() - entered.loc[2:5].min() <= entered.loc[2:5].min() * 0.15
    centre = asperities[asperities["asperity"] == 1]
    assert centre["normal_force_N"].iloc[-1] < 0.6 * case["load"]["normal_force"]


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


def test_steepest_ascent_finds_each_cap_and_leaves_the_base_out():
    """Two caps on a flat base: every node of a cap leads to its summit, the base to none."""
    x = np.linspace(-1.0, 1.0, 41)
    z = np.maximum(0.2 - (x[:, None] + 0.5) ** 2 - x[None, :] ** 2, 0.0)
    z += np.maximum(0.2 - (x[:, None] - 0.5) ** 2 - x[None, :] ** 2, 0.0)
    labels = rough.summit_labels(z, 1e-12).reshape(z.shape)
    left, right = np.ravel_multi_index((10, 20), z.shape), np.ravel_multi_index((30, 20), z.shape)
    assert set(np.unique(labels)) == {-1, left, right}
    cap = z > 1e-12
    assert np.all(labels[cap & (x[:, None] < 0)] == left) and np.all(labels[~cap] == -1)


def test_a_rough_pin_refuses_what_it_cannot_model(tmp_path):
    """A plastic rough pin, a height map file and contradicting cap sizes stop with the key."""
    with pytest.raises(scn.ScenarioError, match="material.yield_stress"):
        scn.resolve("p", rough_pin(**{"material.yield_stress": "1 GPa"}), "quick")
    grid = tmp_path / "tip.txt"
    grid.write_text("0 1 0\n1 2 1\n0 1 0\n")
    with pytest.raises(scn.ScenarioError, match="roughness.kind"):
        scn.resolve("p", rough_pin(roughness={"kind": "file", "path": str(grid), "spacing": "1 um"}), "quick")
    with pytest.raises(scn.ScenarioError, match="roughness.edge_spacing"):
        scn.resolve("p", rough_pin(**{"roughness.pitch": "40 um"}), "quick")
    with pytest.raises(scn.ScenarioError, match="Ra"):
        scn.resolve("p", rough_pin(**{"roughness.Ra": "50 um"}), "quick")
