"""One chunk of a regularity curve (subdiv.repro.regularity_curves.run_chunk)."""

from subdiv.repro.io import atomic_write
from subdiv.repro.regularity_curves import run_chunk
from subdiv.repro.script import run_job


def body(log):
    p = snakemake.params
    text = run_chunk(
        snakemake.wildcards.curve, int(snakemake.wildcards.chunk), p.chunk_size, p.points, progress=log
    )
    atomic_write(snakemake.output[0], text)


run_job(snakemake, body)
