"""Write results/masks/<name>.json: the exact mask of one config/masks.yaml entry.

Not a ``script:`` job: rule ``export_mask`` (workflow/rules/masks.smk) calls :func:`export_mask`
from its ``run:`` block, in the Snakemake process itself (``force-use-threads`` in the default
profile; a remote executor runs local jobs in threads anyway), so 35 masks cost no process
start-up while each mask stays its own job (editing one mask reruns only what uses it).
"""

from subdiv.repro.config import build_mask, mask_to_record
from subdiv.repro.io import write_json


def export_mask(name, spec, path, log_path):
    mask = build_mask(name, spec)
    write_json(path, mask_to_record(name, mask, spec))
    with open(log_path, "w", encoding="utf-8") as fh:
        fh.write(f"[export_mask] {name}: {len(mask)} coefficients\n")
