"""summary.json of a static contact scenario: final-state metrics, validation figures,
running-in verdicts and run times (CONTRACT.md)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from .histories import force_column, peak_rows, residual_rows, size_column
from . import rough_sliding_wear
from .rough_rolling_sliding import summit_hertz


def _relative(value: float, reference: float) -> float:
    return (value - reference) / reference


def running_in(history: pd.DataFrame, threshold: float = 0.01) -> dict:
    """Cycle at which each steady-state criterion is first met (the change from the previous
    cycle below `threshold` of the current value), or None.

    Criteria: residual depth after unloading, accumulated plastic strain (largest value).
    """
    residual = residual_rows(history)
    verdicts = {}
    for name, column in (("residual_depth_change", "residual_depth_um"),
                         ("plastic_strain_increment", "max_equivalent_plastic_strain")):
        values = residual[column].to_numpy()
        cycles = residual["pass"].to_numpy()
        verdict = None
        for i in range(1, len(values)):
            scale = max(abs(values[i]), 1e-300)
            if abs(values[i] - values[i - 1]) <= threshold * scale:
                verdict = int(cycles[i])
                break
        verdicts[name] = verdict
    return verdicts


def first_steady(x, y, threshold: float):
    """First x at which the relative rate of change |dy/dx| / |y| falls below `threshold`
    (per unit of x) and stays there, or None."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    rate = np.abs(np.gradient(y, x)) / np.maximum(np.abs(y), 1e-300)
    above = np.flatnonzero(rate >= threshold)
    if above.size == 0:
        return float(x[0])
    if above[-1] == len(x) - 1:
        return None
    return float(x[above[-1] + 1])


def binned_first_steady(x, y, threshold: float, bins: int = 20):
    """first_steady on the means of y over `bins` equal intervals of x: an FE history's
    contact size (and with it the mean pressure) moves in steps of one node, and a remesh
    shifts the pressure within one increment, so its raw rate of change is noise."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    index = np.minimum((x / x[-1] * bins).astype(int), bins - 1)
    kept = [b for b in range(bins) if (index == b).any()]
    return first_steady([x[index == b].mean() for b in kept], [y[index == b].mean() for b in kept], threshold)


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


def rolling_metrics(case: dict, derived: dict, per_pass: dict, ratio: float = 0.05) -> dict:
    """Per-pass results of a rolling run and the running-in verdicts, side by side: the first
    pass whose plastic strain increment, or whose residual profile change (rms, middle half
    of the track), is below `ratio` of the first pass's (None if no pass is)."""
    passes = per_pass["passes"]
    verdicts = {}
    for name, key in (("plastic_strain_increment", "plastic_strain_increment"),
                      ("profile_change", "profile_change_rms_um")):
        first = passes[0][key]
        later = [p["pass"] for p in passes[1:] if p[key] <= ratio * first or first == 0.0]
        verdicts[name] = later[0] if later else None
    final = passes[-1]
    metrics = {"passes": passes, "max_equivalent_plastic_strain": final["max_equivalent_plastic_strain"],
               "residual_depth_um": final["residual_depth_um"], "dofs": per_pass["dofs"],
               "fresh_Ra_um": per_pass["fresh_Ra_um"], "Ra_um": final["Ra_um"],
               "contact_half_width_estimate_mm": derived["contact_size_estimate"],
               "rolling_step_mm": per_pass["rolling_step_mm"],
               "rolling_step_to_contact_half_width": per_pass["rolling_step_mm"] / derived["contact_size_estimate"],
               "running_in": verdicts, "running_in_criterion": "plastic_strain_increment",
               "running_in_end": verdicts["plastic_strain_increment"], "running_in_unit": "passes",
               "running_in_ratio": ratio}
    if "summits" in per_pass:  # a rough 3D strip: its highest summits in the rolled band
        metrics["summits"] = per_pass["summits"]
    if "wear_depth_um" in final:  # rolling with slip: the wear after the last revolution
        metrics.update(wear_depth_um=final["wear_depth_um"], mean_wear_depth_um=final["mean_wear_depth_um"],
                       revolutions=final["pass"], slip=derived["slip"])
    Y = case["material"].get("yield_stress")
    if Y is not None and "hertz_max_pressure" in derived:
        metrics["hertz_max_pressure_to_k"] = derived["hertz_max_pressure"] / (Y / math.sqrt(3.0))
    return metrics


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


def lubricated_metrics(history: pd.DataFrame, derived: dict, ehl_check: dict, ra_threshold_per_s: float = 1e-4,
                       share_floor: float = 0.01, wear_rate_ratio: float = 0.01) -> dict:
    """Initial and final state of a lubricated running-in history, the EHL film check and the
    running-in verdicts (time in s): Ra changing by less than `ra_threshold_per_s` of its
    value per second from then on (primary); the asperity share below `share_floor`
    (full film); the wear rate below `wear_rate_ratio` of its initial value."""
    first, final = history.iloc[0], history.iloc[-1]
    t = history["time_s"]
    share_below = history.index[history["asperity_load_fraction"] < share_floor]
    rate = history["wear_rate_um_per_s"]
    rate_below = history.index[rate < wear_rate_ratio * rate.iloc[0]]
    verdicts = {"Ra_change": first_steady(t, history["Ra_um"], ra_threshold_per_s),
                "asperity_share_floor": float(t[share_below[0]]) if len(share_below) else None,
                "wear_rate_drop": float(t[rate_below[0]]) if len(rate_below) else None}
    metrics = {column: float(final[column]) for column in (
        "time_s", "revolutions", "sliding_distance_m", "asperity_load_fraction", "film_load_fraction",
        "film_thickness_um", "Ra_um", "Rq_um", "wear_depth_um", "worn_layer_um", "flattening_um")}
    metrics.update({
        "initial_asperity_load_fraction": float(first["asperity_load_fraction"]),
        "initial_film_thickness_um": float(first["film_thickness_um"]), "initial_Ra_um": float(first["Ra_um"]),
        "share_sum_max_error": float((history["asperity_load_fraction"] + history["film_load_fraction"] - 1.0).abs().max()),
        "steps": int(len(history) - 1),
        "running_in": verdicts, "running_in_criterion": "Ra_change", "running_in_end": verdicts["Ra_change"],
        "running_in_unit": "s", "running_in_Ra_threshold_per_s": ra_threshold_per_s,
    })
    metrics.update(ehl_check)
    metrics["hertz_max_pressure_MPa"] = derived["hertz_max_pressure"]
    metrics["hertz_half_width_mm"] = derived["hertz_half_width"]
    return metrics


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
        # friction: the 3D solves of the fresh pin with and without it (runin.friction); the
        # axisymmetric wear loop itself stays frictionless
        "friction": friction_effect,
        "running_in": verdicts, "running_in_criterion": "mean_pressure_change",
        "running_in_end": verdicts["mean_pressure_change"], "running_in_unit": "m",
        "running_in_threshold_per_m": threshold_per_m,
    }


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
        "initial_max_pressure_error": _relative(float(first["max_pressure_MPa"]), derived["hertz_max_pressure"]),
        "giwm_wear_depth_difference": _relative(float(final["wear_depth_um"]), float(final["giwm_wear_depth_um"])),
        "bem_initial_max_pressure_MPa": float(bem_first["max_pressure_MPa"]),
        "bem_initial_max_pressure_difference": _relative(float(first["max_pressure_MPa"]),
                                                         float(bem_first["max_pressure_MPa"])),
        "bem_max_pressure_MPa": float(bem_final["max_pressure_MPa"]),
        "bem_max_pressure_difference": _relative(float(final["max_pressure_MPa"]), float(bem_final["max_pressure_MPa"])),
        "bem_wear_depth_difference": _relative(float(final["wear_depth_um"]), float(bem_final["wear_depth_um"])),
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


def rough_rolling_sliding_metrics(case: dict, derived: dict, history: pd.DataFrame, asperities: pd.DataFrame,
                                  blocks: list[dict],
                                  bem_history: pd.DataFrame, bem_asperities: pd.DataFrame,
                                  threshold_per_rev: float = 1e-4) -> dict:
    """Final state of the rough ball's wear loop, the thesis' asperities 1-5 (mean pressure and
    force at the start and the end, wear depth), the fresh asperity 1 against Hertz at its own
    load (rough_rolling_sliding.summit_hertz: mean pressure 2/3 p0), Tamaas' loop beside it (differences FE / Tamaas - 1),
    and the running-in verdicts (on the means over 20 equal intervals of revolutions): the
    revolution from which the normal force carried by asperities 1 and 4 (the later of the
    two: the load sharing behind the thesis' Fig. 5.20), their mean pressure, or the wear
    rate per revolution changes by less than `threshold_per_rev` of its value per revolution
    (the mean pressure on nodal areas moves in steps of one node's area, so the force is the
    primary criterion); and the revolution at which asperity 4's mean pressure first exceeds
    asperity 1's (thesis: after about 1600 revolutions the pressures of asperities 1-3 fall
    below those of 4 and 5)."""
    final, first = history.iloc[-1], history.iloc[0]

    def asperity(table: pd.DataFrame, number: int) -> pd.DataFrame:
        return table[table["asperity"] == number].set_index("revolutions")

    one, four = asperity(asperities, 1), asperity(asperities, 4)
    both = one.index.intersection(four.index)
    def later(column: str):
        ends = [binned_first_steady(frame.index, frame[column], threshold_per_rev) for frame in (one, four)]
        return None if None in ends else max(ends)

    verdicts = {"asperity_load_change": later("normal_force_N"), "asperity_pressure_change": later("mean_pressure_MPa"),
                "wear_rate_change": binned_first_steady(history["revolutions"], history["wear_rate_um_per_rev"],
                                                        threshold_per_rev)}
    crossed = both[four.loc[both, "mean_pressure_MPa"].to_numpy() > one.loc[both, "mean_pressure_MPa"].to_numpy()]
    metrics = {column: float(final[column]) for column in (
        "revolutions", "sliding_distance_m", "wear_depth_um", "wear_rate_um_per_rev", "mean_pressure_MPa",
        "max_pressure_MPa", "contact_area_mm2", "Ra_um", "Rq_um", "bem_wear_depth_um")}
    if "time_s" in history:
        metrics["time_s"] = float(final["time_s"])
    for number in range(1, 6):
        fe, bem = asperity(asperities, number), asperity(bem_asperities, number)
        if len(fe):
            metrics[f"asperity_{number}"] = {
                "initial_mean_pressure_MPa": float(fe["mean_pressure_MPa"].iloc[0]),
                "mean_pressure_MPa": float(fe["mean_pressure_MPa"].iloc[-1]),
                "initial_normal_force_N": float(fe["normal_force_N"].iloc[0]),
                "initial_max_pressure_MPa": float(fe["max_pressure_MPa"].iloc[0]),
                "normal_force_N": float(fe["normal_force_N"].iloc[-1]),
                "wear_depth_um": float(fe["wear_depth_um"].iloc[-1]),
                "bem_initial_mean_pressure_MPa": float(bem["mean_pressure_MPa"].iloc[0]) if len(bem) else None,
                "bem_mean_pressure_MPa": float(bem["mean_pressure_MPa"].iloc[-1]) if len(bem) else None,
                "bem_wear_depth_um": float(bem["wear_depth_um"].iloc[-1]) if len(bem) else None}
    hertz = summit_hertz(case, derived, metrics["asperity_1"]["initial_normal_force_N"])
    metrics["asperity_1"]["hertz_initial_mean_pressure_MPa"] = 2.0 / 3.0 * hertz.max_pressure
    metrics["asperity_1"]["initial_mean_pressure_hertz_difference"] = _relative(
        metrics["asperity_1"]["initial_mean_pressure_MPa"], 2.0 / 3.0 * hertz.max_pressure)
    metrics["asperity_1"]["hertz_initial_max_pressure_MPa"] = hertz.max_pressure
    metrics["asperity_1"]["initial_max_pressure_hertz_difference"] = _relative(
        metrics["asperity_1"]["initial_max_pressure_MPa"], hertz.max_pressure)
    metrics.update({
        "normal_force_N": case["load"]["normal_force"], "asperities_in_contact": int(final["asperities_in_contact"]),
        "initial_asperities_in_contact": int(first["asperities_in_contact"]),
        "initial_Ra_um": float(first["Ra_um"]), "initial_max_pressure_MPa": float(first["max_pressure_MPa"]),
        "initial_contact_area_mm2": float(first["contact_area_mm2"]),
        "bem_wear_depth_difference": _relative(float(final["wear_depth_um"]), float(bem_history["wear_depth_um"].iloc[-1])),
        "bem_initial_max_pressure_difference": _relative(float(first["max_pressure_MPa"]),
                                                         float(bem_history["max_pressure_MPa"].iloc[0])),
        "bem_Ra_difference": _relative(float(final["Ra_um"]), float(bem_history["Ra_um"].iloc[-1])),
        # the FE solve at each block start against the compliance solve of the same state
        "fe_start_max_pressure_change": max(abs(b["fe_max_pressure_MPa"] / b["compliance_max_pressure_MPa"] - 1)
                                            for b in blocks),
        "asperity_4_above_1_from_revolution": float(crossed[0]) if len(crossed) else None,
        "mesh_min_quality": float(history["mesh_min_quality"].min()),
        "dofs": max(b["dofs"] for b in blocks), "compliance_dofs": max(b["compliance_dofs"] for b in blocks),
        "phases_per_revolution": blocks[0]["phases"], "increments": int(len(history) - 1), "blocks": len(blocks),
        "specific_wear_rate_mm3_per_N_m": 1e3 * case["wear"]["specific_wear_rate"],
        "running_in": verdicts, "running_in_criterion": "asperity_load_change",
        "running_in_end": verdicts["asperity_load_change"], "running_in_unit": "revolutions",
        "running_in_threshold_per_rev": threshold_per_rev,
    })
    return metrics


def rough_sliding_metrics(case: dict, derived: dict, history: pd.DataFrame, asperities: pd.DataFrame,
                          blocks: list[dict], bem_history: pd.DataFrame, bem_asperities: pd.DataFrame,
                          threshold_per_m: float = 0.01) -> dict:
    """Final state of the rough pin's wear loop (runin.rough_sliding_wear), the asperities in
    the order they entered the contact (sliding distance of entry, force and mean pressure at
    entry and at the end, wear depth; and where Tamaas' loop entered them), the fresh summit
    at the apex against Hertz where it carries the load alone (rough_sliding_wear.summit_hertz,
    FE and Tamaas), Tamaas' loop beside the FE (differences FE / Tamaas - 1), and the
    running-in verdicts on the means over 20 equal intervals of s: the distance from which
    the mean pressure on the real contact area, the wear rate or Ra changes by less than
    `threshold_per_m` of its value per metre."""
    final, first = history.iloc[-1], history.iloc[0]
    F, R, k_D = case["load"]["normal_force"], case["geometry"]["radius"], case["wear"]["specific_wear_rate"]
    verdicts = {name: binned_first_steady(history["sliding_distance_m"], history[column], threshold_per_m)
                for name, column in (("mean_pressure_change", "mean_pressure_MPa"),
                                     ("wear_rate_change", "wear_rate_um_per_m"), ("Ra_change", "Ra_um"))}
    metrics = {column: float(final[column]) for column in (
        "sliding_distance_m", "wear_depth_um", "wear_rate_um_per_m", "mean_pressure_MPa", "max_pressure_MPa",
        "mean_asperity_pressure_MPa", "contact_area_mm2", "contact_radius_mm", "Ra_um", "Rq_um")}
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
    # Tamaas' asperity on the same summit (within one FE spacing: its grid may be finer)
    bem_entries = bem_asperities.groupby("asperity").agg(x=("x_mm", "first"), y=("y_mm", "first"),
                                                         s=("sliding_distance_m", "min"))
    for entry in entries:
        distance = np.hypot(bem_entries["x"] - entry["x_mm"], bem_entries["y"] - entry["y_mm"])
        near = len(distance) and distance.min() <= case["mesh"]["contact_size"] * (1 + 1e-9)
        entry["bem_entered_at_m"] = float(bem_entries["s"].iloc[int(np.argmin(distance))]) if near else None
    metrics["asperities"] = entries
    if case["roughness"]["kind"] == "artificial" and int(first["asperities_in_contact"]) == 1:
        hertz = rough_sliding_wear.summit_hertz(case, derived, F)
        metrics["summit_hertz"] = {
            "max_pressure_MPa": hertz.max_pressure, "contact_radius_mm": hertz.radius, "approach_um": 1e3 * hertz.approach,
            "max_pressure_difference": _relative(float(first["max_pressure_MPa"]), hertz.max_pressure),
            "mean_pressure_difference": _relative(float(first["mean_pressure_MPa"]), 2.0 / 3.0 * hertz.max_pressure),
            "approach_difference": _relative(float(first["interference_um"]), 1e3 * hertz.approach),
            "bem_max_pressure_difference": _relative(float(bem_history["max_pressure_MPa"].iloc[0]), hertz.max_pressure)}
    metrics.update({
        "normal_force_N": F, "asperities_in_contact": int(final["asperities_in_contact"]),
        "asperities_entered": int(final["asperities_entered"]),
        "initial_asperities_in_contact": int(first["asperities_in_contact"]),
        "initial_Ra_um": float(first["Ra_um"]), "initial_max_pressure_MPa": float(first["max_pressure_MPa"]),
        "initial_mean_pressure_MPa": float(first["mean_pressure_MPa"]),
        "initial_contact_area_mm2": float(first["contact_area_mm2"]),
        "bem_wear_depth_um": float(bem_history["wear_depth_um"].iloc[-1]),
        "bem_wear_depth_difference": _relative(float(final["wear_depth_um"]), float(bem_history["wear_depth_um"].iloc[-1])),
        "bem_initial_max_pressure_difference": _relative(float(first["max_pressure_MPa"]),
                                                         float(bem_history["max_pressure_MPa"].iloc[0])),
        "bem_mean_pressure_difference": _relative(float(final["mean_pressure_MPa"]),
                                                  float(bem_history["mean_pressure_MPa"].iloc[-1])),
        "bem_Ra_difference": _relative(float(final["Ra_um"]), float(bem_history["Ra_um"].iloc[-1])),
        # the smooth pin's worn asymptote h^2 = k_D F s / (pi R) (eq. 2.10): h^2 per metre [um^2/m]
        "asymptote_coefficient_um2_per_m": 1e6 * k_D * F * 1e3 / (math.pi * R),
        "fe_start_max_pressure_change": max(abs(b["fe_max_pressure_MPa"] / b["compliance_max_pressure_MPa"] - 1)
                                            for b in blocks),
        "mesh_min_quality": float(history["mesh_min_quality"].min()),
        "dofs": max(b["dofs"] for b in blocks), "compliance_dofs": max(b["compliance_dofs"] for b in blocks),
        "increments": int(len(history) - 1), "blocks": len(blocks),
        "specific_wear_rate_mm3_per_N_m": 1e3 * k_D,
        "running_in": verdicts, "running_in_criterion": "mean_pressure_change",
        "running_in_end": verdicts["mean_pressure_change"], "running_in_unit": "m",
        "running_in_threshold_per_m": threshold_per_m,
    })
    return metrics


def wear_runtime(timing_files: list[Path], own_seconds: float, increments: int) -> dict:
    """runtime_s of a wear run with the share of each part: FreeFEM, meshing, the Archard
    increments (wear update) and the rest (orchestration: Python start-up, file I/O)."""
    out = runtime(timing_files, own_seconds)
    out.setdefault("wear_update", 0.0)
    out["orchestration"] = (out["total"] - out["freefem"] - out["meshing"] - out["wear_update"]
                            - out.get("cross_check", 0.0))
    out["increments"] = increments
    out["per_increment"] = out["total"] / max(increments, 1)
    return out


def static_metrics(case: dict, derived: dict, history: pd.DataFrame) -> dict:
    """Metrics of the last cycle at full load and after the final unloading."""
    line = case["dimension"] == "plane_strain"
    size_col, force_col = size_column(case["dimension"]), force_column(case["dimension"])
    peak = peak_rows(history).iloc[-1]
    final = history.iloc[-1]
    loaded = history[history["loaded"]]
    metrics = {
        force_col: float(peak[force_col]), "interference_um": float(peak["interference_um"]),
        "max_pressure_MPa": float(peak["max_pressure_MPa"]), "mean_pressure_MPa": float(peak["mean_pressure_MPa"]),
        size_col: float(peak[size_col]), "max_von_mises_MPa": float(peak["max_von_mises_MPa"]),
        "max_equivalent_plastic_strain": float(final["max_equivalent_plastic_strain"]),
        "residual_depth_um": float(final["residual_depth_um"]), "pile_up_um": float(final["pile_up_um"]),
        "max_penetration_ratio": float(loaded["penetration_um"].max() / loaded["interference_um"].max()),
        "max_force_balance_error": float(loaded["force_balance_error"].max()),
        "cycles": int(history["pass"].max()),
    }
    if not line:
        metrics["contact_area_mm2"] = float(peak["contact_area_mm2"])
    if "fitted_max_pressure_MPa" in peak:  # 3D: the Hertz fit of the nodal pressures
        metrics["fitted_max_pressure_MPa"] = float(peak["fitted_max_pressure_MPa"])
        metrics["fitted_contact_radius_mm"] = float(peak["fitted_contact_radius_mm"])
    Y = case["material"].get("yield_stress")
    if Y is not None:
        metrics["yield_stress_MPa"] = Y
        metrics["critical_interference_um"] = 1e3 * derived["critical_interference"]
        metrics["interference_ratio"] = metrics["interference_um"] / metrics["critical_interference_um"]
        metrics["von_mises_to_yield"] = metrics["max_von_mises_MPa"] / Y
        metrics["critical_force"] = derived["critical_force"]
        if "critical_half_width" in derived:
            metrics["critical_half_width_mm"] = derived["critical_half_width"]
            metrics["half_width_to_critical"] = metrics[size_col] / derived["critical_half_width"]
    if "hertz_max_pressure" in derived:
        metrics["hertz_max_pressure_MPa"] = derived["hertz_max_pressure"]
        metrics["max_pressure_error"] = _relative(metrics["max_pressure_MPa"], derived["hertz_max_pressure"])
        hertz_size = derived["hertz_half_width" if line else "hertz_radius"]
        metrics["hertz_" + size_col] = hertz_size
        metrics["contact_size_error"] = _relative(metrics[size_col], hertz_size)
    residual = residual_rows(history)
    metrics["residual_depth_per_cycle_um"] = [float(v) for v in residual["residual_depth_um"]]
    if len(residual) >= 5:
        r3, r5 = residual["residual_depth_um"].iloc[2], residual["residual_depth_um"].iloc[4]
        metrics["residual_depth_change_cycle_3_to_5"] = float(_relative(r5, r3)) if r3 else 0.0
    return metrics


def runtime(timing_files: list[Path], own_seconds: float) -> dict:
    """runtime_s: total wall time of the scenario's jobs, FreeFEM and meshing time, solves (and
    the wear-update time of wear loops, the time of an independent cross-check)."""
    total, freefem, meshing, solves, wear, check = own_seconds, 0.0, 0.0, 0, 0.0, 0.0
    for path in timing_files:
        t = json.loads(Path(path).read_text())
        total += t.get("job_s", 0.0)
        freefem += t.get("freefem", 0.0)
        meshing += t.get("meshing", 0.0)
        solves += t.get("solves", 0)
        wear += t.get("wear_update", 0.0)
        check += t.get("cross_check", 0.0)
    out = {"total": total, "freefem": freefem, "meshing": meshing, "solves": solves,
           "outside_freefem_share": 1.0 - freefem / total if total > 0 else math.nan}
    if wear:
        out["wear_update"] = wear
    if check:
        out["cross_check"] = check
    return out
