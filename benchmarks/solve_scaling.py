#!/usr/bin/env python3
"""FreeFEM wall time per solve vs DOFs for the 2D and 3D solvers, with the fitted exponent.

Solves the ch3_hertz_line contact (elastic, force control), its plastic counterpart at
omega* = 9 (ch3_repeated_static, one cycle) and the 3D sphere on flat
(val_sphere_on_flat_3d, elastic, and elastic-plastic at omega* = 4) at several element
sizes; writes
benchmarks/solve_scaling.csv and .png.

Usage: .venv/bin/python benchmarks/solve_scaling.py
"""
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))

from runin import histories  # noqa: E402
from runin import scenario as scn  # noqa: E402
from runin import static_contact  # noqa: E402
from runin.resolve import resolve

# label -> (scenario, overrides, elements per contact half width)
CASES = {"elastic (ch3_hertz_line)": ("ch3_hertz_line", {}, (4, 8, 12, 24, 48)),
         "plastic (ch3_repeated_static, 1 cycle)": ("ch3_repeated_static", {"load.passes": 1,
                                                                             "solver.controls": ["displacement"]},
                                                    (4, 8, 12, 24)),
         "3D elastic (val_sphere_on_flat_3d)": ("val_sphere_on_flat_3d", {}, (4, 6, 9, 12, 16)),
         "3D plastic (sphere, omega* = 4, 3 load steps)": ("val_sphere_on_flat_3d", {
             "material.yield_stress": "500 MPa", "material.hardening": "none", "material.E": "200 GPa",
             "material.nu": 0.3, "geometry.radius": "1 mm", "load": {"interference_ratio": 4},
             "solver.load_steps": 3, "solver.unload_steps": 1}, (3, 4, 5, 6))}


def main() -> None:
    rows = []
    for label, (name, overrides, resolutions) in CASES.items():
        raw = yaml.safe_load((ROOT / "config" / "scenarios" / f"{name}.yaml").read_text())
        for key, value in overrides.items():
            scn.put(raw, key, value)
        for n in resolutions:
            scn.put(raw, "mesh.elements_per_contact", n)
            raw.get("mesh", {}).pop("study", None)
            case, derived = resolve(name, raw)
            control, peak = static_contact.peak_load(case)
            with tempfile.TemporaryDirectory() as folder:
                timing = static_contact.solve(case, derived, Path(folder), control, peak)
                info = histories.read_info(Path(folder))
                steps = len(pd.read_csv(Path(folder) / "steps.tsv", sep="\t"))
            rows.append({"case": label, "dimension": case["dimension"], "elements_per_contact": n, "dofs": info["ndof"],
                         "freefem_s": timing["freefem"], "load_steps": steps})
            print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    for label, part in table.groupby("case"):
        slope = np.polyfit(np.log(part["dofs"]), np.log(part["freefem_s"]), 1)[0]
        table.loc[part.index, "fitted_exponent"] = slope
    table.to_csv(ROOT / "benchmarks" / "solve_scaling.csv", index=False)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, part in table.groupby("case"):
        ax.loglog(part["dofs"], part["freefem_s"], "o-", label=f"{label}: t ~ DOFs^{part['fitted_exponent'].iloc[0]:.2f}")
    ax.set_xlabel("degrees of freedom")
    ax.set_ylabel("FreeFEM wall time per solve (s)")
    ax.set_title("2D and 3D solvers: time per FreeFEM run vs DOFs")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(ROOT / "benchmarks" / "solve_scaling.png", dpi=130)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
