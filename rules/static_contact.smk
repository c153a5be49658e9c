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


def controls(name):
    return case(name)["solver"]["controls"]


def has_mesh_study(name):
    return bool(case(name)["mesh"].get("study"))


def static_targets(name):
    """Plots of a static scenario, its mesh study's and its sweep's."""
    outputs = [f"{RESULTS}/{name}/{plot}.png" for plot in plots_of("static_contact")]
    if has_mesh_study(name):
        outputs.append(f"{RESULTS}/{name}/mesh_study.png")
    return outputs


TARGETS["static_contact"] = static_targets


SWEEP_TARGETS.extend(f"{RESULTS}/{name}/sweep_validation.png" for name in sweeps_of("static_contact"))


rule solve_primary:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        f"{RESULTS}/{{name}}/resolved.yaml",
        code("scripts/solve_static.py"),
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
        code("scripts/solve_static.py"),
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
        code("scripts/solve_static.py"),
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
        code=code("scripts/mesh_study.py"),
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
        code=code("scripts/collect_static.py"),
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
        code=code("scripts/plot_static.py"),
    output:
        **{plot: report(f"{RESULTS}/{{name}}/{plot}.png", caption=f"../report/{plot}.rst",
                        category="Static contact", subcategory="{name}") for plot in plots_of("static_contact")},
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
