"""The CI helper scripts and the benchmark's Slurm probe (no Slurm stall at start-up)."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from .conftest import load_script

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = sorted((ROOT / ".ci").iterdir())


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.name for p in SCRIPTS])
def test_ci_scripts_parse(script):
    subprocess.run(["bash", "-n", str(script)], check=True)


def test_slurm_down_stops_only_its_daemons_and_moves_the_client_config_aside():
    text = (ROOT / ".ci" / "slurm-down").read_text()
    code = "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("#"))
    assert "pkill" not in code and "killall" not in code  # by pid file, never by name
    for pid_file in ("/run/slurmd.pid", "/run/slurmctld.pid", "/run/munge/munged.pid"):
        assert f"stop {pid_file}" in code
    # a slurm.conf naming a controller that is not running makes every snakemake start wait 10 s
    assert "mv -f /etc/slurm/slurm.conf /etc/slurm/slurm.conf.down" in code
    assert "rm -f /etc/slurm/slurm.conf.down" in (ROOT / ".ci" / "slurm-up").read_text()


@pytest.fixture(scope="module")
def bench():
    return load_script(ROOT / "benchmarks" / "run.py", "bench_run")


def test_slurm_probe_does_not_run_without_client_tools(bench, monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))
    secs, note = bench.slurm_probe()
    assert secs == 0.0 and "does not run" in note


def test_slurm_probe_explains_a_configured_but_absent_controller(bench, monkeypatch, tmp_path):
    fake = tmp_path / "bin"
    fake.mkdir()
    for tool in ("sinfo", "scontrol"):
        (fake / tool).write_text("#!/bin/sh\nexit 1\n")
        (fake / tool).chmod(0o755)
    conf = tmp_path / "slurm.conf"
    conf.write_text("SlurmctldHost=nowhere\n")
    monkeypatch.setenv("PATH", f"{fake}:/usr/bin:/bin")
    monkeypatch.setenv("SLURM_CONF", str(conf))
    secs, note = bench.slurm_probe()
    assert secs < 5 and "names one" in note
    conf.unlink()
    assert "fails at once" in bench.slurm_probe()[1]


def test_benchmark_names_the_rule_of_every_benchmark_file(bench):
    """Section 3 adds up Snakemake's benchmark: files by rule: every rule's benchmark path (an
    instance of it) maps back to that rule."""
    import re

    from subdiv.repro.artifacts import REGISTRY

    text = "\n".join(p.read_text() for p in sorted((ROOT / "workflow" / "rules").glob("*.smk")))
    rules = {}
    for block in re.split(r"^(?=rule |use rule )", text, flags=re.M):
        head = re.match(r"rule (\w+):", block)
        path = re.search(r'^    benchmark:\n        "logs/benchmarks/([^"]+)"', block, re.M)
        if head and path:
            rules[head[1]] = path[1]
    assert {
        "figure",
        "table",
        "claims",
        "sweep_chunk",
        "regularity_curve",
        "alshammari_table2_reading",
    } <= set(rules)
    example = {
        "paper": "pitolli2014",
        "sweep": "a_gamma_n",
        "chunk": "0",
        "curve": "alshammari",
        "variant": "eq5_relative",
    }
    names = {"figure": "fig1", "table": "table1"}
    for rule, path in rules.items():
        rel = path.format(**example, name=names.get(rule, "x"))
        assert bench._rule_of(rel) == rule, (rule, rel)
    kinds = {a.kind for a in REGISTRY.values()}
    assert "table_with_summary" in kinds
    with_summary = next(f"{p}/{n}.tsv" for (p, n), a in REGISTRY.items() if a.kind == "table_with_summary")
    assert bench._rule_of(with_summary) == "table_with_summary"
