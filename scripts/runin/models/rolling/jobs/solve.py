"""Snakemake job: roll every pass of a rolling_contact scenario (one FreeFEM run)."""
import json
from pathlib import Path

from runin import provenance
from runin.models.rolling import solve as rolling
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
timing = rolling.solve(case, derived, Path(snakemake.output.run), Path(snakemake.log[0]))
timing["job_s"] = provenance.process_age()
Path(snakemake.output.timing).write_text(json.dumps(timing))
