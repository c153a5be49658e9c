"""summary.json metrics of a rough ball's rolling-sliding wear: per asperity, against the boundary-element loop."""
from __future__ import annotations

import pandas as pd

from ...summary import binned_first_steady, relative
from ..rough_rolling_sliding.loop import summit_hertz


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
    one, four = asperity_rows(asperities, 1), asperity_rows(asperities, 4)
    verdicts = running_in_verdicts(history, one, four, threshold_per_rev)
    metrics = final_state(final)
    for number in range(1, 6):
        fe, bem = asperity_rows(asperities, number), asperity_rows(bem_asperities, number)
        if len(fe):
            metrics[f"asperity_{number}"] = asperity_record(fe, bem)
    add_hertz_comparison(case, derived, metrics["asperity_1"])
    metrics.update({
        "normal_force_N": case["load"]["normal_force"], "asperities_in_contact": int(final["asperities_in_contact"]),
        "initial_asperities_in_contact": int(first["asperities_in_contact"]),
        "initial_Ra_um": float(first["Ra_um"]), "initial_max_pressure_MPa": float(first["max_pressure_MPa"]),
        "initial_contact_area_mm2": float(first["contact_area_mm2"]),
        "bem_wear_depth_difference": relative(float(final["wear_depth_um"]), float(bem_history["wear_depth_um"].iloc[-1])),
        "bem_initial_max_pressure_difference": relative(float(first["max_pressure_MPa"]),
                                                         float(bem_history["max_pressure_MPa"].iloc[0])),
        "bem_Ra_difference": relative(float(final["Ra_um"]), float(bem_history["Ra_um"].iloc[-1])),
        **loop_record(history, blocks, pressure_crossing(one, four)),
        "specific_wear_rate_mm3_per_N_m": 1e3 * case["wear"]["specific_wear_rate"],
        "running_in": verdicts, "running_in_criterion": "asperity_load_change",
        "running_in_end": verdicts["asperity_load_change"], "running_in_unit": "revolutions",
        "running_in_threshold_per_rev": threshold_per_rev,
    })
    return metrics


def asperity_rows(table: pd.DataFrame, number: int) -> pd.DataFrame:
    """The rows of asperity `number` (the thesis' numbering) of an asperity table, indexed by
    revolutions."""
    return table[table["asperity"] == number].set_index("revolutions")


def running_in_verdicts(history: pd.DataFrame, one: pd.DataFrame, four: pd.DataFrame,
                        threshold_per_rev: float) -> dict:
    """The revolution from which (summary.binned_first_steady, 20 equal intervals) the normal
    force [N] and mean pressure [MPa] of asperities 1 and 4 (`one`, `four`: the later of the
    two) and the wear rate [um/rev] change by less than `threshold_per_rev` per revolution,
    or None."""
    def later(column: str):
        ends = [binned_first_steady(frame.index, frame[column], threshold_per_rev) for frame in (one, four)]
        return None if None in ends else max(ends)

    return {"asperity_load_change": later("normal_force_N"), "asperity_pressure_change": later("mean_pressure_MPa"),
            "wear_rate_change": binned_first_steady(history["revolutions"], history["wear_rate_um_per_rev"],
                                                    threshold_per_rev)}


def pressure_crossing(one: pd.DataFrame, four: pd.DataFrame) -> float | None:
    """The first revolution at which asperity 4's mean pressure exceeds asperity 1's (thesis:
    after about 1600 revolutions), or None."""
    both = one.index.intersection(four.index)
    crossed = both[four.loc[both, "mean_pressure_MPa"].to_numpy() > one.loc[both, "mean_pressure_MPa"].to_numpy()]
    return float(crossed[0]) if len(crossed) else None


def final_state(final: pd.Series) -> dict:
    """The loop's final history row: revolutions, sliding distance [m], wear depth [um] and
    rate [um/rev], mean and maximum pressure [MPa], contact area [mm^2], Ra and Rq [um],
    Tamaas' wear depth [um], and the time [s] where the history has it."""
    metrics = {column: float(final[column]) for column in (
        "revolutions", "sliding_distance_m", "wear_depth_um", "wear_rate_um_per_rev", "mean_pressure_MPa",
        "max_pressure_MPa", "contact_area_mm2", "Ra_um", "Rq_um", "bem_wear_depth_um")}
    if "time_s" in final:
        metrics["time_s"] = float(final["time_s"])
    return metrics


def asperity_record(fe: pd.DataFrame, bem: pd.DataFrame) -> dict:
    """One asperity (asperity_rows) of the FE loop at the start and the end: mean and maximum
    pressure [MPa], normal force [N], wear depth [um]; Tamaas' beside it (None where its loop
    has no such asperity)."""
    return {"initial_mean_pressure_MPa": float(fe["mean_pressure_MPa"].iloc[0]),
            "mean_pressure_MPa": float(fe["mean_pressure_MPa"].iloc[-1]),
            "initial_normal_force_N": float(fe["normal_force_N"].iloc[0]),
            "initial_max_pressure_MPa": float(fe["max_pressure_MPa"].iloc[0]),
            "normal_force_N": float(fe["normal_force_N"].iloc[-1]),
            "wear_depth_um": float(fe["wear_depth_um"].iloc[-1]),
            "bem_initial_mean_pressure_MPa": float(bem["mean_pressure_MPa"].iloc[0]) if len(bem) else None,
            "bem_mean_pressure_MPa": float(bem["mean_pressure_MPa"].iloc[-1]) if len(bem) else None,
            "bem_wear_depth_um": float(bem["wear_depth_um"].iloc[-1]) if len(bem) else None}


def add_hertz_comparison(case: dict, derived: dict, first_asperity: dict) -> None:
    """Adds to asperity 1's record (asperity_record) the Hertz contact of the fresh summit at
    its own initial load (rough_rolling_sliding.summit_hertz): the mean pressure 2/3 p0 and
    the maximum p0 [MPa], and the FE's differences from them (FE / Hertz - 1)."""
    hertz = summit_hertz(case, derived, first_asperity["initial_normal_force_N"])
    first_asperity["hertz_initial_mean_pressure_MPa"] = 2.0 / 3.0 * hertz.max_pressure
    first_asperity["initial_mean_pressure_hertz_difference"] = relative(
        first_asperity["initial_mean_pressure_MPa"], 2.0 / 3.0 * hertz.max_pressure)
    first_asperity["hertz_initial_max_pressure_MPa"] = hertz.max_pressure
    first_asperity["initial_max_pressure_hertz_difference"] = relative(
        first_asperity["initial_max_pressure_MPa"], hertz.max_pressure)


def loop_record(history: pd.DataFrame, blocks: list[dict], crossing: float | None) -> dict:
    """The FE solve at each block start against the compliance solve of the same state (the
    largest change of the maximum pressure), the revolution of asperity 4's pressure crossing
    asperity 1's (pressure_crossing), and the loop's size: the worst mesh quality, the DOFs
    of the FE and compliance solves, phases per revolution, increments and blocks."""
    return {"fe_start_max_pressure_change": max(abs(b["fe_max_pressure_MPa"] / b["compliance_max_pressure_MPa"] - 1)
                                                for b in blocks),
            "asperity_4_above_1_from_revolution": crossing,
            "mesh_min_quality": float(history["mesh_min_quality"].min()),
            "dofs": max(b["dofs"] for b in blocks), "compliance_dofs": max(b["compliance_dofs"] for b in blocks),
            "phases_per_revolution": blocks[0]["phases"], "increments": int(len(history) - 1), "blocks": len(blocks)}
