"""The import graph of ``subdiv`` has no cycle, and the core stays below the workflow layer.

The graph is read from the source with :mod:`ast` (nothing is imported): every ``import`` counts,
also those inside functions; imports under ``if TYPE_CHECKING:`` do not (they never run);
relative imports are resolved against the importing module.  The layering itself is written
in the ``subdiv`` package docstring.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"

#: packages the numerical core must never import (the workflow stack and the layer above)
FORBIDDEN_IN_CORE = ("subdiv.repro", "snakemake", "jinja2", "yaml", "jsonschema", "pandas")


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _runtime_imports(tree: ast.AST) -> list[ast.Import | ast.ImportFrom]:
    """Every import statement of ``tree`` that can run (``if TYPE_CHECKING:`` bodies skipped,
    their ``else:`` branches kept)."""
    found: list[ast.Import | ast.ImportFrom] = []

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            found.append(node)
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return found


def package_modules(src: Path, package: str) -> dict[str, Path]:
    """Dotted module name -> file, for every module of ``package`` under ``src``."""
    out = {}
    for path in sorted((src / package).rglob("*.py")):
        parts = list(path.relative_to(src).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def imported_names(module: str, path: Path) -> set[tuple[str, str | None]]:
    """What one module imports: ``(absolute dotted name, imported attribute or None)`` per name
    (``from .limit import x`` in ``subdiv.refine`` gives ``("subdiv.limit", "x")``)."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    names: set[tuple[str, str | None]] = set()
    for node in _runtime_imports(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            names.update((alias.name, None) for alias in node.names)
            continue
        if node.level:
            parts = package.split(".")
            base = ".".join(parts[: len(parts) - (node.level - 1)])
            base = f"{base}.{node.module}" if node.module else base
        else:
            base = node.module or ""
        names.update((base, alias.name) for alias in node.names)
    return names


def import_graph(src: Path, package: str) -> dict[str, set[str]]:
    """Module -> the modules of ``package`` it imports.

    ``from a import b`` is an edge to the module ``a.b`` if there is one (``from . import
    plotting``), else to ``a`` (``from .limit import x``, ``from . import __version__``); a dotted
    name counts as its longest prefix that is a module.  The parent packages whose ``__init__``
    an import runs on the way are not edges: a package importing its own submodules is not a
    cycle with them.
    """
    modules = package_modules(src, package)
    graph: dict[str, set[str]] = {}
    for module, path in modules.items():
        targets = set()
        for base, attr in imported_names(module, path):
            if attr is not None and f"{base}.{attr}" in modules:  # ``from pkg import module``
                target = f"{base}.{attr}"
            else:
                parts = base.split(".")
                while parts and ".".join(parts) not in modules:
                    parts.pop()
                target = ".".join(parts)
            if target and target != module:
                targets.add(target)
        graph[module] = targets
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle ``[a, b, ..., a]`` of ``graph`` (depth-first search), or ``None``."""
    state: dict[str, int] = {}  # 1: on the stack, 2: done
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt) :] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def test_subdiv_import_graph_has_no_cycle():
    graph = import_graph(SRC, "subdiv")
    assert len(graph) > 30 and "subdiv.mask" in graph["subdiv.refine"]  # the graph was really read
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def workflow_imports_of_core(src: Path, package: str, forbidden=FORBIDDEN_IN_CORE) -> list[str]:
    """``"<module> imports <name>"`` for every import of a forbidden package by a module of
    ``package`` outside ``<package>.repro`` (inside functions too)."""
    offending = []
    for module, path in package_modules(src, package).items():
        if module == f"{package}.repro" or module.startswith(f"{package}.repro."):
            continue
        for name in sorted(
            {base if attr is None else f"{base}.{attr}" for base, attr in imported_names(module, path)}
        ):
            if any(name == bad or name.startswith(bad + ".") for bad in forbidden):
                offending.append(f"{module} imports {name}")
    return offending


def test_core_never_imports_the_workflow_layer():
    """The core (everything outside ``subdiv.repro``) imports neither ``subdiv.repro`` nor the
    workflow stack (snakemake, jinja2, yaml, jsonschema, pandas), not even inside a function."""
    offending = workflow_imports_of_core(SRC, "subdiv")
    assert not offending, "\n".join(offending)


def test_a_planted_workflow_import_in_the_core_is_found(tmp_path):
    """The same check on a package whose core imports the layer above inside a function, relatively,
    and pandas under a dotted name; the layer above itself may import anything."""
    _write_package(
        tmp_path,
        {
            "pkg/__init__.py": "",
            "pkg/core.py": "def f():\n    from .repro import ledger\n    return ledger\n",
            "pkg/other.py": "import pandas.io\nimport numpy\n",
            "pkg/repro/__init__.py": "import yaml\n",
            "pkg/repro/ledger.py": "import snakemake\n",
        },
    )
    found = workflow_imports_of_core(tmp_path, "pkg", ("pkg.repro", "snakemake", "yaml", "pandas"))
    assert found == ["pkg.core imports pkg.repro.ledger", "pkg.other imports pandas.io"]


def _write_package(root: Path, files: dict[str, str]) -> None:
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")


def test_a_planted_cycle_is_found(tmp_path):
    """A synthetic package where ``a -> b`` at import time and ``b -> a`` inside a function and
    through a relative import: the cycle is found and printed."""
    _write_package(
        tmp_path,
        {
            "pkg/__init__.py": "from .a import f\n",
            "pkg/a.py": "from .b import g\n\ndef f():\n    return g()\n",
            "pkg/b.py": "def g():\n    from . import a\n    return a\n",
        },
    )
    graph = import_graph(tmp_path, "pkg")
    assert graph["pkg.a"] == {"pkg.b"} and graph["pkg.b"] == {"pkg.a"}
    cycle = find_cycle(graph)
    assert cycle is not None and cycle[0] == cycle[-1] and set(cycle) == {"pkg.a", "pkg.b"}
    with pytest.raises(AssertionError, match=r"import cycle: pkg\.a -> pkg\.b -> pkg\.a"):
        assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_imports_under_type_checking_and_absolute_ones_are_told_apart(tmp_path):
    """``if TYPE_CHECKING:`` imports are no edges (no cycle); absolute ``import pkg.b`` and
    ``from pkg.sub import c`` are edges like relative ones."""
    _write_package(
        tmp_path,
        {
            "pkg/__init__.py": "",
            "pkg/a.py": "from typing import TYPE_CHECKING\nimport pkg.b\nif TYPE_CHECKING:\n    from .sub.c import C\n",
            "pkg/b.py": "import typing\nif typing.TYPE_CHECKING:\n    from pkg import a\nelse:\n    from pkg.sub import c\n",
            "pkg/sub/__init__.py": "",
            "pkg/sub/c.py": "from ..a import x\n",
        },
    )
    graph = import_graph(tmp_path, "pkg")
    assert graph["pkg.a"] == {"pkg.b"}
    assert graph["pkg.b"] == {"pkg.sub.c"}
    assert graph["pkg.sub.c"] == {"pkg.a"}
    assert find_cycle(graph) == ["pkg.a", "pkg.b", "pkg.sub.c", "pkg.a"]


def documented_layers() -> list[list[str]]:
    """The layers of the ``subdiv`` package docstring, lowest first (module names without ``subdiv.``)."""
    import subdiv

    doc = subdiv.__doc__ or ""
    block = doc.split("Layers\n------\n", 1)[1].split("::\n\n", 1)[1].split("\n\n", 1)[0]
    layers = []
    for line in block.splitlines():
        names = line.strip().removeprefix("->").split("   ")[0]
        layers.append([n.strip() for n in names.split(",") if n.strip()])
    return layers


def upward_imports(graph: dict[str, set[str]], layers: list[list[str]], package: str = "subdiv") -> list[str]:
    """Every import of a core module of ``graph`` to a higher layer of ``layers`` (lowest first);
    an AssertionError if the core modules and the layers' modules differ."""
    level = {f"{package}.{name}": i for i, names in enumerate(layers) for name in names}
    core = {m for m in graph if m != package and not m.startswith(f"{package}.repro")}
    assert core == set(level), (
        f"not in a layer: {sorted(core - set(level))}; no such module: {sorted(set(level) - core)}"
    )
    return [
        f"{m} (layer {level[m]}) imports {t} (layer {level[t]})"
        for m in sorted(core)
        for t in sorted(graph[m])
        if t in level and level[t] > level[m]
    ]


def test_core_imports_only_its_own_or_lower_layers():
    """Every import of a core module goes to its own layer or one below, as the ``subdiv``
    docstring draws them; every core module is in exactly one layer."""
    layers = documented_layers()
    assert len(layers) > 2 and any("mask" in names for names in layers)  # the block was really read
    upward = upward_imports(import_graph(SRC, "subdiv"), layers)
    assert not upward, "\n".join(upward)


def test_a_planted_upward_import_and_an_unlisted_module_are_found(tmp_path):
    _write_package(
        tmp_path,
        {
            "pkg/__init__.py": "",
            "pkg/low.py": "def f():\n    from . import high\n",
            "pkg/high.py": "from .low import f\n",
        },
    )
    graph = import_graph(tmp_path, "pkg")
    assert upward_imports(graph, [["low"], ["high"]], "pkg") == [
        "pkg.low (layer 0) imports pkg.high (layer 1)"
    ]
    assert upward_imports(graph, [["low", "high"]], "pkg") == []  # one layer: both ways allowed
    with pytest.raises(AssertionError, match=r"not in a layer: \['pkg.high'\]"):
        upward_imports(graph, [["low"]], "pkg")
