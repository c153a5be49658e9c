"""Snakemake job: every model check of runin.checks, as rows of the validation table, and
the job's wall and FreeFEM time."""
import json
import time
from pathlib import Path

import pandas as pd
from runin import checks, freefem
from runin.validation import COLUMNS

job_start = time.perf_counter()
rows, log = [], []
for name, check in checks.CHECKS.items():
    start = time.perf_counter()
    found = check(Path(snakemake.output.work) / name)
    log.append(f"{name}: {len(found)} rows, {time.perf_counter() - start:.1f} s")
    rows += [dict(row, check=name) for row in found]
pd.DataFrame(rows, columns=["check"] + COLUMNS).to_csv(snakemake.output.table, index=False)
Path(snakemake.log[0]).write_text("\n".join(log) + "\n")
spent = freefem.spent()
Path(snakemake.output.runtime).write_text(json.dumps(
    {"total": time.perf_counter() - job_start, "freefem": spent["seconds"], "solves": spent["runs"]}, indent=1))
