# Parameter sweeps of config/sweeps.yaml: each sweep fans out into chunk jobs (paths use chunk
# numbers, never parameter text) -- one chunk per sweep at the default scale, `chunk_size` points
# per chunk at sweep_scale=large -- grouped so thousands of tiny points are few cluster jobs.  A sweep
# of one chunk has no chunk job: its aggregate job computes the chunk itself.
rule sweep_chunk:
    output:
        "results/sweeps/{sweep}/chunk_{chunk}.csv",
    log:
        "logs/sweeps/{sweep}/chunk_{chunk}.log",
    benchmark:
        "logs/benchmarks/sweeps/{sweep}/chunk_{chunk}.tsv"
    wildcard_constraints:
        sweep="[A-Za-z0-9_]+",
        chunk="[0-9]+",
    group:
        "sweeps"
    conda:
        "../envs/subdiv.yaml"
    resources:
        runtime=15,
        mem_mb=1000,
    params:
        code=code_hash("sweep_chunk.py"),
        spec=sweep_spec,
        chunk_size=lambda wildcards: SWEEP_CHUNK_SIZES[wildcards.sweep],
        scale=SWEEP_SCALE,
        test_data=SWEEPS["test_data"],
    script:
        "../scripts/sweep_chunk.py"


rule sweep_aggregate:
    input:
        sweep_chunk_files,
    output:
        csv=report("results/sweeps/{sweep}.csv", category="Sweeps", caption="../report/sweep.rst"),
        pdf="results/sweeps/{sweep}.pdf",
        png=report("results/sweeps/{sweep}.png", category="Sweeps", caption="../report/sweep.rst"),
    log:
        "logs/sweeps/{sweep}.log",
    benchmark:
        "logs/benchmarks/sweeps/{sweep}.tsv"
    wildcard_constraints:
        sweep="[A-Za-z0-9_]+",
    conda:
        "../envs/subdiv.yaml"
    resources:
        runtime=10,
        mem_mb=1000,
    params:
        code=code_hash("sweep_aggregate.py"),
        spec=sweep_spec,
        # what the single chunk needs when the aggregate computes it (sweep_chunk_files is empty)
        chunk_size=lambda wildcards: SWEEP_CHUNK_SIZES[wildcards.sweep],
        scale=SWEEP_SCALE,
        test_data=SWEEPS["test_data"],
    script:
        "../scripts/sweep_aggregate.py"
