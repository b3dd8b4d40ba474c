"""The workarounds for Snakemake's scheduler and logging (``subdiv.repro.snakemake_fixes``)."""

from __future__ import annotations

import threading
import time
from types import SimpleNamespace

import pytest

pytest.importorskip("snakemake")

from snakemake.scheduling.job_scheduler import JobScheduler  # noqa: E402

from subdiv.repro.snakemake_fixes import one_reevaluation_timer  # noqa: E402


def _pending_timers() -> int:
    return sum(isinstance(t, threading.Timer) and t.is_alive() for t in threading.enumerate())


def test_the_scheduler_keeps_one_reevaluation_timer_and_still_wakes_up():
    assert one_reevaluation_timer() and one_reevaluation_timer()
    scheduler = SimpleNamespace(_open_jobs=threading.Semaphore(0))
    before = _pending_timers()
    for _ in range(50):  # fifty passes of the loop with jobs waiting for a core
        JobScheduler._schedule_reevalutation(scheduler, 0.2)
    assert _pending_timers() - before == 1
    assert scheduler._open_jobs.acquire(timeout=5)  # the loop is woken once, as promised
    assert not scheduler._open_jobs.acquire(timeout=0.5)  # and not fifty times
    # once the timer has fired, the next pass arms a new one
    deadline = time.monotonic() + 5
    while scheduler._subdiv_pending_timer.is_alive() and time.monotonic() < deadline:
        time.sleep(0.01)
    JobScheduler._schedule_reevalutation(scheduler, 0.05)
    assert scheduler._open_jobs.acquire(timeout=5)
    assert scheduler._subdiv_pending_timer.daemon  # never holds the process at exit
