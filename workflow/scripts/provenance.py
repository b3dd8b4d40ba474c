"""results/provenance.json (subdiv.repro.provenance)."""

from subdiv.repro.io import write_json
from subdiv.repro.provenance import provenance
from subdiv.repro.script import run_job


def body(log):
    write_json(
        snakemake.output[0],
        provenance(
            list(snakemake.input.config),
            snakemake.params.precision,
            snakemake.input.lock,
            snakemake.params.code_all,
        ),
    )


run_job(snakemake, body)
