"""Snakemake job: plots of an FE rolling-sliding wear scenario."""
import json

import pandas as pd
from runin import plotting
from runin.models.rolling_sliding import plots

summary = json.loads(open(snakemake.input.summary).read())
title = f"{summary['scenario']}: 3D FE rolling-sliding wear"
plots.fe_rolling_sliding(snakemake.output.wear, pd.read_csv(snakemake.input.history), summary, title)
plotting.pressure_maps(snakemake.output.maps, pd.read_csv(snakemake.input.pressure), title)
plotting.worn_profiles(snakemake.output.profiles, pd.read_csv(snakemake.input.profiles), title)
