"""One chunk of a parameter sweep (subdiv.repro.sweeps.run_chunk)."""

from subdiv.repro.io import atomic_write
from subdiv.repro.script import run_job
from subdiv.repro.sweeps import run_chunk


def body(log):
    p = snakemake.params
    text = run_chunk(
        snakemake.wildcards.sweep,
        p.spec,
        int(snakemake.wildcards.chunk),
        p.chunk_size,
        p.scale,
        p.test_data,
        progress=log,
    )
    atomic_write(snakemake.output[0], text)


run_job(snakemake, body)
