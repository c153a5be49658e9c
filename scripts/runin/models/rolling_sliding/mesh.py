"""The mesh of a smooth ball's wear block: the quarter block with a gridded zone (mm)."""
from __future__ import annotations

import math

from ...meshing import BlockMeshSpec


def block_mesh_spec(case: dict, derived: dict, semi_axis_y: float) -> BlockMeshSpec:
    """Quarter block with a gridded fine zone: zone_factor_x Hertz semi-axes along x (the
    contact narrows as it wears) and zone_factor_y current semi-axes across (it widens), in
    whole grid spacings, so that every block's grid holds the rows of the first."""
    mesh, geometry = case["mesh"], case["geometry"]
    h = mesh["contact_size"]
    zone_x = h * math.ceil(mesh["zone_factor_x"] * derived["hertz_semi_axis_x"] / h - 1e-9)
    zone_y = h * math.ceil(mesh["zone_factor_y"] * semi_axis_y / h - 1e-9)
    return BlockMeshSpec(x_min=0.0, x_max=geometry["width"], y_max=geometry["width"], depth=geometry["depth"],
                         zone_x=(0.0, zone_x), zone_y=zone_y, h_contact=h, h_far=mesh["far_size"],
                         zone_depth=zone_x, grading=mesh["grading"], structured_top=True)


def mesh_specs(case: dict, derived: dict) -> list[tuple[object, object, dict]]:
    """The ball's quarter block and the keys of its gridded zone, for runin.meshability."""
    zone = {"zone": "mesh.zone_factor_x", "zone_y": "mesh.zone_factor_y", "zone_depth": "mesh.zone_factor_x"}
    return [(block_mesh_spec(case, derived, derived["hertz_semi_axis_y"]), None, zone)]
