"""Snakemake job: plots of a static contact scenario."""
import pandas as pd
from runin import histories
from runin.models.static_contact import plots
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
history = pd.read_csv(snakemake.input.history)
out = snakemake.output
plots.pressure(out.pressure, pd.read_csv(snakemake.input.pressure), history, derived, f"{name}: contact pressure")
plots.history(out.history, history, f"{name}: load steps")
plots.profiles(out.profiles, pd.read_csv(snakemake.input.profiles), history, f"{name}: surface profiles")
depth = pd.read_csv(snakemake.input.depth)
line = case["dimension"] == "plane_strain"
size = float(histories.peak_rows(history).iloc[0][histories.size_column(case["dimension"])])
plots.stress_depth(out.stress_depth, depth, case["material"].get("yield_stress"), size,
                   f"{'b' if line else 'a'} (FE contact {'half width' if line else 'radius'} at full load, {size:.4g} mm)",
                   f"{name}: von Mises stress below the centre")
