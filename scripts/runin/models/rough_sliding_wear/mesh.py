"""The mesh of a rough pin's wear block: the full block under the tip's grid (mm)."""
from __future__ import annotations

from ...meshing import BlockMeshSpec


def block_mesh_spec(case: dict) -> BlockMeshSpec:
    """The full block with a gridded fine zone of zone_half_width either side of the apex
    in x and y, a thin fine layer (mesh.zone_depth) under it."""
    mesh, geometry = case["mesh"], case["geometry"]
    half = mesh["zone_half_width"]
    return BlockMeshSpec(x_min=-geometry["width"], x_max=geometry["width"], y_max=geometry["width"],
                         depth=geometry["depth"], zone_x=(-half, half), zone_y=half, h_contact=mesh["contact_size"],
                         h_far=mesh["far_size"], zone_depth=mesh["zone_depth"], grading=mesh["grading"],
                         structured_top=True, full=True)


def mesh_specs(case: dict, derived: dict) -> list[tuple[object, object, dict]]:
    """The rough pin's block and the keys of its gridded zone, for runin.meshability."""
    zone = {"zone": "mesh.zone_half_width", "zone_y": "mesh.zone_half_width", "zone_depth": "mesh.zone_depth"}
    return [(block_mesh_spec(case), None, zone)]
