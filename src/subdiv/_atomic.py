"""Atomic output files: a temporary name owned by one process, renamed into place, one-line errors.

- :func:`temporary_path` -- ``.<name>.tmp.<host>.<pid><suffix>`` beside the target: the host and the
  process that write it are in its name, so no other process mistakes it for its own.
- :func:`replaced_atomically` -- a context manager yielding that temporary path and renaming it to
  the target when the block succeeds; on any error it removes the temporary file, and an
  :class:`OSError` (disk full, no permission, file too large) -- also one that a writer's own
  cleanup then hid behind another exception -- becomes one line ``cannot write <target>: <reason>``
  (a :class:`~subdiv.errors.SubdivError`).
- :func:`stale_temporaries` -- the temporary files beside a target whose writing process is dead
  (a killed earlier attempt); those of live processes and of other hosts are never listed.
"""

from __future__ import annotations

import os
import re
import socket
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from .errors import SubdivError

__all__ = ["temporary_path", "replaced_atomically", "stale_temporaries", "write_error"]


def _host() -> str:
    return socket.gethostname().split(".")[0] or "localhost"


def temporary_path(path: str | os.PathLike[str]) -> Path:
    """The temporary name this process writes ``path`` under (same folder, hidden, same suffix).

    Examples
    --------
    >>> import os
    >>> tmp = temporary_path("results/t.csv")
    >>> tmp.name.startswith(".t.csv.tmp.") and tmp.name.endswith(f".{os.getpid()}.csv")
    True
    """
    path = Path(path)
    return path.with_name(f".{path.name}.tmp.{_host()}.{os.getpid()}{path.suffix}")


def write_error(path: str | os.PathLike[str], err: OSError) -> SubdivError:
    """The one-line error of a failed write of ``path``: ``cannot write <path>: <reason>``.

    Examples
    --------
    >>> import errno
    >>> str(write_error("results/t.csv", OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))))
    'cannot write results/t.csv: No space left on device'
    """
    reason = err.strerror or str(err) or type(err).__name__
    return SubdivError(f"cannot write {os.fspath(path)}: {reason}")


@contextmanager
def replaced_atomically(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Write ``path`` through a temporary file of this process; rename it into place on success.

    Parameters
    ----------
    path : str or PathLike
        The target file; missing parent folders are created.

    Yields
    ------
    Path
        The temporary path to write (:func:`temporary_path`).

    Raises
    ------
    SubdivError
        ``cannot write <path>: <reason>`` when creating the folder, writing or renaming fails
        with an :class:`OSError` (or with an exception raised while handling one); the temporary
        file is removed first.  Any other exception of the block propagates unchanged, also after
        removing the temporary file.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     with replaced_atomically(Path(folder) / "a.txt") as tmp:
    ...         _ = tmp.write_text("hello")
    ...     sorted(p.name for p in Path(folder).iterdir())
    ['a.txt']
    """
    path = Path(path)
    tmp = temporary_path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        yield tmp
        os.replace(tmp, path)
    except OSError as err:
        _remove(tmp)
        raise write_error(path, err) from err
    except Exception as err:
        _remove(tmp)
        cause = _failed_write(err)
        if cause is None:
            raise
        raise write_error(path, cause) from err
    except BaseException:
        _remove(tmp)
        raise


def _failed_write(err: BaseException) -> OSError | None:
    """The OSError behind ``err`` when ``err`` was raised while handling it (matplotlib's PDF and
    PNG writers fail again in their cleanup after a full disk: ``'Stream' object has no attribute
    'pos'``, ``'_idat' object has no attribute 'fileno'``)."""
    seen = 0
    cause = err.__cause__ or err.__context__
    while cause is not None and seen < 20:
        if isinstance(cause, OSError):
            return cause
        cause, seen = cause.__cause__ or cause.__context__, seen + 1
    return None


def _remove(tmp: Path) -> None:
    try:
        tmp.unlink(missing_ok=True)
    except OSError:  # the folder itself is gone or unreadable: nothing to remove
        pass


_OWNER = re.compile(r"\.tmp(?:\.(?P<host>[^.]+)\.)?(?P<pid>\d+)(?:\.[^.]*)?$")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, another user's
        return True
    return True


def stale_temporaries(path: str | os.PathLike[str]) -> list[Path]:
    """Temporary files of ``path`` left by a dead process of this host (safe to remove).

    A temporary file whose process still runs, or that another host wrote (its process cannot be
    checked from here), is not listed.  Names without a host (``.<name>.tmp<pid>``, the older form)
    count as written on this host.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     mine = temporary_path(Path(folder) / "a.csv"); _ = mine.write_text("partial")
    ...     dead = Path(folder) / f".a.csv.tmp.{_host()}.999999999.csv"; _ = dead.write_text("x")
    ...     [p.name == dead.name for p in stale_temporaries(Path(folder) / "a.csv")]
    [True]
    """
    path = Path(path)
    stale = []
    prefix = f".{path.name}.tmp"
    try:
        candidates = sorted(path.parent.glob(f"{_glob_escape(prefix)}*"))
    except OSError:
        return []
    for tmp in candidates:
        match = _OWNER.match(tmp.name[len(prefix) - len(".tmp") :])
        if match is None or match.group("host") not in (None, _host()):
            continue
        if not _alive(int(match.group("pid"))):
            stale.append(tmp)
    return stale


def _glob_escape(text: str) -> str:
    """``text`` with the glob specials ``*?[`` escaped (for :meth:`Path.glob`).

    Examples
    --------
    >>> _glob_escape("a[1]*.csv")
    'a[[]1][*].csv'
    """
    return re.sub(r"([*?\[])", r"[\1]", text)
