"""Static contact: load-unload cycles of a rigid counterface on an elastic-plastic body.

One FreeFEM run (freefem/contact2d.edp, or contact3d.edp in 3D) carries a whole program of load steps: per cycle,
`load_steps` increments to the peak approach or force, `unload_steps` decrements, and a
lift-off step that leaves the residual (unloaded) state. Plastic state carries over.
"""
from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

from ...freefem import run as run_freefem
from ...meshing import build_block_mesh, build_body_mesh, build_hemisphere_mesh
from ...solver_io import (
    Axi,
    Body,
    ContactOptions,
    Control,
    Counterface,
    Mirror,
    Step,
    write_hardening,
    write_height_map,
    write_program,
    write_table,
)
from ...roughness import strip_heights
from .defaults import rough_indentation
from .mesh import block_spec, body_profile, coulomb_friction, mesh_spec, sliding_friction


def rough_top(case: dict) -> tuple:
    """The rough block's height map over its fine zone (runin.roughness.strip_heights)."""
    w = case["mesh"]["zone_half_width"]
    return strip_heights(case["roughness"], w, w)


def build_mesh(case: dict, derived: dict, path: Path, contact_size: float | None = None):
    """The body's mesh for the scenario's dimension; returns its MeshStats."""
    if case["dimension"] == "3d":
        build = build_hemisphere_mesh if case["geometry"]["kind"] == "pin_on_flat" else build_block_mesh
        return build(path, block_spec(case, contact_size))
    return build_body_mesh(path, mesh_spec(case, contact_size), body_profile(case, derived))


def solver_script(case: dict) -> str:
    return "contact3d.edp" if case["dimension"] == "3d" else "contact2d.edp"


def program(case: dict, derived: dict, control: str, peak: float) -> list[Step]:
    """Load steps of every cycle: ramp to `peak`, under friction the tangential force in as
    many steps at the approach reached, ramp down, lift off."""
    solver = case["solver"]
    n_load, n_unload = solver["load_steps"], solver["unload_steps"]
    code = Control[control.upper()]
    size = derived["contact_size_estimate"]
    guess = size**2 / (2.0 * case["geometry"]["radius"])
    Q, steps = derived["tangential_force"], []
    for cycle in range(1, case["load"]["passes"] + 1):
        for k in range(1, n_load + 1):
            steps.append(Step(code, peak * k / n_load, guess, k == n_load and not Q, cycle))
        for k in range(1, n_load + 1 if Q else 1):  # the tangential force at the held approach
            steps.append(Step(Control.TANGENTIAL_FORCE, Q * k / n_load, guess, k == n_load, cycle))
        for k in range(n_unload - 1, 0, -1):
            steps.append(Step(code, peak * k / n_unload, guess, False, cycle))
        steps.append(Step(Control.LIFT_OFF, 0.0, 0.0, True, cycle))
    return steps


def solver_options(case: dict, derived: dict, workdir: Path) -> ContactOptions:
    """Options of contact2d.edp and contact3d.edp for the files of `workdir`; writes the
    tables they name (counterface, body, yield curve)."""
    geometry = case["geometry"]
    pin = geometry["kind"] == "pin_on_flat"
    coulomb = coulomb_friction(case)
    solid_mirror = Mirror.HALF if sliding_friction(case) or coulomb else Mirror.QUARTER
    mirror = {"plane_strain": Mirror.NONE if coulomb else Mirror.HALF, "axisymmetric": Mirror.NONE,
              "3d": Mirror.NONE if rough_indentation(case) else solid_mirror}[case["dimension"]]
    options = ContactOptions(
        mesh=workdir / "mesh.msh", program=workdir / "program.txt", out=workdir,
        axi=Axi.AXISYMMETRIC if case["dimension"] == "axisymmetric" else Axi.PLANE_STRAIN, mirror=mirror,
        mu=sliding_friction(case) or coulomb, coulomb=coulomb > 0.0, E=derived["body_modulus"], nu=case["material"]["nu"],
        cf=Counterface.FLAT if pin else Counterface.CIRCLE, cfR=geometry["radius"],
        body=Body.SPHERICAL_CAP if pin else Body.FLAT, bodyR=geometry["radius"],
        finiteStrain=case["kinematics"] == "finite_strain",
        tol=case["solver"]["tolerance"], maxit=case["solver"]["max_iterations"],
        depthMax=case["output"]["depth_line"], vtk=bool(case["output"]["vtk"]))
    if "counterface_profile" in derived:
        write_table(*derived["counterface_profile"], workdir / "counterface.txt")
        options = replace(options, cf=Counterface.TABLE, cfProfile=workdir / "counterface.txt")
    if "body_profile" in derived:
        write_table(*derived["body_profile"], workdir / "body.txt")
        options = replace(options, body=Body.TABLE, bodyProfile=workdir / "body.txt")
    if rough_indentation(case):  # the block's rough top, in the gap
        write_height_map(*rough_top(case), workdir / "body.txt")
        options = replace(options, body=Body.HEIGHT_MAP, bodyProfile=workdir / "body.txt", shiftGap=False)
    if derived["hardening_table"] is not None:
        write_hardening(derived["hardening_table"], derived["hardening_tail_slope"], workdir / "hardening.txt")
        options = replace(options, hardening=workdir / "hardening.txt")
    return options


def solve(case: dict, derived: dict, workdir: Path, control: str, peak: float,
          contact_size: float | None = None, log: Path | None = None) -> dict:
    """Mesh and solve one load program in `workdir`; returns the timing record (s).

    FreeFEM's log goes to `log` (default workdir/freefem.log), which survives a failed job.
    """
    workdir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    stats = build_mesh(case, derived, workdir / "mesh.msh", contact_size)
    meshing = time.perf_counter() - t0
    write_program(program(case, derived, control, peak), workdir / "program.txt")
    freefem = run_freefem(solver_script(case), solver_options(case, derived, workdir), log or workdir / "freefem.log")
    return {"meshing": meshing, "freefem": freefem, "solves": 1,
            "mesh_triangles": stats.triangles, "mesh_min_quality": stats.min_quality, "control": control}


def peak_of(workdir: Path, control: str) -> float:
    """Largest force (control 'force') or approach ('displacement') reached in a solved run."""
    import pandas as pd

    steps = pd.read_csv(workdir / "steps.tsv", sep="\t")
    column = "force" if control == "force" else "delta_mm"
    return float(steps.loc[steps["control"] != Control.LIFT_OFF, column].max())


def peak_load(case: dict) -> tuple[str, float]:
    """The scenario's own control and peak: ('force', F) or ('displacement', delta)."""
    load = case["load"]
    if "normal_force" in load:
        return "force", load["normal_force"]
    return "displacement", load["interference"]


