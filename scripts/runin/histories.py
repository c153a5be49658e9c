"""Histories and surface data from the solver's per-step files (CONTRACT.md columns).

Lengths in the CSVs carry their unit in the column name (mm, um), pressures MPa.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from .solver_io import Control


def force_column(history_or_dimension) -> str:
    """Name of the normal-force column: per unit length (N/mm) in plane strain."""
    if isinstance(history_or_dimension, str):
        line = history_or_dimension == "plane_strain"
    else:
        line = "normal_force_N_per_mm" in history_or_dimension
    return "normal_force_N_per_mm" if line else "normal_force_N"


def tangential_force_column(history_or_dimension) -> str:
    """Name of the tangential-force column of a Coulomb contact: per unit length in plane strain."""
    return force_column(history_or_dimension).replace("normal", "tangential")


def size_column(history_or_dimension) -> str:
    """Name of the contact-size column: half width (plane strain) or radius."""
    return "contact_half_width_mm" if force_column(history_or_dimension).endswith("per_mm") else "contact_radius_mm"


def read_info(run_dir: Path) -> dict:
    """The solver's info.txt (ndof, triangles, vertices, contact_dofs, quadrature_points)."""
    return {key: int(value) for key, value in
            (line.split() for line in (Path(run_dir) / "info.txt").read_text().splitlines())}


def scenario_dofs(folder: Path) -> int | None:
    """DOFs of a scenario's FreeFEM runs (results/<name>/): the static solve, the rolling run,
    or the largest wear-block mesh; None for a model without FreeFEM runs."""
    work = Path(folder) / "work"
    runs = [work / "primary", work / "rolling", *sorted((work / "wear").glob("block_*/fe"))]
    found = [read_info(run)["ndof"] for run in runs if (run / "info.txt").exists()]
    return max(found) if found else None


def read_solver_profile(run_dir: Path) -> dict[str, float]:
    """The solver's solver_profile.txt: its counters (return maps, factorisations, steps cut
    back, ...) and CPU seconds, by name."""
    return {key: float(value) for key, value in
            (line.split() for line in (Path(run_dir) / "solver_profile.txt").read_text().splitlines())}


def read_surfaces(run_dir: Path) -> dict[int, pd.DataFrame]:
    """Every step's surface file of a run, by step number, read once."""
    steps = pd.read_csv(Path(run_dir) / "steps.tsv", sep="\t")["step"]
    return {int(s): read_surface(Path(run_dir) / f"surface_{int(s):04d}.txt") for s in steps}


def read_surface_3d(path: Path) -> pd.DataFrame:
    """Every surface DOF of one step of a 3D run: x_mm, y_mm, z0_mm, ux_mm, uy_mm, uz_mm,
    gap_mm, p_MPa, active."""
    return pd.read_csv(path, sep=r"\s+")


def read_surface(path: Path) -> pd.DataFrame:
    """Surface DOFs of one step along x, sorted by x: x_mm, y0_mm, ux_mm, uy_mm, gap_mm,
    p_MPa, active (y the normal). A 3D surface gives its cut by the symmetry plane y = 0,
    in the same columns.

    The solver leaves the pressure undefined (-1) at a DOF of zero boundary weight, the
    vertex on the axis of an axisymmetric body; there p is extrapolated from the next two
    nodes with p = p0 + c x^2 (a pressure symmetric about the axis).
    """
    return surface_cut(pd.read_csv(path, sep=r"\s+"))


def surface_cut(frame: pd.DataFrame) -> pd.DataFrame:
    """read_surface of a surface table already read (2D, or 3D cut at y = 0)."""
    if "z0_mm" in frame.columns:
        frame = frame[frame["y_mm"].abs() <= 1e-12].drop(columns=["y_mm", "uy_mm"]).rename(
            columns={"z0_mm": "y0_mm", "uz_mm": "uy_mm"})
    frame = frame.sort_values("x_mm", kind="stable").reset_index(drop=True)
    p = frame["p_MPa"].to_numpy(copy=True)
    x = frame["x_mm"].to_numpy()
    for i in np.flatnonzero(p < 0):
        x1, x2, p1, p2 = x[i + 1] ** 2, x[i + 2] ** 2, p[i + 1], p[i + 2]
        p[i] = max((x2 * p1 - x1 * p2) / (x2 - x1), 0.0) if frame["active"].iloc[i] > 0.5 else 0.0
    frame["p_MPa"] = p
    return frame


def contact_edge(x: np.ndarray, p: np.ndarray, active: np.ndarray) -> float:
    """Edge of the contact beyond the outermost active node [mm] (x >= 0 side).

    Near the edge of a smooth contact p^2 falls linearly to zero (square-root edge of the
    Hertz and of most elastic-plastic distributions), so the edge is the root of a
    least-squares line through p^2 at the last three active nodes, kept within one node
    spacing of the last active node.
    """
    idx = np.flatnonzero(active > 0.5)
    if idx.size == 0:
        return 0.0
    last = idx[-1]
    spacing = x[last + 1] - x[last] if last + 1 < x.size else x[last] - x[last - 1]
    if idx.size < 3:
        return float(x[last] + 0.5 * spacing)
    xs, ps = x[idx[-3:]], p[idx[-3:]] ** 2
    slope, intercept = np.polyfit(xs, ps, 1)
    if slope >= 0:
        return float(x[last] + 0.5 * spacing)
    root = -intercept / slope
    return float(min(max(root, x[last]), x[last] + spacing))


def stick_half_width(surface: pd.DataFrame) -> float:
    """Half the width of the sticking nodes of a Coulomb contact's surface table [mm] (column
    stick), out to half the node spacing beyond the outermost ones (the edge lies between them
    and the first slipping node); 0 where fewer than two stick."""
    stick = np.sort(surface.loc[surface["stick"] > 0.5, "x_mm"].to_numpy())
    if stick.size < 2:
        return 0.0
    spacing = float(np.median(np.diff(stick)))
    return 0.5 * (stick[-1] - stick[0] + spacing)


def hertz_fit(surface: pd.DataFrame) -> tuple[float, float]:
    """(p0 [MPa], a [mm]) of the Hertz distribution p = p0 sqrt(1 - r^2/a^2) that fits the
    nodal pressures of a 3D surface best: least squares of p^2 = p0^2 - (p0/a)^2 r^2 over
    the active DOFs, r the distance from the origin (Johnson 1985, eq. 3.39). Nodal values
    of an unstructured surface scatter by a few per cent about the distribution; the fit
    averages the scatter out. (nan, nan) with fewer than three active DOFs."""
    active = surface[surface["active"] > 0.5]
    if len(active) < 3:
        return math.nan, math.nan
    r2 = (active["x_mm"] ** 2 + active["y_mm"] ** 2).to_numpy()
    (c0, c1), *_ = np.linalg.lstsq(np.c_[np.ones_like(r2), r2], active["p_MPa"].to_numpy() ** 2, rcond=None)
    if c0 <= 0 or c1 >= 0:
        return math.nan, math.nan
    return float(np.sqrt(c0)), float(np.sqrt(-c0 / c1))


def stick_radius(surface: pd.DataFrame) -> float:
    """Radius sqrt(2 A / pi) of the sticking nodes of a 3D Coulomb contact's surface table on a
    half block (y >= 0) whose top is a regular grid there [mm]: A the sum of their grid cells
    (h^2, half of it on the plane y = 0), h the grid's spacing along y = 0; 0 where none
    sticks."""
    stick = surface[surface["stick"] > 0.5]
    on_plane = np.sort(stick.loc[stick["y_mm"].abs() < 1e-12, "x_mm"].to_numpy())
    if on_plane.size < 2:
        return 0.0
    h = float(np.median(np.diff(on_plane)))
    cells = len(stick) - 0.5 * on_plane.size
    return math.sqrt(2.0 * h * h * cells / math.pi)


def step_history(run_dir: Path, dimension: str, surfaces: dict[int, pd.DataFrame] | None = None,
                 current: bool = False, friction: bool = False) -> pd.DataFrame:
    """One row per load step (CONTRACT history.csv), the first row the unloaded initial state.

    `surfaces` (from read_surfaces) saves reading the surface files again. `current`
    (finite strain): the contact's size on the current configuration, at x + u_x of the
    surface nodes; else on the undeformed one, as small strain has it. `friction` (Coulomb
    stick and slip): the tangential force (N/mm in plane strain) and the stick half width (3D:
    the stick radius)."""
    steps = pd.read_csv(run_dir / "steps.tsv", sep="\t")
    surfaces = surfaces if surfaces is not None else read_surfaces(run_dir)
    line, solid = dimension == "plane_strain", dimension == "3d"
    force_col = force_column(dimension)
    rows = [{"step": 0, "pass": 1, force_col: 0.0, "interference_um": 0.0, "max_pressure_MPa": 0.0,
             "mean_pressure_MPa": 0.0, "max_von_mises_MPa": 0.0, "max_equivalent_plastic_strain": 0.0,
             "residual_depth_um": 0.0, "loaded": False}]
    for _, s in steps.iterrows():
        surface = surfaces[int(s["step"])]
        x = (surface["x_mm"] + surface["ux_mm"] if current else surface["x_mm"]).to_numpy()
        p, act = surface["p_MPa"].to_numpy(), surface["active"].to_numpy()
        edge = contact_edge(x, p, act)
        lifted = int(s["control"]) == Control.LIFT_OFF
        force = float(s["force"])
        row = {"step": int(s["step"]), "pass": int(s["cycle"]), force_col: force,
               "interference_um": 0.0 if lifted else 1e3 * float(s["delta_mm"]),
               "max_pressure_MPa": float(p.max()),
               "max_von_mises_MPa": float(s["max_von_mises_MPa"]),
               "max_equivalent_plastic_strain": float(s["max_eq_plastic_strain"]),
               "residual_depth_um": -1e3 * float((surface["uy_mm"]).min()) if lifted else math.nan,
               "pile_up_um": 1e3 * float(surface["uy_mm"].max()) if lifted else math.nan,
               "loaded": not lifted,
               "penetration_um": 1e3 * float(s["penetration_mm"]),
               "force_balance_error": abs(float(s["support_force"]) - force) / abs(force) if force else 0.0,
               "newton_iterations": int(s["iterations"])}
        if solid:  # the maximum over the whole surface; the Hertz fit of its nodal pressures
            full = read_surface_3d(run_dir / f"surface_{int(s['step']):04d}.txt")
            row["max_pressure_MPa"] = float(full["p_MPa"].max())
            row["fitted_max_pressure_MPa"], row["fitted_contact_radius_mm"] = hertz_fit(full)
        if friction:
            row[tangential_force_column(dimension)] = float(s["tangential_force"])
            if solid:
                row["stick_radius_mm"] = stick_radius(full)
            else:
                row["stick_half_width_mm"] = stick_half_width(surface)
        if line:
            row["contact_half_width_mm"] = edge
            row["mean_pressure_MPa"] = force / (2.0 * edge) if edge > 0 else 0.0
        else:
            row["contact_radius_mm"] = edge
            row["contact_area_mm2"] = math.pi * edge**2
            row["mean_pressure_MPa"] = force / (math.pi * edge**2) if edge > 0 else 0.0
        rows.append(row)
    return pd.DataFrame(rows)


def surface_tables(surfaces: dict[int, pd.DataFrame], history: pd.DataFrame,
                   x_max: float) -> tuple[pd.DataFrame, pd.DataFrame]:
    """profiles.csv (step, pass, x_mm, z_um: deformed surface height) and pressure.csv
    (step, x_mm, p_MPa) for the surface within x <= x_max, step 0 the undeformed surface."""
    profiles, pressures = [], []
    first = surfaces[1]
    keep = first["x_mm"] <= x_max
    profiles.append(pd.DataFrame({"step": 0, "pass": 1, "x_mm": first["x_mm"][keep],
                                  "z_um": 1e3 * first["y0_mm"][keep]}))
    pressures.append(pd.DataFrame({"step": 0, "x_mm": first["x_mm"][keep], "p_MPa": 0.0}))
    for _, row in history.iloc[1:].iterrows():
        surface = surfaces[int(row["step"])]
        keep = surface["x_mm"] <= x_max
        s = surface[keep]
        profiles.append(pd.DataFrame({"step": int(row["step"]), "pass": int(row["pass"]), "x_mm": s["x_mm"],
                                      "z_um": 1e3 * (s["y0_mm"] + s["uy_mm"])}))
        pressures.append(pd.DataFrame({"step": int(row["step"]), "x_mm": s["x_mm"], "p_MPa": s["p_MPa"]}))
    return pd.concat(profiles, ignore_index=True), pd.concat(pressures, ignore_index=True)


def depth_lines(run_dir: Path, history: pd.DataFrame) -> pd.DataFrame:
    """Von Mises stress and plastic strain vs depth below x = 0 for the saved steps:
    step, pass, loaded, depth_mm, von_mises_MPa, equivalent_plastic_strain."""
    frames = []
    for _, row in history.iloc[1:].iterrows():
        path = run_dir / f"depth_{int(row['step']):04d}.txt"
        if path.exists():
            d = pd.read_csv(path, sep=r"\s+")
            frames.append(pd.DataFrame({"step": int(row["step"]), "pass": int(row["pass"]),
                                        "loaded": bool(row["loaded"]), "depth_mm": d["depth_mm"],
                                        "von_mises_MPa": d["von_mises_MPa"],
                                        "equivalent_plastic_strain": d["eq_plastic_strain"]}))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def peak_rows(history: pd.DataFrame) -> pd.DataFrame:
    """The full-load row of every cycle (the loaded row of largest force)."""
    force_col = force_column(history)
    loaded = history[history["loaded"]]
    return loaded.loc[loaded.groupby("pass")[force_col].idxmax()]


def residual_rows(history: pd.DataFrame) -> pd.DataFrame:
    """The unloaded row at the end of every cycle."""
    return history[(~history["loaded"]) & (history["step"] > 0)]
