"""Defaults of a smooth sliding_wear scenario (an elastic axisymmetric pin on a flat)."""
from __future__ import annotations

from ...scenario import (
    PROFILES,
    ScenarioError,
    required,
    smooth_elastic_only,
    wear_rate,
)
from ..static_contact.defaults import static_defaults


def defaults(name: str, case: dict, profile: str) -> dict:
    """Defaults of a sliding_wear scenario (an elastic axisymmetric pin on a flat): those of its
    static contact, plus the blocks and the increment control of the wear loop."""
    if case["geometry"]["kind"] != "pin_on_flat" or case.get("dimension") != "axisymmetric":
        raise ScenarioError(name, "dimension", case.get("dimension"),
                            "not implemented in this version: sliding_wear runs an axisymmetric pin_on_flat")
    smooth_elastic_only(name, case, "sliding wear loop")
    required(name, case, "load.normal_force", "'15 N'")
    required(name, case, "motion.sliding_distance", "'100 m'")
    wear_rate(name, case)
    derived = static_defaults(name, case, profile)
    case["mesh"].setdefault("wear_zone_factor", 2.0)
    solver = case["solver"]
    solver.setdefault("wear_blocks", PROFILES[profile]["wear_blocks"])
    solver.setdefault("stability_factor", 0.5)
    solver.setdefault("wear_step_fraction", PROFILES[profile]["wear_step_fraction"])
    return derived
