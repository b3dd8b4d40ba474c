"""Glue for ``workflow/scripts/*.py``: logging, progress, one-line errors, no partial outputs.

- :func:`run_job` -- call ``body(log)`` inside a Snakemake ``script:`` job; ``log(msg)`` writes a
  timestamp-free progress line to the rule's log file (and to stderr once the job has run for
  more than 2 s).  A user error (:class:`~subdiv.errors.SubdivError`) becomes one line
  ``error: ...`` and exit status 1, and every output already written by the job is removed; so
  does an :class:`OSError` (disk full, no permission), naming the file.  The temporary files
  of an earlier attempt that was killed (``.<name>.tmp.<host>.<pid>*`` beside each output, of a
  process of this host that is dead) are removed before the job runs; those of a live process
  (another run writing the same output) are left alone.
- :func:`check_imported_subdiv` -- refuse (one line) to run the checkout's workflow with another
  checkout's ``subdiv``: the rules' code hashes read the checkout's ``src/subdiv``, so the jobs must
  run that code (or a byte-identical copy of it).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from .._atomic import stale_temporaries
from ..errors import SubdivError

__all__ = ["run_job", "check_imported_subdiv"]


def _package_files(package: Path) -> dict[str, Path]:
    return {
        p.relative_to(package).as_posix(): p
        for p in package.rglob("*")
        if p.is_file() and "__pycache__" not in p.parts and not p.name.startswith(".")
    }


def check_imported_subdiv(checkout: str | Path, imported: str | Path | None = None) -> None:
    """Refuse when the imported ``subdiv`` is not the checkout's ``src/subdiv`` (nor identical to it).

    Parameters
    ----------
    checkout : str or Path
        The root of the workflow's checkout (the folder of the ``Snakefile``).  Without a
        ``src/subdiv`` there (the workflow run against an installed package) nothing is checked.
    imported : str or Path, optional
        The folder of the imported package; default that of ``subdiv`` in this process.

    Raises
    ------
    SubdivError
        One line naming both folders, the first files that differ and the fix (``PYTHONPATH``).

    Examples
    --------
    >>> import subdiv
    >>> here = Path(subdiv.__file__).resolve().parents[2]
    >>> check_imported_subdiv(here)            # the checkout of the imported package: fine
    """
    expected = Path(checkout).resolve() / "src" / "subdiv"
    if not (expected / "__init__.py").is_file():
        return
    if imported is None:
        import subdiv

        imported = Path(subdiv.__file__).parent
    imported = Path(imported).resolve()
    if imported == expected:
        return
    ours, theirs = _package_files(expected), _package_files(imported)
    differ = sorted(
        name
        for name in ours.keys() | theirs.keys()
        if name not in ours or name not in theirs or ours[name].read_bytes() != theirs[name].read_bytes()
    )
    if not differ:
        return
    shown = ", ".join(differ[:3]) + (f" and {len(differ) - 3} more" if len(differ) > 3 else "")
    raise SubdivError(
        f"this job imports subdiv from {imported}, not this checkout's {expected} ({shown} differ), "
        f"so the rules' code hashes describe other code; run with PYTHONPATH={expected.parent}"
    )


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
        With status 1 after a :class:`~subdiv.errors.SubdivError` or an :class:`OSError` in
        ``body`` (or when :func:`check_imported_subdiv` refuses): the message is written as
        ``error: ...`` (naming the file, for an OSError) to the log and stderr, and the job's
        outputs are removed.  Other exceptions propagate unchanged.
    """
    log_path = Path(snakemake.log[0]) if snakemake.log else None
    fh = None
    start = time.monotonic()
    rule = getattr(snakemake, "rule", "job")

    def log(msg: str) -> None:
        line = f"[{rule}] {msg}"
        if fh:
            fh.write(line + "\n")
            fh.flush()
        if time.monotonic() - start > 2:
            print(line, file=sys.stderr, flush=True)

    def fail(message: str) -> None:
        if fh:
            try:
                fh.write(message + "\n")
            except OSError:
                pass
        print(message, file=sys.stderr)
        for out in snakemake.output:
            Path(out).unlink(missing_ok=True)
        sys.exit(1)

    try:
        if log_path:
            log_path.parent.mkdir(parents=True, exist_ok=True)
            fh = open(log_path, "w", encoding="utf-8")
        scriptdir = getattr(snakemake, "scriptdir", None)
        check_imported_subdiv(Path(scriptdir).resolve().parents[1] if scriptdir else Path.cwd())
        for out in snakemake.output:  # temporary files of an earlier, killed attempt of this job
            for stale in stale_temporaries(out):
                stale.unlink(missing_ok=True)
        body(log)
        log(f"done in {time.monotonic() - start:.1f} s")
    except SubdivError as err:
        fail(f"error: {err}")
    except OSError as err:  # disk full, no permission, ... outside the atomic writers
        where = f"{err.filename}: " if err.filename else ""
        fail(f"error: {where}{err.strerror or err}")
    finally:
        if fh:
            try:
                fh.close()
            except OSError:
                pass
