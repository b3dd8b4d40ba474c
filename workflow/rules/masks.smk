# One exact JSON record per mask of config/masks.yaml: jobs depend on the masks they use only,
# so editing one mask reruns only what uses it (params changes are a rerun trigger).  The jobs
# run in the Snakemake process (a `run:` block, threads: `force-use-threads` in the default
# profile): 35 one-file jobs would otherwise pay 35 process start-ups.
import importlib.util

_EXPORT_SPEC = importlib.util.spec_from_file_location(
    "ternary_export_mask", os.path.join(workflow.basedir, "workflow", "scripts", "export_mask.py")
)
EXPORT_MASK = importlib.util.module_from_spec(_EXPORT_SPEC)
_EXPORT_SPEC.loader.exec_module(EXPORT_MASK)


rule export_mask:
    output:
        "results/masks/{mask}.json",
    log:
        "logs/masks/{mask}.log",
    wildcard_constraints:
        mask="[A-Za-z0-9_]+",
    localrule: True
    params:
        code=code_hash("export_mask.py"),
        spec=lambda wildcards: MASKS_CONFIG["masks"][wildcards.mask],
    run:
        EXPORT_MASK.export_mask(wildcards.mask, params.spec, output[0], log[0])
