"""Rolling-sliding wear of a ball with artificial asperities: asperity rows per FE block,
cross-checked by a boundary-element loop. Its defaults are those of the smooth ball
(runin.models.rolling_sliding), which size the grid by the asperity pitch."""
from ..rolling_sliding.defaults import defaults  # noqa: F401  (the face the registry calls)

#: The module whose solve_block(case, derived, k, previous, out, log) runs one wear block.
BLOCK_MODULE = "runin.models.rough_rolling_sliding.loop"
PLOTS = {"rough_rolling_sliding_wear": ["wear", "asperities", "pressure_maps", "worn_profiles"]}
