#!/usr/bin/env python3
"""Rolling increment study of ch3_rolling_smooth: how the residual depth of steadily rolled
track depends on the rolling step (a fraction of the contact half width b).

Rolls omega* = 9 one pass over 40 contact half widths at each step fraction, on the quick
mesh (b/6) or with --elements N elements per half width, and writes (updates the rows of
that mesh in) benchmarks/rolling_step_study.csv: DOFs, rolling steps, Newton
iterations per rolling step, the residual sinking after lift-off averaged from 25 to 30 b
after the track start (where it is lowest: past the start dent, before the end effects),
the pipeline's residual depth (the middle half), the largest plastic strain and contact
force, the changes against the run with half the step and the wall time. ch3_rolling_smooth
rolls at 0.0625 b on b/4 (full profile) and at 0.5 b on b/6 (quick).

Usage: .venv/bin/python benchmarks/rolling_step_study.py [--elements N] [step fraction ...]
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

from rolling_steps import roll_pass, smooth_case  # noqa: E402
from runin import rolling  # noqa: E402

FRACTIONS = (0.5, 0.25, 0.125)
HALF_WIDTHS = 40
WINDOW = (25.0, 30.0)  # half widths after the track start
QUICK_ELEMENTS = 6  # the quick profile's elements per contact half width
CSV = ROOT / "benchmarks" / "rolling_step_study.csv"


def roll(fraction: float, elements: int = QUICK_ELEMENTS) -> dict:
    case, derived = smooth_case(9.0, HALF_WIDTHS, "quick", solver={"rolling_step_fraction": fraction},
                                mesh={"elements_per_contact": elements})
    b = derived["contact_size_estimate"]
    first, steps, surface, dofs, wall = roll_pass(case, derived)
    x0 = rolling.track(case, derived)[0]
    along = (surface["x_mm"].to_numpy() - x0) / b
    window = (along >= WINDOW[0]) & (along <= WINDOW[1])
    rolled = steps[(steps["control"] != rolling.CONTROL_CODES["lift_off"]) & (steps["counterface_x_mm"] != x0)]
    return {"elements_per_contact": elements, "step_fraction": fraction, "dofs": dofs, "rolling_steps": len(rolled),
            "newton_iterations_per_step": rolled["iterations"].mean(),
            "window_residual_depth_um": float(np.mean(-1e3 * surface["uy_mm"].to_numpy()[window])),
            "residual_depth_um": first["residual_depth_um"],
            "max_equivalent_plastic_strain": first["max_equivalent_plastic_strain"],
            "max_force_N_per_mm": rolled["force"].max(), "wall_s": wall}


def main(fractions: list[float], elements: int) -> None:
    with ProcessPoolExecutor(max_workers=2) as pool:  # one FreeFEM run per core
        rows = pd.DataFrame(list(pool.map(roll, fractions, repeat(elements, len(fractions)))))
    key = ["elements_per_contact", "step_fraction"]
    table = pd.concat([pd.read_csv(CSV), rows], ignore_index=True) if CSV.exists() else rows
    table = table.drop_duplicates(key, keep="last").sort_values(key, ascending=False)  # this run's rows win
    for column in ("window_residual_depth_um", "residual_depth_um"):
        change = table[column] / table.groupby("elements_per_contact")[column].shift(-1) - 1.0
        table[column.replace("_um", "_change_with_half_step")] = change
    table.to_csv(CSV, index=False)
    with pd.option_context("display.width", 200, "display.precision", 4):
        print(table.to_string(index=False))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Rolling increment study of ch3_rolling_smooth.")
    parser.add_argument("fractions", nargs="*", type=float, default=list(FRACTIONS),
                        help="rolling steps, fractions of the contact half width")
    parser.add_argument("--elements", type=int, default=QUICK_ELEMENTS, help="elements per contact half width")
    options = parser.parse_args()
    main(options.fractions, options.elements)
