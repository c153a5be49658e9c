"""Plots of a rough pin's sliding wear: histories, asperities, worn profiles."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ...plotting import finish_grid, plt, save


def rough_sliding(path, history: pd.DataFrame, summary: dict, title: str) -> None:
    """The rough pin's wear loop (thesis section 4.3): largest wear depth beside the smooth
    pin's worn asymptote, and the largest wear rate; Ra of the tip (Fig. 4.17); the largest
    pressure, the mean pressure on the real contact area, the mean of the asperities' mean
    pressures (Fig. 4.18) and the pressure at the apex; the asperities in contact and entered
    so far; vs sliding distance."""
    s = history["sliding_distance_m"]
    metrics = summary["metrics"]
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.4))
    axes[0, 0].plot(s, history["wear_depth_um"], "o-", ms=2.5, lw=1.4, label="largest wear depth, 3D FE compliance")
    axes[0, 0].plot(s, history["bem_wear_depth_um"], "--", lw=1.2, label="Tamaas BEM")
    axes[0, 0].plot(s, np.sqrt(metrics["asymptote_coefficient_um2_per_m"] * s), "--", lw=1.2,
                    label="smooth pin, worn asymptote h^2 = k_D F s / (pi R)")
    axes[0, 0].set_ylabel("wear depth (um)")
    rate = axes[0, 0].twinx()
    rate.plot(s, history["wear_rate_um_per_m"], ":", color="C2", lw=1.2)
    rate.set_ylabel("largest wear rate (um/m, dotted)")
    axes[0, 1].plot(s, history["Ra_um"], "o-", ms=2.5, lw=1.4, label="Ra of the tip, along x, 3D FE")
    axes[0, 1].plot(s, history["bem_Ra_um"], "--", lw=1.2, label="Tamaas BEM")
    axes[0, 1].set_ylabel("Ra (um)")
    axes[1, 0].plot(s, history["max_pressure_MPa"], "o-", ms=2.5, lw=1.4, label="largest nodal pressure")
    axes[1, 0].plot(s, history["mean_pressure_MPa"], "s-", ms=2.5, lw=1.4, label="mean F / A_real")
    axes[1, 0].plot(s, history["bem_mean_pressure_MPa"], "--", lw=1.2, label="mean F / A_real, Tamaas")
    axes[1, 0].plot(s, history["mean_asperity_pressure_MPa"], "--", lw=1.2, label="mean of the asperities' means")
    axes[1, 0].plot(s, history["centre_pressure_MPa"].where(history["centre_pressure_MPa"] > 0), ":", lw=1.2,
                    label="at the apex (where in contact)")
    axes[1, 0].set_ylabel("contact pressure (MPa)")
    axes[1, 0].set_yscale("log")
    axes[1, 1].plot(s, history["asperities_in_contact"], "o-", ms=2.5, lw=1.4, label="in contact")
    axes[1, 1].plot(s, history["asperities_entered"], "--", lw=1.2, label="entered so far")
    axes[1, 1].plot(s, history["bem_asperities_entered"], ":", lw=1.2, label="entered so far, Tamaas")
    axes[1, 1].set_ylabel("asperities")
    finish_grid(fig, axes, path, "sliding distance (m)", title, metrics["running_in_end"],
                 metrics["running_in_criterion"].replace("_", " "), "m")


def pin_asperities(path, asperities: pd.DataFrame, bem: pd.DataFrame, title: str, most: int = 9) -> None:
    """Mean pressure on its real contact area, normal force and wear depth of each of the
    first `most` asperities to enter the contact vs sliding distance (thesis Fig. 4.16, 4.18,
    4.22-4.25), FE solid, Tamaas dashed (its asperity on the nearest summit)."""
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.2))
    summits = bem.groupby("asperity")[["x_mm", "y_mm"]].first()
    for index, number in enumerate(sorted(asperities["asperity"].unique())[:most]):
        colour = f"C{index % 10}"
        fe = asperities[asperities["asperity"] == number]
        nearest = np.hypot(summits["x_mm"] - fe["x_mm"].iloc[0], summits["y_mm"] - fe["y_mm"].iloc[0]).idxmin()
        for rows, style, source in ((fe, "o-", "FE"), (bem[bem["asperity"] == nearest], "--", "Tamaas")):
            for ax, column in zip(axes, ("mean_pressure_MPa", "normal_force_N", "wear_depth_um")):
                ax.plot(rows["sliding_distance_m"], rows[column], style, color=colour, ms=2, lw=1.2,
                        label=f"asperity {number}, {source}")
    for ax, label in zip(axes, ("mean contact pressure of the asperity (MPa)", "normal force on the asperity (N)",
                                "wear depth of the asperity (um)")):
        ax.set_xlabel("sliding distance (m)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, ncol=2)
    fig.suptitle(title + " (numbered in the order they enter the contact)")
    save(fig, path)


def pin_profiles(path, profiles: pd.DataFrame, title: str) -> None:
    """The worn tip's roughness (the sphere removed) along the sliding direction through the
    apex (y = 0) and across it (x = 0), at every saved state."""
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6), sharey=True)
    for ax, (along, across, label) in zip(axes, (("x_mm", "y_mm", "x, sliding direction"), ("y_mm", "x_mm", "y, lateral"))):
        line = profiles[np.isclose(profiles[across], 0.0)]
        for distance, frame in line.groupby("sliding_distance_m"):
            frame = frame.sort_values(along)
            ax.plot(1e3 * frame[along], frame["z_um"], lw=1.2, label=f"{distance:.4g} m")
        ax.set_xlabel(f"{label} (um)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("tip height above the sphere, fresh summit 0 (um)")
    fig.suptitle(title)
    save(fig, path)
