"""summary.json metrics of a smooth pin's sliding wear: wear depth and volume against Archard's Hertzian estimate, the running-in end."""
from __future__ import annotations

import math

import pandas as pd

from ...summary import binned_first_steady


def wear_metrics(case: dict, derived: dict, history: pd.DataFrame, remesh: pd.DataFrame,
                 friction_effect: dict | None = None, threshold_per_m: float = 0.01) -> dict:
    """Final state of an FE sliding wear run against the worn-pin asymptote (h^2 = k_D F s /
    (pi R), p = F / (2 pi R h), thesis eq. 2.10) and the GIWM, the stability indicators
    (largest neighbour-to-neighbour pressure jump over the mean, per increment; pressure
    change at each remesh), and the running-in verdicts: the sliding distance from which the
    mean pressure, or the wear rate, changes by less than `threshold_per_m` of its value per m
    (Ra: none on a smooth pin), evaluated on the means over 20 equal intervals of s."""
    final = history.iloc[-1]
    verdicts = {name: binned_first_steady(history["sliding_distance_m"], history[column], threshold_per_m)
                for name, column in (("mean_pressure_change", "mean_pressure_MPa"),
                                     ("wear_rate_change", "wear_rate_um_per_m"))}
    verdicts["Ra_change"] = None
    F, R = case["load"]["normal_force"], case["geometry"]["radius"]
    h = final["wear_depth_um"] / 1e3
    worn = history[history["wear_depth_um"] > 1e3 * derived["hertz_approach"]]
    return {
        "sliding_distance_m": float(final["sliding_distance_m"]), "wear_depth_um": float(final["wear_depth_um"]),
        "mean_pressure_MPa": float(final["mean_pressure_MPa"]), "max_pressure_MPa": float(final["max_pressure_MPa"]),
        "centre_pressure_MPa": float(final["centre_pressure_MPa"]), "contact_radius_mm": float(final["contact_radius_mm"]),
        "wear_rate_um_per_m": float(final["wear_rate_um_per_m"]),
        "elastic_approach_um": 1e3 * derived["hertz_approach"],
        "wear_to_elastic_approach": h / derived["hertz_approach"],
        "asymptote_wear_depth_um": float(final["asymptote_wear_depth_um"]),
        "asymptote_wear_depth_error": float(final["wear_depth_um"] / final["asymptote_wear_depth_um"] - 1.0),
        "asymptote_mean_pressure_MPa": F / (2.0 * math.pi * R * h),
        "asymptote_mean_pressure_error": float(final["mean_pressure_MPa"] * 2.0 * math.pi * R * h / F - 1.0),
        "giwm_wear_depth_um": float(final["giwm_wear_depth_um"]),
        "giwm_wear_depth_difference": float(final["wear_depth_um"] / final["giwm_wear_depth_um"] - 1.0),
        "hertz_max_pressure_MPa": derived["hertz_max_pressure"], "hertz_contact_radius_mm": derived["hertz_radius"],
        "initial_max_pressure_MPa": float(history["max_pressure_MPa"].iloc[0]),
        "initial_contact_radius_mm": float(history["contact_radius_mm"].iloc[0]),
        "max_pressure_jump_ratio": float(history["pressure_jump_ratio"].max()),
        "max_pressure_jump_ratio_worn": float(worn["pressure_jump_ratio"].max()) if len(worn) else None,
        "remesh_max_pressure_change": float(remesh["max_pressure_change"].abs().max()) if len(remesh) else 0.0,
        "mesh_min_quality": float(history["mesh_min_quality"].min()),
        "increments": int(len(history) - 1), "blocks": int(history["block"].max()),
        "specific_wear_rate_mm3_per_N_m": 1e3 * case["wear"]["specific_wear_rate"],
        # friction: the 3D solves of the fresh pin with and without it (runin.models.sliding_wear.friction); the
        # axisymmetric wear loop itself stays frictionless
        "friction": friction_effect,
        "running_in": verdicts, "running_in_criterion": "mean_pressure_change",
        "running_in_end": verdicts["mean_pressure_change"], "running_in_unit": "m",
        "running_in_threshold_per_m": threshold_per_m,
    }
