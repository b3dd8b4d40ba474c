"""Compiled single-pass polyphase kernel for float64 refinement (optional numba).

- :func:`full_step_float` -- ``out[t] = sum_i a[t - m i] x[i]`` for a float64 array of shape
  ``(n,)`` or ``(n, d)`` (polygons in one pass), one write per output, no padded copy of the
  input (the edge rows check their bounds, the interior rows do not); compiled with numba when
  it is installed, else ``None``.
- :func:`threads_for` -- how many threads a step of ``n_out`` outputs gets: one below
  :data:`PARALLEL_MIN_OUTPUTS` (a parallel launch costs more than it saves, and on a busy
  machine a preempted worker stalls the whole step), else the cores of this process's affinity
  mask that other work leaves free (:func:`free_cores`: runnable tasks now and the load average).
- :func:`unrolled_source` / :func:`unrolled_module` -- the interior rows unrolled per (arity,
  taps) are generated code: written on first use into a per-user cache directory
  (:func:`cache_dirs`) under a name carrying a hash of the generated source and the numba
  version (a changed generator or numba never reuses a stale file), atomically (temporary file
  + :func:`os.replace`, so parallel jobs are safe), and imported from there with
  :mod:`importlib` so that numba's ``cache=True`` keeps the compiled code between processes.
  Nothing generated is committed.
- :data:`HAVE_NUMBA` -- whether the compiled kernel is in use.  Set the environment variable
  ``SUBDIV_NO_NUMBA=1`` to force the pure-numpy path of :mod:`subdiv.refine`.

This module imports numba; :mod:`subdiv.refine` imports it only when float64 data are refined.
Each output is computed independently in a fixed order (taps low to high), so results do not
depend on the number of threads.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import stat
import sys
import tempfile
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from types import ModuleType
from typing import Any, Protocol, TypeVar, cast

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "HAVE_NUMBA",
    "full_step_float",
    "MIN_POINTS",
    "PARALLEL_MIN_OUTPUTS",
    "free_cores",
    "threads_for",
    "UNROLLED",
    "unrolled_source",
    "unrolled_module",
    "cache_dirs",
]

Floats = NDArray[np.float64]

#: below this many input points the numpy path is used (no dispatch overhead to amortise), and
#: below this many outputs (times coordinates) the kernel runs on one thread
MIN_POINTS, PARALLEL_MIN_OUTPUTS = 512, 600_000


class FullStep(Protocol):
    """Signature of :func:`full_step_float`."""

    def __call__(
        self, values: Floats, coeffs: Sequence[float], arity: int, threads: int | None = None
    ) -> Floats: ...


full_step_float: FullStep | None = None  # replaced below by the compiled kernel when numba is available
HAVE_NUMBA = False


def free_cores() -> int:
    """Cores of this process's affinity mask that other work leaves free (at least one).

    Other work is the larger of the runnable tasks right now (``/proc/loadavg``, field 4, minus
    this one) and the 1-minute load average minus this process: the first sees a busy process
    that just started, the second smooths over momentary gaps."""
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # pragma: no cover - not Linux
        cores = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):  # pragma: no cover
        load = 0.0
    running = 1
    try:
        with open("/proc/loadavg", encoding="ascii") as fh:
            running = int(fh.read().split()[3].split("/")[0])
    except (OSError, ValueError, IndexError):  # pragma: no cover - not Linux
        pass
    others = max(running - 1, load - 1.0, 0.0)
    return max(1, min(cores, int(cores - others + 0.5)))


def threads_for(n_out: int, max_threads: int) -> int:
    """Threads for one refinement step of ``n_out`` output values."""
    if n_out < PARALLEL_MIN_OUTPUTS or max_threads <= 1:
        return 1
    return max(1, min(max_threads, free_cores(), n_out // (PARALLEL_MIN_OUTPUTS // 2)))


# ---------------------------------------------------------------- generated interior kernels
#: (arity, taps per phase) pairs with a fully unrolled interior kernel (:func:`unrolled_module`)
UNROLLED = [(m, n_j) for m in (1, 2, 3, 4) for n_j in range(1, 11)]

#: stem of the generated module's file name (``<stem>_<hash>.py``) and its module name
UNROLLED_STEM = "kernels_unrolled"


def unrolled_source() -> str:
    """Source of the generated module of unrolled interior kernels (``KERNELS[m, n_j]``).

    ``out2[q, r] = (((0 + p[r,0] x[q]) + p[r,1] x[q-1]) + ...)`` -- the same sum in the same
    order as the generic loop, with the taps and phases unrolled so the compiler keeps the
    window ``x[q], x[q-1], ...`` in registers (2-3x faster than the loop)."""
    out = [
        '"""Interior rows of the refinement kernel, unrolled per (arity, taps): generated by',
        "``subdiv._kernels.unrolled_source()`` into a cache directory; do not edit.",
        '"""',
        "",
        "import numba",
        "",
        "KERNELS = {}",
    ]
    for m, n_j in UNROLLED:
        out += ["", ""]
        out.append("@numba.njit(cache=True, nogil=True, boundscheck=False)")
        out.append(f"def k{m}_{n_j}(x, ph, out2, q0, q1):")
        out.append(
            "    "
            + ", ".join(f"p{r}_{j}" for r in range(m) for j in range(n_j))
            + " = "
            + ", ".join(f"ph[{r}, {j}]" for r in range(m) for j in range(n_j))
        )
        out.append("    for q in range(q0, q1):")
        for j in range(n_j):
            out.append(f"        x{j} = x[q - {j}]")
        for r in range(m):
            expr = "0.0"
            for j in range(n_j):
                expr = f"({expr} + p{r}_{j} * x{j})" if j else f"(0.0 + p{r}_0 * x0)"
            out.append(f"        out2[q, {r}] = {expr}")
        out += ["", ""]
        out.append(f"KERNELS[{m}, {n_j}] = k{m}_{n_j}")
    return "\n".join(out) + "\n"


def _unrolled_file_name(source: str, numba_version: str) -> str:
    digest = hashlib.sha256(f"{source}\0numba {numba_version}".encode()).hexdigest()[:16]
    return f"{UNROLLED_STEM}_{digest}.py"


def cache_dirs() -> list[Path]:
    """Where the generated module may live, in order of preference.

    ``$SUBDIV_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/subdiv`` (default ``~/.cache/subdiv``);
    then a per-user directory in the temporary directory (used when the first is not writable
    and does not hold the file already)."""
    env = os.environ.get("SUBDIV_CACHE_DIR")
    if env:
        first = Path(env)
    else:
        xdg = os.environ.get("XDG_CACHE_HOME")
        first = (Path(xdg) if xdg else Path.home() / ".cache") / "subdiv"
    uid = os.getuid() if hasattr(os, "getuid") else os.getpid()  # pragma: no branch
    return [first, Path(tempfile.gettempdir()) / f"subdiv-{uid}"]


def _private_dir(path: Path) -> bool:
    """A shared temporary directory is used only if this user owns it and nobody else can write
    to it (another user must not plant code that we import)."""
    try:
        path.mkdir(mode=0o700, exist_ok=True)
        st = path.stat()
    except OSError:
        return False
    owner_ok = not hasattr(os, "getuid") or st.st_uid == os.getuid()
    return owner_ok and not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


def _write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` via a temporary file in the same directory and :func:`os.replace`:
    readers see either no file or the whole file, and concurrent writers of the same text do not
    disturb each other."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _holds(path: Path, text: str) -> bool:
    try:
        return path.read_text(encoding="utf-8") == text
    except (OSError, UnicodeDecodeError):
        return False


def unrolled_path(numba_version: str | None = None) -> Path:
    """The generated module's file: reused when it already holds exactly :func:`unrolled_source`
    (also from a read-only directory), else (re)written in the first writable :func:`cache_dirs`
    entry.  ``numba_version`` defaults to the installed numba's."""
    if numba_version is None:
        import numba

        numba_version = str(numba.__version__)
    source = unrolled_source()
    name = _unrolled_file_name(source, numba_version)
    dirs = cache_dirs()
    for i, folder in enumerate(dirs):
        path = folder / name
        if i > 0 and not _private_dir(folder):
            continue
        if _holds(path, source):
            return path
        try:
            _write_atomically(path, source)
        except OSError:
            continue
        return path
    raise OSError(f"no writable cache directory for the generated kernels among {[str(d) for d in dirs]}")


def unrolled_module() -> ModuleType:
    """The generated module (written if needed, imported once per process)."""
    path = unrolled_path()
    name = f"subdiv._{path.stem}"
    module = sys.modules.get(name)
    if module is not None:
        return module
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:  # pragma: no cover - a .py path always has a loader
        raise ImportError(f"cannot import {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[name]
        raise
    return module


# ---------------------------------------------------------------- threads
_POOL: ThreadPoolExecutor | None = None


def _pool(threads: int) -> ThreadPoolExecutor:
    global _POOL
    if _POOL is None or _POOL._max_workers < threads - 1:
        _POOL = ThreadPoolExecutor(max_workers=max(threads - 1, 1), thread_name_prefix="subdiv-kernel")
    return _POOL


Kernel = Callable[..., None]


def _run_parts(fn: Kernel, lo: int, hi: int, threads: int, *args: Any) -> None:
    """``fn(*args, a, b)`` on ``threads`` slices of ``[lo, hi)``: this thread runs the first
    slice, pool threads the others (the kernels release the GIL)."""
    size = hi - lo
    cuts = [lo + size * p // threads for p in range(threads + 1)]
    futures = [_pool(threads).submit(fn, *args, cuts[p], cuts[p + 1]) for p in range(1, threads)]
    fn(*args, cuts[0], cuts[1])
    for f in futures:
        f.result()


# ---------------------------------------------------------------- the compiled kernel
_F = TypeVar("_F", bound=Callable[..., Any])

#: why the generic interior loop is used instead of the generated one (``None``: it is not)
UNROLLED_ERROR: str | None = None

if not os.environ.get("SUBDIV_NO_NUMBA"):
    try:
        import numba

        def _njit(fn: _F) -> _F:
            return cast(_F, numba.njit(cache=True, nogil=True, boundscheck=False)(fn))

        @_njit
        def _rows_1d(
            x: Floats, phases: Floats, out2: Floats, q0: int, q1: int, checked: bool
        ) -> None:  # pragma: no cover - compiled
            # out2[q, r] = sum_j phases[r, j] * x[q - j]   (output t = m q + r), j low to high
            n = x.shape[0]
            m, n_j = phases.shape
            for q in range(q0, q1):
                for r in range(m):
                    acc = 0.0
                    if checked:
                        for j in range(n_j):
                            i = q - j
                            if 0 <= i < n:
                                acc += phases[r, j] * x[i]
                    else:
                        for j in range(n_j):
                            acc += phases[r, j] * x[q - j]
                    out2[q, r] = acc

        @_njit
        def _rows_2d(
            x: Floats, phases: Floats, out3: Floats, q0: int, q1: int, checked: bool
        ) -> None:  # pragma: no cover - compiled
            n, d = x.shape
            m, n_j = phases.shape
            acc = np.empty(d)
            for q in range(q0, q1):
                for r in range(m):
                    acc[:] = 0.0
                    for j in range(n_j):
                        i = q - j
                        if checked and not (0 <= i < n):
                            continue
                        c = phases[r, j]
                        for k in range(d):
                            acc[k] += c * x[i, k]
                    for k in range(d):
                        out3[q, r, k] = acc[k]

        @_njit
        def _interior_1d(
            x: Floats, phases: Floats, out2: Floats, q0: int, q1: int
        ) -> None:  # pragma: no cover
            _rows_1d(x, phases, out2, q0, q1, False)

        @_njit
        def _interior_2d(
            x: Floats, phases: Floats, out3: Floats, q0: int, q1: int
        ) -> None:  # pragma: no cover
            _rows_2d(x, phases, out3, q0, q1, False)

        try:
            _UNROLLED: dict[tuple[int, int], Kernel] = dict(unrolled_module().KERNELS)
        except OSError as exc:  # pragma: no cover - no writable cache directory at all
            _UNROLLED, UNROLLED_ERROR = {}, str(exc)

        _PHASES: dict[tuple[tuple[float, ...], int], Floats] = {}

        def _phases(coeffs: Sequence[float], arity: int) -> Floats:
            key = (tuple(coeffs), arity)
            got = _PHASES.get(key)
            if got is None:
                n_j = -(-len(coeffs) // arity)
                got = np.zeros((arity, n_j))
                for idx, v in enumerate(coeffs):
                    got[idx % arity, idx // arity] = v
                if len(_PHASES) > 256:
                    _PHASES.clear()
                _PHASES[key] = got
            return got

        def _full_step_float(
            values: Floats, coeffs: Sequence[float], arity: int, threads: int | None = None
        ) -> Floats:
            """Full convolution of a float64 ``(n,)`` or ``(n, d)`` array with the mask (one pass)."""
            length = len(coeffs)
            phases = _phases(coeffs, arity)
            n_j = phases.shape[1]
            n = values.shape[0]
            x = np.ascontiguousarray(values, dtype=np.float64)
            n_q = n - 1 + n_j
            width = 1 if x.ndim == 1 else x.shape[1]
            n_out = arity * (n - 1) + length
            if threads is None:
                threads = threads_for(n_out * width, os.cpu_count() or 1)
            lo, hi = min(n_j - 1, n_q), max(n, n_j - 1)
            rows: Kernel
            interior: Kernel
            if x.ndim == 1:
                out = np.empty((n_q, arity))
                rows, interior = _rows_1d, _UNROLLED.get((arity, n_j), _interior_1d)
            else:
                out = np.empty((n_q, arity, width))
                rows, interior = _rows_2d, _interior_2d
            rows(x, phases, out, 0, lo, True)
            rows(x, phases, out, hi, n_q, True)
            if threads > 1 and hi - lo > threads:
                _run_parts(interior, lo, hi, threads, x, phases, out)
            else:
                interior(x, phases, out, lo, hi)
            return out.reshape((-1,) if x.ndim == 1 else (-1, width))[:n_out]

        full_step_float = _full_step_float
        HAVE_NUMBA = True
    except ImportError:  # pragma: no cover - depends on the environment
        full_step_float = None
