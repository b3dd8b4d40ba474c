"""``subdiv`` usability: --version, examples in every --help (each one run),
defaults shown, --json against the shipped JSON Schemas, progress on stderr only."""

from __future__ import annotations

import json
import shlex
import subprocess
import sys
from fractions import Fraction

import jsonschema
import pytest

import subdiv
from subdiv import cli
from subdiv.cli import EXAMPLES, Progress, build_parser, json_schema, main
from subdiv.families import FAMILIES

from .test_families import FAMILY_SAMPLES

SQUARE = "x,y\n0,0\n1,0\n1,1\n0,1\n"


def _help(*args: str) -> str:
    with pytest.raises(SystemExit) as exit_info:
        build_parser().parse_args([*args, "--help"])
    assert exit_info.value.code == 0
    return ""


def test_version(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--version"])
    assert exit_info.value.code == 0 and capsys.readouterr().out.strip() == f"subdiv {subdiv.__version__}"


@pytest.mark.parametrize("command", sorted(EXAMPLES))
def test_every_help_shows_its_examples(command, capsys):
    _help(command)
    text = capsys.readouterr().out
    assert "examples:" in text
    for line in EXAMPLES[command]:
        assert line in text


def test_defaults_are_shown(capsys):
    _help("analyse")
    text = " ".join(capsys.readouterr().out.split())
    assert "largest power L in the smoothness test (default: 8)" in text
    assert "(default: None)" not in text and "(default: False)" not in text


def _example_cases():
    return [(command, line) for command in sorted(EXAMPLES) for line in EXAMPLES[command]]


@pytest.mark.parametrize(("command", "line"), _example_cases())
def test_every_example_runs(command, line, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "square.csv").write_text(SQUARE)
    argv = shlex.split(line)
    assert argv[0] == "subdiv" and argv[1] == command
    code = main(argv[1:])
    out = capsys.readouterr().out
    assert code == 0, line
    if "--json" in argv:
        payload = json.loads(out)
        jsonschema.validate(payload, json_schema(command))
    if "-o" in argv:
        target = tmp_path / argv[argv.index("-o") + 1]
        assert target.stat().st_size > 1000


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_analyse_json_matches_its_schema(family, capsys):
    fam = FAMILIES[family]
    args = ["analyse", "--family", family, "--json", "--max-L", "3", "--quiet"]
    for name in fam.params:
        args += ["--param", f"{name}={FAMILY_SAMPLES[name]}"]
    code = main(args)
    payload = json.loads(capsys.readouterr().out)
    jsonschema.validate(payload, json_schema("analyse"))
    assert payload["schema_version"] == cli.SCHEMA_VERSION and code in (0, 2)


def test_broken_mask_json_still_matches_the_schema(capsys):
    code = main(["analyse", "--mask", "1 2 3", "--json"])
    captured = capsys.readouterr()
    jsonschema.validate(json.loads(captured.out), json_schema("analyse"))
    assert code == 2 and "sum rules" in captured.err


def test_schemas_are_valid_and_shipped():
    for command in ("analyse", "regularity"):
        jsonschema.Draft202012Validator.check_schema(json_schema(command))


def test_progress_prints_slow_steps_only(capsys):
    import io
    import time

    stream = io.StringIO()
    with Progress(delay=0.05, stream=stream) as progress:
        progress("fast step")
        progress("slow step")
        time.sleep(0.3)
    text = stream.getvalue()
    assert "fast step" not in text and "subdiv: slow step ..." in text and "slow step: done in" in text


def test_slow_analyse_reports_on_stderr_not_in_json():
    cmd = [
        sys.executable,
        "-m",
        "subdiv.cli",
        "analyse",
        "--family",
        "alshammari",
        "--param",
        "psi0=5/7",
        "--json",
        "--max-L",
        "14",
    ]
    loud = subprocess.run(cmd, capture_output=True, text=True)
    quiet = subprocess.run(cmd + ["--quiet"], capture_output=True, text=True)
    assert loud.returncode == quiet.returncode == 0
    assert json.loads(loud.stdout) == json.loads(quiet.stdout)  # stdout is pure JSON either way
    assert quiet.stderr == ""
    if "done in" not in loud.stderr:  # a fast machine: nothing to announce
        pytest.skip("analysis finished in under a second")
    assert loud.stderr.startswith("subdiv: ")


def _plot_polygon(polygon, out, *extra: str, N: str = "2") -> int:
    """``subdiv plot`` of the B-spline b_N limit curve of the control polygon in ``polygon``."""
    return main(
        [
            "plot",
            "--family",
            "bspline",
            "--param",
            f"N={N}",
            "--polygon",
            str(polygon),
            "-o",
            str(out),
            *extra,
        ]
    )


def test_plot_polygon_curve_is_deterministic(tmp_path, capsys):
    (tmp_path / "p.csv").write_text("0,0\n1,2\n3,3\n4,1\n5,0\n6,2\n")
    outs = [tmp_path / "a.png", tmp_path / "b.png"]
    for out in outs:
        assert _plot_polygon(tmp_path / "p.csv", out, "--level", "3", N="3") == 0
    assert outs[0].read_bytes() == outs[1].read_bytes()


@pytest.mark.parametrize("args", [["--closed"], ["--iterates", "2"]])
def test_polygon_options_need_a_polygon(args, tmp_path, capsys):
    assert main(["plot", "--family", "bspline", "--param", "N=2", "-o", str(tmp_path / "x.png"), *args]) == 2
    assert "--polygon" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("content", "says"),
    [(b"x,y\n0,0\n1,zz\n", "line 3"), (b"\xff\xfe\x00\x01" * 10, "binary")],
    ids=["bad-number", "binary"],
)
def test_bad_polygon_file_is_one_line_error(tmp_path, capsys, content, says):
    bad = tmp_path / "bad.csv"
    bad.write_bytes(content)
    assert _plot_polygon(bad, tmp_path / "x.png") == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--polygon" in err and says in err and not (tmp_path / "x.png").exists()


def test_limit_curve_points_are_exact_limit_values():
    from subdiv.families import bspline
    from subdiv.plotting import plot_limit_curve

    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    fig = plot_limit_curve(bspline(2), square, closed=True, level=2)
    xs = fig.axes[0].lines[0].get_xdata()
    exact = subdiv.limit_values(bspline(2), square, 2, boundary="periodic")
    assert list(xs[:-1]) == [float(v) for v in exact.values[:, 0]] and exact.values[0, 0] == Fraction(
        exact.values[0, 0]
    )
    import matplotlib.pyplot as plt

    plt.close(fig)
