"""Write results/masks/<name>.json for every mask of config/masks.yaml (one exact record each)."""
from pathlib import Path

from subdiv.repro.config import build_mask, mask_to_record
from subdiv.repro.io import write_json
from subdiv.repro.script import run_job


def body(log):
    for path in snakemake.output:
        name = Path(path).stem
        spec = snakemake.params.specs[name]
        mask = build_mask(name, spec)
        write_json(path, mask_to_record(name, mask, spec))
        log(f"{name}: {len(mask)} coefficients")


run_job(snakemake, body)
