"""Rigid-sphere indentation of a rough elastic-plastic half-space on Tamaas' volume solver:
the peer cross-check of the FE rough indentation (Appendix B, appB_rough_indentation).

Tamaas couples a boundary contact solver with a plastic-strain solver by a fixed point
(EPIC), its Boussinesq and Mindlin operators applied by FFT on a periodic cell: L. Frerot,
M. Bonnet, J.-F. Molinari, G. Anciaux, A Fourier-accelerated volume integral method for
elastoplastic contact, Comput. Methods Appl. Mech. Eng. 351 (2019) 951-976; L. Frerot et
al., Tamaas: a library for elastic-plastic contact of periodic rough surfaces, J. Open
Source Softw. 5 (2020) 2121. Calls (Tamaas 2.9): a `volume_2d` model of [depth, L, L] with
[layers, n, n] points (z into the body; plastic strains only within the layer), J2 with
linear isotropic hardening (`materials.IsotropicHardening`, plastic modulus), the DFSANE
plastic solver, `PolonskyKeerRey` on the combined surface heights - r^2 / (2 R) (higher
touches the rigid plane first) with the gap as its primal variable (the pressure-primal
variant stops with a NaN error when a single node touches, as the first summit does), and
`EPICSolver.solve(F / L^2)` per load step, which commits the plastic state itself. After the last unloading step the traction is removed
with the plastic strains frozen: the permanent surface displacement is the Mindlin
displacement of C : eps_p at z = 0 (the last step being elastic, exact).

Half-space assumptions where the FE block differs: infinite depth, a periodic cell
(`periodic_heights` embeds the FE's rough zone in a plain twice as wide), small slopes.
The real contact area counts the cells with p above CONTACT_FLOOR of the largest, times
the spacing squared: the FE's nodal area on the same grid (runin.models.static_contact.rough). Units: mm, N, MPa, fed to Tamaas as they are (a consistent
set; its tolerances are relative).
"""
from __future__ import annotations

import math
import os
import tempfile
from contextlib import contextmanager

import numpy as np
import pandas as pd

#: Points through the plastic layer (the layer twice the FE's fine zone deep).
LAYERS = 12
#: A cell touches where its pressure exceeds this share of the largest (the gap-primal
#: solver leaves about 1e-12 of it on the open cells).
CONTACT_FLOOR = 1e-6
#: The fixed point's relative tolerance and relaxation, and its iteration limit.
TOLERANCE, RELAXATION, MAX_ITERATIONS = 1e-8, 0.3, 300


def layer_depth(case: dict) -> float:
    """The depth of the plastic layer [mm]: twice the FE's fine zone (mesh.zone_depth), which
    is sized to hold the summits' plastic zones, so that Tamaas' layer holds them too."""
    return 2.0 * case["mesh"]["zone_depth"]


def periodic_heights(z: np.ndarray, x0: float, y0: float, s: float, h: float) -> np.ndarray:
    """The FE's rough zone (runin.roughness.strip_heights: heights z [mm] at spacing s with a
    one-sample ring of plain around them, the zone centred on x = y = 0) at the FE's node
    spacing h, embedded at the centre node n // 2 of a periodic n x n cell (n a power of two,
    at least 1.3 times the zone's nodes) whose rest is the plain."""
    step = int(round(h / s))
    if abs(step * s - h) > 1e-9 * h:
        raise ValueError(f"the node spacing {h} mm is no multiple of the sample spacing {s} mm")
    inner = z[1:-1:step, 1:-1:step]
    if inner.shape[0] != inner.shape[1] or abs(x0 - y0) > 1e-12:
        raise ValueError("expected a square zone centred on the apex")
    count = inner.shape[0]
    n = 2 ** math.ceil(math.log2(1.3 * count))
    heights = np.full((n, n), float(z[0, 0]))
    start = n // 2 - count // 2
    heights[start:start + count, start:start + count] = inner
    return heights


@contextmanager
def _quiet():
    """Tamaas' C++ log on a file instead of the job's stdout; yields a list that receives the
    log's text (the solvers' convergence messages) on exit."""
    text = []
    with tempfile.TemporaryFile(mode="w+") as log:
        saved = [os.dup(1), os.dup(2)]
        os.dup2(log.fileno(), 1)
        os.dup2(log.fileno(), 2)
        try:
            yield text
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            log.seek(0)
            text.append(log.read())


def _solvers(surface: np.ndarray, L: float, E: float, nu: float, yield_stress: float, hardening: float,
             layers: int, depth: float) -> dict:
    """The volume model, its material and the EPIC fixed point on `surface` (kept together:
    Tamaas' objects hold references to one another)."""
    import tamaas as tm
    from tamaas.nonlinear_solvers import DFSANECXXSolver

    tm.set_log_level(tm.LogLevel.info)  # the plastic solver reports its failures at this level
    n = surface.shape[0]
    model = tm.ModelFactory.createModel(tm.model_type.volume_2d, [depth, L, L], [layers, n, n])
    model.E, model.nu = E, nu
    material = tm.materials.IsotropicHardening(model, sigma_y=yield_stress, hardening=hardening)
    residual = tm.Residual(model, material)
    plastic = DFSANECXXSolver(residual)
    gap = surface.copy()  # EPIC lowers its surface by the plastic displacement in place
    # the gap as primal variable: the pressure-primal variant divides by zero when one node touches
    contact = tm.PolonskyKeerRey(model, gap, 1e-12, tm.PolonskyKeerRey.gap, tm.PolonskyKeerRey.pressure)
    epic = tm.EPICSolver(contact, plastic, TOLERANCE, RELAXATION)
    epic.max_iter = MAX_ITERATIONS
    return {"model": model, "material": material, "residual": residual, "plastic": plastic,
            "contact": contact, "epic": epic, "gap": gap}


def _step(solvers: dict, force: float, L: float, h: float) -> dict:
    """One EPIC load step to the total force [N]; its contact and convergence."""
    with _quiet() as log:
        error = solvers["epic"].solve(force / L**2)
    p = np.array(solvers["model"].traction)[..., 2]
    area = float(np.count_nonzero(p > CONTACT_FLOOR * p.max())) * h**2
    total = float(p.mean()) * L**2
    failures = log[0].count("did not converge")
    return {"normal_force_N": total, "real_contact_area_mm2": area, "max_pressure_MPa": float(p.max()),
            "real_mean_pressure_MPa": total / area if area else 0.0, "epic_error": float(error),
            "converged": bool(error <= TOLERANCE and failures == 0)}


def _permanent_sinking(model) -> np.ndarray:
    """Surface displacement into the body [mm] of the plastic strains alone (the traction
    removed), from the cell's border (far field)."""
    import tamaas as tm

    strain = np.array(model["plastic_strain"])
    eigen = np.zeros_like(strain)
    model.operators["hooke"](strain, eigen)
    u = np.zeros(list(strain.shape[:-1]) + [3], dtype=tm.dtype)
    model.operators["mindlin"](eigen, u)
    sinking = u[0, ..., 2].copy()
    return sinking - np.concatenate([sinking[0], sinking[-1], sinking[:, 0], sinking[:, -1]]).mean()


def indent(heights: np.ndarray, h: float, radius: float, force: float, E: float, nu: float, yield_stress: float,
           hardening: float, layers: int, depth: float, load_steps: int, unload_steps: int = 2) -> dict:
    """Press a rigid sphere of `radius` [mm] with `force` [N] in `load_steps` equal steps on
    the periodic half-space of `heights` (n x n, spacing h [mm], the apex at node n // 2;
    E, yield_stress, hardening [MPa]; plastic layer `depth` [mm] in `layers` points), unload
    in `unload_steps` steps and lift off. Returns `steps` (a row per load and unload step:
    force, real contact area, max. and mean real pressure, the fixed point's error and
    convergence) and `residual` (x_mm, y_mm about the apex, sinking_um). A step that does
    not converge raises RuntimeError: no partial result passes as the peer's."""
    n = heights.shape[0]
    L, x = n * h, (np.arange(n) - n // 2) * h
    X, Y = np.meshgrid(x, x, indexing="ij")
    surface = np.ascontiguousarray(heights - (X**2 + Y**2) / (2.0 * radius))
    solvers = _solvers(surface, L, E, nu, yield_stress, hardening, layers, depth)
    forces = [force * k / load_steps for k in range(1, load_steps + 1)]
    forces += [force * k / unload_steps for k in range(unload_steps - 1, 0, -1)]
    rows = []
    for number, target in enumerate(forces, start=1):
        row = {"step": number, "loaded": number <= load_steps, **_step(solvers, target, L, h)}
        if not row["converged"]:
            raise RuntimeError(f"Tamaas EPIC did not converge at step {number} ({target:.4g} N): error "
                               f"{row['epic_error']:.3g} against {TOLERANCE:g}")
        rows.append(row)
    sinking = _permanent_sinking(solvers["model"])
    residual = pd.DataFrame({"x_mm": X.ravel(), "y_mm": Y.ravel(), "sinking_um": 1e3 * sinking.ravel()})
    return {"steps": pd.DataFrame(rows), "residual": residual}


def cross_check_metrics(steps: pd.DataFrame, residual: pd.DataFrame) -> dict:
    """The summary metrics of the cross-check (epic_*), beside the FE's of
    runin.models.static_contact.rough: at the last full load the real contact area [mm^2]
    and mean real pressure [MPa], and the largest permanent sinking after the lift-off [um]."""
    peak = steps[steps["loaded"]].iloc[-1]
    return {"epic_real_contact_area_mm2": float(peak["real_contact_area_mm2"]),
            "epic_real_mean_pressure_MPa": float(peak["real_mean_pressure_MPa"]),
            "epic_max_sinking_um": float(residual["sinking_um"].max())}
