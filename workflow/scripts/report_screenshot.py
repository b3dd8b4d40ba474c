"""results/report.png: the report in headless Chromium (subdiv.repro.browser)."""

from subdiv.repro.browser import screenshot
from subdiv.repro.script import run_job


def body(log):
    screenshot(
        snakemake.input[0], snakemake.output[0], width=snakemake.params.width, height=snakemake.params.height
    )


run_job(snakemake, body)
