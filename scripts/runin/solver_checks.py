"""Checks of the FE contact solver on configurations with closed forms of their own (rule
model_checks, with those of runin.checks): homogeneous compression of a block or cylinder
(the J2 return map; finite strain in 2D and 3D), Cattaneo's partial slip and Carter's tractive rolling
(Coulomb friction with stick and slip). Each returns rows of the validation table
(runin.validation)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from .validation import bound, comparison

COMPRESSION_E, COMPRESSION_NU, COMPRESSION_Y = 200e3, 0.3, 500.0  # MPa


#: The compressed bodies: a plane-strain block 2 mm wide (mirrored at x = 0), an axisymmetric
#: cylinder of radius 1 mm, a 3D cube 2 mm wide (a quarter, cut by x = 0 and y = 0; P1 tetrahedra).
COMPRESSION_BODIES = ("block", "cylinder", "cube")


def compression(workdir: Path, table, strains, tail: float = 0.0, body: str = "block",
                finite: bool = False) -> pd.DataFrame:
    """steps.tsv of a body 1 mm high (COMPRESSION_BODIES) on a frictionless support, pressed by
    a rigid flat platen to the given strains (approach over the height); E 200 GPa, nu 0.3,
    yield curve `table` [plastic strain, MPa] with slope `tail` beyond it; small strain, or
    `finite` strain. Column area_mm2: the platen's contact area on the current configuration,
    from the outermost surface node's x + u_x (and y + u_y): per mm of depth in plane strain."""
    from . import freefem
    from .meshing import BlockMeshSpec, BodyMeshSpec, build_block_mesh, build_body_mesh
    from .solver_io import (
        Axi,
        ContactOptions,
        Control,
        Counterface,
        Mirror,
        Step,
        Support,
        write_hardening,
        write_program,
    )

    workdir.mkdir(parents=True, exist_ok=True)
    if body == "cube":
        build_block_mesh(workdir / "mesh.msh", BlockMeshSpec(x_min=0.0, x_max=1.0, y_max=1.0, depth=1.0,
                                                             zone_x=(0.0, 1.0), zone_y=1.0, h_contact=0.25,
                                                             h_far=0.25, zone_depth=1.0))
    else:
        build_body_mesh(workdir / "mesh.msh", BodyMeshSpec(x_min=0.0, x_max=1.0, depth=1.0, zone=(0.0, 1.0),
                                                           h_contact=0.25, h_far=0.25, zone_depth=1.0, axis=True))
    write_program([Step(Control.DISPLACEMENT, float(e), 0.0, False, 1) for e in strains], workdir / "program.txt")
    write_hardening(table, tail, workdir / "hardening.txt")
    kinematics = {"block": {"axi": Axi.PLANE_STRAIN, "mirror": Mirror.HALF},
                  "cylinder": {"axi": Axi.AXISYMMETRIC, "mirror": Mirror.NONE},
                  "cube": {"mirror": Mirror.QUARTER}}[body]
    freefem.run("contact3d.edp" if body == "cube" else "contact2d.edp",
                ContactOptions(mesh=workdir / "mesh.msh", program=workdir / "program.txt", out=workdir,
                               hardening=workdir / "hardening.txt", E=COMPRESSION_E, nu=COMPRESSION_NU,
                               roller=Support.ROLLER, cf=Counterface.FLAT, vtk=False, finiteStrain=finite,
                               **kinematics),
                workdir / "freefem.log")
    steps = pd.read_csv(workdir / "steps.tsv", sep="\t")
    def area(surface: pd.DataFrame) -> float:
        side = float((surface["x_mm"] + surface["ux_mm"]).max())
        if body == "cube":
            return 4.0 * side * float((surface["y_mm"] + surface["uy_mm"]).max())
        return math.pi * side**2 if body == "cylinder" else 2.0 * side
    return steps.assign(area_mm2=[area(pd.read_csv(workdir / f"surface_{int(k):04d}.txt", sep=r"\s+"))
                                  for k in steps["step"]])


def plasticity(workdir: Path) -> list[dict]:
    """The J2 return map on homogeneous plane-strain compression: the elastic start, the
    perfectly plastic limit 2 Y / sqrt 3 over the 2 mm width, and a tabulated yield curve
    that equals linear hardening."""
    E, nu, Y = COMPRESSION_E, COMPRESSION_NU, COMPRESSION_Y
    perfect = compression(workdir / "perfect", [[0.0, Y]], [0.001, 0.002, 0.005, 0.02, 0.05, 0.1])
    H, strains = 2000.0, [0.004, 0.008, 0.016]
    linear = compression(workdir / "linear", [[0.0, Y]], strains, tail=H)
    table = compression(workdir / "table", [[0.0, Y], [0.5, Y + 0.5 * H], [0.9, Y + 0.9 * H]], strains)
    hardened = (linear["max_von_mises_MPa"] / (Y + H * linear["max_eq_plastic_strain"])).max()
    name = "J2 plasticity"
    return [comparison(name, "elastic force at 0.1 % strain (N/mm)", perfect["force"].iloc[0],
                       E / (1 - nu**2) * 0.001 * 2.0, "plane-strain modulus E / (1 - nu^2)", 1e-9),
            comparison(name, "perfectly plastic force at 10 % strain (N/mm)", perfect["force"].iloc[-1],
                       2.0 * 2.0 * Y / math.sqrt(3.0), "plane-strain yield limit 2 Y / sqrt 3", 1e-6),
            comparison(name, "force, tabulated vs linear hardening (N/mm)", table["force"].iloc[-1],
                       linear["force"].iloc[-1], "the same yield curve as a slope", 1e-10, kind="consistency"),
            bound(name, "max. von Mises / Y, perfectly plastic", perfect["max_von_mises_MPa"].max() / Y,
                  1 + 1e-9, "<=", "the yield surface bounds the stress", kind="consistency"),
            bound(name, "max. von Mises / hardened yield stress", hardened, 1 + 1e-9, "<=",
                  "the hardened yield surface bounds the stress", kind="consistency"),
            bound(name, "Newton iterations per load step", perfect["iterations"].max(), 8, "<=",
                  "quadratic convergence of the consistent tangent", kind="consistency")]


def finite_strain(workdir: Path) -> list[dict]:
    """The updated Lagrangian (freefem/include/finite_strain.idp) on the uniaxial compression
    of a cylinder (radius and height 1 mm, axisymmetric) and of a cube (side 2 mm, height 1 mm,
    3D), frictionless platens, to half the height, where the stress is uniform and uniaxial,
    sigma = F / A with A the current area: perfectly plastic, sigma = sigma_Y at every step;
    with linear hardening H, against the closed form in the logarithmic strain
    eps = ln(h0 / h), sigma = (sigma_Y + H eps) / (1 + H/E). The sum of the steps' strain
    increments exceeds eps by about the half sum of their squares (first order in the step), so
    the hardened stress is extrapolated from 40 and 80 steps (Richardson: 2 s(80) - s(40)), and
    the halving of the error is a row of its own (the cylinder's)."""
    E, Y, H = COMPRESSION_E, COMPRESSION_Y, 2000.0
    def stress(run: pd.DataFrame) -> float:
        return float(run["force"].iloc[-1] / run["area_mm2"].iloc[-1])
    closed = (Y + H * math.log(2.0)) / (1.0 + H / E)
    name, rows = "finite strain", []
    for body, label in (("cylinder", "F / (pi r^2)"), ("cube", "3D F / A")):
        perfect = compression(workdir / f"{body}_perfect", [[0.0, Y]], np.linspace(0.0125, 0.5, 40), body=body,
                              finite=True)
        hardened = {n: stress(compression(workdir / f"{body}_hardened_{n}", [[0.0, Y]], np.linspace(0.5 / n, 0.5, n),
                                          tail=H, body=body, finite=True)) for n in (40, 80)}
        what = "" if body == "cylinder" else ", cube (3D)"
        rows += [comparison(name, f"perfectly plastic {label} at half height (MPa)", stress(perfect), Y,
                            "uniaxial yield on the current area", 1e-6),
                 comparison(name, f"hardened stress at half height, extrapolated{what} (MPa)",
                            2.0 * hardened[80] - hardened[40], closed,
                            "closed form in the logarithmic strain, (Y + H ln 2) / (1 + H/E)", 1e-4)]
        if body == "cylinder":
            rows.append(comparison(name, "error at 80 steps / error at 40 steps",
                                   (hardened[80] - closed) / (hardened[40] - closed), 0.5,
                                   "first order in the step (finite_strain.idp)", 0.005, kind="consistency"))
    return rows


#: Cattaneo's case: a rigid cylinder (R 5 mm) pressed by P = 100 N/mm onto an elastic
#: plane-strain block of nearly incompressible material (nu 0.4995: Dundurs' beta 0.001, so
#: the normal and tangential problems decouple as for two identical bodies), mu 0.3, then
#: moved sideways (mm, after the normal load) so that Q / (mu P) passes about 0.3 and 0.7
#: (the rows), moved back until Q has fallen by about 0.4 mu P (the unloading row), and last
#: far enough for full sliding.
CATTANEO_E, CATTANEO_NU, CATTANEO_R, CATTANEO_P, CATTANEO_MU = 200e3, 0.4995, 5.0, 100.0, 0.3
CATTANEO_SHIFTS = (3.4e-5, 6.8e-5, 1.02e-4, 1.36e-4, 1.8e-4, 2.25e-4, 2.7e-4, 3.0e-4, 3.24e-4, 2.4e-4, 1.5e-4,
                   6.0e-4)
CATTANEO_LOAD_STEPS = 5  # of the normal force, before the shifts
CATTANEO_ROWS = (3, 8)  # the shifts whose stick zone is compared
CATTANEO_UNLOADED = 10  # the shift back from row 8 whose stick zone is compared
#: Its tolerance: under twice the error it is published with (0.0044 at 40 elements per a, 0.35
#: of a node spacing), so that a doubled error fails, as the rule of the validation table asks.
CATTANEO_UNLOADED_TOLERANCE = 0.0085


def stick_zone_at(workdir: Path, run: pd.DataFrame, shift: int, a: float) -> tuple[float, float]:
    """(Q / (mu P), c / a) after CATTANEO_SHIFTS[shift]: the tangential force of its step and
    the half width of its sticking nodes (its step follows the CATTANEO_LOAD_STEPS of the
    normal load)."""
    from .histories import stick_half_width

    step = CATTANEO_LOAD_STEPS + 1 + shift
    surface = pd.read_csv(workdir / f"surface_{step:04d}.txt", sep=r"\s+")
    return float(run["tangential_force"].iloc[step - 1]) / (CATTANEO_MU * CATTANEO_P), stick_half_width(surface) / a


def unloaded_stick_zone(workdir: Path, run: pd.DataFrame, a: float) -> dict:
    """The row of the unloading step: from Q* (row CATTANEO_ROWS[-1]) down to Q the outer
    annulus slips back and the stick zone is |x| < c' with c'/a = sqrt(1 - (Q* - Q) / (2 mu P))
    (the superposition of Mindlin & Deresiewicz, J. Appl. Mech. 20, 1953, in plane strain:
    Johnson, Contact Mechanics, 1985, section 7.3)."""
    peak, _ = stick_zone_at(workdir, run, CATTANEO_ROWS[-1], a)
    ratio, c = stick_zone_at(workdir, run, CATTANEO_UNLOADED, a)
    quantity = f"stick half width c'/a unloaded from Q*/(mu P) {peak:.3f} to Q/(mu P) = {ratio:.3f}"
    return comparison("Cattaneo partial slip", quantity, c, math.sqrt(1.0 - 0.5 * (peak - ratio)),
                      "Mindlin-Deresiewicz: c'/a = sqrt(1 - (Q* - Q)/(2 mu P))", CATTANEO_UNLOADED_TOLERANCE)


def friction_run(workdir: Path, a: float, zone: tuple[float, float], elements_per_a: int, steps: list,
                 cfX: float = 0.0) -> pd.DataFrame:
    """steps.tsv of the friction checks' run in `workdir`: the rigid cylinder (CATTANEO_R) on the
    block 40 a wide and 20 a deep of CATTANEO_E, CATTANEO_NU, its fine zone `zone` [mm] along
    the top, 0.3 a deep, at a / elements_per_a, through the load program `steps`, Coulomb
    friction CATTANEO_MU with stick and slip, the counterface starting at cfX [mm]."""
    from . import freefem
    from .meshing import BodyMeshSpec, build_body_mesh
    from .solver_io import ContactOptions, Counterface, Mirror, write_program

    workdir.mkdir(parents=True, exist_ok=True)
    build_body_mesh(workdir / "mesh.msh", BodyMeshSpec(x_min=-20 * a, x_max=20 * a, depth=20 * a, zone=zone,
                                                       h_contact=a / elements_per_a, h_far=4 * a, zone_depth=0.3 * a))
    write_program(steps, workdir / "program.txt")
    freefem.run("contact2d.edp", ContactOptions(mesh=workdir / "mesh.msh", program=workdir / "program.txt",
                                                out=workdir, E=CATTANEO_E, nu=CATTANEO_NU, mirror=Mirror.NONE,
                                                cf=Counterface.CIRCLE, cfR=CATTANEO_R, cfX=cfX, mu=CATTANEO_MU,
                                                coulomb=True, vtk=False), workdir / "freefem.log")
    return pd.read_csv(workdir / "steps.tsv", sep="\t")


def sphere_friction_run(workdir: Path, nu: float, elements_per_a: int, shifts: list) -> pd.DataFrame:
    """steps.tsv of a rigid sphere (CATTANEO_R) pressed by CATTANEO_P [N] onto the half (y >= 0)
    of a 3D block 24 a wide and 12 a deep (E CATTANEO_E, Poisson's ratio nu; a the Hertz radius),
    Coulomb friction CATTANEO_MU with stick and slip, in CATTANEO_LOAD_STEPS force-controlled
    steps (normal_load), then moved along x to each of `shifts` [mm] at that force; the top of
    the fine zone (1.3 a around the contact, 0.3 a deep) a regular grid of a / elements_per_a.
    Column stick_radius_mm: runin.histories.stick_radius of each step."""
    from . import freefem
    from .analytic import contact_modulus, hertz_point
    from .histories import read_surface_3d, stick_radius
    from .meshing import BlockMeshSpec, build_block_mesh
    from .solver_io import ContactOptions, Control, Counterface, Mirror, Step, write_program

    a = hertz_point(CATTANEO_P, CATTANEO_R, contact_modulus(CATTANEO_E, nu)).radius
    workdir.mkdir(parents=True, exist_ok=True)
    build_block_mesh(workdir / "mesh.msh", BlockMeshSpec(x_min=-12 * a, x_max=12 * a, y_max=12 * a, depth=12 * a,
                                                         zone_x=(-1.3 * a, 1.3 * a), zone_y=1.3 * a,
                                                         h_contact=a / elements_per_a, h_far=3 * a, zone_depth=0.3 * a,
                                                         structured_top=True))
    guess = a**2 / (2.0 * CATTANEO_R)
    write_program(normal_load(a) + [Step(Control.FORCE, CATTANEO_P, guess, False, 1, x) for x in shifts],
                  workdir / "program.txt")
    freefem.run("contact3d.edp", ContactOptions(mesh=workdir / "mesh.msh", program=workdir / "program.txt",
                                                out=workdir, E=CATTANEO_E, nu=nu, mirror=Mirror.HALF,
                                                cf=Counterface.CIRCLE, cfR=CATTANEO_R, mu=CATTANEO_MU, coulomb=True,
                                                vtk=False), workdir / "freefem.log")
    run = pd.read_csv(workdir / "steps.tsv", sep="\t")
    radii = [stick_radius(read_surface_3d(workdir / f"surface_{int(k):04d}.txt")) for k in run["step"]]
    return run.assign(stick_radius_mm=radii, hertz_radius_mm=a)


def normal_load(a: float, x: float = 0.0) -> list:
    """The friction checks' normal load: CATTANEO_P in CATTANEO_LOAD_STEPS force-controlled
    steps, the counterface at x [mm] (a: the Hertz half width, the first overlap's scale)."""
    from .solver_io import Control, Step

    return [Step(Control.FORCE, CATTANEO_P * k / CATTANEO_LOAD_STEPS, a**2 / (2.0 * CATTANEO_R), False, 1, x)
            for k in range(1, CATTANEO_LOAD_STEPS + 1)]


def cattaneo(workdir: Path, elements_per_a: int = 40) -> list[dict]:
    """Cattaneo (1938; Johnson, Contact Mechanics, 1985, section 7.1) partial slip of a
    cylinder under a normal force P then a tangential force Q < mu P: the stick zone is
    centred with half width c = a sqrt(1 - Q / (mu P)); at Q = mu P the whole contact
    slides. Q is the FE's (the tangential nodal forces of the contact), a the Hertz half
    width sqrt(4 P R / (pi E*)) (eq. 4.43)."""
    from .solver_io import Control, Step

    P, mu = CATTANEO_P, CATTANEO_MU
    a = cylinder_half_width(P)
    steps = normal_load(a) + [Step(Control.FORCE, P, a**2 / (2.0 * CATTANEO_R), False, 1, s) for s in CATTANEO_SHIFTS]
    run = friction_run(workdir, a, (-1.3 * a, 1.3 * a), elements_per_a, steps)
    name, rows = "Cattaneo partial slip", []
    for shift in CATTANEO_ROWS:
        ratio, c = stick_zone_at(workdir, run, shift, a)
        rows.append(comparison(name, f"stick half width c/a at Q/(mu P) = {ratio:.3f}", c, math.sqrt(1.0 - ratio),
                               "Cattaneo: c/a = sqrt(1 - Q/(mu P))", 0.0125))
    rows.append(unloaded_stick_zone(workdir, run, a))
    rows.append(comparison(name, "Q/(mu P) at full sliding", run["tangential_force"].iloc[-1] / (mu * P), 1.0,
                           "Coulomb's law on every node", 1e-9, kind="consistency"))
    rows.append(bound(name, "largest |q| - mu p at a sticking node / mu p_max", run["friction_violation"].max(), 1e-9,
                      "<=", "the stick condition |q| <= mu p", kind="consistency"))
    return rows


#: Carter's case: the cylinder, block and friction of Cattaneo's, pressed by P, then the
#: tangential force Q = ratio mu P applied by turning the cylinder in place, in the ramp of a
#: tractive rolling scenario (runin.models.rolling.solve.traction_ramp_steps: Cattaneo's stick
#: zone), then rolled along +x at that Q (Control.TANGENTIAL_FORCE_ROLLING: the approach held,
#: the turn of its surface the unknown, so that the creep ratio is 1 + turn / dx) from
#: CARTER_TRACK / 2 contact half widths a before the block's middle to as far past it in steps
#: of a / CARTER_STEPS_PER_A, by when the stick zone has moved to the leading edge and the
#: creep is steady; at Q / (mu P) = CARTER_TRACTION_RATIOS.
CARTER_TRACTION_RATIOS = (0.3, 0.7)
CARTER_TRACK = 4.0
CARTER_STEPS_PER_A = 10
#: Its mesh: Cattaneo's block and zone depth, the zone along the whole track; 20 elements per
#: a (node spacing a/40): a rolling step moves the contact by four nodes.
CARTER_ELEMENTS_PER_A = 20


def cylinder_half_width(P: float) -> float:
    """Hertz's half width a [mm] of the checks' cylinder under P [N/mm] on their block, the
    counterface rigid (runin.analytic.hertz_line)."""
    from .analytic import contact_modulus, hertz_line

    return hertz_line(P, CATTANEO_R, contact_modulus(CATTANEO_E, CATTANEO_NU), CATTANEO_NU).half_width


def carter_creep(ratio: float, a: float) -> float:
    """Carter's creep ratio of tractive rolling at Q / (mu P) = `ratio`: (mu a / R)(1 -
    sqrt(1 - Q / (mu P))) (Carter 1926; Johnson, Contact Mechanics, 1985, section 8.2), for
    the rigid cylinder on the body of Dundurs' beta 0 (the identical pair's combined form)."""
    return CATTANEO_MU * a / CATTANEO_R * (1.0 - math.sqrt(1.0 - ratio))


def carter_run(workdir: Path, ratio: float, elements_per_a: int) -> dict:
    """Carter's rolling at Q / (mu P) = `ratio`; at its last step: the normal force P [N/mm],
    ratio (the FE's Q / (mu P)), creep (ratio), half (the sticking nodes' half width / a) and
    leading (their leading end less the counterface's position, / a); a: Hertz's half width."""
    from .histories import stick_half_width
    from .models.rolling.solve import traction_ramp_steps
    from .solver_io import Control, Step

    a = cylinder_half_width(CATTANEO_P)
    start, dx = -0.5 * CARTER_TRACK * a, a / CARTER_STEPS_PER_A
    guess, Q, ramp = a**2 / (2.0 * CATTANEO_R), ratio * CATTANEO_MU * CATTANEO_P, traction_ramp_steps(ratio)
    steps = normal_load(a, start)
    steps += [Step(Control.TANGENTIAL_FORCE_ROLLING, Q * k / ramp, guess, False, 1, start) for k in range(1, ramp + 1)]
    steps += [Step(Control.TANGENTIAL_FORCE_ROLLING, Q, guess, False, 1, start + k * dx)
              for k in range(1, round(CARTER_TRACK * CARTER_STEPS_PER_A) + 1)]
    last = friction_run(workdir, a, (start - 1.3 * a, -start + 1.3 * a), elements_per_a, steps, cfX=start).iloc[-1]
    surface = pd.read_csv(workdir / f"surface_{len(steps):04d}.txt", sep=r"\s+")
    stick, half = surface.loc[surface["stick"] > 0.5, "x_mm"], stick_half_width(surface)
    return {"P": float(last["force"]), "ratio": float(last["tangential_force"]) / (CATTANEO_MU * float(last["force"])),
            "creep": 1.0 + float(last["turn_mm"]) / dx, "half": half / a,
            "leading": (0.5 * (stick.min() + stick.max()) + half - float(last["counterface_x_mm"])) / a}


def carter(workdir: Path, elements_per_a: int = CARTER_ELEMENTS_PER_A) -> list[dict]:
    """Carter's tractive rolling of a cylinder (carter_run) at CARTER_TRACTION_RATIOS: the
    steady creep ratio against Carter's law, the stick zone's half width a sqrt(1 - Q / (mu P))
    and its place at the leading edge, for the FE's Q and P."""
    name, rows = "Carter tractive rolling", []
    for ratio in CARTER_TRACTION_RATIOS:
        run = carter_run(workdir / f"traction_{ratio}", ratio, elements_per_a)
        q, a = run["ratio"], cylinder_half_width(run["P"])
        rows += [comparison(name, f"creep ratio at Q/(mu P) = {q:.3f}", run["creep"], carter_creep(q, a),
                            "Carter: (mu a/R)(1 - sqrt(1 - Q/(mu P)))", 0.025),
                 comparison(name, f"stick half width c/a at Q/(mu P) = {q:.3f}", run["half"], math.sqrt(1.0 - q),
                            "Carter: c/a = sqrt(1 - Q/(mu P))", 0.05),
                 comparison(name, f"stick zone's leading end (x - x_c)/a at Q/(mu P) = {q:.3f}", run["leading"], 1.0,
                            "Carter: the stick zone at the leading edge", 0.05)]
    return rows
