"""Which source files of ``subdiv`` a workflow script runs, and one hash of them.

- :func:`module_files` -- the ``subdiv`` modules a script imports, transitively (found by
  reading ``import`` statements with :mod:`ast`; nothing is imported or executed), plus the
  package ``__init__`` files that importing them runs and the package data they read.
- :func:`source_hash` -- sha256 over those files (path and meaning), for a rule's ``params:``
  so that Snakemake (``--rerun-triggers params``, on by default) reruns exactly the jobs whose
  code changed.  A module counts by its syntax tree without docstrings (:func:`code_meaning`):
  editing a docstring, a comment or the layout reruns nothing.
- :func:`package_hash` -- the same over every file of the package (what ``results/provenance.json``
  describes).
- :func:`code_meaning` -- the bytes that stand for one file in the hashes.
- :func:`load_cache`, :func:`save_cache` -- keep what parsing found (imports, meaning) in a file,
  keyed by each file's content, so that a Snakemake start parses only the files that changed.
- :data:`PACKAGE_DATA` -- module -> glob patterns (beside the module) of the data files it reads.

Each Python file is parsed once per process and content; with the cache file, a Snakemake start
reads and hashes the sources (a few milliseconds) instead of parsing them (about a second).
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
import sys
from functools import cache
from pathlib import Path

from subdiv._atomic import replaced_atomically
from subdiv.errors import SubdivError

__all__ = [
    "module_files",
    "source_hash",
    "package_hash",
    "code_meaning",
    "load_cache",
    "save_cache",
    "PACKAGE_DATA",
]

PACKAGE = "subdiv"
# package data read at run time by a module (relative to the module's directory)
PACKAGE_DATA = {"subdiv.repro.report": ["templates/*"]}


def _src_root() -> Path:
    return Path(__file__).resolve().parents[2]  # .../src


def _module_path(name: str, root: Path) -> Path | None:
    base = root.joinpath(*name.split("."))
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    return None


# One parse of a Python file: its import statements as (level, module, names) and the sha256 of its
# docstring-free syntax tree.  Keyed by the sha256 of the file's bytes and the Python version (the
# syntax tree's dump differs between versions), so an entry is never stale.
_ImportRecord = tuple[int, str, tuple[str, ...]]
_PARSED: dict[str, tuple[tuple[_ImportRecord, ...], str]] = {}
_CACHE_VERSION = 1
_LOADED: set[str] = set()  # keys read from a cache file (save_cache writes only when there are others)


def _content_key(data: bytes) -> str:
    return f"{sys.version_info[0]}.{sys.version_info[1]}:{hashlib.sha256(data).hexdigest()}"


@cache
def _read(path: str, mtime_ns: int, size: int) -> tuple[str, bytes]:
    data = Path(path).read_bytes()
    return _content_key(data), data


def _parsed(path: Path) -> tuple[tuple[_ImportRecord, ...], str]:
    name = os.path.abspath(path)
    stat = os.stat(name)
    key, data = _read(name, stat.st_mtime_ns, stat.st_size)
    if key not in _PARSED:
        tree = ast.parse(data.decode("utf-8"), str(path))
        records: list[_ImportRecord] = []
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                records.append((0, "", tuple(a.name for a in node.names)))
            elif isinstance(node, ast.ImportFrom):
                records.append((node.level, node.module or "", tuple(a.name for a in node.names)))
        meaning = hashlib.sha256(ast.dump(_strip_docstrings(tree)).encode()).hexdigest()
        _PARSED[key] = (tuple(records), meaning)
    return _PARSED[key]


def _imports(path: Path, module: str, root: Path) -> frozenset[str]:
    """Dotted names of ``subdiv`` modules (or candidate modules) imported by one file."""
    stat = os.stat(path)
    return _resolved_imports(path, module, stat.st_mtime_ns, stat.st_size)


@cache
def _resolved_imports(path: Path, module: str, mtime_ns: int, size: int) -> frozenset[str]:
    is_pkg = path.name == "__init__.py"
    package = module if is_pkg else module.rpartition(".")[0]
    found = set()
    for level, name, names in _parsed(path)[0]:
        if level == 0 and not name:  # `import a, b`
            found.update(names)
            continue
        if level:
            parts = package.split(".")
            base = ".".join(parts[: len(parts) - (level - 1)])
            base = f"{base}.{name}" if name else base
        else:
            base = name
        found.add(base)
        found.update(f"{base}.{a}" for a in names)  # `from pkg import module`
    return frozenset(n for n in found if n == PACKAGE or n.startswith(PACKAGE + "."))


def _with_parents(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


@cache
def _closure(start: str, root: str) -> tuple[str, ...]:
    rootp = Path(root)
    script = Path(start)
    todo = sorted(_imports(script, "__main__", rootp)) if script.is_file() else [start]
    seen: dict[str, Path] = {}
    while todo:
        name = todo.pop()
        for mod in _with_parents(name):
            if mod in seen:
                continue
            path = _module_path(mod, rootp)
            if path is None:
                continue  # an attribute, not a module
            seen[mod] = path
            todo.extend(sorted(_imports(path, mod, rootp)))
    files = set(seen.values())
    for mod, patterns in PACKAGE_DATA.items():
        if mod in seen:
            for pattern in patterns:
                files.update(p for p in seen[mod].parent.glob(pattern) if p.is_file())
    return tuple(sorted(str(p) for p in files))


def module_files(script: str | Path, root: str | Path | None = None) -> list[Path]:
    """The ``subdiv`` source files that ``script`` runs when it is executed.

    Parameters
    ----------
    script : str or Path
        A path to a ``.py`` file, or a dotted module name (``"subdiv.rational"``).
    root : str or Path, optional
        The folder holding the ``subdiv`` package; default this checkout's ``src``.

    Returns
    -------
    list of Path
        Sorted: every module imported transitively (every ``import`` statement counts, also
        conditional ones), the package ``__init__`` files on the way, and the
        :data:`PACKAGE_DATA` files of those modules.

    Examples
    --------
    >>> files = module_files("subdiv.errors")
    >>> "errors.py" in [p.name for p in files], files == sorted(files)
    (True, True)
    """
    root = Path(root) if root else _src_root()
    start = str(Path(script).resolve()) if Path(script).suffix == ".py" else str(script)
    return [Path(p) for p in _closure(start, str(root.resolve()))]


def source_hash(script: str | Path, root: str | Path | None = None) -> str:
    """A short sha256 of the ``subdiv`` sources a script runs.

    Parameters
    ----------
    script : str or Path
        As for :func:`module_files`.
    root : str or Path, optional
        As for :func:`module_files`.

    Returns
    -------
    str
        The first 16 hex digits of the sha256 over each file's path (relative to ``root``) and bytes.

    Examples
    --------
    >>> len(source_hash("subdiv.rational"))
    16
    """
    root = Path(root) if root else _src_root()
    return _digest(module_files(script, root), root)


def _digest(files, root: Path) -> str:
    digest = hashlib.sha256()
    root = root.resolve()
    for path in files:
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(b"\0")
        digest.update(code_meaning(path))
    return digest.hexdigest()[:16]


def _strip_docstrings(tree: ast.AST) -> ast.AST:
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if (
                body
                and isinstance(body[0], ast.Expr)
                and isinstance(body[0].value, ast.Constant)
                and isinstance(body[0].value.value, str)
            ):
                node.body = body[1:] or [ast.Pass()]
    return tree


def code_meaning(path: str | Path) -> bytes:
    """What one file contributes to the code hashes.

    A Python module counts by its syntax tree with every docstring removed (no comments, no line
    numbers, no layout); any other file (package data: templates, CSS) by its bytes.

    Parameters
    ----------
    path : str or Path
        The file.

    Returns
    -------
    bytes

    Examples
    --------
    >>> import tempfile
    >>> d = Path(tempfile.mkdtemp()); a, b = d / "a.py", d / "b.py"
    >>> _ = a.write_text("def f(x):\\n    'Twice.'\\n    return 2 * x  # double\\n")
    >>> _ = b.write_text("def f(x):\\n    'Two times x.'\\n\\n    return 2*x\\n")
    >>> code_meaning(a) == code_meaning(b)
    True
    >>> _ = b.write_text("def f(x):\\n    return 3 * x\\n")
    >>> code_meaning(a) == code_meaning(b)
    False
    """
    path = Path(path)
    if path.suffix != ".py":
        return path.read_bytes()
    return _parsed(path)[1].encode()


def load_cache(path: str | os.PathLike[str]) -> int:
    """Take the parse results kept in a cache file (a missing or unreadable file is no cache).

    Parameters
    ----------
    path : str or PathLike
        A file written by :func:`save_cache`.

    Returns
    -------
    int
        How many entries were taken.

    Examples
    --------
    >>> import tempfile
    >>> d = Path(tempfile.mkdtemp())
    >>> _ = source_hash("subdiv.errors"); save_cache(d / "cache.json")
    True
    >>> load_cache(d / "cache.json") > 0, load_cache(d / "missing.json")
    (True, 0)
    """
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        if data.get("version") != _CACHE_VERSION:
            return 0
        entries = {
            key: (tuple((int(lv), str(m), tuple(map(str, ns))) for lv, m, ns in records), str(meaning))
            for key, (records, meaning) in data["files"].items()
        }
    except (OSError, ValueError, TypeError, KeyError, AttributeError):
        return 0
    for key, entry in entries.items():
        _PARSED.setdefault(key, entry)
    _LOADED.update(entries)
    return len(entries)


def save_cache(path: str | os.PathLike[str]) -> bool:
    """Keep this process's parse results in a cache file, when it parsed any file not loaded from it.

    Written atomically (a concurrent reader sees the old or the new file); a failed write is ignored,
    since the cache only saves time.

    Parameters
    ----------
    path : str or PathLike
        The cache file (its folder is created).

    Returns
    -------
    bool
        Whether the file was written.
    """
    if not set(_PARSED) - _LOADED:
        return False
    files = {
        key: [[list(r) for r in records], meaning] for key, (records, meaning) in sorted(_PARSED.items())
    }
    try:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        with replaced_atomically(path) as tmp:
            tmp.write_text(json.dumps({"version": _CACHE_VERSION, "files": files}), encoding="utf-8")
    except (OSError, SubdivError):
        return False
    _LOADED.update(_PARSED)
    return True


def package_hash(root: str | Path | None = None) -> str:
    """A short sha256 of every module and data file of the ``subdiv`` package.

    Parameters
    ----------
    root : str or Path, optional
        The folder holding the ``subdiv`` package; default this checkout's ``src``.

    Returns
    -------
    str
        16 hex digits, over each file's path and :func:`code_meaning` (byte caches excluded).

    Examples
    --------
    >>> len(package_hash())
    16
    """
    root = Path(root) if root else _src_root()
    files = sorted(
        p
        for p in (root / PACKAGE).rglob("*")
        if p.is_file() and "__pycache__" not in p.parts and p.suffix not in (".pyc", ".pyo")
    )
    return _digest(files, root)
