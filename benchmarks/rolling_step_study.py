#!/usr/bin/env python3
"""Rolling increment study: how the residual depth of a rolled track depends on the rolling
step (a fraction of the contact half width b: for an asperity row, of one asperity's
contact; in 3D, of the Hertz radius a).

- ch3_rolling_smooth (default): omega* = 9 rolls one pass over 40 b; the residual sinking
  after lift-off is averaged from 25 to 30 b after the track start (where it is lowest: past
  the start dent, before the end effects) and over the middle half (the pipeline's residual
  depth); benchmarks/rolling_step_study.csv.
- ch3_rolling_rough2d: omega* = 9 (or --ratio) rolls one pass over its own track, one pitch
  from valley to valley over the middle asperity: the sinking of that asperity's summit, the
  pipeline's residual depth and the rms change from the fresh profile;
  benchmarks/rolling_step_study_rough2d.csv.
- ch3_ball_rough3d, ch3_jamari_mild_steel: 5 N (or --force) rolls one pass over the
  scenario's track, at steps below one element too: the pipeline's residual depth of the
  band |y| <= a, the rms change from the fresh strip and the lowering of the five highest
  summits beyond the band's; benchmarks/rolling_step_study_rough3d.csv, _jamari.csv.
2D runs are on the quick mesh (b/6) or --elements N per b with the scenario's other mesh and
solver settings (its grading and tolerance: columns of the table), 3D runs on the mesh of
--profile (full: 5 um elements). The table gets (updates the rows of that mesh and load) DOFs, rolling
steps, Newton iterations per rolling step, those depths, the largest plastic strain and
contact force, the changes against the run with half the step and the wall time.
ch3_rolling_smooth rolls at 0.0625 b on b/4 (full profile) and at 0.5 b on b/6 (quick).

Usage: .venv/bin/python benchmarks/rolling_step_study.py [--scenario S] [--ratio W | --force F]
       [--elements N | --profile P] [step fraction ...]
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

from rolling_steps import roll_pass, scenario_case, shipped, smooth_case  # noqa: E402
from runin import rolling  # noqa: E402
from runin.solver_io import Control  # noqa: E402

FRACTIONS = (0.5, 0.25, 0.125)
HALF_WIDTHS = 40
WINDOW = (25.0, 30.0)  # half widths after the track start
QUICK_ELEMENTS = 6  # the quick profile's elements per contact half width
SCENARIOS = {"ch3_rolling_smooth": "rolling_step_study.csv", "ch3_rolling_rough2d": "rolling_step_study_rough2d.csv",
             "ch3_ball_rough3d": "rolling_step_study_rough3d.csv",
             "ch3_jamari_mild_steel": "rolling_step_study_jamari.csv"}
THREE_D = ("ch3_ball_rough3d", "ch3_jamari_mild_steel")
DEPTHS = ("window_residual_depth_um", "summit_sinking_um", "residual_depth_um", "profile_change_from_fresh_rms_um",
          "summit_lowering_um")


def roll(fraction: float, scenario: str, load: float, mesh: int | str) -> dict:
    """One pass of `scenario` at rolling steps of `fraction` contact half widths (radii), under
    omega* = `load` (3D: `load` newtons), on `mesh` elements per contact half width (3D: the
    mesh of profile `mesh`): the study's row."""
    solver = {"rolling_step_fraction": fraction}
    if scenario in THREE_D:  # steps below one element too, so that a step can be halved
        solver["rolling_step_min_elements"] = 0
        row = {"normal_force_N": load, "profile": mesh}
        case, derived = scenario_case(scenario, {"normal_force": f"{load} N"}, mesh, solver=solver)
    else:  # the scenario's own mesh and solver settings but for the elements and the step
        raw = shipped(scenario)
        blocks = {"solver": {**raw.get("solver", {}), **solver},
                  "mesh": {**raw.get("mesh", {}), "elements_per_contact": mesh}}
        if scenario == "ch3_rolling_smooth":
            case, derived = smooth_case(load, HALF_WIDTHS, "quick", **blocks)
        else:
            case, derived = scenario_case(scenario, {"interference_ratio": load}, "quick", **blocks)
        row = {"interference_ratio": load, "elements_per_contact": mesh, "grading": case["mesh"]["grading"],
               "tolerance": case["solver"]["tolerance"]}
    b = derived["contact_size_estimate"]
    first, steps, surface, dofs, wall = roll_pass(case, derived)
    x0, _, dx = rolling.track(case, derived)
    x, sinking = surface["x_mm"].to_numpy(), -1e3 * surface["uy_mm"].to_numpy()
    rolled = steps[(steps["control"] != Control.LIFT_OFF) & (steps["counterface_x_mm"] != x0)]
    row.update(step_fraction=fraction, step_um=1e3 * dx, dofs=dofs, rolling_steps=len(rolled),
               newton_iterations_per_step=rolled["iterations"].mean())
    if scenario == "ch3_rolling_smooth":
        window = ((x - x0) / b >= WINDOW[0]) & ((x - x0) / b <= WINDOW[1])
        row["window_residual_depth_um"] = float(np.mean(sinking[window]))
    elif scenario == "ch3_rolling_rough2d":  # the middle asperity's summit sits at x = 0
        row["summit_sinking_um"] = float(sinking[np.argmin(np.abs(x))])
    row["residual_depth_um"] = first["residual_depth_um"]
    if scenario != "ch3_rolling_smooth":
        row["profile_change_from_fresh_rms_um"] = first["profile_change_from_fresh_rms_um"]
    if "summit_lowering_um" in first:
        row["summit_lowering_um"] = first["summit_lowering_um"]
    force = "max_force_N" if rolling.is_3d(case) else "max_force_N_per_mm"
    row.update({"max_equivalent_plastic_strain": first["max_equivalent_plastic_strain"], force: rolled["force"].max(),
                "wall_s": wall})
    return row


def main(fractions: list[float], scenario: str, load: float, mesh: int | str) -> None:
    n = len(fractions)
    with ProcessPoolExecutor(max_workers=2) as pool:  # one FreeFEM run per core
        rows = pd.DataFrame(list(pool.map(roll, fractions, repeat(scenario, n), repeat(load, n), repeat(mesh, n))))
    csv = ROOT / "benchmarks" / SCENARIOS[scenario]
    key = list(rows.columns[:rows.columns.get_loc("step_fraction") + 1])  # the load, the mesh and the step
    table = pd.concat([pd.read_csv(csv), rows], ignore_index=True) if csv.exists() else rows
    table = table.drop_duplicates(key, keep="last").sort_values(key, ascending=False)  # this run's rows win
    for column in (c for c in DEPTHS if c in table):
        change = table[column] / table.groupby(key[:-1])[column].shift(-1) - 1.0
        table[column.replace("_um", "_change_with_half_step")] = change
    table.to_csv(csv, index=False)
    with pd.option_context("display.width", 250, "display.precision", 4):
        print(table.to_string(index=False))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Rolling increment study of a rolling scenario.")
    parser.add_argument("fractions", nargs="*", type=float, default=list(FRACTIONS),
                        help="rolling steps, fractions of the contact half width")
    parser.add_argument("--scenario", choices=sorted(SCENARIOS), default="ch3_rolling_smooth")
    parser.add_argument("--ratio", type=float, default=9.0, help="interference ratio omega* (2D)")
    parser.add_argument("--force", type=float, default=5.0, help="normal force [N] (3D)")
    parser.add_argument("--elements", type=int, default=QUICK_ELEMENTS, help="elements per contact half width (2D)")
    parser.add_argument("--profile", choices=("quick", "full"), default="full", help="the mesh's profile (3D)")
    options = parser.parse_args()
    three_d = options.scenario in THREE_D
    main(options.fractions, options.scenario, options.force if three_d else options.ratio,
         options.profile if three_d else options.elements)
