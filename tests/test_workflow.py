"""The Snakemake workflow: lint, dry run, schema errors, and a full end-to-end run in a copy."""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from subdiv.repro.checkout import copy_checkout
from subdiv.repro.ledger import LEDGER_COLUMNS

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def copy_repo(dest: Path) -> Path:
    return copy_checkout(ROOT, dest)


def smk(cwd: Path, *args, timeout=900, env=None):
    """``snakemake *args`` in ``cwd`` (fixed ``SOURCE_DATE_EPOCH``; ``env`` adds variables)."""
    env = {**os.environ, "SOURCE_DATE_EPOCH": "1700000000", **(env or {})}
    return subprocess.run(
        SNAKEMAKE + list(args), cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env
    )


def test_lint_is_clean(tmp_path):
    repo = copy_repo(tmp_path / "repo")
    res = smk(repo, "--lint")
    assert res.returncode == 0 and "Congratulations" in res.stdout + res.stderr


def test_dry_run_lists_every_target(tmp_path):
    repo = copy_repo(tmp_path / "repo")
    res = smk(repo, "-n")
    assert res.returncode == 0, res.stderr
    assert "report_html" in res.stdout and "alshammari_table2_reading" in res.stdout


def test_default_profile_sets_cores(tmp_path):
    """`snakemake all` with no flags must work: the default workflow profile sets the cores."""
    repo = copy_repo(tmp_path / "repo")
    res = smk(repo, "all", "-n")
    assert res.returncode == 0, res.stderr
    assert "profiles/default" in res.stdout + res.stderr


@pytest.mark.parametrize(
    "edit, message",
    [
        (("config/config.yaml", "max_L: 8", "max_L: zero"), "max_L"),
        (("config/config.yaml", "papers: [pitolli2014, alshammari2025]", "papers: [nobody2099]"), "papers"),
        (("config/config.yaml", "  dps: 50 ", "  dps: 5 "), "dps"),
        (("config/config.yaml", "max_L: 8", "max_L: 8\nunknown_key: 1"), "unknown_key"),
        (
            (
                "config/masks.yaml",
                'a_tilde_2:  {family: a_tilde_2, params: {}, source: "Pitolli eq. (5.1)"}',
                'a_tilde_2:  {family: nosuchfamily, params: {}, source: "x"}',
            ),
            "nosuchfamily",
        ),
        (
            (
                "config/claims.yaml",
                "  - id: pitolli2014:table1:d1_b3",
                "  - id: pitolli2014:table1:d1_a_tilde",
            ),
            "duplicate",
        ),
        (
            ("config/config.yaml", "masks: [b3, a_tilde], data", "masks: [b3, missing_mask], data"),
            "missing_mask",
        ),
        (("config/config.yaml", "formats: [pdf, png]", "formats: [pdf, png"), "malformed YAML"),
    ],
)
def test_broken_config_is_refused_with_one_clear_line(tmp_path, edit, message):
    repo = copy_repo(tmp_path / "repo")
    path, old, new = edit
    text = (repo / path).read_text()
    assert old in text
    (repo / path).write_text(text.replace(old, new, 1))
    res = smk(repo, "-n")
    assert res.returncode != 0
    assert message in res.stdout + res.stderr
    assert not (repo / "results").exists()


@pytest.mark.slow
@pytest.mark.workflow
def test_end_to_end_every_target_exists(built):
    res = smk(built, "--cores", "2", "--list-target-rules")
    assert res.returncode == 0
    dry = smk(built, "-n")
    assert "Nothing to be done" in dry.stdout + dry.stderr
    for paper in ("pitolli2014", "alshammari2025"):
        for n in range(1, 7):
            for ext in ("pdf", "png", "json"):
                assert (built / "results" / paper / f"fig{n}.{ext}").stat().st_size > 0
    for name in ("claims.csv", "errata.csv", "findings.csv", "errata.md", "provenance.json", "report.html"):
        assert (built / "results" / name).stat().st_size > 0
    html = (built / "results" / "report.html").read_text()
    n_sweeps = len(list((built / "results" / "sweeps").glob("*.png")))
    assert n_sweeps == 4
    n_regularity = len(list((built / "results" / "regularity").glob("*.png")))
    from subdiv.repro.regularity_curves import CURVES

    assert (
        n_regularity == len(CURVES)
        and (built / "results" / "regularity" / "exact_ranges.json").stat().st_size > 0
    )
    assert (built / "results" / "alshammari2025" / "table2.png").stat().st_size > 0
    # 12 figures of the papers, the Table 2 plot, the sweeps and the regularity curves
    assert html.count("data:image/png;base64,") == 12 + 1 + n_sweeps + n_regularity


def _same(published: str, computed: str) -> bool | None:
    def norm(s):
        return s.strip().strip("[]()").replace(" ", "").split(",")

    try:
        return [Fraction(x) for x in norm(published)] == [Fraction(x) for x in norm(computed)]
    except (ValueError, ZeroDivisionError):
        return None


@pytest.mark.slow
@pytest.mark.workflow
def test_ledger_parses_and_every_match_matches(built):
    with open(built / "results" / "claims.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert rows and list(rows[0]) == LEDGER_COLUMNS
    assert {r["verdict"] for r in rows} <= {"match", "mismatch", "unverifiable"}
    assert all(r["computed"] for r in rows)
    ids = [r["id"] for r in rows]
    assert len(ids) == len(set(ids))
    for r in rows:
        exact = _same(r["published"], r["computed"])
        if r["published"] in ("true", "false") and r["computed"] in ("true", "false"):
            assert (r["published"] == r["computed"]) == (r["verdict"] == "match"), r["id"]
        elif exact is not None:
            assert exact == (r["verdict"] == "match"), r["id"]
    errata = (built / "results" / "errata.md").read_text()
    for r in rows:
        if r["verdict"] == "mismatch":
            assert r["id"] in errata and r["erratum"] in errata


@pytest.mark.slow
@pytest.mark.workflow
def test_the_ledger_writes_its_mathematics_as_tex(built):
    """What the ledger and the findings say in their own words (computed values, notes, quantities,
    places; not the papers' quotes and printed values) writes its formulas as TeX that converts."""
    from subdiv.repro.mathml import to_html

    from .test_mathml import ascii_math

    columns = {
        "claims.csv": ("quantity", "location", "computed", "note"),
        "findings.csv": ("topic", "statement", "computed", "note"),
    }
    for name, cols in columns.items():
        with open(built / "results" / name, newline="") as fh:
            rows = list(csv.DictReader(fh))
        assert rows and set(cols) <= set(rows[0]), name
        bad = [(r["id"], c, hits) for r in rows for c in cols if (hits := ascii_math(r[c]))]
        assert bad == [], f"{name}: {len(bad)} cells with ASCII mathematics, e.g. {bad[:3]}"
        failed = [(r["id"], c) for r in rows for c in cols if to_html(r[c], warn=False)[1]]
        assert failed == [], f"{name}: formulas that do not convert: {failed[:5]}"


@pytest.mark.slow
@pytest.mark.workflow
def test_changing_one_mask_reruns_only_its_dependents(built, tmp_path):
    repo = copy_repo(tmp_path / "repo")
    shutil.copytree(built / "results", repo / "results")
    shutil.copytree(built / ".snakemake", repo / ".snakemake", ignore=shutil.ignore_patterns("log", "locks"))
    masks = repo / "config" / "masks.yaml"
    masks.write_text(
        masks.read_text().replace(
            'source: "Alshammari Remark 1, $R_B$ mask as printed (10 entries)"',
            'source: "Alshammari Remark 1 (edited)"',
        )
    )
    res = smk(repo, "-n", "--quiet", "rules")
    assert res.returncode == 0, res.stderr
    out = res.stdout
    rules = {line.split()[0] for line in out.splitlines() if line.strip()}  # the job-stats table
    # R_B's export job reruns, and of the consumers only those that use R_B
    assert {"export_mask", "claims"} <= rules, out
    assert "figure" not in rules and "alshammari_table2_reading" not in rules, out


def _job_counts(out: str) -> dict[str, int]:
    """The job-stats table of ``snakemake -n --quiet rules``: rule -> number of jobs."""
    counts = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit():
            counts[parts[0]] = int(parts[1])
    return counts


def test_default_scale_runs_one_process_per_sweep_and_curve_and_none_per_mask(tmp_path):
    """Each script job is a new process paying ~1 s of start-up: at the default scale each sweep and
    curve is one job (no chunk jobs) and the mask exports run in Snakemake's own process (a `run:`
    block, threads by the default profile); `large` fans out into the chunks."""
    from subdiv.repro.config import load_yaml
    from subdiv.repro.validate import load_workflow_config

    repo = copy_repo(tmp_path / "repo")
    small = _job_counts(smk(repo, "-n", "--quiet", "rules").stdout)
    plan = load_workflow_config(repo, load_yaml(repo / "config" / "config.yaml"))
    assert small["export_mask"] == len(plan["masks"]["masks"])
    masks_rule = (repo / "workflow" / "rules" / "masks.smk").read_text()
    assert "    run:\n" in masks_rule and "script:" not in masks_rule
    profile = load_yaml(repo / "workflow" / "profiles" / "default" / "config.yaml")
    assert profile["force-use-threads"] is True
    assert "sweep_chunk" not in small and "regularity_chunk" not in small, small
    assert small["sweep_aggregate"] == len(plan["sweep_names"]) and small["regularity_curve"] == len(
        plan["regularity_curves"]
    )
    large = _job_counts(smk(repo, "-n", "--quiet", "rules", "--config", "sweep_scale=large").stdout)
    plan = load_workflow_config(repo, {**load_yaml(repo / "config" / "config.yaml"), "sweep_scale": "large"})
    assert (
        large["sweep_chunk"]
        == sum(plan["sweep_chunks"][n] for n in plan["sweep_names"])
        > len(plan["sweep_names"])
    )
    assert (
        large["regularity_chunk"]
        == plan["regularity_chunks"] * len(plan["regularity_curves"])
        > len(plan["regularity_curves"])
    )


def _readme_steps(text: str):
    """The worked example of config/README.md ("Adding a figure or table"): one
    ``(action, path, anchor line, code)`` per step, exactly as a reader would apply them."""
    import re

    section = text.split("## Adding a figure or table", 1)[1].split("\n## ", 1)[0]
    pattern = re.compile(r"\*\*Step \d+\.\*\*(?P<say>.*?)```\w*\n(?P<code>.*?)```", re.S)
    for match in pattern.finditer(section):
        say = match["say"]  # anchors keep their indentation: not whitespace-collapsed
        path = re.search(r"`((?:src|config)/[^`]+)`", say)[1]
        anchor = re.search(r"(after|before) the line `([^`\n]+)`", say)
        if anchor:
            yield anchor[1], path, anchor[2], match["code"]
        else:
            assert "append to" in say, say
            yield "append", path, None, match["code"]


def _apply(repo: Path, action: str, path: str, anchor: str | None, code: str) -> None:
    target = repo / path
    lines = target.read_text(encoding="utf-8").splitlines(keepends=True)
    if action == "append":
        lines.append("\n\n" + code)
    else:
        where = [i for i, line in enumerate(lines) if line.rstrip("\n") == anchor]
        assert len(where) == 1, (
            f"{path}: the line {anchor!r} is not unique (or missing): {len(where)} matches"
        )
        lines.insert(where[0] + (1 if action == "after" else 0), code)
    target.write_text("".join(lines), encoding="utf-8")


@pytest.mark.slow
@pytest.mark.workflow
def test_newcomer_adds_a_figure_from_the_readme(tmp_path):
    """A figure is added by following config/README.md alone (function, registry line,
    config, schema, caption) -- no rule is written -- and the workflow builds it and lists it in
    `all`."""
    repo = copy_repo(tmp_path / "repo")
    steps = list(_readme_steps((repo / "config" / "README.md").read_text(encoding="utf-8")))
    assert len(steps) == 5
    for step in steps:
        _apply(repo, *step)
    env_path = {"PYTHONPATH": str(repo / "src")}  # the copy's subdiv, with the new function
    res = smk(
        repo,
        *["results/pitolli2014/fig7.png", "results/pitolli2014/fig7.json", "--cores", "1"],
        timeout=600,
        env=env_path,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    assert (repo / "results" / "pitolli2014" / "fig7.png").stat().st_size > 1000
    summary = (repo / "results" / "pitolli2014" / "fig7.json").read_text()
    assert '"b2"' in summary and '"b3"' in summary
    res = smk(repo, *["-n", "all", "--quiet", "host"], timeout=600, env=env_path)
    assert res.returncode == 0 and "results/pitolli2014/fig7.pdf" in res.stdout, res.stderr[-2000:]
    # and a mistake the README names is one line at parse time: drop the caption again
    captions = repo / "config" / "captions.yaml"
    captions.write_text(captions.read_text().replace("  fig7:\n    caption:", "  fig77:\n    caption:"))
    res = smk(repo, *["-n"], timeout=600, env=env_path)
    assert res.returncode != 0 and "config/captions.yaml: pitolli2014.fig7: missing" in res.stderr, (
        res.stderr[-2000:]
    )
