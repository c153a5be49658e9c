"""summary.json metrics of lubricated running-in: load shares, film, Ra and the running-in end."""
from __future__ import annotations

import pandas as pd

from ...summary import first_steady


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
