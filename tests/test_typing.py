"""Type information of the library: every public callable fully annotated, the
``py.typed`` marker shipped, and ``mypy`` (config in pyproject.toml) clean on the core."""

from __future__ import annotations

import importlib
import inspect
import subprocess
import sys
from pathlib import Path

import pytest

import subdiv

ROOT = Path(__file__).resolve().parents[1]
CORE = [
    "laurent",
    "mask",
    "families",
    "refine",
    "limit",
    "smoothness",
    "regularity",
    "supremum",
    "polynomials",
    "shape",
    "analysis",
    "plotting",
    "cli",
    "rational",
    "errors",
]


def _public_callables():
    for name in CORE:
        module = importlib.import_module(f"subdiv.{name}")
        for public in module.__all__:
            obj = getattr(module, public)
            if inspect.isfunction(obj):
                yield f"{name}.{public}", obj
            elif inspect.isclass(obj) and obj.__module__ == module.__name__:
                for attr, value in vars(obj).items():
                    if attr.startswith("_") and attr not in ("__init__", "__call__"):
                        continue
                    func = value.fget if isinstance(value, property) else getattr(value, "__func__", value)
                    if inspect.isfunction(func) and "dataclass" not in (
                        func.__qualname__ + str(func.__code__.co_filename)
                    ):
                        yield f"{name}.{public}.{attr}", func


def test_every_public_callable_is_fully_annotated():
    incomplete = []
    for label, func in _public_callables():
        sig = inspect.signature(func)
        missing = [
            p
            for p, par in sig.parameters.items()
            if p not in ("self", "cls") and par.annotation is inspect._empty
        ]
        if missing or (sig.return_annotation is inspect._empty and func.__name__ != "__init__"):
            incomplete.append(f"{label}{sig}")
    assert not incomplete, "\n".join(incomplete)


def test_py_typed_is_shipped():
    assert (Path(subdiv.__file__).parent / "py.typed").is_file()
    assert '"py.typed"' in (ROOT / "pyproject.toml").read_text()


def test_mypy_strict_is_clean_on_the_core():
    """``mypy --strict src/subdiv`` (the core; ``subdiv.repro`` is excluded in
    pyproject.toml) finds nothing."""
    pytest.importorskip("mypy", reason="mypy is in the 'test' extra and requirements.lock")
    res = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--no-incremental", "src/subdiv"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-1000:]
    assert "no issues found" in res.stdout


def test_mypy_config_is_strict():
    """Plain ``mypy`` (what a contributor types) is as strict as the test above."""
    import tomllib

    assert tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["mypy"]["strict"] is True


def _stub_exports() -> dict[str, str]:
    """Name -> defining module of every ``from .module import name as name`` of ``__init__.pyi``."""
    import ast

    tree = ast.parse((ROOT / "src" / "subdiv" / "__init__.pyi").read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            for alias in node.names:
                assert alias.asname == alias.name, f"{alias.name}: a re-export must be 'import x as x'"
                out[alias.name] = node.module
    return out


def test_stub_lists_exactly_the_public_and_lazy_names():
    """``src/subdiv/__init__.pyi`` re-exports every name of ``subdiv.__all__`` (no more), each
    lazy one from the module ``subdiv._LAZY`` loads it from."""
    exports = _stub_exports()
    assert set(exports) == set(subdiv.__all__) - {"__version__"}
    assert {name: exports[name] for name in subdiv._LAZY} == subdiv._LAZY
    for name, module in exports.items():
        assert getattr(importlib.import_module(f"subdiv.{module}"), name) is getattr(subdiv, name), name


def test_lazy_top_level_names_are_typed(tmp_path):
    """``reveal_type(subdiv.certify_smoothness)`` is the function's signature, not ``Any``."""
    pytest.importorskip("mypy", reason="mypy is in the 'test' extra and requirements.lock")
    probe = tmp_path / "probe.py"
    probe.write_text(
        "import subdiv\n"
        "reveal_type(subdiv.certify_smoothness)\n"
        "reveal_type(subdiv.max_limit_error)\n"
        "reveal_type(subdiv.plot_limit_curve)\n"
        "k: int = subdiv.certify_smoothness(subdiv.bspline(2)).certified_k\n"
        "wrong: str = subdiv.certify_smoothness(subdiv.bspline(2)).certified_k\n"  # line 6: must be refused
    )
    env = {**__import__("os").environ, "MYPYPATH": str(ROOT / "src")}
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--strict",
            "--no-incremental",
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(tmp_path / "cache"),
            str(probe),
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env=env,
    )
    notes = [line for line in res.stdout.splitlines() if "Revealed type" in line]
    assert len(notes) == 3, res.stdout[-3000:] + res.stderr[-1000:]
    assert all(line.split("Revealed type is", 1)[1].strip().startswith('"def (') for line in notes), (
        "\n".join(notes)
    )
    assert "def (mask: subdiv.mask.Mask" in notes[0] and "SmoothnessCertificate" in notes[0], notes[0]
    # the one error is the deliberate one (an int is not a str): the types are really checked, not Any
    errors = [line for line in res.stdout.splitlines() if "error:" in line]
    assert res.returncode == 1 and len(errors) == 1, res.stdout[-3000:]
    assert errors[0].startswith("probe.py:6:") and "[assignment]" in errors[0], errors[0]
