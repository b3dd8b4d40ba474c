"""Editing src/subdiv reruns exactly the jobs whose scripts import the edited module."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from subdiv.repro.codehash import module_files, package_hash, source_hash

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / "workflow" / "scripts"


def test_module_files_follow_imports_only():
    names = {p.name for p in module_files(SCRIPTS / "sweep_chunk.py")}
    assert {"sweeps.py", "smoothness.py", "script.py", "__init__.py"} <= names
    assert (
        "report.py" not in names
        and "provenance.py" not in names
        and "ledger.py" not in names
        and "claims.py" not in names
    )
    report = {p.name for p in module_files(SCRIPTS / "report.py")}
    assert {"report.py", "report.html.j2", "report.css"} <= report and "sweeps.py" not in report


def test_source_hash_changes_with_the_code(tmp_path):
    src = tmp_path / "src"
    shutil.copytree(ROOT / "src" / "subdiv", src / "subdiv", ignore=shutil.ignore_patterns("__pycache__"))
    before = {s.name: source_hash(s, src) for s in SCRIPTS.glob("*.py")}
    package_before = package_hash(src)
    path = src / "subdiv" / "repro" / "provenance.py"
    text = path.read_text()
    # a comment, a docstring and the layout are not the code: nothing changes
    path.write_text(
        text.replace('"""Provenance of a run', '"""The provenance of a run', 1) + "\n# edited\n\n"
    )
    assert {s.name: source_hash(s, src) for s in SCRIPTS.glob("*.py")} == before
    assert package_hash(src) == package_before
    path.write_text(text + "\n_EDITED = 1\n")
    after = {s.name: source_hash(s, src) for s in SCRIPTS.glob("*.py")}
    changed = sorted(n for n in before if before[n] != after[n])
    assert changed == ["provenance.py"]
    assert package_hash(src) != package_before
    # a core module reached only through subdiv.repro.regularity_curves: exactly the regularity scripts
    path.write_text(text)
    core = src / "subdiv" / "exact_ends.py"
    core.write_text(core.read_text() + "\n_EDITED = 1\n")
    after = {s.name: source_hash(s, src) for s in SCRIPTS.glob("*.py")}
    expected = sorted(
        s.name
        for s in SCRIPTS.glob("*.py")
        if "regularity_curves" in s.read_text() or "regularity_table" in s.read_text()
    )
    assert len(expected) >= 3
    assert sorted(n for n in before if before[n] != after[n]) == expected


@pytest.mark.slow
@pytest.mark.workflow
def test_editing_one_module_reruns_only_its_dependents(built, tmp_path):
    from .test_workflow import copy_repo, smk

    repo = copy_repo(tmp_path / "repo")
    shutil.copytree(built / "results", repo / "results")
    shutil.copytree(built / ".snakemake", repo / ".snakemake", ignore=shutil.ignore_patterns("log", "locks"))
    res = smk(repo, "-n", "--quiet", "rules")
    assert res.returncode == 0 and "Nothing to be done" in res.stdout + res.stderr, res.stdout[-2000:]
    sweeps = repo / "src" / "subdiv" / "repro" / "sweeps.py"
    text = sweeps.read_text()
    sweeps.write_text(text.replace('"""', '"""Edited docstring. ', 1) + "\n# a comment\n")
    res = smk(repo, "-n", "--quiet", "rules")
    assert res.returncode == 0 and "Nothing to be done" in res.stdout + res.stderr, res.stdout[-2000:]
    sweeps.write_text(text + "\n_AN_EDIT = 1\n")
    res = smk(repo, "-n", "--quiet", "rules")
    assert res.returncode == 0, res.stderr
    # the rules of the dry run's job-stats table: the sweeps (one job each at the default scale: no
    # chunk jobs), and the provenance that describes every job's code
    jobs = {m.group(1) for m in re.finditer(r"(?m)^(\w+)\s+\d+\s*$", res.stdout)} - {"total"}
    assert jobs == {"sweep_aggregate", "provenance", "report_html", "all"}, res.stdout


def _fresh_process_state(monkeypatch):
    """Forget what this process parsed, as a new Snakemake start would."""
    from subdiv.repro import codehash

    monkeypatch.setattr(codehash, "_PARSED", {})
    monkeypatch.setattr(codehash, "_LOADED", set())
    codehash._read.cache_clear()
    codehash._resolved_imports.cache_clear()
    codehash._closure.cache_clear()
    return codehash


def test_the_cache_file_gives_the_same_hashes_and_follows_edits(tmp_path, monkeypatch):
    src = tmp_path / "src"
    shutil.copytree(ROOT / "src" / "subdiv", src / "subdiv", ignore=shutil.ignore_patterns("__pycache__"))
    cache_file = tmp_path / "cache.json"
    codehash = _fresh_process_state(monkeypatch)
    uncached = {s.name: codehash.source_hash(s, src) for s in SCRIPTS.glob("*.py")}
    assert codehash.save_cache(cache_file) and not codehash.save_cache(cache_file)  # nothing new

    codehash = _fresh_process_state(monkeypatch)
    assert codehash.load_cache(cache_file) > 0
    parses = []
    real_parse = codehash.ast.parse
    monkeypatch.setattr(codehash.ast, "parse", lambda *a, **k: parses.append(a) or real_parse(*a, **k))
    assert {s.name: codehash.source_hash(s, src) for s in SCRIPTS.glob("*.py")} == uncached
    assert parses == []  # every file came from the cache

    # an edit is new content: parsed again, and only its dependents' hashes change
    path = src / "subdiv" / "repro" / "provenance.py"
    path.write_text(path.read_text() + "\n_EDITED = 1\n")
    after = {s.name: codehash.source_hash(s, src) for s in SCRIPTS.glob("*.py")}
    assert len(parses) == 1 and sorted(n for n in uncached if uncached[n] != after[n]) == ["provenance.py"]
    # a new import is followed too (the import records are keyed by content as well)
    sweeps = src / "subdiv" / "repro" / "sweeps.py"
    sweeps.write_text(sweeps.read_text() + "\nfrom subdiv.repro import provenance as _p\n")
    codehash._closure.cache_clear()
    assert "provenance.py" in {p.name for p in codehash.module_files(SCRIPTS / "sweep_chunk.py", src)}


@pytest.mark.parametrize(
    "content", ["{not json", '{"version": 999, "files": {}}', '{"version": 1}', "[]", ""]
)
def test_a_broken_cache_file_is_no_cache(tmp_path, monkeypatch, content):
    codehash = _fresh_process_state(monkeypatch)
    expected = codehash.source_hash("subdiv.errors")
    cache_file = tmp_path / "cache.json"
    cache_file.write_text(content)
    codehash = _fresh_process_state(monkeypatch)
    assert codehash.load_cache(cache_file) == 0
    assert codehash.source_hash("subdiv.errors") == expected
    assert codehash.save_cache(cache_file) and codehash.load_cache(cache_file) > 0
