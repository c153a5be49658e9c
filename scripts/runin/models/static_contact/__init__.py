"""Static contact: load-unload cycles of a rigid counterface pressed into an elastic-plastic
body (plane strain, axisymmetric or 3D), one FreeFEM run per load program."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"static_contact": ["pressure", "history", "profiles", "stress_depth"]}


def figures(case: dict) -> list[str]:
    """The static plots, and the mesh study's where the scenario has one (mesh.study)."""
    return PLOTS["static_contact"] + (["mesh_study"] if case["mesh"].get("study") else [])
