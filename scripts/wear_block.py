"""Snakemake job: one block of a wear loop (mesh, FreeFEM, Archard increments): a sliding pin
(runin.sliding_wear) or a rough one (runin.rough_sliding_wear), a rolling-sliding body
(runin.rolling_sliding) or a rough one (runin.rough_rolling_sliding)."""
import json
from pathlib import Path

from runin import provenance, rolling_sliding, rough_rolling_sliding, rough_sliding_wear, sliding_wear
from runin import scenario as scn
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
k = int(snakemake.wildcards.block)
out = Path(snakemake.output.state).parent
previous = Path(snakemake.input.previous[0]).parent if k > 1 else None
if case["model"] != "rolling_sliding_wear":
    loop = rough_sliding_wear if scn.is_rough(case) else sliding_wear
else:
    loop = rough_rolling_sliding if scn.is_rough(case) else rolling_sliding
timing = loop.solve_block(case, derived, k, previous, out, Path(snakemake.log[0]))
timing["job_s"] = provenance.process_age()
Path(snakemake.output.timing).write_text(json.dumps(timing))
