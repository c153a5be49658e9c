#!/usr/bin/env python3
"""Rolling increment study: how the residual depth of a rolled track depends on the rolling
step (a fraction of the contact half width b: for an asperity row, of one asperity's
contact).

ch3_rolling_smooth (default): omega* = 9 rolls one pass over 40 b; the residual sinking
after lift-off is averaged from 25 to 30 b after the track start (where it is lowest: past
the start dent, before the end effects) and over the middle half (the pipeline's residual
depth); benchmarks/rolling_step_study.csv. ch3_rolling_rough2d (--scenario): omega* = 9
(or --ratio) rolls one pass over its own track, one pitch from valley to valley over the
middle asperity; the sinking of that asperity's summit, the pipeline's residual depth and
the rms change from the fresh profile; benchmarks/rolling_step_study_rough2d.csv.
Each run is on the quick mesh (b/6) or --elements N per b; the table gets (updates the rows
of that mesh and ratio) DOFs, rolling steps, Newton iterations per rolling step, those
depths, the largest plastic strain and contact force, the changes against the run with
half the step and the wall time. ch3_rolling_smooth rolls at 0.0625 b on b/4 (full profile)
and at 0.5 b on b/6 (quick).

Usage: .venv/bin/python benchmarks/rolling_step_study.py [--scenario S] [--ratio W]
       [--elements N] [step fraction ...]
"""
import argparse
import sys
from concurrent.futures import ProcessPoolExecutor
from itertools import repeat
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from rolling_steps import roll_pass, scenario_case, smooth_case  # noqa: E402
from runin import rolling  # noqa: E402

FRACTIONS = (0.5, 0.25, 0.125)
HALF_WIDTHS = 40
WINDOW = (25.0, 30.0)  # half widths after the track start
QUICK_ELEMENTS = 6  # the quick profile's elements per contact half width
SCENARIOS = {"ch3_rolling_smooth": "rolling_step_study.csv", "ch3_rolling_rough2d": "rolling_step_study_rough2d.csv"}
DEPTHS = ("window_residual_depth_um", "summit_sinking_um", "residual_depth_um", "profile_change_from_fresh_rms_um")


def roll(fraction: float, elements: int, scenario: str, ratio: float) -> dict:
    blocks = {"solver": {"rolling_step_fraction": fraction}, "mesh": {"elements_per_contact": elements}}
    if scenario == "ch3_rolling_smooth":
        case, derived = smooth_case(ratio, HALF_WIDTHS, "quick", **blocks)
    else:
        case, derived = scenario_case(scenario, ratio, "quick", **blocks)
    b = derived["contact_size_estimate"]
    first, steps, surface, dofs, wall = roll_pass(case, derived)
    x0 = rolling.track(case, derived)[0]
    x, sinking = surface["x_mm"].to_numpy(), -1e3 * surface["uy_mm"].to_numpy()
    rolled = steps[(steps["control"] != rolling.CONTROL_CODES["lift_off"]) & (steps["counterface_x_mm"] != x0)]
    row = {"interference_ratio": ratio, "elements_per_contact": elements, "step_fraction": fraction, "dofs": dofs,
           "rolling_steps": len(rolled), "newton_iterations_per_step": rolled["iterations"].mean()}
    if scenario == "ch3_rolling_smooth":
        window = ((x - x0) / b >= WINDOW[0]) & ((x - x0) / b <= WINDOW[1])
        row["window_residual_depth_um"] = float(np.mean(sinking[window]))
    else:  # the middle asperity's summit sits at x = 0
        row["summit_sinking_um"] = float(sinking[np.argmin(np.abs(x))])
        row["profile_change_from_fresh_rms_um"] = first["profile_change_from_fresh_rms_um"]
    row.update(residual_depth_um=first["residual_depth_um"],
               max_equivalent_plastic_strain=first["max_equivalent_plastic_strain"],
               max_force_N_per_mm=rolled["force"].max(), wall_s=wall)
    return row


def main(fractions: list[float], elements: int, scenario: str, ratio: float) -> None:
    n = len(fractions)
    with ProcessPoolExecutor(max_workers=2) as pool:  # one FreeFEM run per core
        rows = pd.DataFrame(list(pool.map(roll, fractions, repeat(elements, n), repeat(scenario, n),
                                          repeat(ratio, n))))
    csv = ROOT / "benchmarks" / SCENARIOS[scenario]
    key = ["interference_ratio", "elements_per_contact", "step_fraction"]
    table = pd.concat([pd.read_csv(csv), rows], ignore_index=True) if csv.exists() else rows
    table = table.drop_duplicates(key, keep="last").sort_values(key, ascending=False)  # this run's rows win
    for column in (c for c in DEPTHS if c in table):
        change = table[column] / table.groupby(key[:2])[column].shift(-1) - 1.0
        table[column.replace("_um", "_change_with_half_step")] = change
    table.to_csv(csv, index=False)
    with pd.option_context("display.width", 250, "display.precision", 4):
        print(table.to_string(index=False))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Rolling increment study of a rolling scenario.")
    parser.add_argument("fractions", nargs="*", type=float, default=list(FRACTIONS),
                        help="rolling steps, fractions of the contact half width")
    parser.add_argument("--scenario", choices=sorted(SCENARIOS), default="ch3_rolling_smooth")
    parser.add_argument("--ratio", type=float, default=9.0, help="interference ratio omega*")
    parser.add_argument("--elements", type=int, default=QUICK_ELEMENTS, help="elements per contact half width")
    options = parser.parse_args()
    main(options.fractions, options.elements, options.scenario, options.ratio)
