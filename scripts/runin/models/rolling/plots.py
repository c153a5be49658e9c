"""Plots of a rolling contact: residual profiles and plastic strain per pass."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.ticker import MaxNLocator

from ...plotting import plt, save
from ..rolling.solve import shown_passes


def _strip_panels(fig, change_ax, across_ax, residual: pd.DataFrame) -> None:
    """3D strip (residual profiles with y_mm): the map of the height change after the last
    pass, and the profiles across the rolling direction at the node row nearest x = 0."""
    last = residual[residual["pass"] == residual["pass"].max()]
    change = last.set_index(["y_mm", "x_mm"])["z_um"] - residual[residual["pass"] == 0].set_index(
        ["y_mm", "x_mm"])["z_um"]
    grid = change.unstack("x_mm")
    scale = abs(grid.to_numpy()).max()
    image = change_ax.pcolormesh(grid.columns, grid.index, grid.to_numpy(), cmap="RdBu_r", shading="nearest",
                                 vmin=-scale, vmax=scale)
    fig.colorbar(image, ax=change_ax, label=f"height change after pass {int(last['pass'].iloc[0])} (um)")
    change_ax.set_xlabel("x (mm), rolling direction")
    change_ax.set_ylabel("y (mm)")
    change_ax.set_aspect("equal")
    stations = residual["x_mm"].unique()
    x_mid = stations[np.argmin(np.abs(stations))] + 0.0  # no "-0"
    for number, profile in residual[residual["x_mm"] == x_mid].groupby("pass"):
        across_ax.plot(profile["y_mm"], profile["z_um"], "k--" if number == 0 else "-", lw=1.0 if number == 0 else 1.2,
                       label="fresh" if number == 0 else f"after pass {number}")
    across_ax.set_xlabel(f"y (mm), across the rolling direction at x = {x_mid:.3g} mm")
    across_ax.set_ylabel("surface height z (um)")
    across_ax.grid(alpha=0.3)
    across_ax.legend(fontsize=8)


def rolling(path, profiles: pd.DataFrame, summary: dict, title: str) -> None:
    """Surface profile in the middle of the track (3D: along the ball's path y = 0): fresh,
    loaded (cylinder or ball nearest the middle, dotted) and after each pass; the largest
    equivalent plastic strain with its increment per pass; Ra of the residual profile and
    its rms change per pass; 3D: a map of the residual height change after the last pass and
    the profile across the rolling direction at the track middle. Of many passes, the
    profiles of the first, every tenth and the last."""
    metrics = summary["metrics"]
    passes = pd.DataFrame(metrics["passes"])
    strip = "y_mm" in profiles
    shown = [0] + shown_passes(int(passes["pass"].max()))
    profiles = profiles[profiles["pass"].isin(shown)]
    fig, axes = plt.subplots(1, 5 if strip else 3, figsize=(23.0 if strip else 14.0, 4.0))
    left, middle, right = axes[:3]
    if strip:
        _strip_panels(fig, axes[3], axes[4], profiles[~profiles["loaded"].astype(bool)])
        profiles = profiles[profiles["y_mm"] == 0.0]
    fresh = profiles[profiles["pass"] == 0]
    left.plot(fresh["x_mm"], fresh["z_um"], "k--", lw=1.0, label="fresh")
    for number, profile in profiles[profiles["pass"] > 0].groupby("pass"):
        unloaded = profile[~profile["loaded"].astype(bool)]
        line = left.plot(unloaded["x_mm"], unloaded["z_um"], lw=1.2, label=f"after pass {number}")[0]
        loaded = profile[profile["loaded"].astype(bool)]
        left.plot(loaded["x_mm"], loaded["z_um"], ":", lw=1.0, color=line.get_color())
    left.set_xlabel("x (mm), middle half of the track")
    left.set_ylabel("surface height z (um); dotted: loaded")
    middle.plot(passes["pass"], passes["max_equivalent_plastic_strain"], "o-", label="largest, after the pass")
    middle.plot(passes["pass"], passes["plastic_strain_increment"], "s--", label="increment of the pass")
    middle.set_xlabel("pass")
    middle.set_ylabel("equivalent plastic strain")
    right.plot([0] + list(passes["pass"]), [metrics["fresh_Ra_um"]] + list(passes["Ra_um"]), "o-", label="Ra")
    right.plot(passes["pass"], passes["profile_change_rms_um"], "s--", label="profile change of the pass (rms)")
    if "wear_depth_um" in passes:  # rolling with slip
        right.plot(passes["pass"], passes["wear_depth_um"], "^-", label="deepest wear")
        right.plot(passes["pass"], passes["mean_wear_depth_um"], "v:", label="mean wear of the band |y| <= a")
    right.set_xlabel("pass")
    right.set_ylabel("um")
    for ax in (middle, right):
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # passes are whole numbers
    for ax in (left, middle, right):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    if strip:
        left.set_xlabel("x (mm), path y = 0, middle half of the track")
    fig.suptitle(title)
    save(fig, path)
