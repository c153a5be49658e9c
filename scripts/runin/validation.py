"""The validation table: every comparison of a pipeline number with a closed form or a
published result, with its source, error, tolerance and verdict.

Each tolerance is at most twice the error the published table (docs/validation.md, from the
full profile) prints for its row, or at most 0.1 % (`FLOOR`), below which a tolerance already
asserts three digits: a check that drifts to twice its published error fails
(tests/test_validation_rows.py holds the published table to this). The tests assert the rows
through this table, at the profile the docs print.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import pandas as pd

from .analytic import KOGUT_ETSION_RANGE
from .scenario import get

HERTZ = "Hertz (Johnson 1985, eq. 4.22-4.23, 4.43-4.44)"


@dataclass(frozen=True)
class Check:
    quantity: str
    metric: str  # summary metric (pipeline value)
    reference: str  # summary metric holding the reference value
    source: str
    tolerance: float  # on the relative error
    kind: str = "validation"


@dataclass(frozen=True)
class Limit:
    quantity: str
    metric: str  # summary metric (pipeline value)
    limit: float
    sense: str  # '<=' or '>='
    source: str
    kind: str = "validation"


STATIC_CHECKS = {
    "ch3_hertz_line": [
        Check("max. pressure p0 (MPa)", "max_pressure_MPa", "hertz_max_pressure_MPa", HERTZ, 0.001),
        Check("half width b (mm)", "contact_half_width_mm", "hertz_contact_half_width_mm", HERTZ, 0.008),
    ],
    "val_sphere_on_flat": [
        Check("max. pressure p0 (MPa)", "max_pressure_MPa", "hertz_max_pressure_MPa", HERTZ, 0.003),
        Check("contact radius a (mm)", "contact_radius_mm", "hertz_contact_radius_mm", HERTZ, 0.01),
    ],
    "val_sphere_on_flat_3d": [
        Check("max. pressure p0, Hertz fit of the nodal pressures (MPa)", "fitted_max_pressure_MPa",
              "hertz_max_pressure_MPa", HERTZ, 0.015),
        Check("contact radius a, Hertz fit (mm)", "fitted_contact_radius_mm", "hertz_contact_radius_mm", HERTZ, 0.003),
        Check("contact radius a, edge on the x axis (mm)", "contact_radius_mm", "hertz_contact_radius_mm", HERTZ, 0.02),
    ],
    "val_pin_on_flat": [
        Check("max. pressure p0 (MPa)", "max_pressure_MPa", "hertz_max_pressure_MPa", HERTZ, 0.004),
        Check("contact radius a (mm)", "contact_radius_mm", "hertz_contact_radius_mm", HERTZ, 0.012),
    ],
    "ch3_critical_line": [
        Check("half width at F_c (mm)", "contact_half_width_mm", "critical_half_width_mm",
              "Green 2005, thesis eq. 3.2 (b_c)", 0.01),
        Check("max. von Mises at F_c (MPa)", "max_von_mises_MPa", "yield_stress_MPa",
              "first yield: sigma_Y (thesis Table 3.2); the return map caps the stress at the yield surface, so "
              "this row can only fail one way (Green's first yield on an elastic solve: model check "
              "green_first_yield)", 0.001, "consistency"),
    ],
    "ch3_repeated_static": [
        Check("residual depth, force control (um)", "residual_depth_um_force_control", "residual_depth_um",
              "the same case under displacement control", 0.001, "consistency"),
    ],
}
EHL_FILM = Check("central film thickness, Pan & Hamrock (um)", "formula_central_film_thickness_um",
                 "ehl_central_film_thickness_um", "FreeFEM EHL line contact (freefem/ehl_line.edp)", 0.20)
for _case in ("ch5_lubricated_case1", "ch5_lubricated_case2"):
    STATIC_CHECKS[_case] = [EHL_FILM]
STATIC_CHECKS["val_cattaneo"] = [
    Check("stick half width c (mm)", "stick_half_width_mm", "cattaneo_stick_half_width_mm",
          "Cattaneo: c = b sqrt(1 - Q/(mu P)) (Johnson 1985, section 7.1)", 0.0125)]
STATIC_CHECKS["ch4_pin_hegadekatte"] = [
    Check("wear depth after 1000 m (um)", "wear_depth_um", "asymptote_wear_depth_um",
          "worn-pin asymptote h^2 = k_D F s / (pi R) (thesis eq. 2.10)", 0.006),
    Check("mean pressure after 1000 m (MPa)", "mean_pressure_MPa", "asymptote_mean_pressure_MPa",
          "worn-pin asymptote F / (2 pi R h)", 0.025),
    Check("initial max. pressure (MPa)", "initial_max_pressure_MPa", "hertz_max_pressure_MPa", HERTZ, 0.007),
    Check("fresh pin in 3D, frictionless: max. von Mises below the centre (MPa)",
          "friction.frictionless_axis_max_von_mises_MPa", "friction.hertz_axis_max_von_mises_MPa",
          "Johnson 1985, eq. 3.46 (Hertz stresses on the axis)", 0.009),
]
STATIC_CHECKS["ch3_rolling_smooth"] = [
    Check("plastic depth after the last pass, last against first quarter of the track's middle half (um)",
          "plastic_depth_last_quarter_um", "plastic_depth_first_quarter_um",
          "steady rolling: the plastic state does not drift along the track's middle (bound 3 %; the surface "
          "sinking also carries the elastic field of the track's ends: benchmarks/rolling_steadiness.csv)",
          0.03, "consistency"),
]
ELLIPTIC_HERTZ = "elliptic Hertz (Johnson 1985, section 4.2; thesis Table 5.1)"
TAMAAS = ("Tamaas BEM (Frerot et al. 2020) on the same gap, load and Archard increments "
          "(runin.bem): a peer solver")
STATIC_CHECKS["ch5_fe_table51"] = [
    Check("fresh ball: max. pressure p0 (MPa)", "initial_max_pressure_MPa", "hertz_max_pressure_MPa",
          ELLIPTIC_HERTZ, 0.03),
    Check("fresh ball: semi-axis a_x (mm)", "initial_contact_semi_axis_x_mm", "hertz_contact_semi_axis_x_mm",
          ELLIPTIC_HERTZ, 0.018),
    Check("fresh ball: semi-axis a_y (mm)", "initial_contact_semi_axis_y_mm", "hertz_contact_semi_axis_y_mm",
          ELLIPTIC_HERTZ, 0.008),
    Check("fresh ball: max. pressure against Tamaas (MPa)", "initial_max_pressure_MPa",
          "bem_initial_max_pressure_MPa", TAMAAS, 0.03),
    Check("wear depth after the last revolution against Tamaas (um)", "wear_depth_um", "bem_wear_depth_um",
          TAMAAS, 0.025),
]
TAMAAS_EPIC = ("Tamaas EPIC, elastic-plastic volume integrals (Frerot et al. 2019), on the same heights, "
               "grid, material and load steps (runin.epic)")
STATIC_CHECKS["appB_rough_indentation"] = [
    # the largest permanent sinking is compared in benchmarks/rough_cross_check.csv, not
    # here: the two solvers differ by more than the area's tolerance (docs/method.md)
    Check("real contact area at 1 N against Tamaas EPIC (mm^2)", "real_contact_area_mm2",
          "epic_real_contact_area_mm2", TAMAAS_EPIC, 0.08),
    Limit("nodes in contact on the rough zone's edge", "zone_edge_contact_nodes", 0.0, "<=",
          "the rough zone holds every summit the ball reaches (runin.models.static_contact.defaults.rough_zone)",
          "consistency"),
]
STABLE_ARCHARD = "stable explicit Archard integration: no node-to-node checkerboard (issue bound 10 %)"
for _case in ("ch4_pin_hegadekatte", "ch4_pin_aisi52100"):
    STATIC_CHECKS.setdefault(_case, []).append(
        Limit("largest pressure jump between neighbours on the worn zone / mean pressure",
              "max_pressure_jump_ratio_worn", 0.10, "<=", STABLE_ARCHARD, "consistency"))


def static_rows(name: str, metrics: dict) -> list[dict]:
    """Rows of a scenario's checks from its summary metrics (dotted names reach nested ones).
    A check whose metric or reference the run did not write is a failed row: the table never
    passes by leaving a comparison out. A sweep member (`<scenario>__<key>-<value>`) has its
    scenario's checks."""
    rows = []
    for check in STATIC_CHECKS.get(name, STATIC_CHECKS.get(name.split("__")[0], [])):
        value = get(metrics, check.metric)
        reference = None if isinstance(check, Limit) else get(metrics, check.reference)
        if value is None or (reference is None and not isinstance(check, Limit)):
            rows.append(missing(name, check))
        elif isinstance(check, Limit):
            rows.append(bound(name, check.quantity, value, check.limit, check.sense, check.source, check.kind))
        else:
            rows.append(comparison(name, check.quantity, value, reference, check.source, check.tolerance, check.kind))
    return rows


def missing(scenario: str, check) -> dict:
    """The failed row of a check whose metric (or reference) is not in the summary."""
    absent = [key for key in (check.metric, getattr(check, "reference", None)) if key]
    return {"scenario": scenario, "quantity": check.quantity, "pipeline": float("nan"), "reference": float("nan"),
            "source": check.source, "error": float("nan"), "tolerance": float("nan"),
            "criterion": f"metric missing from summary.json ({' or '.join(absent)})", "pass": False,
            "kind": getattr(check, "kind", "validation")}


#: A tolerance this tight needs no published error to justify it (see the module docstring).
FLOOR = 1e-3
#: One tolerance for the whole Kogut & Etsion curve: twice its largest published error (2.6 %).
KOGUT_ETSION_TOLERANCE = 0.05


@dataclass(frozen=True)
class Fit:
    """A published force-interference fit an interference sweep is held to: its column of
    sweep_validation.csv, source, tolerance, the label after the row's quantity, and the
    largest omega* it covers (no row beyond)."""

    column: str
    source: str
    tolerance: float
    label: str = ""
    up_to: float = math.inf


KOGUT_ETSION = Fit("kogut_etsion_force_ratio", "Kogut & Etsion, J. Appl. Mech. 69 (2002)", KOGUT_ETSION_TOLERANCE,
                   up_to=KOGUT_ETSION_RANGE)
#: Jackson & Green's fit: the two published fits of the same problem differ by up to 3.4 %
#: (omega* = 50, E/Y = 400; analytic.kogut_etsion_force_ratio, analytic.jackson_green).
JACKSON_GREEN_TOLERANCE = 0.05
JACKSON_GREEN = Fit("jackson_green_force_ratio", "Jackson & Green, J. Tribol. 127 (2005)", JACKSON_GREEN_TOLERANCE,
                    " (Jackson & Green)")
#: The fits of each sweep (a sweep not listed: Kogut & Etsion's). On the full hemisphere
#: Kogut & Etsion's fit is met closer than on the pin of val_kogut_etsion: 2 %, twice the
#: largest error there (1.0 %, omega* = 10).
SWEEP_FITS = {"val_kogut_etsion": [KOGUT_ETSION],
              "val_jackson_green": [JACKSON_GREEN, replace(KOGUT_ETSION, tolerance=0.02)],
              "val_finite_strain": [JACKSON_GREEN]}


def sweep_rows(name: str, table: pd.DataFrame) -> list[dict]:
    """Rows of a force-interference sweep against its fits (sweep_validation.csv)."""
    return [comparison(row["scenario"], f"P/P_c at omega* = {row['interference_ratio']:.3g}{fit.label}",
                       row["force_ratio"], row[fit.column], fit.source, fit.tolerance)
            for fit in SWEEP_FITS.get(name, [KOGUT_ETSION]) for _, row in table.iterrows()
            if row["interference_ratio"] <= fit.up_to]


#: Columns of the validation table. `kind`: `validation`, against a reference the project did
#: not write (a closed form, a published result, a peer solver, a physical bound), or
#: `consistency`, against the code's own formula, definition or a rerun of the same model
#: (a root finder's residual, a halved step): a check that the code does what it states,
#: not that what it states is right.
COLUMNS = ["scenario", "quantity", "pipeline", "reference", "source", "error", "tolerance", "criterion", "pass",
           "kind"]
KINDS = ("validation", "consistency")


def comparison(scenario, quantity, value, reference, source, tolerance, kind: str = "validation") -> dict:
    """A value against its reference: passes where the relative error is within tolerance (a
    zero reference is met by zero only: an elastic pass's plastic depths, say)."""
    value, reference = float(value), float(reference)
    error = (value - reference) / reference if reference != 0.0 else (0.0 if value == 0.0 else math.inf)
    return {"scenario": scenario, "quantity": quantity, "pipeline": value, "reference": reference,
            "source": source, "error": error, "tolerance": tolerance,
            "criterion": f"|error| <= {tolerance:.3g}", "pass": bool(abs(error) <= tolerance), "kind": kind}


def bound(scenario, quantity, value, limit, sense, source, kind: str = "validation") -> dict:
    """A value against a limit ('<=' or '>='): the limits of a physical regime."""
    value, limit = float(value), float(limit)
    ok = value <= limit if sense == "<=" else value >= limit
    return {"scenario": scenario, "quantity": quantity, "pipeline": value, "reference": limit,
            "source": source, "error": float("nan"), "tolerance": float("nan"),
            "criterion": f"value {sense} {limit:.3g}", "pass": bool(ok), "kind": kind}
