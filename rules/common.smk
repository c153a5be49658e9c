# Configuration: schema validation, scenario loading and validation before any job runs.
import os
import sys
from pathlib import Path

from snakemake.utils import validate

validate(config, "../config/schema/config.schema.yaml")

ROOT = Path(workflow.basedir)
os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT / "scripts"), os.environ.get("PYTHONPATH")]))
# Every job is single-threaded (threads: 1): so is the BLAS under numpy, so that the
# arithmetic, and with it every number, does not depend on the machine's core count.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
# The sparse direct solver of the FreeFEM contact solves (runin.freefem.direct_solver).
os.environ["RUNIN_DIRECT_SOLVER"] = config.get("direct_solver", "mumps")
sys.path.insert(0, str(ROOT / "scripts"))

from runin import jobs  # noqa: E402
from runin import scenario as scn  # noqa: E402

RESULTS = config["results"]
PROFILE = config["profile"]


def _load_scenarios():
    raw = scn.load_scenario_files(ROOT / "config" / "scenarios")
    raw.update(config.get("scenarios") or {})
    try:
        expanded = scn.expand_sweeps(raw)
        names = []
        for name in config["run"]:
            scn.check_name(name, "run")
            if name not in expanded:
                raise scn.ScenarioError(name, "run", name, f"no such scenario (known: {', '.join(sorted(raw))})")
            members = scn.sweep_members(expanded, name) if expanded[name].get("sweep") else [name]
            names.extend(members)
        resolved = {name: scn.resolve(name, expanded[name], PROFILE) for name in names}
    except scn.ScenarioError as error:
        sys.stderr.write(f"runin: invalid input: {error}\n")
        sys.exit(1)
    return expanded, names, resolved


SCENARIOS, RUN, RESOLVED = _load_scenarios()
SWEEPS = {name: scn.sweep_members(SCENARIOS, name) for name in config["run"] if SCENARIOS[name].get("sweep")}


def sweeps_of(model):
    """The run sweeps whose scenarios are of `model`."""
    return [name for name in SWEEPS if SCENARIOS[name]["model"] == model]


def is_sweep_member(name):
    return any(name in members for members in SWEEPS.values())


def case(name):
    return RESOLVED[name][0]


def controls(name):
    return case(name)["solver"]["controls"]


def has_mesh_study(name):
    return bool(case(name)["mesh"].get("study"))


def scenario_files(name):
    """Files a scenario reads (profiles): inputs of its jobs, so that editing them reruns it."""
    geometry = case(name)["geometry"]
    return [str(ROOT / geometry[key]) for key in scn.PROFILE_KEYS if key in geometry]


# The code every result depends on: editing it reruns the jobs (Snakemake tracks the job
# scripts themselves, not the modules and FreeFEM files they use).
CODE = sorted(str(p) for p in [*(ROOT / "scripts" / "runin").glob("*.py"), *(ROOT / "freefem").rglob("*.*dp"),
                                *(ROOT / "freefem" / "plugins").glob("*.cpp")])


def family(name):
    """A scenario's family of rules: its model, or rough_<model> for a rolling_sliding_wear
    or sliding_wear case with a rough worn body (runin.rough_rolling_sliding,
    runin.rough_sliding_wear), or rolling_contact for a ball rolling with slip on a worn
    plastic flat (runin.rolling with wear)."""
    model = case(name)["model"]
    if model == "rolling_sliding_wear" and case(name)["geometry"]["kind"] == "sphere_on_flat":
        return "rolling_contact"  # a ball on a worn plastic flat: the 3D rolling model with wear
    if model in ("rolling_sliding_wear", "sliding_wear") and scn.is_rough(case(name)):
        return f"rough_{model}"
    return model


def names_of(model):
    """Regular expression matching the names of the run scenarios of the family `model` (a
    rule's wildcard constraint: each family has its own rules for the same output files)."""
    import re

    names = [name for name in RUN if family(name) == model]
    return "|".join(re.escape(name) for name in names) if names else "(?!)"
