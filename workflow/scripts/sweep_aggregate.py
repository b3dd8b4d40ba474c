"""Aggregate a sweep's chunks (or compute its single chunk) into results/sweeps/<name>.csv and its plot."""

from pathlib import Path

from subdiv.repro.io import atomic_write
from subdiv.repro.script import run_job
from subdiv.repro.sweeps import aggregate, plot_sweep, run_chunk


def body(log):
    p, sweep = snakemake.params, snakemake.wildcards.sweep
    # the chunk files, or -- a sweep of one chunk (the default scale) -- that chunk, computed here
    chunks = [Path(path).read_text(encoding="utf-8") for path in snakemake.input] or [
        run_chunk(sweep, p.spec, 0, p.chunk_size, p.scale, p.test_data, progress=log)
    ]
    text = aggregate(chunks, sweep)
    atomic_write(snakemake.output.csv, text)
    plot_sweep(
        snakemake.wildcards.sweep, snakemake.params.spec, text, [snakemake.output.pdf, snakemake.output.png]
    )


run_job(snakemake, body)
