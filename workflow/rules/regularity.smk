# Hölder-regularity curves alpha(param) (subdiv.repro.regularity_curves): each curve fans out into
# chunk jobs (paths use curve names and chunk numbers, never parameter text; one chunk per curve at
# the default scale, `regularity.chunk_size` values per chunk at sweep_scale=large), grouped for Slurm;
# the per-curve job computes a single chunk itself (no chunk job), aggregates, plots and brackets the C^k range ends; one job merges the ranges.
rule regularity_chunk:
    output:
        "results/regularity/{curve}/chunk_{chunk}.csv",
    log:
        "logs/regularity/{curve}/chunk_{chunk}.log",
    benchmark:
        "logs/benchmarks/regularity/{curve}/chunk_{chunk}.tsv"
    wildcard_constraints:
        curve=REGULARITY_PATTERN,
        chunk="[0-9]+",
    group:
        "regularity"
    conda:
        "../envs/subdiv.yaml"
    resources:
        runtime=15,
        mem_mb=1000,
    params:
        code=code_hash("regularity_chunk.py"),
        points=REGULARITY["points"],
        chunk_size=REGULARITY_CHUNK_SIZE,
    script:
        "../scripts/regularity_chunk.py"


rule regularity_curve:
    input:
        regularity_chunk_files,
    output:
        csv=report(
            "results/regularity/{curve}.csv", category="Regularity", caption="../report/regularity.rst"
        ),
        pdf="results/regularity/{curve}.pdf",
        png="results/regularity/{curve}.png",
        ranges="results/regularity/{curve}.ranges.json",
    log:
        "logs/regularity/{curve}.log",
    benchmark:
        "logs/benchmarks/regularity/{curve}.tsv"
    wildcard_constraints:
        curve=REGULARITY_PATTERN,
    conda:
        "../envs/subdiv.yaml"
    resources:
        runtime=15,
        mem_mb=1000,
    params:
        code=code_hash("regularity_curve.py"),
        tables=CLAIMS_CONFIG["tables"],
        # what the single chunk needs when this job computes it (regularity_chunk_files is empty)
        points=REGULARITY["points"],
        chunk_size=REGULARITY_CHUNK_SIZE,
    script:
        "../scripts/regularity_curve.py"


rule regularity_ranges:
    input:
        expand("results/regularity/{curve}.ranges.json", curve=REGULARITY_CURVES),
    output:
        json="results/regularity/exact_ranges.json",
        csv="results/regularity/exact_ranges.csv",
    log:
        "logs/regularity/exact_ranges.log",
    benchmark:
        "logs/benchmarks/regularity/exact_ranges.tsv"
    conda:
        "../envs/subdiv.yaml"
    resources:
        runtime=5,
        mem_mb=500,
    params:
        code=code_hash("regularity_ranges.py"),
    script:
        "../scripts/regularity_ranges.py"


# alpha(param) in closed form piece by piece, with the exact C^k ranges beside the paper's
rule regularity_closed_form:
    input:
        curves=expand("results/regularity/{curve}.csv", curve=REGULARITY_CURVES),
        ranges="results/regularity/exact_ranges.json",
    output:
        json="results/regularity/closed_form.json",
        csv="results/regularity/closed_form.csv",
        md="results/regularity/closed_form.md",
    log:
        "logs/regularity/closed_form.log",
    conda:
        "../envs/subdiv.yaml"
    resources:
        runtime=10,
        mem_mb=1000,
    params:
        code=code_hash("regularity_closed_form.py"),
        curves=REGULARITY_CURVES,
    script:
        "../scripts/regularity_closed_form.py"
