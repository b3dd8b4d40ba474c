"""Reproduction layer of ternary-repro: what the Snakemake workflow calls.

The core (:mod:`subdiv` without ``repro``) never imports this package.  Every figure and table is
one entry of :data:`subdiv.repro.artifacts.REGISTRY`; ``workflow/scripts/*.py`` are thin calls into
these modules.

Modules
-------
artifacts          the artifact registry (paper, name, kind, outputs, config section, build function)
                   and :func:`~subdiv.repro.artifacts.run_artifact`
pitolli            every figure and table of Pitolli (2014)
alshammari         every figure and table of Alshammari et al. (2025)
table2             Alshammari Table 2: the maximum error on ``[0, 1/10]`` by the adaptive supremum
common             helpers shared by the two reproductions (polygons, limit curves, figure saving)
ledger             the claims ledger engine: registry of checker kinds, evaluate, verdicts, perturbation, ids, CLI
claims             ``python -m subdiv.repro.claims <id>`` (the command errata.md prints; runs the ledger CLI)
claim_args         reading a claim's arguments with one-line errors, helpers shared by the checkers
checks_algebra     checker kinds: mask algebra and identities (entries, properties, factor powers, symbols)
checks_smoothness  checker kinds: C^k certificates, contractivity intervals, exact C^k ranges
checks_shape       checker kinds: shape preservation (difference masks, kept signs, Conditions M and A)
checks_limits      checker kinds: limit values and examples (supports, reproduction, errors, result files)
checks_printed     checker kinds: printed data, tables and text (Table 2 readings, samples, labels)
checks_theorems    checker kinds: theorems and proof lines on seeded random exact instances
checks_accuracy    checker kinds for Alshammari Sects. 3-4 and Table 2 (accuracy, Lemma 1, readings)
checks_proofs      the ``proof_step`` kind: a displayed relation of a proof over exact refinement data
checks_regularity  checker kinds of the exact ``C^k`` ranges (a proven range the paper does not print)
referee            the referee files: distinct errata, referee notes, the coverage of each paper
theorems           randomised exact tests of Pitolli's Theorems 1 and 2 as literally stated
errata             ``results/errata.md`` and the README "Errata and findings" section
readme             regenerate or check the README "Findings" section
sweeps             parameter sweeps over mask families, chunked for Snakemake (local or Slurm)
regularity_curves  Hölder-regularity curves of one-parameter families and their exact ``C^k`` ranges
regularity_table   the closed-form regularity table: ``alpha(p)`` per piece, exact and printed ``C^k`` ranges
config             reading ``config/*.yaml`` with one-line errors (:class:`~subdiv.repro.config.ConfigError`)
validate           the parse-time checks of the whole configuration (above ``config``)
io                 atomic, deterministic writers (CSV/Markdown/LaTeX tables, JSON, table cells)
report             the self-contained HTML report
mathml             the papers' TeX as HTML with MathML (latex2mathml, offline), failures listed
browser            checking the report in headless Chromium
provenance         commit, versions, compiled kernel, platform, lock-file and config hashes
codehash           which ``subdiv`` sources a workflow script runs, hashed (rule ``code`` params)
script             glue for ``workflow/scripts``: logging, one-line errors, no partial outputs
runlock            which run holds a workflow directory; the Slurm jobs a killed run left behind
snakemake_fixes    workarounds for Snakemake behaviours (the message of a failed group job)
checkout           a copy of the repository without its generated state (tests and benchmarks)
"""
