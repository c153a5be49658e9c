"""Snakemake jobs of the track length study of ch3_rolling_smooth: does the middle of the
pipeline's 30-half-width track give what the thesis' 15 mm track gives?

Rule rolling_track_row rolls one omega* one pass (quick profile: b/6, steps of 0.5 b) over
`half_widths` contact half widths b or over the thesis' track (config/studies.yaml), on the
thesis' 10 x 20 mm block without a lead-in (runin.studies.THESIS_BLOCK); rule rolling_track_study gathers them into
rolling_track_study.csv: DOFs, the pipeline's residual depth (mean sinking of the middle half
of the track after lift-off), the residual depth at the track middle (within 1 b of it), how
much it varies along the middle half (first and last eighth of the track) [um], the contact
force with the cylinder nearest the middle [N/mm], the wall time [s] and the change of the
residual depth from the short track; and rolling_track_profiles.csv, the residual sinking
[um] along each track (x in b from the track start).
"""
import numpy as np
import pandas as pd

from runin.models.rolling import solve as rolling
from runin.studies import roll_pass, rows, smooth_case


def roll(ratio: float, half_widths: float, track_mm: float | None) -> tuple[dict, pd.DataFrame]:
    """One pass at omega* = `ratio` over `track_mm` (None: `half_widths` b): the study's row
    and the residual sinking along the track (x in b from the track start)."""
    case, derived = smooth_case(ratio, half_widths, "quick")
    b = derived["contact_size_estimate"]
    if track_mm is not None:
        case["motion"]["rolling_distance"] = track_mm
    first, steps, surface, dofs, wall = roll_pass(case, derived)
    x0, x1, _ = rolling.track(case, derived)
    surface = surface[(surface["x_mm"] >= x0) & (surface["x_mm"] <= x1)]
    along, sinking = (surface["x_mm"].to_numpy() - x0) / b, -1e3 * surface["uy_mm"].to_numpy()
    rolled = (x1 - x0) / b
    eighth = rolled / 8.0

    def mean_between(lo: float, hi: float) -> float:
        return float(np.mean(sinking[(along >= lo) & (along <= hi)]))

    middle = int(np.argmin(np.abs(steps["counterface_x_mm"] - 0.5 * (x0 + x1)) + 1e9 * (steps["control"] != 0)))
    row = {"interference_ratio": ratio, "track_mm": x1 - x0, "track_half_widths": rolled, "dofs": dofs,
           "residual_depth_um": first["residual_depth_um"],
           "middle_residual_depth_um": mean_between(0.5 * rolled - 1.0, 0.5 * rolled + 1.0),
           "first_eighth_of_middle_um": mean_between(2 * eighth, 3 * eighth),
           "last_eighth_of_middle_um": mean_between(5 * eighth, 6 * eighth),
           "middle_force_N_per_mm": float(steps["force"].iloc[middle]), "wall_s": wall}
    profile = pd.DataFrame({"interference_ratio": ratio, "track_mm": x1 - x0, "x_over_b": along,
                            "residual_sinking_um": sinking})
    return row, profile


def table(found: pd.DataFrame, half_widths: float) -> pd.DataFrame:
    """The rows (per omega*, the short track first) with the change of the residual depth
    from the short track."""
    short = found.groupby("interference_ratio", sort=False)["residual_depth_um"].transform("first")
    return found.assign(**{f"change_from_{half_widths:g}_b": found["residual_depth_um"] / short - 1.0})


if __name__ == "__main__":  # the Snakemake job
    params = snakemake.params
    if snakemake.rule == "rolling_track_row":
        found, along = roll(float(snakemake.wildcards.ratio), params.half_widths, params.track_mm)
        pd.DataFrame([found]).to_csv(snakemake.output.row, index=False)
        along.to_csv(snakemake.output.profile, index=False)
    else:
        table(rows(snakemake.input.rows), params.half_widths).to_csv(snakemake.output.table, index=False)
        rows(snakemake.input.profiles).to_csv(snakemake.output.profiles, index=False, float_format="%.6g")
