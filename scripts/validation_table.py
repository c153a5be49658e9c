"""Snakemake job: the validation table of every scenario run and of the model checks (CSV and HTML)."""
import json
from pathlib import Path

import pandas as pd
from runin import validation

rows = []
for path in snakemake.input.summaries:
    summary = json.loads(Path(path).read_text())
    rows += validation.static_rows(summary["scenario"], summary["metrics"])
for path in snakemake.input.sweeps:
    rows += validation.sweep_rows(Path(path).parent.name, pd.read_csv(path))
tables = [pd.DataFrame(rows, columns=validation.COLUMNS)]
if snakemake.input.checks:  # full profile
    tables.append(pd.read_csv(snakemake.input.checks)[validation.COLUMNS])
table = pd.concat(tables, ignore_index=True)
table.to_csv(snakemake.output.table, index=False)
html = table.assign(error=table["error"].map(lambda e: "" if pd.isna(e) else f"{e:+.3%}"),
                    tolerance=table["tolerance"].map(lambda t: "" if pd.isna(t) else f"{t:.3g}"))
Path(snakemake.output.html).write_text(html.to_html(index=False, float_format="{:.6g}".format))
