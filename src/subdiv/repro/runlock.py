"""Which Snakemake run holds a workflow directory, and the Slurm jobs a killed run left behind.

Snakemake's own locks (``.snakemake/locks``) do not say whether the run that took them is still
alive: a second run started beside a live one is told that the files the first is writing are
"incomplete" and advised ``--rerun-incomplete`` (or ``--unlock``), and following that advice breaks
both runs.  The workflow therefore records its driver process here.

- :data:`RUN_RECORD` -- ``.snakemake/subdiv-run.json``: host, pid, process start time, executor and
  the Slurm job-name prefix of the run that holds the directory.
- :func:`record_run` / :func:`release_run` -- written when a run starts executing jobs (Snakemake's
  ``onstart``), removed when it ends (``onsuccess``/``onerror`` and at exit).
- :func:`check_directory_free` -- at parse time of every main Snakemake process: one line when a
  live run holds the directory, or when a killed Slurm run left jobs still queued or running
  (resubmitting them would compute the same chunks twice).
- :func:`slurm_jobs_of` -- the Slurm jobs of a directory (``squeue``: working directory and
  job-name prefix); :func:`cancel_slurm_jobs` cancels them and waits until they are gone
  (``workflow/scripts/recover.py``).
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import time
from pathlib import Path

from ..errors import SubdivError

__all__ = [
    "RUN_RECORD",
    "JOBNAME_PREFIX",
    "record_run",
    "release_run",
    "read_record",
    "holder_alive",
    "check_directory_free",
    "slurm_jobs_of",
    "cancel_slurm_jobs",
]

RUN_RECORD = Path(".snakemake") / "subdiv-run.json"
#: the ``slurm-jobname-prefix`` of ``workflow/profiles/slurm``: Slurm names every job of a run
#: ``<prefix>_<run uuid>``, so the jobs of this workflow are told apart from a user's other jobs
JOBNAME_PREFIX = "ternary-repro"


def _host() -> str:
    return socket.gethostname().split(".")[0] or "localhost"


def _start_ticks(pid: int) -> int | None:
    """Start time of a process in clock ticks since boot (Linux ``/proc``), else None."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    return int(stat.rpartition(")")[2].split()[19])


def record_run(workdir: str | Path, executor: str) -> Path:
    """Record this process as the run holding ``workdir`` (written atomically).

    Parameters
    ----------
    workdir : str or Path
        The workflow's working directory.
    executor : str
        The executor's name (``local``, ``slurm``, ...).

    Returns
    -------
    Path
        The record file.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = record_run(folder, "local")
    ...     read_record(folder)["executor"], release_run(folder), read_record(folder)
    ('local', None, None)
    """
    from .io import write_json

    pid = os.getpid()
    return write_json(
        Path(workdir) / RUN_RECORD,
        {
            "host": _host(),
            "pid": pid,
            "start_ticks": _start_ticks(pid),
            "executor": executor,
            "slurm_jobname_prefix": JOBNAME_PREFIX if executor == "slurm" else None,
            "started": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        },
    )


def read_record(workdir: str | Path) -> dict | None:
    """The record of the run that last held ``workdir`` (None if there is none or it is unreadable)."""
    try:
        record = json.loads((Path(workdir) / RUN_RECORD).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None


def release_run(workdir: str | Path) -> None:
    """Remove the record if this process wrote it (a later run's record is left alone)."""
    record = read_record(workdir)
    if record and record.get("host") == _host() and record.get("pid") == os.getpid():
        (Path(workdir) / RUN_RECORD).unlink(missing_ok=True)


def holder_alive(record: dict | None) -> bool:
    """Whether the recorded run is another process that still runs.

    A run on another host counts as alive (it cannot be checked from here).  The process start
    time is compared too, so a reused pid is not mistaken for the run.
    """
    if not record:
        return False
    if record.get("host") != _host():
        return True
    pid = record.get("pid")
    if not isinstance(pid, int) or pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    ticks = record.get("start_ticks")
    return ticks is None or _start_ticks(pid) in (None, ticks)


def slurm_jobs_of(workdir: str | Path, prefix: str = JOBNAME_PREFIX) -> list[dict[str, str]]:
    """The Slurm jobs (queued or running) submitted from ``workdir`` by this workflow.

    Parameters
    ----------
    workdir : str or Path
        The working directory the jobs were submitted from (Slurm's ``WorkDir``).
    prefix : str, optional
        The job-name prefix (:data:`JOBNAME_PREFIX`).

    Returns
    -------
    list of dict
        ``{"id", "name", "state", "comment"}`` per job (the comment names rule and wildcards);
        ``[]`` when ``squeue`` is not installed.

    Raises
    ------
    SubdivError
        When ``squeue`` is installed but does not answer (the jobs cannot be checked).
    """
    here = os.path.realpath(workdir)
    try:
        out = subprocess.run(
            ["squeue", "-h", "-u", str(os.getuid()), "-o", "%i|%j|%T|%Z|%k"],
            capture_output=True,
            text=True,
            timeout=30,
        )
    except FileNotFoundError:
        return []
    except (OSError, subprocess.TimeoutExpired) as err:
        raise SubdivError(f"squeue does not answer ({err}); cannot check the Slurm jobs of {here}") from err
    if out.returncode != 0:
        raise SubdivError(
            f"squeue failed: {out.stderr.strip() or out.returncode}; cannot check the Slurm jobs of {here}"
        )
    jobs = []
    for line in out.stdout.splitlines():
        parts = line.split("|", 4)
        if len(parts) == 5 and parts[1].startswith(prefix + "_") and os.path.realpath(parts[3]) == here:
            jobs.append({"id": parts[0], "name": parts[1], "state": parts[2], "comment": parts[4]})
    return jobs


def check_directory_free(workdir: str | Path) -> None:
    """Refuse (one line) to start while another run holds ``workdir`` or its Slurm jobs still run.

    Parameters
    ----------
    workdir : str or Path
        The workflow's working directory.

    Raises
    ------
    SubdivError
        When the recorded run is alive (on this host), or it is dead but was a Slurm run whose
        jobs are still queued or running (``python workflow/scripts/recover.py`` cancels them).

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     check_directory_free(folder)          # no record: free
    """
    record = read_record(workdir)
    if record is None:
        return
    where = f"pid {record.get('pid')} on {record.get('host')}, started {record.get('started')}"
    if holder_alive(record):
        raise SubdivError(
            f"another snakemake run ({where}) holds this directory and is still running; wait for it "
            f"or stop it (do not --unlock: that breaks it){'' if record.get('host') == _host() else f'; if it is dead, remove {RUN_RECORD}'}"
        )
    if record.get("executor") == "slurm":
        jobs = slurm_jobs_of(workdir, record.get("slurm_jobname_prefix") or JOBNAME_PREFIX)
        if jobs:
            ids = " ".join(job["id"] for job in jobs)
            raise SubdivError(
                f"the killed snakemake run ({where}) left {len(jobs)} Slurm job(s) running ({ids}); "
                f"run `python workflow/scripts/recover.py` to cancel them, then rerun with --rerun-incomplete"
            )


def cancel_slurm_jobs(workdir: str | Path, timeout: float = 120) -> list[str]:
    """Cancel the Slurm jobs of ``workdir`` (:func:`slurm_jobs_of`) and wait until none is left.

    Parameters
    ----------
    workdir : str or Path
        The workflow's working directory.
    timeout : float, optional
        Seconds to wait for the jobs to leave the queue.

    Returns
    -------
    list of str
        The ids of the jobs that were cancelled.

    Raises
    ------
    SubdivError
        When the recorded run is alive (its jobs are not a dead run's), ``scancel`` fails or the
        jobs do not leave the queue in time.
    """
    record = read_record(workdir) or {}
    if holder_alive(record):
        raise SubdivError(
            f"the snakemake run that holds this directory (pid {record.get('pid')} on "
            f"{record.get('host')}) is still running; stop it first"
        )
    prefix = record.get("slurm_jobname_prefix") or JOBNAME_PREFIX
    jobs = slurm_jobs_of(workdir, prefix)
    ids = [job["id"] for job in jobs]
    if ids:
        out = subprocess.run(["scancel", *ids], capture_output=True, text=True, timeout=60)
        if out.returncode != 0:
            raise SubdivError(f"scancel {' '.join(ids)} failed: {out.stderr.strip()}")
    deadline = time.monotonic() + timeout
    while slurm_jobs_of(workdir, prefix):
        if time.monotonic() > deadline:
            raise SubdivError(
                f"the cancelled Slurm jobs {' '.join(ids)} are still in the queue after {timeout:.0f} s"
            )
        time.sleep(1)
    return ids
