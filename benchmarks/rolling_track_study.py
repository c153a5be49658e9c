#!/usr/bin/env python3
"""Track length study of ch3_rolling_smooth: does the middle of the pipeline's 30-half-width
track give what the thesis' 15 mm track gives?

Rolls each omega* one pass (quick profile: b/6, steps of 0.5 b) over 30 contact half widths
b and over the thesis' 15 mm, on the thesis' 10 x 20 mm block, and writes
benchmarks/rolling_track_study.csv: DOFs, the pipeline's residual depth (mean sinking of
the middle half of the track after lift-off), the residual depth at the track middle
(within 1 b of it), how much it varies along the middle half (first and last eighth of the
track), the contact force with the cylinder nearest the middle and the wall time; and
benchmarks/rolling_track_profiles.csv, the residual sinking along each track.

Usage: .venv/bin/python benchmarks/rolling_track_study.py [omega* ...]
"""
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from rolling_steps import roll_pass, smooth_case  # noqa: E402
from runin import rolling  # noqa: E402

THESIS_TRACK_MM = 15.0
HALF_WIDTHS = 30


def roll(ratio: float, track_mm: float | None) -> tuple[dict, pd.DataFrame]:
    """One pass at omega* = `ratio` over `track_mm` (None: 30 b): the study's row and the
    residual sinking along the track (x in b from the track start)."""
    case, derived = smooth_case(ratio, HALF_WIDTHS, "quick")
    b = derived["contact_size_estimate"]
    if track_mm is not None:
        case["motion"]["rolling_distance"] = track_mm
    first, steps, surface, dofs, wall = roll_pass(case, derived)
    x0, x1, _ = rolling.track(case, derived)
    surface = surface[(surface["x_mm"] >= x0) & (surface["x_mm"] <= x1)]
    along, sinking = (surface["x_mm"].to_numpy() - x0) / b, -1e3 * surface["uy_mm"].to_numpy()
    half_widths = (x1 - x0) / b
    eighth = half_widths / 8.0

    def mean_between(lo: float, hi: float) -> float:
        return float(np.mean(sinking[(along >= lo) & (along <= hi)]))

    middle = int(np.argmin(np.abs(steps["counterface_x_mm"] - 0.5 * (x0 + x1)) + 1e9 * (steps["control"] != 0)))
    row = {"interference_ratio": ratio, "track_mm": x1 - x0, "track_half_widths": half_widths, "dofs": dofs,
           "residual_depth_um": first["residual_depth_um"],
           "middle_residual_depth_um": mean_between(0.5 * half_widths - 1.0, 0.5 * half_widths + 1.0),
           "first_eighth_of_middle_um": mean_between(2 * eighth, 3 * eighth),
           "last_eighth_of_middle_um": mean_between(5 * eighth, 6 * eighth),
           "middle_force_N_per_mm": float(steps["force"].iloc[middle]), "wall_s": wall}
    profile = pd.DataFrame({"interference_ratio": ratio, "track_mm": x1 - x0, "x_over_b": along,
                            "residual_sinking_um": sinking})
    return row, profile


def main(ratios: list[float]) -> None:
    jobs = [(ratio, track_mm) for ratio in ratios for track_mm in (None, THESIS_TRACK_MM)]
    with ProcessPoolExecutor(max_workers=2) as pool:  # one FreeFEM run per core
        results = list(pool.map(roll, *zip(*jobs)))
    table = pd.DataFrame([row for row, _ in results])
    short = table.groupby("interference_ratio")["residual_depth_um"].transform("first")
    table["change_from_30_b"] = table["residual_depth_um"] / short - 1.0
    table.to_csv(ROOT / "benchmarks" / "rolling_track_study.csv", index=False)
    profiles = pd.concat([profile for _, profile in results])
    profiles.to_csv(ROOT / "benchmarks" / "rolling_track_profiles.csv", index=False, float_format="%.6g")
    with pd.option_context("display.width", 200, "display.precision", 4):
        print(table.to_string(index=False))


if __name__ == "__main__":
    main([float(r) for r in sys.argv[1:]] or [3.0, 6.0, 9.0])
