"""Snakemake job: plot of the friction traction's effect on the fresh pin."""
import pandas as pd
from runin.models.sliding_wear import plots

plots.friction(snakemake.output[0], pd.read_csv(snakemake.input.lines), pd.read_csv(snakemake.input.table),
               f"{snakemake.wildcards.name}: fresh pin with and without friction")
