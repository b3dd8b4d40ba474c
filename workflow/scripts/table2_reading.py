"""One reading (variant) of Alshammari Table 2: adaptive supremum with proven bounds (subdiv.repro.table2)."""

from subdiv.repro.io import write_json
from subdiv.repro.script import run_job
from subdiv.repro.table2 import SEARCH_DEFAULTS, table2_errors


def body(log):
    variant = snakemake.params.variant
    t2, prec = snakemake.params.table2, snakemake.params.precision
    search = {**SEARCH_DEFAULTS, **t2.get("search", {})}
    rows = []
    for i0 in variant.get("i0", t2["i0"]):
        rows += table2_errors(
            variant, i0_values=[i0], dps=prec["dps"], report_digits=prec["report_digits"], search=search
        )
        last = rows[-1]
        log(
            f"{variant['name']}: i0 = {i0}: g1 {last['g1_describe']} ({last['g1_cells']} cells), "
            f"g2 {last['g2_describe']} ({last['g2_cells']} cells)"
        )
    write_json(
        snakemake.output[0],
        {"name": variant["name"], "variant": variant, "rows": rows, "search": search, "dps": prec["dps"]},
    )


run_job(snakemake, body)
