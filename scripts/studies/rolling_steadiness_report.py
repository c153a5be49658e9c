"""Snakemake job: the steadiness study's runs (rolling_steadiness.py, one job each) gathered
into rolling_steadiness.csv and rolling_steadiness_profiles.csv, and drawn in
rolling_steadiness.png. A job of its own, so that a change to the figure redraws it without
rolling the runs again."""
import pandas as pd

from runin.studies import gather


def plot(table: pd.DataFrame, profiles: pd.DataFrame, path: str) -> None:
    """The residual sinking after the pass, the plastic depth and the force along the rolled
    path, per run, with the track's middle half marked."""
    from runin.plotting import plt, save

    fig, (sink, plastic, force) = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for run, group in profiles.groupby("run", sort=False):
        for axes, quantity in ((sink, "residual_sinking_um"), (plastic, "plastic_depth_um"),
                               (force, "force_N_per_mm")):
            line = group[group["quantity"] == quantity].sort_values("x_mm")
            axes.plot(line["x_mm"], line["value"], lw=1.0, label=run.replace("_", " "))
    track = float(table["track_mm"].min())
    for axes in (sink, plastic, force):
        axes.axvspan(-0.25 * track, 0.25 * track, color="0.9", zorder=0)
        axes.grid(alpha=0.3)
    sink.set(ylabel="residual sinking after the pass (um)",
             title=f"one pass at omega* = {table['interference_ratio'].iloc[0]:g}; grey: the middle half of the "
                   f"{track:g} mm track")
    plastic.set(ylabel="plastic depth (um)")
    force.set(xlabel="x from the track middle (mm)", ylabel="contact force (N/mm)")
    sink.legend(fontsize=8)
    save(fig, path)


if __name__ == "__main__":  # the Snakemake job
    plot(*gather(snakemake.input, snakemake.output), snakemake.output.plot)
