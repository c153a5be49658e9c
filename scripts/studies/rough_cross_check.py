"""Snakemake job: the rough static contacts of a finished run (Appendix B) beside their Tamaas
EPIC cross-check (rule rough_epic, runin.epic), one row per scenario: the profile and node
spacing [um], the real contact area at full load [mm^2] and the largest permanent sinking
after the lift-off [um] of both solvers with their relative differences (EPIC / FE - 1), the
periodic cell's points, and the FE solve's and the cross-check's wall times [s]. Written as
rough_cross_check.csv of the results folder."""
import json
from pathlib import Path

import pandas as pd

from runin.resolve import load_profile


def row(summary_path: Path) -> dict:
    """The row of the scenario whose summary.json is `summary_path`."""
    folder = summary_path.parent
    summary = json.loads(summary_path.read_text())
    metrics, runtime = summary["metrics"], summary["runtime_s"]
    epic = json.loads((folder / "work" / "timing_epic.json").read_text())
    fe_area, epic_area = metrics["real_contact_area_mm2"], metrics["epic_real_contact_area_mm2"]
    fe_sinking, epic_sinking = metrics["max_sinking_um"], metrics["epic_max_sinking_um"]
    return {"scenario": summary["scenario"],
            "profile": load_profile(folder / "resolved.yaml"),
            "node_spacing_um": 1e3 * epic["spacing_mm"], "cells": epic["cells"], "layers": epic["layers"],
            "fe_real_contact_area_mm2": fe_area, "epic_real_contact_area_mm2": epic_area,
            "area_difference": epic_area / fe_area - 1.0,
            "fe_max_sinking_um": fe_sinking, "epic_max_sinking_um": epic_sinking,
            "sinking_difference": epic_sinking / fe_sinking - 1.0,
            "freefem_s": runtime["freefem"], "cross_check_s": runtime["cross_check"]}


if __name__ == "__main__":  # the Snakemake job
    pd.DataFrame([row(Path(path)) for path in snakemake.input.summaries]).to_csv(snakemake.output.table, index=False)
