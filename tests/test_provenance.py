"""Provenance: a fresh clone is recorded clean; lock file, every config file and the kernel are recorded."""

from __future__ import annotations

import hashlib
import shutil
import subprocess
from pathlib import Path

import pytest

from subdiv.repro.provenance import _git_commit, _git_state, provenance

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.skipif(
    shutil.which("git") is None or not (ROOT / ".git").exists(), reason="needs git and a git checkout"
)
def test_fresh_clone_is_clean_despite_untracked_build_files(tmp_path):
    clone = tmp_path / "clone"
    res = subprocess.run(
        ["git", "clone", "--quiet", "--no-hardlinks", str(ROOT), str(clone)], capture_output=True, text=True
    )
    assert res.returncode == 0, res.stderr
    # what `pip install -e .` and a workflow run leave behind in a checkout
    (clone / "src" / "subdiv.egg-info").mkdir()
    (clone / "src" / "subdiv.egg-info" / "PKG-INFO").write_text("Name: subdiv\n")
    (clone / "results").mkdir()
    (clone / "results" / "x.csv").write_text("a\n")
    head = subprocess.run(
        ["git", "rev-parse", "HEAD"], cwd=clone, capture_output=True, text=True
    ).stdout.strip()
    assert _git_commit(clone) == head
    (clone / "README.md").write_text("edited\n")
    assert _git_commit(clone) == head + "-dirty"
    assert _git_state(clone) == (head + "-dirty", ["README.md"])


def test_record_has_lock_config_hashes_platform_and_kernel(tmp_path):
    configs = sorted((ROOT / "config").glob("*.yaml"))
    assert {"sweeps.yaml", "captions.yaml"} <= {p.name for p in configs}
    rec = provenance(configs, {"dps": 50}, ROOT / "requirements.lock", code_hash="0123456789abcdef")
    assert rec["code_hash"] == "0123456789abcdef" and isinstance(rec["git_dirty_paths"], list)
    assert rec["lock_file"]["sha256"] == hashlib.sha256((ROOT / "requirements.lock").read_bytes()).hexdigest()
    assert set(rec["config_files"]) == {str(p) for p in configs}
    assert all(len(h) == 64 for h in rec["config_files"].values())
    assert rec["platform"]["machine"] and rec["python"]
    assert rec["numba"]["compiled_kernel"].startswith(("ran (agrees", "not used"))
    assert {"numba", "scipy", "python-flint"} <= set(rec["packages"])
