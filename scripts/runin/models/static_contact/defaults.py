"""Defaults of a static_contact scenario, and of every model that starts from its static
contact (rolling, sliding wear): the Hertz or Green / Kogut-Etsion estimate of the contact,
the mesh sized from it, the load program's steps."""
from __future__ import annotations

import math

from ... import analytic
from ...scenario import (
    PROFILES,
    ScenarioError,
    contact_modulus,
    hardening_table,
    is_rough,
)


def defaults(name: str, case: dict, profile: str) -> dict:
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
    yield_curve = hardening_table(name, case)
    table = yield_curve[0] if yield_curve else None
    E_star = contact_modulus(name, case)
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


static_defaults = defaults  # the name the other models' defaults call
