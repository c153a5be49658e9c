"""Snakemake job: histories, surface tables, fields and summary.json of a static scenario."""
import json
import shutil
from pathlib import Path

import pandas as pd
from runin import epic, histories, provenance, summary
from runin.histories import residual_rows
from runin.models.static_contact import rough, rough_indentation
from runin.models.static_contact.mesh import coulomb_friction
from runin.models.static_contact.metrics import static_metrics
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
runs = [Path(p) for p in snakemake.input.runs]
out = snakemake.output
x_max = 3.0 * case["mesh"]["zone_half_width"]

surfaces = histories.read_surfaces(runs[0])
history = histories.step_history(runs[0], case["dimension"], surfaces, current=case["kinematics"] == "finite_strain",
                                 friction=coulomb_friction(case) > 0.0)
profiles, pressure = histories.surface_tables(surfaces, history, x_max)
depth = histories.depth_lines(runs[0], history)
profiles.to_csv(out.profiles, index=False)
pressure.to_csv(out.pressure, index=False)
depth.to_csv(out.depth, index=False)

controls = [json.loads((run / "timing.json").read_text())["control"] for run in runs]
fields = Path(out.fields)
fields.mkdir(parents=True, exist_ok=True)
for run, prefix in zip(runs, controls):
    for vtu in sorted(run.glob("field_*.vtu")):
        shutil.copyfile(vtu, fields / f"{prefix}_{vtu.name.replace('field_', 'step_')}")

if rough_indentation(case):  # Appendix B: the real contact area per step, the contact and residual maps
    w = case["mesh"]["zone_half_width"]
    history["real_contact_area_mm2"] = rough.real_areas(runs[0], history, w, case["mesh"]["contact_size"])
    zone = rough.maps(runs[0], history, w)
history.to_csv(out.history, index=False)
metrics = static_metrics(case, derived, history)
timings = [Path(snakemake.input.resolved).parent / "work" / "timing_resolve.json"] + [run / "timing.json" for run in runs]
if rough_indentation(case):
    metrics.update(rough.rough_metrics(case, derived, history, zone))
    epic_steps, epic_residual, epic_timing = snakemake.input.epic  # the peer's (rule rough_epic)
    metrics.update(epic.cross_check_metrics(pd.read_csv(epic_steps), pd.read_csv(epic_residual)))
    timings.append(Path(epic_timing))
metrics["control"] = controls[0]
for run, control in zip(runs[1:], controls[1:]):
    other = histories.step_history(run, case["dimension"], current=case["kinematics"] == "finite_strain")
    r_other = float(residual_rows(other)["residual_depth_um"].iloc[-1])
    metrics[f"residual_depth_um_{control}_control"] = r_other
    metrics["control_residual_depth_difference"] = abs(r_other - metrics["residual_depth_um"]) / metrics["residual_depth_um"]
    metrics[f"residual_depth_per_cycle_um_{control}_control"] = [float(v) for v in residual_rows(other)["residual_depth_um"]]
verdicts = summary.running_in(history)
metrics["running_in"] = verdicts
metrics["running_in_criterion"] = "residual_depth_change"
metrics["running_in_end"] = verdicts["residual_depth_change"]
metrics["running_in_unit"] = "cycles"
document = {"scenario": name, "model": case["model"], "metrics": metrics,
            "reference": case.get("reference", {}),
            "runtime_s": summary.runtime(timings, provenance.process_age())}
Path(out.summary).write_text(json.dumps(document, indent=1))
