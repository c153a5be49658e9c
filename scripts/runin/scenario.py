"""Scenarios: loading, sweep expansion, validation, unit conversion and derived defaults.

A scenario is read from YAML, checked against config/schema/scenario.schema.yaml, its
quantities converted to solver units (mm, N, MPa, s; see units.py), and every setting it
leaves out derived from the case (block size and mesh from the Hertz contact size, load
steps from the material). `resolve()` returns that complete scenario; `dump()` writes it
back with units, so `results/<name>/resolved.yaml` is itself a valid scenario.
"""
from __future__ import annotations

import copy
import itertools
import math
import re
from functools import lru_cache
from pathlib import Path

import jsonschema
import yaml

from . import analytic
from .units import SOLVER_UNITS, QuantityError, to_solver

ROOT = Path(__file__).resolve().parents[2]
SCHEMA_PATH = ROOT / "config" / "schema" / "scenario.schema.yaml"
IMPLEMENTED_MODELS = {"static_contact", "giwm_sliding", "giwm_rolling_sliding", "lubricated_running_in",
                      "sliding_wear", "rolling_contact", "rolling_sliding_wear"}

#: Physical kind of every quantity key (dotted path); the normal force depends on the dimension.
QUANTITY_KINDS = {
    "geometry.radius": "length", "geometry.radius_y": "length", "geometry.counter_radius": "length",
    "geometry.width": "length", "geometry.depth": "length", "geometry.length": "length",
    "material.E": "stress", "material.yield_stress": "stress", "material.hardness": "stress",
    "material.hardening.modulus": "stress", "counterface.E": "stress",
    "load.interference": "length",
    "motion.rolling_distance": "length", "motion.sliding_distance": "length",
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
            "motion.rotation_time", "motion.revolutions"}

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
    return kinds


class ScenarioError(ValueError):
    """Invalid scenario input: names the scenario, the dotted key, the value and what was expected."""

    def __init__(self, scenario: str, key: str, value, expected: str):
        self.scenario, self.key, self.value, self.expected = scenario, key, value, expected
        super().__init__(f"scenario '{scenario}': {key} = {value!r}: {expected}")


@lru_cache(maxsize=1)
def _validator() -> jsonschema.Draft202012Validator:
    """The scenario schema's validator, read once per process (0.15 s of YAML parsing)."""
    return jsonschema.Draft202012Validator(yaml.safe_load(SCHEMA_PATH.read_text()))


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

def load_scenario_files(directory: Path) -> dict[str, dict]:
    """Every `<name>.yaml` of `directory`, by name."""
    scenarios = {}
    for path in sorted(directory.glob("*.yaml")):
        scenarios[path.stem] = yaml.safe_load(path.read_text()) or {}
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

def _hardening_table(name: str, case: dict) -> tuple[list[list[float]], float] | None:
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


def _static_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a static_contact scenario; returns the derived analytic values (solver units)."""
    if case["model"] == "static_contact" and is_rough(case):
        raise ScenarioError(name, "roughness", case["roughness"],
                            "not implemented in this version: static_contact presses smooth bodies")
    dimension = case.get("dimension")
    geometry = case["geometry"]
    kind = geometry["kind"]
    allowed = {"plane_strain": {"cylinder_on_flat", "pin_on_flat"},
               "axisymmetric": {"sphere_on_flat", "pin_on_flat"}, "3d": {"sphere_on_flat"}}
    if dimension not in allowed:
        raise ScenarioError(name, "dimension", dimension, "static_contact runs in plane_strain, axisymmetric or 3d")
    if kind not in allowed[dimension]:
        raise ScenarioError(name, "geometry.kind", kind, f"expected one of {sorted(allowed[dimension])} in {dimension}")
    if "radius" not in geometry:
        raise ScenarioError(name, "geometry.radius", None, "required key is missing (a length, e.g. '4.76 mm')")
    R = geometry["radius"]
    material = case["material"]
    nu = material["nu"]
    yield_curve = _hardening_table(name, case)
    table = yield_curve[0] if yield_curve else None
    E_star = _contact_modulus(name, case)
    if isinstance(case["counterface"], dict) and table is not None:
        raise ScenarioError(name, "counterface", case["counterface"],
                            "an elastic counterface is folded into the contact modulus, which holds for "
                            "elastic bodies only: use 'rigid' with a plastic body")
    line = dimension == "plane_strain"
    load = case.setdefault("load", {})
    given = [k for k in ("normal_force", "interference", "interference_ratio") if k in load]
    if len(given) != 1:
        raise ScenarioError(name, "load", load, "expected exactly one of normal_force, interference, interference_ratio")
    derived = {"contact_modulus": E_star, "body_modulus": E_star * (1.0 - nu**2)}
    if material.get("yield_stress") is not None:
        Y = material["yield_stress"]
        if line:
            green = analytic.green_line_critical(R, E_star, nu, Y)
            derived.update(critical_interference=green.interference, critical_half_width=green.half_width,
                           critical_force=green.force_per_length)
        else:
            ke = analytic.kogut_etsion_critical(R, E_star, nu, Y)
            derived.update(critical_interference=ke.interference, critical_force=ke.force)
    if "interference_ratio" in load:
        if "critical_interference" not in derived:
            raise ScenarioError(name, "load.interference_ratio", load["interference_ratio"],
                                "needs material.yield_stress (omega_c depends on it)")
        load["interference"] = load.pop("interference_ratio") * derived["critical_interference"]
        case.setdefault("reference", {})["interference_ratio"] = load["interference"] / derived["critical_interference"]
    if "normal_force" in load:
        F = load["normal_force"]
        if line:
            hz = analytic.hertz_line(F, R, E_star, nu)
            size = hz.half_width
            derived.update(hertz_half_width=hz.half_width, hertz_max_pressure=hz.max_pressure)
        else:
            hz = analytic.hertz_point(F, R, E_star)
            size = hz.radius
            derived.update(hertz_radius=hz.radius, hertz_max_pressure=hz.max_pressure, hertz_approach=hz.approach)
        overlap = size
    else:
        delta = load["interference"]
        overlap = math.sqrt(2.0 * R * delta)  # the geometric overlap: no contact is wider
        size = 0.7 * overlap if line else math.sqrt(R * delta)
    derived["contact_size_estimate"] = size
    load.setdefault("passes", 1)

    res = PROFILES[profile]
    mesh = case.setdefault("mesh", {})
    n = mesh.setdefault("elements_per_contact", res["elements_per_contact"])
    mesh.setdefault("contact_size", size / n)
    mesh.setdefault("zone_half_width", 1.3 * max(size, overlap if table is not None else size))
    mesh.setdefault("zone_depth", mesh["zone_half_width"])
    # Plastic zones reach about three contact half widths deep (omega* = 9): grade slowly.
    mesh.setdefault("grading", 0.1 if table is not None else 0.3)
    span = 40.0 * mesh["zone_half_width"]
    if kind == "pin_on_flat":
        geometry.setdefault("width", min(span, 0.5 * R) * (1 if dimension == "axisymmetric" else 2))
        geometry.setdefault("depth", min(span, R))
    else:
        # 3D: a quarter block, graded sooner (the element count grows with the cube of the span).
        solid = dimension == "3d"
        geometry.setdefault("width", span * (2 if line else 1) * (0.75 if solid else 1))
        geometry.setdefault("depth", span * (0.75 if solid else 1))
    half_width = geometry["width"] / 2 if line else geometry["width"]
    if mesh["zone_half_width"] >= half_width:
        raise ScenarioError(name, "geometry.width", geometry["width"],
                            f"expected a body wider than the contact zone ({mesh['zone_half_width']:.4g} mm each side)")
    mesh.setdefault("far_size", min(half_width, geometry["depth"]) / 8.0)

    solver = case.setdefault("solver", {})
    solver.setdefault("controls", ["force" if "normal_force" in load else "displacement"])
    plastic = table is not None
    solver.setdefault("load_steps", res["load_steps"] if plastic else 1)
    solver.setdefault("unload_steps", res["unload_steps"] if plastic else 0)
    solver.setdefault("tolerance", 1e-9)
    solver.setdefault("max_iterations", 60)
    output = case.setdefault("output", {})
    output.setdefault("depth_line", min(3.0 * mesh["zone_half_width"], 0.9 * geometry["depth"]))
    output.setdefault("vtk", True)
    derived["hardening_table"] = table
    derived["hardening_tail_slope"] = yield_curve[1] if yield_curve else None
    return derived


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
            _required(name, case, f"{key}.{part}", "'25 um'")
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
            _required(name, case, f"{key}.{part}", "'0.2 mm'")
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


def _required(name: str, case: dict, key: str, example: str):
    value = get(case, key)
    if value is None:
        raise ScenarioError(name, key, None, f"required key is missing (e.g. {example})")
    return value


def _contact_modulus(name: str, case: dict) -> float:
    material = case["material"]
    counterface = case.setdefault("counterface", "rigid")
    if isinstance(counterface, dict):
        return analytic.contact_modulus(material["E"], material["nu"], counterface["E"], counterface["nu"])
    return analytic.contact_modulus(material["E"], material["nu"])


def _giwm_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a giwm_sliding scenario (a pin on a flat); returns the derived values."""
    if case["geometry"]["kind"] != "pin_on_flat":
        raise ScenarioError(name, "geometry.kind", case["geometry"]["kind"], "giwm_sliding models a pin_on_flat")
    if case.get("dimension", "axisymmetric") != "axisymmetric":
        raise ScenarioError(name, "dimension", case["dimension"], "giwm_sliding is axisymmetric (a pin)")
    R = _required(name, case, "geometry.radius", "'5 mm'")
    F = _required(name, case, "load.normal_force", "'15 N'")
    _required(name, case, "motion.sliding_distance", "'100 m'")
    _wear_rate(name, case)
    case.setdefault("solver", {}).setdefault("wear_step_fraction", PROFILES[profile]["wear_step_fraction"])
    E_star = _contact_modulus(name, case)
    hz = analytic.hertz_point(F, R, E_star)
    return {"contact_modulus": E_star, "hertz_radius": hz.radius, "hertz_max_pressure": hz.max_pressure,
            "hertz_approach": hz.approach}


def _smooth_elastic_only(name: str, case: dict, loop: str) -> None:
    """Refuse a rough or a plastic body in a wear loop that runs smooth elastic ones."""
    if is_rough(case):
        raise ScenarioError(name, "roughness", case["roughness"],
                            f"not implemented in this version: the {loop} runs smooth bodies")
    if case["material"].get("yield_stress") is not None:
        raise ScenarioError(name, "material.yield_stress", case["material"]["yield_stress"],
                            f"the {loop} of a plastic body is not implemented in this version")


def _spherical_asperities_only(name: str, case: dict) -> None:
    """The rough rolling-sliding loop (runin.rough_rolling_sliding): an elastic ball with
    spherical artificial asperities."""
    spec = case["roughness"]
    if spec.get("kind") != "artificial" or spec.get("shape", "spherical") != "spherical":
        raise ScenarioError(name, "roughness", spec, "not implemented in this version: the rough rolling-sliding "
                            "wear loop runs artificial spherical asperities ({kind: artificial, radius, height, pitch})")
    if case["material"].get("yield_stress") is not None:
        raise ScenarioError(name, "material.yield_stress", case["material"]["yield_stress"],
                            "the rolling-sliding wear loop of a plastic body is not implemented in this version")


def _sliding_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a sliding_wear scenario (an elastic axisymmetric pin on a flat): those of its
    static contact, plus the blocks and the increment control of the wear loop."""
    if is_rough(case) and case.get("dimension") == "3d":
        return _rough_sliding_defaults(name, case, profile)
    if case["geometry"]["kind"] != "pin_on_flat" or case.get("dimension") != "axisymmetric":
        raise ScenarioError(name, "dimension", case.get("dimension"),
                            "not implemented in this version: sliding_wear runs an axisymmetric pin_on_flat")
    _smooth_elastic_only(name, case, "sliding wear loop")
    _required(name, case, "load.normal_force", "'15 N'")
    _required(name, case, "motion.sliding_distance", "'100 m'")
    _wear_rate(name, case)
    derived = _static_defaults(name, case, profile)
    case["mesh"].setdefault("wear_zone_factor", 2.0)
    solver = case["solver"]
    solver.setdefault("wear_blocks", PROFILES[profile]["wear_blocks"])
    solver.setdefault("stability_factor", 0.5)
    solver.setdefault("wear_step_fraction", PROFILES[profile]["wear_step_fraction"])
    return derived


def _rolling_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rolling_contact scenario (a rigid cylinder rolling on a smooth or rough
    block in plane strain): those of its static contact, plus the track and its increment,
    and for a rough block its profile (derived body_profile, summits at height 0) with an
    element size that resolves the contact of one asperity."""
    if case.get("counterface", "rigid") != "rigid":
        raise ScenarioError(name, "counterface", case["counterface"], "rolling_contact rolls a rigid cylinder or ball")
    if case.get("dimension") == "3d" and case["geometry"]["kind"] == "sphere_on_flat":
        return _rolling3d_defaults(name, case, profile)
    if case.get("dimension") != "plane_strain" or case["geometry"]["kind"] != "cylinder_on_flat":
        raise ScenarioError(name, "dimension", case.get("dimension"),
                            "not implemented in this version: rolling_contact rolls a cylinder_on_flat in plane_strain "
                            "or a sphere_on_flat in 3d")
    rough = case.get("roughness", "none")
    if rough != "none" and "body_profile" in case["geometry"]:
        raise ScenarioError(name, "roughness", rough, "give roughness or geometry.body_profile, not both")
    sized = {key: key in case.get("mesh", {}) for key in ("contact_size", "zone_depth", "grading")}
    derived = _static_defaults(name, case, profile)
    b = derived["contact_size_estimate"]
    distance = _track_length(name, case, b, "'2 mm'")
    if distance + 8.0 * b > case["geometry"]["width"]:
        raise ScenarioError(name, "motion.rolling_distance", distance,
                            f"expected a track that leaves 4 contact widths to each side of the block "
                            f"(width {case['geometry']['width']:.4g} mm)")
    case["solver"].setdefault("rolling_step_fraction", PROFILES[profile]["rolling_step_fraction"])
    if rough != "none":
        _rough_rolling_defaults(name, case, derived, sized)
    return derived


def _track_length(name: str, case: dict, half_width: float, example: str) -> float:
    """The rolled track per pass [mm]: motion.rolling_distance, or motion.rolling_half_widths
    times the contact half width (3D: radius) of the Hertz estimate, `half_width` [mm], which
    then becomes motion.rolling_distance (the resolved scenario keeps the distance only)."""
    motion = case.get("motion", {})
    if "rolling_half_widths" in motion:
        if "rolling_distance" in motion:
            raise ScenarioError(name, "motion.rolling_half_widths", motion["rolling_half_widths"],
                                "give motion.rolling_distance or motion.rolling_half_widths, not both")
        motion["rolling_distance"] = motion.pop("rolling_half_widths") * half_width
    return _required(name, case, "motion.rolling_distance", f"{example}, or motion.rolling_half_widths: 30")


def _rolling3d_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rigid ball rolling over a smooth or rough elastic-plastic block in 3D
    (runin.rolling): the ball's Hertz contact (radius a), a whole block with a gridded fine
    zone over the track and the rough strip beside it, and the rolling step. A rough block
    carries a synthetic Gaussian surface, drawn at correlation_length / 8 over the strip
    (runin.rolling.strip_map): elements of two samples (quick: four), a strip of half width
    max(2 a, 3 correlation lengths), a zone 4 elements deep graded at 0.3. Smooth: the
    static contact's elements per contact over 1.5 a. The block reaches 20 a (at least 4
    strip half widths) beyond the zone on every side, as deep. Rolling step:
    rolling_step_fraction a, at least rolling_step_min_elements (default one) elements. Ramps
    of 4 load steps (quick 2)."""
    spec = case.get("roughness", "none")
    if is_rough(case) and (spec["kind"] != "synthetic" or "correlation_length" not in spec):
        raise ScenarioError(name, "roughness", spec, "not implemented in this version: a 3D rolling block carries a "
                            "synthetic Gaussian surface (kind synthetic with a correlation_length)")
    given = set(case.get("mesh", {})) | {f"geometry.{key}" for key in case["geometry"]}
    given |= {f"output.{key}" for key in case.get("output", {})}
    solver = case.setdefault("solver", {})
    solver.setdefault("load_steps", 2 if profile == "quick" else 4)
    derived = _static_defaults(name, case, profile)
    a, mesh, geometry = derived["contact_size_estimate"], case["mesh"], case["geometry"]
    distance = _track_length(name, case, a, "'0.3 mm'")
    if is_rough(case):
        sample = spec["correlation_length"] / 8.0
        unit = 4.0 * sample  # the quick element: both profiles mesh and draw the same strip
        if "contact_size" not in given:
            mesh["contact_size"] = sample * (4.0 if profile == "quick" else 2.0)
        strip = max(2.0 * a, 3.0 * spec["correlation_length"])
    else:
        unit, strip = mesh["contact_size"], 1.5 * a
    h = mesh["contact_size"]
    if "zone_half_width" not in given:
        mesh["zone_half_width"] = unit * math.ceil(strip / unit - 1e-9)
    w = mesh["zone_half_width"]
    derived["zone_length"] = unit * math.ceil((0.5 * distance + w) / unit - 1e-9)  # the zone's half length
    if "zone_depth" not in given:
        mesh["zone_depth"] = 4.0 * h
    if "grading" not in given:
        mesh["grading"] = 0.3
    margin = max(20.0 * a, 4.0 * w)
    for key in ("width", "depth"):  # the block's half extent along x and y, and its depth
        if f"geometry.{key}" not in given:
            geometry[key] = derived["zone_length"] + margin
    if geometry["width"] < derived["zone_length"] + 4.0 * a:
        raise ScenarioError(name, "geometry.width", geometry["width"], f"expected a block reaching 4 contact radii "
                            f"beyond the fine zone ({derived['zone_length'] + 4.0 * a:.4g} mm from the track middle)")
    if "far_size" not in given:
        mesh["far_size"] = geometry["width"] / 4.0
    solver.setdefault("rolling_step_fraction", PROFILES[profile]["rolling_step_fraction"])
    solver.setdefault("rolling_step_min_elements", 1.0)
    if "output.depth_line" not in given:
        case["output"]["depth_line"] = min(4.0 * a, 0.9 * geometry["depth"])
    return derived


def _rough_rolling_defaults(name: str, case: dict, derived: dict, sized: dict) -> None:
    """Element size and profile of a rough rolling block. Artificial rows: the contact of one
    asperity with the cylinder (radius 1/R' = 1/R + 1/R_as, 0.7 times the geometric overlap
    at the interference, or the Hertz width at the force) sizes the elements (over the
    elements per contact), the rolling step and a fine zone four such widths deep; random and
    measured surfaces: their sample spacing sizes the elements. The profile spans the block,
    with a summit of the rows at the middle of the track (x = 0)."""
    import numpy as np

    from . import roughness as rough

    spec, mesh = case["roughness"], case["mesh"]
    R, load = case["geometry"]["radius"], case["load"]
    if spec["kind"] == "artificial":
        r_eff = 1.0 / (1.0 / R + 1.0 / spec["radius"])
        if "interference" in load:
            size = 0.7 * math.sqrt(2.0 * r_eff * load["interference"])
        else:
            size = analytic.hertz_line(load["normal_force"], r_eff, derived["contact_modulus"],
                                       case["material"]["nu"]).half_width
        derived["contact_size_estimate"] = min(derived["contact_size_estimate"], size)
        if not sized["zone_depth"]:
            mesh["zone_depth"] = 4.0 * size
        if not sized["grading"]:  # the plastic zone of an asperity lies inside that zone
            mesh["grading"] = 0.3
        size = size / mesh["elements_per_contact"]
        spacing = size / 2.0
    elif "correlation_length" in spec:
        spacing = spec["correlation_length"] / 8.0
    else:  # self-affine, or a map (whose own spacing line_profile keeps)
        spacing = (spec.get("long_cutoff") or 64.0 * mesh["contact_size"]) / 64.0
    width = case["geometry"]["width"]
    try:
        derived["body_profile"] = rough.line_profile(spec, -0.5 * width, width, spacing, summit_at=0.0)
    except rough.RoughnessError as error:
        raise ScenarioError(name, "roughness", spec, str(error)) from None
    if spec["kind"] != "artificial":  # elements of two samples
        x = derived["body_profile"][0]
        size = 2.0 * float(np.median(np.diff(x)))
    if not sized["contact_size"]:
        mesh["contact_size"] = min(mesh["contact_size"], size)


def _rough_sliding_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rough pin in 3D (runin.rough_sliding_wear): an elastic pin with
    artificial caps or a synthetic surface on its tip, sliding on a flat of like material.
    The contact grid's spacing resolves the roughness (artificial: pitch / elements_per_pitch
    (20, quick 10); synthetic: correlation_length / 8, quick / 4), and the grid spans
    mesh.zone_half_width either side of the apex, in whole spacings (artificial: 1.35
    pitches, so that the diagonal neighbours of the centre cap lie inside; synthetic:
    sqrt(2 R 2 Rq), where the pin's curvature lowers the surface by twice its Rq, in whole
    quick spacings, so that both profiles mesh the same surface); a full block (no symmetry),
    x and y in [-8, 8] zone half widths, 8 deep."""
    if case["geometry"]["kind"] != "pin_on_flat":
        raise ScenarioError(name, "geometry.kind", case["geometry"]["kind"], "a rough sliding pin is a pin_on_flat")
    if case["material"].get("yield_stress") is not None:
        raise ScenarioError(name, "material.yield_stress", case["material"]["yield_stress"],
                            "the rough pin's wear loop of a plastic body is not implemented in this version")
    spec = case["roughness"]
    if spec["kind"] == "artificial" and spec.get("shape", "spherical") != "spherical":
        raise ScenarioError(name, "roughness.shape", spec.get("shape"), "a rough pin carries spherical caps")
    if spec["kind"] == "synthetic" and "correlation_length" not in spec:
        raise ScenarioError(name, "roughness.correlation_length", None, "not implemented in this version: a rough "
                            "pin's synthetic surface is Gaussian (give its correlation_length, a length)")
    if spec["kind"] == "file":
        raise ScenarioError(name, "roughness.kind", "file", "not implemented in this version: a rough pin takes "
                            "artificial caps or a synthetic surface")
    R = _required(name, case, "geometry.radius", "'0.794 mm'")
    F = _required(name, case, "load.normal_force", "'200 mN'")
    _required(name, case, "motion.sliding_distance", "'20 m'")
    _wear_rate(name, case)
    E_star = _contact_modulus(name, case)
    hz = analytic.hertz_point(F, R, E_star)
    mesh = case.setdefault("mesh", {})
    quick = profile == "quick"
    if spec["kind"] == "artificial":
        mesh.setdefault("elements_per_pitch", 10 if quick else 20)
        mesh.setdefault("contact_size", spec["pitch"] / mesh["elements_per_pitch"])
        half = 1.35 * spec["pitch"]
        unit = mesh["contact_size"]
    else:  # every sample of the surface, or every second (rough_sliding_wear.SAMPLES_PER_CORRELATION)
        sample = spec["correlation_length"] / 8.0
        mesh.setdefault("contact_size", sample * (2.0 if quick else 1.0))
        k = round(mesh["contact_size"] / sample)
        if k < 1 or abs(k * sample - mesh["contact_size"]) > 1e-9 * sample:
            raise ScenarioError(name, "mesh.contact_size", mesh["contact_size"],
                                f"expected a multiple of the surface's sample spacing, correlation_length / 8 = {sample!r} mm")
        rq = spec.get("Rq", math.sqrt(math.pi / 2.0) * spec.get("Ra", 0.0))
        half = math.sqrt(4.0 * R * rq)
        unit = 2.0 * sample  # the zone in whole quick spacings: every profile meshes the same surface
    h = mesh["contact_size"]
    zone = unit * math.ceil(mesh.get("zone_half_width", half) / unit - 1e-9)
    mesh["zone_half_width"] = h * math.ceil(zone / h - 1e-9)  # whole spacings
    mesh.setdefault("zone_depth", 4.0 * h)
    mesh.setdefault("grading", 0.3)
    geometry = case["geometry"]
    geometry.setdefault("width", 8.0 * mesh["zone_half_width"])
    geometry.setdefault("depth", geometry["width"])
    mesh.setdefault("far_size", geometry["width"] / 4.0)
    solver = case.setdefault("solver", {})
    solver.setdefault("wear_blocks", 1 if quick else 4)  # a block start's FE solve gives fields only
    solver.setdefault("stability_factor", 0.5)
    solver.setdefault("wear_step_fraction", PROFILES[profile]["rolling_sliding_increment_fraction"])
    solver.setdefault("increment_fraction", PROFILES[profile]["rolling_sliding_increment_fraction"])
    solver.setdefault("tolerance", 1e-10)
    solver.setdefault("max_iterations", 60)
    case.setdefault("output", {}).setdefault("vtk", True)
    # the flat block of Young's modulus E* (1 - nu^2) and the pin's nu has the contact modulus E*
    return {"contact_modulus": E_star, "body_modulus": E_star * (1.0 - case["material"]["nu"] ** 2),
            "hertz_radius": hz.radius, "hertz_max_pressure": hz.max_pressure, "hertz_approach": hz.approach}


def _giwm_rolling_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a giwm_rolling_sliding scenario (a ball on a cylinder); returns the derived
    values, the slip = |V1 - V2| / V1 among them (from motion.slip where V2 is not given)."""
    if case["geometry"]["kind"] != "ball_on_cylinder":
        raise ScenarioError(name, "geometry.kind", case["geometry"]["kind"], "giwm_rolling_sliding models a ball_on_cylinder")
    R = _required(name, case, "geometry.radius", "'4 mm'")
    R_c = _required(name, case, "geometry.counter_radius", "'4 mm'")
    F = _required(name, case, "load.normal_force", "'300 N'")
    slip = _slip(name, case)
    case.setdefault("solver", {}).setdefault("wear_step_fraction", PROFILES[profile]["wear_step_fraction"])
    E_star = _contact_modulus(name, case)
    hz = analytic.hertz_elliptic(F, *analytic.crossed_radii(R, R_c), E_star)
    return {"contact_modulus": E_star, "hertz_semi_axis_x": hz.semi_axis_x, "hertz_semi_axis_y": hz.semi_axis_y,
            "hertz_max_pressure": hz.max_pressure, "hertz_approach": hz.approach, "slip": slip}


def _slip(name: str, case: dict) -> float:
    """slip = |V1 - V2| / V1 of a rolling-sliding scenario (body 1 the worn one), from
    motion.slip where V2 is not given; checks the revolutions and the wear rate too."""
    V1 = _required(name, case, "motion.velocity_1", "'800 mm/s'")
    _required(name, case, "motion.revolutions", "2000")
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
    _wear_rate(name, case)
    return slip


def _rolling_wear_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rigid ball rolling with slip over a rough elastic-plastic flat, the worn
    body (ch5_jamari_rolling_sliding; runin.rolling with wear): each revolution is one pass
    over the track (load.passes = motion.revolutions), and every rolling step wears the
    strip by Archard's law over the step's sliding distance, dh = k_D p slip dx (eq. 5.3:
    the flat's points slide slip dx while the contact moves dx over them); otherwise the
    defaults of the 3D rolling model."""
    if case.get("dimension") != "3d":
        raise ScenarioError(name, "dimension", case.get("dimension"), "a ball rolling on a worn flat runs in 3d")
    if case.get("counterface", "rigid") != "rigid":
        raise ScenarioError(name, "counterface", case["counterface"], "the ball on a plastic worn flat is rigid")
    slip = _slip(name, case)
    revolutions = case["motion"]["revolutions"]
    if revolutions != int(revolutions) or revolutions < 1:
        raise ScenarioError(name, "motion.revolutions", revolutions, "expected a whole number of passes (>= 1)")
    load = case.setdefault("load", {})
    if load.get("passes", revolutions) != revolutions:
        raise ScenarioError(name, "load.passes", load["passes"], "one pass per revolution: give motion.revolutions only")
    load["passes"] = int(revolutions)
    derived = _rolling3d_defaults(name, case, profile)
    derived["slip"] = slip
    return derived


def _rolling_sliding_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rolling_sliding_wear scenario (an elastic ball or ellipsoid, the worn
    body, on a cylinder, in 3D with the equivalent modulus): the Hertz contact of the gap's
    principal radii, a quarter block about 30 lateral semi-axes wide with a gridded fine zone
    (elements per contact along the short semi-axis a_x), the blocks and the increment
    control of the wear loop (runin.rolling_sliding). With artificial asperities
    (runin.rough_rolling_sliding): a half block 30 Hertz semi-axes wide, its zone's grid
    elements_per_pitch spacings per asperity pitch. A sphere_on_flat: a rigid ball on a
    rough elastic-plastic flat (_rolling_wear_defaults)."""
    geometry = case["geometry"]
    if geometry["kind"] == "sphere_on_flat":
        return _rolling_wear_defaults(name, case, profile)
    kinds = {"ball_on_cylinder", "ellipsoid_on_cylinder"}
    if geometry["kind"] not in kinds:
        raise ScenarioError(name, "geometry.kind", geometry["kind"], f"rolling_sliding_wear models one of {sorted(kinds)}")
    if case.get("dimension") != "3d":
        raise ScenarioError(name, "dimension", case.get("dimension"), "rolling_sliding_wear runs in 3d")
    rough = is_rough(case)
    if rough:
        _spherical_asperities_only(name, case)
    else:
        _smooth_elastic_only(name, case, "rolling-sliding wear loop")
    R = _required(name, case, "geometry.radius", "'4 mm'")
    R_c = _required(name, case, "geometry.counter_radius", "'4 mm'")
    if geometry["kind"] == "ellipsoid_on_cylinder":
        _required(name, case, "geometry.radius_y", "'125 mm'")
    F = _required(name, case, "load.normal_force", "'300 N'")
    slip = _slip(name, case)
    if not float(case["motion"]["revolutions"]).is_integer():
        raise ScenarioError(name, "motion.revolutions", case["motion"]["revolutions"], "expected whole revolutions")
    E_star = _contact_modulus(name, case)
    hz = analytic.hertz_elliptic(F, *analytic.crossed_radii(R, R_c, geometry.get("radius_y")), E_star)
    res = PROFILES[profile]
    mesh = case.setdefault("mesh", {})
    if rough:  # asperity level: the grid divides the pitch; a thin fine layer under the zone
        n = mesh.setdefault("elements_per_pitch", res["elements_per_pitch"])
        mesh.setdefault("contact_size", case["roughness"]["pitch"] / n)
        mesh.setdefault("zone_depth", 4.0 * mesh["contact_size"])
        mesh.setdefault("grading", 0.3)
        factor = 2.5  # the asperities' approach spreads the contact beyond Hertz' ellipse
    else:
        n = mesh.setdefault("elements_per_contact", res["elements_per_contact"])
        mesh.setdefault("contact_size", hz.semi_axis_x / n)
        mesh.setdefault("grading", 0.15)
        factor = 1.3
    mesh.setdefault("zone_factor_x", factor)
    mesh.setdefault("zone_factor_y", factor)
    span = 30.0 * (1.0 if rough else mesh["zone_factor_y"]) * max(hz.semi_axis_x, hz.semi_axis_y)
    geometry.setdefault("width", span)
    geometry.setdefault("depth", span)
    mesh.setdefault("far_size", geometry["width"] / 8.0)
    solver = case.setdefault("solver", {})
    saved = get(case, "output.saved_revolutions")
    if saved:
        total = int(case["motion"]["revolutions"])
        if max(saved) > total:
            raise ScenarioError(name, "output.saved_revolutions", saved,
                                f"expected revolutions within the run (motion.revolutions = {total})")
        blocks = len(set(saved) | {total})  # each saved state ends a block
        if solver.setdefault("wear_blocks", blocks) != blocks:
            raise ScenarioError(name, "solver.wear_blocks", solver["wear_blocks"],
                                f"expected {blocks}: the saved revolutions end the blocks")
    solver.setdefault("wear_blocks", res["rolling_sliding_blocks"])
    solver.setdefault("increment_fraction", res["rolling_sliding_increment_fraction"])
    solver.setdefault("stability_factor", 0.5)
    solver.setdefault("wear_step_fraction", res["wear_step_fraction"])
    solver.setdefault("tolerance", 1e-9)
    solver.setdefault("max_iterations", 60)
    case.setdefault("output", {}).setdefault("vtk", True)
    nu = case["material"]["nu"]
    return {"contact_modulus": E_star, "body_modulus": E_star * (1.0 - nu**2), "hertz_semi_axis_x": hz.semi_axis_x,
            "hertz_semi_axis_y": hz.semi_axis_y, "hertz_max_pressure": hz.max_pressure, "hertz_approach": hz.approach,
            "slip": slip}


def _wear_rate(name: str, case: dict) -> float:
    """k_D [mm^2/N]: wear.specific_wear_rate, or wear.coefficient / material.hardness."""
    wear = case.setdefault("wear", {})
    if "specific_wear_rate" not in wear:
        if "coefficient" not in wear or "hardness" not in case["material"]:
            raise ScenarioError(name, "wear.specific_wear_rate", None,
                                "required (or wear.coefficient with material.hardness: k_D = K/H)")
        wear["specific_wear_rate"] = wear["coefficient"] / case["material"]["hardness"]
    return wear["specific_wear_rate"]


def _rq(name: str, case: dict, key: str) -> float:
    """Rq [mm] of a Gaussian surface given by its Ra (Rq = sqrt(pi/2) Ra)."""
    rough = case.get(key)
    if not isinstance(rough, dict) or rough.get("kind") != "synthetic" or "Ra" not in rough:
        raise ScenarioError(name, key, rough, "expected {kind: synthetic, Ra: '0.5 um', seed: 1}")
    return math.sqrt(math.pi / 2.0) * rough["Ra"]


def _lubricated_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a lubricated_running_in scenario (two rollers); returns the derived values."""
    if case["geometry"]["kind"] != "two_rollers":
        raise ScenarioError(name, "geometry.kind", case["geometry"]["kind"], "lubricated_running_in models two_rollers")
    R1 = _required(name, case, "geometry.radius", "'43 mm'")
    R2 = _required(name, case, "geometry.counter_radius", "'17 mm'")
    _required(name, case, "geometry.length", "'2.7 mm'")
    _required(name, case, "load.normal_force", "'40 N'")
    _required(name, case, "material.hardness", "'7 GPa'")
    for key, example in (("motion.velocity_1", "'0.8 m/s'"), ("motion.velocity_2", "'1.2 m/s'"),
                         ("motion.duration", "'3600 s'"), ("lubricant.viscosity", "'0.0283 Pa*s'"),
                         ("lubricant.pressure_viscosity_index", "0.6"),
                         ("lubricant.roelands_reference_pressure", "'196.1 MPa'"),
                         ("lubricant.roelands_limit_viscosity", "'6.315e-5 Pa*s'"),
                         ("roughness.summit_radius", "'74 um'"), ("roughness.summit_density", "'734 mm^-2'")):
        _required(name, case, key, example)
    if not case["motion"]["velocity_1"] > 0:
        raise ScenarioError(name, "motion.velocity_1", case["motion"]["velocity_1"],
                            "expected a positive surface speed of the worn roller")
    if not case["motion"]["velocity_1"] + case["motion"]["velocity_2"] > 0:
        raise ScenarioError(name, "motion.velocity_2", case["motion"]["velocity_2"],
                            "expected a positive entrainment speed (velocity_1 + velocity_2 > 0)")
    if not isinstance(case.get("counterface"), dict):
        raise ScenarioError(name, "counterface", case.get("counterface"), "expected the elastic roller {E: ..., nu: ...}")
    _wear_rate(name, case)
    solver = case.setdefault("solver", {})
    # Here the fraction of Rq that the most-worn summit class loses per step.
    solver.setdefault("wear_step_fraction", PROFILES[profile]["asperity_wear_fraction"])
    solver.setdefault("height_classes", PROFILES[profile]["height_classes"])
    solver.setdefault("ehl_nodes", PROFILES[profile]["ehl_nodes"])
    solver.setdefault("ehl_inlet", -12.0)
    solver.setdefault("ehl_outlet", 2.0)
    E_star = _contact_modulus(name, case)
    R = R1 * R2 / (R1 + R2)
    w = case["load"]["normal_force"] / case["geometry"]["length"]
    hz = analytic.hertz_line(w, R, E_star, case["material"]["nu"])
    composite = math.hypot(_rq(name, case, "roughness"), _rq(name, case, "counter_roughness"))
    return {"contact_modulus": E_star, "reduced_radius": R, "hertz_half_width": hz.half_width,
            "hertz_max_pressure": hz.max_pressure, "composite_rq": composite}


def _apply_quick(name: str, raw: dict) -> dict:
    raw = copy.deepcopy(raw)
    for key, value in (raw.pop("quick", None) or {}).items():
        put(raw, key, value)
    return raw


def resolve(name: str, raw: dict, profile: str = "full") -> tuple[dict, dict]:
    """Validated scenario with every default filled in (solver units), and its derived values."""
    if profile not in PROFILES:
        raise ScenarioError(name, "profile", profile, f"expected one of {sorted(PROFILES)}")
    source = _apply_quick(name, raw) if profile == "quick" else copy.deepcopy(raw)
    source.pop("quick", None)
    case = validate(name, source)
    model = case["model"]
    if model not in IMPLEMENTED_MODELS:
        raise ScenarioError(name, "model", model,
                            f"not implemented in this version; available: {sorted(IMPLEMENTED_MODELS)}")
    if "sweep" in case:
        raise ScenarioError(name, "sweep", case["sweep"], "a sweep runs through its members, not itself")
    defaults = {"giwm_sliding": _giwm_defaults, "giwm_rolling_sliding": _giwm_rolling_defaults,
                "rolling_contact": _rolling_defaults,
                "lubricated_running_in": _lubricated_defaults,
                "sliding_wear": _sliding_defaults, "rolling_sliding_wear": _rolling_sliding_defaults}
    for key in ("roughness", "counter_roughness"):
        check_roughness(name, case, key)
    derived = defaults.get(model, _static_defaults)(name, case, profile)
    for key in PROFILE_KEYS:
        if key in case["geometry"]:
            derived[key] = read_profile(name, f"geometry.{key}", case["geometry"][key])
    check_geometry(name, case, derived)
    return case, derived


# --------------------------------------------------------------------------- meshability

#: The smallest contact element of a 2D mesh [mm]: FreeFEM's reader of gmsh meshes (gmshload)
#: stops at a triangle under 1e-8 mm^2, and gmsh makes some of 0.07 to 0.3 h^2 (measured on
#: the shipped meshes; the finest, val_kogut_etsion at omega* = 1, has h = 0.00048 mm).
MIN_CONTACT_SIZE_2D = 4e-4


def _mm(value: float) -> str:
    return f"{value:.6g} mm"


def _shown(case: dict, key: str):
    """The value of `key` for an error message: a length with its unit (mm)."""
    value = get(case, key)
    return _mm(value) if QUANTITY_KINDS.get(key) == "length" and isinstance(value, float) else value


def _mesh_specs(case: dict, derived: dict) -> list[tuple[object, object, dict]]:
    """The meshes the scenario's model builds first (and those of a mesh study), as (spec,
    top profile or None, keys): runin.meshing's BodyMeshSpec (2D) or BlockMeshSpec (3D),
    made by the model's own spec function, and the dotted keys that set the spec's fine zone
    (`zone`, `zone_y`, `zone_depth`) and, where not mesh.contact_size, its element size
    (`contact_size`). Models without a finite-element mesh have none."""
    from . import rolling, rolling_sliding, rough_rolling_sliding, rough_sliding_wear, sliding_wear, static_contact

    model, dimension, kind = case["model"], case.get("dimension"), case["geometry"]["kind"]
    top = static_contact.body_profile(case, derived)  # a pin's sphere, a body profile, or None (flat)
    if model == "static_contact" and dimension == "3d":
        return [(static_contact.block_spec(case), None, {})]
    if model == "static_contact":
        keys = {"zone": "mesh.zone_half_width"}
        study = [(static_contact.mesh_spec(case, size), top, dict(keys, contact_size="mesh.study"))
                 for _, size in static_contact.study_sizes(case, derived)]
        return [(static_contact.mesh_spec(case), top, keys)] + study
    if model == "sliding_wear" and dimension == "3d":
        zone = {"zone": "mesh.zone_half_width", "zone_y": "mesh.zone_half_width", "zone_depth": "mesh.zone_depth"}
        return [(rough_sliding_wear.block_mesh_spec(case), None, zone)]
    if model == "sliding_wear":
        fresh = sliding_wear.block_mesh_spec(case, derived["hertz_radius"])[0]  # the first block's
        return [(fresh, top, {"zone": "mesh.wear_zone_factor"})]
    if model == "rolling_contact" or kind == "sphere_on_flat":  # a ball on a worn flat rolls in runin.rolling
        if dimension == "3d":
            zone = {"zone": "motion.rolling_distance", "zone_y": "mesh.zone_half_width",
                    "zone_depth": "mesh.zone_depth"}
            return [(rolling.block_spec(case, derived), None, zone)]
        return [(rolling.mesh_spec(case, derived), top, {"zone": "motion.rolling_distance"})]
    if model == "rolling_sliding_wear" and is_rough(case):
        zone = {"zone": "mesh.zone_factor_x", "zone_y": "mesh.zone_factor_y", "zone_depth": "mesh.zone_depth"}
        return [(rough_rolling_sliding.block_mesh_spec(case, derived), None, zone)]
    if model == "rolling_sliding_wear":
        zone = {"zone": "mesh.zone_factor_x", "zone_y": "mesh.zone_factor_y", "zone_depth": "mesh.zone_factor_x"}
        return [(rolling_sliding.block_mesh_spec(case, derived, derived["hertz_semi_axis_y"]), None, zone)]
    return []


def check_geometry(name: str, case: dict, derived: dict) -> None:
    """Refuse geometry and mesh sizes (solver units, mm) that the mesh builders of
    runin.meshing cannot mesh, or would mesh as another body, naming the dotted key, its
    value and the limit: a pin_on_flat wider than its radius (the half body's width, the
    width in axisymmetry and half of it in plane strain, at most geometry.radius); a top
    surface (the pin's sphere, a body profile) that comes within one contact element of the
    bottom (geometry.depth); 2D contact elements under MIN_CONTACT_SIZE_2D; a fine zone
    beyond the body; a gridded zone (3D wear loops, 3D rolling) wider or deeper than the
    block; far elements finer than the contact ones where the builder does not coarsen them
    itself. Called by resolve() after the defaults."""
    geometry = case["geometry"]
    for spec, profile, keys in _mesh_specs(case, derived):
        if hasattr(spec, "axis"):
            if geometry["kind"] == "pin_on_flat" and spec.x_max > geometry["radius"]:
                factor = 2.0 if case["dimension"] == "plane_strain" else 1.0
                raise ScenarioError(name, "geometry.width", _mm(geometry["width"]),
                                    f"expected at most {_mm(factor * geometry['radius'])}: the pin's body reaches "
                                    f"{_mm(spec.x_max)} from its axis (plane strain: its middle), at most its radius "
                                    "(geometry.radius; equal: a full hemisphere, with geometry.depth above the radius)")
            _check_body_spec(name, case, spec, profile, keys)
        else:
            _check_block_spec(name, case, spec, keys)


def _check_body_spec(name: str, case: dict, spec, profile, keys: dict) -> None:
    """A 2D body (meshing.BodyMeshSpec, mm): contact elements FreeFEM can read, its fine
    zone on the top within the body, and its top at least one contact element above its
    bottom everywhere (gmsh cannot mesh a top that meets or crosses the bottom, and FreeFEM
    refuses the flat elements of one that comes close)."""
    from .meshing import top_points

    if spec.h_contact < MIN_CONTACT_SIZE_2D:
        key = keys.get("contact_size", "mesh.contact_size")
        raise ScenarioError(name, key, _mm(spec.h_contact) if key == "mesh.contact_size" else get(case, key),
                            f"expected contact elements of at least {_mm(MIN_CONTACT_SIZE_2D)} in 2D: FreeFEM's "
                            "reader of gmsh meshes refuses triangles under 1e-8 mm^2, and gmsh makes some of a "
                            "tenth of the element size squared")
    if spec.zone[1] > spec.x_max:
        raise ScenarioError(name, keys["zone"], _shown(case, keys["zone"]),
                            f"expected a fine zone within the body: it reaches {_mm(spec.zone[1] - spec.x_min)} "
                            f"of the {_mm(spec.x_max - spec.x_min)} wide body (geometry.width)")
    if profile is None:
        lowest = 0.0
    else:
        lowest = float(min(profile(top_points(spec, profile))))
    if spec.depth + lowest < spec.h_contact:
        raise ScenarioError(name, "geometry.depth", _mm(spec.depth),
                            f"expected more than {_mm(spec.h_contact - lowest)}: the top surface lies up to "
                            f"{_mm(-lowest)} below the contact point across the body (geometry.width = "
                            f"{_shown(case, 'geometry.width')}), and the body needs one contact element "
                            f"({_mm(spec.h_contact)}, mesh.contact_size) below it")


def _check_block_spec(name: str, case: dict, spec, keys: dict) -> None:
    """A 3D block (meshing.BlockMeshSpec, mm): a gridded fine zone (structured_top) inside
    the block (gmsh meshes one that sticks out as part of the body), and far elements no
    finer than the contact ones."""
    if spec.structured_top:
        for key, reach, extent, what in ((keys["zone"], spec.zone_x[1], spec.x_max, "along x"),
                                         (keys["zone_y"], spec.zone_y, spec.y_max, "across (y)"),
                                         (keys["zone_depth"], spec.zone_depth, spec.depth, "in depth")):
            if reach > extent:
                limit = "geometry.depth" if what == "in depth" else "geometry.width"
                raise ScenarioError(name, key, _shown(case, key),
                                    f"expected a fine zone within the block: it reaches {_mm(reach)} {what}, "
                                    f"the block {_mm(extent)} ({limit})")
    if spec.h_far < spec.h_contact:
        raise ScenarioError(name, "mesh.far_size", _mm(spec.h_far),
                            f"expected at least mesh.contact_size = {_mm(spec.h_contact)}: the far elements "
                            "are the coarse ones")


# --------------------------------------------------------------------------- output

def _with_unit(value: float, kind: str) -> str:
    return f"{value!r} {SOLVER_UNITS[kind]}".strip()


def dump(case: dict) -> dict:
    """The scenario with quantities written back as strings with units (a valid scenario)."""
    out = copy.deepcopy(case)
    for key, kind in quantity_kinds(case.get("dimension")).items():
        value = get(out, key)
        if isinstance(value, float):
            put(out, key, _with_unit(value, kind))
    table = get(out, "material.hardening.table")
    if table is not None:
        put(out, "material.hardening.table", [[s, _with_unit(y, "stress")] for s, y in table])
    return out


#: Units of the derived values written to resolved.yaml.
DERIVED_KINDS = {
    "contact_modulus": "stress", "body_modulus": "stress", "hertz_half_width": "length",
    "hertz_radius": "length", "hertz_approach": "length", "hertz_max_pressure": "stress",
    "critical_interference": "length", "critical_half_width": "length", "contact_size_estimate": "length",
    "zone_length": "length",
    "reduced_radius": "length", "composite_rq": "length", "hertz_semi_axis_x": "length",
    "hertz_semi_axis_y": "length", "slip": "dimensionless",
}


def dump_derived(case: dict, derived: dict) -> dict:
    out = {}
    for key, value in derived.items():
        if key in PROFILE_KEYS:
            continue  # tables of files named in the scenario
        if key == "hardening_tail_slope":
            out[key] = None if value is None else _with_unit(value, "stress")
        elif key == "hardening_table":
            out[key] = None if value is None else [[e, _with_unit(s, "stress")] for e, s in value]
        elif key == "critical_force":
            out[key] = _with_unit(value, "force_per_length" if case["dimension"] == "plane_strain" else "force")
        else:
            out[key] = _with_unit(value, DERIVED_KINDS[key])
    return out


def load_resolved(path: Path) -> tuple[str, dict, dict]:
    """(name, case, derived) from a results/<name>/resolved.yaml."""
    document = yaml.safe_load(Path(path).read_text())
    name = document["name"]
    case, derived = resolve(name, document["scenario"], "full")
    return name, case, derived
