#!/usr/bin/env python3
"""Grid study of ch5_rough_artificial on Tamaas: how the rough ball's wear, Ra and the loads
and mean pressures of asperities 1 and 4 depend on the grid spacing (grid points per
asperity pitch), the whole 2500-revolution loop at each.

The FE loop runs at 12 points per pitch (10 um; its dense compliance grows with the fourth
power of the points per pitch); Tamaas' half-space, which agrees with it at equal spacing
(summary.json, bem_*), runs here at 6, 12 and 24, and benchmarks/rough_grid_study.csv gets
one row per spacing, with the change against the finest.

Usage: .venv/bin/python benchmarks/rough_grid_study.py
"""
import sys
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from runin import bem  # noqa: E402
from runin import scenario as scn  # noqa: E402
from runin.resolve import resolve

NAME = "ch5_rough_artificial"
POINTS_PER_PITCH = (6, 12, 24)


def study(points: int) -> dict:
    raw = scn.load_scenario_files(ROOT / "config" / "scenarios")[NAME]
    raw.setdefault("mesh", {})["elements_per_pitch"] = points
    case, derived = resolve(NAME, raw, "full")
    start = time.perf_counter()
    history, asperities, _ = bem.rough_run(case, derived)
    wall = time.perf_counter() - start
    row = {"points_per_pitch": points, "spacing_um": 1e3 * case["mesh"]["contact_size"],
           "increments": len(history) - 1, "wear_depth_um": history["wear_depth_um"].iloc[-1],
           "Ra_um": history["Ra_um"].iloc[-1], "initial_max_pressure_MPa": history["max_pressure_MPa"].iloc[0]}
    for number in (1, 4):
        rows = asperities[asperities["asperity"] == number].drop_duplicates("step")
        for when, index in (("initial", 0), ("final", -1)):
            row[f"asperity_{number}_{when}_force_N"] = rows["normal_force_N"].iloc[index]
            row[f"asperity_{number}_{when}_mean_pressure_MPa"] = rows["mean_pressure_MPa"].iloc[index]
    row["wall_s"] = wall
    return row


def main() -> None:
    table = pd.DataFrame([study(points) for points in POINTS_PER_PITCH])
    finest = table.iloc[-1]
    for column in ("wear_depth_um", "asperity_1_final_force_N", "asperity_4_final_force_N",
                   "asperity_1_final_mean_pressure_MPa", "asperity_4_final_mean_pressure_MPa"):
        table[f"{column}_change"] = table[column] / finest[column] - 1.0
    out = ROOT / "benchmarks" / "rough_grid_study.csv"
    table.to_csv(out, index=False)
    print(table.T.to_string())


if __name__ == "__main__":
    main()
