"""Snakemake job: the shakedown study's runs (rolling_shakedown.py, one job per p0/k) gathered
into rolling_shakedown.csv (a row per ratio and pass) and rolling_shakedown_profiles.csv
(the depth profiles of the plastic shear strain and of the residual sigma_xx per pass), and
drawn in rolling_shakedown.png beside Melan's residual (runin.analytic.melan_line_residual).
A job of its own, so that a change to the figure redraws it without rolling the runs again."""
import numpy as np
import pandas as pd

from runin import analytic
from runin.shakedown import SHAKEDOWN, SHAKEDOWN_LIMIT
from runin.studies import gather


def plot(table: pd.DataFrame, profiles: pd.DataFrame, path: str) -> None:
    """Per p0/k: the change of the plastic shear strain profile per pass, and the last pass's
    depth profiles of the plastic shear strain and of the residual sigma_xx / k, beside
    Melan's best residual at the shakedown limit."""
    from runin.plotting import plt, save

    fig, (changes, shear, residual) = plt.subplots(1, 3, figsize=(13, 4.2))
    last = profiles[profiles["pass"] == profiles["pass"].max()]
    for ratio, group in table.groupby("p0_to_k"):
        label = f"p0 = {ratio:g} k"
        changes.semilogy(group["pass"], group["change_to_first_pass"].clip(lower=1e-6), "o-", label=label)
        mine = last[last["p0_to_k"] == ratio]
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
    for axes in (changes, shear, residual):
        axes.grid(alpha=0.3)
        axes.legend(fontsize=8)
    save(fig, path)


if __name__ == "__main__":  # the Snakemake job
    plot(*gather(snakemake.input, snakemake.output), snakemake.output.plot)
