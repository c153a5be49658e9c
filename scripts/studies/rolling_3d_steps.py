"""Snakemake job: the cost of a rolling step in 3D. A rigid ball (R = 5 mm) rolls one pass
at constant force over the elastic-perfectly plastic aluminium block of ch3_ball_rough3d
(E = 75.2 GPa, nu = 0.34, sigma_Y = 85.72 MPa) with a Gaussian surface (Ra 1 um,
correlation length 20 um, seed 1) in the gap, on contact3d.edp: the solver the 3D rolling
model runs. The whole block (no symmetry), a gridded fine zone over the track and 1.5 Hertz
radii beyond it, a fine layer 0.3 a deep graded at 0.3; force, element size, track and
steps of config/studies.yaml.

Writes rolling_3d_steps.csv, one row: the Hertz radius [um], DOFs, tetrahedra, meshing and
FreeFEM time [s], rolling steps, seconds and Newton iterations per rolling step; and
rolling_3d_steps_steps.tsv, the solver's table of steps.
"""
import math
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from runin.analytic import contact_modulus, hertz_point
from runin.freefem import run as run_freefem
from runin.meshing import BlockMeshSpec, build_block_mesh
from runin.roughness import gaussian
from runin.solver_io import (Body, ContactOptions, Control, Counterface, Mirror, Step, write_hardening,
                             write_height_map, write_program)

R, E, NU, YIELD = 5.0, 75.2e3, 0.34, 85.72  # mm, MPa
RA, CORRELATION, SEED = 1e-3, 0.020, 1  # mm


def block(out: Path, a: float, element: float, track: float) -> tuple[object, float, float, float]:
    """Mesh the block into out/mesh.msh: its statistics, the meshing time [s] and the half
    length and half width of the fine zone [mm]."""
    zone_x = element * math.ceil((0.5 * track + 1.5 * a) / element)
    zone_y = element * math.ceil(1.5 * a / element)
    width = zone_x + 20.0 * a
    spec = BlockMeshSpec(x_min=-width, x_max=width, y_max=width, depth=width, zone_x=(-zone_x, zone_x), zone_y=zone_y,
                         h_contact=element, h_far=width / 4.0, zone_depth=max(3.0 * element, 0.3 * a), grading=0.3,
                         structured_top=True, full=True)
    start = time.perf_counter()
    stats = build_block_mesh(out / "mesh.msh", spec)
    return stats, time.perf_counter() - start, zone_x, zone_y


def roll(force: float, element: float, track: float, steps: int, out: Path) -> tuple[dict, pd.DataFrame]:
    """One pass under `force` [N] on elements of `element` [mm] over `track` [mm] in `steps`
    rolling steps, in folder `out`: the summary row and the solver's steps."""
    out.mkdir(parents=True, exist_ok=True)
    a = hertz_point(force, R, contact_modulus(E, NU)).radius
    stats, meshing, zone_x, zone_y = block(out, a, element, track)
    sample = CORRELATION / 8.0
    n_x, n_y = int(math.ceil(zone_x / sample)) + 1, int(math.ceil(zone_y / sample)) + 1
    surface = gaussian((2 * n_x + 1, 2 * n_y + 1), sample, CORRELATION, SEED, Ra=RA)
    write_height_map(surface.heights - surface.heights.max(), -n_x * sample, -n_y * sample, sample, out / "body.txt")
    positions = np.linspace(-0.5 * track, 0.5 * track, steps + 1)
    guess = a * a / R
    program = [Step(Control.FORCE, force * k / 3, guess, False, 1, float(positions[0])) for k in range(1, 4)]
    program += [Step(Control.FORCE, force, guess, False, 1, float(x)) for x in positions[1:]]
    program.append(Step(Control.LIFT_OFF, 0.0, 0.0, False, 1, float(positions[-1])))
    write_program(program, out / "program.txt")
    write_hardening([(0.0, YIELD)], 0.0, out / "hardening.txt")
    options = ContactOptions(mesh=out / "mesh.msh", program=out / "program.txt", out=out, mirror=Mirror.NONE, E=E,
                             nu=NU, cf=Counterface.CIRCLE, cfR=R, cfX=float(positions[0]), body=Body.HEIGHT_MAP,
                             bodyProfile=out / "body.txt", shiftGap=False, tol=1e-8, maxit=60, depthMax=2.0 * a,
                             vtk=False, hardening=out / "hardening.txt")
    freefem = run_freefem("contact3d.edp", options, out / "freefem.log")
    table = pd.read_csv(out / "steps.tsv", sep="\t")
    rolled = table.iloc[3:-1]
    row = {"normal_force_N": force, "element_um": 1e3 * element, "track_um": 1e3 * track, "hertz_radius_um": 1e3 * a,
           "dofs": int((out / "info.txt").read_text().split()[1]), "tetrahedra": stats.triangles,
           "meshing_s": meshing, "freefem_s": freefem, "rolling_steps": len(rolled),
           "seconds_per_rolling_step": rolled["seconds"].mean(),
           "newton_iterations_per_step": rolled["iterations"].mean()}
    return row, table


if __name__ == "__main__":  # the Snakemake job
    study_config = snakemake.params.study
    with tempfile.TemporaryDirectory() as folder:
        found, steps = roll(float(study_config["force"]), 1e-3 * study_config["element_um"],
                            1e-3 * study_config["track_um"], int(study_config["steps"]), Path(folder))
    pd.DataFrame([found]).to_csv(snakemake.output.table, index=False)
    steps.to_csv(snakemake.output.steps, sep="\t", index=False)
