"""summary.json metrics of a rough pin's sliding wear: per asperity, against the boundary-element loop."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ...summary import binned_first_steady, relative
from ..rough_sliding_wear import loop as rough_sliding_wear


def rough_sliding_metrics(case: dict, derived: dict, history: pd.DataFrame, asperities: pd.DataFrame,
                          blocks: list[dict], bem_history: pd.DataFrame, bem_asperities: pd.DataFrame,
                          threshold_per_m: float = 0.01) -> dict:
    """Final state of the rough pin's wear loop (runin.models.rough_sliding_wear.loop), the asperities in
    the order they entered the contact (sliding distance of entry, force and mean pressure at
    entry and at the end, wear depth; and where Tamaas' loop entered them), the fresh summit
    at the apex against Hertz where it carries the load alone (rough_sliding_wear.summit_hertz,
    FE and Tamaas), Tamaas' loop beside the FE (differences FE / Tamaas - 1), and the
    running-in verdicts on the means over 20 equal intervals of s: the distance from which
    the mean pressure on the real contact area, the wear rate or Ra changes by less than
    `threshold_per_m` of its value per metre."""
    final, first = history.iloc[-1], history.iloc[0]
    F, R, k_D = case["load"]["normal_force"], case["geometry"]["radius"], case["wear"]["specific_wear_rate"]
    verdicts = running_in_verdicts(history, threshold_per_m)
    metrics = final_state(final)
    entries = asperity_entries(asperities, final)
    add_bem_entries(entries, bem_asperities, case["mesh"]["contact_size"])
    metrics["asperities"] = entries
    if case["roughness"]["kind"] == "artificial" and int(first["asperities_in_contact"]) == 1:
        metrics["summit_hertz"] = summit_hertz_check(case, derived, F, first, bem_history)
    metrics.update({
        "normal_force_N": F, "asperities_in_contact": int(final["asperities_in_contact"]),
        "asperities_entered": int(final["asperities_entered"]),
        "initial_asperities_in_contact": int(first["asperities_in_contact"]),
        "initial_Ra_um": float(first["Ra_um"]), "initial_max_pressure_MPa": float(first["max_pressure_MPa"]),
        "initial_mean_pressure_MPa": float(first["mean_pressure_MPa"]),
        "initial_contact_area_mm2": float(first["contact_area_mm2"]),
        **bem_differences(first, final, bem_history),
        # the smooth pin's worn asymptote h^2 = k_D F s / (pi R) (eq. 2.10): h^2 per metre [um^2/m]
        "asymptote_coefficient_um2_per_m": 1e6 * k_D * F * 1e3 / (math.pi * R),
        **loop_record(history, blocks),
        "specific_wear_rate_mm3_per_N_m": 1e3 * k_D,
        "running_in": verdicts, "running_in_criterion": "mean_pressure_change",
        "running_in_end": verdicts["mean_pressure_change"], "running_in_unit": "m",
        "running_in_threshold_per_m": threshold_per_m,
    })
    return metrics


def running_in_verdicts(history: pd.DataFrame, threshold_per_m: float) -> dict:
    """The sliding distance [m] from which (summary.binned_first_steady, 20 equal intervals)
    the mean pressure on the real contact area [MPa], the wear rate [um/m] or Ra [um]
    changes by less than `threshold_per_m` of its value per metre, or None."""
    return {name: binned_first_steady(history["sliding_distance_m"], history[column], threshold_per_m)
            for name, column in (("mean_pressure_change", "mean_pressure_MPa"),
                                 ("wear_rate_change", "wear_rate_um_per_m"), ("Ra_change", "Ra_um"))}


def final_state(final: pd.Series) -> dict:
    """The loop's final history row: sliding distance [m], wear depth [um] and rate [um/m],
    mean, maximum and mean asperity pressure [MPa], contact area [mm^2] and radius [mm], Ra
    and Rq [um]."""
    return {column: float(final[column]) for column in (
        "sliding_distance_m", "wear_depth_um", "wear_rate_um_per_m", "mean_pressure_MPa", "max_pressure_MPa",
        "mean_asperity_pressure_MPa", "contact_area_mm2", "contact_radius_mm", "Ra_um", "Rq_um")}


def asperity_entries(asperities: pd.DataFrame, final: pd.Series) -> list[dict]:
    """The asperities in the order they entered the contact: the sliding distance of entry
    [m], the position [mm], normal force [N] and mean and maximum pressure [MPa] at entry,
    force and mean pressure at the end, wear depth [um], whether in contact at the end."""
    entries = []
    for number, rows in asperities.groupby("asperity"):
        entries.append({"asperity": int(number), "entered_at_m": float(rows["sliding_distance_m"].iloc[0]),
                        "x_mm": float(rows["x_mm"].iloc[0]), "y_mm": float(rows["y_mm"].iloc[0]),
                        "initial_normal_force_N": float(rows["normal_force_N"].iloc[0]),
                        "initial_mean_pressure_MPa": float(rows["mean_pressure_MPa"].iloc[0]),
                        "initial_max_pressure_MPa": float(rows["max_pressure_MPa"].iloc[0]),
                        "normal_force_N": float(rows["normal_force_N"].iloc[-1]),
                        "mean_pressure_MPa": float(rows["mean_pressure_MPa"].iloc[-1]),
                        "wear_depth_um": float(rows["wear_depth_um"].iloc[-1]),
                        "in_contact_at_end": bool(rows["step"].iloc[-1] == final["step"])})
    return entries


def add_bem_entries(entries: list[dict], bem_asperities: pd.DataFrame, spacing: float) -> None:
    """Adds to each entry (asperity_entries) the sliding distance [m] at which Tamaas' loop
    entered its asperity on the same summit, within one FE grid spacing [mm] (its grid may
    be finer), or None."""
    bem_entries = bem_asperities.groupby("asperity").agg(x=("x_mm", "first"), y=("y_mm", "first"),
                                                         s=("sliding_distance_m", "min"))
    for entry in entries:
        distance = np.hypot(bem_entries["x"] - entry["x_mm"], bem_entries["y"] - entry["y_mm"])
        near = len(distance) and distance.min() <= spacing * (1 + 1e-9)
        entry["bem_entered_at_m"] = float(bem_entries["s"].iloc[int(np.argmin(distance))]) if near else None


def summit_hertz_check(case: dict, derived: dict, F: float, first: pd.Series, bem_history: pd.DataFrame) -> dict:
    """The fresh summit at the apex, carrying the load F [N] alone, against Hertz
    (rough_sliding_wear.summit_hertz): its maximum pressure [MPa], contact radius [mm] and
    approach [um], and the differences FE / Hertz - 1 of the maximum and mean (2/3 p0)
    pressure and the approach, and Tamaas' of the maximum pressure."""
    hertz = rough_sliding_wear.summit_hertz(case, derived, F)
    return {
        "max_pressure_MPa": hertz.max_pressure, "contact_radius_mm": hertz.radius, "approach_um": 1e3 * hertz.approach,
        "max_pressure_difference": relative(float(first["max_pressure_MPa"]), hertz.max_pressure),
        "mean_pressure_difference": relative(float(first["mean_pressure_MPa"]), 2.0 / 3.0 * hertz.max_pressure),
        "approach_difference": relative(float(first["interference_um"]), 1e3 * hertz.approach),
        "bem_max_pressure_difference": relative(float(bem_history["max_pressure_MPa"].iloc[0]), hertz.max_pressure)}


def bem_differences(first: pd.Series, final: pd.Series, bem_history: pd.DataFrame) -> dict:
    """Tamaas' final wear depth [um], and the FE's differences from Tamaas' loop (FE / Tamaas
    - 1): the final wear depth, the initial maximum pressure, the final mean pressure and Ra."""
    return {
        "bem_wear_depth_um": float(bem_history["wear_depth_um"].iloc[-1]),
        "bem_wear_depth_difference": relative(float(final["wear_depth_um"]), float(bem_history["wear_depth_um"].iloc[-1])),
        "bem_initial_max_pressure_difference": relative(float(first["max_pressure_MPa"]),
                                                         float(bem_history["max_pressure_MPa"].iloc[0])),
        "bem_mean_pressure_difference": relative(float(final["mean_pressure_MPa"]),
                                                  float(bem_history["mean_pressure_MPa"].iloc[-1])),
        "bem_Ra_difference": relative(float(final["Ra_um"]), float(bem_history["Ra_um"].iloc[-1]))}


def loop_record(history: pd.DataFrame, blocks: list[dict]) -> dict:
    """The FE solve at each block start against the compliance solve of the same state (the
    largest change of the maximum pressure), and the loop's size: the worst mesh quality,
    the DOFs of the FE and compliance solves, increments and blocks."""
    return {"fe_start_max_pressure_change": max(abs(b["fe_max_pressure_MPa"] / b["compliance_max_pressure_MPa"] - 1)
                                                for b in blocks),
            "mesh_min_quality": float(history["mesh_min_quality"].min()),
            "dofs": max(b["dofs"] for b in blocks), "compliance_dofs": max(b["compliance_dofs"] for b in blocks),
            "increments": int(len(history) - 1), "blocks": len(blocks)}
