"""Snakemake job: history, pressure, profiles, fields and summary of an FE rolling-sliding
wear scenario from its blocks and the Tamaas cross-check."""
import json
import shutil
from pathlib import Path

import pandas as pd
from runin import provenance, summary
from runin.models.rolling_sliding import loop as rolling_sliding
from runin.models.rolling_sliding.metrics import rolling_sliding_metrics
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
blocks = [Path(p).parent for p in snakemake.input.blocks]
bem_history = pd.read_csv(snakemake.input.bem)
tables = rolling_sliding.collect(case, derived, blocks, bem_history)
for key in ("history", "pressure", "profiles"):
    tables[key].to_csv(snakemake.output[key], index=False)
states = [json.loads((b / "state.json").read_text()) for b in blocks]
fields = Path(snakemake.output.fields)
fields.mkdir(parents=True, exist_ok=True)
for k, block in enumerate(blocks, start=1):  # the worn body at each block start
    start = 0 if k == 1 else states[k - 2]["revolutions"]
    shutil.copyfile(block / "fe" / "field_0001.vtu", fields / f"block_{k:02d}_rev_{start:06d}.vtu")
timings = [Path(snakemake.input.resolved).parent / "work" / "timing_resolve.json", Path(snakemake.input.bem_timing)]
timings += [b / "timing.json" for b in blocks]
metrics = rolling_sliding_metrics(case, derived, tables["history"], tables["remesh"], states, bem_history)
document = {"scenario": name, "model": case["model"], "metrics": metrics, "reference": case.get("reference", {}),
            "runtime_s": summary.wear_runtime(timings, provenance.process_age(), len(tables["history"]) - 1)}
Path(snakemake.output.summary).write_text(json.dumps(document, indent=1))
