"""Defaults of a rolling_sliding_wear scenario: an elastic ball or ellipsoid on a cylinder,
smooth (runin.models.rolling_sliding.loop) or with artificial asperities (runin.models.rough_rolling_sliding.loop)."""
from __future__ import annotations

from ... import analytic
from ...scenario import (
    PROFILES,
    ScenarioError,
    contact_modulus,
    get,
    is_rough,
    required,
    slip_ratio,
    smooth_elastic_only,
)


def defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rolling_sliding_wear scenario (an elastic ball or ellipsoid, the worn
    body, on a cylinder, in 3D with the equivalent modulus): the Hertz contact of the gap's
    principal radii, a quarter block about 30 lateral semi-axes wide with a gridded fine zone
    (elements per contact along the short semi-axis a_x), the blocks and the increment
    control of the wear loop (runin.models.rolling_sliding.loop). With artificial asperities
    (runin.models.rough_rolling_sliding.loop): a half block 30 Hertz semi-axes wide, its zone's grid
    elements_per_pitch spacings per asperity pitch. Returns the derived values (solver units)."""
    rough = check_body(name, case)
    E_star, hz, slip = hertz_contact(name, case)
    res = PROFILES[profile]
    mesh_and_block(case, res, hz, rough)
    wear_loop_steps(name, case, res)
    case.setdefault("output", {}).setdefault("vtk", True)
    nu = case["material"]["nu"]
    return {"contact_modulus": E_star, "body_modulus": E_star * (1.0 - nu**2), "hertz_semi_axis_x": hz.semi_axis_x,
            "hertz_semi_axis_y": hz.semi_axis_y, "hertz_max_pressure": hz.max_pressure, "hertz_approach": hz.approach,
            "slip": slip}


def check_body(name: str, case: dict) -> bool:
    """A ball or ellipsoid on a cylinder in 3D: elastic and smooth, or with spherical
    artificial asperities (spherical_asperities_only); returns whether it is rough."""
    geometry = case["geometry"]
    kinds = {"ball_on_cylinder", "ellipsoid_on_cylinder"}
    if geometry["kind"] not in kinds:
        raise ScenarioError(name, "geometry.kind", geometry["kind"], f"rolling_sliding_wear models one of {sorted(kinds)}")
    if case.get("dimension") != "3d":
        raise ScenarioError(name, "dimension", case.get("dimension"), "rolling_sliding_wear runs in 3d")
    rough = is_rough(case)
    if rough:
        spherical_asperities_only(name, case)
    else:
        smooth_elastic_only(name, case, "rolling-sliding wear loop")
    return rough


def hertz_contact(name: str, case: dict) -> tuple[float, analytic.HertzElliptic, float]:
    """The contact modulus E* [MPa], the elliptical Hertz contact (Johnson 1985, eq. 3.33-3.36:
    semi-axes [mm], maximum pressure [MPa], approach [mm]) of the normal force [N] on the
    crossed radii of ball (or ellipsoid, lateral radius radius_y) and cylinder, and the
    slip ratio; the run lasts whole revolutions."""
    geometry = case["geometry"]
    R = required(name, case, "geometry.radius", "'4 mm'")
    R_c = required(name, case, "geometry.counter_radius", "'4 mm'")
    if geometry["kind"] == "ellipsoid_on_cylinder":
        required(name, case, "geometry.radius_y", "'125 mm'")
    F = required(name, case, "load.normal_force", "'300 N'")
    slip = slip_ratio(name, case)
    if not float(case["motion"]["revolutions"]).is_integer():
        raise ScenarioError(name, "motion.revolutions", case["motion"]["revolutions"], "expected whole revolutions")
    E_star = contact_modulus(name, case)
    hz = analytic.hertz_elliptic(F, *analytic.crossed_radii(R, R_c, geometry.get("radius_y")), E_star)
    return E_star, hz, slip


def mesh_and_block(case: dict, res: dict, hz: analytic.HertzElliptic, rough: bool) -> None:
    """The fine zone's grid [mm] (smooth: elements_per_contact along the Hertz semi-axis a_x,
    the zone zone_factor_x, zone_factor_y = 1.3 semi-axes to each side; rough:
    elements_per_pitch per asperity pitch, a thin fine layer, the zone 2.5 semi-axes to each
    side) and the block, 30 (smooth: 30 zone_factor_y) of the larger Hertz semi-axis wide and
    deep, its coarse elements an eighth of its width."""
    mesh, geometry = case.setdefault("mesh", {}), case["geometry"]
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


def wear_loop_steps(name: str, case: dict, res: dict) -> None:
    """The wear loop's blocks (each saved revolution ends one), its increment control
    (increment and wear step fractions, stability factor) and the contact solver's tolerance
    and iterations."""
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


def spherical_asperities_only(name: str, case: dict) -> None:
    """The rough rolling-sliding loop (runin.models.rough_rolling_sliding.loop): an elastic ball with
    spherical artificial asperities."""
    spec = case["roughness"]
    if spec.get("kind") != "artificial" or spec.get("shape", "spherical") != "spherical":
        raise ScenarioError(name, "roughness", spec, "not implemented in this version: the rough rolling-sliding "
                            "wear loop runs artificial spherical asperities ({kind: artificial, radius, height, pitch})")
    if case["material"].get("yield_stress") is not None:
        raise ScenarioError(name, "material.yield_stress", case["material"]["yield_stress"],
                            "the rolling-sliding wear loop of a plastic body is not implemented in this version")
