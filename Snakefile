# ternary-repro: regenerate every figure and table of Pitolli (2014) and Alshammari et al. (2025).
#   snakemake all            (cores come from workflow/profiles/default)
#   snakemake --cores all
from snakemake.utils import min_version

min_version("9.0")

import sys

from subdiv.repro.config import ConfigError, load_yaml

# Parse config/config.yaml ourselves first, so broken YAML gets one line naming file and line (the
# schema check of every config file, once, is in workflow/rules/common.smk).
try:
    load_yaml("config/config.yaml")
except ConfigError as err:
    sys.exit(f"error: {err}")


configfile: "config/config.yaml"

# workflow description of `snakemake --report report.zip`
report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/masks.smk"
include: "workflow/rules/artifacts.smk"
include: "workflow/rules/table2.smk"
include: "workflow/rules/sweeps.smk"
include: "workflow/rules/regularity.smk"
include: "workflow/rules/ledger.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        all_targets(),
