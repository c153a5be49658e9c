"""Static contact: load-unload cycles of a rigid counterface pressed into an elastic-plastic
body (plane strain, axisymmetric or 3D), one FreeFEM run per load program."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"static_contact": ["pressure", "history", "profiles", "stress_depth"]}
