"""Snakemake job: wall time per rolling increment of ch3_rolling_smooth at full resolution,
and where it goes (return map with internal forces, tangent assembly, factorisations and
solves).

Rolls each omega* of config/studies.yaml over a track of `half_widths` contact half widths
(24), one pass, one after the other, and writes rolling_steps.csv: DOFs, rolling steps,
seconds per rolling step, Newton iterations, FreeFEM time [s] and the solver's own CPU
profile (solver_profile.txt: counters, and CPU seconds).
"""
import pandas as pd

from runin.solver_io import Control
from runin.studies import rolled_steps, smooth_case


def measure(ratio: float, half_widths: float) -> dict:
    """One pass at omega* = `ratio` over `half_widths` contact half widths: the row."""
    steps, profile, info, timing = rolled_steps(*smooth_case(ratio, half_widths))
    moving = steps[(steps["control"] != Control.LIFT_OFF)
                   & (steps["counterface_x_mm"] != steps["counterface_x_mm"].iloc[0])]
    row = {"interference_ratio": ratio, "dofs": info["ndof"], "rolling_steps": len(moving),
           "seconds_per_rolling_step": moving["seconds"].mean(), "max_seconds_per_step": moving["seconds"].max(),
           "newton_iterations_per_step": moving["iterations"].mean(), "freefem_s": timing["freefem"]}
    row.update(profile)
    return row


if __name__ == "__main__":  # the Snakemake job
    study_config = snakemake.params.study
    found = pd.DataFrame([measure(float(ratio), study_config["half_widths"]) for ratio in study_config["ratios"]])
    found.to_csv(snakemake.output.table, index=False)
