"""Snakemake job of the grid study of ch5_rough_artificial on Tamaas: how the rough ball's
wear, Ra and the loads and mean pressures of asperities 1 and 4 depend on the grid spacing
(grid points per asperity pitch), the whole 2500-revolution loop at each.

The FE loop runs at 12 points per pitch (10 um; its dense compliance grows with the fourth
power of the points per pitch); Tamaas' half-space, which agrees with it at equal spacing
(summary.json, bem_*), runs here at each spacing of config/studies.yaml (6, 12 and 24), one
after the other, and rough_grid_study.csv gets one row per spacing: spacing and depths [um],
pressures [MPa], forces [N], wall time [s], and the relative change against the finest (the
last).
"""
import time

import pandas as pd

from runin import bem
from runin import scenario as scn
from runin.resolve import resolve
from runin.studies import ROOT


def study(name: str, points: int) -> dict:
    """The Tamaas loop of scenario `name` on `points` grid points per asperity pitch: the row."""
    raw = scn.load_scenario_files(ROOT / "config" / "scenarios")[name]
    raw.setdefault("mesh", {})["elements_per_pitch"] = points
    case, derived = resolve(name, raw, "full")
    start = time.perf_counter()
    history, asperities, _ = bem.rough_run(case, derived)
    wall = time.perf_counter() - start
    row = {"points_per_pitch": points, "spacing_um": 1e3 * case["mesh"]["contact_size"],
           "increments": len(history) - 1, "wear_depth_um": history["wear_depth_um"].iloc[-1],
           "Ra_um": history["Ra_um"].iloc[-1], "initial_max_pressure_MPa": history["max_pressure_MPa"].iloc[0]}
    for number in (1, 4):
        found = asperities[asperities["asperity"] == number].drop_duplicates("step")
        for when, index in (("initial", 0), ("final", -1)):
            row[f"asperity_{number}_{when}_force_N"] = found["normal_force_N"].iloc[index]
            row[f"asperity_{number}_{when}_mean_pressure_MPa"] = found["mean_pressure_MPa"].iloc[index]
    row["wall_s"] = wall
    return row


def table(name: str, points_per_pitch: list[int]) -> pd.DataFrame:
    """One row per grid, with the relative change of wear and asperity loads against the last."""
    found = pd.DataFrame([study(name, points) for points in points_per_pitch])
    finest = found.iloc[-1]
    for column in ("wear_depth_um", "asperity_1_final_force_N", "asperity_4_final_force_N",
                   "asperity_1_final_mean_pressure_MPa", "asperity_4_final_mean_pressure_MPa"):
        found[f"{column}_change"] = found[column] / finest[column] - 1.0
    return found


if __name__ == "__main__":  # the Snakemake job
    study_config = snakemake.params.study
    table(study_config["scenario"], study_config["points_per_pitch"]).to_csv(snakemake.output.table, index=False)
