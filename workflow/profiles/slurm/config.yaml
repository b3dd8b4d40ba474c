# Slurm profile: snakemake --workflow-profile workflow/profiles/slurm [targets]
# Needs snakemake-executor-plugin-slurm (in requirements.lock; else pip install -e ".[slurm]").  Note: Snakemake imports
# every installed executor plugin at every start, before it reads any profile, and this plugin
# then runs `scontrol show config` (up to 10 s) if `sinfo` is on PATH -- on a machine with Slurm
# client tools whose slurm.conf names a controller that is not running, every snakemake call
# (this profile or not) waits that long; `.ci/slurm-down` moves the CI machine's file aside.
# Adjust to your cluster:
#   slurm_partition / slurm_account in default-resources, the per-rule runtime/mem_mb
#   (set-resources), and the group size (group-components) that bundles sweep chunks.
executor: slurm
jobs: 50
latency-wait: 30
rerun-incomplete: true
retries: 1
default-resources:
  runtime: 15          # minutes
  mem_mb: 1000
  cpus_per_task: 1
set-resources:
  alshammari_table2_reading:
    runtime: 30
    mem_mb: 2000
group-components:
  - sweeps=2           # sweep chunks per cluster job; a group sums its jobs' CPUs, so keep it <= CPUs per node
  - regularity=2       # regularity-curve chunks per cluster job (same rule)
# Without slurmdbd (accounting), sacct cannot see jobs finish; squeue works everywhere.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
slurm-no-account: true
# Every job of a run is named ternary-repro_<run uuid> (subdiv.repro.runlock.JOBNAME_PREFIX): after the
# driver is killed, workflow/scripts/recover.py finds and cancels exactly this directory's jobs.
slurm-jobname-prefix: ternary-repro
