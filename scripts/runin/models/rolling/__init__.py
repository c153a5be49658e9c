"""Rolling contact: a rigid cylinder (plane strain) or ball (3D) rolling passes over an
elastic-plastic block, smooth or rough, with Archard wear in every rolling step when the
ball rolls with slip over a worn flat."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"rolling_contact": ["rolling"]}


def halving(case: dict) -> dict[str, dict[str, float]]:
    """The halving study's variants (runin.halving): twice the elements per contact half
    width, and half the rolling step."""
    return {"halved_mesh": {"mesh.elements_per_contact": 2}, "halved_step": {"solver.rolling_step_fraction": 0.5}}
