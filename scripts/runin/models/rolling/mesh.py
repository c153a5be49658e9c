"""The meshes of a rolling contact: the whole block with a fine zone over the track (mm)."""
from __future__ import annotations

import math

from ...meshing import BlockMeshSpec, BodyMeshSpec


def track(case: dict, derived: dict) -> tuple[float, float, float]:
    """Start and end of the rolled track, centred on the block, and the increment [mm]
    (rolling_step_fraction of the contact size; in 3D at least rolling_step_min_elements
    elements)."""
    length = case["motion"]["rolling_distance"]
    step = case["solver"]["rolling_step_fraction"] * derived["contact_size_estimate"]
    if is_3d(case):
        step = max(step, case["solver"]["rolling_step_min_elements"] * case["mesh"]["contact_size"])
    return -0.5 * length, 0.5 * length, step


def rolled_from(case: dict, derived: dict) -> float:
    """Where each pass starts rolling [mm]: the lead-in (motion.lead_in_distance) before the
    track's start, rounded up to whole rolling steps, so that the track's steps fall where
    they fall without one."""
    x0, _, step = track(case, derived)
    return x0 - step * math.ceil(case["motion"].get("lead_in_distance", 0.0) / step - 1e-9)


def mesh_spec(case: dict, derived: dict) -> BodyMeshSpec:
    """The whole block; a fine zone over the lead-in and the track and two contact widths beyond."""
    geometry, mesh = case["geometry"], case["mesh"]
    x0, x1 = rolled_from(case, derived), track(case, derived)[1]
    margin = 2.0 * derived["contact_size_estimate"]
    return BodyMeshSpec(x_min=-0.5 * geometry["width"], x_max=0.5 * geometry["width"], depth=geometry["depth"],
                        zone=(x0 - margin, x1 + margin), h_contact=mesh["contact_size"],
                        h_far=max(mesh["far_size"], mesh["contact_size"]), zone_depth=mesh["zone_depth"],
                        grading=mesh["grading"], axis=False)


def block_spec(case: dict, derived: dict) -> BlockMeshSpec:
    """3D: the whole block (a rough strip has no symmetry), its top gridded over the fine
    zone |x| <= zone_length, |y| <= zone_half_width."""
    geometry, mesh = case["geometry"], case["mesh"]
    width, zone = geometry["width"], derived["zone_length"]
    return BlockMeshSpec(x_min=-width, x_max=width, y_max=width, depth=geometry["depth"], zone_x=(-zone, zone),
                         zone_y=mesh["zone_half_width"], h_contact=mesh["contact_size"],
                         h_far=max(mesh["far_size"], mesh["contact_size"]), zone_depth=mesh["zone_depth"],
                         grading=mesh["grading"], structured_top=True, full=True)


def is_3d(case: dict) -> bool:
    """A ball rolling over a block in 3D (else a cylinder in plane strain)."""
    return case.get("dimension") == "3d"


def mesh_specs(case: dict, derived: dict) -> list[tuple[object, object, dict]]:
    """The rolled block and the keys that set its fine zone, for runin.meshability."""
    from ..static_contact.mesh import body_profile

    if is_3d(case):
        zone = {"zone": "motion.rolling_distance", "zone_y": "mesh.zone_half_width", "zone_depth": "mesh.zone_depth"}
        return [(block_spec(case, derived), None, zone)]
    return [(mesh_spec(case, derived), body_profile(case, derived), {"zone": "motion.rolling_distance"})]
