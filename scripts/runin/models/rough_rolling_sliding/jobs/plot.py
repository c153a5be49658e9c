"""Snakemake job: plots of a rough rolling-sliding wear scenario."""
import json

import pandas as pd
from runin import plotting
from runin.models.rough_rolling_sliding import plots
from runin.resolve import load_resolved

summary = json.loads(open(snakemake.input.summary).read())
title = f"{summary['scenario']}: rolling-sliding wear of a rough ball"
plots.rough_rolling_sliding(snakemake.output.wear, pd.read_csv(snakemake.input.history), summary, title)
plots.asperity_histories(snakemake.output.asperities, pd.read_csv(snakemake.input.asperities),
                         pd.read_csv(snakemake.input.bem_asperities), summary, title)
_, case, _ = load_resolved(snakemake.input.resolved)
pitch = case["roughness"]["pitch"]
plotting.pressure_maps(snakemake.output.maps, pd.read_csv(snakemake.input.pressure), title,
                    labels={"1": (0.0, 0.0), "2": (-pitch, 0.0), "3": (pitch, 0.0), "4 (5 mirrored)": (0.0, pitch)})
plots.worn_asperities(snakemake.output.profiles, pd.read_csv(snakemake.input.profiles), case["roughness"]["pitch"],
                      title)
