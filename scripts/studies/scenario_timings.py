"""Snakemake job: the wall time of every scenario of a finished run: total, FreeFEM, meshing
[s], the share outside FreeFEM, solves, DOFs and FreeFEM seconds per solve (and for the wear
loops the increments, the wear update and orchestration time [s], for rolling-sliding wear
the Tamaas cross-check [s]); a sliding-wear scenario's friction solves in a row of their own.
Written as scenario_timings.csv of the results folder and printed."""
import json
from pathlib import Path

import pandas as pd

from runin import histories


def scenario_row(path: Path) -> dict:
    """The row of the scenario whose summary.json is `path`."""
    summary = json.loads(path.read_text())
    t = summary["runtime_s"]
    return {"scenario": summary["scenario"], "total_s": t["total"], "freefem_s": t["freefem"],
            "meshing_s": t["meshing"], "outside_freefem_share": t["outside_freefem_share"],
            "solves": t["solves"], "dofs": histories.scenario_dofs(path.parent),
            "freefem_s_per_solve": t["freefem"] / t["solves"] if t["solves"] else None,
            # wear loops: the Archard increments and the rest of the time outside FreeFEM
            "increments": t.get("increments"), "wear_update_s": t.get("wear_update"),
            "orchestration_s": t.get("orchestration"),
            # rolling-sliding wear: the Tamaas loop beside the FE one (a solver, not overhead)
            "cross_check_s": t.get("cross_check")}


def friction_row(path: Path) -> dict:
    """The row of a sliding-wear scenario's friction solves (its friction.json at `path`)."""
    friction = json.loads(path.read_text())
    return {"scenario": f"{friction['scenario']} (friction solves)", "total_s": friction["job_s"],
            "freefem_s": friction["freefem_s"], "meshing_s": None,
            "outside_freefem_share": 1 - friction["freefem_s"] / friction["job_s"], "solves": 2,
            "dofs": None, "freefem_s_per_solve": friction["freefem_s"] / 2}


def timings(summaries: list[str], frictions: list[str]) -> pd.DataFrame:
    """One row per scenario (sorted by folder), then one per set of friction solves."""
    return pd.DataFrame([scenario_row(p) for p in sorted(map(Path, summaries))]
                        + [friction_row(p) for p in sorted(map(Path, frictions))])


if __name__ == "__main__":  # the Snakemake job
    table = timings(snakemake.input.summaries, snakemake.input.frictions)
    table.to_csv(snakemake.output.table, index=False)
    with pd.option_context("display.width", 160, "display.precision", 3):
        print(table.to_string(index=False))
        print(f"\nsum: total {table['total_s'].sum():.1f} s, FreeFEM {table['freefem_s'].sum():.1f} s, "
              f"outside FreeFEM {1 - table['freefem_s'].sum() / table['total_s'].sum():.1%}")
