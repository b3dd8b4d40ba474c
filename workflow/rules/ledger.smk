# The claims ledger (results/claims.csv) and the errata (results/errata.md).


rule claims:
    input:
        masks=[mask_json(n) for n in MASK_NAMES],
        pitolli2014_fig5="results/pitolli2014/fig5.json",
        alshammari2025_fig5="results/alshammari2025/fig5.json",
        alshammari2025_fig6="results/alshammari2025/fig6.json",
        alshammari2025_table2_fit="results/alshammari2025/table2_fit.json",
    output:
        ledger=report("results/claims.csv", category="Ledger", caption="../report/ledger.rst"),
        errata="results/errata.md",
    params:
        claims=CLAIMS_CONFIG["claims"],
        max_L=config["max_L"],
    log:
        "logs/claims.log",
    conda:
        "../envs/subdiv.yaml"
    script:
        "../scripts/claims.py"
