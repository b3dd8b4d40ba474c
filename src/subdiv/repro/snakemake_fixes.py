"""Workarounds for Snakemake behaviours the workflow depends on (applied by the ``Snakefile``).

- :func:`show_group_job_messages` -- a failed *group* job (the Slurm profile bundles sweep chunks
  into groups) is logged by Snakemake as ``Error in group ...`` with ``message: None`` for each of
  its jobs: the executor's message -- for a rejected submission Slurm's own ``sbatch: error: ...``
  -- is dropped.  After this call the message is logged too, as ``Error in group <id>: <message>``.
- :func:`one_reevaluation_timer` -- Snakemake's scheduler, on every pass of its loop that leaves
  jobs waiting for a free core, starts a new one-second timer that wakes the loop again (the
  ``--max-jobs-per-timespan`` check).  Every wake-up by a finished job starts one more chain of
  such timers, so after n finished jobs the loop runs about n times a second, re-evaluating the
  params of every waiting job each time: on a 2-core rebuild that is a large share of the main
  process's CPU.  After this call at most one timer is pending; a finished job still wakes the
  loop at once, and the rate limit is checked at least once a second as before.
"""

from __future__ import annotations

import threading
from typing import Any

__all__ = ["show_group_job_messages", "one_reevaluation_timer"]

_TIMER_LOCK = threading.Lock()


def show_group_job_messages() -> bool:
    """Make Snakemake log the message of a failed group job (once per process; idempotent).

    Returns
    -------
    bool
        True if Snakemake's group job class was found and wrapped (or already was), False if this
        Snakemake has none of that name (nothing changed).

    Examples
    --------
    >>> show_group_job_messages(), show_group_job_messages()
    (True, True)
    """
    try:
        from snakemake.jobs import GroupJob
        from snakemake.logging import logger
    except ImportError:  # pragma: no cover - another Snakemake layout
        return False
    original = GroupJob.log_error
    if getattr(original, "shows_message", False):
        return True

    def log_error(self: Any, msg: Any = None, *args: Any, **kwargs: Any) -> Any:
        if msg:
            logger.error(f"Error in group {self.groupid}: {str(msg).strip()}")
        return original(self, msg, *args, **kwargs)

    log_error.shows_message = True  # type: ignore[attr-defined]
    GroupJob.log_error = log_error  # type: ignore[method-assign]
    return True


def one_reevaluation_timer() -> bool:
    """Keep at most one pending re-evaluation timer in Snakemake's job scheduler (idempotent).

    Returns
    -------
    bool
        True if the scheduler's ``_schedule_reevalutation`` was found and replaced (or already
        was), False if this Snakemake has no such method (nothing changed).

    Examples
    --------
    >>> one_reevaluation_timer(), one_reevaluation_timer()
    (True, True)
    """
    try:
        from snakemake.scheduling.job_scheduler import JobScheduler
    except ImportError:  # pragma: no cover - another Snakemake layout
        return False
    original = getattr(JobScheduler, "_schedule_reevalutation", None)
    if original is None:  # pragma: no cover - another Snakemake version
        return False
    if getattr(original, "one_timer", False):
        return True

    def schedule_reevaluation(self: Any, delay: float) -> None:
        with _TIMER_LOCK:
            pending = getattr(self, "_subdiv_pending_timer", None)
            if pending is not None and pending.is_alive():
                return
            timer = threading.Timer(delay, self._open_jobs.release)
            timer.daemon = True  # a pending wake-up never holds the process at exit
            self._subdiv_pending_timer = timer
            timer.start()

    schedule_reevaluation.one_timer = True  # type: ignore[attr-defined]
    JobScheduler._schedule_reevalutation = schedule_reevaluation  # type: ignore[method-assign]
    return True
