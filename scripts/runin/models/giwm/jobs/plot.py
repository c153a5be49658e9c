"""Snakemake job: plots of a GIWM pin scenario."""
import json

import pandas as pd
from runin.models.giwm import plots

summary = json.loads(open(snakemake.input.summary).read())
plots.wear_history(snakemake.output.wear, pd.read_csv(snakemake.input.history), summary["metrics"]["running_in_end"],
                   f"{summary['scenario']}: global incremental wear model")
