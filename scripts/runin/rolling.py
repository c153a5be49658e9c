"""Rolling contact: a rigid cylinder rolls, frictionless, over an elastic-plastic block in
plane strain, pass after pass (thesis section 3.3), smooth or rough (section 3.4: a
roughness block of the scenario makes the block's top profile, summits at y = 0).

One FreeFEM run (contact2d.edp) takes the whole load program: per pass, a ramp to the
normal force (or interference) at the start of the track, then increments of the
counterface position along it at that load, then a lift-off that leaves the residual
state; the plastic state carries over from step to step and from pass to pass. The body is
the whole block (no symmetry), its fine zone covers the track. Each pass saves the fields
(stress, plastic strain) at full load with the cylinder nearest the track middle and after
lift-off. Units: mm, N/mm, MPa.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pandas as pd

from .freefem import run as run_freefem
from .histories import read_info, read_surface
from .meshing import BodyMeshSpec, build_body_mesh
from .roughness import Surface
from .scenario import is_rough
from .static_contact import CONTROL_CODES, Step, body_profile, solver_options, write_program


def track(case: dict, derived: dict) -> tuple[float, float, float]:
    """Start and end of the rolled track, centred on the block, and the increment [mm]."""
    length = case["motion"]["rolling_distance"]
    step = case["solver"]["rolling_step_fraction"] * derived["contact_size_estimate"]
    return -0.5 * length, 0.5 * length, step


def program(case: dict, derived: dict) -> list[Step]:
    """Every pass: ramp to the load at the track start, roll to its end, lift off."""
    load = case["load"]
    control = "force" if "normal_force" in load else "displacement"
    peak = load["normal_force"] if control == "force" else load["interference"]
    code, n_load = CONTROL_CODES[control], case["solver"]["load_steps"]
    size = derived["contact_size_estimate"]
    guess = size**2 / (2.0 * case["geometry"]["radius"])
    x0, x1, dx = track(case, derived)
    positions = np.append(np.arange(x0 + dx, x1, dx), x1)
    middle = int(np.argmin(np.abs(positions)))
    steps = []
    for cycle in range(1, load["passes"] + 1):
        steps += [Step(code, peak * k / n_load, guess, False, cycle, x0) for k in range(1, n_load + 1)]
        steps += [Step(code, peak, guess, i == middle, cycle, float(x)) for i, x in enumerate(positions)]
        steps.append(Step(CONTROL_CODES["lift_off"], 0.0, 0.0, True, cycle, x1))
    return steps


def mesh_spec(case: dict, derived: dict) -> BodyMeshSpec:
    """The whole block; a fine zone over the track and two contact widths beyond it."""
    geometry, mesh = case["geometry"], case["mesh"]
    x0, x1, _ = track(case, derived)
    margin = 2.0 * derived["contact_size_estimate"]
    return BodyMeshSpec(x_min=-0.5 * geometry["width"], x_max=0.5 * geometry["width"], depth=geometry["depth"],
                        zone=(x0 - margin, x1 + margin), h_contact=mesh["contact_size"],
                        h_far=max(mesh["far_size"], mesh["contact_size"]), zone_depth=mesh["zone_depth"],
                        grading=mesh["grading"], axis=False)


def solve(case: dict, derived: dict, workdir: Path, log: Path) -> dict:
    """Mesh and roll every pass in `workdir`; returns the timing record (s)."""
    workdir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    stats = build_body_mesh(workdir / "mesh.msh", mesh_spec(case, derived), body_profile(case, derived))
    meshing = time.perf_counter() - t0
    steps = program(case, derived)
    write_program(steps, workdir / "program.txt")
    options = solver_options(case, derived, workdir)
    options.update(mirror=0, cfX=steps[0].x, depthX=0.0, shiftGap=int(not is_rough(case)))
    freefem = run_freefem("contact2d.edp", options, log)
    return {"meshing": meshing, "freefem": freefem, "solves": 1, "rolling_steps": len(steps),
            "mesh_triangles": stats.triangles, "mesh_min_quality": stats.min_quality}


def collect(case: dict, derived: dict, run_dir: Path) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """history (one row per step, row 0 the fresh block), profiles of the middle half of the
    track (the fresh surface as pass 0, then per pass loaded with the cylinder nearest the
    middle and after lift-off) and the per-pass metrics: residual depth and profile change
    (rms, both against the fresh surface and the previous pass), Ra of the residual profile,
    plastic strain and its increment."""
    steps = pd.read_csv(run_dir / "steps.tsv", sep="\t")
    history = pd.DataFrame({
        "step": steps["step"], "pass": steps["cycle"], "counterface_x_mm": steps["counterface_x_mm"],
        "normal_force_N_per_mm": steps["force"], "interference_um": 1e3 * steps["delta_mm"],
        "max_pressure_MPa": steps["max_pressure_MPa"], "max_von_mises_MPa": steps["max_von_mises_MPa"],
        "max_equivalent_plastic_strain": steps["max_eq_plastic_strain"], "loaded": steps["control"] != 2,
    })
    first = {column: 0.0 for column in history.columns}
    first.update(step=0, **{"pass": 0, "loaded": False, "counterface_x_mm": float(steps["counterface_x_mm"].iloc[0])})
    history = pd.concat([pd.DataFrame([first]), history], ignore_index=True)
    x0, x1, _ = track(case, derived)
    middle = (x0 + 0.25 * (x1 - x0), x1 - 0.25 * (x1 - x0))
    def middle_profile(step: int) -> tuple[pd.DataFrame, np.ndarray, np.ndarray]:
        surface = read_surface(run_dir / f"surface_{step:04d}.txt")
        inside = surface[(surface["x_mm"] >= middle[0]) & (surface["x_mm"] <= middle[1])]
        return inside, 1e3 * inside["y0_mm"].to_numpy(), 1e3 * (inside["y0_mm"] + inside["uy_mm"]).to_numpy()

    def ra(x: np.ndarray, z: np.ndarray) -> float:
        return Surface(np.interp(np.linspace(x[0], x[-1], 2 * len(x)), x, z)[:, None], 1.0, 1.0).ra("x")

    # The loaded step each pass saved (the cylinder nearest the middle), from the load program.
    loaded_steps = [number for number, step in enumerate(program(case, derived), start=1)
                    if step.save and step.control != CONTROL_CODES["lift_off"]]
    lift_offs = steps[steps["control"] == CONTROL_CODES["lift_off"]]
    fresh = None
    profiles, per_pass = [], []
    for (_, row), loaded in zip(lift_offs.iterrows(), loaded_steps):
        _, _, z_loaded = middle_profile(loaded)
        inside, initial, z = middle_profile(int(row["step"]))
        if fresh is None:  # the undeformed heights of the surface nodes
            x, fresh, previous = inside["x_mm"].to_numpy(), initial, initial
            profiles.append(pd.DataFrame({"step": 0, "pass": 0, "loaded": False, "x_mm": x, "z_um": fresh}))
        for step, heights, state in ((loaded, z_loaded, True), (int(row["step"]), z, False)):
            profiles.append(pd.DataFrame({"step": step, "pass": int(row["cycle"]), "loaded": state, "x_mm": x,
                                          "z_um": heights}))
        per_pass.append({"pass": int(row["cycle"]), "residual_depth_um": float(np.mean(fresh - z)),
                         "max_equivalent_plastic_strain": float(row["max_eq_plastic_strain"]),
                         "profile_change_rms_um": float(np.sqrt(np.mean((z - previous) ** 2))),
                         "profile_change_from_fresh_rms_um": float(np.sqrt(np.mean((z - fresh) ** 2))),
                         "Ra_um": ra(x, z)})
        previous = z
    table = pd.DataFrame(per_pass)
    table["plastic_strain_increment"] = table["max_equivalent_plastic_strain"].diff().fillna(
        table["max_equivalent_plastic_strain"])
    # The residual depth belongs to the lift-off row of each pass (and the fresh block's row).
    lift_off = ~history["loaded"] & (history["step"] > 0)
    history["residual_depth_um"] = np.where(lift_off, history["pass"].map(table.set_index("pass")["residual_depth_um"]),
                                            np.nan)
    history.loc[history["step"] == 0, "residual_depth_um"] = 0.0
    info = read_info(run_dir)
    return history.drop(columns="loaded"), pd.concat(profiles, ignore_index=True), {
        "passes": table.to_dict(orient="records"), "fresh_Ra_um": ra(x, fresh), "dofs": info["ndof"]}
