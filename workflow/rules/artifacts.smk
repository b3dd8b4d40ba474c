# Every figure and table of both papers: generic rules over {paper}/{name} that read the artifact
# registry (subdiv.repro.artifacts.REGISTRY) through the input functions of common.smk.  A new
# figure needs no rule: see config/README.md, "Adding a figure or table".


rule figure:
    input:
        masks=artifact_masks,
    output:
        pdf="results/{paper}/{name}.pdf",
        png=report(
            "results/{paper}/{name}.png",
            category="{paper}",
            subcategory="figures",
            caption="../report/figure.rst",
        ),
        json="results/{paper}/{name}.json",
    log:
        "logs/{paper}/{name}.log",
    benchmark:
        "logs/benchmarks/{paper}/{name}.tsv"
    wildcard_constraints:
        paper=PAPER_PATTERN,
        name=artifact_pattern("figure"),
    conda:
        "../envs/subdiv.yaml"
    params:
        code=artifact_code,
        spec=artifact_spec,
        max_L=config["max_L"],
        max_points=config["memory"]["max_points"],
    script:
        "../scripts/run_artifact.py"


rule table:
    input:
        masks=artifact_masks,
    output:
        csv=report(
            "results/{paper}/{name}.csv",
            category="{paper}",
            subcategory="tables",
            caption="../report/table.rst",
        ),
        md="results/{paper}/{name}.md",
        tex="results/{paper}/{name}.tex",
    log:
        "logs/{paper}/{name}.log",
    benchmark:
        "logs/benchmarks/{paper}/{name}.tsv"
    wildcard_constraints:
        paper=PAPER_PATTERN,
        name=artifact_pattern("table"),
    conda:
        "../envs/subdiv.yaml"
    params:
        code=artifact_code,
        spec=artifact_spec,
        published=artifact_published,
        max_L=config["max_L"],
        max_points=config["memory"]["max_points"],
    script:
        "../scripts/run_artifact.py"


# a table that also writes a JSON summary of what it shows
use rule table as table_with_summary with:
    output:
        csv=report(
            "results/{paper}/{name}.csv",
            category="{paper}",
            subcategory="tables",
            caption="../report/table.rst",
        ),
        md="results/{paper}/{name}.md",
        tex="results/{paper}/{name}.tex",
        json="results/{paper}/{name}.json",
    wildcard_constraints:
        paper=PAPER_PATTERN,
        name=artifact_pattern("table_with_summary"),
