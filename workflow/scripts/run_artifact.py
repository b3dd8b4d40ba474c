"""One figure or table of one paper (subdiv.repro.artifacts.run_artifact)."""
from subdiv.repro.artifacts import run_artifact
from subdiv.repro.script import run_job


def body(log):
    artifact = snakemake.wildcards.get("fig") or snakemake.wildcards.get("table")
    outputs = {k: v for k, v in snakemake.output.items()}
    log(f"building {snakemake.params.paper} {artifact}")
    run_artifact(snakemake.params.paper, artifact, snakemake.params.spec, list(snakemake.input.masks), outputs,
                 published=snakemake.params.get("published"), max_L=snakemake.params.max_L)


run_job(snakemake, body)
