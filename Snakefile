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

# One run per directory (subdiv.repro.runlock): beside a live run, or while a killed Slurm run's jobs
# still run, a new run (or --unlock) is refused in one line; Snakemake alone would call the live
# run's files incomplete and advise --rerun-incomplete, breaking both runs.  Jobs that Snakemake
# runs on a cluster node parse this file too (not the main process): they are not checked.
import atexit

from subdiv.errors import SubdivError
from subdiv.repro.runlock import check_directory_free, record_run, release_run

if workflow.is_main_process:
    try:
        check_directory_free(".")
    except SubdivError as err:
        sys.exit(f"error: {err}")

# A failed group job (sweep chunks on Slurm) would show `message: None` instead of e.g. Slurm's
# "sbatch: error: Memory specification can not be satisfied" (subdiv.repro.snakemake_fixes).
from subdiv.repro.snakemake_fixes import one_reevaluation_timer, show_group_job_messages

show_group_job_messages()
# ...and a 2-core rebuild would spend a large share of its main process's CPU re-evaluating
# waiting jobs, about once a second per job already finished (subdiv.repro.snakemake_fixes).
one_reevaluation_timer()


onstart:
    record_run(".", getattr(workflow.executor_plugin, "name", "local"))
    atexit.register(release_run, ".")


onsuccess:
    release_run(".")


onerror:
    release_run(".")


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


save_cache(CODE_HASH_CACHE)


rule all:
    default_target: True
    input:
        all_targets(),
