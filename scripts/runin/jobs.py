"""Snakemake jobs light enough to run inside the workflow's own process (a rule's `run:`
block): resolving a scenario and the closed-form GIWM models take 0.01-0.05 s, while a
`script:` job spent 1.9-2.5 s starting Python, Snakemake's script preamble and the imports
(measured on the quick fixture's 35 resolves and 27 GIWM cases)."""
from __future__ import annotations

import json
import time
from pathlib import Path

import yaml

from . import provenance
from . import scenario as scn


def write_resolved(name: str, case: dict, derived: dict, profile: str, path: Path) -> None:
    """results/<name>/resolved.yaml: the scenario `case` as the workflow resolved it (every
    default), its `derived` quantities and the versions; work/timing_resolve.json: the job's
    wall time [s]."""
    start = time.perf_counter()
    document = {"name": name, "profile": profile, "scenario": scn.dump(case),
                "derived": scn.dump_derived(case, derived), "versions": provenance.versions()}
    path = Path(path)
    path.write_text(yaml.safe_dump(document, sort_keys=False))
    (path.parent / "work").mkdir(exist_ok=True)
    (path.parent / "work" / "timing_resolve.json").write_text(
        json.dumps({"job_s": time.perf_counter() - start}))


def write_giwm(resolved: Path, history_path: Path, summary_path: Path) -> None:
    """history.csv and summary.json of a global incremental wear model: a sliding pin
    (giwm.history) or a rolling-sliding ball (giwm.rolling_history)."""
    from . import giwm, summary

    start = time.perf_counter()
    name, case, derived = scn.load_resolved(resolved)
    if case["model"] == "giwm_sliding":
        history = giwm.history(case, derived)
        metrics = summary.giwm_metrics(case, derived, history)
    else:
        history = giwm.rolling_history(case, derived)
        metrics = summary.giwm_rolling_metrics(case, derived, history)
    history.to_csv(history_path, index=False)
    timings = [Path(resolved).parent / "work" / "timing_resolve.json"]
    document = {"scenario": name, "model": case["model"], "metrics": metrics, "reference": case.get("reference", {}),
                "runtime_s": summary.runtime(timings, time.perf_counter() - start)}
    Path(summary_path).write_text(json.dumps(document, indent=1))
