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
