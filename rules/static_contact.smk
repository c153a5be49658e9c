# Static contact: resolve -> solve (FreeFEM, one run per load program) -> collect -> plot.
# A second load control (scenario solver.controls) follows the first one's peak; the mesh
# study solves the same case at each element size of mesh.study.

wildcard_constraints:
    level=r"\d+",


def study_levels(name):
    from runin.static_contact import study_sizes

    return list(range(len(study_sizes(*RESOLVED[name]))))


def solve_dirs(name):
    dirs = [f"{RESULTS}/{name}/work/primary"]
    if len(controls(name)) > 1:
        dirs.append(f"{RESULTS}/{name}/work/secondary")
    return dirs


STATIC_PLOTS = ["pressure", "history", "profiles", "stress_depth"]
#: The plots of each model's scenarios (members of a rolling-sliding GIWM sweep are drawn
#: together by giwm_sweep instead).
MODEL_PLOTS = {"static_contact": STATIC_PLOTS, "rolling_contact": ["rolling"], "giwm_sliding": ["wear"],
               "giwm_rolling_sliding": ["wear"], "sliding_wear": ["wear", "pressure_distributions"],
               "lubricated_running_in": ["load_sharing", "ehl_film"],
               "rolling_sliding_wear": ["wear", "pressure_maps", "worn_profiles"],
               "rough_rolling_sliding_wear": ["wear", "asperities", "pressure_maps", "worn_profiles"],
               "rough_sliding_wear": ["wear", "asperities", "pressure_maps", "worn_profiles"]}


def final_outputs():
    outputs = []
    for name in RUN:
        model = case(name)["model"]
        outputs.append(f"{RESULTS}/{name}/summary.json")
        if model == "giwm_rolling_sliding" and is_sweep_member(name):
            continue
        outputs += [f"{RESULTS}/{name}/{plot}.png" for plot in MODEL_PLOTS[family(name)]]
        if model == "static_contact" and has_mesh_study(name):
            outputs.append(f"{RESULTS}/{name}/mesh_study.png")
        if family(name) == "sliding_wear" and case(name).get("friction"):
            outputs.append(f"{RESULTS}/{name}/friction.png")
    for name in sweeps_of("static_contact"):
        outputs.append(f"{RESULTS}/{name}/sweep_validation.png")
    for name in sweeps_of("giwm_rolling_sliding"):
        outputs.append(f"{RESULTS}/{name}/giwm_sweep.png")
    outputs.append(f"{RESULTS}/validation.html")
    return outputs


rule resolve:
    wildcard_constraints:
        name="[^/]+",
    input:
        lambda wc: scenario_files(wc.name),
        CODE,
    output:
        f"{RESULTS}/{{name}}/resolved.yaml",
    params:
        raw=lambda wc: SCENARIOS[wc.name],  # a changed scenario triggers the rerun
        profile=PROFILE,
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    run:
        jobs.write_resolved(wildcards.name, *RESOLVED[wildcards.name], params.profile, output[0])


# In the workflow's own process under any executor: a submitted job would cost more than the work.
localrules:
    resolve,


rule solve_primary:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        f"{RESULTS}/{{name}}/resolved.yaml",
        CODE,
    output:
        directory(f"{RESULTS}/{{name}}/work/primary"),
    log:
        f"{RESULTS}/{{name}}/logs/primary.freefem.log",
    params:
        role="primary",
    threads: 1
    resources:
        mem_mb=4000,
        runtime=120,
    script:
        "../scripts/solve_static.py"


rule solve_secondary:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        f"{RESULTS}/{{name}}/resolved.yaml",
        f"{RESULTS}/{{name}}/work/primary",
        CODE,
    output:
        directory(f"{RESULTS}/{{name}}/work/secondary"),
    log:
        f"{RESULTS}/{{name}}/logs/secondary.freefem.log",
    params:
        role="secondary",
    threads: 1
    resources:
        mem_mb=4000,
        runtime=120,
    script:
        "../scripts/solve_static.py"


rule mesh_study_level:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        f"{RESULTS}/{{name}}/resolved.yaml",
        CODE,
    output:
        directory(f"{RESULTS}/{{name}}/work/study/{{level}}"),
    log:
        f"{RESULTS}/{{name}}/logs/study_{{level}}.freefem.log",
    params:
        role="study",
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/solve_static.py"


rule mesh_study:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        levels=lambda wc: expand(f"{RESULTS}/{wc.name}/work/study/{{level}}", level=study_levels(wc.name)),
        code=CODE,
    output:
        table=f"{RESULTS}/{{name}}/mesh_study.csv",
        plot=report(f"{RESULTS}/{{name}}/mesh_study.png", caption="../report/mesh_study.rst",
                    category="Validation", subcategory="{name}"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/mesh_study.py"


rule collect:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        runs=lambda wc: solve_dirs(wc.name),
        code=CODE,
    output:
        history=f"{RESULTS}/{{name}}/history.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        depth=f"{RESULTS}/{{name}}/stress_depth.csv",
        fields=directory(f"{RESULTS}/{{name}}/fields"),
        summary=f"{RESULTS}/{{name}}/summary.json",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/collect_static.py"


rule plot:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        history=f"{RESULTS}/{{name}}/history.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        depth=f"{RESULTS}/{{name}}/stress_depth.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=CODE,
    output:
        **{plot: report(f"{RESULTS}/{{name}}/{plot}.png", caption=f"../report/{plot}.rst",
                        category="Static contact", subcategory="{name}") for plot in STATIC_PLOTS},
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/plot_static.py"


rule sweep_validation:
    wildcard_constraints:
        name="|".join(sweeps_of("static_contact")) or "(?!)",
    input:
        lambda wc: expand(f"{RESULTS}/{{member}}/summary.json", member=SWEEPS[wc.name]),
    output:
        table=f"{RESULTS}/{{name}}/sweep_validation.csv",
        plot=report(f"{RESULTS}/{{name}}/sweep_validation.png", caption="../report/sweep_validation.rst",
                    category="Validation", subcategory="{name}"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/sweep_validation.py"


rule validation_table:
    input:
        summaries=expand(f"{RESULTS}/{{name}}/summary.json", name=RUN),
        sweeps=expand(f"{RESULTS}/{{name}}/sweep_validation.csv", name=sweeps_of("static_contact")),
        # the model checks at the full profile (the quick one is for smoke runs and tests)
        checks=[] if PROFILE == "quick" else f"{RESULTS}/model_checks.csv",
    output:
        table=f"{RESULTS}/validation.csv",
        html=report(f"{RESULTS}/validation.html", caption="../report/validation.rst", category="Validation"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/validation_table.py"
