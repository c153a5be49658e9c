# The workflow's plumbing: configuration and schema validation, every scenario resolved once
# before any job (invalid input stops here, naming the scenario and the key), the family of
# each scenario from the model registry (runin.models), and the code each rule runs.
import os
import re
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
# The sparse direct solver of the FreeFEM contact solves (runin.provenance.direct_solver).
os.environ["RUNIN_DIRECT_SOLVER"] = config.get("direct_solver", "mumps")
sys.path.insert(0, str(ROOT / "scripts"))

from runin import models  # noqa: E402
from runin import scenario as scn  # noqa: E402
from runin.code_deps import code_of  # noqa: E402
from runin.resolve import resolve  # noqa: E402

RESULTS = config["results"]
PROFILE = config["profile"]


def _load_scenarios():
    raw = scn.load_scenario_files(ROOT / "config" / "scenarios")
    raw.update(config.get("scenarios") or {})
    try:
        expanded = scn.expand_sweeps(raw)
        names = []
        for name in config["run"]:
            if name not in expanded:
                raise scn.ScenarioError(name, "run", name, f"no such scenario (known: {', '.join(sorted(raw))})")
            members = scn.sweep_members(expanded, name) if expanded[name].get("sweep") else [name]
            names.extend(members)
        resolved = {name: resolve(name, expanded[name], PROFILE) for name in names}
    except scn.ScenarioError as error:
        sys.stderr.write(f"runin: invalid input: {error}\n")
        sys.exit(1)
    return expanded, names, resolved


SCENARIOS, RUN, RESOLVED = _load_scenarios()
SWEEPS = {name: scn.sweep_members(SCENARIOS, name) for name in config["run"] if SCENARIOS[name].get("sweep")}


def case(name):
    return RESOLVED[name][0]


def family(name):
    """The scenario's family of rules (runin.models.family decides)."""
    return models.family(case(name))


def sweeps_of(model):
    """The run sweeps whose scenarios are of `model`."""
    return [name for name in SWEEPS if SCENARIOS[name]["model"] == model]


def is_sweep_member(name):
    return any(name in members for members in SWEEPS.values())


def names_of(fam):
    """Regular expression matching the names of the run scenarios of the family `fam` (a
    rule's wildcard constraint: each family has its own rules for the same output files)."""
    names = [name for name in RUN if family(name) == fam]
    return "|".join(re.escape(name) for name in names) if names else "(?!)"


def plots_of(fam):
    """The plot names of family `fam` (its package's PLOTS)."""
    return models.package(fam).PLOTS[fam]


def scenario_files(name):
    """Files a scenario reads (profiles): inputs of its jobs, so that editing them reruns it."""
    geometry = case(name)["geometry"]
    return [str(ROOT / geometry[key]) for key in scn.PROFILE_KEYS if key in geometry]


def code(*entries):
    """The files a rule's job runs (runin.code_deps): its job script (relative to the
    repository root) or runin module, and everything they import; FreeFEM's sources where
    they run FreeFEM. A rule depends on these, so a change reruns only the jobs that run it."""
    return code_of(*entries)


def resolve_code(wc):
    """What resolving runs: the loading and validation, and the defaults of the scenario's
    own model package."""
    return code_of("runin.resolve", f"runin.models.{models.PACKAGES[family(wc.name)]}")


#: family -> function(name) -> the scenario's final outputs besides summary.json; each
#: rules file registers its family's.
TARGETS = {}
#: Final outputs of whole sweeps (a figure of all members); each rules file adds its own.
SWEEP_TARGETS = []


def final_outputs():
    outputs = []
    for name in RUN:
        outputs.append(f"{RESULTS}/{name}/summary.json")
        outputs += TARGETS[family(name)](name)
    outputs += SWEEP_TARGETS
    outputs.append(f"{RESULTS}/validation.html")
    return outputs
