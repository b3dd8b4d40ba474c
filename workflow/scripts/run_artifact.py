"""One figure or table of one paper (subdiv.repro.artifacts.run_artifact over the registry)."""
from subdiv.errors import SubdivError
from subdiv.repro.artifacts import run_artifact
from subdiv.repro.script import run_job


def body(log):
    artifact = snakemake.params.get("artifact") or f"{snakemake.wildcards.paper}/{snakemake.wildcards.name}"
    paper, name = artifact.split("/")
    log(f"building {paper} {name}")
    try:
        run_artifact(paper, name, snakemake.params.spec, list(snakemake.input.get("masks", [])),
                     dict(snakemake.output.items()), published=snakemake.params.get("published"),
                     max_L=snakemake.params.max_L, max_points=snakemake.params.max_points,
                     inputs=tuple(snakemake.input.get("readings", [])))
    except (SubdivError, KeyError) as err:
        detail = str(err) if isinstance(err, SubdivError) else f"missing key {err}"
        raise SubdivError(f"config/config.yaml: {paper}.{name}: {detail}") from None


run_job(snakemake, body)
