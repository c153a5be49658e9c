"""Rolling-sliding wear of an elastic ball or ellipsoid on a cylinder in 3D: FE blocks with
Archard increments over each revolution's sliding distance, cross-checked by a
boundary-element loop."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

#: The module whose solve_block(case, derived, k, previous, out, log) runs one wear block.
BLOCK_MODULE = "runin.models.rolling_sliding.loop"
PLOTS = {"rolling_sliding_wear": ["wear", "pressure_maps", "worn_profiles"]}


def halving(case: dict) -> dict[str, dict[str, float]]:
    """The halving study's variants (runin.halving): twice the elements per Hertz semi-axis,
    and half the wear step per block."""
    return {"halved_mesh": {"mesh.elements_per_contact": 2}, "halved_step": {"solver.wear_step_fraction": 0.5}}
