# Parameter sweeps of config/sweeps.yaml: each sweep fans out into chunk jobs (paths use chunk
# numbers, never parameter text), grouped so thousands of tiny points are few cluster jobs.
from subdiv.repro.sweeps import n_chunks, sweep_points


def _load_sweeps():
    try:
        data = load_yaml("config/sweeps.yaml")
        validate_schema(data, "config/schemas/sweeps.schema.yaml", "config/sweeps.yaml")
        scale = data["large_factor"] if config.get("sweep_scale", data["sweep_scale"]) == "large" else 1
        data["chunk_size"] = int(config.get("sweep_chunk_size", data["chunk_size"]))
        counts = {name: n_chunks(sweep_points(name, spec, scale), data["chunk_size"]) for name, spec in data["sweeps"].items()}
    except (ConfigError, SubdivError) as err:
        sys.exit(f"error: {err}")
    return data, scale, counts


from subdiv.errors import SubdivError

SWEEPS, SWEEP_SCALE, SWEEP_CHUNKS = _load_sweeps()
SWEEP_NAMES = [n for n in SWEEPS["sweeps"] if n in config.get("sweeps_enabled", list(SWEEPS["sweeps"]))]


def sweep_targets():
    return [f"results/sweeps/{n}.{ext}" for n in SWEEP_NAMES for ext in ["csv"] + FORMATS]


rule sweep_chunk:
    output:
        "results/sweeps/{sweep}/chunk_{chunk}.csv",
    params:
        spec=lambda wildcards: SWEEPS["sweeps"][wildcards.sweep],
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
        lambda wildcards: expand(
            "results/sweeps/{sweep}/chunk_{chunk}.csv", sweep=wildcards.sweep, chunk=range(SWEEP_CHUNKS[wildcards.sweep])
        ),
    output:
        csv=report("results/sweeps/{sweep}.csv", category="Sweeps", caption="../report/sweep.rst"),
        pdf="results/sweeps/{sweep}.pdf",
        png="results/sweeps/{sweep}.png",
    params:
        spec=lambda wildcards: SWEEPS["sweeps"][wildcards.sweep],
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
