# Global incremental wear models (runin.models.giwm): resolve -> model -> plot (no FreeFEM);
# the members of a rolling-sliding sweep are drawn together (giwm_sweep).


def giwm_targets(name):
    fam = family(name)
    if fam == "giwm_rolling_sliding" and is_sweep_member(name):
        return []
    return [f"{RESULTS}/{name}/{plot}.png" for plot in plots_of(fam)]


TARGETS["giwm_sliding"] = TARGETS["giwm_rolling_sliding"] = giwm_targets
SWEEP_TARGETS.extend(f"{RESULTS}/{name}/giwm_sweep.png" for name in sweeps_of("giwm_rolling_sliding"))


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
        code=code("scripts/plot_giwm.py"),
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../report/wear.rst", category="Sliding wear",
                    subcategory="{name}"),
    wildcard_constraints:
        name=names_of("giwm_sliding"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/plot_giwm.py"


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
        code=code("scripts/plot_giwm_rolling.py"),
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../report/giwm_rolling.rst",
                    category="Rolling-sliding wear", subcategory="{name}"),
    wildcard_constraints:
        name=names_of("giwm_rolling_sliding"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/plot_giwm_rolling.py"


def giwm_sweep_reference(name):
    """Load, slip and speed of the sweep's own scenario (its values outside the sweep): the
    point each one-parameter family of the sweep figure passes through."""
    raw = {key: value for key, value in SCENARIOS[name].items() if key != "sweep"}
    base, derived = resolve(name, raw, PROFILE)
    return {"normal_force_N": base["load"]["normal_force"], "slip": derived["slip"],
            "velocity_1_mm_per_s": base["motion"]["velocity_1"]}


rule giwm_sweep:
    input:
        histories=lambda wc: expand(f"{RESULTS}/{{member}}/history.csv", member=SWEEPS[wc.name]),
        summaries=lambda wc: expand(f"{RESULTS}/{{member}}/summary.json", member=SWEEPS[wc.name]),
        code=code("scripts/giwm_sweep.py"),
    output:
        table=f"{RESULTS}/{{name}}/sweep.csv",
        plot=report(f"{RESULTS}/{{name}}/giwm_sweep.png", caption="../report/giwm_sweep.rst",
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
        "../scripts/giwm_sweep.py"
