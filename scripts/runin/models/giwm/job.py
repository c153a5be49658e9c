"""The job of a global incremental wear model, light enough to run inside the workflow's own
process (a rule's `run:` block: 0.01-0.05 s, where a `script:` job spends about 2 s starting
Python and importing): history.csv and summary.json from resolved.yaml."""
from __future__ import annotations

import json
import time
from pathlib import Path

from ...resolve import load_resolved
from ...summary import runtime
from . import model as giwm
from .metrics import giwm_metrics, giwm_rolling_metrics


def write(resolved: Path, history_path: Path, summary_path: Path) -> None:
    """history.csv and summary.json of a global incremental wear model: a sliding pin
    (giwm.history) or a rolling-sliding ball (giwm.rolling_history)."""
    start = time.perf_counter()
    name, case, derived = load_resolved(resolved)
    if case["model"] == "giwm_sliding":
        history = giwm.history(case, derived)
        metrics = giwm_metrics(case, derived, history)
    else:
        history = giwm.rolling_history(case, derived)
        metrics = giwm_rolling_metrics(case, derived, history)
    history.to_csv(history_path, index=False)
    timings = [Path(resolved).parent / "work" / "timing_resolve.json"]
    document = {"scenario": name, "model": case["model"], "metrics": metrics, "reference": case.get("reference", {}),
                "runtime_s": runtime(timings, time.perf_counter() - start)}
    Path(summary_path).write_text(json.dumps(document, indent=1))
