"""Workarounds for Snakemake behaviours the workflow depends on (applied by the ``Snakefile``).

- :func:`show_group_job_messages` -- a failed *group* job (the Slurm profile bundles sweep chunks
  into groups) is logged by Snakemake as ``Error in group ...`` with ``message: None`` for each of
  its jobs: the executor's message -- for a rejected submission Slurm's own ``sbatch: error: ...``
  -- is dropped.  After this call the message is logged too, as ``Error in group <id>: <message>``.
"""

from __future__ import annotations

from typing import Any

__all__ = ["show_group_job_messages"]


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
