# The workflow's plumbing: configuration and schema validation, every scenario resolved once
# before any job (invalid input stops here, naming the scenario and the key), the family of
# each scenario from the model registry (runin.models), and the code each rule runs.
import os
import re
import sys
from pathlib import Path

import yaml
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
from runin import halving  # noqa: E402
from runin import scenario as scn  # noqa: E402
from runin.code_deps import code_of  # noqa: E402
from runin.models.static_contact import rough_indentation  # noqa: E402
from runin.resolve import resolve  # noqa: E402

RESULTS = config["results"]
PROFILE = config["profile"]


def _run_names():
    """The scenario names `run` asks for: a list, or the name of a set of `run_sets`."""
    run, sets = config["run"], config.get("run_sets") or {}
    if isinstance(run, list):
        return run
    if run not in sets:
        sys.stderr.write(f"runin: invalid input: run: {run!r}: expected a list of scenario names or the name of a "
                         f"set of run_sets ({', '.join(sorted(sets))})\n")
        sys.exit(1)
    return sets[run]


RUN_NAMES = _run_names()


def _load_scenarios():
    raw = scn.load_scenario_files(ROOT / "config" / "scenarios")
    raw.update(config.get("scenarios") or {})
    try:
        expanded = scn.expand_sweeps(raw)
        names = []
        for name in RUN_NAMES:
            scn.check_name(name, "run")
            if name not in expanded:
                raise scn.ScenarioError(name, "run", name, f"no such scenario (known: {', '.join(sorted(raw))})")
            members = scn.sweep_members(expanded, name) if expanded[name].get("sweep") else [name]
            names.extend(members)
        resolved = {name: resolve(name, expanded[name], PROFILE) for name in names}
        halved = _halving_variants(expanded, names, resolved) if str(config.get("halving")).lower() == "true" else []
    except scn.ScenarioError as error:
        sys.stderr.write(f"runin: invalid input: {error}\n")
        sys.exit(1)
    return expanded, names, resolved, halved


def headline_metric(name):
    """The `headline:` metric of scenario `name`: its own entry, or that of the sweep it is a
    member of (`<sweep>__<key>-<value>...`); None without one."""
    headline = config.get("headline") or {}
    return headline.get(name, headline.get(name.split("__", 1)[0]))


def _halving_variants(expanded, names, resolved):
    """With `halving: true`: the halving variants (runin.halving) of every run scenario with
    a `headline:` metric (a sweep's: each member's), added to `expanded` and `resolved`;
    their names."""
    for name in config.get("headline") or {}:
        scn.check_name(name, "headline")
        if name not in expanded:
            raise scn.ScenarioError(name, "headline", name, "no such scenario")
    halved = []
    for name in (n for n in names if headline_metric(n)):
        for variant, raw in halving.variants(name, expanded[name], resolved[name][0]).items():
            expanded[variant] = raw
            resolved[variant] = resolve(variant, raw, PROFILE)
            halved.append(variant)
    return halved


SCENARIOS, RUN, RESOLVED, HALVED = _load_scenarios()
SWEEPS = {name: scn.sweep_members(SCENARIOS, name) for name in RUN_NAMES if SCENARIOS[name].get("sweep")}


def left_out_of_thesis():
    """The scenarios of the thesis set that a run of another named set leaves out (none for
    an explicit list: its user chose it)."""
    if isinstance(config["run"], list) or config["run"] == "thesis":
        return []
    return [name for name in config["run_sets"]["thesis"] if name not in RUN_NAMES]


def case(name):
    return RESOLVED[name][0]


def family(name):
    """The scenario's family of rules (runin.models.family decides)."""
    return models.family(case(name))


def sweeps_of(model):
    """The run sweeps whose scenarios are of `model`."""
    return [name for name in SWEEPS if SCENARIOS[name]["model"] == model]


def interference_sweeps():
    """The run static sweeps over the interference ratio: the force-interference curves that
    sweep_validation holds to the published fits."""
    return [name for name in sweeps_of("static_contact") if "load.interference_ratio" in SCENARIOS[name]["sweep"]]


def is_sweep_member(name):
    return any(name in members for members in SWEEPS.values())


def names_of(fam):
    """Regular expression matching the names of the run scenarios of the family `fam` (a
    rule's wildcard constraint: each family has its own rules for the same output files)."""
    names = [name for name in RUN + HALVED if family(name) == fam]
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
    """What resolving runs: the loading and validation, and the defaults and mesh specs of
    the scenario's own model package."""
    return code_of("runin.resolve", *models.resolve_modules(family(wc.name)))


def final_outputs():
    """summary.json and the plots of every run scenario (those its model package lists:
    runin.models.figures), each sweep's figure, and the validation table. The members of a
    rolling-sliding GIWM sweep are drawn in their sweep's figure only."""
    outputs = []
    for name in RUN:
        outputs.append(f"{RESULTS}/{name}/summary.json")
        if not (family(name) == "giwm_rolling_sliding" and is_sweep_member(name)):
            outputs += [f"{RESULTS}/{name}/{plot}.png" for plot in models.figures(case(name))]
    outputs += [f"{RESULTS}/{name}/sweep_validation.png" for name in interference_sweeps()]
    outputs += [f"{RESULTS}/{name}/giwm_sweep.png" for name in sweeps_of("giwm_rolling_sliding")]
    outputs.append(f"{RESULTS}/validation.html")
    if HALVED:
        outputs.append(f"{RESULTS}/halving.csv")
    return outputs


#: run scenario (a sweep: each member) -> its headline metric, for those the halving study covers.
HEADLINE = {name: metric for name in RUN if (metric := headline_metric(name))}


def halving_summaries():
    """summary.json of each run scenario with a headline metric and of its halving variants."""
    return [f"{RESULTS}/{name}/summary.json" for name in list(HEADLINE) + HALVED]


# --------------------------------------------------------------------------- static contact


def controls(name):
    return case(name)["solver"]["controls"]


def solve_dirs(name):
    """The static solves a scenario collects: its own control's, and the other control's."""
    dirs = [f"{RESULTS}/{name}/work/primary"]
    if len(controls(name)) > 1:
        dirs.append(f"{RESULTS}/{name}/work/secondary")
    return dirs


def rough_epic_of(name):
    """The Tamaas EPIC cross-check a scenario's collect reads, its tables and timing: a rough
    static contact's (Appendix B; rule rough_epic), none for the others."""
    if not rough_indentation(RESOLVED[name][0]):
        return []
    return [f"{RESULTS}/{name}/epic.csv", f"{RESULTS}/{name}/epic_topography.csv",
            f"{RESULTS}/{name}/work/timing_epic.json"]


def study_levels(name):
    """The levels of the scenario's mesh study (runin.models.static_contact.mesh.study_sizes)."""
    from runin.models.static_contact.mesh import study_sizes

    return list(range(len(study_sizes(*RESOLVED[name]))))


# --------------------------------------------------------------------------- wear loops


def wear_blocks(name):
    return [f"{k:02d}" for k in range(1, case(name)["solver"]["wear_blocks"] + 1)]


def wear_block_dir(name, block):
    return f"{RESULTS}/{name}/work/wear/block_{block}"


def previous_block(wc):
    """The state and worn surface of the block before (none for block 01): a killed run
    resumes from its last completed block."""
    k = int(wc.block)
    return [] if k == 1 else [f"{wear_block_dir(wc.name, f'{k - 1:02d}')}/{f}" for f in ("state.json", "worn.csv")]


def block_module(name):
    """The module that runs a wear block of the scenario's family (its package's BLOCK_MODULE)."""
    return models.package(family(name)).BLOCK_MODULE


def has_friction(name):
    return bool(case(name).get("friction"))


# --------------------------------------------------------------------------- GIWM sweeps


def giwm_sweep_reference(name):
    """Load, slip and speed of the sweep's own scenario (its values outside the sweep): the
    point each one-parameter family of the sweep figure passes through."""
    raw = {key: value for key, value in SCENARIOS[name].items() if key != "sweep"}
    base, derived = resolve(name, raw, PROFILE)
    return {"normal_force_N": base["load"]["normal_force"], "slip": derived["slip"],
            "velocity_1_mm_per_s": base["motion"]["velocity_1"]}


# --------------------------------------------------------------------------- studies

# The studies of rules/studies.smk: set (studies, studies_quick) -> study -> configuration.
STUDIES = yaml.safe_load((ROOT / "config" / "studies.yaml").read_text())
validate(STUDIES, "../config/schema/studies.schema.yaml")
#: The files of each study but the rolling step study (whose are its tables' names).
STUDY_FILES = {"solve_scaling": ["solve_scaling.csv", "solve_scaling.png"], "rolling_steps": ["rolling_steps.csv"],
               "rolling_track_study": ["rolling_track_study.csv", "rolling_track_profiles.csv"],
               "rough_grid_study": ["rough_grid_study.csv"],
               "rolling_steadiness": ["rolling_steadiness.csv", "rolling_steadiness_profiles.csv",
                                      "rolling_steadiness.png"],
               "rolling_shakedown": ["rolling_shakedown.csv", "rolling_shakedown_profiles.csv",
                                     "rolling_shakedown.png"],
               "rolling_3d_steps": ["rolling_3d_steps.csv", "rolling_3d_steps_steps.tsv"],
               "friction_steps": ["friction_steps.csv"],
               "ehl_check": ["ehl_check.csv"],
               "lubrication_sensitivity": ["lubrication_sensitivity.csv", "lubrication_sensitivity.png"]}


def study_outputs(study_set):
    """Every table and figure of the studies of `study_set`, in {RESULTS}/<study_set>/."""
    files = []
    for name, settings in STUDIES[study_set].items():
        files += [f"{table}.csv" for table in settings] if name == "rolling_step_study" else STUDY_FILES[name]
    return [f"{RESULTS}/{study_set}/{file}" for file in files]


def published_studies(wildcards=None):
    """The outputs of the `studies` set that docs/performance.md cites (a caption of
    docs_catalogue.BENCHMARKS, a figure beside its table): what publish_studies copies."""
    from docs_catalogue import BENCHMARKS

    return [f for f in study_outputs("studies") if Path(f).name.replace(".png", ".csv") in BENCHMARKS]


def study_settings(wc, name):
    """The configuration of study `name` in the set of the job's wildcards."""
    return STUDIES[wc.study_set][name]


def step_tables():
    """Regular expression matching the tables of the rolling step study (a wildcard constraint)."""
    tables = {table for settings in STUDIES.values() for table in settings.get("rolling_step_study", {})}
    return "|".join(re.escape(table) for table in sorted(tables)) or "(?!)"


def run_label(run):
    """The folder of a run of the rolling step study: its load, mesh and further settings."""
    if "force" in run:
        return f"{run['force']:g}N_{run['profile']}"
    settings = {**run.get("mesh", {}), **run.get("solver", {})}
    return f"omega{run['ratio']:g}_{run['elements']}e" + "".join(f"_{key}{value}" for key, value in settings.items())


def step_run(wc):
    """The run (config/studies.yaml) of a job of the rolling step study."""
    runs = study_settings(wc, "rolling_step_study")[wc.table]["runs"]
    return next(run for run in runs if run_label(run) == wc.run)


def step_rows(wc):
    """The one-row tables of every run and step of a table of the rolling step study, in the
    order of config/studies.yaml (of equal load, mesh and step, the last one counts)."""
    runs = study_settings(wc, "rolling_step_study")[wc.table]["runs"]
    return [f"{RESULTS}/{wc.study_set}/work/{wc.table}/{run_label(run)}/step_{fraction:g}.csv"
            for run in runs for fraction in run["fractions"]]


def track_rows(wc, kind):
    """The `kind` files (row, profile) of the track study's passes: per omega*, the short
    track (`<half widths>b`), then the thesis' (`<length>mm`)."""
    settings = study_settings(wc, "rolling_track_study")
    tracks = [f"{settings['half_widths']:g}b", f"{settings['thesis_track_mm']:g}mm"]
    return [f"{RESULTS}/{wc.study_set}/work/rolling_track_study/omega{ratio:g}_{track}_{kind}.csv"
            for ratio in settings["ratios"] for track in tracks]


def steadiness_rows(wc, kind):
    """The one-row tables (kind "row") or profiles of every run of the steadiness study."""
    runs = study_settings(wc, "rolling_steadiness")["runs"]
    return [f"{RESULTS}/{wc.study_set}/work/rolling_steadiness/{run}_{kind}.csv" for run in runs]


def steadiness_force_of(wc):
    """The row of the run whose force a force-controlled run of the steadiness study rolls at."""
    run = study_settings(wc, "rolling_steadiness")["runs"][wc.run]
    return [f"{RESULTS}/{wc.study_set}/work/rolling_steadiness/{run['force_of']}_row.csv"] if "force_of" in run else []


def shakedown_rows(wc, kind):
    """The per-pass rows (kind "row") or depth profiles of every load of the shakedown study,
    frictionless and, where the study has them, tractive (p0_<ratio>k_traction)."""
    settings = study_settings(wc, "rolling_shakedown")
    folder = f"{RESULTS}/{wc.study_set}/work/rolling_shakedown"
    runs = [f"{folder}/p0_{ratio:g}k_{kind}.csv" for ratio in settings["load_ratios"]]
    traction = settings.get("traction", {})
    return runs + [f"{folder}/p0_{ratio:g}k_traction_{kind}.csv" for ratio in traction.get("load_ratios", [])]


def friction_summaries():
    """The friction solves' summaries of the run's sliding-wear scenarios with friction."""
    return [f"{RESULTS}/{name}/friction.json" for name in RUN if family(name) == "sliding_wear" and has_friction(name)]
