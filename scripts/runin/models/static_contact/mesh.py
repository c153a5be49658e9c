"""The meshes of a static contact: the half body (2D) or the quarter block (3D) sized from the
scenario, with the body's undeformed top (mm)."""
from __future__ import annotations

import numpy as np

from ...meshing import BlockMeshSpec, BodyMeshSpec
from .defaults import TANGENTIAL_LOADS, rough_indentation


def body_profile(case: dict, derived: dict):
    """Undeformed top y(x) [mm] of the body, or None for a flat top."""
    geometry = case["geometry"]
    if "body_profile" in derived:
        x, z = derived["body_profile"]
        return lambda xs: np.interp(xs, x, z)
    if geometry["kind"] != "pin_on_flat":
        return None
    R = geometry["radius"]
    return lambda x: -(R - np.sqrt(np.maximum(R**2 - np.asarray(x) ** 2, 0.0)))


def mesh_spec(case: dict, contact_size: float | None = None) -> BodyMeshSpec:
    """Half body (symmetry or axis at x = 0) for the static cases, the whole body under
    Coulomb friction (which the tangential load makes asymmetric); sizes from the scenario."""
    geometry, mesh = case["geometry"], case["mesh"]
    line = case["dimension"] == "plane_strain"
    half_width = geometry["width"] / 2 if line else geometry["width"]
    h = contact_size or mesh["contact_size"]
    zone = min(max(mesh["zone_half_width"], h), 0.5 * half_width)
    whole = coulomb_friction(case) > 0.0
    return BodyMeshSpec(x_min=-half_width if whole else 0.0, x_max=half_width, depth=geometry["depth"],
                        zone=(-zone if whole else 0.0, zone), h_contact=h, h_far=max(mesh["far_size"], h),
                        zone_depth=mesh["zone_depth"], grading=mesh["grading"], axis=not whole)


def tangentially_loaded(case: dict) -> bool:
    """The scenario applies a tangential force after the normal load."""
    return any(key in case["load"] for key in TANGENTIAL_LOADS)


def sliding_friction(case: dict) -> float:
    """Coulomb coefficient of the traction mu p along +x in a 3D static solve without a
    tangential force (0: none)."""
    solid = case["dimension"] == "3d" and not tangentially_loaded(case)
    return float(case.get("friction") or 0.0) if solid else 0.0


def coulomb_friction(case: dict) -> float:
    """Coulomb coefficient of the stick and slip of a plane-strain static or rolling contact,
    or of a 3D static one under a tangential force (freefem/include/friction.idp; 0:
    frictionless)."""
    plane = case["model"] in ("static_contact", "rolling_contact") and case["dimension"] == "plane_strain"
    solid = case["model"] == "static_contact" and case["dimension"] == "3d" and tangentially_loaded(case)
    return float(case.get("friction") or 0.0) if plane or solid else 0.0


def block_spec(case: dict, contact_size: float | None = None) -> BlockMeshSpec:
    """Quarter block (symmetry planes x = 0 and y = 0) of a 3D static case, or the half block
    (symmetric in y only) when friction along x breaks the symmetry in x; a rough block has
    no symmetry: the whole block, its top gridded over the fine zone (the height map's nodes);
    so is the top of a half block under Coulomb friction (runin.histories.stick_radius)."""
    geometry, mesh = case["geometry"], case["mesh"]
    h = contact_size or mesh["contact_size"]
    zone = min(max(mesh["zone_half_width"], h), 0.5 * geometry["width"])
    if rough_indentation(case):
        return BlockMeshSpec(x_min=-geometry["width"], x_max=geometry["width"], y_max=geometry["width"],
                             depth=geometry["depth"], zone_x=(-zone, zone), zone_y=zone, h_contact=h,
                             h_far=max(mesh["far_size"], h), zone_depth=mesh["zone_depth"], grading=mesh["grading"],
                             structured_top=True, full=True)
    coulomb = coulomb_friction(case) > 0.0
    half = coulomb or sliding_friction(case) > 0.0
    return BlockMeshSpec(x_min=-geometry["width"] if half else 0.0, x_max=geometry["width"], y_max=geometry["width"],
                         depth=geometry["depth"], zone_x=(-zone if half else 0.0, zone), zone_y=zone, h_contact=h,
                         h_far=max(mesh["far_size"], h), zone_depth=mesh["zone_depth"], grading=mesh["grading"],
                         structured_top=coulomb)


def study_sizes(case: dict, derived: dict) -> list[tuple[str, float]]:
    """Element sizes of the mesh study [mm], labelled by their definition (e.g. '0.01 R', 'b/20')."""
    study = case["mesh"].get("study") or {}
    R, b = case["geometry"]["radius"], derived["contact_size_estimate"]
    sizes = [(f"{f:g} R", f * R) for f in study.get("radius_fractions", [])]
    sizes += [(f"b/{1 / f:g}", f * b) for f in study.get("width_fractions", [])]
    return sizes


def mesh_specs(case: dict, derived: dict) -> list[tuple[object, object, dict]]:
    """The body (and the mesh study's bodies) as (spec, top profile, the keys that set its
    fine zone and element size), for runin.meshability."""
    if case["dimension"] == "3d":
        keys = {"zone": "mesh.zone_half_width", "zone_y": "mesh.zone_half_width", "zone_depth": "mesh.zone_depth"}
        spec = block_spec(case)
        return [(spec, None, keys if spec.structured_top else {})]
    top, keys = body_profile(case, derived), {"zone": "mesh.zone_half_width"}
    study = [(mesh_spec(case, size), top, dict(keys, contact_size="mesh.study")) for _, size in study_sizes(case, derived)]
    return [(mesh_spec(case), top, keys)] + study
