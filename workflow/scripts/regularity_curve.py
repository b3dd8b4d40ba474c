"""Aggregate a regularity curve (or compute its single chunk), solve its C^k range ends exactly, add them to the grid, plot."""

from pathlib import Path

from subdiv.repro.io import atomic_write, write_json
from subdiv.repro.regularity_curves import (
    add_points,
    aggregate,
    claimed_ranges,
    exact_ranges,
    plot_curve,
    run_chunk,
    special_points,
)
from subdiv.repro.regularity_table import switch_points
from subdiv.repro.script import run_job


def body(log):
    curve, p = snakemake.wildcards.curve, snakemake.params
    # the chunk files, or -- a curve of one chunk (the default scale) -- that chunk, computed here
    chunks = [Path(path).read_text(encoding="utf-8") for path in snakemake.input] or [
        run_chunk(curve, 0, p.chunk_size, p.points, progress=log)
    ]
    text = aggregate(chunks)
    entries = exact_ranges(curve, text, claimed_ranges(curve, snakemake.params.tables), progress=log)
    extra = sorted(set(special_points(curve, text, entries)) | set(switch_points(curve, text)))
    text = add_points(curve, text, extra)
    log(f"{len(extra)} special parameters (range ends, dominant-matrix changes) on the grid")
    atomic_write(snakemake.output.csv, text)
    write_json(snakemake.output.ranges, entries)
    plot_curve(curve, text, entries, [snakemake.output.pdf, snakemake.output.png], special=extra)


run_job(snakemake, body)
