"""Provenance of a run: git commit, package versions, config hash, precision, date.

- :func:`provenance` -- a JSON-ready dict.  The date is taken from ``SOURCE_DATE_EPOCH`` when
  set and otherwise left out, so that two runs of the same commit and config are byte-identical.
"""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

__all__ = ["provenance", "PACKAGES"]

PACKAGES = ["subdiv", "numpy", "pandas", "matplotlib", "mpmath", "snakemake", "snakemake-executor-plugin-slurm", "PyYAML"]


def _git_commit() -> str:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True, timeout=10)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True,
                               timeout=10).stdout.strip()
        return out.stdout.strip() + ("-dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown (not a git checkout)"


def provenance(config_files, precision: dict) -> dict:
    """Everything needed to say which code, inputs and settings produced the results."""
    digest = hashlib.sha256()
    for path in sorted(config_files):
        digest.update(Path(path).name.encode())
        digest.update(Path(path).read_bytes())
    versions = {}
    for pkg in PACKAGES:
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = "not installed"
    record = {
        "git_commit": _git_commit(),
        "python": platform.python_version(),
        "packages": versions,
        "config_sha256": digest.hexdigest(),
        "config_files": sorted(str(p) for p in config_files),
        "precision": precision,
    }
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch and epoch.strip().isdigit():
        record["date"] = datetime.fromtimestamp(int(epoch), tz=timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    else:
        record["date"] = "not recorded (set SOURCE_DATE_EPOCH to record one reproducibly)"
    return record
