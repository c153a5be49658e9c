"""Sliding wear of a smooth elastic pin (axisymmetric): FE contact blocks with Archard
increments on the surface compliance, remeshing the worn pin between blocks."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

#: The module whose solve_block(case, derived, k, previous, out, log) runs one wear block.
BLOCK_MODULE = "runin.models.sliding_wear.loop"
PLOTS = {"sliding_wear": ["wear", "pressure_distributions"]}


def figures(case: dict) -> list[str]:
    """The pin's plots, and the friction traction's effect where the scenario has friction."""
    return PLOTS["sliding_wear"] + (["friction"] if case.get("friction") else [])
