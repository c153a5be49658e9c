"""Sliding wear scenarios: the blocks of the wear loop and their files.

Block k (1..n) covers the sliding distance s_(k-1)..s_k, with s_k = S 2^(k-n) (s_0 = 0): the
wear rate is highest at the start, when the pin is Hertzian, and the contact grows as
s^(1/4) later, so each block grows the contact by a bounded factor and keeps it inside the
compliance zone of its mesh. Its files (work/wear/block_KK/): worn.csv (the worn depth at
the end, r_mm and w_mm), rows.csv (history rows), pressure_start.csv and pressure_end.csv,
state.json (distance, last step, contact radius), timing.json (written by the job), and
FreeFEM's fields of the block start under fe/. Block k reads only block k-1's worn.csv and state.json.
Units: mm, N, MPa.
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ...freefem import run as run_freefem
from ...meshing import build_body_mesh, top_points
from ...solver_io import Body, ComplianceOptions, write_table
from ...wear import Compliance, WearControl, chained_rows, run_block
from ..static_contact.solve import solver_options
from .mesh import block_mesh_spec


def block_edges(case: dict) -> list[float]:
    """Sliding distances [mm] of the block ends, s_0 = 0 first."""
    total, n = case["motion"]["sliding_distance"], case["solver"]["wear_blocks"]
    return [0.0] + [total * 2.0 ** (k - n) for k in range(1, n + 1)]


def initial_state(derived: dict) -> dict:
    return {"sliding_distance_mm": 0.0, "step": 0, "contact_radius_mm": derived["hertz_radius"]}


def worn_profile(case: dict, worn: pd.DataFrame):
    """Top surface y(r) [mm] of the worn pin: the sphere lowered by the worn depth."""
    R = case["geometry"]["radius"]
    r, w = worn["r_mm"].to_numpy(), worn["w_mm"].to_numpy()
    return lambda x: -(R - np.sqrt(np.maximum(R**2 - np.asarray(x) ** 2, 0.0))) - np.interp(x, r, w, right=0.0)


def solve_block(case: dict, derived: dict, k: int, previous: Path | None, out: Path, log: Path) -> dict:
    """Run block k of the wear loop from the block directory `previous` (None: the fresh pin)
    into `out`; returns the times [s] of meshing, FreeFEM and the wear update."""
    t_job = time.perf_counter()
    edges = block_edges(case)
    if previous is None:
        state = initial_state(derived)
        worn = pd.DataFrame({"r_mm": [0.0, case["geometry"]["width"]], "w_mm": [0.0, 0.0]})
    else:
        state = json.loads((previous / "state.json").read_text())
        worn = pd.read_csv(previous / "worn.csv")
    fe = out / "fe"
    fe.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    spec, zone = block_mesh_spec(case, state["contact_radius_mm"])
    profile = worn_profile(case, worn)
    stats = build_body_mesh(fe / "mesh.msh", spec, profile)
    # The gap table holds the worn profile at every surface DOF of this mesh (vertices and
    # mid-edge nodes) and of the previous one, so that the gap is the worn profile itself at
    # each DOF, whichever block meshed it (a chord in place of the sphere between two
    # vertices would add h^2/(8 R) to the gap at a mid-edge DOF, and a pressure of about
    # E* h/(8 R) that alternates from node to node).
    vertices = top_points(spec, profile)
    stations = np.union1d(np.union1d(vertices, 0.5 * (vertices[1:] + vertices[:-1])), worn["r_mm"].to_numpy())
    write_table(stations, profile(stations), fe / "body.txt")
    meshing = time.perf_counter() - t0
    load = case["load"]["normal_force"]
    R = case["geometry"]["radius"]
    # UMFPACK: a compliance that repeats to the last bit (freefem/include/compliance.idp).
    options = ComplianceOptions.of(solver_options(case, derived, fe), force=load,
                                   guess=state["contact_radius_mm"] ** 2 / (2.0 * R), zone=zone, body=Body.TABLE,
                                   bodyProfile=fe / "body.txt", directSolver="umfpack")
    freefem = run_freefem("compliance2d.edp", options, log)
    comp = Compliance.read(fe / "compliance.txt")
    solver = case["solver"]
    rows, worn_end, p_start, p_end = run_block(
        comp, np.interp(comp.x, worn["r_mm"], worn["w_mm"], right=0.0), load, case["wear"]["specific_wear_rate"],
        state["sliding_distance_mm"], edges[k], derived["hertz_approach"],
        WearControl(solver["stability_factor"], solver["wear_step_fraction"]), state["step"])
    rows.insert(1, "block", k)
    rows["normal_force_N"] = load
    rows["mesh_min_quality"] = stats.min_quality
    rows["mesh_triangles"] = stats.triangles
    rows.to_csv(out / "rows.csv", index=False)
    pd.DataFrame({"r_mm": comp.x, "w_mm": worn_end}).to_csv(out / "worn.csv", index=False)
    for name, p in (("pressure_start", p_start), ("pressure_end", p_end)):
        pd.DataFrame({"x_mm": comp.x, "p_MPa": p}).to_csv(out / f"{name}.csv", index=False)
    last = rows.iloc[-1]
    fe_steps = pd.read_csv(fe / "steps.tsv", sep="\t")
    (out / "state.json").write_text(json.dumps({
        "sliding_distance_mm": edges[k], "step": int(last["step"]), "contact_radius_mm": float(last["contact_radius_mm"]),
        "fe_max_pressure_MPa": float(fe_steps["max_pressure_MPa"].iloc[0]),
        "fe_max_von_mises_MPa": float(fe_steps["max_von_mises_MPa"].iloc[0]),
        "compliance_max_pressure_MPa": float(rows["max_pressure_MPa"].iloc[0]),
        "compliance_dofs": int(comp.x.size), "increments": int(len(rows) - 1)}, indent=1))
    return {"freefem": freefem, "meshing": meshing, "wear_update": time.perf_counter() - t_job - meshing - freefem,
            "solves": 1}


def collect(case: dict, derived: dict, blocks: list[Path]) -> dict:
    """history (one row per increment, the fresh pin first, with the GIWM and the worn-pin
    asymptote beside it), pressure (fresh pin and every block end), profiles (the same
    states) and remesh (pressure change at each block start against the previous block end)."""
    from ..giwm import model as giwm

    R, F, k_D = case["geometry"]["radius"], case["load"]["normal_force"], case["wear"]["specific_wear_rate"]
    histories, remesh = chained_rows(blocks, "sliding_distance_m", "contact_radius_mm")
    start = pd.read_csv(blocks[0] / "pressure_start.csv")
    pressures = [start.assign(step=0)]
    profiles = [_profile_rows(R, start["x_mm"].to_numpy(), 0.0 * start["x_mm"].to_numpy(), 0, 0)]
    for k, (block, rows) in enumerate(zip(blocks, histories), start=1):
        step = int(rows.iloc[-1]["step"])
        pressures.append(pd.read_csv(block / "pressure_end.csv").assign(step=step))
        worn = pd.read_csv(block / "worn.csv")
        profiles.append(_profile_rows(R, worn["r_mm"].to_numpy(), worn["w_mm"].to_numpy(), step, k))
    history = pd.concat(histories, ignore_index=True)
    s_mm = 1e3 * history["sliding_distance_m"].to_numpy()
    g = giwm.giwm_sliding(F, R, derived["contact_modulus"], k_D, s_mm[-1], case["solver"]["wear_step_fraction"])
    history["giwm_wear_depth_um"] = 1e3 * np.interp(s_mm, g["sliding_distance_mm"], g["wear_depth_mm"])
    history["giwm_mean_pressure_MPa"] = np.interp(s_mm, g["sliding_distance_mm"], g["mean_pressure_MPa"])
    history["asymptote_wear_depth_um"] = 1e3 * giwm.worn_pin_depth(F, R, k_D, s_mm)
    pressure = pd.concat(pressures, ignore_index=True)[["step", "x_mm", "p_MPa"]]
    return {"history": history, "pressure": pressure, "profiles": pd.concat(profiles, ignore_index=True),
            "remesh": remesh}


def _profile_rows(R: float, r: np.ndarray, w: np.ndarray, step: int, block: int) -> pd.DataFrame:
    """Pin surface z(r) [um] below its original apex (sphere minus wear), and the wear itself."""
    sphere = -(R - np.sqrt(np.maximum(R**2 - r**2, 0.0)))
    return pd.DataFrame({"step": step, "pass": block, "x_mm": r, "z_um": 1e3 * (sphere - w), "wear_um": 1e3 * w})
