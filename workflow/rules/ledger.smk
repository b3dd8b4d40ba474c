# The claims ledger (results/claims.csv), the distinct errata (results/errata.csv, .md) and our findings (results/findings.csv).


rule claims:
    input:
        unpack(ledger_inputs),
    output:
        ledger=report("results/claims.csv", category="Ledger", caption="../report/ledger.rst"),
        errata_csv="results/errata.csv",
        errata=report("results/errata.md", category="Ledger", caption="../report/errata.rst"),
        findings="results/findings.csv",
    log:
        "logs/claims.log",
    benchmark:
        "logs/benchmarks/claims.tsv"
    conda:
        "../envs/subdiv.yaml"
    params:
        code=code_hash("claims.py"),
        claims=[c for c in CLAIMS_CONFIG["claims"] if c["id"].split(":")[0] in PAPERS],
        findings=FINDINGS_CONFIG["findings"],
        referee={k: REFEREE[k] for k in ("errata", "notes")},
        max_L=config["max_L"],
    script:
        "../scripts/claims.py"
