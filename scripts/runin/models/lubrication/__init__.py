"""Lubricated running-in of two rollers: the load-sharing model (Greenwood-Williamson
asperities with Zhao-Maietta-Chang laws or Greenwood-Tripp pairs, an EHL film, Archard or
film-defect wear) with a FreeFEM EHL reference solve and a sensitivity study."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"lubricated_running_in": ["load_sharing", "ehl_film", "sensitivity"]}


def halving(case: dict) -> dict[str, dict[str, float]]:
    """The halving study's variant (runin.halving): half the asperity wear step (no mesh; the
    EHL reference solve is not part of the history)."""
    return {"halved_step": {"solver.wear_step_fraction": 0.5}}
