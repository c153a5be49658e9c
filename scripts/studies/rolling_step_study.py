"""Snakemake jobs of the rolling step study: how the residual depth of a rolled track depends
on the rolling step (a fraction of the contact half width b: for an asperity row, of one
asperity's contact; in 3D, of the Hertz radius a). config/studies.yaml lists each table's
scenario and runs; rule rolling_step_row rolls one step of one run, rule rolling_step_study
gathers a table's rows.

- ch3_rolling_smooth: omega* rolls one pass over 40 b; the residual sinking after lift-off is
  averaged from 25 to 30 b after the track start (where it is lowest: past the start dent,
  before the end effects) and over the middle half (the pipeline's residual depth).
- ch3_rolling_rough2d: omega* rolls one pass over its own track, one pitch from valley to
  valley over the middle asperity: the sinking of that asperity's summit, the pipeline's
  residual depth and the rms change from the fresh profile.
- ch3_ball_rough3d, ch3_jamari_mild_steel: a force rolls one pass over the scenario's track,
  at steps below one element too: the pipeline's residual depth of the band |y| <= a, the rms
  change from the fresh strip and the lowering of the five highest summits beyond the band's.

2D runs are on `elements` per b with the scenario's other mesh and solver settings (its
grading and tolerance: columns of the table) or a run's own, 3D runs on the mesh of a
profile (full: 5 um elements). A row: DOFs, rolling steps, Newton iterations per rolling
step, those depths [um], the largest plastic strain and contact force (N/mm in 2D, N in 3D),
the wall time [s]; the table adds the changes against the row with half the step.
"""
import numpy as np
import pandas as pd

from runin.models.rolling import solve as rolling
from runin.solver_io import Control
from runin.studies import roll_pass, rows, scenario_case, shipped, smooth_case

HALF_WIDTHS = 40
WINDOW = (25.0, 30.0)  # half widths after the track start
THREE_D = ("ch3_ball_rough3d", "ch3_jamari_mild_steel")
DEPTHS = ("window_residual_depth_um", "summit_sinking_um", "residual_depth_um", "profile_change_from_fresh_rms_um",
          "summit_lowering_um")


def study_case(fraction: float, scenario: str, run: dict) -> tuple[dict, dict, dict]:
    """(case, derived, the row's load and mesh columns) of `run` (config/studies.yaml) at
    rolling steps of `fraction` contact half widths (radii)."""
    solver = {"rolling_step_fraction": fraction}
    if scenario in THREE_D:  # steps below one element too, so that a step can be halved
        solver["rolling_step_min_elements"] = 0
        force = float(run["force"])
        case, derived = scenario_case(scenario, {"normal_force": f"{force} N"}, run["profile"], solver=solver)
        return case, derived, {"normal_force_N": force, "profile": run["profile"]}
    # the scenario's own mesh and solver settings (or the run's) but for the elements and the step
    raw = shipped(scenario)
    blocks = {"solver": {**raw.get("solver", {}), **run.get("solver", {}), **solver},
              "mesh": {**raw.get("mesh", {}), **run.get("mesh", {}), "elements_per_contact": run["elements"]}}
    ratio = float(run["ratio"])
    if scenario == "ch3_rolling_smooth":
        case, derived = smooth_case(ratio, HALF_WIDTHS, "quick", **blocks)
    else:
        case, derived = scenario_case(scenario, {"interference_ratio": ratio}, "quick", **blocks)
    return case, derived, {"interference_ratio": ratio, "elements_per_contact": run["elements"],
                           "grading": case["mesh"]["grading"], "tolerance": case["solver"]["tolerance"]}


def roll(fraction: float, scenario: str, run: dict) -> dict:
    """One pass of `scenario` as `run` at rolling steps of `fraction` contact half widths
    (radii): the study's row."""
    case, derived, row = study_case(fraction, scenario, run)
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


def table(found: pd.DataFrame) -> pd.DataFrame:
    """The rows of a table's runs: of equal load, mesh and step the last one, sorted by them
    (descending), with the relative change of each depth against the row with half the step."""
    key = list(found.columns[:found.columns.get_loc("step_fraction") + 1])  # the load, the mesh and the step
    found = found.drop_duplicates(key, keep="last").sort_values(key, ascending=False)
    for column in (c for c in DEPTHS if c in found):
        change = found[column] / found.groupby(key[:-1])[column].shift(-1) - 1.0
        found[column.replace("_um", "_change_with_half_step")] = change
    return found


if __name__ == "__main__":  # the Snakemake job
    if snakemake.rule == "rolling_step_row":
        found = roll(float(snakemake.wildcards.fraction), snakemake.params.scenario, snakemake.params.run)
        pd.DataFrame([found]).to_csv(snakemake.output.row, index=False)
    else:
        table(rows(snakemake.input.rows)).to_csv(snakemake.output.table, index=False)
