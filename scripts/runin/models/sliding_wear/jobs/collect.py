"""Snakemake job: history, pressure, profiles and summary of a sliding wear scenario from its blocks."""
import json
from pathlib import Path

from runin import provenance, summary
from runin.models.sliding_wear import loop as sliding_wear
from runin.models.sliding_wear.metrics import wear_metrics
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
blocks = [Path(p).parent for p in snakemake.input.blocks]
tables = sliding_wear.collect(case, derived, blocks)
friction_effect = json.loads(Path(snakemake.input.friction[0]).read_text()) if snakemake.input.friction else None
for key in ("history", "pressure", "profiles"):
    tables[key].to_csv(snakemake.output[key], index=False)
timings = [Path(snakemake.input.resolved).parent / "work" / "timing_resolve.json"] + [b / "timing.json" for b in blocks]
document = {"scenario": name, "model": case["model"],
            "metrics": wear_metrics(case, derived, tables["history"], tables["remesh"], friction_effect),
            "reference": case.get("reference", {}),
            "runtime_s": summary.wear_runtime(timings, provenance.process_age(), len(tables["history"]) - 1)}
Path(snakemake.output.summary).write_text(json.dumps(document, indent=1))
