# Parameter sweeps of config/sweeps.yaml: each sweep fans out into chunk jobs (paths use chunk
# numbers, never parameter text), grouped so thousands of tiny points are few cluster jobs.
rule sweep_chunk:
    output:
        "results/sweeps/{sweep}/chunk_{chunk}.csv",
    params:
        code=code_hash("sweep_chunk.py"),
        spec=sweep_spec,
        chunk_size=SWEEPS["chunk_size"],
        scale=SWEEP_SCALE,
        test_data=SWEEPS["test_data"],
    wildcard_constraints:
        sweep="[A-Za-z0-9_]+",
        chunk="[0-9]+",
    resources:
        runtime=15,
        mem_mb=1000,
    group:
        "sweeps"
    log:
        "logs/sweeps/{sweep}/chunk_{chunk}.log",
    conda:
        "../envs/subdiv.yaml"
    script:
        "../scripts/sweep_chunk.py"


rule sweep_aggregate:
    input:
        sweep_chunk_files,
    output:
        csv=report("results/sweeps/{sweep}.csv", category="Sweeps", caption="../report/sweep.rst"),
        pdf="results/sweeps/{sweep}.pdf",
        png=report("results/sweeps/{sweep}.png", category="Sweeps", caption="../report/sweep.rst"),
    params:
        code=code_hash("sweep_aggregate.py"),
        spec=sweep_spec,
    wildcard_constraints:
        sweep="[A-Za-z0-9_]+",
    resources:
        runtime=10,
        mem_mb=1000,
    log:
        "logs/sweeps/{sweep}.log",
    conda:
        "../envs/subdiv.yaml"
    script:
        "../scripts/sweep_aggregate.py"
