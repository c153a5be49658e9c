"""The mesh of a sliding pin's wear block: the worn pin's half body (mm)."""
from __future__ import annotations

import math

from ...meshing import BodyMeshSpec


def block_mesh_spec(case: dict, contact_radius: float) -> tuple[BodyMeshSpec, float]:
    """Mesh of one block: a fine zone of `wear_zone_factor` current contact radii at the
    element size of the fresh Hertz contact (the same resolution in every block, so that a
    remesh changes the geometry only), the body of the scenario; returns it with the
    compliance zone radius."""
    mesh, geometry = case["mesh"], case["geometry"]
    h = mesh["contact_size"]
    # A whole number of elements: the zone's vertices lie on the grid r = i h of every block.
    zone = h * math.ceil(mesh["wear_zone_factor"] * contact_radius / h)
    spec = BodyMeshSpec(x_min=0.0, x_max=geometry["width"], depth=geometry["depth"], zone=(0.0, zone),
                        h_contact=h, h_far=max(mesh["far_size"], h), zone_depth=zone, grading=mesh["grading"],
                        axis=True)
    return spec, zone


def mesh_specs(case: dict, derived: dict) -> list[tuple[object, object, dict]]:
    """The first block's pin (its fine zone set by mesh.wear_zone_factor), for runin.meshability."""
    from ..static_contact.mesh import body_profile

    fresh = block_mesh_spec(case, derived["hertz_radius"])[0]
    return [(fresh, body_profile(case, derived), {"zone": "mesh.wear_zone_factor"})]
