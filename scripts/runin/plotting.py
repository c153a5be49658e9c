"""What the models' plots share (matplotlib, headless): saving, finishing an axes or a 2 x 2
history grid, pressure maps and worn profiles of the 3D wear loops. Each model's own plots
live in its package (runin.models.<model>.plots), drawn from the CSVs only."""
from __future__ import annotations

import matplotlib
import numpy as np
import pandas as pd

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def finish(fig, ax, path, xlabel: str, ylabel: str, title: str, grid_which: str = "major") -> None:
    """Axis labels, title, legend and grid of a single-axes plot, then save it."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which=grid_which)
    save(fig, path)


def finish_grid(fig, axes, path, xlabel: str, title: str, end, criterion: str, unit: str) -> None:
    """Grid, legends and x labels of a 2 x 2 history figure, the running-in end dotted, then save."""
    for ax in axes.flat:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        if end:
            ax.axvline(end, color="grey", ls=":", lw=1)
    for ax in axes[1]:
        ax.set_xlabel(xlabel)
    fig.suptitle(title + ("" if not end else f"\n(dotted: running-in end by {criterion}, {end:.3g} {unit})"))
    save(fig, path)


def pressure_maps(path, pressure: pd.DataFrame, title: str, most: int = 4, labels: dict | None = None,
                  state: tuple[str, str] = ("revolutions", "revolutions"), motion: str = "rolling",
                  shared_scale: bool = True) -> None:
    """Contact pressure over the modelled part of the contact at every saved state, or
    the first, middle and last of more than `most` (thesis Fig. 5.11, 5.15), on one colour
    scale (or, not `shared_scale`, each on its own); `labels` (text -> (x, y) [mm]) are
    written on every map. `state` names the column of the states and its unit; `motion` the
    direction along x."""
    key, unit = state
    states = sorted(pressure[key].unique())
    chosen = states if len(states) <= most else [states[i] for i in sorted({0, len(states) // 2, len(states) - 1})]
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.6 * len(chosen) + 0.8, 3.6), squeeze=False)
    top = pressure["p_MPa"].max()
    for ax, n in zip(axes[0], chosen):
        frame = pressure[pressure[key] == n]
        shown = ax.tricontourf(frame["x_mm"], frame["y_mm"], frame["p_MPa"], cmap="viridis",
                               levels=np.linspace(0.0, top if shared_scale else frame["p_MPa"].max(), 21))
        if not shared_scale:
            fig.colorbar(shown, ax=ax, label="contact pressure (MPa)", shrink=0.8)
        ax.set_aspect("equal")
        for text, (x, y) in (labels or {}).items():
            ax.annotate(text, (x, y), xytext=(4, 4), textcoords="offset points", color="white", fontsize=8)
        ax.set_xlabel(f"x, {motion} direction (mm)")
        ax.set_title(f"{n:g} {unit}, max {frame['p_MPa'].max():.0f} MPa", fontsize=9)
    axes[0, 0].set_ylabel("y, lateral (mm)")
    if shared_scale:
        fig.colorbar(shown, ax=list(axes[0]), label="contact pressure (MPa)")
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def worn_profiles(path, profiles: pd.DataFrame, title: str) -> None:
    """The worn body's section across the rolling direction, and its wear depth, at every
    saved state (thesis Fig. 5.11 side views)."""
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6))
    for n, frame in profiles.groupby("revolutions"):
        axes[0].plot(frame["y_mm"], frame["z_um"], lw=1.2, label=f"{n:g} rev")
        axes[1].plot(frame["y_mm"], frame["wear_um"], lw=1.2, label=f"{n:g} rev")
    axes[0].set_ylabel("surface height below the original apex (um)")
    axes[1].set_ylabel("wear depth (um)")
    for ax in axes:
        ax.set_xlabel("y, lateral (mm)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title)
    save(fig, path)


