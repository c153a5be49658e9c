"""Sliding wear of a rough pin in 3D: asperity-level FE blocks with Archard increments,
cross-checked by a boundary-element loop on the same tip."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

#: The module whose solve_block(case, derived, k, previous, out, log) runs one wear block.
BLOCK_MODULE = "runin.models.rough_sliding_wear.loop"
PLOTS = {"rough_sliding_wear": ["wear", "asperities", "pressure_maps", "worn_profiles"]}
