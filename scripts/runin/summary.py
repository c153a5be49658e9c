"""summary.json of a static contact scenario: final-state metrics, validation figures,
running-in verdicts and run times (CONTRACT.md)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from .histories import residual_rows


def relative(value: float, reference: float) -> float:
    return (value - reference) / reference


def running_in(history: pd.DataFrame, threshold: float = 0.01) -> dict:
    """Cycle at which each steady-state criterion is first met (the change from the previous
    cycle below `threshold` of the current value), or None.

    Criteria: residual depth after unloading, accumulated plastic strain (largest value).
    """
    residual = residual_rows(history)
    verdicts = {}
    for name, column in (("residual_depth_change", "residual_depth_um"),
                         ("plastic_strain_increment", "max_equivalent_plastic_strain")):
        values = residual[column].to_numpy()
        cycles = residual["pass"].to_numpy()
        verdict = None
        for i in range(1, len(values)):
            scale = max(abs(values[i]), 1e-300)
            if abs(values[i] - values[i - 1]) <= threshold * scale:
                verdict = int(cycles[i])
                break
        verdicts[name] = verdict
    return verdicts


def first_steady(x, y, threshold: float):
    """First x at which the relative rate of change |dy/dx| / |y| falls below `threshold`
    (per unit of x) and stays there, or None."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    rate = np.abs(np.gradient(y, x)) / np.maximum(np.abs(y), 1e-300)
    above = np.flatnonzero(rate >= threshold)
    if above.size == 0:
        return float(x[0])
    if above[-1] == len(x) - 1:
        return None
    return float(x[above[-1] + 1])


def binned_first_steady(x, y, threshold: float, bins: int = 20):
    """first_steady on the means of y over `bins` equal intervals of x: an FE history's
    contact size (and with it the mean pressure) moves in steps of one node, and a remesh
    shifts the pressure within one increment, so its raw rate of change is noise."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    index = np.minimum((x / x[-1] * bins).astype(int), bins - 1)
    kept = [b for b in range(bins) if (index == b).any()]
    return first_steady([x[index == b].mean() for b in kept], [y[index == b].mean() for b in kept], threshold)


def wear_runtime(timing_files: list[Path], own_seconds: float, increments: int) -> dict:
    """runtime_s of a wear run with the share of each part: FreeFEM, meshing, the Archard
    increments (wear update) and the rest (orchestration: Python start-up, file I/O)."""
    out = runtime(timing_files, own_seconds)
    out.setdefault("wear_update", 0.0)
    out["orchestration"] = (out["total"] - out["freefem"] - out["meshing"] - out["wear_update"]
                            - out.get("cross_check", 0.0))
    out["increments"] = increments
    out["per_increment"] = out["total"] / max(increments, 1)
    return out


def runtime(timing_files: list[Path], own_seconds: float) -> dict:
    """runtime_s: total wall time of the scenario's jobs, FreeFEM and meshing time, solves (and
    the wear-update time of wear loops, the time of an independent cross-check)."""
    total, freefem, meshing, solves, wear, check = own_seconds, 0.0, 0.0, 0, 0.0, 0.0
    for path in timing_files:
        t = json.loads(Path(path).read_text())
        total += t.get("job_s", 0.0)
        freefem += t.get("freefem", 0.0)
        meshing += t.get("meshing", 0.0)
        solves += t.get("solves", 0)
        wear += t.get("wear_update", 0.0)
        check += t.get("cross_check", 0.0)
    out = {"total": total, "freefem": freefem, "meshing": meshing, "solves": solves,
           "outside_freefem_share": 1.0 - freefem / total if total > 0 else math.nan}
    if wear:
        out["wear_update"] = wear
    if check:
        out["cross_check"] = check
    return out
