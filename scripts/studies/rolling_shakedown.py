"""Snakemake jobs of the shakedown study: shakedown and ratcheting of line rolling on an
elastic-perfectly plastic half plane, frictionless and tractive, against the literature.

A rigid cylinder (ch3_rolling_smooth's radius and block depth) rolls under force control
`passes` times over a block of the study's `material` (no hardening), at a Hertz peak
pressure p0 = ratio x k for each ratio of `load_ratios`, with k = sigma_Y / sqrt(3) the
yield stress in shear of von Mises. The force per length follows from Hertz,
F' = pi R p0^2 / E* and the half width a = 2 R p0 / E* (Johnson, Contact Mechanics, 1985,
eq. 4.43-4.44, runin.analytic.hertz_line). Mesh: `elements` per a; steps of `step_fraction` a
over a lead-in of `lead_in_half_widths` a and a track of `track_half_widths` a.

What the literature says, and what each run reports to compare with it:
- Johnson (1985, section 9.4; Johnson & Jefferis 1963): the shakedown limit of frictionless
  line rolling of an elastic-perfectly plastic body is p0 = 4.0 k, set by the reversing
  orthogonal shear stress tau_xz, whose largest value 0.25 p0 lies at z = 0.5 a. Below it
  the per-pass plastic strain increment falls to zero; above it it does not.
- Bhargava, Hahn & Rubin (J. Appl. Mech. 52, 1985, part 2): shakedown at p0/k = 3.5,
  a steady forward ratchet of the plastic shear strain per pass at 4.35 and 5.0, whose
  peak is five times the estimate of Merwin & Johnson (1963).
Per pass (from the lift-off field, over the middle half of the track, in depth bins of
`bin_fraction` a): the plastic shear strain gamma^p = 2 eps_xy^p and its largest depth
mean with its depth z/a, that peak's increment over the pass, the largest increment of the
accumulated plastic strain (rolling.collect), the plastic depth, and the residual sigma_xx.
The tractive runs (the study's `traction` block; rule rolling_shakedown_traction_row) hold a
tangential force Q = traction_ratio x P with Coulomb `friction` on every rolling step
(tractive rolling, docs/method.md), on the block's own mesh and track; Johnson's map puts
their limit at p0 = k / (Q/P) where the surface yields first (runin.shakedown.limit).
This job (rule rolling_shakedown_row) rolls one ratio; rule rolling_shakedown
(rolling_shakedown_report.py) gathers the ratios. The verdict per pass: runin.shakedown.
Units: mm, N/mm, MPa; depths in a.
"""

import time
from pathlib import Path

import numpy as np
import pandas as pd

from runin import analytic, histories
from runin.models.rolling import solve as rolling
from runin.models.rolling.plastic_depth import element_fields
from runin.shakedown import expected, verdict
from runin.studies import line_rolling_case

#: The depth of the profiles [a]: the plastic zone of p0 = 5 k reaches about 2 a.
PROFILE_DEPTH = 2.0


def depth_profiles(vtu: Path, window: tuple[float, float], a: float, bin_fraction: float) -> pd.DataFrame:
    """Area-weighted means of the plastic shear strain and of sigma_xx [MPa] over the cells
    whose centroid lies in the x window [mm], in depth bins of bin_fraction a below the
    surface y = 0 down to PROFILE_DEPTH a: columns depth_to_a (the bin's middle), plastic_shear_strain, sigma_xx_MPa."""
    centroids, area, cells = element_fields(vtu, ("plastic_shear_strain", "sigma_xx"))
    x, depth = centroids[:, 0], -centroids[:, 1] / a
    inside = (x >= window[0]) & (x <= window[1]) & (depth < PROFILE_DEPTH)
    bins = np.floor(depth[inside] / bin_fraction).astype(int)
    weight = np.bincount(bins, area[inside])
    filled = weight > 0
    mean = {name: np.bincount(bins, area[inside] * values[inside])[filled] / weight[filled]
            for name, values in cells.items()}
    return pd.DataFrame({"depth_to_a": (np.flatnonzero(filled) + 0.5) * bin_fraction,
                         "plastic_shear_strain": mean["plastic_shear_strain"], "sigma_xx_MPa": mean["sigma_xx"]})


def surface_shift(folder: Path, steps: list[int], window: tuple[float, float]) -> list[float]:
    """Per pass, the mean change of the surface nodes' displacement along x over the window
    [um] from one lift-off to the next (the first from the fresh block): the forward flow."""
    shifts, previous = [], 0.0
    for step in steps:
        nodes = histories.read_surface(folder / f"surface_{step:04d}.txt")
        ux = nodes["ux_mm"][(nodes["x_mm"] >= window[0]) & (nodes["x_mm"] <= window[1])].mean()
        shifts.append(1e3 * (ux - previous))
        previous = ux
    return shifts


def roll(settings: dict, ratio: float, folder: Path, traction: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Roll the run at p0 = ratio k in `folder` (with the study's traction block where
    `traction`): its rows (one per pass) and depth profiles."""
    case, derived, hertz = line_rolling_case(settings, ratio, settings["traction"] if traction else None)
    coefficient = case["load"].get("traction_ratio", 0.0)
    start = time.perf_counter()
    rolling.solve(case, derived, folder, folder / "freefem.log")
    wall = time.perf_counter() - start
    _, _, metrics = rolling.collect(case, derived, folder)
    steps = pd.read_csv(folder / "steps.tsv", sep="\t")
    lift_offs = steps.loc[steps["control"] == rolling.Control.LIFT_OFF, "step"].astype(int).tolist()
    x0, x1, _ = rolling.track(case, derived)
    window = (x0 + 0.25 * (x1 - x0), x1 - 0.25 * (x1 - x0))
    a, p0 = hertz["half_width_mm"], hertz["p0_MPa"]
    profiles = [depth_profiles(folder / f"field_{step:04d}.vtu", window, a, settings["bin_fraction"])
                for step in lift_offs]
    gamma = np.array([profile["plastic_shear_strain"].to_numpy() for profile in profiles])
    changes = np.sqrt(np.mean(np.diff(gamma, axis=0, prepend=0.0) ** 2, axis=1))
    residual_at_half = [float(np.interp(0.5, profile["depth_to_a"], profile["sigma_xx_MPa"])) / p0
                        for profile in profiles]
    table = pd.DataFrame({
        "p0_to_k": ratio, "traction_coefficient": coefficient, "friction": case.get("friction", 0.0),
        "pass": [record["pass"] for record in metrics["passes"]], **hertz,
        "shear_profile_change_rms": changes, "change_to_first_pass": changes / changes[0],
        "change_to_previous_pass": changes / np.append(np.nan, changes[:-1]),
        "surface_shift_um": surface_shift(folder, lift_offs, window),
        "plastic_depth_um": [record["plastic_depth_um"] for record in metrics["passes"]],
        "residual_sigma_xx_at_half_a_to_p0": residual_at_half,
        "melan_sigma_xx_at_half_a_to_p0": analytic.melan_line_residual(0.5)[0],
        "expected": expected(ratio, coefficient), "found": verdict(list(changes)), "dofs": metrics["dofs"],
        "wall_s": wall})
    return table, pd.concat([profile.assign(p0_to_k=ratio, traction_coefficient=coefficient, **{"pass": n + 1})
                             for n, profile in enumerate(profiles)], ignore_index=True)


if __name__ == "__main__":  # the Snakemake job
    found, along = roll(dict(snakemake.params.study), float(snakemake.params.ratio), Path(snakemake.output.run),
                        bool(snakemake.params.traction))
    found.to_csv(snakemake.output.row, index=False)
    along.to_csv(snakemake.output.profile, index=False, float_format="%.6g")
