"""Snakemake job: the shakedown study's runs (rolling_shakedown.py, one job per run) gathered
into rolling_shakedown.csv (a row per ratio and pass) and rolling_shakedown_profiles.csv
(the depth profiles of the plastic shear strain and of the residual sigma_xx per pass), and
drawn in rolling_shakedown.png beside Melan's residual (runin.analytic.melan_line_residual)
and on Johnson's shakedown map.
A job of its own, so that a change to the figure redraws it without rolling the runs again."""
import numpy as np
import pandas as pd

from runin import analytic
from runin.shakedown import SHAKEDOWN, SHAKEDOWN_LIMIT, SURFACE_TRACTION
from runin.studies import gather


def plot(table: pd.DataFrame, profiles: pd.DataFrame, path: str) -> None:
    """Per run (p0/k, traction Q/P): the change of the plastic shear strain profile per pass,
    and the last pass's depth profiles of the plastic shear strain and of the residual
    sigma_xx / k beside Melan's best residual at the frictionless limit; and the runs on
    Johnson's shakedown map (map_panel)."""
    from runin.plotting import plt, save

    fig, (changes, shear, residual, chart) = plt.subplots(1, 4, figsize=(17, 4.2))
    keys = ["p0_to_k", "traction_coefficient"]
    last = profiles[profiles["pass"] == profiles.groupby(keys)["pass"].transform("max")]
    for (ratio, traction), group in table.groupby(keys):
        label = f"p0 = {ratio:g} k" + (f", Q/P = {traction:g}" if traction else "")
        changes.semilogy(group["pass"], group["change_to_first_pass"].clip(lower=1e-6), "o-", label=label)
        mine = last[(last["p0_to_k"] == ratio) & (last["traction_coefficient"] == traction)]
        shear.plot(mine["plastic_shear_strain"], mine["depth_to_a"], label=label)
        residual.plot(mine["sigma_xx_MPa"] / (group["p0_MPa"].iloc[0] / ratio), mine["depth_to_a"], label=label)
    depths = np.linspace(0.05, 1.5, 30)
    melan = [SHAKEDOWN_LIMIT * analytic.melan_line_residual(z)[0] for z in depths]
    residual.plot(melan, depths, "k--", lw=1, label="Melan, best at p0 = 4 k")
    changes.axhline(SHAKEDOWN, color="0.5", ls=":", lw=1)
    changes.set(xlabel="pass", ylabel="rms change of the 2 eps_xy^p profile / pass 1",
                title=f"per pass (floor 1e-6); dotted: shakedown below {SHAKEDOWN:g}")
    changes.xaxis.get_major_locator().set_params(integer=True)
    shear.ticklabel_format(axis="x", style="sci", scilimits=(-2, 2))
    shear.axhline(0.5, color="0.5", ls=":", lw=1)
    shear.set(xlabel="plastic shear strain 2 eps_xy^p after the last pass", ylabel="depth z / a",
              title="dotted: z = 0.5 a, largest |tau_xz| of Hertz")
    residual.set(xlabel="residual sigma_xx / k after the last pass", ylabel="depth z / a")
    for axes in (shear, residual):
        axes.invert_yaxis()
    map_panel(chart, table)
    for axes in (changes, shear, residual, chart):
        axes.grid(alpha=0.3)
        axes.legend(fontsize=8)
    save(fig, path)


def map_panel(axes, table: pd.DataFrame) -> None:
    """Johnson's shakedown map of line rolling (Contact Mechanics, 1985, section 9.4): the
    frictionless limit 4.0 k and the surface branch k / mu from SURFACE_TRACTION on, with each
    run at its p0 / k and traction coefficient, marked by the verdict found."""
    mu = np.linspace(SURFACE_TRACTION, 0.7, 50)
    axes.plot(mu, 1.0 / mu, "k-", lw=1, label="surface limit p0 = k / mu")
    axes.plot([0.0], [SHAKEDOWN_LIMIT], "ks", label="frictionless limit 4.0 k")
    runs = table.groupby(["p0_to_k", "traction_coefficient"])["found"].last().reset_index()
    for found, marker in (("shakedown", "o"), ("decaying", "^"), ("ratchet", "x")):
        chosen = runs[runs["found"] == found]
        axes.plot(chosen["traction_coefficient"], chosen["p0_to_k"], marker, ms=8, ls="none", label=f"run: {found}")
    axes.set(xlabel="traction coefficient Q / P", ylabel="p0 / k", xlim=(-0.02, 0.72), ylim=(0.0, 6.0),
             title="shakedown map (runs by the verdict found)")


if __name__ == "__main__":  # the Snakemake job
    plot(*gather(snakemake.input, snakemake.output), snakemake.output.plot)
