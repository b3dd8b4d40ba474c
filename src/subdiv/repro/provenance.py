"""Provenance of a run: git commit, package versions, compiled kernel, platform, lock-file and
config hashes, precision, date.

- :func:`provenance` -- a JSON-ready dict: ``git_commit`` (``-dirty`` when tracked files differ
  from the commit; untracked files such as ``src/subdiv.egg-info`` do not count), ``python``,
  ``platform``, ``packages`` (installed versions), ``numba`` (version and whether the compiled
  refinement kernel ran here and agreed with the numpy path), ``lock_file`` and its ``sha256``,
  ``config_sha256`` over every config file plus one sha256 per file, ``precision``, ``date``.  The date is taken from ``SOURCE_DATE_EPOCH`` when
  set and otherwise recorded as "not recorded", so that two runs of the same commit and config are byte-identical.
- :func:`compiled_kernel` -- the ``numba`` entry: version and whether the compiled kernel ran.
- :data:`PACKAGES` -- the distributions whose versions are recorded.
"""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

__all__ = ["provenance", "PACKAGES"]

PACKAGES = [
    "subdiv",
    "numpy",
    "pandas",
    "matplotlib",
    "mpmath",
    "snakemake",
    "snakemake-executor-plugin-slurm",
    "PyYAML",
    "jsonschema",
    "Jinja2",
    "numba",
    "scipy",
    "python-flint",
]


def _git_state(cwd=None) -> tuple[str, list[str]]:
    """``HEAD`` with ``-dirty`` when a tracked file differs from it, and the paths that differ
    (untracked files, e.g. the ``src/subdiv.egg-info`` that ``pip install -e`` writes, or
    ``results/``, do not count)."""
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True, timeout=10, cwd=cwd
        )
        status = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
            cwd=cwd,
        ).stdout
        paths = sorted(line[3:].strip() for line in status.splitlines() if line.strip())
        return out.stdout.strip() + ("-dirty" if paths else ""), paths
    except (OSError, subprocess.SubprocessError):
        return "unknown (not a git checkout)", []


def _git_commit(cwd=None) -> str:
    return _git_state(cwd)[0]


def _sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def compiled_kernel() -> dict:
    """The numba version and whether the compiled kernel of :mod:`subdiv._kernels` runs here.

    The kernel is run once on a small fixed input and compared with the numpy path; a failure is
    recorded, not raised.

    Returns
    -------
    dict
        ``version`` (or ``"not installed"``) and ``compiled_kernel``: ``"ran (agrees with numpy)"``,
        ``"ran (DISAGREES with numpy)"``, ``"not used (...)"`` or ``"failed: ..."``.
    """
    import numpy as np

    from .. import _kernels

    try:
        version = metadata.version("numba")
    except metadata.PackageNotFoundError:
        version = "not installed"
    if _kernels.full_step_float is None:
        why = "SUBDIV_NO_NUMBA is set" if os.environ.get("SUBDIV_NO_NUMBA") else "numba not importable"
        return {"version": version, "compiled_kernel": f"not used ({why}): pure-numpy refinement"}
    coeffs = [1 / 3, 2 / 3, 1.0, 2 / 3, 1 / 3]
    values = np.arange(7, dtype=np.float64) ** 2
    up = np.zeros(3 * (len(values) - 1) + 1)
    up[::3] = values
    try:
        ok = np.array_equal(_kernels.full_step_float(values, coeffs, 3), np.convolve(up, coeffs))
    except Exception as err:  # noqa: BLE001 - recorded, not raised: provenance must be written
        return {"version": version, "compiled_kernel": f"failed: {type(err).__name__}: {err}"}
    return {
        "version": version,
        "compiled_kernel": "ran" + (" (agrees with numpy)" if ok else " (DISAGREES with numpy)"),
    }


def provenance(
    config_files, precision: dict, lock_file: str | Path | None = None, code_hash: str = ""
) -> dict:
    """Everything needed to say which code, inputs and settings produced the results.

    Parameters
    ----------
    config_files : iterable of str or Path
        Every file of ``config/`` that the run reads (hashed one by one and together, in sorted order).
    precision : dict
        The precision settings of the run, recorded as given.
    lock_file : str or Path, optional
        ``requirements.lock``; its sha256 is recorded (``"not found"`` if missing).
    code_hash : str, optional
        The hash of the ``subdiv`` code the run used (:func:`subdiv.repro.codehash.package_hash`).

    Returns
    -------
    dict
        JSON-ready: ``git_commit``, ``git_dirty_paths`` (the tracked files that differ from the
        commit), ``code_hash``, ``python``, ``platform``, ``packages``, ``numba``, ``lock_file``,
        ``config_sha256``, ``config_files``, ``precision`` and ``date`` (from
        ``SOURCE_DATE_EPOCH``, else a "not recorded" note).
    """
    digest = hashlib.sha256()
    for path in sorted(config_files):
        digest.update(str(path).encode())
        digest.update(Path(path).read_bytes())
    versions = {}
    for pkg in PACKAGES:
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = "not installed"
    commit, dirty_paths = _git_state()
    record = {
        "git_commit": commit,
        "git_dirty_paths": dirty_paths,
        "code_hash": code_hash or "not recorded",
        "python": f"{platform.python_implementation()} {platform.python_version()}",
        "platform": {
            "system": platform.system(),
            "release": platform.release(),
            "machine": platform.machine(),
            "libc": " ".join(platform.libc_ver()).strip() or "unknown",
        },
        "packages": versions,
        "numba": compiled_kernel(),
        "lock_file": {"path": str(lock_file), "sha256": _sha256(lock_file)}
        if lock_file and Path(lock_file).is_file()
        else {"path": str(lock_file) if lock_file else "", "sha256": "not found"},
        "config_sha256": digest.hexdigest(),
        "config_files": {str(p): _sha256(p) for p in sorted(config_files)},
        "precision": precision,
    }
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch and epoch.strip().isdigit():
        record["date"] = datetime.fromtimestamp(int(epoch), tz=UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    else:
        record["date"] = "not recorded (set SOURCE_DATE_EPOCH to record one reproducibly)"
    return record
