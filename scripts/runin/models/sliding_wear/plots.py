"""Plots of a smooth pin's sliding wear: histories, pressure distributions, the friction traction's effect."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ...plotting import finish, finish_grid, plt, save


def fe_wear(path, history: pd.DataFrame, summary: dict, title: str) -> None:
    """FE sliding wear: wear depth beside the GIWM and the worn-pin asymptote, centre, mean
    and maximum pressure (GIWM mean beside), contact radius and wear rate vs sliding distance
    (thesis Fig. 4.3, 4.6, 4.8); the running-in end by mean-pressure change dotted."""
    s = history["sliding_distance_m"]
    end = summary["metrics"].get("running_in_end")
    fig, axes = plt.subplots(2, 2, figsize=(8.6, 6.0), sharex=True)
    ax = axes[0, 0]
    ax.plot(s, history["wear_depth_um"], lw=1.8, label="FE (Archard, remeshed blocks)")
    ax.plot(s, history["giwm_wear_depth_um"], "--", lw=1.2, label="GIWM (eq. 2.7-2.9)")
    ax.plot(s, history["asymptote_wear_depth_um"], "k:", lw=1.2, label="h^2 = k_D F s / (pi R)")
    ax.set_ylabel("wear depth h (um)")
    ax = axes[0, 1]
    for column, label in (("max_pressure_MPa", "max."), ("centre_pressure_MPa", "centre"), ("mean_pressure_MPa", "mean")):
        ax.plot(s, history[column], lw=1.4, label=f"FE {label}")
    ax.plot(s, history["giwm_mean_pressure_MPa"], "--", lw=1.2, label="GIWM mean")
    ax.set_yscale("log")
    ax.set_ylabel("contact pressure (MPa)")
    axes[1, 0].plot(s, history["contact_radius_mm"], lw=1.5, label="FE")
    axes[1, 0].set_ylabel("contact radius a (mm)")
    axes[1, 1].plot(s, history["wear_rate_um_per_m"], lw=1.5, label="FE, at the centre")
    axes[1, 1].set_yscale("log")
    axes[1, 1].set_ylabel("wear rate dh/ds (um/m)")
    finish_grid(fig, axes, path, "sliding distance s (m)", title, end, "mean-pressure change", "m")


def wear_pressure(path, pressure: pd.DataFrame, history: pd.DataFrame, derived: dict, title: str) -> None:
    """Contact pressure over the pin at the start and at every block end (thesis Fig. 4.4, 4.7),
    with the Hertz distribution of the fresh pin."""
    fig, ax = plt.subplots(figsize=(6.6, 4.4))
    distance = history.set_index("step")["sliding_distance_m"]
    steps = sorted(pressure["step"].unique())
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(steps)))
    for step, colour in zip(steps, colours):
        p = pressure[pressure["step"] == step]
        p = p[p["p_MPa"] > 0]
        ax.plot(p["x_mm"], p["p_MPa"], lw=1.2, color=colour, label=f"s = {distance[step]:.4g} m")
    a = derived["hertz_radius"]
    x = np.linspace(0.0, a, 200)
    ax.plot(x, derived["hertz_max_pressure"] * np.sqrt(1.0 - (x / a) ** 2), "k--", lw=1, label="Hertz")
    ax.set_yscale("log")
    ax.set_xlim(left=0)
    finish(fig, ax, path, "radius r (mm)", "contact pressure p (MPa)", title, grid_which="both")


def friction(path, lines: pd.DataFrame, table: pd.DataFrame, title: str) -> None:
    """Fresh pin with and without friction: pressure along the sliding direction, surface
    sigma_xx with Hamilton's trailing-edge value, von Mises stress down the axis."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    panels = (("pressure", "x / a", "contact pressure (MPa)"),
              ("surface_sigma_xx", "x / a", "surface sigma_xx (MPa)"),
              ("axis_von_mises", "depth / a", "von Mises stress (MPa)"))
    for ax, (line, xlabel, ylabel) in zip(axes, panels):
        for mu, part in lines[lines["line"] == line].groupby("friction_coefficient"):
            quarter = line != "axis_von_mises" and not (part["coordinate_mm"] < 0).any()
            ax.plot(part["coordinate_mm"] / part["hertz_radius_mm"], part["value_MPa"],
                    label=f"FE, mu = {mu:g}" + (" (quarter block, x >= 0)" if quarter else ""))
        ax.set_xlim(-2.5 if line != "axis_von_mises" else 0.0, 2.5)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    for _, row in table.iterrows():
        axes[1].plot([-1.0], [row["hamilton_edge_sigma_xx_MPa"]], "k" + ("o" if row["friction_coefficient"] else "s"),
                     mfc="none", label=f"Hamilton, mu = {row['friction_coefficient']:g}")
    for ax in axes:
        ax.legend(fontsize=8)
    fig.suptitle(title)
    save(fig, path)
