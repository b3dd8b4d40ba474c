"""Write results/masks/<name>.json: the exact mask of one config/masks.yaml entry."""
from subdiv.repro.config import build_mask, mask_to_record
from subdiv.repro.io import write_json
from subdiv.repro.script import run_job


def body(log):
    name = snakemake.wildcards.mask
    mask = build_mask(name, snakemake.params.spec)
    write_json(snakemake.output[0], mask_to_record(name, mask, snakemake.params.spec))
    log(f"{name}: {len(mask)} coefficients")


run_job(snakemake, body)
