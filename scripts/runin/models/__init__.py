"""The model registry: which family of rules and which model package a scenario belongs to.

A *family* is one chain of rules (rules/<family>.smk) and one model package under
runin.models, which owns the family's defaults, the entry points its jobs call, its
metrics and its plots. `family(case)` is the one place that decides a scenario's family;
the Snakefile, the resolve step and every job ask it.

Every package exposes the same faces:
  defaults(name, case, profile) -> derived   fills the scenario's defaults (solver units)
  PLOTS: dict family -> list of plot names    results/<name>/<plot>.png of every scenario
  figures(case) -> list of plot names         (optional) PLOTS and those only some scenarios
                                              have (a mesh study, a friction comparison)
The entry points of a family's jobs live in the package's modules (see docs/adding_a_model.md).
"""
from __future__ import annotations

import importlib
import importlib.util
from types import ModuleType

from ..scenario import is_rough

#: family -> model package (runin.models.<package>); a package may serve two families.
PACKAGES = {
    "static_contact": "static_contact",
    "rolling_contact": "rolling",
    "sliding_wear": "sliding_wear",
    "rough_sliding_wear": "rough_sliding_wear",
    "rolling_sliding_wear": "rolling_sliding",
    "rough_rolling_sliding_wear": "rough_rolling_sliding",
    "giwm_sliding": "giwm",
    "giwm_rolling_sliding": "giwm",
    "lubricated_running_in": "lubrication",
}
FAMILIES = tuple(PACKAGES)


def family(case: dict) -> str:
    """The family of a validated scenario: its `model`, except
    - a rolling_sliding_wear ball on a worn plastic flat (sphere_on_flat): rolling_contact,
      the 3D rolling model with Archard wear in every rolling step;
    - a rough rolling_sliding_wear body: rough_rolling_sliding_wear (asperity rows);
    - a rough sliding_wear pin in 3d: rough_sliding_wear."""
    model = case["model"]
    if model == "rolling_sliding_wear":
        if case["geometry"]["kind"] == "sphere_on_flat":
            return "rolling_contact"
        return "rough_rolling_sliding_wear" if is_rough(case) else "rolling_sliding_wear"
    if model == "sliding_wear" and is_rough(case) and case.get("dimension") == "3d":
        return "rough_sliding_wear"
    return model


def rules_files() -> list[str]:
    """The rules file of every model package, rules/<package>.smk (the Snakefile includes them)."""
    return [f"rules/{name}.smk" for name in dict.fromkeys(PACKAGES.values())]


def resolve_modules(name: str) -> list[str]:
    """The modules that resolving a scenario of family `name` runs besides runin.resolve: its
    package (the defaults) and, for a meshed model, the package's mesh module."""
    base = f"{__name__}.{PACKAGES[name]}"
    return [base] + ([f"{base}.mesh"] if importlib.util.find_spec(f"{base}.mesh") else [])


def package(name: str) -> ModuleType:
    """The model package of family `name`."""
    return importlib.import_module(f"{__name__}.{PACKAGES[name]}")


def figures(case: dict) -> list[str]:
    """The plots (results/<name>/<plot>.png) of the scenario: its package's figures(case),
    or the PLOTS of its family."""
    fam = family(case)
    model = package(fam)
    return model.figures(case) if hasattr(model, "figures") else list(model.PLOTS[fam])
