"""Line plots (matplotlib) of every model's results, from the CSVs only."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from .analytic import kogut_etsion_force_ratio  # noqa: E402
from .histories import force_column, peak_rows, residual_rows, size_column  # noqa: E402
from .rolling import shown_passes  # noqa: E402


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def _finish(fig, ax, path, xlabel: str, ylabel: str, title: str, grid_which: str = "major") -> None:
    """Axis labels, title, legend and grid of a single-axes plot, then save it."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which=grid_which)
    _save(fig, path)


def _finish_grid(fig, axes, path, xlabel: str, title: str, end, criterion: str, unit: str) -> None:
    """Grid, legends and x labels of a 2 x 2 history figure, the running-in end dotted, then save."""
    for ax in axes.flat:
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        if end:
            ax.axvline(end, color="grey", ls=":", lw=1)
    for ax in axes[1]:
        ax.set_xlabel(xlabel)
    fig.suptitle(title + ("" if not end else f"\n(dotted: running-in end by {criterion}, {end:.3g} {unit})"))
    _save(fig, path)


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
    _finish(fig, ax, path, "distance from the contact centre x (mm)", "contact pressure p (MPa)", title)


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
    _save(fig, path)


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
    _finish(fig, ax, path, "x (mm)", "surface height z (um)", title + "\n(dashed: at full load)")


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
    _save(fig, path)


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
    _finish(fig, ax, path, "element size at the contact / Hertz half width b", "|error| vs Hertz (%)", title, "both")


def force_interference(path, table: pd.DataFrame, title: str) -> None:
    """FE force vs interference ratio against the Kogut-Etsion fit."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    w = np.geomspace(1.0, table["interference_ratio"].max(), 100)
    ax.loglog(w, [kogut_etsion_force_ratio(v) for v in w], "k--", label="Kogut & Etsion (2002)")
    ax.loglog(w, w**1.5, "k:", lw=0.8, label="Hertz")
    ax.loglog(table["interference_ratio"], table["force_ratio"], "o", label="FE")
    _finish(fig, ax, path, "interference ratio omega / omega_c", "contact force P / P_c", title, "both")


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
    _save(fig, path)


def load_sharing(path, history: pd.DataFrame, summary: dict, title: str) -> None:
    """Lubricated running-in: load shares, Ra, film thickness and wear vs time (log axis from
    the first step; the fresh-surface values at t = 0 given in the legends); the thesis'
    initial asperity share (Fig. 5.24) and the running-in end dotted."""
    metrics, reference = summary["metrics"], summary.get("reference", {})
    h = history.iloc[1:]
    t = h["time_s"]
    first = history.iloc[0]
    fig, axes = plt.subplots(2, 2, figsize=(8.6, 6.0), sharex=True)
    ax = axes[0, 0]
    ax.plot(t, 100 * h["asperity_load_fraction"], lw=1.5,
            label=f"asperities (t = 0: {100 * first['asperity_load_fraction']:.1f} %)")
    ax.plot(t, 100 * h["film_load_fraction"], lw=1.5, label=f"film (t = 0: {100 * first['film_load_fraction']:.1f} %)")
    if "thesis_initial_asperity_load_fraction" in reference:
        ax.axhline(100 * reference["thesis_initial_asperity_load_fraction"], color="k", ls="--", lw=1,
                   label="thesis, asperities at start (Fig. 5.24)")
    ax.set_ylabel("share of the normal load (%)")
    series = ((axes[0, 1], [("Ra_um", "Ra"), ("Rq_um", "Rq")], "composite roughness (um)"),
              (axes[1, 0], [("film_thickness_um", "central film h_c")], "film thickness (um)"),
              (axes[1, 1], [("wear_depth_um", "wear, deepest summit"), ("flattening_um", "plastic flattening"),
                            ("worn_layer_um", "worn volume / area")], "height lost (um)"))
    for ax, columns, label in series:
        for column, name in columns:
            ax.plot(t, h[column], lw=1.5, label=f"{name} (t = 0: {first[column]:.3g})")
        ax.set_ylabel(label)
    for ax in axes.flat:
        ax.set_xscale("log")
    _finish_grid(fig, axes, path, "time t (s)", title, metrics.get("running_in_end"), "Ra change", "s")


def ehl_film(path, film: pd.DataFrame, metrics: dict, title: str) -> None:
    """Converged pressure and film thickness of the EHL reference solve, with the Hertz
    pressure of the dry contact and the central film thickness of the formula."""
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.6, 5.6), sharex=True)
    top.plot(film["x_mm"], film["p_MPa"], lw=1.5, label="EHL pressure (FreeFEM)")
    a = metrics["hertz_half_width_mm"]
    x = np.linspace(-a, a, 201)
    top.plot(x, metrics["hertz_max_pressure_MPa"] * np.sqrt(1 - (x / a) ** 2), "k--", lw=1, label="Hertz, dry")
    top.set_ylabel("pressure p (MPa)")
    bottom.plot(film["x_mm"], film["h_um"], lw=1.5, label="film h (FreeFEM)")
    bottom.axhline(metrics["formula_central_film_thickness_um"], color="k", ls="--", lw=1,
                   label=f"Pan & Hamrock h_c = {metrics['formula_central_film_thickness_um']:.3f} um")
    bottom.axhline(metrics["ehl_central_film_thickness_um"], color="C1", ls=":", lw=1,
                   label=f"FreeFEM h_c = {metrics['ehl_central_film_thickness_um']:.3f} um")
    bottom.set_ylim(0, 3 * metrics["ehl_central_film_thickness_um"])
    bottom.set_ylabel("film thickness h (um)")
    bottom.set_xlabel("x (mm), entrainment from left to right")
    for ax in (top, bottom):
        ax.set_xlim(-5 * a, 2 * a)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    top.set_title(title)
    _save(fig, path)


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
    _finish_grid(fig, axes, path, "sliding distance s (m)", title, end, "mean-pressure change", "m")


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
    _finish(fig, ax, path, "radius r (mm)", "contact pressure p (MPa)", title, grid_which="both")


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
    _save(fig, path)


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
    _save(fig, path)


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
    _save(fig, path)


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
    _save(fig, path)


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
    _save(fig, path)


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
    _save(fig, path)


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
    _finish_grid(fig, axes, path, "revolutions of the rough ball", title, metrics["running_in_end"],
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
    _save(fig, path)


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
    _save(fig, path)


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
    _finish_grid(fig, axes, path, "sliding distance (m)", title, metrics["running_in_end"],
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
    _save(fig, path)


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
    _save(fig, path)
