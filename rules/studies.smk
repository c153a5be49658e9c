# The convergence, step and cost studies that scenario files and docs/performance.md cite
# (config/studies.yaml, scripts/studies/). Targets, not part of `all`:
#   snakemake --cores 2 studies          every study into {RESULTS}/studies/
#   snakemake --cores 2 studies_quick    tiny configurations into {RESULTS}/studies_quick/
#   snakemake --cores 2 publish_studies  the cited tables and figures into benchmarks/
# The rolling step and track studies run one job per rolled pass, two at a time on 2 cores;
# the others run their solves one after another in one job, so that no second solve of their
# own shares the machine with a timed one. And the wall times of a finished run's scenarios
# (scenario_timings), a target of its own too.


wildcard_constraints:
    study_set="|".join(STUDIES),
    table=step_tables(),


rule solve_scaling:
    input:
        scenarios=lambda wc: sorted({f"config/scenarios/{case['scenario']}.yaml"
                                     for case in study_settings(wc, "solve_scaling").values()}),
        code=code("scripts/studies/solve_scaling.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/solve_scaling.csv",
        figure=f"{RESULTS}/{{study_set}}/solve_scaling.png",
    params:
        cases=lambda wc: study_settings(wc, "solve_scaling"),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/studies/solve_scaling.py"


rule rolling_steps:
    input:
        scenario="config/scenarios/ch3_rolling_smooth.yaml",
        code=code("scripts/studies/rolling_steps.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/rolling_steps.csv",
    params:
        study=lambda wc: study_settings(wc, "rolling_steps"),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/studies/rolling_steps.py"


rule rolling_step_row:
    input:
        scenario=lambda wc: f"config/scenarios/{study_settings(wc, 'rolling_step_study')[wc.table]['scenario']}.yaml",
        code=code("scripts/studies/rolling_step_study.py"),
    output:
        row=f"{RESULTS}/{{study_set}}/work/{{table}}/{{run}}/step_{{fraction}}.csv",
    params:
        scenario=lambda wc: study_settings(wc, "rolling_step_study")[wc.table]["scenario"],
        run=step_run,
    wildcard_constraints:
        fraction=r"[0-9.e-]+",
    threads: 1
    resources:
        mem_mb=6000,
        runtime=90,
    script:
        "../scripts/studies/rolling_step_study.py"


rule rolling_step_study:
    input:
        rows=step_rows,
        code=code("scripts/studies/rolling_step_study.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/{{table}}.csv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/rolling_step_study.py"


rule rolling_track_row:
    input:
        scenario="config/scenarios/ch3_rolling_smooth.yaml",
        code=code("scripts/studies/rolling_track_study.py"),
    output:
        row=f"{RESULTS}/{{study_set}}/work/rolling_track_study/omega{{ratio}}_{{track}}_row.csv",
        profile=f"{RESULTS}/{{study_set}}/work/rolling_track_study/omega{{ratio}}_{{track}}_profile.csv",
    params:
        half_widths=lambda wc: study_settings(wc, "rolling_track_study")["half_widths"],
        track_mm=lambda wc: float(wc.track.removesuffix("mm")) if wc.track.endswith("mm") else None,
    wildcard_constraints:
        ratio=r"[0-9.]+",
        track=r"[0-9.]+(b|mm)",
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/studies/rolling_track_study.py"


rule rolling_track_study:
    input:
        rows=lambda wc: track_rows(wc, "row"),
        profiles=lambda wc: track_rows(wc, "profile"),
        code=code("scripts/studies/rolling_track_study.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/rolling_track_study.csv",
        profiles=f"{RESULTS}/{{study_set}}/rolling_track_profiles.csv",
    params:
        half_widths=lambda wc: study_settings(wc, "rolling_track_study")["half_widths"],
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/rolling_track_study.py"


rule rolling_steadiness_row:
    input:
        scenario="config/scenarios/ch3_rolling_smooth.yaml",
        force_of=lambda wc: steadiness_force_of(wc),
        code=code("scripts/studies/rolling_steadiness.py"),
    output:
        row=f"{RESULTS}/{{study_set}}/work/rolling_steadiness/{{run}}_row.csv",
        profile=f"{RESULTS}/{{study_set}}/work/rolling_steadiness/{{run}}_profile.csv",
        run=directory(f"{RESULTS}/{{study_set}}/work/rolling_steadiness/{{run}}"),
    params:
        study=lambda wc: study_settings(wc, "rolling_steadiness"),
        label=lambda wc: wc.run,
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/studies/rolling_steadiness.py"


rule rolling_steadiness:
    input:
        rows=lambda wc: steadiness_rows(wc, "row"),
        profiles=lambda wc: steadiness_rows(wc, "profile"),
        code=code("scripts/studies/rolling_steadiness_report.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/rolling_steadiness.csv",
        profiles=f"{RESULTS}/{{study_set}}/rolling_steadiness_profiles.csv",
        plot=f"{RESULTS}/{{study_set}}/rolling_steadiness.png",
    params:
        study=lambda wc: study_settings(wc, "rolling_steadiness"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/rolling_steadiness_report.py"


rule rolling_shakedown_row:
    input:
        scenario=lambda wc: f"config/scenarios/{study_settings(wc, 'rolling_shakedown')['scenario']}.yaml",
        code=code("scripts/studies/rolling_shakedown.py"),
    output:
        row=f"{RESULTS}/{{study_set}}/work/rolling_shakedown/p0_{{ratio}}k_row.csv",
        profile=f"{RESULTS}/{{study_set}}/work/rolling_shakedown/p0_{{ratio}}k_profile.csv",
        run=directory(f"{RESULTS}/{{study_set}}/work/rolling_shakedown/p0_{{ratio}}k"),
    wildcard_constraints:
        ratio=r"[0-9.]+",
    params:
        study=lambda wc: study_settings(wc, "rolling_shakedown"),
        ratio=lambda wc: float(wc.ratio),
        traction=False,
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/studies/rolling_shakedown.py"


# The study's tractive runs: its traction block's friction, tangential force and mesh.
use rule rolling_shakedown_row as rolling_shakedown_traction_row with:
    output:
        row=f"{RESULTS}/{{study_set}}/work/rolling_shakedown/p0_{{ratio}}k_traction_row.csv",
        profile=f"{RESULTS}/{{study_set}}/work/rolling_shakedown/p0_{{ratio}}k_traction_profile.csv",
        run=directory(f"{RESULTS}/{{study_set}}/work/rolling_shakedown/p0_{{ratio}}k_traction"),
    params:
        study=lambda wc: study_settings(wc, "rolling_shakedown"),
        ratio=lambda wc: float(wc.ratio),
        traction=True,


rule friction_steps:
    input:
        scenario=lambda wc: f"config/scenarios/{study_settings(wc, 'friction_steps')['scenario']}.yaml",
        code=code("scripts/studies/friction_steps.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/friction_steps.csv",
    params:
        study=lambda wc: study_settings(wc, "friction_steps"),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=60,
    script:
        "../scripts/studies/friction_steps.py"


rule rolling_shakedown:
    input:
        rows=lambda wc: shakedown_rows(wc, "row"),
        profiles=lambda wc: shakedown_rows(wc, "profile"),
        code=code("scripts/studies/rolling_shakedown_report.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/rolling_shakedown.csv",
        profiles=f"{RESULTS}/{{study_set}}/rolling_shakedown_profiles.csv",
        plot=f"{RESULTS}/{{study_set}}/rolling_shakedown.png",
    params:
        study=lambda wc: study_settings(wc, "rolling_shakedown"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/rolling_shakedown_report.py"


rule rough_grid_study:
    input:
        scenario=lambda wc: f"config/scenarios/{study_settings(wc, 'rough_grid_study')['scenario']}.yaml",
        code=code("scripts/studies/rough_grid_study.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/rough_grid_study.csv",
    params:
        study=lambda wc: study_settings(wc, "rough_grid_study"),
    threads: 1
    resources:
        mem_mb=8000,
        runtime=60,
    script:
        "../scripts/studies/rough_grid_study.py"


rule rolling_3d_steps:
    input:
        code=code("scripts/studies/rolling_3d_steps.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/rolling_3d_steps.csv",
        steps=f"{RESULTS}/{{study_set}}/rolling_3d_steps_steps.tsv",
    params:
        study=lambda wc: study_settings(wc, "rolling_3d_steps"),
    threads: 1
    resources:
        mem_mb=8000,
        runtime=120,
    script:
        "../scripts/studies/rolling_3d_steps.py"


rule ehl_check:
    input:
        scenario=lambda wc: f"config/scenarios/{study_settings(wc, 'ehl_check')['scenario']}.yaml",
        code=code("scripts/studies/ehl_check.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/ehl_check.csv",
    params:
        study=lambda wc: study_settings(wc, "ehl_check"),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/studies/ehl_check.py"


rule lubrication_sensitivity:
    input:
        scenarios=lambda wc: [f"config/scenarios/{name}.yaml"
                              for name in study_settings(wc, "lubrication_sensitivity")["scenarios"]],
        code=code("scripts/studies/lubrication_sensitivity.py"),
    output:
        table=f"{RESULTS}/{{study_set}}/lubrication_sensitivity.csv",
        figure=f"{RESULTS}/{{study_set}}/lubrication_sensitivity.png",
    params:
        study=lambda wc: study_settings(wc, "lubrication_sensitivity"),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/studies/lubrication_sensitivity.py"


rule studies:
    input:
        study_outputs("studies"),


rule studies_quick:
    input:
        study_outputs("studies_quick"),


rule publish_studies:
    """Runs the studies (those out of date), copies the tables and figures that the scenario
    files and docs/performance.md cite into benchmarks/, where they are committed, stamps
    those that changed and rewrites the pages (docs_pages.publish)."""
    input:
        published_studies,
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    run:
        from docs_pages import publish

        publish(input, ROOT)


rule scenario_timings:
    """`snakemake --cores 2 scenario_timings` with the --config of a finished run: the wall
    times of its scenarios (Snakemake would bring out-of-date results up to date first)."""
    input:
        summaries=expand(f"{RESULTS}/{{name}}/summary.json", name=RUN),
        frictions=friction_summaries(),
        code=code("scripts/studies/scenario_timings.py"),
    output:
        table=f"{RESULTS}/scenario_timings.csv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/scenario_timings.py"


rule rolling_passes:
    """`snakemake --cores 2 rolling_passes` with the --config of a finished run: per pass of
    each plane-strain rolling scenario, how steadily the track's middle rolled."""
    input:
        summaries=expand(f"{RESULTS}/{{name}}/summary.json", name=[n for n in RUN if family(n) == "rolling_contact"]),
        code=code("scripts/studies/rolling_passes.py"),
    output:
        table=f"{RESULTS}/rolling_passes.csv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/rolling_passes.py"


rule rough_cross_check:
    """`snakemake --cores 2 rough_cross_check` with the --config of a finished run: each rough
    static contact (Appendix B) beside its Tamaas EPIC cross-check."""
    input:
        summaries=expand(f"{RESULTS}/{{name}}/summary.json",
                         name=[n for n in RUN if family(n) == "static_contact" and rough_indentation(case(n))]),
        code=code("scripts/studies/rough_cross_check.py"),
    output:
        table=f"{RESULTS}/rough_cross_check.csv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/rough_cross_check.py"


rule halving:
    """`snakemake --cores 2 --config halving=true` (any run set): halving.csv, each run
    scenario with a `headline:` metric beside its variants with the element size and the
    step halved (runin.halving); `publish_halving` copies it to benchmarks/."""
    input:
        summaries=halving_summaries(),
        code=code("scripts/studies/halving_table.py"),
    output:
        table=f"{RESULTS}/halving.csv",
    params:
        headline=HEADLINE,
        variants=HALVED,
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/studies/halving_table.py"


rule publish_halving:
    """The halving table of a finished `halving=true` run (give the same --config) merged
    into benchmarks/halving.csv (its rows replace those of the same scenarios, each row with
    the commit that measured it), stamped, and the pages rewritten (docs_pages)."""
    input:
        f"{RESULTS}/halving.csv",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    run:
        from docs_pages import publish_halving

        publish_halving(Path(input[0]), ROOT)


# It writes into the working copy: never submitted to a cluster.
localrules:
    publish_studies,
    publish_halving,
