"""Plots of a smooth ball's rolling-sliding wear."""
from __future__ import annotations

import pandas as pd

from ...plotting import plt, save


def fe_rolling_sliding(path, history: pd.DataFrame, summary: dict, title: str) -> None:
    """3D FE rolling-sliding wear against the GIWM and the Tamaas loop: largest wear depth,
    maximum and mean pressure, contact semi-axes vs revolutions (thesis Fig. 5.12-5.13), and
    wear depth vs time."""
    n = history["revolutions"]
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.4))
    ax = axes[0, 0]
    ax.plot(n, history["wear_depth_um"], "o-", ms=3, lw=1.6, label="3D FE, centre streamline")
    ax.plot(n, history["bem_wear_depth_um"], "--", lw=1.3, label="Tamaas BEM, same law")
    ax.plot(n, history["giwm_wear_depth_um"], ":", lw=1.6, label="GIWM (mean pressure, eq. 5.2)")
    ax.set_ylabel("largest wear depth (um)")
    ax = axes[0, 1]
    ax.plot(n, history["max_pressure_MPa"], "o-", ms=3, lw=1.4, label="max, 3D FE")
    ax.plot(n, history["bem_max_pressure_MPa"], "--", lw=1.2, label="max, Tamaas")
    ax.plot(n, history["mean_pressure_MPa"], "s-", ms=3, lw=1.4, label="mean F/A, 3D FE")
    ax.plot(n, history["bem_mean_pressure_MPa"], "--", lw=1.2, label="mean, Tamaas")
    ax.plot(n, history["giwm_mean_pressure_MPa"], ":", lw=1.4, label="mean, GIWM")
    ax.set_ylabel("contact pressure (MPa)")
    ax = axes[1, 0]
    ax.plot(n, history["contact_semi_axis_x_mm"], "o-", ms=3, lw=1.4, label="a_x (rolling direction)")
    ax.plot(n, history["contact_semi_axis_y_mm"], "s-", ms=3, lw=1.4, label="a_y (lateral)")
    ax.set_ylabel("contact semi-axis (mm)")
    for ax in (axes[0, 0], axes[0, 1], axes[1, 0]):
        ax.set_xlabel("revolutions of the worn body")
    ax = axes[1, 1]
    if "time_s" in history:
        ax.plot(history["time_s"], history["wear_depth_um"], "o-", ms=3, lw=1.6, label="3D FE")
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("largest wear depth (um)")
    end = summary["metrics"]["running_in_end"]
    if end is not None:
        for ax in (axes[0, 0], axes[0, 1]):
            ax.axvline(end, color="0.5", lw=0.8, ls="--", label=f"running-in end ({end:g} rev)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(fontsize=7)
    fig.suptitle(title)
    save(fig, path)
