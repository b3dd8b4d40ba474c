"""Merge the curves' C^k ranges into results/regularity/exact_ranges.{json,csv}."""

import json
from pathlib import Path

from subdiv.repro.io import atomic_write, write_json
from subdiv.repro.regularity_curves import ranges_csv
from subdiv.repro.script import run_job


def body(log):
    entries = []
    for path in snakemake.input:
        entries += json.loads(Path(path).read_text(encoding="utf-8"))
    write_json(snakemake.output.json, entries)
    atomic_write(snakemake.output.csv, ranges_csv(entries))
    log(f"{len(entries)} ranges")


run_job(snakemake, body)
