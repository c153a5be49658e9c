# Rolling-sliding wear of a smooth ball in 3D FE (runin.models.rolling_sliding): resolve ->
# block 1 -> block 2 -> ... -> collect -> plots, with the same contact and wear law on
# Tamaas' boundary elements beside the blocks (the chain and the cross-check of
# rules/wear_loops.smk). Each block meshes the worn body, writes its surface compliance in
# FreeFEM and runs its wear increments.


use rule wear_block as rolling_sliding_block with:
    wildcard_constraints:
        name=names_of("rolling_sliding_wear"),
    resources:
        mem_mb=4000,
        runtime=30,


use rule bem_crosscheck as rolling_sliding_bem with:
    wildcard_constraints:
        name=names_of("rolling_sliding_wear"),


rule collect_rolling_sliding:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        blocks=lambda wc: [f"{wear_block_dir(wc.name, b)}/state.json" for b in wear_blocks(wc.name)],
        bem=f"{RESULTS}/{{name}}/bem.csv",
        bem_timing=f"{RESULTS}/{{name}}/work/timing_bem.json",
        code=code("scripts/runin/models/rolling_sliding/jobs/collect.py"),
    output:
        history=f"{RESULTS}/{{name}}/history.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        fields=directory(f"{RESULTS}/{{name}}/fields"),
    wildcard_constraints:
        name=names_of("rolling_sliding_wear"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/rolling_sliding/jobs/collect.py"


rule plot_rolling_sliding:
    input:
        history=f"{RESULTS}/{{name}}/history.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=code("scripts/runin/models/rolling_sliding/jobs/plot.py"),
        captions=["scripts/runin/models/rolling_sliding/captions/fe_rolling_sliding.rst", "scripts/runin/models/rolling_sliding/captions/pressure_maps.rst", "scripts/runin/models/rolling_sliding/captions/worn_profiles.rst"],
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../scripts/runin/models/rolling_sliding/captions/fe_rolling_sliding.rst",
                    category="Rolling-sliding wear", subcategory="{name}"),
        maps=report(f"{RESULTS}/{{name}}/pressure_maps.png", caption="../scripts/runin/models/rolling_sliding/captions/pressure_maps.rst",
                    category="Rolling-sliding wear", subcategory="{name}"),
        profiles=report(f"{RESULTS}/{{name}}/worn_profiles.png", caption="../scripts/runin/models/rolling_sliding/captions/worn_profiles.rst",
                        category="Rolling-sliding wear", subcategory="{name}"),
    wildcard_constraints:
        name=names_of("rolling_sliding_wear"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/runin/models/rolling_sliding/jobs/plot.py"
