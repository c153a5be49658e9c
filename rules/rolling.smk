# Rolling contact (a cylinder in plane strain or a ball in 3D): resolve -> roll every pass
# (one FreeFEM run) -> collect -> plot.

TARGETS["rolling_contact"] = lambda name: [f"{RESULTS}/{name}/{p}.png" for p in plots_of("rolling_contact")]


rule solve_rolling:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("scripts/solve_rolling.py"),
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
        "../scripts/solve_rolling.py"


rule collect_rolling:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        run=f"{RESULTS}/{{name}}/work/rolling",
        timing=f"{RESULTS}/{{name}}/work/timing_rolling.json",
        code=code("scripts/collect_rolling.py"),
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
        "../scripts/collect_rolling.py"


rule plot_rolling:
    input:
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=code("scripts/plot_rolling.py"),
    output:
        plot=report(f"{RESULTS}/{{name}}/rolling.png", caption="../report/rolling.rst", category="Rolling",
                    subcategory="{name}"),
    wildcard_constraints:
        name=names_of("rolling_contact"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/plot_rolling.py"
