"""The interface to FreeFEM: the options of its scripts as records, their command line, and
the table files they read.

A FreeFEM script reads its options from the command line, `-name value`, with
`getARGV("-name", default)`: the contact solver (contact2d.edp, contact3d.edp) those of
freefem/include/params.idp, the compliance scripts (compliance2d.edp, compliance3d.edp)
those and the ones of freefem/include/compliance.idp, the EHL line contact (ehl_line.edp)
its own. Each record here mirrors one such set: a field per option, named as the option,
with the script's default (tests/test_solver_io.py holds them to the scripts); integer
codes are IntEnums. The one exception: a path option defaults to None, which leaves the
script its own default (a file name relative to freefem/, where FreeFEM runs, or "", no
file).

`to_argv` writes a record's command line, the runner (runin.freefem.run) passes it on.
Tables whose paths are options are written here too: profiles (write_table), the load
program (write_program of Steps), the yield curve (write_hardening) and height maps
(write_height_map).
Units: mm, N (N/mm in plane strain), MPa, s.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from enum import IntEnum
from pathlib import Path

import numpy as np


class Axi(IntEnum):
    """The 2D body's kinematics, option -axi."""

    PLANE_STRAIN = 0
    AXISYMMETRIC = 1  #: x is the radius


class Mirror(IntEnum):
    """The model's symmetry planes, option -mirror: its forces are those of the whole body."""

    NONE = 0  #: the whole body (and every axisymmetric one: the axis is no mirror)
    HALF = 1  #: 2D: the half body x >= 0, mirrored at x = 0; 3D: one plane, x = 0 or y = 0 (the mesh's)
    QUARTER = 2  #: 3D only: the planes x = 0 and y = 0


class Counterface(IntEnum):
    """The rigid counterface, option -cf (freefem/include/surfaces.idp)."""

    FLAT = 0  #: the plane y = 0
    CIRCLE = 1  #: a circle (2D) or sphere (3D) of radius cfR centred above x = cfX
    TABLE = 2  #: a table of its lower surface (cfProfile, x relative to cfX)
    PARABOLOID = 3  #: an elliptic paraboloid of principal radii cfR (along x) and cfRy (3D, along y)


class Body(IntEnum):
    """The undeformed top surface of the body, option -body (freefem/include/surfaces.idp)."""

    FLAT = 0  #: the plane y = 0
    SPHERICAL_CAP = 1  #: a cap of radius bodyR, its apex at the origin (a pin or ball)
    TABLE = 2  #: a table along x (bodyProfile)
    REVOLUTION = 3  #: a table along the lateral coordinate (bodyProfile): a 3D worn body of revolution
    HEIGHT_MAP = 4  #: a height map over x and the lateral coordinate (bodyProfile, write_height_map; 3D)


class Support(IntEnum):
    """The support of the bottom, option -roller."""

    CLAMPED = 0
    ROLLER = 1  #: vertical displacement only


class Control(IntEnum):
    """The control of a load step of the program file (freefem/include/program.idp)."""

    DISPLACEMENT = 0  #: the target is the approach [mm]
    FORCE = 1  #: the target is the normal force [N, N/mm in plane strain]
    LIFT_OFF = 2  #: the counterface leaves the body: the residual state
    #: the approach held, the target the tangential force on the body [N, N/mm in plane
    #: strain]; Coulomb friction (coulomb) only: the counterface's position is the unknown
    TANGENTIAL_FORCE = 3
    #: as TANGENTIAL_FORCE, the counterface moved to the step's x and the turn of its surface
    #: (Step.turn) the unknown: tractive rolling, whose creep ratio is 1 + turn / dx
    TANGENTIAL_FORCE_ROLLING = 4
    #: as TANGENTIAL_FORCE_ROLLING, the normal force held at the last step's instead of the approach
    TANGENTIAL_FORCE_ROLLING_AT_FORCE = 5


class Viscosity(IntEnum):
    """The lubricant's viscosity law of the EHL line contact, option -viscosity (ehl_line.edp)."""

    ROELANDS = 0  #: eta0 exp(ln(eta0/etaInf) ((1 + p/pR)^Z - 1))
    BARUS = 1  #: eta0 exp(alpha p), the law the published film formulas assume


class Density(IntEnum):
    """The lubricant's density law of the EHL line contact, option -density (ehl_line.edp)."""

    DOWSON_HIGGINSON = 0  #: rho0 (C1 + C2 p)/(C1 + p)
    INCOMPRESSIBLE = 1  #: rho0, as Moes' film formula assumes


@dataclass(frozen=True, kw_only=True)
class ContactOptions:
    """The options of contact2d.edp and contact3d.edp (freefem/include/params.idp), in mm,
    N and MPa."""

    mesh: Path | None = None  #: the body's gmsh mesh
    out: Path | None = None  #: the output folder
    program: Path | None = None  #: the load program (write_program)
    hardening: Path | None = None  #: the yield curve (write_hardening); None: an elastic body
    axi: Axi = Axi.PLANE_STRAIN
    mirror: Mirror = Mirror.NONE
    E: float = 70000.0  #: Young's modulus [MPa]
    nu: float = 0.3  #: Poisson's ratio
    cf: Counterface = Counterface.CIRCLE
    cfProfile: Path | None = None  #: the counterface's table (write_table)
    cfR: float = 1.0  #: the counterface's radius [mm] (along x)
    cfRy: float = 1.0  #: its radius along y [mm] (paraboloid)
    cfX: float = 0.0  #: its position along x [mm]
    #: the approach counts from the first point to touch, else (rough bodies, summits at
    #: y <= 0) from the plane y = 0 that the counterface's lowest point touches at approach 0
    shiftGap: bool = True
    body: Body = Body.FLAT
    bodyR: float = 1.0  #: the radius of the body's cap [mm]
    bodyProfile: Path | None = None  #: the body's table (write_table) or height map (write_height_map)
    #: Archard wear of every rolling step, wearRate p |dx| [mm] for a counterface move dx:
    #: wearRate = k_D slip [mm^2/N]; 0: none
    wearRate: float = 0.0
    roller: Support = Support.CLAMPED
    mu: float = 0.0  #: Coulomb friction of a counterface fully sliding along +x: traction mu p
    #: Coulomb friction with stick and slip of coefficient mu instead (2D and 3D;
    #: freefem/include/friction.idp):
    #: the counterface's tangential move is the change of its position cfX (program Step.x)
    coulomb: bool = False
    #: finite strain: the updated Lagrangian steps of freefem/include/finite_strain.idp
    finiteStrain: bool = False
    #: their configuration iterations: until the mesh moves by under configTol times the
    #: largest displacement, at most configMaxit
    configTol: float = 1e-9
    configMaxit: int = 20
    #: the sparse direct solver: mumps, or umfpack (repeats to the last bit); left at mumps,
    #: the runner puts in the process's (runin.freefem.direct_solver)
    directSolver: str = "mumps"
    tol: float = 1e-9  #: the Newton residual of the free DOFs, relative
    maxit: int = 60  #: Newton/active-set iterations per load step
    checkForces: bool = False  #: the internal forces also assembled, their gap reported
    checkTangent: bool = False  #: the plastic tangent also assembled, its gap reported
    #: the forcing term of the conjugate-gradient Newton corrections: their linear residual
    #: relative to the Newton residual (0: a factorisation for every tangent; -1: 0.1 in 3D, 0 in 2D)
    pcgTol: float = -1.0
    pcgMaxit: int = 10  #: CG iterations before a correction gives up
    pcgRefresh: int = 5  #: CG iterations after which the next correction refactorises
    depthX: float = 0.0  #: x of the line of stress against depth [mm]
    depthMax: float = 1.0  #: its length [mm]
    depthN: int = 200  #: its points
    vtk: bool = True  #: the fields of the saved steps


@dataclass(frozen=True, kw_only=True)
class ComplianceOptions(ContactOptions):
    """The options of compliance2d.edp and compliance3d.edp: the contact solver's (no load
    program is read) and those of freefem/include/compliance.idp."""

    force: float = 1.0  #: the normal force of the contact solve [N, N/mm in plane strain]
    guess: float = 1e-4  #: the approach it starts from [mm]
    zone: float = 0.1  #: surface DOFs with |x| <= zone [mm] enter the compliance
    zoneY: float = 1e30  #: and |y| <= zoneY [mm] (3D)
    compliance: bool = True  #: False: the contact solve and its fields only

    @classmethod
    def of(cls, contact: ContactOptions, **changes) -> ComplianceOptions:
        """The compliance run of the body, counterface and solver of `contact`, with `changes`."""
        return replace(cls(**asdict(contact)), program=None, **changes)


@dataclass(frozen=True, kw_only=True)
class EhlOptions:
    """The options of ehl_line.edp: an isothermal EHL line contact (Roelands or Barus
    viscosity, Dowson-Higginson or no compressibility), in mm, N, MPa and s."""

    R: float = 10.0  #: the reduced radius of curvature [mm]
    w: float = 10.0  #: the load per unit length [N/mm]
    Estar: float = 1e5  #: the contact modulus, 1/E* = sum (1 - nu^2)/E [MPa]
    eta0: float = 1e-8  #: the inlet viscosity [MPa s]
    um: float = 1000.0  #: the mean entrainment speed (u1 + u2)/2 [mm/s]
    Z: float = 0.6  #: Roelands' pressure-viscosity index
    pR: float = 196.0  #: Roelands' reference pressure [MPa]
    etaInf: float = 6.31e-11  #: Roelands' limit viscosity [MPa s]
    viscosity: Viscosity = Viscosity.ROELANDS
    alpha: float = 0.02  #: Barus' pressure-viscosity coefficient [1/MPa]
    density: Density = Density.DOWSON_HIGGINSON
    rhoC1: float = 590.0  #: Dowson-Higginson's constant C1 [MPa]
    rhoC2: float = 1.34  #: and C2
    hguess: float = 1e-4  #: the central film thickness to start from [mm]
    xin: float = -4.5  #: the grid's inlet end, in Hertz half widths
    xout: float = 1.5  #: its outlet end
    n: int = 301  #: its nodes
    tol: float = 1e-10  #: Newton's tolerance
    maxit: int = 100  #: Newton's iterations (per stage)
    #: pressure-viscosity continuation: stage j of k solves with the exponent times j/k
    stages: int = 1
    out: Path | None = None  #: the film table (and out.info beside it)


@dataclass(frozen=True, kw_only=True)
class MeshCheckOptions:
    """The options of mesh_check.edp: read a body mesh as the solvers do, and report it."""

    mesh: Path | None = None  #: the gmsh mesh (.msh)
    dim: int = 2  #: 2 (triangles) or 3 (tetrahedra)


def _text(default, value) -> str:
    """An option's value as FreeFEM reads it, by the type of its default: a path absolute
    (FreeFEM runs in freefem/), a real as repr (the very double; numpy scalars too), an
    integer code or flag as its number."""
    if default is None:
        return str(Path(value).resolve())
    if isinstance(default, str):
        return str(value)
    if isinstance(default, float):
        return repr(float(value))
    return str(int(value))


def to_argv(options: ContactOptions | EhlOptions | MeshCheckOptions) -> list[str]:
    """The command line `-name value ...` of an options record: every option whose text
    differs from its default's (a path whenever it is given); FreeFEM reads the others'
    defaults, the same numbers."""
    argv = []
    for field in fields(options):
        value = getattr(options, field.name)
        if value is None:
            continue
        text = _text(field.default, value)
        if field.default is None or text != _text(field.default, field.default):
            argv += [f"-{field.name}", text]
    return argv


@dataclass(frozen=True)
class Step:
    """A load step of the program file: its control, its target (an approach [mm] or a force
    [N, N/mm in plane strain]), the initial overlap [mm] of the first active set under force
    control from no contact, whether it saves the stress-depth line and the fields, its
    cycle (pass), and the position x [mm] of the counterface."""

    control: Control
    target: float
    guess: float
    save: bool
    cycle: int
    x: float = 0.0
    #: the tangential move of the counterface's surface at the contact by its own rotation over
    #: the step [mm], beside the move of x (Coulomb friction's stick targets): a cylinder
    #: rolling on by dx at creep ratio xi turns by -(1 - xi) dx; 0 for a sliding counterface
    turn: float = 0.0


def write_program(steps: list[Step], path: Path) -> None:
    """The program file of freefem/include/program.idp: "n", then n lines
    "control target guess save cycle x turn"."""
    lines = [f"{len(steps)}"] + [f"{int(s.control)} {s.target!r} {s.guess!r} {int(s.save)} {s.cycle} {s.x!r} {s.turn!r}"
                                 for s in steps]
    path.write_text("\n".join(lines) + "\n")


def write_table(x, z, path: Path) -> None:
    """A table of freefem/include/surfaces.idp (readTable): "n", then n lines "x z" [mm]."""
    rows = [f"{len(x)}"] + [f"{float(a)!r} {float(b)!r}" for a, b in zip(x, z)]
    path.write_text("\n".join(rows) + "\n")


def write_hardening(table, tail: float, path: Path) -> None:
    """The yield curve file of freefem/include/plasticity.idp: "n tail", then the n rows
    "plastic strain, stress [MPa]"; past the last row the curve goes on with slope `tail` [MPa]."""
    rows = [f"{len(table)} {tail!r}"] + [f"{e!r} {s!r}" for e, s in table]
    path.write_text("\n".join(rows) + "\n")


def write_height_map(heights, x0: float, y0: float, spacing: float, path: Path) -> None:
    """A height map of freefem/include/surfaces.idp (readMap, Body.HEIGHT_MAP): "nx ny x0 y0
    dx dy", then the heights [mm] heights[i, j] at (x0 + i spacing, y0 + j spacing), x fastest."""
    z = np.asarray(heights, dtype=float)
    header = f"{z.shape[0]} {z.shape[1]} {float(x0)!r} {float(y0)!r} {float(spacing)!r} {float(spacing)!r}"
    Path(path).write_text(header + "\n" + "\n".join(repr(float(v)) for v in z.T.ravel()) + "\n")
