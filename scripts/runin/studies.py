"""What the rolling studies share (rules/studies.smk, scripts/studies/): a shipped rolling
scenario with its load, mesh or solver changed, resolved for one pass, and that pass rolled
in a scratch folder."""
from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path

import pandas as pd
import yaml

from runin import analytic, histories
from runin.models.rolling import solve as rolling
from runin.resolve import resolve
from runin.solver_io import Control
from runin.units import to_solver

ROOT = Path(__file__).resolve().parents[2]


def shipped(name: str) -> dict:
    """The shipped scenario file `name` as written (units unresolved)."""
    return yaml.safe_load((ROOT / "config" / "scenarios" / f"{name}.yaml").read_text())


#: The keys of a load block that set the load (one of them).
LOAD_KEYS = {"normal_force", "interference", "interference_ratio"}


def scenario_case(name: str, load: dict, profile: str = "full", passes: int = 1, **blocks) -> tuple[dict, dict]:
    """(case, derived) of the rolling scenario `name` under `load` (its load block's keys,
    such as interference_ratio), `passes` passes; `blocks` replace whole scenario blocks
    (mesh=..., solver=...), and the scenario's quick overrides of those blocks with them."""
    raw = shipped(name)
    raw.pop("sweep", None)
    if LOAD_KEYS & set(load):  # the load given replaces the file's
        raw["load"] = {key: value for key, value in raw["load"].items() if key not in LOAD_KEYS}
    raw["load"].update(load, passes=passes)
    raw.update(blocks)
    raw["quick"] = {key: value for key, value in raw.get("quick", {}).items() if key.split(".")[0] not in blocks}
    return resolve(name, raw, profile)


#: The block of the step, track and cost studies of ch3_rolling_smooth: the thesis' 20 mm
#: long block without a lead-in, on which their tables were measured (the scenario itself
#: rolls a lead-in on a 60 mm block: benchmarks/rolling_steadiness.csv).
THESIS_BLOCK = {"geometry": {"kind": "cylinder_on_flat", "radius": "4.76 mm", "width": "20 mm", "depth": "10 mm"},
                "motion": {"rolling_distance": "15 mm"}}


def smooth_case(ratio: float, half_widths: float, profile: str = "full", **blocks) -> tuple[dict, dict]:
    """scenario_case of ch3_rolling_smooth on THESIS_BLOCK over a track of `half_widths`
    contact half widths."""
    case, derived = scenario_case("ch3_rolling_smooth", {"interference_ratio": ratio}, profile,
                                  **{**THESIS_BLOCK, **blocks})
    case["motion"]["rolling_distance"] = half_widths * derived["contact_size_estimate"]
    return case, derived


def roll_pass(case: dict, derived: dict,
              folder: Path | None = None) -> tuple[dict, pd.DataFrame, pd.DataFrame, int, float]:
    """Roll `case` (one pass) in `folder` (default: a scratch folder): the pass's metrics
    (rolling.collect), the solver's steps, the surface after lift-off, the DOFs and the wall
    time [s]."""
    with tempfile.TemporaryDirectory() as scratch:
        run = Path(folder or scratch)
        run.mkdir(parents=True, exist_ok=True)
        start = time.perf_counter()
        rolling.solve(case, derived, run, run / "freefem.log")
        wall = time.perf_counter() - start
        first = rolling.collect(case, derived, run)[2]["passes"][0]
        steps = pd.read_csv(run / "steps.tsv", sep="\t")
        lift_off = int(steps.loc[steps["control"] == Control.LIFT_OFF, "step"].iloc[0])
        surface = histories.read_surface(run / f"surface_{lift_off:04d}.txt")
        return first, steps, surface, histories.read_info(run)["ndof"], wall


def rolled_steps(case: dict, derived: dict) -> tuple[pd.DataFrame, dict, dict, dict]:
    """Roll `case` in a scratch folder: its steps (steps.tsv), the solver's own profile
    (solver_profile.txt), its info.txt and rolling.solve's timing [s]."""
    with tempfile.TemporaryDirectory() as folder:
        run = Path(folder)
        timing = rolling.solve(case, derived, run, run / "freefem.log")
        steps = pd.read_csv(run / "steps.tsv", sep="\t")
        return steps, histories.read_solver_profile(run), histories.read_info(run), timing


def rows(files: list[str]) -> pd.DataFrame:
    """The one-row tables of a study's jobs, in the order given."""
    return pd.concat([pd.read_csv(file) for file in files], ignore_index=True)


def gather(inputs, outputs) -> tuple[pd.DataFrame, pd.DataFrame]:
    """A study's runs gathered by its report job: the rows (inputs.rows) and the profiles
    (inputs.profiles) of every run, written to outputs.table and outputs.profiles and
    returned (table, profiles)."""
    table, profiles = rows(inputs.rows), rows(inputs.profiles)
    table.to_csv(outputs.table, index=False)
    profiles.to_csv(outputs.profiles, index=False, float_format="%.6g")
    return table, profiles


def line_rolling_case(settings: dict, ratio: float, tractive: dict | None = None) -> tuple[dict, dict, dict]:
    """(case, derived, hertz) of a rigid cylinder rolling over an elastic-perfectly plastic
    block at the Hertz peak pressure p0 = ratio k (k = sigma_Y / sqrt 3), frictionless or,
    with `tractive` (friction, traction_ratio and any of the keys below for its runs), holding
    Q = traction_ratio P under Coulomb friction. settings: the cylinder and block depth of
    `scenario`, the `material` block (no hardening), `passes`, `elements` per Hertz half width
    a, steps of `step_fraction` a over a lead-in and a track of `lead_in_half_widths` and
    `track_half_widths` a. hertz: the force [N/mm], a [mm] and p0 [MPa] (Johnson, Contact
    Mechanics, 1985, eq. 4.43-4.44: F' = pi R p0^2 / E*, a = 2 R p0 / E*)."""
    material = settings["material"]
    settings = {**settings, **(tractive or {})}
    if material.get("hardening", "none") != "none":
        raise ValueError(f"line rolling: expected an elastic-perfectly plastic material, got hardening "
                         f"{material['hardening']!r}")
    R = to_solver(shipped(settings["scenario"])["geometry"]["radius"], "length")
    E, nu = to_solver(material["E"], "stress"), float(material["nu"])
    E_star = analytic.contact_modulus(E, nu)
    p0 = ratio * to_solver(material["yield_stress"], "stress") / math.sqrt(3.0)
    force = math.pi * R * p0**2 / E_star
    hertz = analytic.hertz_line(force, R, E_star, nu)
    a = hertz.half_width
    motion = {"rolling_distance": f"{settings['track_half_widths'] * a} mm",
              "lead_in_distance": f"{settings['lead_in_half_widths'] * a} mm"}
    load, friction = {"normal_force": f"{force} N/mm"}, {}
    if tractive:
        load["traction_ratio"], friction["friction"] = tractive["traction_ratio"], tractive["friction"]
    case, derived = scenario_case(settings["scenario"], load, "full", material=material, motion=motion,
                                  passes=settings["passes"], solver={"tolerance": 1.0e-6}, **friction,
                                  mesh={"contact_size": f"{a / settings['elements']} mm", "grading": 0.2})
    case["solver"]["rolling_step_fraction"] = settings["step_fraction"] * a / derived["contact_size_estimate"]
    return case, derived, {"force_N_per_mm": force, "half_width_mm": a, "p0_MPa": hertz.max_pressure}
