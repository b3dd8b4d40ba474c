# Provenance record and the self-contained HTML report.


rule provenance:
    input:
        config=sorted(glob.glob("config/*.yaml") + glob.glob("config/*/*.yaml")),
        lock="requirements.lock",
    output:
        "results/provenance.json",
    log:
        "logs/provenance.log",
    benchmark:
        "logs/benchmarks/provenance.tsv"
    localrule: True
    conda:
        "../envs/subdiv.yaml"
    params:
        code=code_hash("provenance.py"),
        # every module of subdiv: the provenance describes the code of every job
        code_all=package_hash(SUBDIV_SRC),
        precision=config["precision"],
    script:
        "../scripts/provenance.py"


rule report_html:
    input:
        targets=[t for t in all_targets() if t not in ("results/report.html",)],
    output:
        report("results/report.html", category="Report", caption="../report/report.rst"),
    log:
        "logs/report.log",
    benchmark:
        "logs/benchmarks/report.tsv"
    conda:
        "../envs/subdiv.yaml"
    params:
        code=code_hash("report.py"),
        config={
            **config,
            "_claims": {
                c["id"]: {k: c[k] for k in ("kind", "property", "mask", "masks", "result") if k in c}
                for c in CLAIMS_CONFIG["claims"]
            },
        },
    script:
        "../scripts/report.py"


# A screenshot of the report in headless Chromium (not part of `all`: needs a browser).
#   snakemake results/report.png
rule report_screenshot:
    input:
        "results/report.html",
    output:
        "results/report.png",
    log:
        "logs/report_screenshot.log",
    localrule: True
    conda:
        "../envs/subdiv.yaml"
    params:
        code=code_hash("report_screenshot.py"),
        width=1280,
        height=1600,
    script:
        "../scripts/report_screenshot.py"
