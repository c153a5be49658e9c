"""Snakemake job: the members of a rolling-sliding GIWM sweep side by side (thesis Fig. 5.2-5.7)."""
import json

import pandas as pd
from runin.models.giwm import plots

summaries = [json.loads(open(p).read()) for p in snakemake.input.summaries]
histories = [pd.read_csv(p) for p in snakemake.input.histories]
table = pd.DataFrame([{"scenario": s["scenario"], **{k: v for k, v in s["metrics"].items()
                                                      if not isinstance(v, (dict, list, str))}} for s in summaries])
table.to_csv(snakemake.output.table, index=False)
plots.giwm_sweep(snakemake.output.plot, histories, summaries, snakemake.params.reference,
                 f"{snakemake.wildcards.name}: GIWM, one parameter at a time")
