"""Shakedown and ratcheting of repeated rolling: the limit of the literature and the criteria
a run is judged by.

Johnson (Contact Mechanics, 1985, section 9.4; Johnson & Jefferis 1963): frictionless line
rolling of an elastic-perfectly plastic body shakes down below a Hertz peak pressure
p0 = 4.0 k (k = sigma_Y / sqrt(3), the yield stress in shear of von Mises); above it the
plastic strain grows by a like amount every pass. A run's verdict reads the rms change of
its plastic shear strain profile per pass (the first: the profile itself).
"""
import math

#: The shakedown limit of frictionless line rolling, p0 / k (Johnson 1985, section 9.4).
SHAKEDOWN_LIMIT = 4.0


#: A pass shakes down when the change of the plastic shear strain profile over the last pass
#: is under this share of the profile the first pass left; it ratchets when the last pass
#: changes it by at least RATCHET of what the pass before did (the criteria of the shakedown
#: map in docs/validation.md).
SHAKEDOWN, RATCHET = 0.10, 0.30


def expected(ratio: float) -> str:
    """What the literature expects at p0 = ratio k: shakedown below the limit, ratchet above."""
    return "limit" if math.isclose(ratio, SHAKEDOWN_LIMIT) else "shakedown" if ratio < SHAKEDOWN_LIMIT else "ratchet"


def verdict(changes: list[float]) -> str:
    """shakedown, ratchet or decaying, from the rms changes of the plastic shear strain
    profile per pass (the first: the profile itself)."""
    if changes[-1] < SHAKEDOWN * changes[0]:
        return "shakedown"
    return "ratchet" if changes[-1] >= RATCHET * changes[-2] else "decaying"
