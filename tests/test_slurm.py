"""A sweep through the Slurm profile on a real single-node Slurm (started by ``.ci/run``, never here).

The aggregated CSV must equal the one from a local run, also after the cluster run is killed
mid-way and resumed with --rerun-incomplete.  Every Snakemake call has a hard timeout and is
killed with SIGKILL (a stuck Snakemake ignores SIGTERM).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from .test_workflow import copy_repo

SWEEP = "four_point_mu"
TARGET = f"results/sweeps/{SWEEP}.csv"
CONFIG = ["--config", "sweep_chunk_size=10"]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def _slurm_idle() -> bool:
    try:
        out = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return out.returncode == 0 and out.stdout.strip().split("\n")[0] in ("idle", "mixed")


def _job_ids() -> set[str]:
    out = subprocess.run(["squeue", "-h", "-o", "%i"], capture_output=True, text=True, timeout=10)
    return set(out.stdout.split()) if out.returncode == 0 else set()


def _cancel(ids: set[str]) -> None:
    """Cancel exactly these jobs (the ones a test submitted), by id."""
    if ids:
        subprocess.run(["scancel", *sorted(ids)], capture_output=True, timeout=30)


@pytest.fixture(scope="module")
def slurm_cluster():
    """A running Slurm controller; the tests never install or start one themselves.

    Locally the tests skip with the reason; under ``CI=true`` a missing controller is a failure
    (``.ci/run`` starts it with ``.ci/slurm-up``).
    """
    if not _slurm_idle():
        reason = "no Slurm controller answers (sinfo); .ci/run starts one with .ci/slurm-up"
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(reason)
        pytest.skip(reason)
    before = _job_ids()
    yield
    _cancel(_job_ids() - before)


def run_hard(args, cwd: Path, timeout: float, stop_when=None) -> subprocess.CompletedProcess | None:
    """Run Snakemake in its own process group; SIGKILL the group on timeout or when stop_when() is true."""
    log = cwd.parent / f"snakemake-{time.monotonic_ns()}.log"
    with open(log, "w") as out:
        proc = subprocess.Popen(SNAKEMAKE + args, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        deadline = time.monotonic() + timeout
        while proc.poll() is None:
            if time.monotonic() > deadline or (stop_when is not None and stop_when()):
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
                if stop_when is not None and time.monotonic() <= deadline:
                    return None
                raise AssertionError(f"snakemake {' '.join(args)} timed out after {timeout} s: {log.read_text()[-2000:]}")
            time.sleep(0.5)
    return subprocess.CompletedProcess(args, proc.returncode, log.read_text(), "")


@pytest.fixture(scope="module")
def local_csv(tmp_path_factory):
    repo = copy_repo(tmp_path_factory.mktemp("local") / "repo")
    res = run_hard(["--cores", "2", *CONFIG, "--", TARGET], repo, 600)
    assert res.returncode == 0, res.stdout[-3000:]
    return (repo / TARGET).read_bytes()


@pytest.mark.slow
@pytest.mark.slurm
def test_sweep_on_slurm_equals_local_run(slurm_cluster, local_csv, tmp_path):
    repo = copy_repo(tmp_path / "repo")
    res = run_hard(["--workflow-profile", "workflow/profiles/slurm", *CONFIG, "--", TARGET], repo, 900)
    assert res.returncode == 0, res.stdout[-4000:]
    assert "submitted with SLURM jobid" in res.stdout
    assert (repo / TARGET).read_bytes() == local_csv


@pytest.mark.slow
@pytest.mark.slurm
def test_killed_cluster_sweep_resumes_with_rerun_incomplete(slurm_cluster, local_csv, tmp_path):
    repo = copy_repo(tmp_path / "repo")

    before = _job_ids()

    def a_job_was_submitted():
        return bool(_job_ids() - before)

    killed = run_hard(["--workflow-profile", "workflow/profiles/slurm", *CONFIG, "--", TARGET], repo, 600,
                      stop_when=a_job_was_submitted)
    assert killed is None, "the run finished before it could be interrupted"
    _cancel(_job_ids() - before)
    assert not (repo / TARGET).exists()
    unlock = run_hard(["--unlock", *CONFIG, "--", TARGET], repo, 120)
    assert unlock.returncode == 0, unlock.stdout[-2000:]
    res = run_hard(["--workflow-profile", "workflow/profiles/slurm", "--rerun-incomplete", *CONFIG, "--", TARGET], repo, 900)
    assert res.returncode == 0, res.stdout[-4000:]
    assert (repo / TARGET).read_bytes() == local_csv
