#!/usr/bin/env python3
"""Wall time of every scenario of a results folder: total, FreeFEM, meshing, the share
outside FreeFEM, solves, DOFs and FreeFEM seconds per solve; written as CSV and printed.

Usage: .venv/bin/python benchmarks/scenario_timings.py [results] [out.csv]
"""
import json
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
from runin import histories  # noqa: E402


def dofs(folder: Path) -> int | None:
    """DOFs of the scenario's FreeFEM runs: the static solve, the rolling run, or the largest
    wear-block mesh."""
    work = folder / "work"
    runs = [work / "primary", work / "rolling", *sorted((work / "wear").glob("block_*/fe"))]
    found = [histories.read_info(run)["ndof"] for run in runs if (run / "info.txt").exists()]
    return max(found) if found else None


def main(results: Path, out: Path) -> pd.DataFrame:
    rows = []
    for path in sorted(results.glob("*/summary.json")):
        summary = json.loads(path.read_text())
        t = summary["runtime_s"]
        rows.append({"scenario": summary["scenario"], "total_s": t["total"], "freefem_s": t["freefem"],
                     "meshing_s": t["meshing"], "outside_freefem_share": t["outside_freefem_share"],
                     "solves": t["solves"], "dofs": dofs(path.parent),
                     "freefem_s_per_solve": t["freefem"] / t["solves"] if t["solves"] else None,
                     # wear loops: the Archard increments and the rest of the time outside FreeFEM
                     "increments": t.get("increments"), "wear_update_s": t.get("wear_update"),
                     "orchestration_s": t.get("orchestration"),
                     # rolling-sliding wear: the Tamaas loop beside the FE one (a solver, not overhead)
                     "cross_check_s": t.get("cross_check")})
    for path in sorted(results.glob("*/friction.json")):  # a sliding-wear scenario's friction solves
        friction = json.loads(path.read_text())
        rows.append({"scenario": f"{friction['scenario']} (friction solves)", "total_s": friction["job_s"],
                     "freefem_s": friction["freefem_s"], "meshing_s": None,
                     "outside_freefem_share": 1 - friction["freefem_s"] / friction["job_s"], "solves": 2,
                     "dofs": None, "freefem_s_per_solve": friction["freefem_s"] / 2})
    table = pd.DataFrame(rows)
    table.to_csv(out, index=False)
    with pd.option_context("display.width", 160, "display.precision", 3):
        print(table.to_string(index=False))
        print(f"\nsum: total {table['total_s'].sum():.1f} s, FreeFEM {table['freefem_s'].sum():.1f} s, "
              f"outside FreeFEM {1 - table['freefem_s'].sum() / table['total_s'].sum():.1%}")
    return table


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "results"),
         Path(sys.argv[2] if len(sys.argv) > 2 else "benchmarks/scenario_timings.csv"))
