"""Boundary-element cross-checks of the wear loops, with Tamaas: rolling-sliding (smooth and
rough ball) and the rough pin.

The same contact and wear law as runin.models.rolling_sliding.loop, solved by someone else's code:
Tamaas (Frerot, Anciaux & Molinari, J. Open Source Softw. 5, 2020; tamaas on PyPI), whose
PolonskyKeerRey solver (Polonsky & Keer, Wear 231, 1999) finds the frictionless contact
pressure of an elastic half-space of modulus E* under a rigid surface on a regular grid,
with the half-space's influence function applied by FFT.

Half-space assumptions, where the FE model differs: the body is infinite in depth and
extent (the FE block is about 30 contact semi-axes wide and deep, clamped at the bottom),
the surface is flat to first order (the gap's slopes, a/R of a few per cent, are ignored,
as in Hertz theory), and the domain is periodic: the grid spans `domain_factor` times the
semi-axis along each direction (measured: 12 semi-axes instead of 8 change p_max by 0.16 %
and the final wear by 0.03 % for Table 5.1, by 0.18 % and 1.1 % for the elongated Table 5.2
contact; 24 points per semi-axis instead of 16 change p_max by 0.002 %).

Wear: each revolution the grid column at lateral position y wears by
k_D slip sum_x p(x, y) dx (thesis eq. 5.3-5.4), the whole column alike (a body of
revolution), with increments of whole revolutions that wear at most `cap` times the
elastic approach plus the wear depth (the FE loop's cap rule) and span at most `longest`
revolutions. Units: mm, N, MPa.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .models.rolling_sliding.loop import block_edges, control_of, motion_of

#: PolonskyKeerRey's relative tolerance (on the complementarity of gap and pressure). 1e-10
#: moves the histories of ch4_rough_pin_real by 2e-6 relative from 1e-12 at a fifth less time
#: (measured, quick profile): far below the percent the FE loops are compared to.
CONTACT_TOLERANCE = 1e-10


def run(force: float, radius_x: float, radius_y: float, E_star: float, semi_axes: tuple[float, float],
        wear_rate: float, slip: float, revolutions: int, approach: float, cap: float,
        points_per_semi_axis: int = 16, domain_factor: float = 8.0, stations: list[int] | None = None,
        longest: int | None = None):
    """The wear loop on Tamaas: returns the history (one row per increment, the fresh body
    first: revolutions, wear_depth_um, max_pressure_MPa, mean_pressure_MPa,
    contact_semi_axis_x_mm, contact_semi_axis_y_mm, contact_area_mm2) and the pressure maps
    (x_mm, y_mm >= 0, p_MPa) at the revolutions of `stations` (each one is hit exactly);
    no increment spans more than `longest` revolutions."""
    import tamaas as tm

    tm.set_log_level(tm.LogLevel.error)
    a_x, a_y = semi_axes
    spacing = min(a_x, a_y) / points_per_semi_axis
    n_x, n_y = (2 * int(math.ceil(domain_factor * a / spacing / 2)) for a in (a_x, a_y))
    size_x, size_y = n_x * spacing, n_y * spacing
    model = tm.ModelFactory.createModel(tm.model_type.basic_2d, [size_x, size_y], [n_x, n_y])
    model.E, model.nu = E_star, 0.0  # E* = E / (1 - nu^2) with nu = 0
    x, y = (np.arange(n_x) - n_x // 2) * spacing, (np.arange(n_y) - n_y // 2) * spacing
    X, Y = np.meshgrid(x, y, indexing="ij")
    paraboloid = X**2 / (2.0 * radius_x) + Y**2 / (2.0 * radius_y)
    wear = np.zeros(n_y)  # per column y
    targets = sorted(set(stations or []) | {revolutions})
    rows, maps, done = [], [], 0
    while True:
        surface = -(paraboloid + wear[None, :])  # Tamaas presses the rigid surface's heights
        solver = tm.PolonskyKeerRey(model, surface, CONTACT_TOLERANCE)
        solver.solve(force / (size_x * size_y))
        p = np.asarray(model.traction).reshape(n_x, n_y)
        in_contact = p > 0.0
        rows.append({"revolutions": done, "wear_depth_um": 1e3 * wear.max(), "max_pressure_MPa": float(p.max()),
                     "mean_pressure_MPa": float(p[in_contact].mean()),
                     "contact_semi_axis_x_mm": _half_length(x, p[:, n_y // 2]),
                     "contact_semi_axis_y_mm": _half_length(y, p[n_x // 2, :]),
                     "contact_area_mm2": float(in_contact.sum() * spacing**2)})
        if done in targets:
            quarter = (X >= 0) & (Y >= 0)
            maps.append(pd.DataFrame({"revolutions": done, "x_mm": X[quarter], "y_mm": Y[quarter], "p_MPa": p[quarter]}))
        if done >= revolutions:
            return pd.DataFrame(rows), pd.concat(maps, ignore_index=True)
        per_rev = wear_rate * slip * p.sum(axis=0) * spacing  # dh/dn of each column [mm]
        dn = max(1, math.floor(min(cap * (approach + wear.max()) / per_rev.max(), longest or math.inf)))
        dn = min(dn, min(t for t in targets if t > done) - done)
        wear += per_rev * dn
        done += dn


def _half_length(coords: np.ndarray, p: np.ndarray) -> float:
    """Half length [mm] of the loaded part of a grid line through the centre: the loaded
    points' extent plus half a spacing each side (the edge lies between two points)."""
    loaded = coords[p > 0.0]
    if loaded.size == 0:
        return 0.0
    return float(0.5 * (loaded.max() - loaded.min()) + 0.5 * (coords[1] - coords[0]))


def rough_model(case: dict, derived: dict, domain_factor: float = 4.0):
    """The rough ball's loop (runin.models.rough_rolling_sliding.loop.Loop) on Tamaas' periodic
    half-space grid of the FE grid's spacing, `domain_factor` Hertz semi-axes either side of
    the centre in whole pitches (the lattice stays periodic across the domain's edges), and
    its contact solver. A periodic half-space has no absolute approach: the solver's is NaN."""
    import tamaas as tm

    from .models.rough_rolling_sliding import loop as rough

    tm.set_log_level(tm.LogLevel.error)
    h, pitch = case["mesh"]["contact_size"], case["roughness"]["pitch"]
    m = int(round(pitch / h))
    n_x, n_y = (2 * m * int(math.ceil(domain_factor * a / pitch))
                for a in (derived["hertz_semi_axis_x"], derived["hertz_semi_axis_y"]))
    model = tm.ModelFactory.createModel(tm.model_type.basic_2d, [n_x * h, n_y * h], [n_x, n_y])
    model.E, model.nu = derived["contact_modulus"], 0.0  # E* = E / (1 - nu^2) with nu = 0
    ix, row = np.meshgrid(np.arange(n_x) - n_x // 2, np.arange(n_y), indexing="ij")
    nodes = rough.Nodes(ix.ravel(), row.ravel(), h * (row.ravel() - n_y // 2).astype(float),
                        np.full(ix.size, h * h), h, mirrored=False)
    load = case["load"]["normal_force"]

    def solve(gap: np.ndarray, active) -> "rough.Phase":
        solver = tm.PolonskyKeerRey(model, -gap.reshape(n_x, n_y), CONTACT_TOLERANCE)
        solver.solve(load / (n_x * n_y * h * h))
        p = np.asarray(model.traction, dtype=float).ravel().copy()
        return rough.Phase(p, p * h * h, p > 0.0, math.nan)

    return rough.loop_of(case, derived, nodes), solve


def rough_run(case: dict, derived: dict):
    """The rough ball's wear loop (runin.models.rough_rolling_sliding.loop) on Tamaas (rough_model): the
    same lattice, phases, wear law and increment bounds as the FE loop, interference_um NaN.
    Returns the history, the asperity rows and the phase-0 pressure maps (x_mm, y_mm >= 0,
    p_MPa) at the block ends."""
    from .models.rough_rolling_sliding import loop as rough

    loop, solve = rough_model(case, derived)
    nodes, upper = loop.nodes, loop.nodes.y >= 0.0
    carried = {"worn": np.zeros((loop.m, loop.n_rows)),
               "state": {"step": 0, "sliding_distance_mm": 0.0, "approach_mm": derived["hertz_approach"]}}

    def block(start: int, end: int):
        state = carried["state"]
        rows, table, carried["worn"], p_start, p_end = rough.run(loop, solve, carried["worn"], start, end, state,
                                                                 control_of(case), motion_of(case, derived).period)
        state.update(step=int(rows["step"].iloc[-1]), sliding_distance_mm=1e3 * float(rows["sliding_distance_m"].iloc[-1]))
        return rows, table, p_start, p_end

    return _by_blocks(block_edges(case), block, lambda n, p: pd.DataFrame(
        {"revolutions": n, "x_mm": nodes.x[upper], "y_mm": nodes.y[upper], "p_MPa": p[upper]}))


def _by_blocks(edges: list, block, pressure_map):
    """A Tamaas wear loop run block by block between consecutive `edges`, as the FE blocks
    are: block(start, end) -> (history rows, asperity rows, pressure at start and end), each
    later block's first rows dropped (they repeat the previous end); pressure_map(edge, p)
    -> the map at the start and every block end. Returns the history, asperity rows, maps."""
    histories, asperities, maps = [], [], []
    for k in range(1, len(edges)):
        rows, table, p_start, p_end = block(edges[k - 1], edges[k])
        first = k == 1
        histories.append(rows if first else rows.iloc[1:])
        asperities.append(table if first else table[table["step"] > table["step"].min()])
        maps += ([pressure_map(edges[0], p_start)] if first else []) + [pressure_map(edges[k], p_end)]
    return (pd.concat(histories, ignore_index=True), pd.concat(asperities, ignore_index=True),
            pd.concat(maps, ignore_index=True))


def rough_pin_model(case: dict, derived: dict, pad: int = 1):
    """The rough pin's loop (runin.models.rough_sliding_wear.loop.Loop) on a grid over the FE grid's
    extent at the full profile's spacing, whatever the profile (caps: pitch / 20 or finer;
    a random tip: its samples, correlation_length / 8), and a contact solver on Tamaas'
    periodic half-space of modulus E* over 2 `pad` times the grid's extent each way (the
    grid in its middle; outside it the gap stays open: the nearest periodic image of the
    pin's load lies two grid widths away). A periodic half-space has no absolute
    approach: the solver's is NaN."""
    import tamaas as tm

    from .models.rough_rolling_sliding.loop import Phase
    from .models.rough_sliding_wear import loop as rough

    tm.set_log_level(tm.LogLevel.error)
    spec, mesh = case["roughness"], case["mesh"]
    if spec["kind"] == "artificial":
        h = spec["pitch"] / max(20, mesh["elements_per_pitch"])
    else:
        h = spec["correlation_length"] / rough.SAMPLES_PER_CORRELATION
    h = min(h, mesh["contact_size"])
    half = int(round(mesh["zone_half_width"] / h))
    size = 2 * half + 1
    grid = rough.Grid(h, half, np.full(size * size, h * h))
    n = 2 * pad * size
    inner = slice(n // 2 - grid.half, n // 2 + grid.half + 1)
    load = case["load"]["normal_force"]

    def solve(gap: np.ndarray, active) -> Phase:
        # a fresh model each solve: started from the last solve's state, PolonskyKeerRey can
        # stall on NaN when new asperities enter (measured on ch4_rough_pin_artificial_r50)
        model = tm.ModelFactory.createModel(tm.model_type.basic_2d, [n * h, n * h], [n, n])
        model.E, model.nu = derived["contact_modulus"], 0.0  # E* = E / (1 - nu^2) with nu = 0
        surface = np.full((n, n), -(gap.max() + 1.0))  # far below the pin: open
        surface[inner, inner] = -gap.reshape(size, size)
        solver = tm.PolonskyKeerRey(model, surface, CONTACT_TOLERANCE)
        solver.solve(load / (n * n * h * h))
        p = np.asarray(model.traction, dtype=float)[inner, inner].ravel().copy()
        return Phase(p, p * h * h, p > 0.0, math.nan)

    return rough.loop_of(case, derived, grid), solve


def rough_pin_run(case: dict, derived: dict):
    """The rough pin's wear loop (runin.models.rough_sliding_wear.loop.run) on Tamaas (rough_pin_model):
    the same tip, wear law, increment bounds and blocks as the FE loop, interference_um NaN.
    Returns the history, the asperity rows and the pressure maps (sliding_distance_m, x_mm,
    y_mm, p_MPa) at the fresh pin and every block end."""
    from .models.rough_sliding_wear import loop as rough
    from .models.sliding_wear.loop import block_edges as distances

    loop, solve = rough_pin_model(case, derived)
    carried = {"worn": np.zeros(loop.grid.size ** 2), "state": rough.initial_state(derived)}

    def block(start: float, end: float):
        rows, table, carried["worn"], p_start, p_end = rough.run(loop, solve, carried["worn"], start, end,
                                                                 carried["state"], rough.control_of(case))
        carried["state"]["step"] = int(rows["step"].iloc[-1])
        return rows, table, p_start, p_end

    return _by_blocks(distances(case), block, lambda s, p: pd.DataFrame(
        {"sliding_distance_m": s / 1e3, "x_mm": loop.grid.x, "y_mm": loop.grid.y, "p_MPa": p}))
