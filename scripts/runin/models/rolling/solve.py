"""Rolling contact: a rigid cylinder rolls, frictionless or with Coulomb friction at a held
tangential force (tractive rolling), over an elastic-plastic block in plane strain, pass
after pass (thesis section 3.3), smooth or rough (section 3.4: a roughness block of the
scenario makes the block's top profile, summits at y = 0).

One FreeFEM run (contact2d.edp) takes the whole load program: per pass, a ramp to the
normal force (or interference) at the start of the track, then increments of the
counterface position along it at that load, then a lift-off that leaves the residual
state; the plastic state carries over from step to step and from pass to pass. The body is
the whole block (no symmetry), its fine zone covers the track. Each pass saves the fields
(stress, plastic strain) at full load with the cylinder nearest the track middle and after
lift-off. Units: mm, N/mm, MPa.

In 3D (section 3.5) a rigid ball rolls along x over a whole block (contact3d.edp, the same
include files), smooth or with a rough strip along the track: a Gaussian height map in the
gap of the flat block, to first order in the asperity slopes (surfaces.idp, body kind 4).
Units: mm, N, MPa.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd

from ...freefem import run as run_freefem
from ...histories import force_column, read_info, read_surface, read_surface_3d
from ...meshing import build_block_mesh, build_body_mesh
from ...roughness import Surface, strip_heights, summit_labels
from ...scenario import is_rough
from ...solver_io import Body, Control, Mirror, Step, write_height_map, write_program
from ..static_contact.mesh import coulomb_friction
from ..static_contact.solve import body_profile, solver_options
from .mesh import block_spec, is_3d, mesh_spec, rolled_from, track
from .plastic_depth import plastic_depths


def strip_map(case: dict, derived: dict) -> tuple[np.ndarray, float, float, float]:
    """The rough strip of a 3D rolling block over its fine zone, |x| <= zone_length,
    |y| <= zone_half_width (runin.roughness.strip_heights)."""
    return strip_heights(case["roughness"], derived["zone_length"], case["mesh"]["zone_half_width"])


def depth_line_x(case: dict, derived: dict, strip: tuple | None) -> float:
    """x of the stress-depth line: over a rough strip (strip_map's result), the highest point
    of the rolling path (y = 0) in the middle half of the track, an asperity's summit; else
    the middle."""
    if strip is None:
        return 0.0
    z, x0, y0, s = strip
    x = x0 + s * np.arange(z.shape[0])
    x_lo, x_hi, _ = track(case, derived)
    inside = np.abs(x) <= 0.25 * (x_hi - x_lo)
    row = z[:, int(round(-y0 / s))]
    return float(x[inside][np.argmax(row[inside])])


def is_worn(case: dict) -> bool:
    """A ball rolling with slip over a worn flat (model rolling_sliding_wear)."""
    return case["model"] == "rolling_sliding_wear"


def shown_passes(passes: int) -> list[int]:
    """The passes whose fields are saved and plotted: all of up to five, else the first,
    every tenth and the last."""
    if passes <= 5:
        return list(range(1, passes + 1))
    return sorted({1, passes, *range(10, passes + 1, 10)})


#: Tractive rolling: the tangential force is applied at the start of each pass in steps of at
#: most this share of friction x normal force (a larger one leaves the stick-slip Newton
#: cycling), the cylinder turning in place.
TRACTION_RAMP = 0.1


def traction_ramp_steps(share: float) -> int:
    """The steps that ramp a tangential force of `share` x friction x the normal force in
    steps of at most TRACTION_RAMP of it (at least one)."""
    return max(1, math.ceil(share / TRACTION_RAMP - 1e-9))


def traction_steps(case: dict, derived: dict) -> int:
    """The steps of the tangential force's ramp at the start of each pass (0 frictionless or at
    a prescribed creep ratio): traction_ramp_steps of friction x the normal force, or under
    interference control x the force of its estimated half width b, pi E* b^2 / (4 R) (Hertz,
    Johnson 1985 eq. 4.43)."""
    if not coulomb_friction(case) or "creep_ratio" in case["motion"]:
        return 0
    b, R = derived["contact_size_estimate"], case["geometry"]["radius"]
    normal = case["load"].get("normal_force", math.pi * derived["contact_modulus"] * b**2 / (4.0 * R))
    return traction_ramp_steps(derived["tangential_force"] / (case["friction"] * normal))


def program(case: dict, derived: dict) -> list[Step]:
    """Every pass: ramp to the load at the lead-in's start (the track's, without one), roll to
    the track's end, lift off; the fields are saved with the counterface nearest the track
    middle and after lift-off (shown passes). With friction the tangential force follows the
    normal ramp in traction_steps at the start, the cylinder turning in place, and every
    rolling step holds it (controls 4 and 5 of freefem/include/newton.idp: the approach or the
    normal force held, the cylinder's turn the unknown); at a prescribed creep ratio xi every
    rolling step of dx turns the cylinder by -(1 - xi) dx at the load."""
    load = case["load"]
    control = "force" if "normal_force" in load else "displacement"
    peak = load["normal_force"] if control == "force" else load["interference"]
    code, n_load = Control[control.upper()], case["solver"]["load_steps"]
    size = derived["contact_size_estimate"]
    guess = size**2 / (2.0 * case["geometry"]["radius"])
    x0, x1 = rolled_from(case, derived), track(case, derived)[1]
    positions, middle = rolled_positions(case, derived)
    steps, shown, ramp = [], shown_passes(load["passes"]), traction_steps(case, derived)
    rolling, target = code, peak
    if ramp:
        rolling = Control.TANGENTIAL_FORCE_ROLLING_AT_FORCE if control == "force" else Control.TANGENTIAL_FORCE_ROLLING
        target = derived["tangential_force"]
    turns = -(1.0 - case["motion"].get("creep_ratio", 1.0)) * np.diff(positions, prepend=x0)  # the same every pass
    for cycle in range(1, load["passes"] + 1):
        save = cycle in shown
        steps += [Step(code, peak * k / n_load, guess, False, cycle, x0) for k in range(1, n_load + 1)]
        steps += [Step(rolling, target * k / ramp, guess, False, cycle, x0) for k in range(1, ramp + 1)]
        steps += [Step(rolling, target, guess, save and i == middle, cycle, float(x), float(turn))
                  for i, (x, turn) in enumerate(zip(positions, turns))]
        steps.append(Step(Control.LIFT_OFF, 0.0, 0.0, save, cycle, x1))
    return steps


def rolled_positions(case: dict, derived: dict) -> tuple[np.ndarray, int]:
    """The counterface positions of a pass's rolling steps over the lead-in and the track
    [mm], and the index of the one nearest the track middle."""
    _, x1, dx = track(case, derived)
    x0 = rolled_from(case, derived)
    positions = np.append(np.arange(x0 + dx, x1, dx), x1)
    return positions, int(np.argmin(np.abs(positions)))


def middle_steps(case: dict, derived: dict) -> list[int]:
    """Per pass, the number of its loaded step with the counterface nearest the track middle
    (a pass: load_steps of ramp, the rolling steps, the lift-off)."""
    positions, middle = rolled_positions(case, derived)
    ramp = case["solver"]["load_steps"] + traction_steps(case, derived)
    per_pass = ramp + len(positions) + 1
    return [cycle * per_pass + ramp + middle + 1 for cycle in range(case["load"]["passes"])]


def solve(case: dict, derived: dict, workdir: Path, log: Path) -> dict:
    """Mesh and roll every pass in `workdir`; returns the timing record (s)."""
    workdir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    if is_3d(case):
        stats = build_block_mesh(workdir / "mesh.msh", block_spec(case, derived))
    else:
        stats = build_body_mesh(workdir / "mesh.msh", mesh_spec(case, derived), body_profile(case, derived))
    meshing = time.perf_counter() - t0
    steps = program(case, derived)
    write_program(steps, workdir / "program.txt")
    strip = strip_map(case, derived) if is_3d(case) and is_rough(case) else None
    options = replace(solver_options(case, derived, workdir), mirror=Mirror.NONE, cfX=steps[0].x,
                      depthX=depth_line_x(case, derived, strip), shiftGap=not is_rough(case))
    if strip is not None:
        write_height_map(*strip, workdir / "body.txt")
        options = replace(options, body=Body.HEIGHT_MAP, bodyProfile=workdir / "body.txt")
    if is_worn(case):  # Archard wear over each rolling step's sliding distance slip dx
        options = replace(options, wearRate=case["wear"]["specific_wear_rate"] * derived["slip"])
    freefem = run_freefem("contact3d.edp" if is_3d(case) else "contact2d.edp", options, log)
    return {"meshing": meshing, "freefem": freefem, "solves": 1, "rolling_steps": len(steps),
            "mesh_triangles": stats.triangles, "mesh_min_quality": stats.min_quality}


def track_surface(case: dict, derived: dict, path: Path) -> pd.DataFrame:
    """Surface nodes of one step over the middle half of the track: x_mm (3D also y_mm, over
    the fine zone's strip), the fresh height z0_um, the depth worn off wear_um and the
    current height z_um (fresh, less the wear, plus the normal displacement)."""
    x0, x1, _ = track(case, derived)
    if is_3d(case):
        nodes = read_surface_3d(path)
        nodes = nodes[nodes["y_mm"].abs() <= case["mesh"]["zone_half_width"] * (1 + 1e-9)]
        frame = pd.DataFrame({"x_mm": nodes["x_mm"].round(12), "y_mm": nodes["y_mm"].round(12),  # mesh round-off
                              "z0_um": 1e3 * nodes["z0_mm"], "wear_um": 1e3 * nodes["wear_mm"],
                              "z_um": 1e3 * (nodes["z0_mm"] - nodes["wear_mm"] + nodes["uz_mm"])}).sort_values(
            ["y_mm", "x_mm"])
    else:
        nodes = read_surface(path)
        frame = pd.DataFrame({"x_mm": nodes["x_mm"], "z0_um": 1e3 * nodes["y0_mm"], "wear_um": 1e3 * nodes["wear_mm"],
                              "z_um": 1e3 * (nodes["y0_mm"] - nodes["wear_mm"] + nodes["uy_mm"])})
    inside = (frame["x_mm"] >= x0 + 0.25 * (x1 - x0)) & (frame["x_mm"] <= x1 - 0.25 * (x1 - x0))
    return frame[inside].reset_index(drop=True)


def highest_summits(nodes: pd.DataFrame, h: float, count: int = 5) -> np.ndarray:
    """Indices (rows of `nodes`, a 3D strip on its grid of spacing h [mm]) of the `count`
    highest fresh summits off the strip's edge: the nodes a discrete ascent ends on
    (roughness.summit_labels)."""
    x, y = nodes["x_mm"].to_numpy(), nodes["y_mm"].to_numpy()
    i, j = np.rint((x - x.min()) / h).astype(int), np.rint((y - y.min()) / h).astype(int)
    grid = np.full((i.max() + 1, j.max() + 1), -np.inf)
    grid[i, j] = nodes["z0_um"].to_numpy()
    flat = i * grid.shape[1] + j
    interior = (i > 0) & (i < i.max()) & (j > 0) & (j < j.max())
    summits = np.flatnonzero((summit_labels(grid, None)[flat] == flat) & interior)
    return summits[np.argsort(-nodes["z0_um"].to_numpy()[summits])][:count]


def collect(case: dict, derived: dict, run_dir: Path) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """history (one row per step, row 0 the fresh block), profiles of the middle half of the
    track (the fresh surface as pass 0, then per pass loaded with the cylinder nearest the
    middle and after lift-off; 3D: the strip, with y_mm) and the per-pass metrics: residual
    depth and profile change (rms, both against the fresh surface and the previous pass; 3D:
    over the rolled band |y| <= a), the residual depth of the middle half's first and last
    quarters (how steadily its middle rolled), in plane strain the same three of the plastic
    depth (plastic_record), Ra of the residual profile (3D: along the path y = 0), plastic
    strain and its increment; over a rough strip also the lowering of
    its five highest summits in the band beyond the band's mean sinking; with wear (rolling with
    slip) the deepest wear and the band's mean wear, and in the history the revolutions (passes),
    the slid distance slip x rolled, the time rolled / V1 and the deepest wear; and the rolling
    step [mm]."""
    steps = pd.read_csv(run_dir / "steps.tsv", sep="\t")
    history = step_history(case, derived, steps)
    lift_offs = steps[steps["control"] == Control.LIFT_OFF]
    fresh = None
    profiles, per_pass = [], []
    for (_, row), loaded in zip(lift_offs.iterrows(), middle_steps(case, derived)):
        nodes = track_surface(case, derived, run_dir / f"surface_{int(row['step']):04d}.txt")
        if fresh is None:  # the undeformed surface, from the first lift-off's nodes
            fresh = fresh_track(case, derived, nodes)
            previous = fresh.heights
            profiles.append(profile_rows(nodes, 0, 0, False, fresh.heights))
        z = nodes["z_um"].to_numpy()
        z_loaded = track_surface(case, derived, run_dir / f"surface_{loaded:04d}.txt")["z_um"].to_numpy()
        for step, heights, state in ((loaded, z_loaded, True), (int(row["step"]), z, False)):
            profiles.append(profile_rows(nodes, step, int(row["cycle"]), state, heights))
        per_pass.append(pass_record(case, row, nodes, z, previous, fresh))
        per_pass[-1].update(plastic_record(case, derived, run_dir / f"field_{int(row['step']):04d}.vtu"))
        previous = z
    table = pd.DataFrame(per_pass)
    table["plastic_strain_increment"] = table["max_equivalent_plastic_strain"].diff().fillna(
        table["max_equivalent_plastic_strain"])
    add_residual_depth(history, table)
    info = read_info(run_dir)
    extra = {} if fresh.summits is None else {"summits": summit_positions(nodes, fresh)}
    if coulomb_friction(case):
        extra.update(tractive_metrics(case, derived, history))
    columns = ["step", "pass", "loaded", "x_mm"] + (["y_mm"] if is_3d(case) else []) + ["z_um"]
    _, _, dx = track(case, derived)
    return history.drop(columns="loaded"), pd.concat(profiles, ignore_index=True)[columns], {
        "passes": table.to_dict(orient="records"), "fresh_Ra_um": fresh.ra(fresh.heights),
        "dofs": info["ndof"], "rolling_step_mm": dx, **extra}


def tractive_columns(steps: pd.DataFrame) -> pd.DataFrame:
    """Tractive rolling's per-step columns (steps.tsv): the tangential force on the body
    [N/mm], the sticking contact DOFs, the largest violation of |q| <= mu p at a sticking node
    (relative to mu p_max), and the creep ratio 1 + turn / dx of each rolling step (dx its
    move, turn the cylinder's; NaN where the cylinder does not move)."""
    move = steps["counterface_x_mm"].diff()
    rolling = (steps["cycle"].diff() == 0) & (move.abs() > 0.0)
    creep = 1.0 + steps["turn_mm"] / move.where(rolling, 1.0)
    return pd.DataFrame({"tangential_force_N_per_mm": steps["tangential_force"], "stick_dofs": steps["stick_dofs"],
                         "friction_violation": steps["friction_violation"], "creep_ratio": creep.where(rolling)})


def tractive_metrics(case: dict, derived: dict, history: pd.DataFrame) -> dict:
    """The tangential force [N/mm] and the creep ratio of the last pass, the means over its
    steps in the middle half of the track (Carter's steady state, where the track is long):
    one is held, the other follows."""
    x0, x1, _ = track(case, derived)
    last = history[(history["pass"] == history["pass"].max()) & history["creep_ratio"].notna()]
    middle = last[(last["counterface_x_mm"] - 0.5 * (x0 + x1)).abs() <= 0.25 * (x1 - x0)]
    return {key: float(middle[key].mean()) for key in ("tangential_force_N_per_mm", "creep_ratio")}


def step_history(case: dict, derived: dict, steps: pd.DataFrame) -> pd.DataFrame:
    """The history of the solver's steps (steps.tsv), one row per step, with row 0 the fresh
    block: pass, counterface position [mm], force, interference [um], maximum pressure and
    von Mises stress [MPa], plastic strain, whether loaded; with friction the tangential
    force, sticking DOFs and creep ratio (tractive_columns); with wear (rolling with slip)
    also the revolutions (passes), the slid distance slip x rolled [m], the time rolled / V1
    [s] and the deepest wear [um]."""
    history = pd.DataFrame({
        "step": steps["step"], "pass": steps["cycle"], "counterface_x_mm": steps["counterface_x_mm"],
        force_column(case["dimension"]): steps["force"], "interference_um": 1e3 * steps["delta_mm"],
        "max_pressure_MPa": steps["max_pressure_MPa"], "max_von_mises_MPa": steps["max_von_mises_MPa"],
        "max_equivalent_plastic_strain": steps["max_eq_plastic_strain"],
        "loaded": steps["control"] != Control.LIFT_OFF,
    })
    first = {column: 0.0 for column in history.columns}
    first.update(step=0, **{"pass": 0, "loaded": False, "counterface_x_mm": float(steps["counterface_x_mm"].iloc[0])})
    if coulomb_friction(case):  # tractive rolling
        history = history.join(tractive_columns(steps))
        first.update(tangential_force_N_per_mm=0.0, stick_dofs=0, friction_violation=0.0, creep_ratio=math.nan)
    history = pd.concat([pd.DataFrame([first]), history], ignore_index=True)
    if is_worn(case):  # rolling with slip: the rolled and slid distances, the time, the wear
        distance = np.cumsum(np.abs(np.diff(steps["counterface_x_mm"], prepend=steps["counterface_x_mm"].iloc[0]))
                             * (np.diff(steps["cycle"], prepend=steps["cycle"].iloc[0]) == 0))
        distance = np.concatenate([[0.0], distance])  # rolled [mm]
        history["revolutions"] = history["pass"]
        history["sliding_distance_m"] = 1e-3 * derived["slip"] * distance
        history["time_s"] = distance / case["motion"]["velocity_1"]
        history["wear_depth_um"] = np.concatenate([[0.0], 1e3 * steps["max_wear_mm"]])
    return history


@dataclass(frozen=True)
class FreshTrack:
    """The middle half of the track before the first pass, and the nodes the per-pass metrics
    cover: the fresh heights [um] of the surface nodes; the rolled band (3D: |y| <= band, the
    Hertz radius [mm]; 2D: every node); of the band, the nodes of the middle half's first and
    last quarters and (3D rough) its highest summits (highest_summits; None if the band is too
    narrow for one); the nodes on the path y = 0 the ball rolls along."""

    heights: np.ndarray
    rolled: np.ndarray
    band: float | None
    first_quarter: np.ndarray
    last_quarter: np.ndarray
    summits: np.ndarray | None
    path: pd.DataFrame

    def ra(self, z: np.ndarray) -> float:
        """Ra [um] of the heights z [um] of the surface nodes along the path."""
        x = self.path["x_mm"].to_numpy()
        z = z[self.path.index]
        return Surface(np.interp(np.linspace(x[0], x[-1], 2 * len(x)), x, z)[:, None], 1.0, 1.0).ra("x")


def fresh_track(case: dict, derived: dict, nodes: pd.DataFrame) -> FreshTrack:
    """The FreshTrack of a run's surface nodes (track_surface)."""
    # 3D: the metrics cover the rolled band |y| <= a (the Hertz radius) of the strip.
    band = min(derived["contact_size_estimate"], case["mesh"]["zone_half_width"]) if is_3d(case) else None
    x0, x1, _ = track(case, derived)
    eighth = 0.125 * (x1 - x0)  # how steadily the track's middle rolled
    fresh = nodes["z0_um"].to_numpy()
    rolled = (nodes["y_mm"].abs() <= band * (1 + 1e-9)).to_numpy() if is_3d(case) else np.ones(len(fresh), bool)
    along = nodes["x_mm"].to_numpy()[rolled]  # the middle half's first and last quarters
    summits = highest_summits(nodes[rolled], case["mesh"]["contact_size"]) if is_3d(case) and is_rough(case) else []
    return FreshTrack(fresh, rolled, band, along <= x0 + 3.0 * eighth, along >= x1 - 3.0 * eighth,
                      summits if len(summits) else None,  # none in a band too narrow for a grid summit
                      nodes[nodes["y_mm"] == 0.0] if is_3d(case) else nodes)


def profile_rows(nodes: pd.DataFrame, step: int, cycle: int, loaded: bool, heights: np.ndarray) -> pd.DataFrame:
    """The profile of one step: the surface nodes' positions [mm] with the heights z_um [um]."""
    return nodes.drop(columns=["z0_um", "z_um", "wear_um"]).assign(step=step, **{"pass": cycle}, loaded=loaded,
                                                                   z_um=heights)


def pass_record(case: dict, row: pd.Series, nodes: pd.DataFrame, z: np.ndarray, previous: np.ndarray,
                fresh: FreshTrack) -> dict:
    """The metrics of one pass from its lift-off (`row` of steps.tsv, `nodes`, heights z [um])
    over the rolled band: the residual depth [um] (also of the middle half's first and last
    quarters), the plastic strain, the rms profile change [um] against the previous pass and
    the fresh surface, Ra [um] along the path; over a rough strip the lowering of its highest
    summits [um] beyond the band's mean sinking; with wear the deepest wear and the band's
    mean wear [um]."""
    rolled = fresh.rolled
    sinking = fresh.heights[rolled] - z[rolled]
    record = {"pass": int(row["cycle"]), "residual_depth_um": float(np.mean(sinking)),
              "residual_depth_first_quarter_um": float(np.mean(sinking[fresh.first_quarter])),
              "residual_depth_last_quarter_um": float(np.mean(sinking[fresh.last_quarter])),
              "max_equivalent_plastic_strain": float(row["max_eq_plastic_strain"]),
              "profile_change_rms_um": float(np.sqrt(np.mean((z - previous)[rolled] ** 2))),
              "profile_change_from_fresh_rms_um": float(np.sqrt(np.mean((z - fresh.heights)[rolled] ** 2))),
              "Ra_um": fresh.ra(z)}
    if fresh.summits is not None:  # the highest summits lowered beyond the track's mean sinking
        record["summit_lowering_um"] = float(np.mean(sinking[fresh.summits]) - np.mean(sinking))
    if is_worn(case):  # the deepest wear, and the mean of the rolled band
        record.update(wear_depth_um=1e3 * float(row["max_wear_mm"]),
                      mean_wear_depth_um=float(np.mean(nodes["wear_um"].to_numpy()[rolled])))
    return record


def plastic_record(case: dict, derived: dict, vtu: Path) -> dict:
    """In plane strain, the plastic depth [um] (runin.models.rolling.plastic_depth) of the
    track's middle half and of its first and last quarters, from a pass's lift-off field
    (none where the pass saved no field, or in 3D)."""
    if is_3d(case) or not vtu.exists():
        return {}
    x0, x1, _ = track(case, derived)
    eighth = 0.125 * (x1 - x0)
    windows = {"plastic_depth_um": (x0 + 2 * eighth, x1 - 2 * eighth),
               "plastic_depth_first_quarter_um": (x0 + 2 * eighth, x0 + 3 * eighth),
               "plastic_depth_last_quarter_um": (x1 - 3 * eighth, x1 - 2 * eighth)}
    return plastic_depths(vtu, case["material"]["nu"], windows)


def summit_positions(nodes: pd.DataFrame, fresh: FreshTrack) -> dict:
    """The highest summits of a rough strip (FreshTrack.summits): their positions [mm] among
    the surface nodes `nodes`, their fresh heights [um], and the band's half width [mm]."""
    rolled, summits = nodes[fresh.rolled], fresh.summits
    return {"x_mm": rolled["x_mm"].to_numpy()[summits].tolist(), "y_mm": rolled["y_mm"].to_numpy()[summits].tolist(),
            "fresh_height_um": fresh.heights[fresh.rolled][summits].tolist(), "band_half_width_mm": fresh.band}


def add_residual_depth(history: pd.DataFrame, table: pd.DataFrame) -> None:
    """Adds to the history the residual depth [um] of each pass (`table`, the per-pass
    metrics) on its lift-off row, 0 on the fresh block's row, NaN elsewhere."""
    lift_off = ~history["loaded"] & (history["step"] > 0)
    history["residual_depth_um"] = np.where(lift_off, history["pass"].map(table.set_index("pass")["residual_depth_um"]),
                                            np.nan)
    history.loc[history["step"] == 0, "residual_depth_um"] = 0.0
