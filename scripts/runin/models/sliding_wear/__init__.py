"""Sliding wear of a smooth elastic pin (axisymmetric): FE contact blocks with Archard
increments on the surface compliance, remeshing the worn pin between blocks."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"sliding_wear": ["wear", "pressure_distributions"]}
