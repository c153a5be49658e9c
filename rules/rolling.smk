# Rolling contact (a cylinder in plane strain or a ball in 3D): resolve -> roll every pass
# (one FreeFEM run) -> collect -> plot.


rule solve_rolling:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("scripts/runin/models/rolling/jobs/solve.py"),
    output:
        run=directory(f"{RESULTS}/{{name}}/work/rolling"),
        timing=f"{RESULTS}/{{name}}/work/timing_rolling.json",
    log:
        f"{RESULTS}/{{name}}/logs/rolling.freefem.log",
    wildcard_constraints:
        name=names_of("rolling_contact"),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=240,
    script:
        "../scripts/runin/models/rolling/jobs/solve.py"


rule collect_rolling:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        run=f"{RESULTS}/{{name}}/work/rolling",
        timing=f"{RESULTS}/{{name}}/work/timing_rolling.json",
        code=code("scripts/runin/models/rolling/jobs/collect.py"),
    output:
        history=f"{RESULTS}/{{name}}/history.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        fields=directory(f"{RESULTS}/{{name}}/fields"),
    wildcard_constraints:
        name=names_of("rolling_contact"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/rolling/jobs/collect.py"


rule plot_rolling:
    input:
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=code("scripts/runin/models/rolling/jobs/plot.py"),
        captions=["scripts/runin/models/rolling/captions/rolling.rst"],
    output:
        plot=report(f"{RESULTS}/{{name}}/rolling.png", caption="../scripts/runin/models/rolling/captions/rolling.rst", category="Rolling",
                    subcategory="{name}"),
    wildcard_constraints:
        name=names_of("rolling_contact"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/runin/models/rolling/jobs/plot.py"
