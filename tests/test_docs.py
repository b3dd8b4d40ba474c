"""The documentation: the Sphinx site builds with warnings as errors, the tutorial
script runs, and the per-paper pages are generated from the configs and cover every artifact."""

from __future__ import annotations

import runpy
import subprocess
import sys
from pathlib import Path

import pytest

from .conftest import load_script

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _generator():
    return load_script(DOCS / "papers" / "generate.py", "docs_papers_generate")


def test_tutorial_script_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(DOCS / "tutorial_five_minutes.py"), run_name="__main__")
    assert "wrote phi.png and curve.png" in capsys.readouterr().out
    assert (tmp_path / "phi.png").stat().st_size > 1000 and (tmp_path / "curve.png").stat().st_size > 1000


def test_paper_pages_are_up_to_date_and_complete():
    from subdiv.repro.artifacts import REGISTRY

    generator = _generator()
    for paper in generator.TITLES:
        text = (DOCS / "papers" / f"{paper}.rst").read_text(encoding="utf-8")
        assert text == generator.page(paper), f"run 'python docs/papers/generate.py' ({paper}.rst is stale)"
        for p, artifact in REGISTRY:
            if p == paper:
                assert f'"{generator._escape(artifact)}"' in text, f"{paper} page misses {artifact}"


def test_paper_pages_name_the_papers_relative_to_the_checkout():
    generator = _generator()
    for paper, where in generator.PAPER_FILES.items():
        text = generator.page(paper)
        assert f"``{where}``" in text and where.startswith("../shared/papers/")
        assert "/work/" not in text and str(ROOT) not in text
        if (ROOT / where).parent.is_dir():  # the papers beside the checkout (not in CI's clone)
            assert (ROOT / where).is_file(), where


def test_paper_pages_name_functions_that_exist():
    import importlib

    generator = _generator()
    for paper in generator.TITLES:
        for line in generator.page(paper).splitlines():
            for cell in line.split('", "'):
                if cell.startswith("subdiv.repro."):
                    module, _, name = cell.replace("\\_", "_").rpartition(".")
                    assert hasattr(importlib.import_module(module), name), cell


def test_readme_says_how_to_build_the_docs():
    readme = (ROOT / "README.md").read_text()
    assert "python -m sphinx -W --keep-going -b html docs docs/_build/html" in readme


@pytest.mark.slow
def test_sphinx_build_has_no_warnings(tmp_path):
    pytest.importorskip(
        "sphinx", reason="sphinx is in the 'test' extra and requirements.lock; not installed here"
    )
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "sphinx",
            "-W",
            "--keep-going",
            "-q",
            "-b",
            "html",
            str(DOCS),
            str(tmp_path / "html"),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert res.returncode == 0, res.stderr[-4000:]
    api = (tmp_path / "html" / "api.html").read_text(encoding="utf-8")
    for name in (
        "refine_polygon",
        "limit_derivative",
        "certify_smoothness",
        "max_limit_error",
        "plot_limit_curve",
    ):
        assert name in api
    assert (tmp_path / "html" / "tutorial.html").is_file()
    # :math: and .. math:: are MathML converted at build time (docs/_ext/mathml_math.py): no MathJax
    assert "<math " in api and 'display="block"' in api and "tex-failed" not in api
    assert "mathjax" not in api.lower()


def test_readme_run_time_sentence_is_generated_from_the_recorded_rebuild():
    import json
    import sys

    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        from rebuild_note import RECORD, readme_sentence, sentence
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    record = json.loads(RECORD.read_text())
    assert readme_sentence(ROOT / "README.md") == sentence(record), (
        "README.md's run-time sentence is not the recorded rebuild: run `python benchmarks/run.py 3 --record`"
    )
