"""Snakemake job: the EHL line-contact reference solve of a lubricated scenario (FreeFEM)."""
import json
from pathlib import Path

from runin import provenance
from runin.models.lubrication import ehl
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
check_path = Path(snakemake.output.check)
film, check = ehl.solve(case, derived, check_path.parent / "ehl", Path(snakemake.log[0]))
film.to_csv(snakemake.output.film, index=False)
seconds = check.pop("freefem_s")
check_path.write_text(json.dumps(check, indent=1))
Path(snakemake.output.timing).write_text(json.dumps({"job_s": provenance.process_age(), "freefem": seconds,
                                                     "solves": 1}))
