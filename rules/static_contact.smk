# Static contact: resolve -> solve (FreeFEM, one run per load program) -> collect -> plot.
# A second load control (scenario solver.controls) follows the first one's peak; the mesh
# study solves the same case at each element size of mesh.study.

wildcard_constraints:
    level=r"\d+",

#: The plots of a rough static contact (Appendix B) beside the static ones (rule rough_maps).
ROUGH_STATIC_PLOTS = models.package("static_contact").ROUGH_PLOTS


rule solve_primary:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        f"{RESULTS}/{{name}}/resolved.yaml",
        code("scripts/runin/models/static_contact/jobs/solve.py"),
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
        "../scripts/runin/models/static_contact/jobs/solve.py"


rule solve_secondary:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        f"{RESULTS}/{{name}}/resolved.yaml",
        f"{RESULTS}/{{name}}/work/primary",
        code("scripts/runin/models/static_contact/jobs/solve.py"),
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
        "../scripts/runin/models/static_contact/jobs/solve.py"


rule mesh_study_level:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        f"{RESULTS}/{{name}}/resolved.yaml",
        code("scripts/runin/models/static_contact/jobs/solve.py"),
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
        "../scripts/runin/models/static_contact/jobs/solve.py"


rule mesh_study:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        levels=lambda wc: expand(f"{RESULTS}/{wc.name}/work/study/{{level}}", level=study_levels(wc.name)),
        code=code("scripts/runin/models/static_contact/jobs/mesh_study.py"),
        captions=["scripts/runin/models/static_contact/captions/mesh_study.rst"],
    output:
        table=f"{RESULTS}/{{name}}/mesh_study.csv",
        plot=report(f"{RESULTS}/{{name}}/mesh_study.png", caption="../scripts/runin/models/static_contact/captions/mesh_study.rst",
                    category="Validation", subcategory="{name}"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/static_contact/jobs/mesh_study.py"


rule rough_epic:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("scripts/runin/models/static_contact/jobs/rough_epic.py"),
    output:
        table=f"{RESULTS}/{{name}}/epic.csv",
        residual=f"{RESULTS}/{{name}}/epic_topography.csv",
        timing=f"{RESULTS}/{{name}}/work/timing_epic.json",
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/runin/models/static_contact/jobs/rough_epic.py"


rule collect:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        runs=lambda wc: solve_dirs(wc.name),
        epic=lambda wc: rough_epic_of(wc.name),
        code=code("scripts/runin/models/static_contact/jobs/collect.py"),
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
        "../scripts/runin/models/static_contact/jobs/collect.py"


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
        code=code("scripts/runin/models/static_contact/jobs/plot.py"),
        captions=[f"scripts/runin/models/static_contact/captions/{plot}.rst" for plot in plots_of("static_contact")],
    output:
        **{plot: report(f"{RESULTS}/{{name}}/{plot}.png", caption=f"../scripts/runin/models/static_contact/captions/{plot}.rst",
                        category="Static contact", subcategory="{name}") for plot in plots_of("static_contact")},
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/static_contact/jobs/plot.py"


rule rough_maps:
    wildcard_constraints:
        name=names_of("static_contact"),
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        history=f"{RESULTS}/{{name}}/history.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        run=f"{RESULTS}/{{name}}/work/primary",
        code=code("scripts/runin/models/static_contact/jobs/rough_maps.py"),
        captions=[f"scripts/runin/models/static_contact/captions/{plot}.rst" for plot in ROUGH_STATIC_PLOTS],
    output:
        table=f"{RESULTS}/{{name}}/topography.csv",
        **{plot: report(f"{RESULTS}/{{name}}/{plot}.png", caption=f"../scripts/runin/models/static_contact/captions/{plot}.rst",
                        category="Static contact", subcategory="{name}") for plot in ROUGH_STATIC_PLOTS},
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/static_contact/jobs/rough_maps.py"


rule sweep_validation:
    wildcard_constraints:
        name="|".join(interference_sweeps()) or "(?!)",
    input:
        summaries=lambda wc: expand(f"{RESULTS}/{{member}}/summary.json", member=SWEEPS[wc.name]),
        code=code("scripts/runin/models/static_contact/jobs/sweep_validation.py"),
        captions=["scripts/runin/models/static_contact/captions/sweep_validation.rst"],
    output:
        table=f"{RESULTS}/{{name}}/sweep_validation.csv",
        plot=report(f"{RESULTS}/{{name}}/sweep_validation.png", caption="../scripts/runin/models/static_contact/captions/sweep_validation.rst",
                    category="Validation", subcategory="{name}"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/static_contact/jobs/sweep_validation.py"
