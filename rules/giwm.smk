# Global incremental wear models (runin.models.giwm): resolve -> model -> plot (no FreeFEM);
# the members of a rolling-sliding sweep are drawn together (giwm_sweep).


rule giwm:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("runin.models.giwm.job"),
    output:
        history=f"{RESULTS}/{{name}}/history.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
    wildcard_constraints:
        name=names_of("giwm_sliding"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    run:
        from runin.models.giwm import job

        job.write(input.resolved, output.history, output.summary)


rule plot_giwm:
    input:
        history=f"{RESULTS}/{{name}}/history.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=code("scripts/runin/models/giwm/jobs/plot.py"),
        captions=["scripts/runin/models/giwm/captions/wear.rst"],
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../scripts/runin/models/giwm/captions/wear.rst", category="Sliding wear",
                    subcategory="{name}"),
    wildcard_constraints:
        name=names_of("giwm_sliding"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/runin/models/giwm/jobs/plot.py"


use rule giwm as giwm_rolling_sliding with:
    wildcard_constraints:
        name=names_of("giwm_rolling_sliding"),


# Closed forms, in the workflow's own process under any executor (runin.models.giwm.job).
localrules:
    giwm,
    giwm_rolling_sliding,


rule plot_giwm_rolling:
    input:
        history=f"{RESULTS}/{{name}}/history.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=code("scripts/runin/models/giwm/jobs/plot_rolling.py"),
        captions=["scripts/runin/models/giwm/captions/giwm_rolling.rst"],
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../scripts/runin/models/giwm/captions/giwm_rolling.rst",
                    category="Rolling-sliding wear", subcategory="{name}"),
    wildcard_constraints:
        name=names_of("giwm_rolling_sliding"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/runin/models/giwm/jobs/plot_rolling.py"


rule giwm_sweep:
    input:
        histories=lambda wc: expand(f"{RESULTS}/{{member}}/history.csv", member=SWEEPS[wc.name]),
        summaries=lambda wc: expand(f"{RESULTS}/{{member}}/summary.json", member=SWEEPS[wc.name]),
        code=code("scripts/runin/models/giwm/jobs/sweep.py"),
        captions=["scripts/runin/models/giwm/captions/giwm_sweep.rst"],
    output:
        table=f"{RESULTS}/{{name}}/sweep.csv",
        plot=report(f"{RESULTS}/{{name}}/giwm_sweep.png", caption="../scripts/runin/models/giwm/captions/giwm_sweep.rst",
                    category="Rolling-sliding wear", subcategory="{name}"),
    params:
        reference=lambda wc: giwm_sweep_reference(wc.name),
    wildcard_constraints:
        name="|".join(sweeps_of("giwm_rolling_sliding")) or "(?!)",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/giwm/jobs/sweep.py"
