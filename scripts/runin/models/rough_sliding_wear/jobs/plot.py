"""Snakemake job: plots of a rough pin's sliding wear scenario."""
import json

import pandas as pd
from runin import plotting
from runin.models.rough_sliding_wear import plots

summary = json.loads(open(snakemake.input.summary).read())
title = f"{summary['scenario']}: sliding wear of a rough pin"
plots.rough_sliding(snakemake.output.wear, pd.read_csv(snakemake.input.history), summary, title)
plots.pin_asperities(snakemake.output.asperities, pd.read_csv(snakemake.input.asperities),
                     pd.read_csv(snakemake.input.bem_asperities), title)
plotting.pressure_maps(snakemake.output.maps, pd.read_csv(snakemake.input.pressure), title,
                    state=("sliding_distance_m", "m"), motion="sliding", shared_scale=False)
plots.pin_profiles(snakemake.output.profiles, pd.read_csv(snakemake.input.profiles), title)
