"""Sliding wear of a rough pin in 3D: asperity-level FE blocks with Archard increments,
cross-checked by a boundary-element loop on the same tip."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"rough_sliding_wear": ["wear", "asperities", "pressure_maps", "worn_profiles"]}
