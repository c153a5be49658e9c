"""summary.json metrics of a smooth ball's rolling-sliding wear, with the boundary-element cross-check."""
from __future__ import annotations

import pandas as pd

from ...summary import binned_first_steady, relative


def rolling_sliding_metrics(case: dict, derived: dict, history: pd.DataFrame, remesh: pd.DataFrame,
                            blocks: list[dict], bem_history: pd.DataFrame, threshold_per_rev: float = 1e-4) -> dict:
    """Final state of an FE rolling-sliding wear run, its start against Hertz, the GIWM and
    the Tamaas loop beside it (differences FE / reference - 1: the maximum pressure of the
    fresh body, the wear depth and maximum pressure at the end), the stability indicators,
    and the running-in verdicts: the revolution from which the mean pressure, or the wear
    rate per revolution, changes by less than `threshold_per_rev` of its value per
    revolution (on the means over 20 equal intervals of revolutions)."""
    final, first = history.iloc[-1], history.iloc[0]
    verdicts = {name: binned_first_steady(history["revolutions"], history[column], threshold_per_rev)
                for name, column in (("mean_pressure_change", "mean_pressure_MPa"),
                                     ("wear_rate_change", "wear_rate_um_per_rev"))}
    metrics = {column: float(final[column]) for column in (
        "revolutions", "sliding_distance_m", "wear_depth_um", "wear_rate_um_per_rev", "mean_pressure_MPa",
        "max_pressure_MPa", "centre_pressure_MPa", "contact_semi_axis_x_mm", "contact_semi_axis_y_mm",
        "contact_area_mm2", "interference_um", "giwm_wear_depth_um", "bem_wear_depth_um")}
    if "time_s" in history:
        metrics["time_s"] = float(final["time_s"])
    bem_first, bem_final = bem_history.iloc[0], bem_history.iloc[-1]
    metrics.update({
        "normal_force_N": case["load"]["normal_force"], "slip": derived["slip"],
        "initial_max_pressure_MPa": float(first["max_pressure_MPa"]),
        "initial_contact_semi_axis_x_mm": float(first["contact_semi_axis_x_mm"]),
        "initial_contact_semi_axis_y_mm": float(first["contact_semi_axis_y_mm"]),
        "hertz_max_pressure_MPa": derived["hertz_max_pressure"],
        "hertz_contact_semi_axis_x_mm": derived["hertz_semi_axis_x"],
        "hertz_contact_semi_axis_y_mm": derived["hertz_semi_axis_y"],
        "initial_max_pressure_error": relative(float(first["max_pressure_MPa"]), derived["hertz_max_pressure"]),
        "giwm_wear_depth_difference": relative(float(final["wear_depth_um"]), float(final["giwm_wear_depth_um"])),
        "bem_initial_max_pressure_MPa": float(bem_first["max_pressure_MPa"]),
        "bem_initial_max_pressure_difference": relative(float(first["max_pressure_MPa"]),
                                                         float(bem_first["max_pressure_MPa"])),
        "bem_max_pressure_MPa": float(bem_final["max_pressure_MPa"]),
        "bem_max_pressure_difference": relative(float(final["max_pressure_MPa"]), float(bem_final["max_pressure_MPa"])),
        "bem_wear_depth_um": float(bem_final["wear_depth_um"]),
        "bem_wear_depth_difference": relative(float(final["wear_depth_um"]), float(bem_final["wear_depth_um"])),
        "max_pressure_oscillation_ratio": float(history["pressure_oscillation_ratio"].max()),
        "remesh_max_pressure_change": float(remesh["max_pressure_change"].abs().max()) if len(remesh) else 0.0,
        # the FE solve at each block start against the compliance solve of the same state
        "fe_start_max_pressure_change": max(abs(b["fe_max_pressure_MPa"] / b["compliance_max_pressure_MPa"] - 1)
                                            for b in blocks),
        "mesh_min_quality": float(history["mesh_min_quality"].min()),
        "dofs": max(b["dofs"] for b in blocks), "compliance_dofs": max(b["compliance_dofs"] for b in blocks),
        "increments": int(len(history) - 1), "blocks": len(blocks),
        "specific_wear_rate_mm3_per_N_m": 1e3 * case["wear"]["specific_wear_rate"],
        "running_in": verdicts, "running_in_criterion": "mean_pressure_change",
        "running_in_end": verdicts["mean_pressure_change"], "running_in_unit": "revolutions",
        "running_in_threshold_per_rev": threshold_per_rev,
    })
    return metrics
