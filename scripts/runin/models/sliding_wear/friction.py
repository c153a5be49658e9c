"""Sliding friction at the contact of a pin: the Coulomb traction mu p along the sliding
direction, and what it changes in the pressure, the stresses and the wear rate of the
fresh pin, beside the frictionless solve.

The axisymmetric wear loop cannot carry a traction in one direction, so the fresh pin is
solved in 3D (contact3d.edp on a half block, symmetric about y = 0): the pin's sphere on a
flat elastic body that carries the pair's contact modulus E* (the counterface folded in, as
in the wear loop) and the pin's Poisson ratio, at the pin's normal force, fully sliding
along +x, once with mu = 0 and once with the scenario's mu.

Closed forms beside it: the frictionless von Mises stress down the axis (Johnson, Contact
Mechanics, 1985, eq. 3.46; analytic.hertz_axis_von_mises), and the surface sigma_xx at the
trailing edge of the sliding contact, p0 [(1 - 2 nu) / 3 + (4 + nu) pi mu / 8] (Hamilton,
Proc. IMechE 197C, 1983), which the element-wise constant stresses of P1 tetrahedra,
projected on the nodes, resolve only roughly across the edge of the contact.

Half-space assumption of the equivalent body: one elastic body against a rigid sphere
couples the tangential traction into the normal problem by Dundurs' beta =
(1 - 2 nu) / (2 (1 - nu)) (Johnson 1985, section 5.1); for a pair of like materials beta = 0
and friction leaves the pressure exactly Hertzian. The pressure change reported is that of
the hard-counterface limit, an upper bound for the pair. Archard wear follows the pressure
(dh/ds = k_D p), so the wear-rate change is the pressure change times k_D; the worn volume
rate k_D F does not change with friction. Units: mm, N, MPa.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ... import analytic, histories
from ...resolve import resolve
from ..static_contact import solve as static_contact

# The twin is loaded in one step and lifted off: the pin is elastic and fully sliding, so its
# state at full load does not depend on the path (two load steps gave the same metrics within
# 5e-9 relative and cost 40 s more, measured).
# Elements per Hertz radius of the 3D solves, at least: with 6 (the quick profile's) the von
# Mises maximum below the centre comes out 10 % high, with 8 still 9 %, with 12 0.5 % (measured).
MIN_ELEMENTS_PER_RADIUS = 12


def twin_scenario(case: dict, mu: float) -> dict:
    """The 3D static scenario of the fresh pin of a sliding_wear `case`, fully sliding with
    friction coefficient `mu` (raw, in scenario units)."""
    raw = {"model": "static_contact", "dimension": "3d",
           "geometry": {"kind": "sphere_on_flat", "radius": f"{case['geometry']['radius']!r} mm"},
           "material": {"E": f"{case['material']['E']!r} MPa", "nu": case["material"]["nu"]},
           "load": {"normal_force": f"{case['load']['normal_force']!r} N"},
           "mesh": {"elements_per_contact": max(case["mesh"]["elements_per_contact"], MIN_ELEMENTS_PER_RADIUS)},
           "solver": {"load_steps": 1, "unload_steps": 1}}
    counterface = case.get("counterface", "rigid")
    if isinstance(counterface, dict):
        raw["counterface"] = {"E": f"{counterface['E']!r} MPa", "nu": counterface["nu"]}
    if mu > 0.0:
        raw["friction"] = mu
    return raw


def hamilton_edge_stress(p0: float, nu: float, mu: float) -> float:
    """Surface sigma_xx at the trailing edge of a sliding Hertz contact [MPa] (Hamilton 1983):
    p0 [(1 - 2 nu) / 3 + (4 + nu) pi mu / 8]."""
    return p0 * ((1.0 - 2.0 * nu) / 3.0 + (4.0 + nu) * math.pi * mu / 8.0)


def solved(case: dict, mu: float, workdir: Path, profile: str) -> dict:
    """Solve the twin at `mu` in `workdir`; its peak-load surface cut, lines and metrics."""
    raw = twin_scenario(case, mu)
    twin, derived = resolve("pin_friction", raw, profile)
    timing = static_contact.solve(twin, derived, workdir, "force", twin["load"]["normal_force"])
    steps = pd.read_csv(workdir / "steps.tsv", sep="\t")
    peak = twin["solver"]["load_steps"]  # the saved step at full load
    surface = histories.read_surface_3d(workdir / f"surface_{peak:04d}.txt")
    cut = histories.surface_cut(surface)
    top = pd.read_csv(workdir / f"top_{peak:04d}.txt", sep=r"\s+")
    depth = pd.read_csv(workdir / f"depth_{peak:04d}.txt", sep=r"\s+")
    a = derived["hertz_radius"]
    # where the load acts along the cut y = 0 (at x = 0 by symmetry on a quarter block)
    half = bool((cut["x_mm"] < 0.0).any())
    centroid = float(np.trapezoid(cut["p_MPa"] * cut["x_mm"], cut["x_mm"]) / np.trapezoid(cut["p_MPa"], cut["x_mm"])) \
        if half else 0.0
    # the trailing side (x < 0); a frictionless run is a quarter block, symmetric in x
    trailing = top[top["x_mm"] < 0.0] if half else top.assign(x_mm=-top["x_mm"])
    inner = depth[depth["depth_mm"] > 0.05 * a]
    metrics = {
        "friction_coefficient": mu, "dofs": histories.read_info(workdir)["ndof"],
        "normal_force_N": float(steps["force"].iloc[peak - 1]),
        "max_pressure_MPa": float(surface["p_MPa"].max()), "hertz_max_pressure_MPa": derived["hertz_max_pressure"],
        "hertz_radius_mm": a, "pressure_centroid_to_a": centroid / a,
        "max_von_mises_MPa": float(steps["max_von_mises_MPa"].iloc[peak - 1]),
        "axis_max_von_mises_MPa": float(inner["von_mises_MPa"].max()),
        "axis_max_von_mises_depth_to_a": float(inner["depth_mm"].iloc[int(np.argmax(inner["von_mises_MPa"]))] / a),
        "trailing_edge_sigma_xx_MPa": float(trailing["sigma_xx_MPa"].max()),
        "trailing_edge_sigma_xx_x_to_a": float(trailing["x_mm"].iloc[int(np.argmax(trailing["sigma_xx_MPa"]))] / a),
        "hamilton_edge_sigma_xx_MPa": hamilton_edge_stress(derived["hertz_max_pressure"], case["material"]["nu"], mu),
        "freefem_s": timing["freefem"],
    }
    lines = pd.concat([pd.DataFrame({"line": line, "coordinate_mm": frame[x], "value_MPa": frame[value]})
                       for line, frame, x, value in (("pressure", cut, "x_mm", "p_MPa"),
                                                     ("surface_sigma_xx", top, "x_mm", "sigma_xx_MPa"),
                                                     ("axis_von_mises", depth, "depth_mm", "von_mises_MPa"))],
                      ignore_index=True)
    return {"metrics": metrics, "lines": lines.assign(friction_coefficient=mu, hertz_radius_mm=a)}


def effect(case: dict, workdir: Path, profile: str) -> tuple[pd.DataFrame, dict, pd.DataFrame]:
    """(one row per friction coefficient, the effect of the scenario's mu against mu = 0,
    the lines of both solves: pressure along x at y = 0, surface sigma_xx along x and von
    Mises stress down the axis, long format) of a sliding_wear `case` with friction."""
    mu = float(case["friction"])
    runs = [solved(case, m, workdir / f"mu_{m:g}", profile) for m in (0.0, mu)]
    table = pd.DataFrame([run["metrics"] for run in runs])
    dry, wet = table.iloc[0], table.iloc[1]
    depths = np.linspace(0.0, 3.0, 30001)
    hertz_axis = analytic.hertz_axis_von_mises(depths, case["material"]["nu"])
    k_d = case["wear"]["specific_wear_rate"]  # mm^3/(N mm)
    summary = {
        "friction_coefficient": mu, "applied": True,
        "model": "3D fresh pin, fully sliding along +x, traction mu p; half block symmetric in y",
        "max_pressure_change": float(wet["max_pressure_MPa"] / dry["max_pressure_MPa"] - 1.0),
        "pressure_centroid_shift_to_a": float(wet["pressure_centroid_to_a"] - dry["pressure_centroid_to_a"]),
        "max_von_mises_change": float(wet["max_von_mises_MPa"] / dry["max_von_mises_MPa"] - 1.0),
        "frictionless_axis_max_von_mises_MPa": float(dry["axis_max_von_mises_MPa"]),
        "hertz_axis_max_von_mises_MPa": float(hertz_axis.max() * dry["hertz_max_pressure_MPa"]),
        "hertz_axis_max_von_mises_depth_to_a": float(depths[int(np.argmax(hertz_axis))]),
        "axis_max_von_mises_depth_to_a": {"frictionless": float(dry["axis_max_von_mises_depth_to_a"]),
                                          "with_friction": float(wet["axis_max_von_mises_depth_to_a"])},
        "trailing_edge_sigma_xx_MPa": float(wet["trailing_edge_sigma_xx_MPa"]),
        "trailing_edge_sigma_xx_hamilton_MPa": float(wet["hamilton_edge_sigma_xx_MPa"]),
        "initial_max_wear_rate_um_per_m": {"frictionless": 1e6 * k_d * float(dry["max_pressure_MPa"]),
                                           "with_friction": 1e6 * k_d * float(wet["max_pressure_MPa"])},
        "dundurs_beta_equivalent_body": (1.0 - 2.0 * case["material"]["nu"]) / (2.0 * (1.0 - case["material"]["nu"])),
        "freefem_s": float(table["freefem_s"].sum()),
    }
    return table, summary, pd.concat([run["lines"] for run in runs], ignore_index=True)
