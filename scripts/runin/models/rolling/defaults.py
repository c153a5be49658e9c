"""Defaults of a rolling_contact scenario: a rigid cylinder rolling over a smooth or rough
block in plane strain, a rigid ball rolling over a block in 3D, and a ball rolling with
slip over a worn plastic flat (a rolling_sliding_wear sphere_on_flat)."""
from __future__ import annotations

import math

from ... import analytic
from ...scenario import PROFILES, ScenarioError, is_rough, required, slip_ratio
from ..static_contact.defaults import static_defaults


def defaults(name: str, case: dict, profile: str) -> dict:
    """The defaults of the scenario's rolling case: the worn flat, the ball or the cylinder."""
    if case["model"] == "rolling_sliding_wear":
        return worn_flat_defaults(name, case, profile)
    if case.get("counterface", "rigid") != "rigid":
        raise ScenarioError(name, "counterface", case["counterface"], "rolling_contact rolls a rigid cylinder or ball")
    if case.get("dimension") == "3d" and case["geometry"]["kind"] == "sphere_on_flat":
        return ball_defaults(name, case, profile)
    return cylinder_defaults(name, case, profile)

def cylinder_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rolling_contact scenario (a rigid cylinder rolling on a smooth or rough
    block in plane strain): those of its static contact, plus the track and its increment,
    and for a rough block its profile (derived body_profile, summits at height 0) with an
    element size that resolves the contact of one asperity."""
    if case.get("dimension") != "plane_strain" or case["geometry"]["kind"] != "cylinder_on_flat":
        raise ScenarioError(name, "dimension", case.get("dimension"),
                            "not implemented in this version: rolling_contact rolls a cylinder_on_flat in plane_strain "
                            "or a sphere_on_flat in 3d")
    rough = case.get("roughness", "none")
    if rough != "none" and "body_profile" in case["geometry"]:
        raise ScenarioError(name, "roughness", rough, "give roughness or geometry.body_profile, not both")
    sized = {key: key in case.get("mesh", {}) for key in ("contact_size", "zone_depth", "grading")}
    derived = static_defaults(name, case, profile)
    b = derived["contact_size_estimate"]
    distance = track_length(name, case, b, "'2 mm'") + 2.0 * lead_in(name, case, b)  # the track centred on the block
    if distance + 8.0 * b > case["geometry"]["width"]:
        raise ScenarioError(name, "motion.rolling_distance", case["motion"]["rolling_distance"],
                            f"expected a lead-in and track that leave 4 contact widths to each side of the block "
                            f"(width {case['geometry']['width']:.4g} mm, lead-in "
                            f"{case['motion']['lead_in_distance']:.4g} mm)")
    case["solver"].setdefault("rolling_step_fraction", PROFILES[profile]["rolling_step_fraction"])
    if rough != "none":
        rough_block_defaults(name, case, derived, sized)
    return derived


def in_half_widths(name: str, case: dict, distance: str, half_widths: str, half_width: float) -> None:
    """motion.<half_widths> times the contact half width (3D: radius) of the Hertz estimate,
    `half_width` [mm], becomes motion.<distance> (the resolved scenario keeps the distance)."""
    motion = case.setdefault("motion", {})
    if half_widths in motion:
        if distance in motion:
            raise ScenarioError(name, f"motion.{half_widths}", motion[half_widths],
                                f"give motion.{distance} or motion.{half_widths}, not both")
        motion[distance] = motion.pop(half_widths) * half_width


def track_length(name: str, case: dict, half_width: float, example: str) -> float:
    """The rolled track per pass [mm]: motion.rolling_distance, or motion.rolling_half_widths
    (in_half_widths of `half_width` [mm])."""
    in_half_widths(name, case, "rolling_distance", "rolling_half_widths", half_width)
    return required(name, case, "motion.rolling_distance", f"{example}, or motion.rolling_half_widths: 30")


def lead_in(name: str, case: dict, half_width: float) -> float:
    """The distance rolled before the track each pass [mm] (none by default): the rolled
    path's entry transient lies there, and the track's metrics start after it.
    motion.lead_in_distance, or motion.lead_in_half_widths (in_half_widths of `half_width`)."""
    in_half_widths(name, case, "lead_in_distance", "lead_in_half_widths", half_width)
    motion = case["motion"]
    motion.setdefault("lead_in_distance", 0.0)
    if motion["lead_in_distance"] < 0.0:
        raise ScenarioError(name, "motion.lead_in_distance", motion["lead_in_distance"], "expected a length >= 0")
    return motion["lead_in_distance"]


def ball_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rigid ball rolling over a smooth or rough elastic-plastic block in 3D
    (runin.models.rolling.solve): the ball's Hertz contact (radius a), a whole block with a gridded fine
    zone over the track and the rough strip beside it, and the rolling step. A rough block
    carries a synthetic Gaussian surface, drawn at correlation_length / 8 over the strip
    (runin.models.rolling.solve.strip_map): elements of two samples (quick: four), a strip of half width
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
    derived = static_defaults(name, case, profile)
    a, mesh, geometry = derived["contact_size_estimate"], case["mesh"], case["geometry"]
    distance = track_length(name, case, a, "'0.3 mm'") + 2.0 * lead_in(name, case, a)  # a zone symmetric about 0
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


def rough_block_defaults(name: str, case: dict, derived: dict, sized: dict) -> None:
    """Element size and profile of a rough rolling block. Artificial rows: the contact of one
    asperity with the cylinder (radius 1/R' = 1/R + 1/R_as, 0.7 times the geometric overlap
    at the interference, or the Hertz width at the force) sizes the elements (over the
    elements per contact), the rolling step and a fine zone four such widths deep; random and
    measured surfaces: their sample spacing sizes the elements. The profile spans the block,
    with a summit of the rows at the middle of the track (x = 0)."""
    import numpy as np

    from ... import roughness as rough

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


def worn_flat_defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a rigid ball rolling with slip over a rough elastic-plastic flat, the worn
    body (ch5_jamari_rolling_sliding; runin.models.rolling.solve with wear): each revolution is one pass
    over the track (load.passes = motion.revolutions), and every rolling step wears the
    strip by Archard's law over the step's sliding distance, dh = k_D p slip dx (eq. 5.3:
    the flat's points slide slip dx while the contact moves dx over them); otherwise the
    defaults of the 3D rolling model."""
    if case.get("dimension") != "3d":
        raise ScenarioError(name, "dimension", case.get("dimension"), "a ball rolling on a worn flat runs in 3d")
    if case.get("counterface", "rigid") != "rigid":
        raise ScenarioError(name, "counterface", case["counterface"], "the ball on a plastic worn flat is rigid")
    slip = slip_ratio(name, case)
    revolutions = case["motion"]["revolutions"]
    if revolutions != int(revolutions) or revolutions < 1:
        raise ScenarioError(name, "motion.revolutions", revolutions, "expected a whole number of passes (>= 1)")
    load = case.setdefault("load", {})
    if load.get("passes", revolutions) != revolutions:
        raise ScenarioError(name, "load.passes", load["passes"], "one pass per revolution: give motion.revolutions only")
    load["passes"] = int(revolutions)
    derived = ball_defaults(name, case, profile)
    derived["slip"] = slip
    return derived
