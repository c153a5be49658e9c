"""Static contact: load-unload cycles of a rigid counterface pressed into an elastic-plastic
body (plane strain, axisymmetric or 3D), one FreeFEM run per load program."""
from .defaults import defaults, rough_indentation  # noqa: F401  (defaults: the face the registry calls)

PLOTS = {"static_contact": ["pressure", "history", "profiles", "stress_depth"]}
#: The kinematics by dimension (runin.resolve.check_kinematics): finite strain is the updated
#: Lagrangian of freefem/include/finite_strain.idp, in every dimension (the 2D and 3D drivers
#: share it).
KINEMATICS = {dimension: ("small_strain", "finite_strain") for dimension in ("plane_strain", "axisymmetric", "3d")}
#: A rough body's plots besides (rule rough_maps; Appendix B).
ROUGH_PLOTS = ["contact_map", "residual_topography", "contact_area"]


def figures(case: dict) -> list[str]:
    """The static plots, the mesh study's where the scenario has one (mesh.study), and a
    rough body's maps."""
    return (PLOTS["static_contact"] + (["mesh_study"] if case["mesh"].get("study") else [])
            + (ROUGH_PLOTS if rough_indentation(case) else []))


def halving(case: dict) -> dict[str, dict[str, float]]:
    """The halving study's variants (runin.halving): twice the elements per contact size, and
    for a plastic body (more than one load step) twice the load and unload steps."""
    found = {"halved_mesh": {"mesh.elements_per_contact": 2}}
    if case["solver"]["load_steps"] > 1:
        found["halved_step"] = {"solver.load_steps": 2, "solver.unload_steps": 2}
    return found
