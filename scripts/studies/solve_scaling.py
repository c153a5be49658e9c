"""Snakemake job: FreeFEM wall time per solve against DOFs for the 2D and 3D solvers, with
the fitted exponent of t ~ DOFs^n.

Solves each case of config/studies.yaml (the ch3_hertz_line contact, elastic, force control;
its plastic counterpart at omega* = 9, ch3_repeated_static, one cycle; the 3D sphere on
flat, val_sphere_on_flat_3d, elastic, and elastic-plastic at omega* = 4) at each of its
element sizes, one solve after the other; writes solve_scaling.csv (DOFs, FreeFEM time [s],
load steps, exponent) and its figure, solve_scaling.png.
"""
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from runin import histories
from runin.models.static_contact import solve as static_contact
from runin import scenario as scn
from runin.resolve import resolve
from runin.studies import ROOT


def solve(label: str, name: str, overrides: dict, n: int) -> dict:
    """One static solve of scenario `name` with `overrides` (dotted keys) on `n` elements per
    contact half width (radius): the row of case `label`."""
    raw = yaml.safe_load((ROOT / "config" / "scenarios" / f"{name}.yaml").read_text())
    for key, value in overrides.items():
        scn.put(raw, key, value)
    scn.put(raw, "mesh.elements_per_contact", n)
    raw.get("mesh", {}).pop("study", None)
    case, derived = resolve(name, raw)
    control, peak = static_contact.peak_load(case)
    with tempfile.TemporaryDirectory() as folder:
        timing = static_contact.solve(case, derived, Path(folder), control, peak)
        info = histories.read_info(Path(folder))
        steps = len(pd.read_csv(Path(folder) / "steps.tsv", sep="\t"))
    return {"case": label, "dimension": case["dimension"], "elements_per_contact": n, "dofs": info["ndof"],
            "freefem_s": timing["freefem"], "load_steps": steps}


def table(cases: dict) -> pd.DataFrame:
    """Every solve of `cases` (label -> scenario, overrides, elements), with each case's
    fitted exponent."""
    rows = [solve(label, spec["scenario"], spec.get("overrides", {}), n)
            for label, spec in cases.items() for n in spec["elements"]]
    found = pd.DataFrame(rows)
    for _, part in found.groupby("case"):
        found.loc[part.index, "fitted_exponent"] = np.polyfit(np.log(part["dofs"]), np.log(part["freefem_s"]), 1)[0]
    return found


def plot(found: pd.DataFrame, path: str) -> None:
    """FreeFEM time [s] against DOFs per case, log-log, into `path`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, part in found.groupby("case"):
        exponent = part["fitted_exponent"].iloc[0]
        ax.loglog(part["dofs"], part["freefem_s"], "o-", label=f"{label}: t ~ DOFs^{exponent:.2f}")
    ax.set_xlabel("degrees of freedom")
    ax.set_ylabel("FreeFEM wall time per solve (s)")
    ax.set_title("2D and 3D solvers: time per FreeFEM run vs DOFs")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path, dpi=130)


if __name__ == "__main__":  # the Snakemake job
    scaling = table(snakemake.params.cases)
    scaling.to_csv(snakemake.output.table, index=False)
    plot(scaling, snakemake.output.figure)
