"""Lubricated running-in of two rollers: the load-sharing model (Greenwood-Williamson
asperities, Zhao-Maietta-Chang laws, an EHL film) with a FreeFEM EHL reference solve."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"lubricated_running_in": ["load_sharing", "ehl_film"]}
