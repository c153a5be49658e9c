"""Snakemake job: mesh and solve one static load program with FreeFEM.

role primary: the scenario's own control; secondary: the other control, driven to the
primary run's peak; study: the primary program at element size number `level` of mesh.study.
"""
import json
from pathlib import Path

from runin import provenance
from runin.models.static_contact import solve as static_contact
from runin.models.static_contact.mesh import study_sizes
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input[0])
role = snakemake.params.role
workdir = Path(snakemake.output[0])
control, peak = static_contact.peak_load(case)
size = None
if role == "secondary":
    other = [c for c in case["solver"]["controls"] if c != control]
    if not other:
        raise ValueError(f"scenario '{name}': solver.controls lists one control only")
    control, peak = other[0], static_contact.peak_of(Path(snakemake.input[1]), other[0])
elif role == "study":
    label, size = study_sizes(case, derived)[int(snakemake.wildcards.level)]
timing = static_contact.solve(case, derived, workdir, control, peak, contact_size=size, log=Path(snakemake.log[0]))
timing["role"] = role
if size is not None:
    timing.update(label=label, contact_size_mm=size)
timing["job_s"] = provenance.process_age()
(workdir / "timing.json").write_text(json.dumps(timing, indent=1))
