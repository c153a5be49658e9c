"""Rolling contact: a rigid cylinder (plane strain) or ball (3D) rolling passes over an
elastic-plastic block, smooth or rough, with Archard wear in every rolling step when the
ball rolls with slip over a worn flat."""
from .defaults import defaults  # noqa: F401  (the face the registry calls)

PLOTS = {"rolling_contact": ["rolling"]}
