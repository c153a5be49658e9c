# Sliding wear of a pin: resolve -> block 1 -> block 2 -> ... -> collect -> plots. Each block
# meshes the worn pin, solves its contact in FreeFEM with the surface compliance, and runs
# its Archard increments; its inputs are the previous block's outputs, so a killed run
# resumes from the last completed block.

wildcard_constraints:
    block=r"\d\d",


def sliding_wear_targets(name):
    """The pin's plots, and the friction traction's effect where the scenario has friction."""
    outputs = [f"{RESULTS}/{name}/{plot}.png" for plot in plots_of("sliding_wear")]
    if has_friction(name):
        outputs.append(f"{RESULTS}/{name}/friction.png")
    return outputs


TARGETS["sliding_wear"] = sliding_wear_targets


def wear_blocks(name):
    return [f"{k:02d}" for k in range(1, case(name)["solver"]["wear_blocks"] + 1)]


def wear_block_dir(name, block):
    return f"{RESULTS}/{name}/work/wear/block_{block}"


def previous_block(wc):
    k = int(wc.block)
    return [] if k == 1 else [f"{wear_block_dir(wc.name, f'{k - 1:02d}')}/{f}" for f in ("state.json", "worn.csv")]


rule wear_block:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        previous=previous_block,
        code=code("scripts/wear_block.py"),
    output:
        state=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/state.json",
        worn=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/worn.csv",
        rows=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/rows.csv",
        pressure_start=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/pressure_start.csv",
        pressure_end=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/pressure_end.csv",
        fields=directory(f"{RESULTS}/{{name}}/work/wear/block_{{block}}/fe"),
        timing=f"{RESULTS}/{{name}}/work/wear/block_{{block}}/timing.json",
    log:
        f"{RESULTS}/{{name}}/logs/wear_block_{{block}}.freefem.log",
    wildcard_constraints:
        name=names_of("sliding_wear"),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/wear_block.py"


def has_friction(name):
    return bool(case(name).get("friction"))


rule friction_effect:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("scripts/friction_effect.py"),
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
        "../scripts/friction_effect.py"


rule collect_wear:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        blocks=lambda wc: [f"{wear_block_dir(wc.name, b)}/state.json" for b in wear_blocks(wc.name)],
        friction=lambda wc: [f"{RESULTS}/{wc.name}/friction.json"] if has_friction(wc.name) else [],
        code=code("scripts/collect_wear.py"),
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
        "../scripts/collect_wear.py"


rule plot_wear:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        history=f"{RESULTS}/{{name}}/history.csv",
        pressure=f"{RESULTS}/{{name}}/pressure.csv",
        summary=f"{RESULTS}/{{name}}/summary.json",
        code=code("scripts/plot_wear.py"),
    output:
        wear=report(f"{RESULTS}/{{name}}/wear.png", caption="../report/fe_wear.rst", category="Sliding wear",
                    subcategory="{name}"),
        pressure=report(f"{RESULTS}/{{name}}/pressure_distributions.png", caption="../report/wear_pressure.rst",
                        category="Sliding wear", subcategory="{name}"),
    wildcard_constraints:
        name=names_of("sliding_wear"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/plot_wear.py"


rule plot_friction:
    input:
        lines=f"{RESULTS}/{{name}}/friction_lines.csv",
        table=f"{RESULTS}/{{name}}/friction.csv",
        code=code("scripts/plot_friction.py"),
    output:
        report(f"{RESULTS}/{{name}}/friction.png", caption="../report/friction.rst", category="Sliding wear",
               subcategory="{name}"),
    wildcard_constraints:
        name=names_of("sliding_wear"),
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    script:
        "../scripts/plot_friction.py"
