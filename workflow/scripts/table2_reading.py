"""One reading (variant) of Alshammari Table 2, certified (subdiv.repro.table2)."""
from subdiv.repro.io import write_json
from subdiv.repro.script import run_job
from subdiv.repro.table2 import table2_errors


def body(log):
    variant = snakemake.params.variant
    t2, prec = snakemake.params.table2, snakemake.params.precision
    rows = []
    for i0 in t2["i0"]:
        rows += table2_errors(variant, i0_values=[i0], k=t2["k"], dps=prec["dps"], extra_dps=prec["extra_dps"],
                              min_digits=prec["min_certified_digits"], report_digits=prec["report_digits"])
        log(f"{variant['name']}: i0 = {i0} done ({rows[-1]['g2_digits']} digits of g2 certified)")
    write_json(snakemake.output[0], {"name": variant["name"], "variant": variant, "rows": rows,
                                     "k": t2["k"], "dps": prec["dps"], "extra_dps": prec["extra_dps"]})


run_job(snakemake, body)
