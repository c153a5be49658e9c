"""Snakemake job: residual profiles and plastic strain per pass of a rolling_contact scenario."""
import json

import pandas as pd
from runin.models.rolling import plots

summary = json.loads(open(snakemake.input.summary).read())
plots.rolling(snakemake.output.plot, pd.read_csv(snakemake.input.profiles), summary,
              f"{summary['scenario']}: rolling, {len(summary['metrics']['passes'])} passes")
