# Local defaults, picked up automatically by `snakemake all`.
cores: all
show-failed-logs: true
printshellcmds: true
