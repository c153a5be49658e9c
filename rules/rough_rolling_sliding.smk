# Rolling-sliding wear of a ball with artificial asperities (runin.models.rough_rolling_sliding):
# the chain of blocks of rules/wear_loops.smk with asperity rows per block (block 1 writes
# the flat block's compliance, which every later block reads), and Tamaas running the same
# asperity loop beside it.


use rule wear_block as rough_rolling_sliding_block with:
    output:
        state=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/state.json",
        worn=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/worn.csv",
        rows=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/rows.csv",
        asperities=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/asperities.csv",
        pressure_start=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/pressure_start.csv",
        pressure_end=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/pressure_end.csv",
        fields=directory(f"{RESULTS}/{{name}}/work/wear/block_{{block}}/fe"),
        timing=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/timing.json",
    wildcard_constraints:
        name=names_of("rough_rolling_sliding_wear"),
    resources:
        mem_mb=4000,
        runtime=30,


use rule bem_crosscheck as rough_bem_crosscheck with:
    output:
        history=f"{RESULTS}/{{name}}/bem.csv",
        asperities=f"{RESULTS}/{{name}}/bem_asperities.csv",
        pressure=f"{RESULTS}/{{name}}/bem_pressure.csv",
        timing=f"{RESULTS}/{{name}}/work/timing_bem.json",
    wildcard_constraints:
        name=names_of("rough_rolling_sliding_wear"),


rule collect_rough_rolling_sliding:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        blocks=lambda wc: [f"{wear_block_dir(wc.name, b)}/state.json" for b in wear_blocks(wc.name)],
        bem=f"{RESULTS}/{{name}}/bem.csv",
        bem_asperities=f"{RESULTS}/{{name}}/bem_asperities.csv",
        bem_timing=f"{RESULTS}/{{name}}/work/timing_bem.json",
        code=code("scripts/collect_rough_wear.py"),
    output:
        history=f"{RESULTS}/{{name}}/history.csv",
        asperities=f"{RESULTS}/{{name}}/asperities.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        fields=directory(f"{RESULTS}/{{name}}/fields"),
    wildcard_constraints:
        name=names_of("rough_rolling_sliding_wear"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/collect_rough_wear.py"


rule plot_rough_rolling_sliding:
    input:
        history=f"{RESULTS}/{{name}}/history.csv",
        asperities=f"{RESULTS}/{{name}}/asperities.csv",
        bem_asperities=f"{RESULTS}/{{name}}/bem_asperities.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("scripts/runin/models/rough_rolling_sliding/jobs/plot.py"),
        captions=["scripts/runin/models/rough_rolling_sliding/captions/rough_rolling_sliding.rst", "scripts/runin/models/rough_rolling_sliding/captions/asperities.rst", "scripts/runin/models/rough_rolling_sliding/captions/rough_pressure_maps.rst", "scripts/runin/models/rough_rolling_sliding/captions/worn_asperities.rst"],
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../scripts/runin/models/rough_rolling_sliding/captions/rough_rolling_sliding.rst",
                    category="Rolling-sliding wear", subcategory="{name}"),
        asperities=report(f"{RESULTS}/{{name}}/asperities.png", caption="../scripts/runin/models/rough_rolling_sliding/captions/asperities.rst",
                          category="Rolling-sliding wear", subcategory="{name}"),
        maps=report(f"{RESULTS}/{{name}}/pressure_maps.png", caption="../scripts/runin/models/rough_rolling_sliding/captions/rough_pressure_maps.rst",
                    category="Rolling-sliding wear", subcategory="{name}"),
        profiles=report(f"{RESULTS}/{{name}}/worn_profiles.png", caption="../scripts/runin/models/rough_rolling_sliding/captions/worn_asperities.rst",
                        category="Rolling-sliding wear", subcategory="{name}"),
    wildcard_constraints:
        name=names_of("rough_rolling_sliding_wear"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/runin/models/rough_rolling_sliding/jobs/plot.py"
