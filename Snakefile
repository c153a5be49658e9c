# runin: running-in of rolling, sliding and rolling-sliding contacts.
# `snakemake --cores 2` runs the scenarios listed under `run:` in config/config.yaml.
from snakemake.utils import min_version

min_version("9.0")

configfile: "config/config.yaml"


include: "rules/common.smk"
include: "rules/resolve.smk"
include: "rules/static_contact.smk"
include: "rules/giwm.smk"
include: "rules/lubricated.smk"
include: "rules/sliding_wear.smk"
include: "rules/rolling_sliding.smk"
include: "rules/rough_sliding.smk"
include: "rules/rolling.smk"
include: "rules/validation.smk"
include: "rules/docs.smk"


rule all:
    input:
        final_outputs(),
    default_target: True
