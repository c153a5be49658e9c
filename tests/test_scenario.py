"""Scenario validation: units, names of the offending key, derived defaults, sweeps."""
import copy

import pytest
import yaml
from conftest import MINIMAL_SCENARIO, ROOT
from runin import models
from runin import scenario as scn
from runin.resolve import dump, resolve
from runin.units import to_solver


def test_units_convert_to_solver_units_once():
    assert to_solver("70 GPa", "stress") == pytest.approx(70e3)
    assert to_solver(0.00476, "length") == pytest.approx(4.76)  # plain numbers are SI
    assert to_solver("27 N/mm", "force_per_length") == pytest.approx(27.0)
    assert to_solver("13.5e-9 mm^3/(N*m)", "wear_rate") == pytest.approx(13.5e-12)


@pytest.mark.parametrize("key, value, expected", [
    ("material.E", "70 mm", "MPa"),
    ("material.E", "seventy", "quantity"),
    ("material.E", "-70 GPa", "positive"),
    ("material.nu", 0.5, "(-1, 0.5)"),
    ("geometry.radius", "2 N", "mm"),
    ("load.normal_force", "50 N", "N/mm"),  # plane strain: a force per unit length
    ("geometry.radiuss", "2 mm", "unknown key"),
    ("model", "rolling", "invalid"),
])
def test_invalid_value_names_scenario_key_and_expectation(key, value, expected):
    raw = copy.deepcopy(MINIMAL_SCENARIO)
    scn.put(raw, key, value)
    with pytest.raises(scn.ScenarioError) as error:
        resolve("user_case", raw)
    message = str(error.value)
    assert "user_case" in message and key in message and expected in message


def test_missing_model_is_named():
    raw = copy.deepcopy(MINIMAL_SCENARIO)
    del raw["model"]
    with pytest.raises(scn.ScenarioError, match="model"):
        resolve("user_case", raw)


def test_elastic_counterface_is_refused_for_a_plastic_body():
    raw = copy.deepcopy(MINIMAL_SCENARIO)
    raw["material"]["yield_stress"] = "1 GPa"
    raw["counterface"] = {"E": "210 GPa", "nu": 0.3}
    with pytest.raises(scn.ScenarioError, match="counterface"):
        resolve("user_case", raw)


def test_contract_keys_alone_resolve_to_defaults_from_the_hertz_width():
    case, derived = resolve("user_case", MINIMAL_SCENARIO)
    b = derived["hertz_half_width"]
    assert case["mesh"]["contact_size"] == pytest.approx(b / 12)
    assert case["geometry"]["width"] > 20 * b and case["geometry"]["depth"] > 20 * b
    assert case["solver"]["controls"] == ["force"] and case["solver"]["load_steps"] == 1


def test_dumped_scenario_resolves_to_the_same_case():
    case, derived = resolve("user_case", MINIMAL_SCENARIO, "quick")
    again, derived_again = resolve("user_case", yaml.safe_load(yaml.safe_dump(dump(case))))
    assert again == case and derived_again == derived


def test_rolling_track_in_half_widths_becomes_the_distance_and_excludes_it():
    raw = yaml.safe_load((ROOT / "config" / "scenarios" / "ch3_rolling_smooth.yaml").read_text())
    raw.pop("sweep")
    raw["motion"] = {"rolling_half_widths": 30}
    case, derived = resolve("track", copy.deepcopy(raw), "quick")
    assert case["motion"]["rolling_distance"] == pytest.approx(30 * derived["contact_size_estimate"])
    assert "rolling_half_widths" not in case["motion"]
    raw["motion"]["rolling_distance"] = "5 mm"
    with pytest.raises(scn.ScenarioError, match="motion.rolling_half_widths.*not both"):
        resolve("track", raw, "quick")


def test_sweep_expands_into_named_members():
    raw = dict(MINIMAL_SCENARIO, sweep={"load.normal_force": ["10 N/mm", "20 N/mm"], "material.nu": [0.25, 0.3]})
    expanded = scn.expand_sweeps({"base": raw})
    members = scn.sweep_members(expanded, "base")
    assert len(members) == 4
    assert "base__load.normal_force-20N_per_mm__material.nu-0.25" in members
    assert expanded["base__load.normal_force-20N_per_mm__material.nu-0.25"]["material"]["nu"] == 0.25


def test_every_shipped_static_scenario_resolves_in_both_profiles():
    shipped = scn.expand_sweeps(scn.load_scenario_files(ROOT / "config" / "scenarios"))
    static = {n: r for n, r in shipped.items() if r.get("model") == "static_contact" and not r.get("sweep")}
    assert {"ch3_hertz_line", "ch3_critical_line", "ch3_repeated_static"} <= set(static)
    for name, raw in static.items():
        for profile in ("full", "quick"):
            resolve(name, raw, profile)


def test_every_shipped_scenario_passes_the_schema_and_its_units():
    shipped = scn.expand_sweeps(scn.load_scenario_files(ROOT / "config" / "scenarios"))
    assert len([n for n in shipped if "__" not in n]) >= 22
    for name, raw in shipped.items():
        case = scn.validate(name, raw)
        assert models.family(case) in models.FAMILIES


@pytest.mark.parametrize("name", ["../x", "a/b", "..", ".", "", "two words", "x\\y", "tab\there", "é", 3])
def test_names_that_are_no_identifiers_are_refused(name):
    with pytest.raises(scn.ScenarioError, match="letters, digits") as error:
        scn.expand_sweeps({name: copy.deepcopy(MINIMAL_SCENARIO)})
    assert error.value.key == "name" and error.value.scenario == str(name)
    with pytest.raises(scn.ScenarioError) as error:
        scn.check_name(name, "run")
    assert error.value.key == "run" and str(name) in str(error.value)


@pytest.mark.parametrize("name", ["ch3_hertz_line", "a.b-c_1", "...", "x..y", "A"])
def test_identifiers_pass_as_names(name):
    scn.check_name(name)


def test_sweep_values_label_their_members_as_names_or_are_refused():
    rate = "13.5e-9 mm^3/(N*m)"
    raw = dict(copy.deepcopy(MINIMAL_SCENARIO), sweep={"material.nu": [0.3], "wear.specific_wear_rate": [rate]})
    assert scn.sweep_members(scn.expand_sweeps({"base": raw}), "base") == [
        "base__material.nu-0.3__wear.specific_wear_rate-13.5e-9mm3_per_Nm"]
    for values in (["2 µm"], ["a,b"], [{"E": "1 GPa"}], ["../x"]):
        raw["sweep"] = {"geometry.radius": values}
        if values == ["../x"]:  # '/' is spelled _per_: a name, not a path
            assert "base__geometry.radius-.._per_x" in scn.expand_sweeps({"base": raw})
            continue
        with pytest.raises(scn.ScenarioError, match="labels its member") as error:
            scn.expand_sweeps({"base": raw})
        assert error.value.scenario == "base" and error.value.key == "sweep.geometry.radius"


def test_sweep_values_with_the_same_label_are_refused():
    raw = dict(copy.deepcopy(MINIMAL_SCENARIO), sweep={"load.normal_force": ["10 N/mm", "10N/mm"]})
    with pytest.raises(scn.ScenarioError, match="both be named") as error:
        scn.expand_sweeps({"base": raw})
    assert error.value.key == "sweep"
