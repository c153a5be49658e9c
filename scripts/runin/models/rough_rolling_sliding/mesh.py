"""The mesh of a rough ball's wear block: the half block with the asperity grid (mm)."""
from __future__ import annotations

import math

from ...meshing import BlockMeshSpec


def block_mesh_spec(case: dict, derived: dict) -> BlockMeshSpec:
    """Half block (mirrored at y = 0) with a gridded fine zone of zone_factor_x Hertz
    semi-axes either side of x = 0 and zone_factor_y across, in whole grid spacings, a thin
    fine layer (mesh.zone_depth) under it."""
    mesh, geometry = case["mesh"], case["geometry"]
    h = mesh["contact_size"]
    zone_x = h * math.ceil(mesh["zone_factor_x"] * derived["hertz_semi_axis_x"] / h - 1e-9)
    zone_y = h * math.ceil(mesh["zone_factor_y"] * derived["hertz_semi_axis_y"] / h - 1e-9)
    return BlockMeshSpec(x_min=-geometry["width"], x_max=geometry["width"], y_max=geometry["width"],
                         depth=geometry["depth"], zone_x=(-zone_x, zone_x), zone_y=zone_y, h_contact=h,
                         h_far=mesh["far_size"], zone_depth=mesh["zone_depth"], grading=mesh["grading"],
                         structured_top=True)


def mesh_specs(case: dict, derived: dict) -> list[tuple[object, object, dict]]:
    """The rough ball's half block and the keys of its gridded zone, for runin.meshability."""
    zone = {"zone": "mesh.zone_factor_x", "zone_y": "mesh.zone_factor_y", "zone_depth": "mesh.zone_depth"}
    return [(block_mesh_spec(case, derived), None, zone)]
