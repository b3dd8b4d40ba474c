"""Reliability: a catalogue of broken inputs, interrupted runs, determinism, certified digits.

Every broken input must give one line naming the file, the key and the bad value, a non-zero
exit, no Python traceback, and no result file.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from subdiv.cli import main as cli_main
from subdiv.errors import SubdivError
from subdiv.refine import as_exact
from subdiv.repro.table2 import table2_errors

from .test_workflow import copy_repo, smk

#: a command-line error: "subdiv: error: ..." or, for an option argparse refuses, "subdiv <command>: error: ..."
ONE_LINE_ERROR = re.compile(r"subdiv( [a-z]+)?: error: ")

CFG, MASKS, CLAIMS, SWEEPS = (
    "config/config.yaml",
    "config/masks.yaml",
    "config/claims.yaml",
    "config/sweeps.yaml",
)
A_TILDE = 'coefficients: "1/8 3/16 3/8 1/2 5/8 1/2 3/8 3/16 1/8"'
B3 = 'b3:        {family: bspline, params: {N: 3}, source: "Pitolli eq. (2.16), $N = 3$; Sect. 3"}'

# (id, file, old text, new text, substrings that the one error line must contain)
PARSE_TIME = [
    (
        "malformed-yaml-config",
        CFG,
        "formats: [pdf, png]",
        "formats: [pdf, png",
        ["config/config.yaml", "malformed YAML", "line"],
    ),
    ("malformed-yaml-masks", MASKS, "masks:\n", "masks:\n  - [\n", ["config/masks.yaml", "malformed YAML"]),
    ("unknown-key", CFG, "max_L: 8", "max_L: 8\nmax_l: 8", ["config/config.yaml", "max_l"]),
    ("missing-key", CFG, "max_L: 8 ", "# max_L removed ", ["config/config.yaml", "max_L"]),
    ("wrong-type", CFG, "max_L: 8", "max_L: eight", ["config/config.yaml", "max_L", "eight"]),
    (
        "coefficient-div-zero",
        MASKS,
        A_TILDE,
        'coefficients: "1/0 3/16 3/8 1/2 5/8 1/2 3/8 3/16 1/8"',
        ["config/masks.yaml", "a_tilde", "1/0"],
    ),
    ("coefficient-abc", MASKS, A_TILDE, 'coefficients: "abc 3/16"', ["config/masks.yaml", "a_tilde", "abc"]),
    ("coefficient-nan", MASKS, A_TILDE, 'coefficients: "nan 1"', ["config/masks.yaml", "a_tilde", "nan"]),
    ("coefficient-inf", MASKS, A_TILDE, 'coefficients: "inf 1"', ["config/masks.yaml", "a_tilde", "inf"]),
    ("empty-mask", MASKS, A_TILDE, 'coefficients: "0 0 0"', ["config/masks.yaml", "a_tilde", "empty"]),
    (
        "arity-below-two",
        MASKS,
        '    arity: 3\n    source: "Pitolli Sect. 3, $a(1/8',
        '    arity: 1\n    source: "Pitolli Sect. 3, $a(1/8',
        ["config/masks.yaml", "a_tilde", "arity"],
    ),
    ("parameter-out-of-range", MASKS, B3, B3.replace("N: 3", "N: -1"), ["config/masks.yaml", "b3", "N=-1"]),
    (
        "float-parameter",
        MASKS,
        'params: {gamma: "3/4", N: 2}',
        "params: {gamma: 0.75, N: 2}",
        ["config/masks.yaml", "gamma", "0.75"],
    ),
    (
        "unknown-family",
        MASKS,
        B3,
        B3.replace("family: bspline", "family: bsplien"),
        ["config/masks.yaml", "b3", "bsplien"],
    ),
    (
        "figure-missing-mask",
        CFG,
        "masks: [b3, a_tilde], data",
        "masks: [b3, a_tildee], data",
        ["config/config.yaml", "fig1", "a_tildee"],
    ),
    (
        "claim-missing-mask",
        CLAIMS,
        "    mask: b3\n    divided_difference: 1",
        "    mask: b33\n    divided_difference: 1",
        ["config/claims.yaml", "b33"],
    ),
    ("duplicate-mask", MASKS, B3, B3 + "\n  " + B3, ["config/masks.yaml", "duplicate key", "b3"]),
    (
        "duplicate-claim-id",
        CLAIMS,
        "  - id: pitolli2014:table1:d1_b3",
        "  - id: pitolli2014:table1:d1_a_tilde",
        ["config/claims.yaml", "duplicate claim id"],
    ),
    (
        "duplicate-sweep-point",
        SWEEPS,
        "N: {values: [2, 3, 4, 5, 6, 7]",
        "N: {values: [2, 3, 3, 5, 6, 7]",
        ["config/sweeps.yaml", "a_gamma_n", "duplicate"],
    ),
    (
        "sweep-unknown-family",
        SWEEPS,
        "family: four_point_ternary",
        "family: four_points",
        ["config/sweeps.yaml", "four_points"],
    ),
    ("precision-too-low", CFG, "  dps: 50 ", "  dps: 5 ", ["config/config.yaml", "precision.dps", "5"]),
    (
        "certified-digits-above-precision",
        CFG,
        "min_certified_digits: 20",
        "min_certified_digits: 60",
        ["config/config.yaml", "min_certified_digits", "60"],
    ),
    (
        "bad-claim-id",
        CLAIMS,
        "  - id: pitolli2014:table1:d1_b3",
        "  - id: somebody:table1:d1_b3",
        ["config/claims.yaml", "somebody"],
    ),
]

# broken inputs only a running job can see: (id, file, old, new, target, substrings)
JOB_TIME = [
    (
        "absurd-levels",
        CFG,
        "  fig2:\n    level: 5",
        "  fig2:\n    level: 40",
        "results/pitolli2014/fig2.pdf",
        ["config/config.yaml", "pitolli2014.fig2", "would produce", "max_points"],
    ),
    (
        "negative-levels",
        CFG,
        "  fig2:\n    level: 5",
        "  fig2:\n    level: -1",
        "results/pitolli2014/fig2.pdf",
        ["config/config.yaml", "pitolli2014.fig2", "-1"],
    ),
    (
        "sum-rules-broken",
        MASKS,
        'ra_2o7:    {family: alshammari, params: {psi0: "2/7"}, source: "Alshammari Figs. 1, 6"}',
        'ra_2o7:    {coefficients: "1 2 3", offset: -1, arity: 3, source: "broken"}',
        "results/alshammari2025/fig1.pdf",
        ["config/config.yaml", "alshammari2025.fig1", "'ra_2o7'", "sum rules", "residue sums"],
    ),
]


def _edit(repo: Path, path: str, old: str, new: str) -> None:
    text = (repo / path).read_text()
    assert old in text, f"catalogue entry out of date: {old!r} not in {path}"
    (repo / path).write_text(text.replace(old, new, 1))


def _check_one_line(res, substrings):
    out = res.stdout + res.stderr
    assert res.returncode != 0
    assert "Traceback" not in out
    lines = [ln for ln in out.splitlines() if ln.startswith("error:")]
    assert lines, out[-2000:]
    assert any(all(s in ln for s in substrings) for ln in lines), lines


@pytest.mark.parametrize("case", PARSE_TIME, ids=[c[0] for c in PARSE_TIME])
def test_broken_config_catalogue(tmp_path, case):
    _, path, old, new, substrings = case
    repo = copy_repo(tmp_path / "repo")
    _edit(repo, path, old, new)
    res = smk(repo, "-n")
    _check_one_line(res, substrings)
    assert not (repo / "results").exists()


@pytest.mark.slow
@pytest.mark.parametrize("case", JOB_TIME, ids=[c[0] for c in JOB_TIME])
def test_broken_input_found_by_a_job_leaves_no_output(tmp_path, case):
    _, path, old, new, target, substrings = case
    repo = copy_repo(tmp_path / "repo")
    _edit(repo, path, old, new)
    res = smk(repo, "--cores", "1", target)
    _check_one_line(res, substrings)
    stem = repo / Path(target).with_suffix("")
    for ext in (".pdf", ".png", ".json"):
        assert not stem.with_suffix(ext).exists()
    assert not list((repo / "results").rglob(".*tmp*"))


def test_unusable_output_directory_is_refused(tmp_path):
    repo = copy_repo(tmp_path / "repo")
    (repo / "results").write_text("not a directory\n")
    res = smk(repo, "-n")
    _check_one_line(res, ["results", "not a directory"])
    assert (repo / "results").read_text() == "not a directory\n"


@pytest.mark.parametrize(
    "args, substring",
    [
        (["analyse", "--mask", "1/0"], "1/0"),
        (["analyse", "--mask", "1 1 1", "--max-L", "0"], "--max-L: 0 is below the minimum of 1"),
        (["analyse", "--mask", "1 1", "--arity", "1"], "--arity: 1 is below the minimum of 2"),
        (["analyse", "--family", "alshammari", "--param", "psi0"], "psi0"),
        (["analyse", "--family", "nope"], "nope"),
        (["plot", "--mask", "1/3 2/3 1 2/3 1/3", "-o", "/proc/forbidden/phi.png"], "cannot write"),
    ],
)
def test_cli_bad_input_catalogue(capsys, args, substring):
    try:
        code = cli_main(args)
    except SystemExit as exc:  # option values refused by argparse itself
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2 and ONE_LINE_ERROR.match(err) and err.count("\n") == 1 and substring in err, err


def test_exact_path_refuses_floats():
    with pytest.raises(SubdivError, match="float"):
        as_exact([0.1, 2])


def test_table2_search_refuses_impossible_digit_counts():
    variant = {"name": "eq5_relative", "psi_rule": "eq5", "tau": "1", "grid": "relative"}
    with pytest.raises(SubdivError, match="digits = 40 must be in 1..30"):
        table2_errors(variant, i0_values=[2], dps=20, report_digits=4, search={"digits": 40})


def _files(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes() for p in sorted((root / "results").rglob("*")) if p.is_file()
    }


@pytest.mark.slow
@pytest.mark.workflow
def test_no_op_rerun_touches_nothing(built):
    before = {p: p.stat().st_mtime_ns for p in (built / "results").rglob("*") if p.is_file()}
    res = smk(built, "--cores", "2")
    assert res.returncode == 0 and "Nothing to be done" in res.stdout + res.stderr
    after = {p: p.stat().st_mtime_ns for p in (built / "results").rglob("*") if p.is_file()}
    assert before == after


@pytest.mark.slow
@pytest.mark.workflow
def test_sigkill_mid_run_then_rerun_gives_identical_results(built, tmp_path):
    """Kill snakemake with SIGKILL mid-run; rerunning completes with byte-identical results."""
    repo = copy_repo(tmp_path / "repo")
    env = {**os.environ, "SOURCE_DATE_EPOCH": "1700000000"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "snakemake", "--cores", "2"],
        cwd=repo,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(list((repo / "results").rglob("*.png"))) < 4:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (repo / "results" / "report.html").exists(), "run finished before the kill"
    assert smk(repo, "--unlock").returncode == 0
    res = smk(repo, "--cores", "2", "--rerun-incomplete")
    assert res.returncode == 0, res.stderr[-3000:]
    assert _files(repo) == _files(built)
    assert not list((repo / "results").rglob(".*.tmp*")), "stale temporary files left behind"


@pytest.mark.slow
@pytest.mark.workflow
def test_two_clean_runs_in_different_directories_are_byte_identical(built, tmp_path):
    repo = copy_repo(tmp_path / "elsewhere" / "repo")
    res = smk(repo, "--cores", "2")
    assert res.returncode == 0, res.stderr[-3000:]
    first, second = _files(built), _files(repo)
    assert first.keys() == second.keys() and first == second


# ---------------------------------------------------------------------------------------------
# No config typo changes a result silently, nothing unbounded.
#
# Config cases run the workflow's parse-time entry point (subdiv.repro.validate.load_workflow_config,
# what workflow/rules/common.smk calls) in a subprocess under setrlimit (address space, CPU), so
# each is proven to answer in one line, in bounded time and memory; a few run real `snakemake -n`.

import copy  # noqa: E402
import resource  # noqa: E402
import shutil  # noqa: E402

from subdiv.repro import config as rc  # noqa: E402
from subdiv.repro import validate as rv  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CAPTIONS, FINDINGS = "config/captions.yaml", "config/findings.yaml"
LIMIT_AS = 1500 * 2**20  # bytes of address space a refused input may use
LIMIT_CPU = 60  # CPU seconds
WALL = 45  # seconds


def _limits():
    resource.setrlimit(resource.RLIMIT_AS, (LIMIT_AS, LIMIT_AS))
    resource.setrlimit(resource.RLIMIT_CPU, (LIMIT_CPU, LIMIT_CPU))


def _run_bounded(args, cwd):
    t0 = time.monotonic()
    res = subprocess.run(
        args,
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=WALL,
        preexec_fn=_limits,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
    )
    return res, time.monotonic() - t0


def _results_state():
    results = ROOT / "results"
    if not results.is_dir():
        return None
    return {str(p.relative_to(results)): p.stat().st_mtime_ns for p in results.rglob("*") if p.is_file()}


def _config_copy(tmp_path: Path) -> Path:
    repo = tmp_path / "repo"
    shutil.copytree(ROOT / "config", repo / "config")
    return repo


_LOAD = (
    "import sys; from subdiv.repro.config import ConfigError\n"
    "from subdiv.repro.validate import load_workflow_config\n"
    "try:\n    load_workflow_config('.')\nexcept ConfigError as err:\n    print(f'error: {err}', file=sys.stderr); sys.exit(1)\n"
)

# (id, file, old text, new text (or callable(text) -> text), substrings of the one error line)
LARGE_GRID = '    grid:\n      gamma: {from: "0", to: "4000", step: "1"}\n      eta: {from: "0", to: "4000", step: "1"}\n'
BOMB = "".join(f"x{i}: &x{i} [" + ", ".join([f"*x{i - 1}"] * 9) + "]\n" for i in range(1, 10))
CONFIG_CASES = [
    # typos of keys
    (
        "typo-zoom",
        CFG,
        "    zoom: {x: [4, 8], y: [7, 11]}",
        "    zooom: {x: [4, 8], y: [7, 11]}",
        ["config/config.yaml", "pitolli2014.fig4.zooom", "did you mean `zoom`"],
    ),
    (
        "typo-closed",
        CFG,
        "  fig3:\n    level: 4\n    closed: true",
        "  fig3:\n    level: 4\n    close: true",
        ["config/config.yaml", "pitolli2014.fig3.close", "did you mean `closed`"],
    ),
    (
        "typo-fig1-steps",
        CFG,
        "data: [0, 5, 8, 9, 8, 5, 0], steps: 4",
        "data: [0, 5, 8, 9, 8, 5, 0], step: 4",
        ["pitolli2014.fig1.step", "did you mean `steps`"],
    ),
    (
        "typo-curve-color",
        CFG,
        'color: black, linestyle: "-"}',
        'colour: black, linestyle: "-"}',
        ["pitolli2014.fig5.curves[0].colour", "did you mean `color`"],
    ),
    (
        "typo-alshammari-derivative",
        CFG,
        "    derivative: 1\n",
        "    derivativ: 1\n",
        ["alshammari2025.fig5.derivativ", "derivative"],
    ),
    (
        "typo-table-theorem4",
        CFG,
        "product_length: 3}",
        "product_lenght: 3}",
        ["alshammari2025.table_theorem4.product_lenght", "product_length"],
    ),
    (
        "typo-table2-search",
        CFG,
        "stable_levels: 3",
        "stable_level: 3",
        ["alshammari2025.table2.search.stable_level", "stable_levels"],
    ),
    (
        "typo-section",
        CFG,
        "  table_bspline_formulas: {max_N: 8}",
        "  table_bspline_formulas: {max_N: 8}\n  table_bspline_formula: {max_N: 8}",
        ["pitolli2014.table_bspline_formula", "table_bspline_formulas"],
    ),
    (
        "typo-claim-divided-difference",
        CLAIMS,
        "    mask: b3\n    divided_difference: 1",
        "    mask: b3\n    divided_diference: 1",
        ["config/claims.yaml", "divided_diference", "did you mean `divided_difference`"],
    ),
    (
        "typo-claim-kind-argument",
        CLAIMS,
        "    at_least: true\n",
        "    at_leest: true\n",
        ["config/claims.yaml", "at_leest", "at_least"],
    ),
    (
        "claim-key-of-other-kind",
        CLAIMS,
        "    mask: b3\n    divided_difference: 1",
        "    mask: b3\n    divided_difference: 1\n    steps: 3",
        ["config/claims.yaml", "steps", "unknown key"],
    ),
    (
        "typo-claim-grid-parameter",
        CLAIMS,
        "    grid: {N: [1, 2, 3, 4, 5, 6, 7, 8]}",
        "    grid: {n: [1, 2, 3, 4, 5, 6, 7, 8]}",
        ["config/claims.yaml", "grid.n", "did you mean `N`"],
    ),
    (
        "typo-claim-table",
        CLAIMS,
        "  pitolli2014_table1:\n",
        "  pitolli2014_tabel1:\n",
        ["config/claims.yaml", "tables.pitolli2014_tabel1", "pitolli2014_table1"],
    ),
    (
        "typo-finding",
        FINDINGS,
        "    up_to_shift: true\n",
        "    up_to_shif: true\n",
        ["config/findings.yaml", "up_to_shif", "up_to_shift"],
    ),
    (
        "typo-sweep-key",
        SWEEPS,
        "    max_L: 3\n    plot: {x: gamma, group: N}",
        "    max_l: 3\n    plot: {x: gamma, group: N}",
        ["config/sweeps.yaml", "sweeps.a_gamma_n.max_l", "max_L"],
    ),
    (
        "typo-sweep-axis",
        SWEEPS,
        'gamma: {from: "0", to: "3/2", step: "1/8"}',
        'gamma: {from: "0", to: "3/2", stp: "1/8"}',
        ["config/sweeps.yaml", "sweeps.a_gamma_n.grid.gamma.stp", "step"],
    ),
    (
        "typo-sweep-axis-name",
        SWEEPS,
        'gamma: {from: "0", to: "3/2", step: "1/8"}',
        'gama: {from: "0", to: "3/2", step: "1/8"}',
        ["config/sweeps.yaml", "sweeps.a_gamma_n", "gama"],
    ),
    (
        "typo-test-data",
        SWEEPS,
        "convex: {order: 2, steps: 3,",
        "convex: {order: 2, step: 3,",
        ["config/sweeps.yaml", "test_data.convex.step", "steps"],
    ),
    (
        "typo-mask-key",
        MASKS,
        "    offset: -5\n",
        "    ofset: -5\n",
        ["config/masks.yaml", "masks.rb_remark1.ofset", "offset"],
    ),
    (
        "typo-caption-key",
        CAPTIONS,
        '    computed: "Exact limit points at level 5 (not iterates) of an open polygon."',
        '    computd: "Exact limit points at level 5 (not iterates) of an open polygon."',
        ["config/captions.yaml", "computd", "computed"],
    ),
    # late errors now found at parse time
    (
        "claim-missing-mask",
        CLAIMS,
        "    mask: b3\n    divided_difference: 1",
        "    divided_difference: 1",
        ["config/claims.yaml", "missing key 'mask'"],
    ),
    (
        "claim-result-missing-file",
        CLAIMS,
        "    result: alshammari2025_fig5",
        "    result: alshammari2025_fig55",
        [
            "config/claims.yaml",
            "result",
            "alshammari2025_fig55",
            "no such result file",
            "alshammari2025_fig5",
        ],
    ),
    (
        "sweep-compute-typo",
        SWEEPS,
        "compute: [sum_rules, factor_power, smoothness, upper_bound, reproduction_degree",
        "compute: [sum_rule, factor_power, smoothness, upper_bound, reproduction_degree",
        ["config/sweeps.yaml", "compute", "sum_rule"],
    ),
    (
        "sweep-keeps-typo",
        SWEEPS,
        "{keeps: [convex]}]",
        "{keeps: [convexx]}]",
        ["config/sweeps.yaml", "keeps", "convexx", "did you mean `convex`"],
    ),
    (
        "sweep-keeps-key-typo",
        SWEEPS,
        "{keeps: [convex]}]",
        "{keep: [convex]}]",
        ["config/sweeps.yaml", "four_point_mu.compute"],
    ),
    (
        "sweep-plot-axis",
        SWEEPS,
        "plot: {x: mu}",
        "plot: {x: muu}",
        ["config/sweeps.yaml", "plot.x", "muu", "grid axis"],
    ),
    (
        "sweeps-enabled-typo",
        CFG,
        "max_L: 8 ",
        "sweeps_enabled: [a_gamma_nn]\nmax_L: 8 ",
        ["config/config.yaml", "sweeps_enabled[0]", "a_gamma_nn"],
    ),
    (
        "captions-a-list",
        CAPTIONS,
        lambda t: "- just a list\n",
        None,
        ["config/captions.yaml", "(top level)", "object"],
    ),
    (
        "captions-missing-figure",
        CAPTIONS,
        '  fig6:\n    caption: "Fig. 6. ',
        '  fig66:\n    caption: "Fig. 6. ',
        ["config/captions.yaml", "pitolli2014.fig6", "missing"],
    ),
    (
        "non-utf8-byte",
        CFG,
        lambda t: t.replace("max_L: 8", "max_L: 8 # caf\udce9", 1),
        None,
        ["config/config.yaml", "line 4", "0xe9", "UTF-8"],
    ),
    (
        "figure-missing-mask-curves",
        CFG,
        '"psi0 = 6/7 (caption)": ra_6o7',
        '"psi0 = 6/7 (caption)": ra_6o8',
        ["config/config.yaml", "alshammari2025.fig3.curves", "ra_6o8", "did you mean `ra_6o7`"],
    ),
    (
        "claim-unknown-family",
        CLAIMS,
        "    a: {family: bspline}",
        "    a: {family: bsplin}",
        ["config/claims.yaml", "a.family", "bsplin"],
    ),
    (
        "claim-unknown-kind",
        CLAIMS,
        "    kind: coefficients\n",
        "    kind: coeficients\n",
        ["config/claims.yaml", "coeficients"],
    ),
    # budgets
    (
        "bspline-N-100000",
        MASKS,
        B3,
        B3.replace("N: 3", "N: 100000"),
        ["config/masks.yaml", "b3", "N=100,000", "over the limit of 40"],
    ),
    (
        "mask-too-long",
        MASKS,
        A_TILDE,
        'coefficients: "' + " ".join(["1/300"] * 300) + '"',
        ["config/masks.yaml", "a_tilde", "300 coefficients", "limit"],
    ),
    (
        "huge-number",
        MASKS,
        A_TILDE,
        'coefficients: "1e999999999 1 1"',
        ["config/masks.yaml", "a_tilde", "exponent", "limit"],
    ),
    (
        "5001-digit-number",
        MASKS,
        A_TILDE,
        'coefficients: "' + "7" * 5001 + ' 1 1"',
        ["config/masks.yaml", "a_tilde", "5,001 characters", "limit"],
    ),
    (
        "huge-arity",
        MASKS,
        '    arity: 3\n    source: "Pitolli Sect. 3, $a(1/8',
        '    arity: 100\n    source: "Pitolli Sect. 3, $a(1/8',
        ["config/masks.yaml", "a_tilde", "arity 100", "limit of 16"],
    ),
    (
        "dd-arity-zero",
        MASKS,
        "params: {points: 4, arity: 3}",
        "params: {points: 4, arity: 0}",
        ["config/masks.yaml", "rd_4pt", "arity=0"],
    ),
    (
        "dd-points-huge",
        MASKS,
        "params: {points: 4, arity: 3}",
        "params: {points: 4000, arity: 3}",
        ["config/masks.yaml", "rd_4pt", "points=4,000", "limit"],
    ),
    (
        "sweep-4001-squared",
        SWEEPS,
        '    grid:\n      gamma: {from: "1/128", to: "15/128", step: "1/128"}\n      eta: {from: "9/64", to: "31/64", step: "1/64"}\n',
        LARGE_GRID,
        ["config/sweeps.yaml", "abc_bell_region.grid", "16,008,001 points", "limit"],
    ),
    (
        "sweep-axis-too-long",
        SWEEPS,
        'mu: {from: "-1/6", to: "1/3", step: "1/72"}',
        'mu: {from: "-1/6", to: "1/3", step: "1/7200000000"}',
        ["config/sweeps.yaml", "four_point_mu", "3,600,000,001 points", "over the limit"],
    ),
    (
        "billion-laughs",
        CFG,
        "  fig1: {masks: [b3, a_tilde], data: [0, 5, 8, 9, 8, 5, 0], steps: 4}",
        "  fig1: {masks: [b3, a_tilde], data: [0, 5, 8, 9, 8, 5, 0], steps: 4, bomb: [&x0 [lol], "
        + ", ".join(f"&x{i} [" + ", ".join([f"*x{i - 1}"] * 9) + "]" for i in range(1, 10))
        + "]}",
        ["config/config.yaml", "alias", "not allowed"],
    ),
    (
        "merge-key",
        CFG,
        "  fig6:\n    steps: 2\n",
        "  fig6:\n    <<: {steps: 2}\n",
        ["config/config.yaml", "merge key"],
    ),
    (
        "config-file-too-big",
        CLAIMS,
        lambda t: t + "#" * 1_000_000 + "\n",
        None,
        ["config/claims.yaml", "bytes", "limit"],
    ),
    (
        "figure-level-budget",
        CFG,
        "  fig2:\n    level: 5",
        "  fig2:\n    level: 19",
        ["config/config.yaml", "pitolli2014.fig2.level", "19", "would produce", "memory.max_points"],
    ),
    (
        "figure-byte-budget",
        CFG,
        "  max_points: 200000000 ",
        "  max_points: 200000000\n  max_bytes: 1000000 ",
        ["config/config.yaml", "level", "bytes", "memory.max_bytes"],
    ),
    (
        "regularity-jobs",
        CFG,
        lambda t: t.replace("  points: 500 ", "  points: 100000 ").replace(
            "  chunk_size: 250 ", "  chunk_size: 1 "
        ),
        None,
        ["config/config.yaml", "chunk jobs", "limit"],
    ),
    (
        "deep-nesting",
        CFG,
        "  fig6:\n    steps: 2\n",
        "  fig6:\n    steps: 2\n    deep: " + "[" * 5000 + "]" * 5000 + "\n",
        ["config/config.yaml"],
    ),
    (
        "claim-grid-budget",
        CLAIMS,
        "    grid: {N: [1, 2, 3, 4, 5, 6, 7, 8]}",
        "    grid: {N: [" + ", ".join(map(str, range(20000))) + "]}",
        ["config/claims.yaml", "grid", "limit"],
    ),
    (
        "sweep-axis-beyond-float",
        SWEEPS,
        'mu: {from: "-1/6", to: "1/3", step: "1/72"}',
        'mu: {from: "-1e400", to: "1/3", step: "1/72"}',
        ["config/sweeps.yaml", "sweeps.four_point_mu.grid.mu", "-1e400", "about 10^401 points", "limit"],
    ),
    (
        "sweep-scale-typo",
        SWEEPS,
        "\nsweep_scale: small",
        "\nsweep_scale: smal",
        ["config/sweeps.yaml", "sweep_scale", "'smal'", "small", "large"],
    ),
    (
        "sweep-chunk-size-zero",
        SWEEPS,
        "\nchunk_size: 40 ",
        "\nchunk_size: 0 ",
        ["config/sweeps.yaml", "chunk_size", "0", "minimum of 1"],
    ),
    (
        "regularity-chunk-size-fraction",
        CFG,
        "  chunk_size: 250 ",
        "  chunk_size: 2.5 ",
        ["config/config.yaml", "regularity.chunk_size", "2.5", "integer"],
    ),
    (
        "caption-bad-tex",
        "config/captions.yaml",
        "after 4 iterations of $\\\\mathcal{S}_{\\\\mathbf{b}_3}$",
        "after 4 iterations of $\\\\frac{1}{2$",
        ["config/captions.yaml", "pitolli2014.fig1.caption", "\\frac{1}{2", "unbalanced braces"],
    ),
]


def _apply(repo: Path, path: str, old, new) -> None:
    target = repo / path
    text = target.read_text(encoding="utf-8")
    if callable(old):
        out = old(text)
        target.write_bytes(out.encode("utf-8", errors="surrogateescape"))
        return
    assert old in text, f"catalogue entry out of date: {old!r} not in {path}"
    target.write_text(text.replace(old, new, 1), encoding="utf-8")


@pytest.mark.parametrize("case", CONFIG_CASES, ids=[c[0] for c in CONFIG_CASES])
def test_config_refused_at_parse_time_bounded(tmp_path, case):
    _, path, old, new, substrings = case
    repo = _config_copy(tmp_path)
    _apply(repo, path, old, new)
    before = _results_state()
    res, seconds = _run_bounded([sys.executable, "-c", _LOAD], repo)
    _check_one_line(res, substrings)
    assert len([ln for ln in (res.stdout + res.stderr).splitlines() if ln.strip()]) == 1, res.stderr
    assert seconds < 20, f"{seconds:.1f} s"
    assert not (repo / "results").exists()
    assert _results_state() == before


def test_default_config_passes_parse_time_checks():
    data = rv.load_workflow_config(ROOT)
    assert set(data["sweep_sizes"]) == set(data["sweeps"]["sweeps"])


@pytest.mark.parametrize(
    ("override", "says"),
    [
        ({"sweep_chunk_size": 0}, "sweep_chunk_size: 0: 0 is less than the minimum of 1"),
        ({"sweep_scale": "larg"}, "sweep_scale: 'larg': 'larg' is not one of ['small', 'large']"),
    ],
    ids=["sweep-chunk-size-0", "sweep-scale-typo"],
)
def test_a_bad_config_override_is_named_as_the_override(override, says):
    """``snakemake --config KEY=VALUE`` with a bad value: the error names ``--config``, the key and the
    value (not config/config.yaml, which is fine)."""
    file_config = rc.load_yaml(ROOT / "config" / "config.yaml")
    with pytest.raises(rc.ConfigError) as err:
        rv.load_workflow_config(ROOT, config={**file_config, **override})
    assert str(err.value) == f"--config (over config/config.yaml): {says}"


# a few of the cases through real `snakemake -n` (the whole parse, with the Snakefile's own checks)
@pytest.mark.parametrize(
    "case_id",
    [
        "typo-zoom",
        "billion-laughs",
        "bspline-N-100000",
        "sweep-4001-squared",
        "claim-missing-mask",
        "captions-missing-figure",
    ],
)
def test_snakemake_dry_run_refuses_in_seconds(tmp_path, case_id):
    _, path, old, new, substrings = next(c for c in CONFIG_CASES if c[0] == case_id)
    repo = copy_repo(tmp_path / "repo")
    _apply(repo, path, old, new)
    t0 = time.monotonic()
    res = smk(repo, "-n", timeout=120)
    assert time.monotonic() - t0 < 60
    _check_one_line(res, substrings)
    assert not (repo / "results").exists()


# ---- every key of every config file, one typo at a time -----------------------------------
# Positions whose keys are names chosen by the user rather than keys of a schema: renaming one
# is not a typo of a key (a mask or sweep name; a legend label).  References to such names are
# checked instead (figure-missing-mask, claim-missing-mask, sweeps-enabled-typo, ...).
FREE_NAMES = {
    "masks": [("masks", "*")],
    "sweeps": [("sweeps", "*")],
    "config": [
        ("alshammari2025", "*", "curves", "*"),
        ("alshammari2025", "fig2", "panels", "*", "curves", "*"),
    ],
}


def _free(name, path) -> bool:
    return any(
        len(p) == len(path) and all(a == "*" or a == b for a, b in zip(p, path))
        for p in FREE_NAMES.get(name, [])
    )


def _key_paths(obj, path=()):
    if isinstance(obj, dict):
        for key, value in obj.items():
            yield path + (key,)
            yield from _key_paths(value, path + (key,))
    elif isinstance(obj, list):
        for i, value in enumerate(obj):
            yield from _key_paths(value, path + (i,))


def _typo(key) -> str:
    key = str(key)
    return key[:-1] if len(key) > 3 else key + key[-1]  # drop or double the last letter


def _renamed(data, path):
    out = copy.deepcopy(data)
    parent = out
    for p in path[:-1]:
        parent = parent[p]
    items = list(parent.items())
    parent.clear()
    for k, v in items:
        parent[_typo(k) if k == path[-1] else k] = v
    return out


def _all_data():
    return {name: rc.load_yaml(ROOT / f"config/{name}.yaml") for name in rc.CONFIG_FILES}


def _mutations():
    data = _all_data()
    for name in rc.CONFIG_FILES:
        for path in _key_paths(data[name]):
            if not _free(name, path):
                yield name, path


MUTATIONS = list(_mutations())


def test_mutation_catalogue_is_complete():
    """Generated from the files: thousands of keys, each file represented."""
    assert len(MUTATIONS) > 1500
    assert {name for name, _ in MUTATIONS} == set(rc.CONFIG_FILES)


@pytest.mark.parametrize("name", list(rc.CONFIG_FILES))
def test_every_key_typo_is_a_parse_time_error(name):
    data = _all_data()
    missed = []
    for file_name, path in MUTATIONS:
        if file_name != name:
            continue
        mutated = _renamed(data[name], path)
        check = dict(data, **{name: mutated})
        schema_data = mutated
        if name == "claims" and path[0] == "claims" and len(path) >= 3:
            # one claim against the schema (fast); the whole file goes to the cross checks
            schema_data = {"tables": mutated["tables"], "claims": [mutated["claims"][path[1]]]}
        try:
            rc.validate_schema(schema_data, ROOT / rc.CONFIG_FILES[name], f"config/{name}.yaml")
            rv.check_workflow(
                check["config"],
                check["masks"],
                check["claims"],
                check["findings"],
                check["sweeps"],
                check["captions"],
            )
        except rc.ConfigError as err:
            msg = str(err)
            assert "\n" not in msg and msg.startswith("config/"), msg
            continue
        missed.append(".".join(map(str, path)))
    assert not missed, f"{len(missed)} typos of config/{name}.yaml pass silently: {missed[:60]}"


def test_typo_message_names_file_path_and_nearest_key():
    data = _all_data()
    mutated = _renamed(data["config"], ("pitolli2014", "fig4", "zoom"))
    with pytest.raises(
        rc.ConfigError, match=r"^config/config.yaml: pitolli2014.fig4.zoo: unknown key; did you mean `zoom`\?"
    ):
        rc.validate_schema(mutated, ROOT / rc.CONFIG_FILES["config"], "config/config.yaml")


def test_fig3_fig4_written_out_are_the_anchor_expansion():
    cfg = rc.load_yaml(ROOT / CFG)
    fig3, fig4 = cfg["pitolli2014"]["fig3"], dict(cfg["pitolli2014"]["fig4"])
    assert fig4.pop("zoom") == {"x": [4, 8], "y": [7, 11]}
    assert fig3 == fig4


def open_objects(node, where: str) -> list[str]:
    """The paths of the schema's objects that are neither closed (``additionalProperties``) nor a ``$ref``."""
    found = []
    if isinstance(node, dict):
        if node.get("type") == "object" and "additionalProperties" not in node and "$ref" not in node:
            found.append(where)
        for k, v in node.items():
            found += open_objects(v, f"{where}.{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            found += open_objects(v, f"{where}[{i}]")
    return found


def test_schemas_close_every_mapping():
    """Every object of every schema is closed (additionalProperties false or typed) or names its keys."""
    for _name, schema in rc.CONFIG_FILES.items():
        assert open_objects(rc.load_yaml(ROOT / schema, allow_aliases=True), schema) == []
    planted = {"type": "object", "additionalProperties": False, "properties": {"a": {"type": "object"}}}
    assert open_objects({"items": [planted]}, "s") == ["s.items[0].properties.a"]


# ---- the command line ---------------------------------------------------------
VALID = "1/3 2/3 1 2/3 1/3"
CLI_CASES = [
    ("exponent-5000", ["analyse", "--mask", "1e5000 1 1"], ["exponent 5000", "limit"]),
    ("exponent-999999999", ["analyse", "--mask", "1e999999999 1 1"], ["exponent 999999999", "limit"]),
    ("5001-digits", ["analyse", "--mask", "7" * 5001 + " 1 1"], ["5,001 characters", "limit"]),
    ("5001-digit-denominator", ["analyse", "--mask", "1/" + "7" * 5001], ["5,003 characters", "limit"]),
    (
        "bspline-arity-zero",
        ["analyse", "--family", "bspline", "--param", "N=3", "--param", "arity=0"],
        ["arity=0", ">= 2"],
    ),
    (
        "dd-arity-zero",
        ["analyse", "--family", "deslauriers_dubuc", "--param", "points=4", "--param", "arity=0"],
        ["arity=0"],
    ),
    (
        "dd-points-odd",
        ["analyse", "--family", "deslauriers_dubuc", "--param", "points=3", "--param", "arity=3"],
        ["points=3"],
    ),
    (
        "bspline-N-huge",
        ["analyse", "--family", "bspline", "--param", "N=100000"],
        ["N=100000", "limit of 128"],
    ),
    (
        "bspline-N-digits",
        ["analyse", "--family", "bspline", "--param", "N=" + "9" * 5000],
        ["digits", "limit"],
    ),
    ("bspline-N-text", ["analyse", "--family", "bspline", "--param", "N=three"], ["N='three'", "integer"]),
    ("arity-100", ["analyse", "--arity", "100", "--mask", "1 1 1"], ["--arity: 100", "limit of 16"]),
    ("mask-300", ["analyse", "--mask", " ".join(["1/100"] * 300)], ["300 coefficients", "limit of 128"]),
    ("mask-digits", ["analyse", "--mask", " ".join([f"1/{3**100}"] * 100)], ["digits", "limit"]),
    ("max-L-huge", ["analyse", "--mask", VALID, "--max-L", "1000"], ["--max-L: 1000", "limit of 16"]),
    ("offset-huge", ["analyse", "--mask", VALID, "--offset", "10" * 20], ["offset"]),
    (
        "regularity-max-length",
        ["regularity", "--mask", VALID, "--max-length", "100"],
        ["--max-length", "limit"],
    ),
    (
        "regularity-max-vertices",
        ["regularity", "--mask", VALID, "--max-vertices", "10000000"],
        ["--max-vertices", "limit"],
    ),
    ("plot-txt", ["plot", "--mask", VALID, "-o", "phi.txt"], ["phi.txt", "suffix", ".png, .pdf or .svg"]),
    ("plot-empty-name", ["plot", "--mask", VALID, "-o", ""], ["--output ''"]),
    ("plot-directory", ["plot", "--mask", VALID, "-o", "."], ["directory"]),
    ("plot-directory-slash", ["plot", "--mask", VALID, "-o", "sub/"], ["directory"]),
    ("plot-missing-directory", ["plot", "--mask", VALID, "-o", "nope/phi.png"], ["does not exist"]),
    (
        "plot-level-14",
        ["plot", "--mask", VALID, "--level", "14", "-o", "phi.png"],
        ["--level 14", "bytes", "limit"],
    ),
    (
        "plot-level-negative",
        ["plot", "--mask", VALID, "--level", "-1", "-o", "phi.png"],
        ["--level: -1", "minimum of 0"],
    ),
    (
        "plot-level-100",
        ["plot", "--mask", VALID, "--level", "100", "-o", "phi.png"],
        ["--level", "limit of 20"],
    ),
    (
        "plot-max-bytes",
        ["plot", "--mask", VALID, "--level", "8", "--max-bytes", "1000", "-o", "phi.png"],
        ["bytes", "--max-bytes"],
    ),
    (
        "plot-not-convergent",
        ["plot", "--mask", "-1 0 2 2 1 -1", "-o", "phi.png"],
        ["not certified convergent", "--force"],
    ),
    (
        "plot-derivative-not-smooth",
        ["plot", "--mask", VALID, "--derivative", "1", "-o", "phi.png"],
        ["not certified C^1"],
    ),
    ("plot-sum-rules", ["plot", "--mask", "1 2 3", "-o", "phi.png"], ["sum rules", "cannot converge"]),
    (
        "plot-arity-100",
        ["plot", "--mask", "1 1 1", "--arity", "100", "-o", "phi.png"],
        ["--arity: 100", "limit of 16"],
    ),
    ("plot-bad-mask-before-output", ["plot", "--mask", "1/0", "-o", "phi.png"], ["1/0"]),
]


@pytest.mark.parametrize("case", CLI_CASES, ids=[c[0] for c in CLI_CASES])
def test_cli_refuses_in_one_line_bounded(tmp_path, case):
    _, args, substrings = case
    (tmp_path / "sub").mkdir()
    before = _results_state()
    res, seconds = _run_bounded([sys.executable, "-m", "subdiv.cli", *args], tmp_path)
    assert res.returncode == 2, (res.returncode, res.stderr[-2000:])
    lines = res.stderr.splitlines()
    assert len(lines) == 1 and ONE_LINE_ERROR.match(lines[0]), res.stderr[-2000:]
    assert "Traceback" not in res.stderr
    assert all(s in lines[0] for s in substrings), lines[0]
    assert seconds < 30, f"{seconds:.1f} s"
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["sub"], "a file was written"
    assert _results_state() == before


def test_cli_plot_force_draws_and_says_so(tmp_path):
    res, _ = _run_bounded(
        [sys.executable, "-m", "subdiv.cli", "plot", "--mask", "-1 0 2 2 1 -1", "--force", "-o", "phi.png"],
        tmp_path,
    )
    assert res.returncode == 0 and "warning: the scheme is not certified convergent" in res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["phi.png"]


def test_cli_plot_failure_leaves_no_temporary(tmp_path, monkeypatch):
    import subdiv.plotting as plotting

    def boom(*a, **k):
        raise SubdivError("simulated failure while drawing")

    monkeypatch.setattr(plotting, "plot_basic_limit_function", boom)
    monkeypatch.chdir(tmp_path)
    assert cli_main(["plot", "--mask", VALID, "-o", "phi.png"]) == 2
    assert list(tmp_path.iterdir()) == []


def test_cli_plot_valid_writes_only_the_file(tmp_path):
    res, seconds = _run_bounded(
        [sys.executable, "-m", "subdiv.cli", "plot", "--mask", VALID, "-o", "phi.pdf"], tmp_path
    )
    assert res.returncode == 0, res.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["phi.pdf"]


def test_provenance_hashes_every_config_file():
    """results/provenance.json hashes config/*.yaml and the files one folder down (schemas, referee)."""
    text = (ROOT / "workflow" / "rules" / "report.smk").read_text(encoding="utf-8")
    assert 'glob.glob("config/*.yaml") + glob.glob("config/*/*.yaml")' in text
    for name, schema in rc.CONFIG_FILES.items():
        assert (ROOT / f"config/{name}.yaml").is_file() and (ROOT / schema).is_file()


# ---- disk, permission and concurrency failures ----------------------------------------------
# Fault injection, no root needed: RLIMIT_FSIZE makes the kernel refuse a write past a size (a
# partial file is really written, as on a full disk), or a patched write raises ENOSPC.

import errno  # noqa: E402
import re  # noqa: E402

from subdiv import _atomic  # noqa: E402
from subdiv.repro import io as rio  # noqa: E402
from subdiv.repro import runlock  # noqa: E402
from subdiv.repro.script import check_imported_subdiv  # noqa: E402

ENV_HERE = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "SOURCE_DATE_EPOCH": "1700000000"}


def _file_size_limit(limit):
    def apply():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    return apply


def _everything(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


class _FullDisk:
    """A file that takes ``room`` bytes and then fails like a full disk (ENOSPC)."""

    def __init__(self, real, room):
        self.real, self.room = real, room

    def write(self, data):
        if len(data) > self.room:
            self.real.write(data[: self.room])
            self.real.flush()
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        self.room -= len(data)
        return self.real.write(data)

    def __getattr__(self, name):
        return getattr(self.real, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.real.close()


def test_atomic_write_disk_full_is_one_line_naming_the_file_and_leaves_no_temporary(tmp_path, monkeypatch):
    monkeypatch.setattr(rio, "open", lambda *a, **k: _FullDisk(open(*a, **k), 10), raising=False)
    target = tmp_path / "sweeps" / "t.csv"
    with pytest.raises(SubdivError) as info:
        rio.atomic_write(target, "a,b\n" * 100)
    assert str(info.value) == f"cannot write {target}: No space left on device"
    assert _everything(tmp_path) == ["sweeps"]


def test_atomic_write_file_too_large_from_the_kernel_leaves_no_temporary(tmp_path):
    code = (
        "from subdiv.errors import SubdivError\nfrom subdiv.repro.io import atomic_write\n"
        "try:\n    atomic_write('out/t.csv', 'x' * 100000)\nexcept SubdivError as err:\n    print(err)\n"
    )
    res = subprocess.run(
        [sys.executable, "-c", code],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        env=ENV_HERE,
        preexec_fn=_file_size_limit(4096),
    )
    assert res.stdout == "cannot write out/t.csv: File too large\n", res.stderr[-2000:]
    assert _everything(tmp_path) == ["out"]


def test_save_figure_disk_full_leaves_no_temporary(tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    from subdiv import plotting

    def full_disk(self, fname, **kwargs):
        Path(fname).write_bytes(b"%PDF-partial")
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(Figure, "savefig", full_disk)
    fig, _ = plotting.new_figure()
    with pytest.raises(SubdivError, match=r"^cannot write .*phi\.pdf: No space left on device$"):
        plotting.save_figure(fig, tmp_path / "phi.pdf")
    assert _everything(tmp_path) == []


def test_cli_plot_disk_full_names_the_file_and_leaves_no_temporary(tmp_path, monkeypatch, capsys):
    from matplotlib.figure import Figure

    def full_disk(self, fname, **kwargs):
        Path(fname).write_bytes(b"\x89PNG partial")
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(Figure, "savefig", full_disk)
    monkeypatch.chdir(tmp_path)
    assert cli_main(["plot", "--mask", VALID, "-o", "phi.png"]) == 2
    assert capsys.readouterr().err == "subdiv: error: cannot write phi.png: No space left on device\n"
    assert _everything(tmp_path) == []


@pytest.mark.parametrize("suffix", [".png", ".pdf"])
def test_cli_plot_file_size_limit_one_line_no_temporary(tmp_path, suffix):
    res = subprocess.run(
        [sys.executable, "-m", "subdiv.cli", "plot", "--mask", VALID, "-o", f"phi{suffix}"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        env=ENV_HERE,
        preexec_fn=_file_size_limit(2000),
    )
    assert res.returncode == 2
    assert res.stderr == f"subdiv: error: cannot write phi{suffix}: File too large\n", res.stderr[-2000:]
    assert _everything(tmp_path) == []


_JOB_FILE_SIZE_LIMIT = """\
import resource, sys
if any("/.snakemake/scripts/" in arg for arg in sys.argv):   # a job's script, not Snakemake itself
    resource.setrlimit(resource.RLIMIT_FSIZE, ({limit}, {limit}))
"""


def _inject(tmp_path: Path, code: str) -> dict[str, str]:
    """The environment of a run whose every Python process first runs ``code`` (a sitecustomize)."""
    inject = tmp_path / "inject"
    inject.mkdir(exist_ok=True)
    (inject / "sitecustomize.py").write_text(code)
    return {**ENV_HERE, "PYTHONPATH": f"{inject}{os.pathsep}{ENV_HERE['PYTHONPATH']}"}


@pytest.mark.slow
@pytest.mark.workflow
def test_workflow_job_disk_full_is_one_line_and_leaves_no_temporary(tmp_path):
    """A figure job past a file-size limit (the disk filling while it writes): one line
    `error: cannot write results/...: File too large`, no traceback (no `OSError: [Errno 28]`, no
    `'_idat' object has no attribute 'fileno'`), no output and no temporary file."""
    repo = copy_repo(tmp_path / "repo")
    target = "results/pitolli2014/fig1.png"
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "1", target],
        cwd=repo,
        capture_output=True,
        text=True,
        timeout=600,
        env=_inject(tmp_path, _JOB_FILE_SIZE_LIMIT.format(limit=4000)),
    )
    _check_one_line(res, ["cannot write results/pitolli2014/fig1.", "File too large"])
    assert "_idat" not in res.stdout + res.stderr and "Errno" not in res.stdout + res.stderr
    assert not list((repo / "results" / "pitolli2014").glob("fig1*"))
    assert not list((repo / "results").rglob(".*tmp*"))


_NO_PERMISSION = """\
import os, builtins
_real_access, _real_makedirs, _real_mkdir = os.access, os.makedirs, os.mkdir
def _denied(path):
    return "results/sweeps/" in os.path.abspath(os.fspath(path)) + "/"
def access(path, mode, *a, **k):
    return False if _denied(path) and mode & os.W_OK else _real_access(path, mode, *a, **k)
def makedirs(name, *a, **k):
    if _denied(name) and not os.path.isdir(name):
        raise PermissionError(13, "Permission denied", os.fspath(name))
    return _real_makedirs(name, *a, **k)
def mkdir(name, *a, **k):
    if _denied(name):
        raise PermissionError(13, "Permission denied", os.fspath(name))
    return _real_mkdir(name, *a, **k)
os.access, os.makedirs, os.mkdir = access, makedirs, mkdir
"""


@pytest.mark.slow
def test_unwritable_results_subfolder_is_one_line(tmp_path):
    """results/sweeps not writable: one line naming it, before any job (no Snakemake
    PermissionError traceback).  As root (CI) permissions do not bind, so the denial is injected
    into every Python process of the run by a sitecustomize; otherwise the folder is chmod 555."""
    repo = copy_repo(tmp_path / "repo")
    (repo / "results" / "sweeps").mkdir(parents=True)
    env = dict(ENV_HERE)
    if os.geteuid() == 0:
        env = _inject(tmp_path, _NO_PERMISSION)
    else:
        (repo / "results" / "sweeps").chmod(0o555)
    try:
        res = subprocess.run(
            [sys.executable, "-m", "snakemake", "--cores", "1", "results/sweeps/four_point_mu/chunk_0.csv"],
            cwd=repo,
            capture_output=True,
            text=True,
            timeout=300,
            env=env,
        )
    finally:
        (repo / "results" / "sweeps").chmod(0o755)
    _check_one_line(res, ["results/sweeps", "not writable"])
    assert _everything(repo / "results") == ["sweeps"]


def test_job_refuses_another_checkouts_subdiv(tmp_path):
    """Two checkouts, one environment: the code hash reads this checkout's src, so a job importing
    another (different) subdiv refuses in one line; an identical copy (the tests' copies) passes."""
    src = tmp_path / "checkout" / "src"
    shutil.copytree(ROOT / "src" / "subdiv", src / "subdiv", ignore=shutil.ignore_patterns("__pycache__"))
    check_imported_subdiv(src.parent, ROOT / "src" / "subdiv")  # identical: fine
    sweeps = src / "subdiv" / "repro" / "sweeps.py"
    sweeps.write_text(sweeps.read_text() + "\n_EDITED = 1\n")
    with pytest.raises(SubdivError) as info:
        check_imported_subdiv(src.parent, ROOT / "src" / "subdiv")
    msg = str(info.value)
    assert "\n" not in msg and "repro/sweeps.py" in msg and f"PYTHONPATH={src.resolve()}" in msg


@pytest.mark.slow
@pytest.mark.workflow
def test_workflow_with_another_checkouts_subdiv_refuses_one_line(tmp_path):
    repo = copy_repo(tmp_path / "repo")
    sweeps = repo / "src" / "subdiv" / "repro" / "sweeps.py"
    sweeps.write_text(sweeps.read_text() + "\n_EDITED = 1\n")
    target = "results/sweeps/four_point_mu/chunk_0.csv"
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "1", target],
        cwd=repo,
        capture_output=True,
        text=True,
        timeout=600,
        env=ENV_HERE,
    )  # PYTHONPATH: this checkout's src, not the copy's
    _check_one_line(res, ["imports subdiv from", "repro/sweeps.py", f"PYTHONPATH={repo.resolve() / 'src'}"])
    assert not (repo / target).exists()
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "1", target],
        cwd=repo,
        capture_output=True,
        text=True,
        timeout=600,
        env={**ENV_HERE, "PYTHONPATH": str(repo / "src")},
    )
    assert res.returncode == 0, res.stderr[-3000:]


def test_temporaries_of_live_processes_are_never_stale(tmp_path):
    """Only a dead process's temporary file (this host) is stale; a live one's, another host's, are not."""
    target = tmp_path / "chunk_0.csv"
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        host = _atomic._host()
        live = tmp_path / f".chunk_0.csv.tmp.{host}.{sleeper.pid}.csv"
        mine = _atomic.temporary_path(target)
        other_host = tmp_path / ".chunk_0.csv.tmp.elsewhere.1.csv"
        done = subprocess.run(
            [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True
        )
        dead = tmp_path / f".chunk_0.csv.tmp.{host}.{int(done.stdout)}.csv"
        legacy_dead = tmp_path / f".chunk_0.csv.tmp{int(done.stdout)}"
        for p in (live, mine, other_host, dead, legacy_dead):
            p.write_text("partial")
        assert _atomic.stale_temporaries(target) == sorted([dead, legacy_dead])
    finally:
        sleeper.kill()
        sleeper.wait()
    assert live in _atomic.stale_temporaries(target)


def test_directory_held_by_a_live_run_is_refused_and_a_dead_ones_is_free(tmp_path):
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        runlock.record_run(tmp_path, "local")
        record = json.loads((tmp_path / runlock.RUN_RECORD).read_text())
        record.update(pid=sleeper.pid, start_ticks=runlock._start_ticks(sleeper.pid))
        (tmp_path / runlock.RUN_RECORD).write_text(json.dumps(record))
        with pytest.raises(
            SubdivError, match=rf"another snakemake run \(pid {sleeper.pid} .*still running.*--unlock"
        ):
            runlock.check_directory_free(tmp_path)
        record["start_ticks"] += 1  # the same pid, another process: not the run
        (tmp_path / runlock.RUN_RECORD).write_text(json.dumps(record))
        runlock.check_directory_free(tmp_path)
    finally:
        sleeper.kill()
        sleeper.wait()
    record["start_ticks"] -= 1
    (tmp_path / runlock.RUN_RECORD).write_text(json.dumps(record))
    runlock.check_directory_free(tmp_path)  # the holder is dead: free


@pytest.mark.slow
@pytest.mark.workflow
def test_second_run_beside_a_live_one_is_told_one_line_and_breaks_nothing(tmp_path):
    """A second run (and --unlock) while one runs: one line "another snakemake run ... holds this
    directory"; the first run finishes with the same results as a run alone."""
    repo = copy_repo(tmp_path / "repo")
    target, config = "results/sweeps/four_point_mu.csv", ["--config", "sweep_chunk_size=5"]
    first = subprocess.Popen(
        [sys.executable, "-m", "snakemake", "--cores", "1", target, *config],
        cwd=repo,
        env=ENV_HERE,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    try:
        deadline = time.monotonic() + 300
        while (
            not (repo / runlock.RUN_RECORD).exists() and first.poll() is None and time.monotonic() < deadline
        ):
            time.sleep(0.2)
        assert first.poll() is None, "the first run ended before the second started"
        for args in (["--cores", "1", target, *config], ["--unlock"]):
            second = subprocess.run(
                [sys.executable, "-m", "snakemake", *args],
                cwd=repo,
                capture_output=True,
                text=True,
                timeout=300,
                env=ENV_HERE,
            )
            _check_one_line(second, ["another snakemake run", "holds this directory"])
            assert "IncompleteFilesException" not in second.stdout + second.stderr
        out, _ = first.communicate(timeout=600)
    finally:
        if first.poll() is None:
            os.killpg(first.pid, signal.SIGKILL)
            first.wait()
    assert first.returncode == 0, out[-3000:]
    assert not (repo / runlock.RUN_RECORD).exists(), "the finished run did not release the directory"
    assert not list((repo / "results").rglob(".*tmp*"))
