"""A sweep through the Slurm profile on a real single-node Slurm (started by ``.ci/run``, never here).

The aggregated CSV must equal the one from a local run, also after the driver of a large sweep is
killed mid-way and recovered as docs/workflow.rst says (workflow/scripts/recover.py cancels the
dead run's jobs, then --rerun-incomplete), with no chunk computed by two jobs at once; a submission
Slurm rejects shows Slurm's message.  Every Snakemake call has a hard timeout and is
killed with SIGKILL (a stuck Snakemake ignores SIGTERM).
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from .test_workflow import copy_repo

SWEEP = "four_point_mu"
TARGET = f"results/sweeps/{SWEEP}.csv"
CONFIG = ["--config", "sweep_chunk_size=10"]  # 4 chunks, 2 group jobs, whatever the default chunk size
# (--config takes every later word as a config value: it goes after the target, or before "--")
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
        proc = subprocess.Popen(
            SNAKEMAKE + args, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True
        )
        deadline = time.monotonic() + timeout
        while proc.poll() is None:
            if time.monotonic() > deadline or (stop_when is not None and stop_when()):
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
                if stop_when is not None and time.monotonic() <= deadline:
                    return None
                raise AssertionError(
                    f"snakemake {' '.join(args)} timed out after {timeout} s: {log.read_text()[-2000:]}"
                )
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


class JobWatch:
    """The Slurm jobs submitted from one directory, polled in a thread: per job its name (run uuid),
    the chunks it computes (from its batch script) and when it was first and last seen."""

    def __init__(self, workdir: Path):
        import threading

        self.workdir, self.jobs, self._stop = str(workdir.resolve()), {}, threading.Event()
        self._thread = threading.Thread(target=self._poll, daemon=True)
        self._thread.start()

    def live(self) -> dict[str, str]:
        out = subprocess.run(
            ["squeue", "-h", "-o", "%i|%j|%T|%Z"], capture_output=True, text=True, timeout=10
        )
        rows = [line.split("|") for line in out.stdout.splitlines()]
        return {r[0]: r[1] for r in rows if len(r) == 4 and os.path.realpath(r[3]) == self.workdir}

    def _chunks(self, job_id: str) -> set[str]:
        out = subprocess.run(
            ["scontrol", "write", "batch_script", job_id, "-"], capture_output=True, text=True, timeout=10
        )
        return set(re.findall(r"sweep_chunk:sweep=\w+,chunk=\d+", out.stdout))

    def _poll(self):
        while not self._stop.is_set():
            now = time.monotonic()
            for job_id, name in self.live().items():
                if job_id not in self.jobs:
                    self.jobs[job_id] = {
                        "name": name,
                        "chunks": self._chunks(job_id),
                        "first": now,
                        "last": now,
                    }
                self.jobs[job_id]["last"] = now
            time.sleep(0.3)

    def stop(self):
        self._stop.set()
        self._thread.join()

    def overlapping_duplicates(self) -> list[tuple[str, str, str]]:
        """(chunk, job, job) for two jobs alive at the same time that compute the same chunk."""
        items = sorted(self.jobs.items())
        return [
            (c, a, b)
            for i, (a, ja) in enumerate(items)
            for b, jb in items[i + 1 :]
            for c in ja["chunks"] & jb["chunks"]
            if ja["first"] <= jb["last"] and jb["first"] <= ja["last"]
        ]


@pytest.mark.slow
@pytest.mark.slurm
def test_killed_driver_documented_recovery_runs_no_chunk_twice(slurm_cluster, local_csv, tmp_path):
    """docs/workflow.rst "Recovery": kill -9 of the driver mid-sweep leaves its Slurm jobs running;
    a plain rerun is refused naming them, workflow/scripts/recover.py cancels them and unlocks, and
    the rerun with --rerun-incomplete never has two jobs computing one chunk at the same time."""
    repo = copy_repo(tmp_path / "repo")
    watch = JobWatch(repo)
    try:

        def a_job_runs():
            return any(j["chunks"] for j in watch.jobs.values()) and bool(watch.live())

        killed = run_hard(
            ["--workflow-profile", "workflow/profiles/slurm", TARGET, *CONFIG],
            repo,
            600,
            stop_when=a_job_runs,
        )
        assert killed is None, "the run finished before it could be interrupted"
        orphans = watch.live()
        assert orphans, "the killed driver's Slurm jobs should still be queued or running"
        refused = run_hard(["--workflow-profile", "workflow/profiles/slurm", TARGET, *CONFIG], repo, 120)
        assert refused.returncode != 0
        errors = [ln for ln in refused.stdout.splitlines() if ln.startswith("error:")]
        assert len(errors) == 1 and "left" in errors[0] and "recover.py" in errors[0], refused.stdout[-2000:]
        assert "Traceback" not in refused.stdout
        recover = subprocess.run(
            [sys.executable, "workflow/scripts/recover.py"],
            cwd=repo,
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert recover.returncode == 0, recover.stderr
        assert not watch.live(), "recover.py left jobs of the dead run in the queue"
        dead_runs = {j["name"] for j in watch.jobs.values()}
        res = run_hard(["--workflow-profile", "workflow/profiles/slurm", TARGET, *CONFIG], repo, 900)
        assert res.returncode == 0, res.stdout[-4000:]
    finally:
        watch.stop()
        _cancel(set(watch.live()))
    assert (repo / TARGET).read_bytes() == local_csv
    rerun_jobs = [j for j in watch.jobs.values() if j["name"] not in dead_runs]
    assert rerun_jobs and all(
        j["first"] > max(o["last"] for o in watch.jobs.values() if o["name"] in dead_runs) for j in rerun_jobs
    ), "a job of the rerun ran beside one of the dead run"
    assert any(j["chunks"] for j in rerun_jobs), (
        "no chunk read from the rerun's batch scripts: nothing checked"
    )
    assert not watch.overlapping_duplicates(), watch.overlapping_duplicates()
    assert not list((repo / "results").rglob(".*.tmp*")), "temporary files left behind"


def test_job_watch_finds_two_live_jobs_on_one_chunk():
    """The duplicate detector of the recovery test (no Slurm needed): overlapping lifetimes with a
    shared chunk are reported, disjoint lifetimes or disjoint chunks are not."""
    watch = object.__new__(JobWatch)  # no polling thread
    a, b = "sweep_chunk:sweep=s,chunk=0", "sweep_chunk:sweep=s,chunk=1"
    watch.jobs = {
        "1": {"name": "dead", "chunks": {a, b}, "first": 0.0, "last": 5.0},
        "2": {"name": "new", "chunks": {a}, "first": 4.0, "last": 9.0},
        "3": {"name": "new", "chunks": {b}, "first": 6.0, "last": 9.0},
        "4": {"name": "new", "chunks": {"sweep_chunk:sweep=s,chunk=2"}, "first": 1.0, "last": 2.0},
    }
    assert watch.overlapping_duplicates() == [(a, "1", "2")]
    watch.jobs["2"]["first"] = 5.5
    assert watch.overlapping_duplicates() == []


@pytest.mark.slow
@pytest.mark.slurm
def test_rejected_submission_shows_slurms_message(slurm_cluster, tmp_path):
    """A group job Slurm refuses (impossible memory) fails with sbatch's own message, not `message: None`."""
    repo = copy_repo(tmp_path / "repo")
    res = run_hard(
        [
            "--workflow-profile",
            "workflow/profiles/slurm",
            "--retries",
            "0",
            "--set-resources",
            "sweep_chunk:mem_mb=100000000",
            "--",
            f"results/sweeps/{SWEEP}/chunk_0.csv",
        ],
        repo,
        300,
    )
    assert res.returncode != 0
    assert "Error in group sweeps: SLURM sbatch failed" in res.stdout, res.stdout[-3000:]
    assert "Memory specification can not be satisfied" in res.stdout, res.stdout[-3000:]
