"""Resolving a scenario once: its defaults filled in by its model package, and the record
results/<name>/resolved.yaml that every job reads instead of resolving again.

resolved.yaml holds
  scenario: the complete scenario with units (itself a valid scenario: copy it to start a case)
  derived:  the derived quantities (Hertz estimates, moduli, ...) with units, for reading
  solver_units: the same scenario and derived values in solver units (mm, N, MPa, s; the
            tables of profiles too), which `load_resolved` returns as they are: no job
            converts a unit or derives a default again
  versions: the software that resolved it.
"""
from __future__ import annotations

import copy
import json
import time
from pathlib import Path

import numpy as np
import yaml

from . import models, provenance
from .meshability import check_geometry
from .scenario import (
    PROFILE_KEYS,
    PROFILES,
    ScenarioError,
    check_roughness,
    get,
    put,
    quantity_kinds,
    read_profile,
    validate,
)
from .units import SOLVER_UNITS

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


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
    if "sweep" in case:
        raise ScenarioError(name, "sweep", case["sweep"], "a sweep runs through its members, not itself")
    for key in ("roughness", "counter_roughness"):
        check_roughness(name, case, key)
    check_kinematics(name, case)
    derived = models.package(models.family(case)).defaults(name, case, profile)
    for key in PROFILE_KEYS:
        if key in case["geometry"]:
            derived[key] = read_profile(name, f"geometry.{key}", case["geometry"][key])
    check_geometry(name, case, derived)
    return case, derived


def check_kinematics(name: str, case: dict) -> None:
    """`kinematics` (default small_strain): finite_strain where the scenario's model package
    lists it (KINEMATICS, by dimension)."""
    kinematics = case.setdefault("kinematics", "small_strain")
    family = models.family(case)
    allowed = getattr(models.package(family), "KINEMATICS", {}).get(case.get("dimension"), ("small_strain",))
    if kinematics not in allowed:
        raise ScenarioError(name, "kinematics", kinematics, f"not implemented in this version for {family} in "
                            f"{case.get('dimension')}: expected one of {list(allowed)}")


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
        elif key in ("critical_force", "tangential_force"):
            out[key] = _with_unit(value, "force_per_length" if case["dimension"] == "plane_strain" else "force")
        else:
            out[key] = _with_unit(value, DERIVED_KINDS[key])
    return out


def _plain(value):
    """`value` with numpy arrays and scalars as lists and floats, tuples as lists (YAML)."""
    if isinstance(value, dict):
        return {key: _plain(item) for key, item in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(item) for item in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def write_resolved(name: str, case: dict, derived: dict, profile: str, path: Path) -> None:
    """results/<name>/resolved.yaml of the scenario `case` as the workflow resolved it (every
    default) with its `derived` values; work/timing_resolve.json: the job's wall time [s]."""
    start = time.perf_counter()
    document = {"name": name, "profile": profile, "scenario": dump(case), "derived": dump_derived(case, derived),
                "solver_units": {"units": dict(SOLVER_UNITS), "case": _plain(case), "derived": _plain(derived)},
                "versions": provenance.versions()}
    path = Path(path)
    path.write_text(yaml.dump(document, Dumper=_DUMPER, sort_keys=False))
    (path.parent / "work").mkdir(exist_ok=True)
    (path.parent / "work" / "timing_resolve.json").write_text(json.dumps({"job_s": time.perf_counter() - start}))


def load_profile(path: Path) -> str:
    """The profile (full or quick) a results/<name>/resolved.yaml was resolved at."""
    return yaml.load(Path(path).read_text(), Loader=_LOADER)["profile"]


def load_resolved(path: Path) -> tuple[str, dict, dict]:
    """(name, case, derived) of a results/<name>/resolved.yaml, in solver units, as resolved:
    nothing is validated, converted or derived again (the profile tables as numpy arrays)."""
    document = yaml.load(Path(path).read_text(), Loader=_LOADER)
    record = document["solver_units"]
    derived = record["derived"]
    for key in PROFILE_KEYS:
        if key in derived:
            derived[key] = tuple(np.asarray(column, dtype=float) for column in derived[key])
    return document["name"], record["case"], derived
