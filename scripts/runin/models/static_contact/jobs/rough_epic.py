"""Snakemake job: a rough static contact (Appendix B) on Tamaas' elastic-plastic volume solver
(runin.epic), the FE run's peer cross-check on the same heights, node spacing, load steps and
material: epic.csv (a row per load and unload step), epic_topography.csv (the permanent
sinking over the periodic cell, um) and its timing (with the cell's points and spacing)."""
import json
import time
from pathlib import Path

from runin import epic, provenance
from runin.models.static_contact.solve import rough_top
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
start = time.perf_counter()
spacing = case["mesh"]["contact_size"]
heights = epic.periodic_heights(*rough_top(case), spacing)
result = epic.indent(heights, spacing, case["geometry"]["radius"], case["load"]["normal_force"],
                     derived["body_modulus"], case["material"]["nu"], case["material"]["yield_stress"],
                     derived["hardening_tail_slope"], epic.LAYERS, epic.layer_depth(case),
                     case["solver"]["load_steps"], case["solver"]["unload_steps"])
result["steps"].to_csv(snakemake.output.table, index=False)
result["residual"].to_csv(snakemake.output.residual, index=False, float_format="%.6g")
Path(snakemake.output.timing).write_text(json.dumps({"cross_check": time.perf_counter() - start,
                                                     "job_s": provenance.process_age(),
                                                     "cells": heights.shape[0], "layers": epic.LAYERS,
                                                     "spacing_mm": spacing}))
