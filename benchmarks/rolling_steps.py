#!/usr/bin/env python3
"""Wall time per rolling increment of ch3_rolling_smooth at full resolution, and where it
goes (return map with internal forces, tangent assembly, factorisations and solves).

Rolls each chosen omega* over a track of `half_widths` contact half widths (default 24), one
pass, and writes benchmarks/rolling_steps.csv: DOFs, rolling steps, seconds per rolling
step, Newton iterations, and the solver's own CPU profile (solver_profile.txt).

Usage: .venv/bin/python benchmarks/rolling_steps.py [omega* ...]
"""
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from runin import histories, rolling  # noqa: E402
from runin.resolve import resolve  # noqa: E402
from runin.solver_io import Control  # noqa: E402

HALF_WIDTHS = 24


def shipped(name: str) -> dict:
    """The shipped scenario file `name` as written (units unresolved)."""
    return yaml.safe_load((ROOT / "config" / "scenarios" / f"{name}.yaml").read_text())


def scenario_case(name: str, load: dict, profile: str = "full", **blocks) -> tuple[dict, dict]:
    """(case, derived) of the rolling scenario `name` under `load` (its load block's keys,
    such as interference_ratio), one pass; `blocks` replace whole scenario blocks (mesh=...,
    solver=...), and the scenario's quick overrides of those blocks with them."""
    raw = shipped(name)
    raw.pop("sweep", None)
    raw["load"].update(load, passes=1)
    raw.update(blocks)
    raw["quick"] = {key: value for key, value in raw.get("quick", {}).items() if key.split(".")[0] not in blocks}
    return resolve(name, raw, profile)


def smooth_case(ratio: float, half_widths: float, profile: str = "full", **blocks) -> tuple[dict, dict]:
    """scenario_case of ch3_rolling_smooth over a track of `half_widths` contact half widths."""
    case, derived = scenario_case("ch3_rolling_smooth", {"interference_ratio": ratio}, profile, **blocks)
    case["motion"]["rolling_distance"] = half_widths * derived["contact_size_estimate"]
    return case, derived


def roll_pass(case: dict, derived: dict) -> tuple[dict, pd.DataFrame, pd.DataFrame, int, float]:
    """Roll `case` (one pass) in a scratch folder: the pass's metrics (rolling.collect), the
    solver's steps, the surface after lift-off, the DOFs and the wall time [s]."""
    with tempfile.TemporaryDirectory() as folder:
        run = Path(folder)
        start = time.perf_counter()
        rolling.solve(case, derived, run, run / "freefem.log")
        wall = time.perf_counter() - start
        first = rolling.collect(case, derived, run)[2]["passes"][0]
        steps = pd.read_csv(run / "steps.tsv", sep="\t")
        lift_off = int(steps.loc[steps["control"] == Control.LIFT_OFF, "step"].iloc[0])
        surface = histories.read_surface(run / f"surface_{lift_off:04d}.txt")
        return first, steps, surface, histories.read_info(run)["ndof"], wall


def measure(ratio: float) -> dict:
    case, derived = smooth_case(ratio, HALF_WIDTHS)
    with tempfile.TemporaryDirectory() as folder:
        run = Path(folder)
        timing = rolling.solve(case, derived, run, run / "freefem.log")
        steps = pd.read_csv(run / "steps.tsv", sep="\t")
        profile = histories.read_solver_profile(run)
        info = histories.read_info(run)
    moving = steps[(steps["control"] != 2) & (steps["counterface_x_mm"] != steps["counterface_x_mm"].iloc[0])]
    row = {"interference_ratio": ratio, "dofs": info["ndof"], "rolling_steps": len(moving),
           "seconds_per_rolling_step": moving["seconds"].mean(), "max_seconds_per_step": moving["seconds"].max(),
           "newton_iterations_per_step": moving["iterations"].mean(), "freefem_s": timing["freefem"]}
    row.update(profile)
    return row


def main(ratios: list[float]) -> None:
    table = pd.DataFrame([measure(r) for r in ratios])
    table.to_csv(ROOT / "benchmarks" / "rolling_steps.csv", index=False)
    with pd.option_context("display.width", 200, "display.precision", 3):
        print(table.to_string(index=False))


if __name__ == "__main__":
    main([float(r) for r in sys.argv[1:]] or [1.0, 9.0])
