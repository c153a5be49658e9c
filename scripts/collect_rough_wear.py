"""Snakemake job: history, asperities, pressure, profiles, fields and summary of a rough wear
scenario (a rough rolling-sliding ball, runin.models.rough_rolling_sliding.loop, or a rough pin,
runin.models.rough_sliding_wear.loop) from its blocks and the Tamaas cross-check."""
import json
import shutil
from pathlib import Path

import pandas as pd
from runin import provenance, summary
from runin.models.rough_rolling_sliding import loop as rough_rolling_sliding
from runin.models.rough_rolling_sliding.metrics import rough_rolling_sliding_metrics
from runin.models.rough_sliding_wear import loop as rough_sliding_wear
from runin.models.rough_sliding_wear.metrics import rough_sliding_metrics
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
pin = case["model"] == "sliding_wear"
loop = rough_sliding_wear if pin else rough_rolling_sliding
metrics_of = rough_sliding_metrics if pin else rough_rolling_sliding_metrics
blocks = [Path(p).parent for p in snakemake.input.blocks]
bem_history, bem_asperities = pd.read_csv(snakemake.input.bem), pd.read_csv(snakemake.input.bem_asperities)
tables = loop.collect(blocks, bem_history)
for key in ("history", "asperities", "pressure", "profiles"):
    tables[key].to_csv(snakemake.output[key], index=False)
states = [json.loads((b / "state.json").read_text()) for b in blocks]
fields = Path(snakemake.output.fields)
fields.mkdir(parents=True, exist_ok=True)
for k, block in enumerate(blocks, start=1):  # the worn body at each block start
    shutil.copyfile(block / "fe" / "field_0001.vtu", fields / loop.field_name(k, states))
timings = [Path(snakemake.input.resolved).parent / "work" / "timing_resolve.json", Path(snakemake.input.bem_timing)]
timings += [b / "timing.json" for b in blocks]
metrics = metrics_of(case, derived, tables["history"], tables["asperities"], states, bem_history, bem_asperities)
document = {"scenario": name, "model": case["model"], "metrics": metrics, "reference": case.get("reference", {}),
            "runtime_s": summary.wear_runtime(timings, provenance.process_age(), len(tables["history"]) - 1)}
Path(snakemake.output.summary).write_text(json.dumps(document, indent=1))
