"""The claims ledger and the errata (subdiv.repro.claims)."""
from subdiv.repro.claims import LEDGER_COLUMNS, evaluate_claims
from subdiv.repro.config import load_mask_file
from subdiv.repro.io import atomic_write, csv_table
from subdiv.repro.report import errata_markdown
from subdiv.repro.script import run_job


def body(log):
    masks = dict(load_mask_file(p)[:2] for p in snakemake.input.masks)
    results = {k: v for k, v in snakemake.input.items() if k != "masks"}
    ctx = {"masks": masks, "results": results, "max_L": snakemake.params.max_L}
    rows = evaluate_claims(snakemake.params.claims, ctx, progress=lambda i, n, cid: log(f"claim {i + 1}/{n}: {cid}"))
    atomic_write(snakemake.output.ledger, csv_table(LEDGER_COLUMNS, rows))
    atomic_write(snakemake.output.errata, errata_markdown(rows))


run_job(snakemake, body)
