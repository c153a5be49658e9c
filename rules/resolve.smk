# Resolve: each scenario's defaults filled in once, written to results/<name>/resolved.yaml,
# which every later job of the scenario reads (runin.resolve.load_resolved).


rule resolve:
    wildcard_constraints:
        name="[^/]+",
    input:
        lambda wc: scenario_files(wc.name),
        code=resolve_code,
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
        from runin.resolve import write_resolved

        write_resolved(wildcards.name, *RESOLVED[wildcards.name], params.profile, output[0])


# In the workflow's own process under any executor: a submitted job would cost more than the work.
localrules:
    resolve,
