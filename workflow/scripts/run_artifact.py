"""One figure or table of one paper (subdiv.repro.artifacts.run_artifact over the registry)."""

from subdiv.errors import SubdivError
from subdiv.repro.artifacts import REGISTRY, run_artifact
from subdiv.repro.script import run_job


def body(log):
    artifact = snakemake.params.get("artifact") or f"{snakemake.wildcards.paper}/{snakemake.wildcards.name}"
    paper, name = artifact.split("/")
    log(f"building {paper} {name}")
    try:
        run_artifact(
            paper,
            name,
            snakemake.params.spec,
            list(snakemake.input.get("masks", [])),
            dict(snakemake.output.items()),
            published=snakemake.params.get("published"),
            max_L=snakemake.params.max_L,
            max_points=snakemake.params.max_points,
            inputs=tuple(snakemake.input.get("readings", [])),
        )
    except (SubdivError, KeyError) as err:  # KeyError: a key the build function needs is not in its section
        section = REGISTRY[paper, name].section if (paper, name) in REGISTRY else None
        where = (
            f"config/config.yaml: {paper}.{section}"
            if section
            else f"{paper}/{name} (reads no config section)"
        )
        raise SubdivError(
            f"{where}: {err if isinstance(err, SubdivError) else f'missing key {err}'}"
        ) from None


run_job(snakemake, body)
