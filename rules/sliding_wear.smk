# Sliding wear of a smooth pin (runin.models.sliding_wear): resolve -> block 1 -> block 2 ->
# ... -> collect -> plots (the chain of rules/wear_loops.smk). Each block meshes the worn pin,
# solves its contact in FreeFEM with the surface compliance and runs its Archard increments.

use rule wear_block as sliding_wear_block with:
    wildcard_constraints:
        name=names_of("sliding_wear"),


rule friction_effect:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("scripts/runin/models/sliding_wear/jobs/friction_effect.py"),
    output:
        table=f"{RESULTS}/{{name}}/friction.csv",
        lines=f"{RESULTS}/{{name}}/friction_lines.csv",
        summary=f"{RESULTS}/{{name}}/friction.json",
        work=directory(f"{RESULTS}/{{name}}/work/friction"),
    params:
        profile=PROFILE,
    wildcard_constraints:
        name=names_of("sliding_wear"),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=30,
    script:
        "../scripts/runin/models/sliding_wear/jobs/friction_effect.py"


rule collect_wear:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        blocks=lambda wc: [f"{wear_block_dir(wc.name, b)}/state.json" for b in wear_blocks(wc.name)],
        friction=lambda wc: [f"{RESULTS}/{wc.name}/friction.json"] if has_friction(wc.name) else [],
        code=code("scripts/runin/models/sliding_wear/jobs/collect.py"),
    output:
        history=f"{RESULTS}/{{name}}/history.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        profiles=f"{RESULTS}/{{name}}/profiles.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
    wildcard_constraints:
        name=names_of("sliding_wear"),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/runin/models/sliding_wear/jobs/collect.py"


rule plot_wear:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        history=f"{RESULTS}/{{name}}/history.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=code("scripts/runin/models/sliding_wear/jobs/plot.py"),
        captions=["scripts/runin/models/sliding_wear/captions/fe_wear.rst", "scripts/runin/models/sliding_wear/captions/wear_pressure.rst"],
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../scripts/runin/models/sliding_wear/captions/fe_wear.rst", category="Sliding wear",
                    subcategory="{name}"),
        pressure=report(f"{RESULTS}/{{name}}/pressure_distributions.png", caption="../scripts/runin/models/sliding_wear/captions/wear_pressure.rst",
                        category="Sliding wear", subcategory="{name}"),
    wildcard_constraints:
        name=names_of("sliding_wear"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/runin/models/sliding_wear/jobs/plot.py"


rule plot_friction:
    input:
        lines=f"{RESULTS}/{{name}}/friction_lines.csv",
        table=f"{RESULTS}/{{name}}/friction.csv",
        code=code("scripts/runin/models/sliding_wear/jobs/plot_friction.py"),
        captions=["scripts/runin/models/sliding_wear/captions/friction.rst"],
    output:
        report(f"{RESULTS}/{{name}}/friction.png", caption="../scripts/runin/models/sliding_wear/captions/friction.rst", category="Sliding wear",
               subcategory="{name}"),
    wildcard_constraints:
        name=names_of("sliding_wear"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/runin/models/sliding_wear/jobs/plot_friction.py"
