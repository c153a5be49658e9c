"""Snakemake jobs of the steadiness study of ch3_rolling_smooth: why the residual depth along
the middle half of the track is not steady, and what makes it so.

Each run rolls one pass at omega* = `ratio` over the scenario's 15 mm track (or the
`track_mm` of the study or the run) on a mesh of `elements` per contact half width b (the
interference estimate) with steps of `step_fraction` b (config/studies.yaml), changing one
thing at a time: the block's length (`width`), the load control (`force_of`: the run rolls
at the force that run carried with the cylinder at the track middle), a lead-in rolled
before the track (`lead_in_half_widths`), the track's length. This job (rule
rolling_steadiness_row) rolls one run; rule rolling_steadiness (rolling_steadiness_report.py)
gathers them into rolling_steadiness.csv: per run the force at the
track's start, middle and end [N/mm], the residual depth and the plastic depth
(runin.models.rolling.plastic_depth) of the first and last quarter of the track's middle
half [um] and their relative differences, DOFs and wall time [s]; and
rolling_steadiness_profiles.csv, the residual sinking and the plastic depth (in bins of
`bin_mm`) [um] and the force [N/mm] along the rolled path (x in mm from the track middle),
drawn in rolling_steadiness.png.
"""
from pathlib import Path

import numpy as np
import pandas as pd

from runin.models.rolling import solve as rolling
from runin.models.rolling.plastic_depth import plastic_depths
from runin.solver_io import Control
from runin.studies import roll_pass, scenario_case, shipped


def study_mesh(settings: dict) -> tuple[float, float, float]:
    """The contact half width b of the interference estimate at omega* = ratio, the element
    size (b / elements) and the rolling step (step_fraction b) [mm] of every run."""
    _, derived = scenario_case("ch3_rolling_smooth", {"interference_ratio": settings["ratio"]}, "full")
    b = derived["contact_size_estimate"]
    return b, b / settings["elements"], settings["step_fraction"] * b


def run_case(settings: dict, run: dict, force: float | None) -> tuple[dict, dict]:
    """(case, derived) of one run: the scenario's track and block depth, the run's block
    length and lead-in (in b), the load (omega* = ratio, or `force` [N/mm]), the study's mesh
    and step."""
    b, size, step = study_mesh(settings)
    load = {"interference_ratio": settings["ratio"]} if force is None else {"normal_force": f"{force} N/mm"}
    geometry = {**shipped("ch3_rolling_smooth")["geometry"], "width": run["width"]}
    track = run.get("track_mm", settings.get("track_mm"))
    motion = {"rolling_distance": f"{track} mm" if track else shipped("ch3_rolling_smooth")["motion"]["rolling_distance"],
              "lead_in_distance": f"{run.get('lead_in_half_widths', 0) * b} mm"}
    case, derived = scenario_case("ch3_rolling_smooth", load, "full", geometry=geometry, motion=motion,
                                  mesh={"contact_size": f"{size} mm", "grading": 0.2},
                                  solver={"rolling_step_fraction": 0.25, "tolerance": 1.0e-6})
    case["solver"]["rolling_step_fraction"] = step / derived["contact_size_estimate"]
    return case, derived


def roll(settings: dict, label: str, force: float | None, folder: Path) -> tuple[dict, pd.DataFrame]:
    """One run, rolled in `folder`: its row, and the sinking, the plastic depth (in bins of
    `settings['bin_mm']`) and the force along the rolled path."""
    run = settings["runs"][label]
    case, derived = run_case(settings, run, force)
    first, steps, surface, dofs, wall = roll_pass(case, derived, folder)
    (x0, x1, _), start = rolling.track(case, derived), rolling.rolled_from(case, derived)
    rolled = steps[(steps["control"] != Control.LIFT_OFF) & (steps["counterface_x_mm"] > start)]
    force_at = {where: float(np.interp(x, rolled["counterface_x_mm"], rolled["force"]))
                for where, x in (("start", x0), ("middle", 0.5 * (x0 + x1)), ("end", x1))}
    first_quarter, last_quarter = first["residual_depth_first_quarter_um"], first["residual_depth_last_quarter_um"]
    row = {"run": label, "interference_ratio": settings["ratio"], "block_length_mm": case["geometry"]["width"],
           "control": "force" if force is not None else "interference",
           "lead_in_mm": x0 - start, "track_mm": x1 - x0,
           **{f"force_at_track_{where}_N_per_mm": value for where, value in force_at.items()},
           "residual_depth_um": first["residual_depth_um"], "first_quarter_of_middle_um": first_quarter,
           "last_quarter_of_middle_um": last_quarter, "last_to_first_quarter_change": last_quarter / first_quarter - 1,
           "plastic_depth_um": first["plastic_depth_um"],
           "plastic_depth_first_quarter_um": first["plastic_depth_first_quarter_um"],
           "plastic_depth_last_quarter_um": first["plastic_depth_last_quarter_um"],
           "plastic_depth_last_to_first_quarter_change":
               first["plastic_depth_last_quarter_um"] / first["plastic_depth_first_quarter_um"] - 1,
           "dofs": dofs, "wall_s": wall}
    inside = (surface["x_mm"] >= start) & (surface["x_mm"] <= x1)
    along = pd.DataFrame({"run": label, "x_mm": surface["x_mm"][inside], "quantity": "residual_sinking_um",
                          "value": -1e3 * surface["uy_mm"][inside]})
    loads = pd.DataFrame({"run": label, "x_mm": rolled["counterface_x_mm"], "quantity": "force_N_per_mm",
                          "value": rolled["force"]})
    lift_off = int(steps.loc[steps["control"] == Control.LIFT_OFF, "step"].iloc[0])
    edges = np.arange(start, x1 + 1e-9, settings["bin_mm"])
    bins = {f"{lo:.6f}": (lo, hi) for lo, hi in zip(edges[:-1], edges[1:])}
    depths = plastic_depths(folder / f"field_{lift_off:04d}.vtu", case["material"]["nu"], bins)
    plastic = pd.DataFrame({"run": label, "x_mm": [0.5 * (lo + hi) for lo, hi in bins.values()],
                            "quantity": "plastic_depth_um", "value": list(depths.values())})
    return row, pd.concat([along, plastic, loads], ignore_index=True)


if __name__ == "__main__":  # the Snakemake job
    settings, label, force = dict(snakemake.params.study), snakemake.params.label, None
    if "force_of" in settings["runs"][label]:  # the force the named run carried at the track middle
        force = float(pd.read_csv(snakemake.input.force_of[0])["force_at_track_middle_N_per_mm"].iloc[0])
    found, along = roll(settings, label, force, Path(snakemake.output.run))
    pd.DataFrame([found]).to_csv(snakemake.output.row, index=False)
    along.to_csv(snakemake.output.profile, index=False, float_format="%.6g")
