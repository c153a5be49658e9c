# runin: running-in of rolling, sliding and rolling-sliding contacts.
# `snakemake --cores 2` runs the scenarios `run:` names in config/config.yaml (the default set of
# `run_sets:`); `--config run=thesis` runs every thesis scenario.
from snakemake.utils import min_version

min_version("9.0")

configfile: "config/config.yaml"


# The plumbing, the resolve step and the chains the wear loops share; then each model
# package's rules file (rules/<package>.smk, as the model registry lists them); then the
# validation table across scenarios, the studies (targets of their own) and the generated
# documentation.
include: "rules/common.smk"
include: "rules/resolve.smk"
include: "rules/wear_loops.smk"


for rules_file in models.rules_files():

    include: rules_file


include: "rules/validation.smk"
include: "rules/studies.smk"
include: "rules/docs.smk"


rule all:
    input:
        final_outputs(),
    default_target: True


LEFT_OUT = left_out_of_thesis()


onsuccess:
    if LEFT_OUT:
        print(f"runin: this run left out the thesis scenarios {', '.join(LEFT_OUT)}; "
              f"`snakemake --cores 2 --config run=thesis` runs every thesis scenario "
              f"(docs/performance.md: wall time per scenario).")
