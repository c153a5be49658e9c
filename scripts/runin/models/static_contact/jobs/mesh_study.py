"""Snakemake job: table and plot of the mesh study (p0 and b vs element size, against Hertz)."""
import json
from pathlib import Path

import pandas as pd
from runin import histories
from runin.models.static_contact import plots
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
size_col = histories.size_column(case["dimension"])
hertz_p0 = derived["hertz_max_pressure"]
hertz_b = derived["hertz_half_width" if case["dimension"] == "plane_strain" else "hertz_radius"]
rows = []
for level in snakemake.input.levels:
    level = Path(level)
    timing = json.loads((level / "timing.json").read_text())
    history = histories.step_history(level, case["dimension"], current=case["kinematics"] == "finite_strain")
    peak = histories.peak_rows(history).iloc[-1]
    rows.append({"label": timing["label"], "contact_size_mm": timing["contact_size_mm"],
                 "size_over_b": timing["contact_size_mm"] / hertz_b, "dofs": histories.read_info(level)["ndof"],
                 "max_pressure_MPa": peak["max_pressure_MPa"], size_col: peak[size_col],
                 "max_pressure_error": (peak["max_pressure_MPa"] - hertz_p0) / hertz_p0,
                 "contact_size_error": (peak[size_col] - hertz_b) / hertz_b,
                 "freefem_s": timing["freefem"], "meshing_s": timing["meshing"]})
table = pd.DataFrame(rows).sort_values("contact_size_mm", ascending=False)
table.to_csv(snakemake.output.table, index=False)
plots.mesh_study(snakemake.output.plot, table, f"{name}: mesh study against Hertz")
