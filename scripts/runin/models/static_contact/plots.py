"""Plots of a static contact scenario: pressure, load steps, profiles, stress below the centre, the mesh study and a sweep's force against interference."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ...analytic import kogut_etsion_force_ratio
from ...histories import force_column, peak_rows, residual_rows, size_column
from ...plotting import finish, plt, save


def pressure(path, pressure: pd.DataFrame, history: pd.DataFrame, derived: dict, title: str) -> None:
    """Contact pressure at full load of every cycle, with the Hertz distribution where it applies."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    peaks = peak_rows(history)
    for _, row in peaks.iterrows():
        p = pressure[pressure["step"] == row["step"]]
        p = p[p["p_MPa"] > 0]
        ax.plot(p["x_mm"], p["p_MPa"], "o-", ms=2.5, lw=1, label=f"FE, cycle {int(row['pass'])}")
    if "hertz_max_pressure" in derived:
        a = derived.get("hertz_half_width", derived.get("hertz_radius"))
        x = np.linspace(0.0, a, 200)
        ax.plot(x, derived["hertz_max_pressure"] * np.sqrt(1.0 - (x / a) ** 2), "k--", lw=1.2, label="Hertz")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    finish(fig, ax, path, "distance from the contact centre x (mm)", "contact pressure p (MPa)", title)


def history(path, history: pd.DataFrame, title: str) -> None:
    """Force, approach, maximum pressure and contact size per load step."""
    force_col, size_col = force_column(history), size_column(history)
    force_unit = "N/mm" if force_col.endswith("per_mm") else "N"
    fig, axes = plt.subplots(2, 2, figsize=(8, 5.6), sharex=True)
    series = [(force_col, f"normal force ({force_unit})"), ("interference_um", "approach (um)"),
              ("max_pressure_MPa", "max. pressure (MPa)"), (size_col, size_col.replace("_mm", " (mm)").replace("_", " "))]
    for ax, (column, label) in zip(axes.flat, series):
        ax.plot(history["step"], history[column], "o-", ms=3, lw=1)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("load step")
    fig.suptitle(title)
    save(fig, path)


def profiles(path, profiles: pd.DataFrame, history: pd.DataFrame, title: str) -> None:
    """Surface profile at full load (dashed) and after unloading (solid) of every cycle."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    initial = profiles[profiles["step"] == 0]
    ax.plot(initial["x_mm"], initial["z_um"], "k:", lw=1, label="initial")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for (_, peak), (_, res) in zip(peak_rows(history).iterrows(), residual_rows(history).iterrows()):
        c = colours[(int(res["pass"]) - 1) % len(colours)]
        loaded = profiles[profiles["step"] == peak["step"]]
        unloaded = profiles[profiles["step"] == res["step"]]
        ax.plot(loaded["x_mm"], loaded["z_um"], "--", color=c, lw=0.8)
        ax.plot(unloaded["x_mm"], unloaded["z_um"], "-", color=c, lw=1.2, label=f"unloaded, cycle {int(res['pass'])}")
    finish(fig, ax, path, "x (mm)", "surface height z (um)", title + "\n(dashed: at full load)")


def stress_depth(path, depth: pd.DataFrame, yield_stress: float | None, length: float, length_name: str,
                 title: str) -> None:
    """Von Mises stress below the contact centre at full load and after unloading, per cycle."""
    fig, axes = plt.subplots(1, 2, figsize=(8.4, 4.2), sharey=True)
    scale, unit = (yield_stress, "/ sigma_Y") if yield_stress else (1.0, "(MPa)")
    for ax, loaded, label in ((axes[0], True, "at full load"), (axes[1], False, "residual (unloaded)")):
        part = depth[depth["loaded"] == loaded]
        for step, d in part.groupby("step"):
            ax.plot(d["von_mises_MPa"] / scale, d["depth_mm"] / length, lw=1, label=f"cycle {int(d['pass'].iloc[0])}")
        ax.set_xlabel(f"von Mises stress {unit}")
        ax.set_title(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel(f"depth z / {length_name}")
    axes[0].invert_yaxis()
    fig.suptitle(title)
    save(fig, path)


def mesh_study(path, table: pd.DataFrame, title: str) -> None:
    """Errors of p0 and of the contact half width vs element size at the contact."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.loglog(table["size_over_b"], 100 * table["max_pressure_error"].abs(), "o-", label="p0")
    ax.loglog(table["size_over_b"], 100 * table["contact_size_error"].abs(), "s-", label="b")
    for _, row in table.iterrows():
        ax.annotate(row["label"], (row["size_over_b"], 100 * abs(row["max_pressure_error"])), fontsize=7,
                    xytext=(3, 3), textcoords="offset points")
    ax.axhline(1.0, color="k", lw=0.8, ls="--", label="1 %")
    ax.axhline(5.0, color="grey", lw=0.8, ls=":", label="5 % (thesis)")
    finish(fig, ax, path, "element size at the contact / Hertz half width b", "|error| vs Hertz (%)", title, "both")


def force_interference(path, table: pd.DataFrame, title: str) -> None:
    """FE force vs interference ratio against the Kogut-Etsion fit."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    w = np.geomspace(1.0, table["interference_ratio"].max(), 100)
    ax.loglog(w, [kogut_etsion_force_ratio(v) for v in w], "k--", label="Kogut & Etsion (2002)")
    ax.loglog(w, w**1.5, "k:", lw=0.8, label="Hertz")
    ax.loglog(table["interference_ratio"], table["force_ratio"], "o", label="FE")
    finish(fig, ax, path, "interference ratio omega / omega_c", "contact force P / P_c", title, "both")
