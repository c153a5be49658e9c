"""Plots of the global incremental wear models and of a rolling-sliding GIWM sweep (thesis Fig. 5.2-5.7)."""
from __future__ import annotations

import math

import pandas as pd

from ...plotting import plt, save


def wear_history(path, history: pd.DataFrame, running_in_end: float | None, title: str) -> None:
    """GIWM pin: wear depth (with the worn-pin asymptote), mean pressure, contact radius and
    wear rate vs sliding distance; the running-in end of the mean-pressure criterion dotted."""
    h = history.iloc[1:]
    s = h["sliding_distance_m"]
    fig, axes = plt.subplots(2, 2, figsize=(8.4, 5.8), sharex=True)
    axes[0, 0].plot(s, h["wear_depth_um"], lw=1.5, label="GIWM")
    axes[0, 0].plot(s, h["asymptote_wear_depth_um"], "k--", lw=1, label="h^2 = k_D F s / (pi R)")
    axes[0, 0].set_ylabel("wear depth (um)")
    axes[0, 0].legend(fontsize=8)
    series = ((axes[0, 1], "mean_pressure_MPa", "mean pressure (MPa)"),
              (axes[1, 0], "contact_radius_mm", "contact radius (mm)"),
              (axes[1, 1], "wear_rate_um_per_m", "wear rate (um/m)"))
    for ax, column, label in series:
        ax.plot(s, h[column], lw=1.5)
        ax.set_ylabel(label)
    for ax in axes.flat:
        ax.grid(alpha=0.3)
        if running_in_end is not None:
            ax.axvline(running_in_end, color="grey", ls=":", lw=1)
    for ax in axes[1]:
        ax.set_xlabel("sliding distance s (m)")
    fig.suptitle(title + ("" if running_in_end is None else f"\n(dotted: running-in end, {running_in_end:.3g} m)"))
    save(fig, path)


def giwm_rolling(path, history: pd.DataFrame, title: str) -> None:
    """Rolling-sliding GIWM: wear depth (per true revolution, and eq. 5.2 with a fixed time
    per rotation where given), mean pressure, contact semi-axes vs revolutions
    (thesis Fig. 5.1), and wear depth vs time."""
    n = history["revolutions"]
    fig, axes = plt.subplots(2, 2, figsize=(8.6, 6.0))
    ax = axes[0, 0]
    ax.plot(n, history["wear_depth_um"], lw=1.6, label="per true revolution")
    if "wear_depth_eq52_literal_um" in history:
        ax.plot(n, history["wear_depth_eq52_literal_um"], "--", lw=1.2, label="eq. 5.2, fixed time per rotation")
    ax.set_ylabel("wear depth (um)")
    ax.set_xlabel("revolutions of the ball")
    ax = axes[0, 1]
    ax.plot(n, history["mean_pressure_MPa"], lw=1.4, label="mean")
    ax.set_ylabel("contact pressure (MPa)")
    ax.set_xlabel("revolutions of the ball")
    ax = axes[1, 0]
    ax.plot(n, history["contact_semi_axis_x_mm"], lw=1.4, label="a_x (rolling)")
    ax.plot(n, history["contact_semi_axis_y_mm"], lw=1.4, label="a_y (lateral)")
    ax.set_ylabel("contact semi-axis (mm)")
    ax.set_xlabel("revolutions of the ball")
    ax = axes[1, 1]
    ax.plot(history["time_s"], history["wear_depth_um"], lw=1.6, label="per true revolution")
    ax.set_ylabel("wear depth (um)")
    ax.set_xlabel("time t (s)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title)
    save(fig, path)


SWEEP_PARAMETERS = (("normal_force_N", "F_N", "N"), ("slip", "slip", ""), ("velocity_1_mm_per_s", "V1", "mm/s"))


def giwm_sweep(path, histories: list, summaries: list, reference: dict, title: str) -> None:
    """One row per swept parameter (load, slip, speed; the other two at the reference point,
    thesis Fig. 5.2-5.7): wear depth and mean pressure vs revolutions, and wear depth vs time,
    where eq. 5.2 with a fixed time per rotation is drawn dashed."""
    fig, axes = plt.subplots(3, 3, figsize=(11.5, 9.0))
    for row, (key, symbol, unit) in enumerate(SWEEP_PARAMETERS):
        others = [k for k, _, _ in SWEEP_PARAMETERS if k != key]
        family = [(s["metrics"][key], h) for s, h in zip(summaries, histories)
                  if all(math.isclose(s["metrics"][k], reference[k], rel_tol=1e-9) for k in others)]
        for value, h in sorted(family, key=lambda item: item[0]):
            label = f"{symbol} = {value:g} {unit}".strip()
            line, = axes[row, 0].plot(h["revolutions"], h["wear_depth_um"], lw=1.4, label=label)
            if "wear_depth_eq52_literal_um" in h:
                axes[row, 0].plot(h["revolutions"], h["wear_depth_eq52_literal_um"], "--", lw=1.0, color=line.get_color())
            axes[row, 1].plot(h["revolutions"], h["mean_pressure_MPa"], lw=1.4, label=label)
            axes[row, 2].plot(h["time_s"], h["wear_depth_um"], lw=1.4, label=label)
        axes[row, 0].set_ylabel("wear depth (um)")
        axes[row, 1].set_ylabel("mean pressure (MPa)")
        axes[row, 2].set_ylabel("wear depth (um)")
        for col, xlabel in enumerate(("revolutions", "revolutions", "time t (s)")):
            axes[row, col].set_xlabel(xlabel)
            axes[row, col].grid(alpha=0.3)
            axes[row, col].legend(fontsize=7, title=f"{symbol} swept", title_fontsize=7)
    fig.suptitle(title + "\n(dashed: eq. 5.2 read with a fixed time per rotation)")
    save(fig, path)
