# Model checks: the closed-form and cross-check comparisons that are not scenarios of their
# own (scripts/runin/checks.py), computed once per full-profile run and merged into the
# validation table.


rule model_checks:
    input:
        CODE,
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
