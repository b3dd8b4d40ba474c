# The exact JSON record of every mask of config/masks.yaml, all in one job (35 one-file jobs cost
# ~35 process start-ups).  Consumers list the files as ancient() inputs -- so this job rerunning
# does not rerun them by itself -- and carry the specs of the masks they use (and this job's code
# hash) as params: editing one mask reruns exactly the jobs that use it.


rule export_masks:
    output:
        [mask_json(name) for name in MASK_NAMES],
    params:
        code=code_hash("export_masks.py"),
        specs={name: MASKS_CONFIG["masks"][name] for name in MASK_NAMES},
    log:
        "logs/masks.log",
    benchmark:
        "logs/benchmarks/export_masks.tsv"
    conda:
        "../envs/subdiv.yaml"
    localrule: True
    script:
        "../scripts/export_masks.py"
