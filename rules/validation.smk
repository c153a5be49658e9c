# Validation: every scenario's comparisons with closed forms and published results, and the
# model checks that are not scenarios of their own (runin.checks, computed once per
# full-profile run), in one table (results/validation.csv and .html).


rule model_checks:
    input:
        code("scripts/model_checks.py"),
    output:
        table=f"{RESULTS}/model_checks.csv",
        runtime=f"{RESULTS}/model_checks_runtime.json",
        work=directory(f"{RESULTS}/model_checks"),
    log:
        f"{RESULTS}/logs/model_checks.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=20,
    script:
        "../scripts/model_checks.py"


rule validation_table:
    input:
        summaries=expand(f"{RESULTS}/{{name}}/summary.json", name=RUN),
        sweeps=expand(f"{RESULTS}/{{name}}/sweep_validation.csv", name=interference_sweeps()),
        # the model checks at the full profile (the quick one is for smoke runs and tests)
        checks=[] if PROFILE == "quick" else f"{RESULTS}/model_checks.csv",
        code=code("scripts/validation_table.py"),
    output:
        table=f"{RESULTS}/validation.csv",
        html=report(f"{RESULTS}/validation.html", caption="../report/validation.rst", category="Validation"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/validation_table.py"
