"""Plots of a rough ball's rolling-sliding wear: histories, asperities, worn summits."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ...plotting import finish_grid, plt, save


def rough_rolling_sliding(path, history: pd.DataFrame, summary: dict, title: str) -> None:
    """The rough ball's wear loop beside Tamaas' (thesis section 5.3): largest wear depth, Ra
    of the track, maximum pressure (over the phases) and mean pressure on the real contact
    area (phase 0), and the asperities in contact, vs revolutions."""
    n = history["revolutions"]
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.4))
    panels = (("wear_depth_um", "largest wear depth (um)"), ("Ra_um", "Ra of the track (um)"),
              ("max_pressure_MPa", "contact pressure (MPa)"), (None, "asperities in contact (phase 0)"))
    for ax, (column, label) in zip(axes.flat, panels):
        if column is not None:
            ax.plot(n, history[column], "o-", ms=2.5, lw=1.4, label="3D FE compliance" if column != "max_pressure_MPa"
                    else "max, 3D FE compliance")
            ax.plot(n, history[f"bem_{column}"], "--", lw=1.2, label="Tamaas BEM" if column != "max_pressure_MPa"
                    else "max, Tamaas BEM")
        ax.set_ylabel(label)
    axes[1, 0].plot(n, history["mean_pressure_MPa"], "s-", ms=2.5, lw=1.4, label="mean F/A_real, 3D FE")
    axes[1, 0].plot(n, history["bem_mean_pressure_MPa"], "--", lw=1.2, label="mean F/A_real, Tamaas")
    axes[1, 1].plot(n, history["asperities_in_contact"], "o-", ms=2.5, lw=1.4, label="3D FE compliance")
    metrics = summary["metrics"]
    finish_grid(fig, axes, path, "revolutions of the rough ball", title, metrics["running_in_end"],
                 metrics["running_in_criterion"].replace("_", " "), "rev")


def asperity_histories(path, asperities: pd.DataFrame, bem: pd.DataFrame, summary: dict, title: str) -> None:
    """Mean pressure (on its real contact area, at phase 0: asperity 1 centred), normal force
    and wear depth of the thesis' asperities 1-5 vs revolutions (Fig. 5.20-5.21), FE solid,
    Tamaas dashed. Asperities of one row wear alike (2, 3 as 1; 5 as 4); 5 mirrors 4."""
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.2))
    for number, colour in zip((1, 2, 3, 4, 5), ("C0", "C1", "C2", "C3", "C4")):
        for table, style, source in ((asperities, "-", "FE"), (bem, "--", "Tamaas")):
            rows = table[table["asperity"] == number]
            if not len(rows) or (number == 5 and source == "Tamaas"):
                continue
            for ax, column in zip(axes[:2], ("mean_pressure_MPa", "normal_force_N")):
                ax.plot(rows["revolutions"], rows[column], style, color=colour, lw=1.3,
                        label=f"asperity {number}, {source}")
            if number in (1, 4):
                axes[2].plot(rows["revolutions"], rows["wear_depth_um"], style, color=colour, lw=1.3,
                             label=f"asperities {'1-3' if number == 1 else '4, 5'}, {source}")
    axes[0].set_ylabel("mean contact pressure of the asperity (MPa)")
    axes[1].set_ylabel("normal force on the asperity (N)")
    axes[2].set_ylabel("wear depth of the asperity (um)")
    end = summary["metrics"]["running_in_end"]
    for ax in axes:
        ax.set_xlabel("revolutions of the rough ball")
        ax.grid(alpha=0.3)
        if end:
            ax.axvline(end, color="grey", ls=":", lw=1)
        ax.legend(fontsize=6, ncol=2)
    fig.suptitle(title + ("" if not end else f"\n(dotted: running-in end by the asperity load change, {end:.3g} rev)"))
    save(fig, path)


def worn_asperities(path, profiles: pd.DataFrame, pitch: float, title: str) -> None:
    """The worn ball along the circumference through the summits of the asperity rows y = 0
    (asperities 1-3) and y = pitch (4, 5), one pitch about a summit, at every saved state."""
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6), sharey=True)
    for ax, y, label in ((axes[0], 0.0, "row y = 0 (asperities 1-3)"), (axes[1], pitch, f"row y = {pitch:g} mm (4, 5)")):
        for n, frame in profiles[np.isclose(profiles["y_mm"], y)].groupby("revolutions"):
            frame = frame.sort_values("x_mm")
            ax.plot(1e3 * frame["x_mm"], frame["z_um"], "o-", ms=2, lw=1.2, label=f"{n:g} rev")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("circumferential position about the summit (um)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("surface height below the fresh summits (um)")
    fig.suptitle(title)
    save(fig, path)
