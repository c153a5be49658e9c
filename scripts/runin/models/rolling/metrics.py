"""summary.json metrics of a rolling contact: residual depth and plastic strain per pass, shakedown verdicts."""
from __future__ import annotations

import math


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
               "residual_depth_first_quarter_um": final["residual_depth_first_quarter_um"],
               "residual_depth_last_quarter_um": final["residual_depth_last_quarter_um"],
               "fresh_Ra_um": per_pass["fresh_Ra_um"], "Ra_um": final["Ra_um"],
               "contact_half_width_estimate_mm": derived["contact_size_estimate"],
               "rolling_step_mm": per_pass["rolling_step_mm"],
               "rolling_step_to_contact_half_width": per_pass["rolling_step_mm"] / derived["contact_size_estimate"],
               "running_in": verdicts, "running_in_criterion": "plastic_strain_increment",
               "running_in_end": verdicts["plastic_strain_increment"], "running_in_unit": "passes",
               "running_in_ratio": ratio}
    for key in ("plastic_depth_um", "plastic_depth_first_quarter_um", "plastic_depth_last_quarter_um"):
        value = final.get(key)  # plane strain, where the last pass saved its field (plastic_depth)
        if value is not None and not math.isnan(value):
            metrics[key] = value
    for key in ("tangential_force_N_per_mm", "creep_ratio"):  # tractive rolling
        if key in per_pass:
            metrics[key] = per_pass[key]
    if "summits" in per_pass:  # a rough 3D strip: its highest summits in the rolled band
        metrics["summits"] = per_pass["summits"]
    if "wear_depth_um" in final:  # rolling with slip: the wear after the last revolution
        metrics.update(wear_depth_um=final["wear_depth_um"], mean_wear_depth_um=final["mean_wear_depth_um"],
                       revolutions=final["pass"], slip=derived["slip"])
    Y = case["material"].get("yield_stress")
    if Y is not None and "hertz_max_pressure" in derived:
        metrics["hertz_max_pressure_to_k"] = derived["hertz_max_pressure"] / (Y / math.sqrt(3.0))
    return metrics
