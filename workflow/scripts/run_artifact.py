"""One figure or table of one paper (subdiv.repro.artifacts.run_artifact)."""
from subdiv.errors import SubdivError
from subdiv.refine import set_memory_budget
from subdiv.repro.artifacts import run_artifact
from subdiv.repro.script import run_job


def body(log):
    paper = snakemake.params.paper
    artifact = snakemake.wildcards.get("fig") or snakemake.wildcards.get("table")
    outputs = {k: v for k, v in snakemake.output.items()}
    set_memory_budget(snakemake.params.max_points)
    log(f"building {paper} {artifact}")
    try:
        run_artifact(paper, artifact, snakemake.params.spec, list(snakemake.input.masks), outputs,
                     published=snakemake.params.get("published"), max_L=snakemake.params.max_L)
    except (SubdivError, KeyError) as err:
        detail = str(err) if isinstance(err, SubdivError) else f"missing key {err}"
        raise SubdivError(f"config/config.yaml: {paper}.{artifact}: {detail}") from None


run_job(snakemake, body)
