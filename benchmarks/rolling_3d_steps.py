#!/usr/bin/env python3
"""Cost of a rolling step in 3D: a rigid ball (R = 5 mm) rolls one pass at constant force
over the elastic-perfectly plastic aluminium block of ch3_ball_rough3d (E = 75.2 GPa,
nu = 0.34, sigma_Y = 85.72 MPa) with a Gaussian surface (Ra 1 um, correlation length 20 um,
seed 1) in the gap, on contact3d.edp: the solver the 3D rolling model would run. It prints
the DOFs, Newton iterations and wall time per rolling step, the measure of what
ch3_ball_rough3d (three loads, three passes) needs from the solver.

The whole block (no symmetry), a gridded fine zone over the track and 1.5 Hertz radii
beyond it, a fine layer 0.3 a deep graded at 0.3; the track and step as given.

Usage: .venv/bin/python benchmarks/rolling_3d_steps.py FORCE_N ELEMENT_UM TRACK_UM STEPS [OUT]
(e.g. 5 5 100 10).
"""
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from runin.analytic import contact_modulus, hertz_point  # noqa: E402
from runin.freefem import run as run_freefem  # noqa: E402
from runin.meshing import BlockMeshSpec, build_block_mesh  # noqa: E402
from runin.roughness import gaussian  # noqa: E402
from runin.solver_io import (Body, ContactOptions, Control, Counterface, Mirror, Step, write_hardening,  # noqa: E402
                             write_height_map, write_program)

R, E, NU, YIELD = 5.0, 75.2e3, 0.34, 85.72  # mm, MPa
RA, CORRELATION, SEED = 1e-3, 0.020, 1  # mm


def main(force: float, element: float, track: float, steps: int, out: Path) -> pd.DataFrame:
    out.mkdir(parents=True, exist_ok=True)
    a = hertz_point(force, R, contact_modulus(E, NU)).radius
    zone_x = element * math.ceil((0.5 * track + 1.5 * a) / element)
    zone_y = element * math.ceil(1.5 * a / element)
    width = zone_x + 20.0 * a
    spec = BlockMeshSpec(x_min=-width, x_max=width, y_max=width, depth=width, zone_x=(-zone_x, zone_x), zone_y=zone_y,
                         h_contact=element, h_far=width / 4.0, zone_depth=max(3.0 * element, 0.3 * a), grading=0.3,
                         structured_top=True, full=True)
    t0 = time.perf_counter()
    stats = build_block_mesh(out / "mesh.msh", spec)
    meshing = time.perf_counter() - t0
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
    rolling = table.iloc[3:-1]
    ndof = int((out / "info.txt").read_text().split()[1])
    print(f"F = {force} N, a = {1e3 * a:.1f} um, elements {1e3 * element:g} um: {ndof} DOFs, "
          f"{stats.triangles} tetrahedra, meshing {meshing:.1f} s, FreeFEM {freefem:.1f} s")
    print(f"rolling steps: {len(rolling)}, {rolling['seconds'].mean():.2f} s and "
          f"{rolling['iterations'].mean():.1f} Newton iterations each")
    return table


if __name__ == "__main__":
    force_n, element_um, track_um, n_steps = (float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]),
                                               int(sys.argv[4]))
    with tempfile.TemporaryDirectory() as folder:
        target = Path(sys.argv[5]) if len(sys.argv) > 5 else Path(folder)
        main(force_n, 1e-3 * element_um, 1e-3 * track_um, n_steps, target)
