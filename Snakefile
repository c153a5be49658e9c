# runin: running-in of rolling, sliding and rolling-sliding contacts.
# `snakemake --cores 2` runs the scenarios listed under `run:` in config/config.yaml.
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
