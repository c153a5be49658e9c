"""Snakemake job: the friction traction's effect on the fresh pin of a sliding wear scenario
(3D solves with and without it)."""
import json
from pathlib import Path

from runin import provenance
from runin.models.sliding_wear import friction
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
table, summary, lines = friction.effect(case, Path(snakemake.output.work), snakemake.params.profile)
table.to_csv(snakemake.output.table, index=False)
lines.to_csv(snakemake.output.lines, index=False)
summary["job_s"] = provenance.process_age()
Path(snakemake.output.summary).write_text(json.dumps({"scenario": name, **summary}, indent=1))
