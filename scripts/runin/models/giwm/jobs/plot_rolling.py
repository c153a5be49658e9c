"""Snakemake job: plots of a rolling-sliding GIWM scenario."""
import json

import pandas as pd
from runin.models.giwm import plots

summary = json.loads(open(snakemake.input.summary).read())
plots.giwm_rolling(snakemake.output.wear, pd.read_csv(snakemake.input.history),
                   f"{summary['scenario']}: GIWM, rolling-sliding")
