"""Snakemake job: plots of an FE sliding wear scenario."""
import json

import pandas as pd
from runin.models.sliding_wear import plots
from runin.resolve import load_resolved

summary = json.loads(open(snakemake.input.summary).read())
history = pd.read_csv(snakemake.input.history)
_, _, derived = load_resolved(snakemake.input.resolved)
plots.fe_wear(snakemake.output.wear, history, summary, f"{summary['scenario']}: FE sliding wear")
plots.wear_pressure(snakemake.output.pressure, pd.read_csv(snakemake.input.pressure), history, derived,
                    f"{summary['scenario']}: contact pressure during wear")
