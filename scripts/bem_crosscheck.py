"""Snakemake job: a wear loop on Tamaas' boundary elements (runin.bem), the FE loop's
independent cross-check: bem.csv (history), bem_pressure.csv (maps), timing; for a rough
ball (runin.models.rough_rolling_sliding.loop) or a rough pin (runin.models.rough_sliding_wear.loop) also
bem_asperities.csv."""
import json
import time
from pathlib import Path

from runin import bem, provenance
from runin import scenario as scn
from runin.models.rolling_sliding import loop as rolling_sliding
from runin.resolve import load_resolved

name, case, derived = load_resolved(snakemake.input.resolved)
start = time.perf_counter()
if scn.is_rough(case):
    run = bem.rough_pin_run if case["model"] == "sliding_wear" else bem.rough_run
    history, asperities, maps = run(case, derived)
    asperities.to_csv(snakemake.output.asperities, index=False)
else:
    R_x, R_y = rolling_sliding.radii(case)
    _, cap, longest = rolling_sliding.control_of(case)  # the FE's bounds
    history, maps = bem.run(case["load"]["normal_force"], R_x, R_y, derived["contact_modulus"],
                            (derived["hertz_semi_axis_x"], derived["hertz_semi_axis_y"]),
                            case["wear"]["specific_wear_rate"], derived["slip"], int(case["motion"]["revolutions"]),
                            derived["hertz_approach"], cap, stations=rolling_sliding.block_edges(case), longest=longest)
history.to_csv(snakemake.output.history, index=False)
maps.to_csv(snakemake.output.pressure, index=False)
Path(snakemake.output.timing).write_text(json.dumps({"cross_check": time.perf_counter() - start,
                                                     "job_s": provenance.process_age()}))
