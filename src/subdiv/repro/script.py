"""Glue for ``workflow/scripts/*.py``: logging, progress, one-line errors, no partial outputs.

- :func:`run_job` -- call ``body(log)`` inside a Snakemake ``script:`` job; ``log(msg)`` writes a
  timestamp-free progress line to the rule's log file (and to stderr once the job has run for
  more than 2 s).  A user error (:class:`~subdiv.errors.SubdivError`) becomes one line
  ``error: ...`` and exit status 1, and every output already written by the job is removed.
  Temporary files left by an earlier attempt that was killed (``.<name>.tmp*`` beside each
  output) are removed before the job runs.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from ..errors import SubdivError

__all__ = ["run_job"]


def run_job(snakemake, body) -> None:
    """Run a workflow job body with logging and clean failure.

    Parameters
    ----------
    snakemake : snakemake.script.Snakemake
        The ``snakemake`` object of a ``script:`` job (``log``, ``output``, ``rule`` are used).
    body : callable
        ``body(log)``, where ``log(msg)`` writes ``[<rule>] msg`` to the log file (if the rule has
        one) and, after the first 2 s, to stderr.

    Raises
    ------
    SystemExit
        With status 1 after a :class:`~subdiv.errors.SubdivError` in ``body``: the message is
        written as ``error: ...`` to the log and stderr, and the job's outputs are removed.
        Other exceptions propagate unchanged.
    """
    log_path = Path(snakemake.log[0]) if snakemake.log else None
    if log_path:
        log_path.parent.mkdir(parents=True, exist_ok=True)
    fh = open(log_path, "w", encoding="utf-8") if log_path else None
    start = time.monotonic()
    rule = getattr(snakemake, "rule", "job")

    def log(msg: str) -> None:
        line = f"[{rule}] {msg}"
        if fh:
            fh.write(line + "\n")
            fh.flush()
        if time.monotonic() - start > 2:
            print(line, file=sys.stderr, flush=True)

    for out in snakemake.output:  # temporary files of an earlier, killed attempt of this job
        target = Path(out)
        for stale in target.parent.glob(f".{target.name}.tmp*"):
            stale.unlink(missing_ok=True)
    try:
        body(log)
        log(f"done in {time.monotonic() - start:.1f} s")
    except SubdivError as err:
        message = f"error: {err}"
        if fh:
            fh.write(message + "\n")
        print(message, file=sys.stderr)
        for out in snakemake.output:
            Path(out).unlink(missing_ok=True)
        sys.exit(1)
    finally:
        if fh:
            fh.close()
