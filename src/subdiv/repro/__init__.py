"""Reproduction layer of ternary-repro: what the Snakemake workflow calls.

Modules
-------
io          atomic, deterministic writers (CSV/Markdown/LaTeX tables, JSON, text)
config      loading and checking ``config/*.yaml`` with one-line errors
pitolli     every figure and table of Pitolli (2014)
alshammari  every figure and table of Alshammari et al. (2025), Table 2 in high precision
claims      the claims ledger: computes each claim of ``config/claims.yaml`` and compares
report      the self-contained HTML report
provenance  commit, versions, config hash, precision, date
"""
