"""Model checks: the closed-form and cross-check comparisons that are not a scenario of
their own, each computed by the pipeline's own functions on a small real configuration.

Every check returns rows of the validation table (validation.comparison / validation.bound);
the workflow runs all of them (rule model_checks) and the tests assert on the same rows, so
the report and the test suite show one set of numbers. FreeFEM checks solve in `workdir`.
"""
from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from . import analytic
from .models.giwm import model as giwm
from .resolve import resolve
from .solver_checks import carter, cattaneo, finite_strain, plasticity
from .validation import HERTZ, bound, comparison

JOHNSON = "Johnson, Contact Mechanics (1985), section 9.4: frictionless line rolling"
E_AL, NU_AL = 70e3, 0.32  # the thesis' aluminium [MPa]


# --------------------------------------------------------------------------- closed forms

def hertz_formulas(workdir: Path | None = None) -> list[dict]:
    """The closed forms against printed values: the line contact of section 3.2 (27 N/mm,
    R 4.76 mm) and Green's first yield (thesis Table 3.2, eq. 3.1-3.2)."""
    e_star = analytic.contact_modulus(E_AL, NU_AL)
    hz = analytic.hertz_line(27.0, 4.76, e_star, NU_AL)
    green = analytic.green_line_critical(4.76, e_star, NU_AL, 270.0)
    name = "closed forms"
    textbook = "textbook evaluation of Johnson (1985) eq. 4.45 for the thesis' 27 N/mm"
    return [comparison(name, "Hertz line p0 (MPa)", hz.max_pressure, 375.2, textbook, 1e-3),
            comparison(name, "Hertz line b (mm)", hz.half_width, 0.04581, textbook, 1e-3),
            comparison(name, "critical interference omega_c (mm)", green.interference, 1.98e-3,
                       "thesis Table 3.2 / eq. 3.1 (Green 2005)", 5e-3),
            comparison(name, "critical half width b_c (mm)", green.half_width, 0.0599,
                       "thesis Table 3.2 / eq. 3.2 (Green 2005)", 1e-3)]


def elliptic_hertz(workdir: Path | None = None) -> list[dict]:
    """Ball R 4 mm on cylinder R 4 mm at 300 N (thesis Table 5.1): p0 = 3.78 GPa, semi-axes
    against the curve fits of Hamrock & Brewe (J. Lubr. Technol. 105, 1983, accurate to a
    few per cent), and the circular limit against the point contact."""
    e_star = analytic.contact_modulus(152e3, 0.32, 152e3, 0.32)
    R_x, R_y, F = 2.0, 4.0, 300.0
    hz = analytic.hertz_elliptic(F, R_x, R_y, e_star)
    k = 1.0339 * (R_y / R_x) ** 0.6360
    eps = 1.0003 + 0.5968 * R_x / R_y
    R = 1.0 / (1.0 / R_x + 1.0 / R_y)
    a_y = (6.0 * k**2 * eps * F * R / (math.pi * 2.0 * e_star)) ** (1.0 / 3.0)
    a_x = (6.0 * eps * F * R / (math.pi * k * 2.0 * e_star)) ** (1.0 / 3.0)
    circle = analytic.hertz_elliptic(F, 3.0, 3.0 * (1 + 1e-6), e_star)
    point = analytic.hertz_point(F, 3.0, e_star)
    name, fit = "elliptic Hertz", "Hamrock & Brewe (1983) curve fits"
    return [comparison(name, "p0 of Table 5.1 (MPa)", hz.max_pressure, 3780.0, "thesis Table 5.1 / SPEC", 1e-3),
            comparison(name, "semi-axis a_x (mm)", hz.semi_axis_x, a_x, fit, 0.0075),
            comparison(name, "semi-axis a_y (mm)", hz.semi_axis_y, a_y, fit, 0.015),
            comparison(name, "circular limit: contact radius (mm)", circle.semi_axis_x, point.radius, HERTZ, 1e-5),
            comparison(name, "circular limit: approach (mm)", circle.approach, point.approach, HERTZ, 1e-5)]


def giwm_models(workdir: Path | None = None) -> list[dict]:
    """The global incremental wear models: the pin (eq. 2.7-2.10, ch4_pin_hegadekatte's
    data) starts Hertzian, tends to the worn-pin asymptote, and converges with its
    increment; the rolling-sliding model (eq. 5.2) wears per true revolution by slip alone."""
    F, R, k_d = 0.2, 0.794, 13.5e-12
    e_star = analytic.contact_modulus(304e3, 0.24, 304e3, 0.24)
    start = giwm.giwm_sliding(F, R, e_star, k_d, 1e3).iloc[0]
    hertz = analytic.hertz_point(F, R, e_star)
    worn = giwm.giwm_sliding(F, R, e_star, k_d, 1e8)
    far = worn.iloc[-1]  # 100 km: 2000 elastic approaches
    coarse = giwm.giwm_sliding(F, R, e_star, k_d, 1e6, step_fraction=0.01)["wear_depth_mm"].iloc[-1]
    fine = giwm.giwm_sliding(F, R, e_star, k_d, 1e6, step_fraction=0.005)["wear_depth_mm"].iloc[-1]
    e_t51 = analytic.contact_modulus(152e3, 0.32, 152e3, 0.32)
    rotation = 2 * math.pi * 4.0 / 800.0
    slow = giwm.giwm_rolling_sliding(300.0, 4.0, 4.0, e_t51, 1e-8, 400.0, 0.1, 2000, rotation)
    fast = giwm.giwm_rolling_sliding(300.0, 4.0, 4.0, e_t51, 1e-8, 800.0, 0.1, 2000, rotation)
    first = fast.iloc[0]
    per_rev = 2 * first["semi_axis_x_mm"] * 0.1 * 1e-8 * first["mean_pressure_MPa"]
    asymptote = "worn-pin asymptote h^2 = k_D F s / (pi R) (thesis eq. 2.10)"
    return [
        comparison("GIWM pin", "initial contact radius (mm)", start["contact_radius_mm"], hertz.radius, HERTZ, 1e-12,
                   kind="consistency"),
        comparison("GIWM pin", "wear depth after 100 km (mm)", far["wear_depth_mm"],
                   giwm.worn_pin_depth(F, R, k_d, 1e8), asymptote, 0.007),
        comparison("GIWM pin", "mean pressure after 100 km (MPa)", far["mean_pressure_MPa"],
                   F / (2 * math.pi * R * far["wear_depth_mm"]), "worn-pin asymptote F / (2 pi R h)", 0.012),
        bound("GIWM pin", "wear depth / elastic approach after 100 km", far["wear_depth_mm"] / far["elastic_approach_mm"],
              1000.0, ">=", "worn far beyond the elastic approach (the asymptote's premise)"),
        bound("GIWM pin", "largest rise of the mean pressure between increments (MPa)",
              worn["mean_pressure_MPa"].diff().iloc[2:].max(), 0.0, "<=", "the worn pin's pressure falls steadily"),
        comparison("GIWM pin", "wear depth at 1 km, increments halved (mm)", fine, coarse,
                   "the same model at twice the increment", 0.002, kind="consistency"),
        comparison("GIWM rolling-sliding", "first-revolution wear (mm)", fast["wear_depth_mm"].iloc[1],
                   per_rev * fast["revolutions"].iloc[1], "eq. 5.2: dh = 2 a_x slip k_D p per revolution", 1e-12,
                   kind="consistency"),
        comparison("GIWM rolling-sliding", "wear per revolution, 400 vs 800 mm/s (mm)",
                   slow["wear_depth_mm"].iloc[-1], fast["wear_depth_mm"].iloc[-1],
                   "Archard wear per revolution depends on slip, not speed", 1e-12, kind="consistency"),
    ]


def lubrication_model(workdir: Path | None = None) -> list[dict]:
    """The load-sharing model of ch5_lubricated_case1/2: the Greenwood-Williamson class sum
    against an independent quadrature, the ZMC mean pressures, the JGP film scaling and the
    smooth, thick-film and dry limits."""
    from scipy.integrate import quad

    from . import scenario as scn
    from .models.lubrication import asperities as asp
    from .models.lubrication import model as lub

    scenarios = scn.load_scenario_files(scn.ROOT / "config" / "scenarios")
    rows = []
    for name in ("ch5_lubricated_case1", "ch5_lubricated_case2"):
        case, derived = resolve(name, scenarios[name])
        contact, asperities, surface = lub.model_of(case, derived)
        sharing = lub.share_load(contact, asperities, surface)
        film = contact.force * (1 - sharing.asperity_fraction)
        carried = lub.asperity_force(contact, asperities, surface, sharing.film_thickness)[0] + film
        rows.append(comparison(name, "load carried by asperities and film at one separation (N)", carried,
                               contact.force, "F_N = F_C + F_H (eq. 2.18-2.19)", 1e-9, kind="consistency"))
        rq = derived["composite_rq"]
        w1 = asperities.yield_interference
        errors = []
        for separation in (0.0, 0.5, 1.0, 2.0, 3.0):
            h = separation * rq

            def integrand(z):
                pdf = math.exp(-0.5 * (z / rq) ** 2) / (rq * math.sqrt(2 * math.pi))
                return asperities.load_and_area([z - h])[0][0] * pdf

            breaks = [b for b in (h + w1, h + asp.PLASTIC_RATIO * w1) if b < h + 12 * rq]
            integral = quad(integrand, h, h + 12 * rq, points=breaks, limit=400, epsabs=0, epsrel=1e-10)[0]
            reference = asperities.density * contact.nominal_area * integral
            errors.append((lub.asperity_force(contact, asperities, surface, h)[0], reference))
        worst = max(errors, key=lambda pair: abs(pair[0] / pair[1] - 1))
        rows.append(comparison(name, "asperity load, worst of h = 0-3 Rq (N)", worst[0], worst[1],
                               "Greenwood-Williamson integral by adaptive quadrature (scipy)", 1e-3,
                               kind="consistency"))
    # The rows below use the last case (ch5_lubricated_case2).
    load, area = asperities.load_and_area([w1, 100 * w1])
    zmc = "Zhao, Maietta & Chang (2000), eq. 2.2-2.4"
    rows += [comparison("lubrication", "mean asperity pressure at first yield (MPa)", load[0] / area[0],
                        2 / 3 * asperities.pressure_factor * asperities.hardness, zmc + ": (2/3) K_v H", 1e-9,
                        kind="consistency"),
             comparison("lubrication", "mean asperity pressure, fully plastic (MPa)", load[1] / area[1],
                        asperities.hardness, zmc + ": H", 1e-12, kind="consistency"),
             comparison("lubrication", "film thickness ratio at gamma1 = 3", contact.film(3.0) / contact.film(1.0),
                        3.0**0.222, "Pan & Hamrock with JGP scaling: h ~ gamma1^(0.692 - 0.470)", 1e-12,
                        kind="consistency")]
    duration, step = case["motion"]["duration"], case["solver"]["wear_step_fraction"]
    coarse = lub.run_in(contact, asperities, surface, duration, step)["Ra_um"].iloc[-1]
    fine = lub.run_in(contact, asperities, surface, duration, step / 2)["Ra_um"].iloc[-1]
    rows.append(comparison(name, "Ra after running-in, time steps halved (um)", fine, coarse,
                           "the same model at twice the step", 1e-3, kind="consistency"))
    smooth = asp.HeightClasses.gaussian(0.01 * derived["composite_rq"])
    thick = replace(contact, viscosity=300 * contact.viscosity)
    slow = replace(contact, velocity_1=1e-9, velocity_2=1e-9)
    rows += [bound("lubrication", "asperity share, Rq / 100", lub.share_load(contact, asperities, smooth).asperity_fraction,
                   1e-3, "<=", "full-film limit"),
             bound("lubrication", "asperity share, viscosity x 300",
                   lub.share_load(thick, asperities, surface).asperity_fraction, 1e-3, "<=", "full-film limit"),
             bound("lubrication", "asperity share at 1e-9 mm/s", lub.share_load(slow, asperities, surface).asperity_fraction,
                   0.99, ">=", "dry-contact limit")]
    return rows


def roughness_parameters(workdir: Path | None = None) -> list[dict]:
    """Ra met as requested, and Rq along and across x against SurfaceTopography's own."""
    from . import roughness as rough

    surface = rough.gaussian((256, 128), 0.002, 0.02, 1, Ra=1e-3)
    along, across = rough.library_rq(surface)
    library = "SurfaceTopography Topography.Rq (profiles along x; transposed for y)"
    return [comparison("roughness", "Ra of a synthetic surface (mm)", surface.ra("x"), 1e-3, "requested Ra", 1e-9,
                       kind="consistency"),
            comparison("roughness", "Rq along x (mm)", surface.rq("x"), along, library, 1e-12),
            comparison("roughness", "Rq across x (mm)", surface.rq("y"), across, library, 1e-12)]


# --------------------------------------------------------------------------- FreeFEM checks

def solved_history(name: str, raw: dict, workdir: Path, profile: str = "quick"):
    """(case, derived, history) of a static scenario solved in `workdir` under its own
    control (force or interference) and peak."""
    from . import histories
    from .models.static_contact import solve as static_contact

    case, derived = resolve(name, raw, profile)
    control, peak = static_contact.peak_load(case)
    static_contact.solve(case, derived, workdir, control, peak)
    return case, derived, histories.step_history(workdir, case["dimension"])


def johnson_case(p0_to_k: float) -> dict:
    """A rigid cylinder (R 4.76 mm) rolling three passes over 0.6 mm of an elastic-perfectly
    plastic aluminium block at the Hertz pressure p0 = p0_to_k k (k = sigma_Y / sqrt 3);
    coarse (4 elements per half width, one half width per step)."""
    yield_stress = 270.0
    p0 = p0_to_k * yield_stress / math.sqrt(3.0)
    w = math.pi * 4.76 * p0**2 / (E_AL / (1 - NU_AL**2))  # p0 = sqrt(w E*/(pi R))
    return {"model": "rolling_contact", "dimension": "plane_strain",
            "geometry": {"kind": "cylinder_on_flat", "radius": "4.76 mm", "width": "4 mm", "depth": "2 mm"},
            "material": {"E": f"{E_AL} MPa", "nu": NU_AL, "yield_stress": f"{yield_stress} MPa", "hardening": "none"},
            "load": {"normal_force": f"{w} N/mm", "passes": 3}, "motion": {"rolling_distance": "0.6 mm"},
            "mesh": {"elements_per_contact": 4, "grading": 0.3},
            "solver": {"rolling_step_fraction": 1.0, "load_steps": 3}}


def rolled_passes(workdir: Path, p0_to_k: float) -> pd.DataFrame:
    """Per-pass metrics of johnson_case(p0_to_k) (rolling.collect's 'passes')."""
    from .models.rolling import solve as rolling

    case, derived = resolve("johnson", johnson_case(p0_to_k), "quick")
    rolling.solve(case, derived, workdir, workdir / "freefem.log")
    return pd.DataFrame(rolling.collect(case, derived, workdir)[2]["passes"])


def johnson_rolling(workdir: Path, loads: tuple[float, ...] = (2.8, 3.6, 4.6)) -> list[dict]:
    """Johnson's limits of frictionless line rolling: no plastic strain below first yield
    (p0 = 3.1 k), shakedown below p0 = 4.0 k (the third pass adds under 5 % of the first
    pass' plastic strain), ratcheting above it (every pass adds over 20 % of the first)."""
    rows = []
    for p0_to_k in loads:
        passes = rolled_passes(workdir / f"p0_{p0_to_k:g}k", p0_to_k)
        increments = passes["plastic_strain_increment"]
        name = f"rolling at p0 = {p0_to_k:g} k"
        if p0_to_k < 3.1:
            rows.append(bound(name, "max. plastic strain, three passes", float(passes["max_equivalent_plastic_strain"].max()),
                              0.0, "<=", JOHNSON + ": elastic below 3.1 k"))
        elif p0_to_k < 4.0:
            rows += [bound(name, "plastic strain added in pass 1", float(increments.iloc[0]), 1e-4, ">=",
                           JOHNSON + ": yields above 3.1 k"),
                     bound(name, "pass 3 / pass 1 plastic strain increment", float(increments.iloc[2] / increments.iloc[0]),
                           0.05, "<=", JOHNSON + ": shakedown below 4.0 k")]
        else:
            rows.append(bound(name, "smallest / first pass plastic strain increment",
                              float(increments.min() / increments.iloc[0]), 0.2, ">=",
                              JOHNSON + ": ratcheting above 4.0 k"))
    return rows


def green_first_yield(workdir: Path) -> list[dict]:
    """Green's first yield of a line contact (J. Strain Anal. 40, 2005; thesis eq. 3.1-3.2)
    on ch3_critical_line's own body and mesh at the full profile: its critical force F_c
    solved elastic (the J2 return map would cap the stress at the yield surface, so only an
    elastic solve can show the stress Green predicts), and the elastic-plastic body at
    0.98 F_c (no plastic strain) and 1.02 F_c (some)."""
    from . import scenario as scn

    raw = scn.load_scenario_files(scn.ROOT / "config" / "scenarios")["ch3_critical_line"]
    case, derived = resolve("ch3_critical_line", raw)
    force, Y = case["load"]["normal_force"], case["material"]["yield_stress"]
    elastic = {**raw, "material": {k: v for k, v in raw["material"].items() if k not in ("yield_stress", "hardening")}}
    runs = {"elastic": (elastic, 1.0), "below": (raw, 0.98), "above": (raw, 1.02)}
    peaks = {}
    for label, (scenario, factor) in runs.items():
        loaded = {**scenario, "load": {**scenario["load"], "normal_force": f"{factor * force} N/mm"}}
        peaks[label] = solved_history("ch3_critical_line", loaded, workdir / label, "full")[2]
    name, green = "Green's first yield", "Green 2005, thesis eq. 3.1-3.2: first yield at F_c"
    return [comparison(name, "max. von Mises at F_c, elastic solve (MPa)", peaks["elastic"]["max_von_mises_MPa"].max(),
                       Y, green, 0.01),
            bound(name, "max. plastic strain at 0.98 F_c", peaks["below"]["max_equivalent_plastic_strain"].max(), 0.0,
                  "<=", green + ": none below it"),
            bound(name, "max. plastic strain at 1.02 F_c", peaks["above"]["max_equivalent_plastic_strain"].max(), 1e-6,
                  ">=", green + ": some above it")]


def tabulated_counterface(workdir: Path) -> list[dict]:
    """A cylinder given as an x-z table solves like the analytic cylinder (plane strain,
    R 2 mm, 50 N/mm on steel, quick mesh)."""
    from .histories import peak_rows

    R = 2.0
    raw = {"model": "static_contact", "dimension": "plane_strain",
           "geometry": {"kind": "cylinder_on_flat", "radius": f"{R} mm"},
           "material": {"E": "210 GPa", "nu": 0.3}, "load": {"normal_force": "50 N/mm"}}
    workdir.mkdir(parents=True, exist_ok=True)
    x = np.linspace(-0.5, 0.5, 4001)
    pd.DataFrame({"x_mm": x, "z_mm": R - np.sqrt(R**2 - x**2)}).to_csv(workdir / "cylinder.csv", index=False)
    peaks = {}
    for label, extra in (("analytic", {}), ("table", {"counterface_profile": str(workdir / "cylinder.csv")})):
        scenario = dict(raw, geometry=dict(raw["geometry"], **extra))
        peaks[label] = peak_rows(solved_history("profile_case", scenario, workdir / label)[2]).iloc[-1]
    source = "the analytic cylinder, same mesh"
    return [comparison("tabulated counterface", "p0 (MPa)", peaks["table"]["max_pressure_MPa"],
                       peaks["analytic"]["max_pressure_MPa"], source, 1e-3, kind="consistency"),
            comparison("tabulated counterface", "half width (mm)", peaks["table"]["contact_half_width_mm"],
                       peaks["analytic"]["contact_half_width_mm"], source, 1e-3, kind="consistency")]


def solid_vs_axisymmetric(workdir: Path) -> list[dict]:
    """A rigid sphere (R 1 mm) pressed into an elastic-perfectly plastic flat to omega* = 4
    and lifted: the 3D solver (the same plasticity and contact includes on tetrahedra)
    against the axisymmetric one, coarse meshes (4 elements per contact radius)."""
    from .models.static_contact.metrics import static_metrics

    results = {}
    for dimension in ("axisymmetric", "3d"):
        raw = {"model": "static_contact", "dimension": dimension,
               "geometry": {"kind": "sphere_on_flat", "radius": "1 mm"},
               "material": {"E": "200 GPa", "nu": 0.3, "yield_stress": "500 MPa", "hardening": "none"},
               "load": {"interference_ratio": 4}, "mesh": {"elements_per_contact": 4},
               "solver": {"load_steps": 3, "unload_steps": 1}}
        results[dimension] = static_metrics(*solved_history("sphere_" + dimension, raw, workdir / dimension))
    axi, solid = results["axisymmetric"], results["3d"]
    source = "the axisymmetric solver (contact2d.edp), same case"
    return [comparison("3D vs axisymmetric, omega* = 4", label, solid[key], axi[key], source, tolerance,
                       kind="consistency")
            for key, label, tolerance in (("normal_force_N", "peak force (N)", 0.05),
                                          ("residual_depth_um", "residual depth (um)", 0.034),
                                          ("max_equivalent_plastic_strain", "max. equivalent plastic strain", 1e-3))]


#: Every check, by name; each takes its work folder.
CHECKS = {"hertz_formulas": hertz_formulas, "elliptic_hertz": elliptic_hertz, "giwm_models": giwm_models,
          "lubrication_model": lubrication_model, "roughness_parameters": roughness_parameters,
          "plasticity": plasticity, "finite_strain": finite_strain, "cattaneo": cattaneo, "carter": carter,
          "green_first_yield": green_first_yield, "johnson_rolling": johnson_rolling,
          "tabulated_counterface": tabulated_counterface, "solid_vs_axisymmetric": solid_vs_axisymmetric}


def run_all(workdir: Path) -> list[dict]:
    """Rows of every check (FreeFEM checks in sub-folders of `workdir`)."""
    rows = []
    for name, check in CHECKS.items():
        rows += check(Path(workdir) / name)
    return rows
