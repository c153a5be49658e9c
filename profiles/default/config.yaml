# Snakemake's workflow profile, read on every run: a run killed midway is started again
# with the same command, which redoes the jobs it left incomplete.
rerun-incomplete: true
# The rules with a run: block (runin.jobs: scenario resolution, closed-form GIWM models)
# run in a thread of this process instead of a new Snakemake process that parses the
# workflow again (4-5 s each against their 0.05 s of work).
force-use-threads: true
