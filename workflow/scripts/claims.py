"""The claims ledger, the distinct errata and our findings (subdiv.repro.ledger, subdiv.repro.referee)."""

from subdiv.repro.config import load_mask_file
from subdiv.repro.errata import errata_markdown
from subdiv.repro.io import atomic_write, csv_table
from subdiv.repro.ledger import FINDING_COLUMNS, LEDGER_COLUMNS, evaluate_claims, evaluate_findings
from subdiv.repro.referee import ERRATA_COLUMNS, errata_rows
from subdiv.repro.script import run_job


def body(log):
    masks = dict(load_mask_file(p)[:2] for p in snakemake.input.masks)
    results = {k: v for k, v in snakemake.input.items() if k != "masks"}
    ctx = {"masks": masks, "results": results, "max_L": snakemake.params.max_L}
    referee = dict(snakemake.params.referee)
    rows = evaluate_claims(
        snakemake.params.claims,
        ctx,
        progress=lambda i, n, cid: log(f"claim {i + 1}/{n}: {cid}"),
        referee=referee,
    )
    claims = {c["id"]: c for c in snakemake.params.claims}
    findings = evaluate_findings(snakemake.params.findings, {**ctx, "claims": claims})
    errata = errata_rows(referee, [dict(zip(LEDGER_COLUMNS, r)) for r in rows])
    atomic_write(snakemake.output.ledger, csv_table(LEDGER_COLUMNS, rows))
    atomic_write(snakemake.output.errata_csv, csv_table(ERRATA_COLUMNS, errata))
    atomic_write(snakemake.output.findings, csv_table(FINDING_COLUMNS, findings))
    atomic_write(snakemake.output.errata, errata_markdown(rows, findings, errata, referee["notes"]))


run_job(snakemake, body)
