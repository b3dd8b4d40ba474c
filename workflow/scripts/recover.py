"""Recover a workflow directory after its Snakemake driver was killed (kill -9, lost login node).

    python workflow/scripts/recover.py            # from the checkout, with the same environment

1. Refuses (one line, exit 2) if the run that holds the directory is still alive.
2. Cancels the Slurm jobs the dead run left queued or running (``squeue``: this working directory
   and the profile's job-name prefix, ``subdiv.repro.runlock``) and waits until they have left the
   queue, so the rerun resubmits nothing that is still being computed.
3. Runs ``snakemake --unlock``.

Then rerun the same command with ``--rerun-incomplete`` (the Slurm profile sets it).  Not a
Snakemake ``script:``: it is run by hand, before Snakemake.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def main() -> int:
    workdir = Path.cwd()
    if not (workdir / "Snakefile").is_file():
        print(f"recover: error: {workdir} has no Snakefile; run this from the checkout", file=sys.stderr)
        return 2
    from subdiv.errors import SubdivError
    from subdiv.repro.runlock import RUN_RECORD, cancel_slurm_jobs

    try:
        cancelled = cancel_slurm_jobs(workdir)
    except SubdivError as err:
        print(f"recover: error: {err}", file=sys.stderr)
        return 2
    print(
        f"recover: cancelled {len(cancelled)} Slurm job(s) of the dead run"
        + (f": {' '.join(cancelled)}" if cancelled else "")
    )
    (workdir / RUN_RECORD).unlink(missing_ok=True)
    unlock = subprocess.run(
        [sys.executable, "-m", "snakemake", "--unlock"], cwd=workdir, capture_output=True, text=True
    )
    if unlock.returncode != 0:
        lines = (unlock.stderr or unlock.stdout).strip().splitlines()
        print(
            f"recover: error: snakemake --unlock failed: {lines[-1] if lines else unlock.returncode}",
            file=sys.stderr,
        )
        return 2
    print("recover: unlocked; now rerun the same command with --rerun-incomplete")
    return 0


if __name__ == "__main__":
    sys.exit(main())
