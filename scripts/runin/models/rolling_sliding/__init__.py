"""Rolling-sliding wear of an elastic ball or ellipsoid on a cylinder in 3D: FE blocks with
Archard increments over each revolution's sliding distance, cross-checked by a
boundary-element loop."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

#: The module whose solve_block(case, derived, k, previous, out, log) runs one wear block.
BLOCK_MODULE = "runin.models.rolling_sliding.loop"
PLOTS = {"rolling_sliding_wear": ["wear", "pressure_maps", "worn_profiles"]}


def halving(case: dict) -> dict[str, dict[str, float]]:
    """The halving study's variants (runin.halving): twice the elements per Hertz semi-axis,
    and the three bounds of the wear increment halved (stability factor, wear cap, longest
    increment), so that the increment halves whichever bound is active."""
    return {"halved_mesh": {"mesh.elements_per_contact": 2},
            "halved_step": {"solver.stability_factor": 0.5, "solver.wear_step_fraction": 0.5,
                            "solver.increment_fraction": 0.5}}
