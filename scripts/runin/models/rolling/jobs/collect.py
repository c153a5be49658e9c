"""Snakemake job: history, residual profiles per pass and summary of a rolling_contact scenario."""
import json
import shutil
from pathlib import Path

from runin import provenance, summary
from runin.models.rolling import solve as rolling
from runin.models.rolling.metrics import rolling_metrics
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
history, profiles, per_pass = rolling.collect(case, derived, Path(snakemake.input.run))
history.to_csv(snakemake.output.history, index=False)
profiles.to_csv(snakemake.output.profiles, index=False)
fields = Path(snakemake.output.fields)  # each pass loaded (nearest the track middle) and after lift-off
fields.mkdir(parents=True, exist_ok=True)
for vtu in sorted(Path(snakemake.input.run).glob("field_*.vtu")):
    shutil.copyfile(vtu, fields / vtu.name.replace("field_", "step_"))
timings = [Path(snakemake.input.resolved).parent / "work" / "timing_resolve.json", snakemake.input.timing]
document = {"scenario": name, "model": case["model"], "metrics": rolling_metrics(case, derived, per_pass),
            "reference": case.get("reference", {}), "runtime_s": summary.runtime(timings, provenance.process_age())}
Path(snakemake.output.summary).write_text(json.dumps(document, indent=1))
