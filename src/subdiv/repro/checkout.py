"""A copy of the repository without its generated state, for tests and benchmarks that run the
workflow somewhere else.

- :data:`GENERATED` -- the names left out: results, logs, Snakemake's state, virtual
  environments, caches, git, build metadata and the benchmarks.
- :func:`copy_checkout` -- copy a checkout to a new directory without them.
"""

from __future__ import annotations

import shutil
from pathlib import Path

__all__ = ["GENERATED", "copy_checkout"]

GENERATED = (
    "results",
    ".snakemake",
    "logs",
    ".venv",
    "venv",
    "__pycache__",
    ".git",
    ".pytest_cache",
    ".hypothesis",
    "*.egg-info",
    "benchmarks",
)


def copy_checkout(root: str | Path, dest: str | Path) -> Path:
    """Copy the checkout ``root`` to ``dest`` (which must not exist), leaving out :data:`GENERATED`.

    Symbolic links are copied as links.

    Examples
    --------
    >>> import tempfile
    >>> root = Path(tempfile.mkdtemp())
    >>> for name in ("Snakefile", "results/x.csv", "src/m.py"):
    ...     (root / name).parent.mkdir(parents=True, exist_ok=True)
    ...     _ = (root / name).write_text("")
    >>> sorted(p.relative_to(root / "copy").as_posix() for p in copy_checkout(root, root / "copy").rglob("*"))
    ['Snakefile', 'src', 'src/m.py']
    >>> shutil.rmtree(root)
    """
    dest = Path(dest)
    shutil.copytree(root, dest, ignore=shutil.ignore_patterns(*GENERATED), symlinks=True)
    return dest
