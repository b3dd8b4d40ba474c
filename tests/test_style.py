"""Style as a habit: ``ruff check``, ``ruff format --check`` and ``snakefmt --check`` are clean.

The tools and their settings come from ``pyproject.toml`` (``[tool.ruff]``, ``[tool.snakefmt]``)
and their versions from ``requirements.lock``; ``.pre-commit-config.yaml`` runs the same checks
before a commit.  Locally a missing tool skips with the reason; under ``CI=true`` it is a failure.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE_FILES = ["Snakefile", "workflow/"]


def _tool(name: str) -> str:
    found = shutil.which(
        name, path=os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")])
    )
    if found is None:
        if os.environ.get("CI", "").lower() == "true":
            pytest.fail(
                f"CI=true but {name} is not installed (it is in the 'test' extra and requirements.lock)"
            )
        pytest.skip(f"{name} is not installed (pip install -r requirements.lock)")
    return found


@pytest.mark.parametrize(
    "tool, args",
    [
        ("ruff", ["check", "--no-cache", "."]),
        ("ruff", ["format", "--no-cache", "--check", "."]),
        ("snakefmt", ["--check", *SNAKEMAKE_FILES]),
    ],
    ids=["ruff-check", "ruff-format", "snakefmt"],
)
def test_tree_is_clean(tool, args):
    res = subprocess.run([_tool(tool), *args], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, f"{tool} {' '.join(args)}:\n{res.stdout[-3000:]}{res.stderr[-3000:]}"


@pytest.mark.parametrize(
    "tool, args, name, text, expect",
    [
        ("ruff", ["format", "--no-cache", "--check"], "bad.py", "x = { 'a':1 }\n", "bad.py"),
        ("ruff", ["check", "--no-cache"], "bad.py", "import os\n", "F401"),  # unused import
        (
            "snakefmt",
            ["--check"],
            "Snakefile",
            'rule a:\n    output: "x"\n    shell: "touch {output}"\n',
            "1 file(s) would be changed",
        ),
    ],
    ids=["ruff-format", "ruff-check", "snakefmt"],
)
def test_style_check_fails_on_a_bad_file(tool, args, name, text, expect, tmp_path):
    """Each check can fail: a file the tool would change or flag is reported."""
    bad = tmp_path / name
    bad.write_text(text, encoding="utf-8")
    config = ["--config", str(ROOT / "pyproject.toml")]
    res = subprocess.run(
        [_tool(tool), *args, *config, str(bad)], capture_output=True, text=True, timeout=60, cwd=tmp_path
    )
    assert res.returncode != 0 and expect in res.stdout + res.stderr, res.stdout + res.stderr
