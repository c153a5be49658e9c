# The generated documentation (scripts/docs_pages.py): docs/validation.md, docs/performance.md
# and the scenario table of README.md. Not part of `all`: it writes into the source tree.

DOCS_DATA = sorted(str(p.relative_to(ROOT)) for pattern in ("benchmarks/*.csv", "benchmarks/*.png",
                   "docs/figures/*.png", "config/scenarios/*.yaml") for p in ROOT.glob(pattern))


rule docs:
    """`snakemake --cores 2 docs`, with the --config of a finished run (profile, results, run):
    copies {RESULTS}/validation.csv to docs/data/validation.csv with the commit (`-dirty` when
    tracked files outside docs/ and README.md have changes), date, profile and scenarios of
    that run in docs/data/validation.meta.json, stamps the measurement files of benchmarks/ and
    docs/figures/ that changed since their stamp (docs/data/stamps.json), and rewrites the
    pages. It presumes the run has finished: the snapshot is the run's table, not a new run
    (Snakemake would bring an out-of-date table up to date first, as for any target).
    A changed benchmark CSV reruns it; with no run at hand, `.venv/bin/python
    scripts/docs_pages.py --stamp` stamps and rewrites from the committed snapshot alone.
    tests/test_docs.py checks the result."""
    input:
        validation=f"{RESULTS}/validation.csv",
        generator="scripts/docs_pages.py",
        data=DOCS_DATA,
    output:
        snapshot="docs/data/validation.csv",
        meta="docs/data/validation.meta.json",
        validation="docs/validation.md",
        performance="docs/performance.md",
    params:
        profile=PROFILE,
        run=RUN_NAMES,
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    run:
        from docs_pages import refresh

        refresh(Path(input.validation), params.profile, params.run, ROOT)


# It writes into the working copy: never submitted to a cluster.
localrules:
    docs,
