"""Hostile command lines, generated from the CLI's own option table (``subdiv.cli.build_parser()``).

Every option of every subcommand gets hostile values by its type: integer options (their range is
in the table, :class:`subdiv.budget.IntRange`) the values just outside it, huge and tiny numbers,
text that is not an integer, and the option given twice; flags given twice; text options
(``--mask``, ``--family``, ``--param`` per family parameter, ``--output``, ``--polygon``, ``--rules``,
``--rules-file``) malformed,
huge, tiny, binary or endless inputs (``/dev/zero``, ``/dev/urandom``, a FIFO, a 2 GiB file).  The
costly requests of the issue (arity 16 with the default ``--max-L``, ...) are added by hand.

Each case runs in its own forked process (one at a time) with ``RLIMIT_AS`` = 1 GiB and a 10 s
timeout, in an empty working directory.  A *refused* case must exit 2 with exactly one line on
stderr (``subdiv...: error: ...``), no traceback, no "out of memory" (the budget, not the limit,
must refuse it) and nothing written in the working directory.  A *bounded* case (an option at the
end of its range, tiny numbers) may also succeed, writing only the file it was asked for.

The processes are forked from one runner that imported ``subdiv`` and its dependencies once, so a
case costs milliseconds beyond its own work (the runner's ~0.4 GB of mappings count against the
1 GiB: the limit is, if anything, stricter than for a fresh interpreter).
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from subdiv.budget import MAX_INPUT_BYTES, MAX_POLYGON_POINTS, IntRange
from subdiv.cli import EXAMPLES, build_parser
from subdiv.families import FAMILIES
from subdiv.limits import MAX_FAMILY_INT, MIN_FAMILY_INT

from .test_families import FAMILY_SAMPLES

pytestmark = pytest.mark.slow

#: CPU seconds of one case (the issue's 10 s, measured as CPU time: the machine may be shared)
CPU_LIMIT_S = 10.0
#: wall-clock seconds after which a case is killed
KILL_AFTER_S = 60.0
MEMORY_LIMIT = 1 << 30

RUNNER = textwrap.dedent(r"""
    import json, os, resource, sys, time, traceback
    import numpy, flint, scipy.optimize, matplotlib
    import subdiv.analysis, subdiv.regularity, subdiv.plotting, subdiv.smoothness
    from subdiv.cli import main

    limit, timeout, scratch = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
    for line in sys.stdin:
        case = json.loads(line)
        out_path, err_path = os.path.join(scratch, "out"), os.path.join(scratch, "err")
        start = time.perf_counter()
        pid = os.fork()
        if pid == 0:  # the case: its own process, limits, working directory and output files
            code = 1
            try:
                os.chdir(case["cwd"])
                resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
                out = os.open(out_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
                err = os.open(err_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
                os.dup2(out, 1)
                os.dup2(err, 2)
                try:
                    code = main(case["argv"])
                except SystemExit as exc:
                    code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
                except BaseException:
                    traceback.print_exc()
                    code = 1
                sys.stdout.flush()
                sys.stderr.flush()
            finally:
                os._exit(code)
        status, rusage, timed_out = 0, None, False
        while True:
            got, status, rusage = os.wait4(pid, os.WNOHANG)
            if got:
                break
            if time.perf_counter() - start > timeout:
                os.kill(pid, 9)
                _, status, rusage = os.wait4(pid, 0)
                timed_out = True
                break
            time.sleep(0.005)
        elapsed = time.perf_counter() - start
        with open(err_path, encoding="utf-8", errors="replace") as handle:
            stderr = handle.read()
        result = {"code": os.waitstatus_to_exitcode(status), "stderr": stderr, "seconds": elapsed,
                  "cpu": rusage.ru_utime + rusage.ru_stime,
                  "timed_out": timed_out, "maxrss_kb": rusage.ru_maxrss, "files": sorted(os.listdir(case["cwd"]))}
        print(json.dumps(result), flush=True)
""")

SQUARE = "x,y\n0,0\n1,0\n1,1\n0,1\n"


# -- generation from the option table ------------------------------------------------------
def _subcommands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    seen: dict[int, str] = {}
    commands = {}
    for name, p in sub.choices.items():  # aliases ("analyze") share a parser
        if id(p) not in seen:
            seen[id(p)] = name
            commands[name] = p
    return commands


def _options(p: argparse.ArgumentParser) -> list[argparse.Action]:
    return [a for a in p._actions if a.option_strings and not isinstance(a, argparse._HelpAction)]


def _base(command: str, action: argparse.Action) -> list[str]:
    """A valid command line of ``command`` (its own example) that ``action`` can be added to."""
    examples = [shlex.split(line)[1:] for line in EXAMPLES[command]]
    needs_polygon = action.dest in ("closed", "iterates", "polygon")
    for argv in examples:
        if ("--polygon" in argv) == needs_polygon and not any(o in argv for o in action.option_strings):
            return argv
    for argv in examples:  # the option is in every example: drop it and its value
        if ("--polygon" in argv) == needs_polygon:
            out, skip = [], False
            for token in argv:
                if skip:
                    skip = False
                elif token in action.option_strings:
                    skip = action.nargs != 0
                else:
                    out.append(token)
            return out
    raise AssertionError(f"no example of {command} fits {action.option_strings}")


def _without(argv: list[str], *options: str) -> list[str]:
    """``argv`` without ``options`` and their values."""
    out, skip = [], False
    for token in argv:
        if skip:
            skip = False
        elif token in options:
            skip = True
        else:
            out.append(token)
    return out


def _int_values(kind: IntRange) -> tuple[list[str], list[str]]:
    """(refused, bounded) values of an integer option with range ``kind``."""
    refused = [
        str(kind.minimum - 1),
        str(kind.maximum + 1),
        "-" + "9" * 40,
        "9" * 5000,
        str(2**63),
        "",
        "1e3",
        "nan",
        "\u0663",
        "--",
    ]
    return refused, [str(kind.minimum), str(kind.maximum)]


RATIONAL_REFUSED = [
    "1e100",
    "-1e100",
    "1e999999999",
    "1e-999999999",
    "9" * 5000,
    "1/" + "9" * 5000,
    "nan",
    "inf",
    "-inf",
    "1/0",
    "",
    "x" * 500,
    "1e",
    "\udcff",
    "0x10",
]
#: every rational parameter gets these; the first one (psi0) all of RATIONAL_REFUSED
RATIONAL_SHORT = ["1e100", "-1e100", "1e999999999", "1/" + "9" * 5000, "nan", "1/0", ""]
RATIONAL_BOUNDED = ["1e-100", "1/" + "7" * 300]


def _param_cases() -> list[tuple[str, list[str], str]]:
    cases = []
    for name, fam in sorted(FAMILIES.items()):
        for param in fam.params:
            others = [f"--param={p}={FAMILY_SAMPLES[p]}" for p in fam.params if p != param]
            if param in fam.integer_params:
                lo, hi = MIN_FAMILY_INT.get(param, 0), MAX_FAMILY_INT[param]
                refused = [str(lo - 1), str(hi + 1), "9" * 13, "1/2", "nan", ""]
                bounded = [str(hi)]
            else:
                refused, bounded = (
                    RATIONAL_REFUSED if param == "psi0" and name == "alshammari" else RATIONAL_SHORT,
                    RATIONAL_BOUNDED,
                )
            for value in refused:
                cases.append(
                    (
                        "refused",
                        ["analyse", "--family", name, *others, f"--param={param}={value}"],
                        f"{name}:{param}={value[:20]}",
                    )
                )
            for value in bounded:
                cases.append(
                    (
                        "bounded",
                        ["analyse", "--family", name, *others, f"--param={param}={value}"],
                        f"{name}:{param}={value[:20]}",
                    )
                )
            cases.append(
                (
                    "refused",
                    [
                        "analyse",
                        "--family",
                        name,
                        *others,
                        f"--param={param}={FAMILY_SAMPLES[param]}",
                        f"--param={param}={FAMILY_SAMPLES[param]}",
                    ],
                    f"{name}:{param} twice",
                )
            )
        cases.append(("refused", ["analyse", "--family", name, "--param=unknown=1"], f"{name}:unknown"))
    for bad in ["noequals", "=3", "=", "N", "N=" + "1" * 100000]:
        cases.append(("refused", ["analyse", "--family", "bspline", f"--param={bad}"], f"param {bad[:12]!r}"))
    cases.append(("refused", ["analyse", "--mask", "1 1 1", "--param", "N=2"], "param without family"))
    return cases


def _polygon_fixtures(root: Path) -> dict[str, str]:
    files = root / "inputs"
    files.mkdir(parents=True)
    (files / "random.bin").write_bytes(os.urandom(4096))
    (files / "latin1.csv").write_bytes("x,y\n0,0\n1,\xe9\n".encode("latin-1"))
    (files / "utf16.csv").write_text(SQUARE, encoding="utf-16")
    (files / "many.csv").write_text("0,0\n" * (MAX_POLYGON_POINTS + 1))
    (files / "huge_field.csv").write_text("0" * 200_000 + ",0\n0,1\n")
    (files / "huge_number.csv").write_text("1e999999999,0\n0,1\n")
    (files / "big_coordinate.csv").write_text("1e400,0\n0,1\n")
    (files / "long_coordinate.csv").write_text("0,0\n1/" + "7" * 300 + ",1\n")
    (files / "one_point.csv").write_text("0,0\n")
    (files / "three_values.csv").write_text("0,0,0\n1,1,1\n")
    (files / "empty.csv").write_text("")
    with open(files / "big.csv", "wb") as handle:  # sparse: 2 GiB of zeros on disk as a hole
        handle.truncate(2 << 30)
    (files / "just_over.csv").write_text("0,0\n" * (MAX_INPUT_BYTES // 4 + 1))
    os.mkfifo(files / "fifo.csv")
    (files / "dir.csv").mkdir()
    paths = {name: str(files / name) for name in sorted(os.listdir(files))}
    paths.update(
        {
            "dev_zero": "/dev/zero",
            "dev_urandom": "/dev/urandom",
            "missing": str(files / "missing.csv"),
            "dev_stdin": "/dev/stdin",
            "proc": "/proc/self/mem",
        }
    )
    return paths


def _cases(root: Path) -> list[tuple[str, list[str], str]]:
    cases: list[tuple[str, list[str], str]] = []
    for command, p in _subcommands().items():
        for action in _options(p):
            option = max(action.option_strings, key=len)
            base = _base(command, action)
            label = f"{command} {option}"
            if isinstance(action.type, IntRange):
                refused, bounded = _int_values(action.type)
                for value in refused:
                    cases.append(("refused", [*base, f"{option}={value}"], f"{label}={value[:20]!r}"))
                for value in bounded:
                    cases.append(("bounded", [*base, f"{option}={value}"], f"{label}={value}"))
                default = str(action.default if action.default is not None else action.type.minimum)
                cases.append(
                    ("refused", [*base, f"{option}={default}", f"{option}={default}"], f"{label} twice")
                )
            elif action.nargs == 0:
                for opt in action.option_strings:
                    cases.append(("refused", [*base, opt, option], f"{command} {opt} {option}"))
            elif action.dest == "mask":
                for value in [
                    "",
                    " ",
                    "x" * 100_000,
                    "1/0",
                    "nan",
                    "1e999999999",
                    "9" * 5000,
                    " ".join(["1"] * 200),
                    " ".join(["1e-300"] * 12),
                    "1e100 1e100 1e100",
                    "1e7 -1e7 1",
                    "\udcff",
                    "1,,x",
                ]:
                    cases.append(
                        (
                            "refused",
                            [*_without(base, "--family", "--param"), "--mask", value],
                            f"{label}={value[:12]!r}",
                        )
                    )
            elif action.dest == "family":
                for value in ["nope", "x" * 10_000, "", "\udcff"]:
                    cases.append(
                        ("refused", [*_without(base, "--mask"), "--family", value], f"{label}={value[:12]!r}")
                    )
            elif action.dest == "param":
                continue  # per family parameter, below
            elif action.dest == "output":
                argv = _without(base, "-o", "--output")
                for value in [
                    "",
                    " ",
                    "x.txt",
                    "x",
                    "/",
                    ".",
                    "nodir/x.png",
                    "a" * 300 + ".png",
                    "/proc/x.png",
                    "x" * 5000 + "/y.png",
                ]:
                    cases.append(("refused", [*argv, option, value], f"{label}={value[:12]!r}"))
            elif action.dest == "derivative":  # one order or distinct orders K1,K2,... (DerivativeOrders)
                for value in [
                    "-1",
                    "9",
                    "1,1",
                    "0,,1",
                    "",
                    "x",
                    "9" * 5000,
                    ",".join("0123456789"),
                    "\u0663",
                    "1e3",
                    "0," * 5000 + "1",
                ]:
                    cases.append(("refused", [*base, f"{option}={value}"], f"{label}={value[:20]!r}"))
                cases.append(("bounded", [*base, f"{option}=0,1,2,3,4,5,6,7,8"], f"{label}=0..8"))
                cases.append(("refused", [*base, f"{option}=0", f"{option}=0"], f"{label} twice"))
            elif action.dest == "rules":
                argv = _without(base, "--mask", "--family", "--param", "--offset", "--arity")
                deep = "g_{3n} = " + "(" * 10_000 + "g_n" + ")" * 10_000
                for value in [
                    "",
                    " ",
                    ";;;",
                    "x" * 100_000,
                    "g_{3n} = g_n",
                    "g_{3n} = g_n; g_{3n+1} = g_n g_n",
                    deep,
                    "g_{3n} = " + " + ".join(["g_n"] * 5000),
                    "g_{99999999n} = g_n",
                    "g_{3n} = g_{n+99999999}; g_{3n+1} = g_n; g_{3n+2} = g_n",
                    "g_{3n} = 9^{64} 9^{64} 9^{64} 9^{64} g_n; g_{3n+1} = g_n; g_{3n+2} = g_n",
                    "g_{3n} = " + "9" * 5000 + " g_n",
                    "g_{3n} = \\frac{1}{0} g_n",
                    "\udcff",
                    "g_{3n+" + "9" * 5000 + "} = g_n",
                    "g_{3n} = \\psi_0 g_n; g_{3n+1} = g_n; g_{3n+2} = g_n",
                ]:
                    cases.append(("refused", [*argv, option, value], f"{label}={value[:12]!r}"))
                cases.append(
                    ("refused", [*argv, option, "g_{3n} = g_n", option, "g_{3n} = g_n"], f"{label} twice")
                )
            elif action.dest == "rules_file":
                argv = _without(base, "--mask", "--family", "--param", "--offset", "--arity")
                for name, path in _polygon_fixtures(root / "rules").items():
                    cases.append(("refused", [*argv, option, path], f"{label}={name}"))
            elif action.dest == "polygon":
                argv = _without(base, "--polygon")
                for name, path in _polygon_fixtures(root).items():
                    cases.append(("refused", [*argv, option, path], f"{label}={name}"))
            else:
                raise AssertionError(f"no hostile values for {command} {option}: add its type to this test")
    cases += _param_cases()
    for command, extra in (("analyse", []), ("plot", ["-o", "x.png"]), ("regularity", [])):
        # the issue: costly requests inside the size limits
        for family, params in (
            ("bspline", ["N=1", "arity=16"]),
            ("deslauriers_dubuc", ["points=8", "arity=16"]),
            ("deslauriers_dubuc", ["points=40", "arity=16"]),
            ("bspline", ["N=40", "arity=16"]),
            ("bspline", ["N=40", "arity=2"]),
            ("a_gamma_n", ["gamma=1/4", "N=40"]),
            ("alshammari", ["psi0=1e100"]),
            ("four_point_ternary", ["mu=-1e100"]),
        ):
            if command == "analyse" and "N=40" in params:
                continue  # the largest N of every family is a parameter case already
            argv = [command, "--family", family, *[f"--param={v}" for v in params], *extra]
            cases.append(("bounded", argv, " ".join(argv)))
    for arity, entry in ((2, "1/64"), (3, "1/42"), (16, "1/8")):  # the longest masks, all sum rules hold
        mask = " ".join([entry] * (126 if arity == 3 else 128))
        for command, extra in (("analyse", []), ("plot", ["-o", "x.png"]), ("regularity", [])):
            cases.append(
                (
                    "bounded",
                    [command, "--arity", str(arity), "--mask", mask, *extra],
                    f"{command} 128 entries arity {arity}",
                )
            )
    cases.append(
        ("refused", ["analyse", "--family", "bspline", "--param=N=1", "--param=arity=16"], "issue: arity 16")
    )
    cases.append(
        (
            "refused",
            ["analyse", "--family", "deslauriers_dubuc", "--param=points=8", "--param=arity=16"],
            "issue: FLINT abort",
        )
    )
    cases.append(
        ("refused", ["analyse", "--family", "alshammari", "--param=psi0=1e100"], "issue: LinAlgError")
    )
    cases.append(
        ("refused", ["analyse", "--family", "alshammari", "--param=psi0=5/7", "--max-L=16"], "max-L 16")
    )
    cases.append(
        (
            "refused",
            [
                "regularity",
                "--mask",
                "-1/16 0 9/16 1 9/16 0 -1/16",
                "--arity",
                "2",
                "--max-vertices",
                "10000",
            ],
            "max-vertices 10000",
        )
    )
    cases.append(("refused", ["nocommand"], "unknown command"))
    cases.append(("refused", ["analyse", "--no-such-option", "1"], "unknown option"))
    return cases


def _output_of(argv: list[str]) -> str | None:
    for i, token in enumerate(argv):
        if token in ("-o", "--output") and i + 1 < len(argv):
            return argv[i + 1]
        if token.startswith("--output="):
            return token.split("=", 1)[1]
    return None


def test_every_option_refuses_hostile_values_in_one_line(tmp_path):
    """Each generated case: exit 2 and one line (refused), or success writing only its output (bounded),
    within 10 s and 1 GiB, no traceback, nothing else written in the working directory."""
    cases = _cases(tmp_path)
    kinds = {kind for kind, _, _ in cases}
    assert kinds == {"refused", "bounded"} and len(cases) > 300
    scratch = tmp_path / "scratch"
    scratch.mkdir()
    lines = []
    for index, (_, argv, _) in enumerate(cases):
        cwd = tmp_path / f"case{index}"
        cwd.mkdir()
        (cwd / "square.csv").write_text(SQUARE)
        lines.append(json.dumps({"argv": argv, "cwd": str(cwd)}))
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MPLBACKEND": "Agg"}
    run = subprocess.run(
        [sys.executable, "-c", RUNNER, str(MEMORY_LIMIT), str(KILL_AFTER_S), str(scratch)],
        input="\n".join(lines) + "\n",
        capture_output=True,
        text=True,
        env=env,
        timeout=60 + len(cases) * KILL_AFTER_S,
        check=False,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    results = [json.loads(line) for line in run.stdout.splitlines()]
    assert len(results) == len(cases)
    failures = []
    for (kind, argv, label), result in zip(cases, results):
        err = result["stderr"]
        lines_ = err.splitlines()
        problems = []
        if result["timed_out"]:
            problems.append(f"killed after {KILL_AFTER_S} s")
        if result["cpu"] > CPU_LIMIT_S:
            problems.append(f"{result['cpu']:.1f} CPU-s")
        if "Traceback" in err:
            problems.append("traceback")
        if "out of memory" in err:
            problems.append("refused by the memory limit, not by the budget")
        added = sorted(set(result["files"]) - {"square.csv"})
        if result["code"] == 2:
            if len(lines_) != 1 or not lines_[0].startswith("subdiv") or ": error: " not in lines_[0]:
                problems.append(f"stderr is not one error line: {err[-300:]!r}")
            if added:
                problems.append(f"wrote {added}")
        elif kind == "bounded" and result["code"] == 0:
            target = _output_of(argv)
            if added != ([Path(target).name] if target else []):
                problems.append(f"wrote {added}")
        else:
            problems.append(f"exit code {result['code']}: {err[-300:]!r}")
        if problems:
            failures.append(f"{label} ({kind}): {'; '.join(problems)}")
    assert not failures, f"{len(failures)} of {len(cases)} cases:\n" + "\n".join(failures[:40])
    assert max(r["maxrss_kb"] for r in results) < MEMORY_LIMIT // 1024
    slowest = sorted(zip((r["cpu"] for r in results), (label for _, _, label in cases)))[-5:]
    print(
        f"\n{len(cases)} cases, {sum(r['seconds'] for r in results):.1f} s, {sum(r['cpu'] for r in results):.1f} "
        f"CPU-s in all; most CPU-s: {slowest}"
    )


def test_issue_cases_name_the_option_and_the_budget(tmp_path, capsys):
    """The refusals say what to change: the option, its value, the estimate and the budget."""
    from subdiv.cli import main

    assert main(["analyse", "--family", "bspline", "--param", "N=1", "--param", "arity=16"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--max-L 8" in err and "work budget" in err and "use --max-L" in err
    assert main(["analyse", "--family", "alshammari", "--param", "psi0=1e100"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "psi0=1e100" in err and "magnitude" in err
    # an entry beyond the range of float (Pitolli (5.5) with mu = 1e400) is named the same way
    assert main(["regularity", "--family", "four_point_ternary", "--param", "mu=1e400"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "mu=1e400" in err and "a_-5 = 1.7e+399" in err and "magnitude" in err


def test_budgets_admit_the_paper_scale_requests():
    """Every example of the help and the slow analyse of the usability tests fit the budgets
    (they run in tests/test_cli_usability.py; here only their estimates)."""
    from subdiv import budget
    from subdiv.families import make_mask

    mask = make_mask("alshammari", psi0="5/7")
    assert budget.analyse_cost(mask, 14).fits() and not budget.analyse_cost(mask, 16).fits()
    for family, params in (
        ("a_gamma_n", {"gamma": "1/4", "N": 3}),
        ("alshammari", {"psi0": "-1/5"}),
        ("deslauriers_dubuc", {"points": 4, "arity": 2}),
        ("bspline", {"N": 3}),
    ):
        mask = make_mask(family, **params)
        assert budget.analyse_cost(mask, 8).fits(), family
        assert budget.certificate_cost(mask, 8).fits(), family
        assert budget.regularity_cost(mask, 8, 200).fits(), family


@pytest.mark.parametrize(
    ("family", "params", "max_L"),
    [
        ("bspline", {"N": 3}, 8),
        ("alshammari", {"psi0": "5/7"}, 10),
        ("alshammari", {"psi0": "-1/5"}, 8),
        ("alshammari", {"psi0": "3"}, 7),
        ("four_point_ternary", {"mu": "7/81"}, 8),
        ("deslauriers_dubuc", {"points": 4, "arity": 2}, 10),
        ("a_gamma_n", {"gamma": "1/4", "N": 3}, 8),
        ("bspline", {"N": 1, "arity": 16}, 4),
        ("deslauriers_dubuc", {"points": 6, "arity": 5}, 4),
    ],
)
def test_certificate_estimate_bounds_the_work_done(family, params, max_L, monkeypatch):
    """The estimate of the smoothness certificate (Alshammari Theorem 2 with Pitolli (2.13)) is an
    upper bound of the work the certificate does: every level it really computes is counted (its
    ``m^L`` residue sums and its product's coefficients, at the limbs of the largest residue sum,
    which bounds every coefficient), against :func:`subdiv.budget.certificate_cost`."""
    from subdiv import _exact, budget
    from subdiv.families import make_mask
    from subdiv.smoothness import certify_smoothness

    mask = make_mask(family, **params)
    real = _exact.power_residue_sums
    done = []

    def counted(ints, low, arity, steps):
        for level, value in real(ints, low, arity, steps):
            length = (len(ints) - 1) * (arity**level - 1) // (arity - 1) + 1
            done.append(arity**level + length * max(1, -(-value.bit_length() // 64)) * 2)
            yield level, value

    monkeypatch.setattr(_exact, "power_residue_sums", counted)
    estimate = budget.certificate_cost(mask, max_L)  # its first pass runs the real kernel too
    done.clear()
    certify_smoothness(mask, max_L)
    assert done and sum(done) <= estimate.steps, (sum(done), estimate)
