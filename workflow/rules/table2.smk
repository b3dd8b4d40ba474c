# Alshammari et al. (2025) Table 2: one job per reading (adaptive supremum, proven bounds), then the table.


rule alshammari_table2_reading:
    output:
        "results/alshammari2025/table2/{variant}.json",
    log:
        "logs/alshammari2025/table2_{variant}.log",
    benchmark:
        "logs/benchmarks/alshammari2025/table2/{variant}.tsv"
    conda:
        "../envs/subdiv.yaml"
    resources:
        runtime=20,
        mem_mb=2000,
    params:
        code=code_hash("table2_reading.py"),
        variant=table2_variant,
        table2={k: v for k, v in config["alshammari2025"]["table2"].items() if k != "variants"},
        precision=config["precision"],
    script:
        "../scripts/table2_reading.py"


rule alshammari_table2:
    input:
        readings=expand("results/alshammari2025/table2/{variant}.json", variant=TABLE2_READINGS),
    output:
        csv=report(
            "results/alshammari2025/table2.csv",
            category="alshammari2025",
            subcategory="tables",
            caption="../report/table.rst",
        ),
        md="results/alshammari2025/table2.md",
        tex="results/alshammari2025/table2.tex",
        fit="results/alshammari2025/table2_fit.json",
        pdf="results/alshammari2025/table2.pdf",
        png="results/alshammari2025/table2.png",
    log:
        "logs/alshammari2025/table2.log",
    benchmark:
        "logs/benchmarks/alshammari2025/table2.tsv"
    conda:
        "../envs/subdiv.yaml"
    params:
        code=artifact_code(None, "alshammari2025", "table2"),
        artifact="alshammari2025/table2",
        spec={},
        published=CLAIMS_CONFIG["tables"][REGISTRY["alshammari2025", "table2"].published],
        max_L=config["max_L"],
        max_points=config["memory"]["max_points"],
    script:
        "../scripts/run_artifact.py"
