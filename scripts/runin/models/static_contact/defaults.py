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
    """Defaults of a static_contact scenario; returns the derived analytic values (solver units).

    One step each: the body's kind (check_geometry), its material (elastic_plastic_body), the
    load and the contact size it gives (contact_estimate), the fine zone's mesh (mesh_sizes),
    the block around it (block_size), the load program (solver_steps)."""
    rough = rough_indentation(case)
    if rough:
        check_rough_indentation(name, case)
    check_geometry(name, case)
    table, tail_slope, E_star = elastic_plastic_body(name, case)
    derived, size, overlap = contact_estimate(name, case, E_star)
    tangential_load(name, case, derived)
    res, plastic = PROFILES[profile], table is not None
    if rough:
        rough_zone(case, profile, size)
    mesh_sizes(case, res, size, overlap, plastic)
    block_size(name, case)
    solver_steps(case, res, plastic)
    derived["hardening_table"] = table
    derived["hardening_tail_slope"] = tail_slope
    return derived


def check_geometry(name: str, case: dict) -> None:
    """The dimension, the body kind it allows (a cylinder in plane strain, a sphere
    axisymmetric or in 3D, a pin: in 3D the full hemisphere only) and its radius."""
    dimension = case.get("dimension")
    geometry = case["geometry"]
    kind = geometry["kind"]
    allowed = {"plane_strain": {"cylinder_on_flat", "pin_on_flat"},
               "axisymmetric": {"sphere_on_flat", "pin_on_flat"}, "3d": {"sphere_on_flat", "pin_on_flat"}}
    if dimension not in allowed:
        raise ScenarioError(name, "dimension", dimension, "static_contact runs in plane_strain, axisymmetric or 3d")
    if kind not in allowed[dimension]:
        raise ScenarioError(name, "geometry.kind", kind, f"expected one of {sorted(allowed[dimension])} in {dimension}")
    if "radius" not in geometry:
        raise ScenarioError(name, "geometry.radius", None, "required key is missing (a length, e.g. '4.76 mm')")
    if kind == "pin_on_flat" and dimension == "3d":  # meshing.build_hemisphere_mesh
        for key in ("width", "depth"):
            if abs(geometry.get(key, geometry["radius"]) - geometry["radius"]) > 1e-9 * geometry["radius"]:
                raise ScenarioError(name, f"geometry.{key}", f"{geometry[key]:.6g} mm",
                                    f"expected {geometry['radius']:.6g} mm, the radius: a 3D pin is the full "
                                    "hemisphere cut at its equator (leave geometry.width and geometry.depth out)")


def rough_indentation(case: dict) -> bool:
    """A rough static contact (Appendix B), the one test every static step asks: the other
    models that start from static_contact's defaults (rolling) keep their own rough blocks."""
    return case["model"] == "static_contact" and is_rough(case)


def check_rough_indentation(name: str, case: dict) -> None:
    """A rough static contact (Appendix B): a sphere pressed onto a 3D block whose top carries
    a synthetic Gaussian surface (kind synthetic with a correlation_length)."""
    spec = case["roughness"]
    if case.get("dimension") != "3d" or case["geometry"]["kind"] != "sphere_on_flat":
        raise ScenarioError(name, "roughness", spec, "not implemented in this version: static_contact presses a "
                            "rough body as a sphere_on_flat in 3d (Appendix B), else smooth bodies")
    if spec.get("kind") != "synthetic" or "correlation_length" not in spec:
        raise ScenarioError(name, "roughness", spec, "not implemented in this version: a rough 3D block carries a "
                            "synthetic Gaussian surface (kind synthetic with a correlation_length)")


def rough_zone(case: dict, profile: str, size: float) -> None:
    """The fine zone of a rough indentation [mm]: the surface drawn at s = correlation_length / 8
    (runin.roughness.strip_heights), elements of two samples (quick: four) on a gridded top
    over |x|, |y| <= w, in whole quick elements (both profiles mesh the same surface). w is the
    widest of 2 a, 3 correlation lengths and sqrt(2 R 8 Rq): there the sphere has risen
    w^2 / (2 R) = 8 Rq above its apex, the peak-to-valley height of a Gaussian surface, so
    that no summit beyond the zone reaches it (Rq = Ra sqrt(pi / 2) where Ra is given). The
    zone is a contact radius a deep (at least four elements), graded at 0.2."""
    spec, mesh = case["roughness"], case.setdefault("mesh", {})
    sample, unit = spec["correlation_length"] / 8.0, spec["correlation_length"] / 2.0
    rq = spec["Rq"] if "Rq" in spec else spec["Ra"] * math.sqrt(math.pi / 2.0)
    reach = max(2.0 * size, 3.0 * spec["correlation_length"], math.sqrt(16.0 * case["geometry"]["radius"] * rq))
    mesh.setdefault("contact_size", sample * (4.0 if profile == "quick" else 2.0))
    mesh.setdefault("zone_half_width", unit * math.ceil(reach / unit - 1e-9))
    mesh.setdefault("zone_depth", max(size, 4.0 * mesh["contact_size"]))
    mesh.setdefault("grading", 0.2)


def elastic_plastic_body(name: str, case: dict) -> tuple[list[list[float]] | None, float | None, float]:
    """The body's yield curve (scenario.hardening_table: [[plastic strain, stress MPa], ...],
    None for an elastic body), its slope past the last row [MPa] and the contact modulus E*
    [MPa], into which an elastic counterface folds (elastic bodies only)."""
    yield_curve = hardening_table(name, case)
    table = yield_curve[0] if yield_curve else None
    tail_slope = yield_curve[1] if yield_curve else None
    E_star = contact_modulus(name, case)
    if isinstance(case["counterface"], dict) and table is not None:
        raise ScenarioError(name, "counterface", case["counterface"],
                            "an elastic counterface is folded into the contact modulus, which holds for "
                            "elastic bodies only: use 'rigid' with a plastic body")
    return table, tail_slope, E_star


def contact_estimate(name: str, case: dict, E_star: float) -> tuple[dict, float, float]:
    """The load (exactly one of normal_force, interference, interference_ratio; a ratio
    becomes an interference of omega_c) and the contact it gives: the derived moduli [MPa],
    the critical state of first yield (critical_state), the Hertz contact of a force (line:
    half width b, Johnson 1985 eq. 4.43-4.44; point: radius a, eq. 4.22-4.23) or the estimate of
    an interference delta (line: 0.7 of the geometric overlap sqrt(2 R delta); point:
    sqrt(R delta)). Returns derived, the contact size estimate and the geometric overlap [mm]."""
    geometry, nu = case["geometry"], case["material"]["nu"]
    R, line = geometry["radius"], case["dimension"] == "plane_strain"
    load = case.setdefault("load", {})
    given = [k for k in ("normal_force", "interference", "interference_ratio") if k in load]
    if len(given) != 1:
        raise ScenarioError(name, "load", load, "expected exactly one of normal_force, interference, interference_ratio")
    derived = {"contact_modulus": E_star, "body_modulus": E_star * (1.0 - nu**2)}
    derived.update(critical_state(case, R, E_star, nu, line))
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
    return derived, size, overlap


#: The load keys of a tangential force applied after the normal load.
TANGENTIAL_LOADS = ("tangential_force", "traction_ratio")


def tangential_load(name: str, case: dict, derived: dict) -> None:
    """Friction of a static or rolling contact: in plane strain Coulomb's stick and slip
    (freefem/include/friction.idp), with a tangential force applied after the normal load
    (load.tangential_force, or load.traction_ratio of the normal force) below friction times
    the normal force, and held while a cylinder rolls (tractive rolling); in 3D stick and slip
    under a tangential force too, and without one the fully sliding traction of a static 3D pin;
    refused in axisymmetry and for a rolling ball (the wear models that start from these
    defaults keep their own). derived["tangential_force"]: Q [N/mm, N in 3D], 0 without one."""
    load, mu = case["load"], case.get("friction")
    given = [k for k in TANGENTIAL_LOADS if k in load]
    derived["tangential_force"] = 0.0
    if case["model"] not in ("static_contact", "rolling_contact"):  # the wear models use their own friction
        return
    if mu is not None and case["model"] == "rolling_contact" and case["dimension"] != "plane_strain":
        raise ScenarioError(name, "friction", mu, "not implemented in this version: rolling with friction (tractive "
                            "rolling) rolls a cylinder in plane_strain")
    if "creep_ratio" in case.get("motion", {}) and (not mu or given or case["model"] != "rolling_contact"):
        raise ScenarioError(name, "motion.creep_ratio", case["motion"]["creep_ratio"], "a rolling cylinder with "
                            "friction rolls at a prescribed creep ratio or tangential force: give friction and "
                            "no load.tangential_force or load.traction_ratio")
    if mu is not None and case["dimension"] == "axisymmetric":
        raise ScenarioError(name, "friction", mu, "not implemented in this version for an axisymmetric static "
                            "contact: friction runs in plane strain or 3d")
    if not given:
        return
    key = given[0]
    if len(given) > 1 or (case["model"] == "rolling_contact" and case["dimension"] != "plane_strain") or not mu:
        raise ScenarioError(name, f"load.{key}", load[key], "expected one of load.tangential_force and "
                            "load.traction_ratio, with friction (a Coulomb coefficient), in plane_strain or "
                            "(static) 3d")
    if case["dimension"] == "3d" and case["geometry"]["kind"] != "sphere_on_flat":
        raise ScenarioError(name, f"load.{key}", load[key], "not implemented in this version: stick and slip in 3d "
                            "under a tangential force presses a sphere_on_flat")
    if key == "traction_ratio" and "normal_force" not in load:
        raise ScenarioError(name, "load.traction_ratio", load[key], "needs load.normal_force (Q is its multiple)")
    Q = load[key] if key == "tangential_force" else load[key] * load["normal_force"]
    if "normal_force" in load and not 0.0 <= Q < mu * load["normal_force"]:
        raise ScenarioError(name, f"load.{key}", load[key], f"expected a tangential force from 0 to below friction x "
                            f"normal force = {mu * load['normal_force']:.6g} {'N' if case['dimension'] == '3d' else 'N/mm'}"
                            f" (beyond it the contact slides)")
    derived["tangential_force"] = Q


def critical_state(case: dict, R: float, E_star: float, nu: float, line: bool) -> dict:
    """The state of first yield of a body with a yield stress Y [MPa], none of an elastic one:
    a line contact's critical interference omega_c and half width b_c [mm] and force per
    length [N/mm] (Green, thesis eq. 3.1-3.2); a point contact's omega_c [mm] and force [N]
    (Kogut & Etsion)."""
    Y = case["material"].get("yield_stress")
    if Y is None:
        return {}
    if line:
        green = analytic.green_line_critical(R, E_star, nu, Y)
        return {"critical_interference": green.interference, "critical_half_width": green.half_width,
                "critical_force": green.force_per_length}
    ke = analytic.kogut_etsion_critical(R, E_star, nu, Y)
    return {"critical_interference": ke.interference, "critical_force": ke.force}


def mesh_sizes(case: dict, res: dict, size: float, overlap: float, plastic: bool) -> None:
    """The fine zone [mm]: elements_per_contact over the contact size estimate, 1.3 times it
    (a plastic body: 1.3 times the geometric overlap where wider) to each side and as deep;
    graded slowly under a plastic body, whose plastic zone reaches about three contact half
    widths deep (omega* = 9)."""
    mesh = case.setdefault("mesh", {})
    n = mesh.setdefault("elements_per_contact", res["elements_per_contact"])
    mesh.setdefault("contact_size", size / n)
    mesh.setdefault("zone_half_width", 1.3 * max(size, overlap if plastic else size))
    mesh.setdefault("zone_depth", mesh["zone_half_width"])
    mesh.setdefault("grading", 0.1 if plastic else 0.3)  # plastic zones reach deep: grade slowly


def block_size(name: str, case: dict) -> None:
    """The block [mm]: 40 zone half widths wide and deep (a pin: its width and radius where
    smaller, in 3D the full hemisphere; 3D: a quarter block, three quarters of that), wider
    than the fine zone, and its coarse element size, an eighth of its half width or depth."""
    geometry, mesh, dimension = case["geometry"], case["mesh"], case["dimension"]
    line, R = dimension == "plane_strain", geometry["radius"]
    span = 40.0 * mesh["zone_half_width"]
    if geometry["kind"] == "pin_on_flat" and dimension == "3d":  # the full hemisphere (check_geometry)
        geometry.setdefault("width", R)
        geometry.setdefault("depth", R)
    elif geometry["kind"] == "pin_on_flat":
        geometry.setdefault("width", min(span, 0.5 * R) * (1 if dimension == "axisymmetric" else 2))
        geometry.setdefault("depth", min(span, R))
    else:
        # 3D: a quarter block (rough: a whole one, 20 zone half widths to each side), graded
        # sooner (the element count grows with the cube of the span).
        solid = dimension == "3d"
        scale = (0.5 if rough_indentation(case) else 0.75) if solid else 1
        geometry.setdefault("width", span * (2 if line else 1) * scale)
        geometry.setdefault("depth", span * scale)
    half_width = geometry["width"] / 2 if line else geometry["width"]
    if mesh["zone_half_width"] >= half_width:
        raise ScenarioError(name, "geometry.width", geometry["width"],
                            f"expected a body wider than the contact zone ({mesh['zone_half_width']:.4g} mm each side)")
    mesh.setdefault("far_size", min(half_width, geometry["depth"]) / 8.0)


def solver_steps(case: dict, res: dict, plastic: bool) -> None:
    """The load program (force or displacement control; a plastic body in the profile's
    load and unload steps, an elastic one in one step), the contact solver's tolerance and
    iterations, and the output: the stress-depth line, three zone half widths deep (at most
    0.9 of the block's depth) [mm], and the VTK fields."""
    solver = case.setdefault("solver", {})
    solver.setdefault("controls", ["force" if "normal_force" in case["load"] else "displacement"])
    solver.setdefault("load_steps", res["load_steps"] if plastic else 1)
    solver.setdefault("unload_steps", res["unload_steps"] if plastic else 0)
    solver.setdefault("tolerance", 1e-9)
    solver.setdefault("max_iterations", 60)
    output = case.setdefault("output", {})
    output.setdefault("depth_line", min(3.0 * case["mesh"]["zone_half_width"], 0.9 * case["geometry"]["depth"]))
    output.setdefault("vtk", True)


static_defaults = defaults  # the name the other models' defaults call
