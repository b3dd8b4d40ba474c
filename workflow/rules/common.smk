# Helpers shared by all rules: the checked configuration, target lists, input functions, code
# hashes.  Every check lives in subdiv.repro.config (one-line ConfigError); the artifact catalogue
# in subdiv.repro.artifacts.REGISTRY.
import glob
import os
import re
import sys

from subdiv.repro.artifacts import REGISTRY, artifacts_of, masks_used, names_of_kind
from subdiv.repro.codehash import load_cache, package_hash, save_cache, source_hash
from subdiv.repro.config import ConfigError
from subdiv.repro.validate import load_workflow_config

# The subdiv sources of this checkout (src/subdiv), else those of the installed package.
SUBDIV_SRC = (
    os.path.join(workflow.basedir, "src")
    if os.path.isfile(os.path.join(workflow.basedir, "src", "subdiv", "__init__.py"))
    else None
)


# What parsing the subdiv sources found, kept between runs by content (subdiv.repro.codehash):
# a start parses only the files that changed.  Written at the end of the Snakefile.
CODE_HASH_CACHE = os.path.join(".snakemake", "subdiv-codehash.json")
load_cache(CODE_HASH_CACHE)


def code_hash(script):
    """Hash of the subdiv modules a workflow script imports (subdiv.repro.codehash): a rule's
    `code` param, so editing src/subdiv reruns exactly the jobs that run the edited code."""
    return source_hash(os.path.join(workflow.basedir, "workflow", "scripts", script), SUBDIV_SRC)


# Every config file, schema-checked once (closed: a typo is an error naming the nearest key), every
# cross-reference resolved and every size bounded, here at parse time.
try:
    CONFIGS = load_workflow_config(".", config)
except ConfigError as err:
    sys.exit(f"error: {err}")

MASKS_CONFIG = CONFIGS["masks"]
CLAIMS_CONFIG = CONFIGS["claims"]
FINDINGS_CONFIG = CONFIGS["findings"]
REFEREE = CONFIGS["referee"]
SWEEPS = CONFIGS["sweeps"]
SWEEP_SCALE = CONFIGS["sweep_scale"]
SWEEP_CHUNKS = CONFIGS["sweep_chunks"]
SWEEP_CHUNK_SIZES = CONFIGS["sweep_chunk_sizes"]
SWEEP_NAMES = CONFIGS["sweep_names"]
REGULARITY = CONFIGS["regularity"]
REGULARITY_CURVES = CONFIGS["regularity_curves"]
REGULARITY_CHUNK_SIZE = CONFIGS["regularity_chunk_size"]
REGULARITY_CHUNKS = CONFIGS["regularity_chunks"]
MASK_NAMES = sorted(MASKS_CONFIG["masks"])
PAPERS = list(config["papers"])
FORMATS = list(config["formats"])

# The papers' captions and what was computed (config/captions.yaml), for results/report.html and
# the captions of `snakemake --report` (workflow/report/*.rst read them from snakemake.config).
# Added after validation, identically in every process (parse time), so no job reruns for it.
config["_captions"] = CONFIGS["captions"]
config["_sweeps"] = {n: SWEEPS["sweeps"][n] for n in SWEEP_NAMES}

PAPER_PATTERN = "|".join(re.escape(p) for p in sorted({p for p, _ in REGISTRY}))
REGULARITY_PATTERN = "|".join(REGULARITY_CURVES)


def artifact_pattern(kind):
    """Wildcard constraint of `name` in the rule that builds artifacts of `kind`."""
    return "|".join(re.escape(name) for name in names_of_kind(kind))


def mask_json(name):
    return f"results/masks/{name}.json"


def mask_inputs(names):
    """The exported mask files of ``names`` (one export_mask job each)."""
    return [mask_json(n) for n in names]


def _artifact(wildcards):
    key = (wildcards.paper, wildcards.name)
    if key not in REGISTRY:  # the name is an artifact of the other paper
        known = ", ".join(a.name for a in artifacts_of(wildcards.paper))
        raise ValueError(
            f"results/{wildcards.paper}/{wildcards.name}.*: {wildcards.paper} has no artifact "
            f"{wildcards.name!r} (subdiv.repro.artifacts.REGISTRY: {known})"
        )
    return REGISTRY[key]


def artifact_code(wildcards, paper=None, name=None):
    """Code hash of an artifact job: run_artifact.py and the module of its build function (the
    registry names it by text, so the import is not visible to code_hash)."""
    artifact = REGISTRY[paper, name] if paper else _artifact(wildcards)
    return code_hash("run_artifact.py") + source_hash(artifact.build.partition(":")[0], SUBDIV_SRC)


def artifact_spec(wildcards):
    """The config section an artifact reads."""
    return _artifact(wildcards).spec(config)


def artifact_published(wildcards):
    """The published table of config/claims.yaml an artifact prints beside its results."""
    key = _artifact(wildcards).published
    return CLAIMS_CONFIG["tables"][key] if key else None


def _artifact_mask_names(wildcards):
    artifact = _artifact(wildcards)
    return masks_used(artifact.spec(config), set(MASK_NAMES), artifact_published(wildcards))


def artifact_masks(wildcards):
    """The exported masks an artifact uses (its config section and published table name them)."""
    return mask_inputs(_artifact_mask_names(wildcards))


def regularity_chunk_files(wildcards):
    """The chunk files of one regularity curve; none when the curve is one chunk (the default
    scale): the curve's own job computes it, one process instead of two."""
    if REGULARITY_CHUNKS == 1:
        return []
    return [f"results/regularity/{wildcards.curve}/chunk_{i}.csv" for i in range(REGULARITY_CHUNKS)]


def sweep_spec(wildcards):
    """One sweep of config/sweeps.yaml."""
    return SWEEPS["sweeps"][wildcards.sweep]


def sweep_chunk_files(wildcards):
    """The chunk files of one sweep; none when the sweep is one chunk (the default scale): the
    aggregate job computes it, one process instead of two."""
    if SWEEP_CHUNKS[wildcards.sweep] == 1:
        return []
    return [f"results/sweeps/{wildcards.sweep}/chunk_{i}.csv" for i in range(SWEEP_CHUNKS[wildcards.sweep])]


TABLE2_READINGS = [v["name"] for v in config["alshammari2025"]["table2"]["variants"]]


def table2_variant(wildcards):
    """One reading of Alshammari Table 2 (config.yaml: alshammari2025.table2.variants)."""
    return next(v for v in config["alshammari2025"]["table2"]["variants"] if v["name"] == wildcards.variant)


def regularity_targets():
    out = [f"results/regularity/{c}.{ext}" for c in REGULARITY_CURVES for ext in ["csv"] + FORMATS]
    return out + [
        "results/regularity/exact_ranges.json",
        "results/regularity/exact_ranges.csv",
        "results/regularity/closed_form.json",
        "results/regularity/closed_form.csv",
        "results/regularity/closed_form.md",
    ]


def sweep_targets():
    return [f"results/sweeps/{n}.{ext}" for n in SWEEP_NAMES for ext in ["csv"] + FORMATS]


LEDGER_RESULTS = {
    "pitolli2014_fig5": ("pitolli2014", "results/pitolli2014/fig5.json"),
    "alshammari2025_fig5": ("alshammari2025", "results/alshammari2025/fig5.json"),
    "alshammari2025_fig6": ("alshammari2025", "results/alshammari2025/fig6.json"),
    "alshammari2025_table2_fit": ("alshammari2025", "results/alshammari2025/table2_fit.json"),
    # the JSR curves are built for both papers whatever `papers` selects
    "regularity_exact_ranges": (None, "results/regularity/exact_ranges.json"),
}


def ledger_inputs(wildcards):
    """Mask files and the results files that the claims of the selected papers read."""
    inputs = {"masks": mask_inputs(MASK_NAMES)}
    inputs.update(
        {key: path for key, (paper, path) in LEDGER_RESULTS.items() if paper is None or paper in PAPERS}
    )
    return inputs


def paper_targets(paper):
    """Every output of every artifact of one paper (registry order)."""
    return [path for artifact in artifacts_of(paper) for path in artifact.outputs(FORMATS)]


def all_targets():
    out = []
    for paper in PAPERS:
        out += paper_targets(paper)
    out += sweep_targets()
    out += regularity_targets()
    out += [
        "results/claims.csv",
        "results/errata.csv",
        "results/findings.csv",
        "results/errata.md",
        "results/provenance.json",
        "results/report.html",
    ]
    return out
