"""summary.json metrics of the global incremental wear models: wear depth, volume and the running-in end."""
from __future__ import annotations

import math

import pandas as pd

from ...summary import first_steady


def giwm_metrics(case: dict, derived: dict, history: pd.DataFrame, threshold_per_m: float = 0.01) -> dict:
    """Final state of a GIWM pin, its distance to the worn-pin asymptote, running-in verdicts:
    the sliding distance from which the mean pressure, or the wear rate, changes by less
    than `threshold_per_m` of its value per metre of sliding. (In the GIWM the wear rate is
    k_D times the mean pressure, so both verdicts coincide; the FE wear loop separates them.)"""
    final = history.iloc[-1]
    s = history["sliding_distance_m"].iloc[1:]
    verdicts = {name: first_steady(s, history[column].iloc[1:], threshold_per_m)
                for name, column in (("mean_pressure_change", "mean_pressure_MPa"),
                                     ("wear_rate_change", "wear_rate_um_per_m"))}
    F, R = case["load"]["normal_force"], case["geometry"]["radius"]
    h = final["wear_depth_um"] / 1e3
    return {
        "sliding_distance_m": float(final["sliding_distance_m"]), "wear_depth_um": float(final["wear_depth_um"]),
        "mean_pressure_MPa": float(final["mean_pressure_MPa"]), "contact_radius_mm": float(final["contact_radius_mm"]),
        "wear_rate_um_per_m": float(final["wear_rate_um_per_m"]),
        "asymptote_wear_depth_um": float(final["asymptote_wear_depth_um"]),
        "asymptote_wear_depth_error": float(final["wear_depth_um"] / final["asymptote_wear_depth_um"] - 1.0),
        "asymptote_mean_pressure_MPa": F / (2.0 * math.pi * R * h),
        "hertz_max_pressure_MPa": derived["hertz_max_pressure"], "hertz_contact_radius_mm": derived["hertz_radius"],
        "initial_mean_pressure_MPa": float(history["mean_pressure_MPa"].iloc[0]),
        "increments": int(len(history) - 1),
        "running_in": verdicts, "running_in_criterion": "mean_pressure_change",
        "running_in_end": verdicts["mean_pressure_change"], "running_in_unit": "m",
        "running_in_threshold_per_m": threshold_per_m,
    }


def giwm_rolling_metrics(case: dict, derived: dict, history: pd.DataFrame, threshold_per_rev: float = 1e-4) -> dict:
    """Final state of a rolling-sliding GIWM ball, its start against Hertz, and the running-in
    verdicts: the revolution from which the mean pressure, or the wear rate per revolution,
    changes by less than `threshold_per_rev` of its value per revolution."""
    final = history.iloc[-1]
    n = history["revolutions"].iloc[1:]
    verdicts = {name: first_steady(n, history[column].iloc[1:], threshold_per_rev)
                for name, column in (("mean_pressure_change", "mean_pressure_MPa"),
                                     ("wear_rate_change", "wear_rate_um_per_rev"))}
    metrics = {column: float(final[column]) for column in (
        "revolutions", "time_s", "sliding_distance_m", "wear_depth_um", "mean_pressure_MPa",
        "contact_semi_axis_x_mm", "contact_semi_axis_y_mm", "wear_rate_um_per_rev")}
    if "wear_depth_eq52_literal_um" in history:
        metrics["wear_depth_eq52_literal_um"] = float(final["wear_depth_eq52_literal_um"])
    metrics.update({
        "normal_force_N": case["load"]["normal_force"], "velocity_1_mm_per_s": case["motion"]["velocity_1"],
        # The fresh contact is a Hertz ellipse, p0 = 3/2 of the mean; the GIWM has no peak later.
        "slip": derived["slip"], "initial_max_pressure_MPa": 1.5 * float(history["mean_pressure_MPa"].iloc[0]),
        "hertz_max_pressure_MPa": derived["hertz_max_pressure"],
        "hertz_contact_semi_axis_x_mm": derived["hertz_semi_axis_x"],
        "hertz_contact_semi_axis_y_mm": derived["hertz_semi_axis_y"], "steps": int(len(history) - 1),
        "running_in": verdicts, "running_in_criterion": "mean_pressure_change",
        "running_in_end": verdicts["mean_pressure_change"], "running_in_unit": "revolutions",
        "running_in_threshold_per_rev": threshold_per_rev,
    })
    return metrics
