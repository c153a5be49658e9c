"""Snakemake job: one block of a wear loop (mesh, FreeFEM, Archard increments), run by the
module of the scenario's family that params.loop names (its package's BLOCK_MODULE)."""
import importlib
import json
from pathlib import Path

from runin import provenance
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
loop = importlib.import_module(snakemake.params.loop)
k = int(snakemake.wildcards.block)
out = Path(snakemake.output.state).parent
previous = Path(snakemake.input.previous[0]).parent if k > 1 else None
timing = loop.solve_block(case, derived, k, previous, out, Path(snakemake.log[0]))
timing["job_s"] = provenance.process_age()
Path(snakemake.output.timing).write_text(json.dumps(timing))
