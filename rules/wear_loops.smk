# What the wear loops share: the chain of blocks and the boundary-element cross-check. Block
# k's inputs are block k-1's state and worn surface, so a killed run resumes from the last
# completed block; the cross-check runs the same contact and wear law on Tamaas' half-space
# beside the blocks. Both rules are templates that match no scenario: each wear family's
# rules file uses them (`use rule ... with:`) for its own scenarios, and the block runs its
# family's loop (the package's BLOCK_MODULE).


wildcard_constraints:
    block=r"\d\d",


rule wear_block:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        previous=previous_block,
        code=lambda wc: code("scripts/wear_block.py", block_module(wc.name)),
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
        name="(?!)",  # a template: each wear family uses it for its own scenarios
    params:
        loop=lambda wc: block_module(wc.name),
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/wear_block.py"


rule bem_crosscheck:
    input:
        resolved=f"{RESULTS}/{{name}}/resolved.yaml",
        code=code("scripts/bem_crosscheck.py"),
    output:
        history=f"{RESULTS}/{{name}}/bem.csv",
        pressure=f"{RESULTS}/{{name}}/bem_pressure.csv",
        timing=f"{RESULTS}/{{name}}/work/timing_bem.json",
    wildcard_constraints:
        name="(?!)",  # a template: each wear family with a cross-check uses it
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/bem_crosscheck.py"


