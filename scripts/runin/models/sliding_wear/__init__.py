"""Sliding wear of a smooth elastic pin (axisymmetric): FE contact blocks with Archard
increments on the surface compliance, remeshing the worn pin between blocks."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

#: The module whose solve_block(case, derived, k, previous, out, log) runs one wear block.
BLOCK_MODULE = "runin.models.sliding_wear.loop"
PLOTS = {"sliding_wear": ["wear", "pressure_distributions"]}


def figures(case: dict) -> list[str]:
    """The pin's plots, and the friction traction's effect where the scenario has friction."""
    return PLOTS["sliding_wear"] + (["friction"] if case.get("friction") else [])


def halving(case: dict) -> dict[str, dict[str, float]]:
    """The halving study's variants (runin.halving): twice the elements per contact radius,
    and both bounds of the Archard increment halved (the stability factor and the wear cap),
    so that the increment halves whichever bound is active."""
    return {"halved_mesh": {"mesh.elements_per_contact": 2},
            "halved_step": {"solver.stability_factor": 0.5, "solver.wear_step_fraction": 0.5}}
