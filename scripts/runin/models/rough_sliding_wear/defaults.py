"""Defaults of a rough pin sliding in 3D (runin.models.rough_sliding_wear.loop)."""
from __future__ import annotations

import math

from ... import analytic
from ...scenario import PROFILES, ScenarioError, contact_modulus, required, wear_rate


def defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rough pin in 3D (runin.models.rough_sliding_wear.loop): an elastic pin with
    artificial caps or a synthetic surface on its tip, sliding on a flat of like material.
    The contact grid's spacing resolves the roughness (artificial: pitch / elements_per_pitch
    (20, quick 10); synthetic: correlation_length / 8, quick / 4), and the grid spans
    mesh.zone_half_width either side of the apex, in whole spacings (artificial: 1.35
    pitches, so that the diagonal neighbours of the centre cap lie inside; synthetic:
    sqrt(2 R 2 Rq), where the pin's curvature lowers the surface by twice its Rq, in whole
    quick spacings, so that both profiles mesh the same surface); a full block (no symmetry),
    x and y in [-8, 8] zone half widths, 8 deep. Returns the derived values (solver units)."""
    check_rough_pin(name, case)
    R, E_star, hz = pin_contact(name, case)
    quick = profile == "quick"
    contact_grid(name, case, R, quick)
    block_size(case)
    wear_loop_steps(case, PROFILES[profile], quick)
    case.setdefault("output", {}).setdefault("vtk", True)
    # the flat block of Young's modulus E* (1 - nu^2) and the pin's nu has the contact modulus E*
    return {"contact_modulus": E_star, "body_modulus": E_star * (1.0 - case["material"]["nu"] ** 2),
            "hertz_radius": hz.radius, "hertz_max_pressure": hz.max_pressure, "hertz_approach": hz.approach}


def check_rough_pin(name: str, case: dict) -> None:
    """An elastic pin_on_flat whose tip carries spherical artificial caps or a Gaussian
    synthetic surface (not a height map file)."""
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


def pin_contact(name: str, case: dict) -> tuple[float, float, analytic.HertzPoint]:
    """The pin's radius R [mm], the contact modulus E* [MPa] and the Hertz contact of the
    smooth tip under the normal force [N] (Johnson 1985, eq. 4.22-4.23: radius [mm], maximum
    pressure [MPa], approach [mm]); the sliding distance and wear rate are required."""
    R = required(name, case, "geometry.radius", "'0.794 mm'")
    F = required(name, case, "load.normal_force", "'200 mN'")
    required(name, case, "motion.sliding_distance", "'20 m'")
    wear_rate(name, case)
    E_star = contact_modulus(name, case)
    return R, E_star, analytic.hertz_point(F, R, E_star)


def contact_grid(name: str, case: dict, R: float, quick: bool) -> None:
    """The contact grid's spacing mesh.contact_size [mm] and its half width
    mesh.zone_half_width in whole spacings (see defaults), the fine layer under it four
    spacings deep."""
    spec, mesh = case["roughness"], case.setdefault("mesh", {})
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


def block_size(case: dict) -> None:
    """The full block [mm]: x and y in [-width, width] with a width of 8 zone half widths, as
    deep, its coarse elements a quarter of the width."""
    geometry, mesh = case["geometry"], case["mesh"]
    geometry.setdefault("width", 8.0 * mesh["zone_half_width"])
    geometry.setdefault("depth", geometry["width"])
    mesh.setdefault("far_size", geometry["width"] / 4.0)


def wear_loop_steps(case: dict, res: dict, quick: bool) -> None:
    """The wear loop's blocks (quick: one), its increment control (stability factor, the
    profile's wear step and increment fractions) and the contact solver's tolerance and
    iterations."""
    solver = case.setdefault("solver", {})
    solver.setdefault("wear_blocks", 1 if quick else 4)  # a block start's FE solve gives fields only
    solver.setdefault("stability_factor", 0.5)
    solver.setdefault("wear_step_fraction", res["rolling_sliding_increment_fraction"])
    solver.setdefault("increment_fraction", res["rolling_sliding_increment_fraction"])
    solver.setdefault("tolerance", 1e-10)
    solver.setdefault("max_iterations", 60)
