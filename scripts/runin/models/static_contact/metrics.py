"""summary.json metrics of a static contact scenario: the final cycle's pressure, width,
stress and residual depth against Hertz, Green, Kogut-Etsion and Jackson-Green."""
from __future__ import annotations

import pandas as pd

from ...analytic import jackson_green, jackson_green_critical
from ...histories import force_column, peak_rows, residual_rows, size_column, tangential_force_column
from ...summary import relative


def static_metrics(case: dict, derived: dict, history: pd.DataFrame) -> dict:
    """Metrics of the last cycle at full load and after the final unloading."""
    line = case["dimension"] == "plane_strain"
    size_col, force_col = size_column(case["dimension"]), force_column(case["dimension"])
    peak = peak_rows(history).iloc[-1]
    final = history.iloc[-1]
    loaded = history[history["loaded"]]
    metrics = {
        force_col: float(peak[force_col]), "interference_um": float(peak["interference_um"]),
        "max_pressure_MPa": float(peak["max_pressure_MPa"]), "mean_pressure_MPa": float(peak["mean_pressure_MPa"]),
        size_col: float(peak[size_col]), "max_von_mises_MPa": float(peak["max_von_mises_MPa"]),
        "max_equivalent_plastic_strain": float(final["max_equivalent_plastic_strain"]),
        "residual_depth_um": float(final["residual_depth_um"]), "pile_up_um": float(final["pile_up_um"]),
        "max_penetration_ratio": float(loaded["penetration_um"].max() / loaded["interference_um"].max()),
        "max_force_balance_error": float(loaded["force_balance_error"].max()),
        "cycles": int(history["pass"].max()),
    }
    if not line:
        metrics["contact_area_mm2"] = float(peak["contact_area_mm2"])
    if "fitted_max_pressure_MPa" in peak:  # 3D: the Hertz fit of the nodal pressures
        metrics["fitted_max_pressure_MPa"] = float(peak["fitted_max_pressure_MPa"])
        metrics["fitted_contact_radius_mm"] = float(peak["fitted_contact_radius_mm"])
    Y = case["material"].get("yield_stress")
    if Y is not None:
        metrics["yield_stress_MPa"] = Y
        metrics["critical_interference_um"] = 1e3 * derived["critical_interference"]
        metrics["interference_ratio"] = metrics["interference_um"] / metrics["critical_interference_um"]
        metrics["von_mises_to_yield"] = metrics["max_von_mises_MPa"] / Y
        metrics["critical_force"] = derived["critical_force"]
        if "critical_half_width" in derived:
            metrics["critical_half_width_mm"] = derived["critical_half_width"]
            metrics["half_width_to_critical"] = metrics[size_col] / derived["critical_half_width"]
        elif case["geometry"]["kind"] == "pin_on_flat" and case["material"].get("hardening", "none") == "none":
            metrics.update(jackson_green_metrics(case, derived, 1e-3 * metrics["interference_um"]))
    if "hertz_max_pressure" in derived:
        metrics["hertz_max_pressure_MPa"] = derived["hertz_max_pressure"]
        metrics["max_pressure_error"] = relative(metrics["max_pressure_MPa"], derived["hertz_max_pressure"])
        hertz_size = derived["hertz_half_width" if line else "hertz_radius"]
        metrics["hertz_" + size_col] = hertz_size
        metrics["contact_size_error"] = relative(metrics[size_col], hertz_size)
    if "stick_half_width_mm" in history or "stick_radius_mm" in history:
        metrics.update(friction_metrics(case, derived, history))
    residual = residual_rows(history)
    metrics["residual_depth_per_cycle_um"] = [float(v) for v in residual["residual_depth_um"]]
    if len(residual) >= 5:
        r3, r5 = residual["residual_depth_um"].iloc[2], residual["residual_depth_um"].iloc[4]
        metrics["residual_depth_change_cycle_3_to_5"] = float(relative(r5, r3)) if r3 else 0.0
    return metrics


def jackson_green_metrics(case: dict, derived: dict, interference: float) -> dict:
    """Jackson & Green's (2005) force [N], contact radius [mm] and hardness [MPa] of an
    elastic-perfectly plastic hemisphere at the FE's interference [mm] (analytic.jackson_green,
    their omega_c), with their interference ratio."""
    R, E_star, nu = case["geometry"]["radius"], derived["contact_modulus"], case["material"]["nu"]
    Y = case["material"]["yield_stress"]
    ratio = interference / jackson_green_critical(R, E_star, nu, Y)[0]
    fit = jackson_green(ratio, R, E_star, nu, Y)
    return {"jackson_green_interference_ratio": ratio, "jackson_green_force_N": fit.force,
            "jackson_green_contact_radius_mm": fit.contact_radius, "jackson_green_hardness_MPa": fit.hardness}


def friction_metrics(case: dict, derived: dict, history: pd.DataFrame) -> dict:
    """The tangential force [N/mm, N in 3D] and stick half width (3D: radius) [mm] at the
    largest tangential force of the last cycle, and beside it, where the normal force and
    Hertz give it, Cattaneo's c = b sqrt(1 - Q / (mu P)) (b the Hertz half width) or Mindlin's
    c = a (1 - Q / (mu P))^(1/3) (a the Hertz radius; Johnson 1985, sections 7.1-7.2), exact
    for Dundurs' beta = 0 only (docs/method.md: how far a rigid counterface departs from it)."""
    column, solid = tangential_force_column(case["dimension"]), case["dimension"] == "3d"
    size = "stick_radius_mm" if solid else "stick_half_width_mm"
    last = history[history["pass"] == history["pass"].max()]
    row = last.loc[last[column].abs().idxmax()]
    found = {column: float(row[column]), size: float(row[size])}
    P, mu = case["load"].get("normal_force"), case["friction"]
    slip = max(1.0 - row[column] / (mu * P), 0.0) if P else 0.0
    if P and solid and "hertz_radius" in derived:
        found["mindlin_stick_radius_mm"] = derived["hertz_radius"] * slip ** (1.0 / 3.0)
    elif P and "hertz_half_width" in derived:
        found["cattaneo_stick_half_width_mm"] = derived["hertz_half_width"] * slip**0.5
    return found
