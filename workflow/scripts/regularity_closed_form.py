"""The closed-form regularity table results/regularity/closed_form.{json,csv,md} (subdiv.repro.regularity_table)."""

import json
from pathlib import Path

from subdiv.repro.io import atomic_write, write_json
from subdiv.repro.regularity_table import closed_form, closed_form_csv, closed_form_md
from subdiv.repro.script import run_job


def body(log):
    ranges = json.loads(Path(snakemake.input.ranges).read_text(encoding="utf-8"))
    tables = []
    for curve, path in zip(snakemake.params.curves, snakemake.input.curves):
        table = closed_form(
            curve, Path(path).read_text(encoding="utf-8"), [e for e in ranges if e["curve"] == curve]
        )
        log(
            f"{curve}: {len(table['pieces'])} piece(s), closed form within the proven bounds at {table['checked']} points"
        )
        tables.append(table)
    write_json(snakemake.output.json, tables)
    atomic_write(snakemake.output.csv, closed_form_csv(tables))
    atomic_write(snakemake.output.md, closed_form_md(tables))


run_job(snakemake, body)
