"""Shakedown and ratcheting of repeated rolling: the limit of the literature and the criteria
a run is judged by.

Johnson (Contact Mechanics, 1985, section 9.4; Johnson & Jefferis 1963): frictionless line
rolling of an elastic-perfectly plastic body shakes down below a Hertz peak pressure
p0 = 4.0 k (k = sigma_Y / sqrt(3), the yield stress in shear of von Mises); above it the
plastic strain grows by a like amount every pass. With a tangential traction of coefficient
mu = Q / P the surface's limit is p0 = k / mu (the residual stress cannot relieve the surface
shear mu p0), below the subsurface one where mu is large: at mu = 0.5 it is 2.0 k, and the
flow is surface ratcheting. A run's verdict reads the rms change of its plastic shear strain
profile per pass (the first: the profile itself).
"""
import math

#: The shakedown limit of frictionless line rolling, p0 / k (Johnson 1985, section 9.4).
SHAKEDOWN_LIMIT = 4.0
#: The traction coefficients from which the surface limit k / mu is stated here: below it the
#: subsurface branch, which this module does not tabulate, may govern.
SURFACE_TRACTION = 0.4


#: A pass shakes down when the change of the plastic shear strain profile over the last pass
#: is under this share of the profile the first pass left; it ratchets when the last pass
#: changes it by at least RATCHET of what the pass before did (the criteria of the shakedown
#: map in docs/validation.md).
SHAKEDOWN, RATCHET = 0.10, 0.30


def limit(traction: float = 0.0) -> float | None:
    """The shakedown limit p0 / k of line rolling at the traction coefficient Q / P: 4.0
    frictionless, 1 / mu on the surface branch (mu >= SURFACE_TRACTION), else None (not stated)."""
    if traction == 0.0:
        return SHAKEDOWN_LIMIT
    return 1.0 / traction if traction >= SURFACE_TRACTION else None


def expected(ratio: float, traction: float = 0.0) -> str:
    """What the literature expects at p0 = ratio k and traction coefficient `traction`:
    shakedown below the limit, ratchet above ("unknown" where no limit is stated)."""
    bound = limit(traction)
    if bound is None:
        return "unknown"
    return "limit" if math.isclose(ratio, bound) else "shakedown" if ratio < bound else "ratchet"


def verdict(changes: list[float]) -> str:
    """shakedown, ratchet or decaying, from the rms changes of the plastic shear strain
    profile per pass (the first: the profile itself)."""
    if changes[-1] < SHAKEDOWN * changes[0]:
        return "shakedown"
    return "ratchet" if changes[-1] >= RATCHET * changes[-2] else "decaying"
