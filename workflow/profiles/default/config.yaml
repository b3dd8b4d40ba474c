# Local defaults, picked up automatically by `snakemake all`.
cores: all
show-failed-logs: true
# progress lines ("12 of 80 steps (15%) done") and errors only: no per-job rule blocks listing
# every input, no host line (`snakemake -p --quiet progress` or `--verbose` to see more)
quiet: [rules, host]
# jobs are picked greedily: the default ILP scheduler starts a CBC solver process whenever more
# jobs are ready than cores are free, CPU that a 2-core rebuild of ~50 jobs does not get back
scheduler: greedy
# `run:` jobs (export_mask: one small JSON file each) run in Snakemake's own process, in threads,
# instead of one new Snakemake process per job; `script:` jobs are new processes either way
force-use-threads: true
