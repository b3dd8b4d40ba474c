"""results/report.html (subdiv.repro.report)."""

from subdiv.repro.io import atomic_write
from subdiv.repro.report import build_report
from subdiv.repro.script import run_job


def body(log):
    failures = []
    atomic_write(snakemake.output[0], build_report("results", snakemake.params.config, tex_failures=failures))
    for failure in failures:
        log(f"warning: formula shown as TeX source ({failure.reason}): {failure.tex}")


run_job(snakemake, body)
