"""Scenarios: loading, names, sweep expansion, validation and unit conversion, and the
checks and helpers the models' defaults share.

A scenario is read from YAML, its name checked, checked against
config/schema/scenario.schema.yaml and its quantities converted to solver units (mm, N,
MPa, s; see units.py). The defaults each model fills in live in its package
(runin.models.<package>.defaults); runin.resolve runs them once and writes
results/<name>/resolved.yaml.
"""
from __future__ import annotations

import copy
import itertools
import math
import re
from functools import lru_cache
from pathlib import Path

import yaml

from . import analytic
from .units import QuantityError, to_solver

ROOT = Path(__file__).resolve().parents[2]
SCHEMA_PATH = ROOT / "config" / "schema" / "scenario.schema.yaml"

#: Physical kind of every quantity key (dotted path); the normal force depends on the dimension.
QUANTITY_KINDS = {
    "geometry.radius": "length", "geometry.radius_y": "length", "geometry.counter_radius": "length",
    "geometry.width": "length", "geometry.depth": "length", "geometry.length": "length",
    "material.E": "stress", "material.yield_stress": "stress", "material.hardness": "stress",
    "material.hardening.modulus": "stress", "counterface.E": "stress",
    "load.interference": "length",
    "motion.rolling_distance": "length", "motion.lead_in_distance": "length", "motion.sliding_distance": "length",
    "motion.velocity_1": "velocity", "motion.velocity_2": "velocity", "motion.duration": "time",
    "motion.rotation_time": "time",
    "wear.specific_wear_rate": "wear_rate", "wear.printed_specific_wear_rate": "wear_rate", "lubricant.viscosity": "viscosity",
    "lubricant.roelands_reference_pressure": "stress", "lubricant.roelands_limit_viscosity": "viscosity",
    "roughness.Ra": "length", "roughness.summit_radius": "length", "roughness.summit_density": "areal_density",
    "counter_roughness.Ra": "length", "roughness.radius": "length", "roughness.height": "length",
    "roughness.pitch": "length", "roughness.correlation_length": "length", "roughness.Rq": "length",
    "roughness.long_cutoff": "length", "roughness.spacing": "length", "roughness.edge_spacing": "length",
    "mesh.contact_size": "length", "mesh.far_size": "length", "mesh.zone_half_width": "length",
    "mesh.zone_depth": "length", "output.depth_line": "length",
    "wear.molecule_size": "length", "wear.vibration_time": "time", "wear.adsorption_heat": "molar_energy",
    "wear.surface_temperature": "temperature",
}
POSITIVE = {"geometry.radius", "geometry.radius_y", "geometry.counter_radius", "geometry.width",
            "geometry.depth", "geometry.length", "material.E", "material.yield_stress",
            "material.hardness", "counterface.E", "load.normal_force", "load.interference",
            "load.interference_ratio", "mesh.contact_size", "mesh.far_size", "mesh.zone_half_width",
            "mesh.zone_depth", "output.depth_line", "lubricant.viscosity",
            "lubricant.roelands_reference_pressure", "lubricant.roelands_limit_viscosity", "roughness.Ra",
            "roughness.summit_radius", "roughness.summit_density", "counter_roughness.Ra", "motion.duration",
            "roughness.radius", "roughness.height", "roughness.pitch", "roughness.correlation_length",
            "roughness.Rq", "roughness.long_cutoff", "roughness.spacing",
            "motion.rotation_time", "motion.revolutions", "wear.molecule_size", "wear.vibration_time",
            "wear.adsorption_heat", "wear.surface_temperature"}

#: Resolution of the two profiles: elements per contact half width, load steps of plastic runs.
PROFILES = {
    "full": {"elements_per_contact": 12, "load_steps": 10, "unload_steps": 3, "wear_step_fraction": 0.01,
             "height_classes": 2400, "ehl_nodes": 351, "asperity_wear_fraction": 0.001,
             "wear_blocks": 10, "rolling_step_fraction": 0.25, "rolling_sliding_blocks": 4,
             "rolling_sliding_increment_fraction": 0.01, "elements_per_pitch": 12},
    "quick": {"elements_per_contact": 6, "load_steps": 5, "unload_steps": 2, "wear_step_fraction": 0.04,
              "height_classes": 600, "ehl_nodes": 141, "asperity_wear_fraction": 0.004,
              "wear_blocks": 8, "rolling_step_fraction": 0.5, "rolling_sliding_blocks": 2,
              "rolling_sliding_increment_fraction": 0.04, "elements_per_pitch": 6},
}


def quantity_kinds(dimension: str | None) -> dict[str, str]:
    """QUANTITY_KINDS with the normal force per unit length in plane strain."""
    kinds = dict(QUANTITY_KINDS)
    kinds["load.normal_force"] = "force_per_length" if dimension == "plane_strain" else "force"
    kinds["load.tangential_force"] = kinds["load.normal_force"]
    return kinds


class ScenarioError(ValueError):
    """Invalid scenario input: names the scenario, the dotted key, the value and what was expected."""

    def __init__(self, scenario: str, key: str, value, expected: str):
        self.scenario, self.key, self.value, self.expected = scenario, key, value, expected
        super().__init__(f"scenario '{scenario}': {key} = {value!r}: {expected}")


@lru_cache(maxsize=1)
def _validator() -> jsonschema.Draft202012Validator:  # noqa: F821 (imported here)
    """The scenario schema's validator, read once per process (0.15 s of YAML parsing; the
    import of jsonschema, 0.1 s, only in the processes that validate)."""
    import jsonschema

    return jsonschema.Draft202012Validator(yaml.load(SCHEMA_PATH.read_text(), Loader=SAFE_LOADER))


def is_rough(case: dict) -> bool:
    """The scenario gives a roughness of its deformable body."""
    return case.get("roughness", "none") != "none"


def get(tree: dict, dotted: str, default=None):
    node = tree
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return default
        node = node[part]
    return node


def put(tree: dict, dotted: str, value) -> None:
    parts = dotted.split(".")
    node = tree
    for part in parts[:-1]:
        node = node.setdefault(part, {})
    node[parts[-1]] = value


# --------------------------------------------------------------------------- loading

#: libyaml's safe loader where PyYAML was built with it (parses the scenario files of every
#: workflow start several times faster), else the pure-Python one: the same documents.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_scenario_files(directory: Path) -> dict[str, dict]:
    """Every `<name>.yaml` of `directory`, by name."""
    scenarios = {}
    for path in sorted(directory.glob("*.yaml")):
        scenarios[path.stem] = yaml.load(path.read_text(), Loader=SAFE_LOADER) or {}
    return scenarios


#: A scenario name, also the name of its results folder: letters, digits, `_`, `.` and `-`.
NAME_PATTERN = re.compile(r"[A-Za-z0-9_.-]+")


def check_name(name, key: str = "name", scenario: str | None = None) -> None:
    """Refuse a scenario name that is no identifier (NAME_PATTERN, not `.` or `..`): the name
    of a results folder, never a path. `key` is where the name came from (`name`, `run`,
    `sweep.<key>`), `scenario` the scenario to name in the error (default: `name` itself)."""
    if isinstance(name, str) and NAME_PATTERN.fullmatch(name) and name not in (".", ".."):
        return
    raise ScenarioError(scenario if scenario is not None else str(name), key, name,
                        "expected a name of letters, digits, '_', '.' and '-' (no path separators, "
                        "spaces or other characters), not '.' or '..'")


def _sweep_label(value) -> str:
    return (str(value).replace(" ", "").replace("/", "_per_").replace("*", "").replace("^", "")
            .replace("(", "").replace(")", ""))


def expand_sweeps(scenarios: dict[str, dict]) -> dict[str, dict]:
    """Replace each scenario with a `sweep:` block by one scenario per combination of values,
    named `<name>__<key>-<value>[__...]`; the base scenario stays available under its name."""
    expanded = {}
    for name, raw in scenarios.items():
        check_name(name)
        expanded[name] = raw
        sweep = raw.get("sweep") if isinstance(raw, dict) else None
        if not sweep:
            continue
        if not isinstance(sweep, dict):
            raise ScenarioError(name, "sweep", sweep, "expected a mapping of dotted key -> list of values")
        keys = list(sweep)
        for key in keys:
            if not isinstance(sweep[key], list) or not sweep[key]:
                raise ScenarioError(name, f"sweep.{key}", sweep[key], "expected a non-empty list of values")
        for values in itertools.product(*(sweep[k] for k in keys)):
            member = copy.deepcopy(raw)
            member.pop("sweep")
            for key, value in zip(keys, values):
                put(member, key, value)
            member_name = name + "__" + "__".join(_sweep_member_label(name, k, v) for k, v in zip(keys, values))
            check_name(member_name, "sweep", name)
            if member_name in expanded:
                raise ScenarioError(name, "sweep", sweep, f"two members would both be named '{member_name}'")
            expanded[member_name] = member
    return expanded


def _sweep_member_label(name: str, key: str, value) -> str:
    """`<key>-<value>` of a sweep member's name, refused (naming `sweep.<key>`) where it is no
    part of a name: _sweep_label drops spaces, `*`, `^` and brackets and spells `/` `_per_`."""
    label = f"{key}-{_sweep_label(value)}"
    if not NAME_PATTERN.fullmatch(label):
        raise ScenarioError(name, f"sweep.{key}", value,
                            f"labels its member '{label}': expected a key and value of letters, digits, '_', '.' "
                            "and '-' (spaces, '*', '^' and brackets are dropped, '/' is spelled '_per_')")
    return label


def sweep_members(scenarios: dict[str, dict], name: str) -> list[str]:
    """Names of the sweep members of scenario `name` (empty when it has no sweep)."""
    return [n for n in scenarios if n.startswith(name + "__")]


# --------------------------------------------------------------------------- validation

def _dotted(path) -> str:
    return ".".join(str(p) for p in path)


def validate(name: str, raw) -> dict:
    """Check `raw` and return a copy with every quantity in solver units (floats).

    Raises ScenarioError on the first problem found.
    """
    if not isinstance(raw, dict):
        raise ScenarioError(name, "(scenario)", raw, "expected a mapping of scenario keys")
    errors = sorted(_validator().iter_errors(raw), key=lambda e: (len(e.absolute_path), e.path))
    if errors:
        error = errors[0]
        key = _dotted(error.absolute_path) or "(scenario)"
        if error.validator == "additionalProperties":
            extra = sorted(set(error.instance) - set(error.schema.get("properties", {})))
            key = ".".join(filter(None, [_dotted(error.absolute_path), extra[0] if extra else ""]))
            raise ScenarioError(name, key, get(raw, key), "unknown key (see CONTRACT.md and the schema)")
        if error.validator == "required":
            missing = error.message.split("'")[1]
            key = ".".join(filter(None, [_dotted(error.absolute_path), missing]))
            raise ScenarioError(name, key, None, "required key is missing")
        raise ScenarioError(name, key, error.instance, f"invalid: {error.message}")
    case = copy.deepcopy(raw)
    for key, kind in quantity_kinds(case.get("dimension")).items():
        value = get(case, key)
        if value is None:
            continue
        try:
            number = to_solver(value, kind)
        except QuantityError as exc:
            raise ScenarioError(name, key, value, str(exc)) from None
        put(case, key, number)
    table = get(case, "material.hardening.table")
    if table is not None:
        converted = []
        for i, (strain, stress) in enumerate(table):
            try:
                converted.append([float(strain), to_solver(stress, "stress")])
            except QuantityError as exc:
                raise ScenarioError(name, f"material.hardening.table.{i}", [strain, stress], str(exc)) from None
        put(case, "material.hardening.table", converted)
    for key in POSITIVE:
        value = get(case, key)
        if value is not None and not value > 0:
            raise ScenarioError(name, key, get(raw, key), "expected a positive value")
    for key in ("material.nu", "counterface.nu"):
        nu = get(case, key)
        if nu is not None and not -1.0 < nu < 0.5:
            raise ScenarioError(name, key, nu, "expected a Poisson's ratio in (-1, 0.5)")
    return case


# --------------------------------------------------------------------------- defaults

def hardening_table(name: str, case: dict) -> tuple[list[list[float]], float] | None:
    """Yield curve [[plastic strain, stress MPa], ...] and its slope past the last row [MPa]
    (0 for a tabulated curve, H for linear hardening), or None for an elastic body."""
    material = case["material"]
    yield_stress = material.get("yield_stress")
    hardening = material.get("hardening", "none")
    if isinstance(hardening, dict) and "table" in hardening:
        table = hardening["table"]
        strains = [row[0] for row in table]
        stresses = [row[1] for row in table]
        if strains[0] != 0.0:
            raise ScenarioError(name, "material.hardening.table.0", table[0], "expected the first row at plastic strain 0")
        if any(b <= a for a, b in zip(strains, strains[1:])):
            raise ScenarioError(name, "material.hardening.table", table, "expected increasing plastic strains")
        if any(b < a for a, b in zip(stresses, stresses[1:])):
            raise ScenarioError(name, "material.hardening.table", table, "expected a non-decreasing yield stress (no softening)")
        if yield_stress is None:
            material["yield_stress"] = stresses[0]
        elif abs(stresses[0] - yield_stress) > 1e-9 * yield_stress:
            raise ScenarioError(name, "material.hardening.table.0", table[0],
                                f"expected the first row to be the yield stress {yield_stress} MPa")
        return table, 0.0
    if yield_stress is None:
        if hardening != "none":
            raise ScenarioError(name, "material.yield_stress", None, "required with a hardening law")
        return None
    if isinstance(hardening, dict):
        return [[0.0, yield_stress]], hardening["modulus"]
    return [[0.0, yield_stress]], 0.0


PROFILE_KEYS = ("counterface_profile", "body_profile")


def check_roughness(name: str, case: dict, key: str = "roughness") -> None:
    """Refuse a roughness block that cannot make a surface, naming the key: an artificial
    surface needs radius, height and pitch; a synthetic one Ra or Rq, correlation_length or
    hurst and a seed (the statistical lubricated model needs no seed: it generates no
    surface); a file must exist and hold a height map (plain grids also their spacing)."""
    from . import roughness as rough

    spec = case.get(key, "none")
    if spec == "none":
        return
    kind = spec["kind"]
    if kind == "artificial" and "edge_spacing" in spec:  # caps set by their spacing and Ra
        for part in ("radius", "Ra"):
            required(name, case, f"{key}.{part}", "'25 um'")
        try:
            derived_caps = [float(v) for v in rough.caps_from_ra(spec["radius"], spec["edge_spacing"], spec["Ra"])]
        except rough.RoughnessError as error:
            raise ScenarioError(name, key, spec, str(error)) from None
        given = [spec.get("height"), spec.get("pitch")]  # a resolved scenario carries both
        if given != [None, None] and not all(v is not None and math.isclose(v, d, rel_tol=1e-6)
                                             for v, d in zip(given, derived_caps)):
            raise ScenarioError(name, f"{key}.edge_spacing", spec["edge_spacing"],
                                "give edge_spacing and Ra, or height and pitch, not both")
        spec["height"], spec["pitch"] = derived_caps
    if kind == "artificial":
        for part in ("radius", "height", "pitch"):
            required(name, case, f"{key}.{part}", "'0.2 mm'")
        try:
            rough.asperity_rows((4, 1), spec["pitch"] / 4, spec["radius"], spec["height"], spec["pitch"],
                                spec.get("shape", "spherical"))
        except rough.RoughnessError as error:
            raise ScenarioError(name, key, spec, str(error)) from None
    elif kind == "synthetic":
        if ("Ra" in spec) == ("Rq" in spec):
            raise ScenarioError(name, f"{key}.Ra", spec.get("Ra"), "expected exactly one of Ra and Rq (a length)")
        if case["model"] != "lubricated_running_in":
            if ("correlation_length" in spec) == ("hurst" in spec):
                raise ScenarioError(name, f"{key}.correlation_length", spec.get("correlation_length"),
                                    "expected exactly one of correlation_length (Gaussian, a length) and hurst "
                                    "(self-affine, in (0, 1))")
            if "seed" not in spec:
                raise ScenarioError(name, f"{key}.seed", None, "required: a synthetic surface is drawn from its seed")
    elif kind == "file":
        if "path" not in spec:
            raise ScenarioError(name, f"{key}.path", None, "required: the height map file")
        if Path(spec["path"]).suffix.lower() in rough.TEXT_GRIDS and "spacing" not in spec:
            raise ScenarioError(name, f"{key}.spacing", None,
                                "required for a plain text height map: its grid spacing (a length)")
        try:
            rough.read_map(spec)
        except rough.RoughnessError as error:
            raise ScenarioError(name, f"{key}.path", spec["path"], f"expected a height map: {error}") from None


def read_profile(name: str, key: str, path_text: str):
    """(x, z) [mm] of a profile CSV with columns x_mm, z_mm, x strictly increasing."""
    import numpy as np
    import pandas as pd

    path = Path(path_text)
    path = path if path.is_absolute() else ROOT / path
    try:
        table = pd.read_csv(path)
    except (OSError, ValueError) as exc:
        raise ScenarioError(name, key, path_text, f"expected a readable CSV file ({exc.__class__.__name__})") from None
    if not {"x_mm", "z_mm"} <= set(table.columns) or len(table) < 2:
        raise ScenarioError(name, key, path_text, "expected a CSV with columns x_mm, z_mm and at least two rows")
    try:
        x, z = table["x_mm"].to_numpy(float), table["z_mm"].to_numpy(float)
    except ValueError:
        raise ScenarioError(name, key, path_text, "expected numbers in columns x_mm, z_mm") from None
    if not (np.isfinite(x).all() and np.isfinite(z).all() and (np.diff(x) > 0).all()):
        raise ScenarioError(name, key, path_text, "expected finite values and strictly increasing x_mm")
    return x, z


def required(name: str, case: dict, key: str, example: str):
    value = get(case, key)
    if value is None:
        raise ScenarioError(name, key, None, f"required key is missing (e.g. {example})")
    return value


def contact_modulus(name: str, case: dict) -> float:
    material = case["material"]
    counterface = case.setdefault("counterface", "rigid")
    if isinstance(counterface, dict):
        return analytic.contact_modulus(material["E"], material["nu"], counterface["E"], counterface["nu"])
    return analytic.contact_modulus(material["E"], material["nu"])


def smooth_elastic_only(name: str, case: dict, loop: str) -> None:
    """Refuse a rough or a plastic body in a wear loop that runs smooth elastic ones."""
    if is_rough(case):
        raise ScenarioError(name, "roughness", case["roughness"],
                            f"not implemented in this version: the {loop} runs smooth bodies")
    if case["material"].get("yield_stress") is not None:
        raise ScenarioError(name, "material.yield_stress", case["material"]["yield_stress"],
                            f"the {loop} of a plastic body is not implemented in this version")


def slip_ratio(name: str, case: dict) -> float:
    """slip = |V1 - V2| / V1 of a rolling-sliding scenario (body 1 the worn one), from
    motion.slip where V2 is not given; checks the revolutions and the wear rate too."""
    V1 = required(name, case, "motion.velocity_1", "'800 mm/s'")
    required(name, case, "motion.revolutions", "2000")
    motion = case["motion"]
    if not V1 > 0:
        raise ScenarioError(name, "motion.velocity_1", V1, "expected a positive surface speed of the worn ball")
    if "velocity_2" in motion and "slip" in motion:
        raise ScenarioError(name, "motion.slip", motion["slip"], "give either motion.velocity_2 or motion.slip")
    if "velocity_2" in motion:
        slip = abs(V1 - motion["velocity_2"]) / V1
    elif "slip" in motion:
        slip = motion["slip"]
    else:
        raise ScenarioError(name, "motion.slip", None, "required (or motion.velocity_2): slip = |V1 - V2| / V1")
    if not slip > 0:
        raise ScenarioError(name, "motion.slip", slip, "expected a positive slip (no slip, no wear)")
    wear_rate(name, case)
    return slip


def wear_rate(name: str, case: dict) -> float:
    """k_D [mm^2/N]: wear.specific_wear_rate, or wear.coefficient / material.hardness."""
    wear = case.setdefault("wear", {})
    if "specific_wear_rate" not in wear:
        if "coefficient" not in wear or "hardness" not in case["material"]:
            raise ScenarioError(name, "wear.specific_wear_rate", None,
                                "required (or wear.coefficient with material.hardness: k_D = K/H)")
        wear["specific_wear_rate"] = wear["coefficient"] / case["material"]["hardness"]
    return wear["specific_wear_rate"]


# --------------------------------------------------------------------------- output

