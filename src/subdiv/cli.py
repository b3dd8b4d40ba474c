"""The ``subdiv`` command line.

- ``subdiv analyse --arity 3 --mask "1/27 4/27 ..." [--offset N] [--max-L 8] [--json | --latex]``
  -- every property of one scheme, each with what it means: factored symbol, refinement rules,
  smoothness, Hölder exponent (exact or a certified bracket), reproduction, shape preservation.
- ``subdiv analyse --family a_gamma_n --param gamma=1/4 --param N=3``
- ``subdiv analyse --rules "g_{3n} = ...; g_{3n+1} = ...; g_{3n+2} = ..." [--param psi0=5/7]`` (or
  ``--rules-file rules.tex``) -- the scheme as papers print it (:mod:`subdiv.rules`).
- ``subdiv plot --mask "..." --output phi.png [--level 5] [--derivative 1 | --derivative 0,1,2]``
  (``.png``, ``.pdf`` or ``.svg``)
- ``subdiv plot --family bspline --param N=2 --polygon points.csv [--closed] [--iterates K] -o curve.png``
  -- the limit curve (or the first ``K`` refinement iterates) of a polygon of ``x,y`` rows.
- ``subdiv regularity --family alshammari --param psi0=5/7 [--json]`` -- Hölder exponent bounds
  from the joint spectral radius (``--mask "..."`` as for ``analyse``).
- ``subdiv families`` -- list the named families.

User errors print one line ``subdiv: error: ...`` and exit with status 2.  Every input is bounded
before computing, by its size and by the estimated cost of the request (:mod:`subdiv.budget`;
``docs/cli.rst``, "Limits"); an option given twice is an error.  ``--json`` output
carries ``"schema"`` and ``"schema_version"``; its JSON Schemas ship with the package
(:func:`json_schema`).  Steps that take more than a second are announced on stderr (never on
stdout), unless ``--quiet``.  ``subdiv --version`` prints the version.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import threading
import time
from collections.abc import Callable, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

from . import __version__, budget
from ._atomic import write_error
from .errors import SubdivError
from .limits import (
    BYTES_PER_VALUE,
    DEFAULT_MAX_BYTES,
    MAX_ARITY,
    MAX_MASK_LENGTH,
    check_size,
    estimate_bytes,
    require_int,
)
from .mask import MAX_OFFSET, Mask, parse_mask

__all__ = [
    "main",
    "build_parser",
    "json_schema",
    "EXAMPLES",
    "SCHEMA_VERSION",
    "Progress",
    "DerivativeOrders",
]

#: version of the ``--json`` output format (``schemas/<command>.schema.json``); bump on change
SCHEMA_VERSION = "1.1"

#: example command lines shown in each ``--help`` (and all run by the test suite)
EXAMPLES: dict[str, list[str]] = {
    "analyse": [
        'subdiv analyse --mask "1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27"',
        "subdiv analyse --family a_gamma_n --param gamma=1/4 --param N=3 --json",
        "subdiv analyse --family alshammari --param psi0=5/7 --max-L 10 --quiet",
        'subdiv analyse --rules "g_{3n} = g_n; g_{3n+1} = (-5 g_{n-1} + 60 g_n + 30 g_{n+1} - 4 g_{n+2})/81; '
        'g_{3n+2} = (-4 g_{n-1} + 30 g_n + 60 g_{n+1} - 5 g_{n+2})/81"',
        "subdiv analyse --family four_point_ternary --param mu=7/81 --latex",
    ],
    "plot": [
        'subdiv plot --mask "1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27" -o phi.png',
        "subdiv plot --family bspline --param N=3 --derivative 1 --level 4 -o dphi.pdf",
        "subdiv plot --family bspline --param N=3 --derivative 0,1,2 --level 4 -o phi012.svg",
        "subdiv plot --family alshammari --param psi0=5/7 --polygon square.csv --closed -o curve.png",
        "subdiv plot --family bspline --param N=2 --polygon square.csv --closed --iterates 3 -o iterates.png",
    ],
    "regularity": [
        "subdiv regularity --family alshammari --param psi0=5/7",
        'subdiv regularity --mask "-1/16 0 9/16 1 9/16 0 -1/16" --offset -3 --arity 2 --json',
    ],
    "families": ["subdiv families"],
}


def json_schema(command: str) -> dict[str, Any]:
    """The JSON Schema of ``subdiv <command> --json`` (``analyse`` or ``regularity``).

    Examples
    --------
    >>> json_schema("analyse")["properties"]["schema_version"]["const"]
    '1.1'
    """
    text = resources.files("subdiv").joinpath("schemas", f"{command}.schema.json").read_text(encoding="utf-8")
    schema: dict[str, Any] = json.loads(text)
    return schema


def _with_schema(command: str, payload: dict[str, Any]) -> dict[str, Any]:
    return {"schema": f"subdiv-{command}", "schema_version": SCHEMA_VERSION, **payload}


class Progress:
    """Announce slow steps on stderr: a step still running after ``delay`` seconds is printed,
    and its duration when it ends.  Does nothing when ``enabled`` is false.

    Examples
    --------
    >>> with Progress(enabled=False) as progress:
    ...     progress("a step")
    """

    def __init__(self, *, enabled: bool = True, delay: float = 1.0, stream: Any = None) -> None:
        self.enabled, self.delay = enabled, delay
        self.stream = stream if stream is not None else sys.stderr
        self._lock = threading.Lock()
        self._timer: threading.Timer | None = None
        self._name: str | None = None
        self._started = 0.0
        self._shown = False

    def _show(self) -> None:
        with self._lock:
            if self._name is not None:
                print(f"subdiv: {self._name} ...", file=self.stream, flush=True)
                self._shown = True

    def _end(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
        with self._lock:
            if self._shown and self._name is not None:
                print(
                    f"subdiv: {self._name}: done in {time.perf_counter() - self._started:.1f} s",
                    file=self.stream,
                    flush=True,
                )
            self._name, self._shown, self._timer = None, False, None

    def __call__(self, name: str) -> None:
        """End the current step and start ``name``."""
        if not self.enabled:
            return
        self._end()
        self._name, self._started = name, time.perf_counter()
        self._timer = threading.Timer(self.delay, self._show)
        self._timer.daemon = True
        self._timer.start()

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        if self.enabled:
            self._end()


def _mask_from_args(args: argparse.Namespace) -> Mask:
    if args.family:
        from .families import make_mask

        params: dict[str, Any] = {}
        for item in args.param or []:
            if "=" not in item:
                raise SubdivError(f"--param {_shown(item)!r} must look like name=value")
            key, value = item.split("=", 1)
            key, value = key.strip(), value.strip()
            if key in params:
                raise SubdivError(
                    f"--param {key} given twice ({key}={_shown(str(params[key]))} and "
                    f"{key}={_shown(value)}); give each parameter once"
                )
            if key in ("N", "arity", "points") and value.lstrip("-").isdigit():
                check_size(f"--param {key}", len(value), 12, "digits")
                params[key] = int(value)
            else:
                params[key] = value
        if args.mask:
            raise SubdivError("give either --mask or --family, not both")
        source = f"--family {_shown(args.family)}" + "".join(
            f" --param {k}={_shown(str(v))}" for k, v in params.items()
        )
        length = budget.family_mask_length(args.family, params)
        if length is not None:  # the mask is not built when it would be too long
            check_size(source, length, MAX_MASK_LENGTH, "mask entries")
        mask = make_mask(args.family, **params)
    else:
        if args.param:
            raise SubdivError(f"--param {_shown(args.param[0])!r} needs --family")
        if not args.mask:
            raise SubdivError("--mask (or --family) is required")
        source = "--mask"
        mask = parse_mask(args.mask, offset=args.offset, arity=args.arity)
    _check_cost(args, mask, source)
    return mask


def _shown(text: str, width: int = 40) -> str:
    """``text`` cut to ``width`` characters for a one-line message."""
    return text if len(text) <= width else text[: width - 3] + "..."


def _check_cost(args: argparse.Namespace, mask: Mask, source: str) -> None:
    """The mask's size and the estimated work of the command on it, before computing (:mod:`subdiv.budget`)."""
    budget.check_mask(mask, source)
    where = f"(arity {mask.arity}, {len(mask)} mask entries)"
    cost: Callable[[int], budget.Cost]
    if args.command in ("analyse", "analyze"):
        option, lowest, value = "--max-L", 1, args.max_L

        def cost(n: int) -> budget.Cost:
            return budget.analyse_cost(mask, n)
    elif args.command == "plot":  # its convergence test: certify_smoothness with L <= 8
        budget.check_cost(
            budget.certificate_cost(mask, 8) + budget.phi_cost(mask),
            f"the convergence test (L <= 8) and phi at the integers {where}",
            "use a lower arity or a shorter mask",
        )
        return
    elif args.command == "regularity":
        option, lowest, value = "--max-length", 1, args.max_length
        least = budget.regularity_cost(mask, 1, args.max_vertices)
        if not least.fits():
            vertices = budget.affordable(
                lambda v: budget.regularity_cost(mask, 1, v), 1, args.max_vertices - 1
            )
            budget.check_cost(
                least,
                f"--max-vertices {args.max_vertices} {where}",
                f"use --max-vertices {vertices} or lower" if vertices else "use a shorter mask",
            )

        def cost(n: int) -> budget.Cost:
            return budget.regularity_cost(mask, n, args.max_vertices)
    else:
        return
    estimate = cost(value)
    if not estimate.fits():
        best = budget.affordable(cost, lowest, value - 1) if value > lowest else None
        hint = f"use {option} {best} or lower" if best is not None else "use a lower arity or a shorter mask"
        budget.check_cost(estimate, f"{option} {value} {where}", hint)


def _rules_mask(args: argparse.Namespace) -> Mask:
    """The mask of ``--rules``/``--rules-file`` (symbols from ``--param NAME=VALUE``)."""
    from .rules import MAX_RULES_CHARS, mask_from_rule_text

    if args.rules is not None and args.rules_file is not None:
        raise SubdivError("give either --rules or --rules-file, not both")
    if args.mask or args.family:
        raise SubdivError("give one of --rules, --mask or --family")
    if args.rules_file is not None:
        shown = _shown(args.rules_file)
        path = Path(args.rules_file)
        if not path.exists():
            raise SubdivError(f"--rules-file {shown!r}: no such file")
        if not path.is_file():
            raise SubdivError(f"--rules-file {shown!r}: not a regular file")
        size = path.stat().st_size
        if size > 4 * MAX_RULES_CHARS:
            raise SubdivError(
                f"--rules-file {shown!r}: {size:,} bytes, over the limit of {4 * MAX_RULES_CHARS:,}"
            )
        try:
            with open(path, "rb") as handle:  # at most the limit, whatever the size said
                raw = handle.read(4 * MAX_RULES_CHARS + 1)
            text = raw.decode("utf-8")
        except UnicodeDecodeError as err:
            raise SubdivError(f"--rules-file {shown!r}: not UTF-8 text ({err.reason})") from None
        except OSError as err:
            raise SubdivError(f"--rules-file {shown!r}: cannot read it ({err.strerror})") from None
    else:
        text = args.rules
    values: dict[str, str] = {}
    for item in args.param or []:
        if "=" not in item:
            raise SubdivError(f"--param {_shown(item)!r} must look like name=value")
        key, value = (part.strip() for part in item.split("=", 1))
        if key in values:
            raise SubdivError(f"--param {key} given twice; give each parameter once")
        values[key] = value
    source = f"--rules-file {_shown(args.rules_file)!r}" if args.rules_file is not None else "--rules"
    try:
        mask = mask_from_rule_text(text, values=values)
    except SubdivError as err:  # the rule and its value are named; say where the rules came from
        raise type(err)(f"{source}: {str(err).removeprefix('rules: ')}") from None
    _check_cost(args, mask, source)
    return mask


def _cmd_analyse(args: argparse.Namespace) -> int:
    from .analysis import analyse, format_report

    check_size("--max-L", args.max_L, 16)
    if args.json and args.latex:
        raise SubdivError("give either --json or --latex, not both")
    mask = (
        _rules_mask(args) if args.rules is not None or args.rules_file is not None else _mask_from_args(args)
    )
    report: dict[str, Any]
    if args.latex:
        from .latex import scheme_latex
        from .rational import format_rational

        print(scheme_latex(mask))
        report = {
            "satisfies_sum_rules": mask.satisfies_sum_rules(),
            "residue_sums": [format_rational(v) for v in mask.residue_sums()],
        }
    else:
        # the Hölder exponent is the one step whose work can exceed the budget on masks that are
        # otherwise affordable: then it is skipped, and the report says so and how to get it
        holder_cost = budget.regularity_cost(mask, 8, 200) if not args.no_holder else None
        holder = holder_cost is not None and holder_cost.fits()
        with Progress(enabled=not args.quiet) as progress:
            report = analyse(mask, max_L=args.max_L, holder=holder, progress=progress)
        if holder_cost is not None and not holder:
            report["holder_exponent"] = {
                "status": "skipped",
                "note": "the joint spectral radius search (products of length <= 8, <= 200 polytope vertices) "
                "would exceed the work budget; 'subdiv regularity' with a lower --max-length or "
                "--max-vertices bounds alpha",
            }
        if args.json:
            print(json.dumps(_with_schema("analyse", report), indent=2, sort_keys=False))
        else:
            print(format_report(report))
    if not report["satisfies_sum_rules"]:
        sums = ", ".join(report["residue_sums"])
        print(
            f"subdiv: error: mask breaks the basic sum rules (2.8): residue sums [{sums}] must all be 1; "
            f"the scheme cannot converge",
            file=sys.stderr,
        )
        return 2
    return 0


FIGURE_SUFFIXES = (".png", ".pdf", ".svg")
MAX_LEVEL = 20


def _check_output(output: str) -> Path:
    """The output path, checked before any work: suffix, not a directory, a writable directory."""
    if not output or not output.strip():
        raise SubdivError("--output '': give a file name ending in .png, .pdf or .svg")
    if len(output) > 4096 or any(len(part.encode("utf-8", "replace")) > 255 for part in Path(output).parts):
        raise SubdivError(f"--output {_shown(output)!r}: file name too long")
    path = Path(output)
    if path.is_dir() or output.endswith(("/", os.sep)):
        raise SubdivError(
            f"--output {output!r}: is a directory; give a file name ending in .png, .pdf or .svg"
        )
    if path.suffix.lower() not in FIGURE_SUFFIXES:
        raise SubdivError(
            f"--output {output!r}: unsupported suffix {path.suffix or '(none)'!r}; use .png, .pdf or .svg"
        )
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise SubdivError(
            f"--output {output!r}: cannot write there: directory {str(parent)!r} does not exist"
        )
    if not os.access(parent, os.W_OK):
        raise SubdivError(
            f"--output {output!r}: cannot write there: directory {str(parent)!r} is not writable"
        )
    return path


def _check_int(name: str, value: int, lo: int, hi: int) -> None:
    require_int(value, name, minimum=lo, limit=hi, sep=" ")


class DerivativeOrders:
    """``argparse`` type of ``plot --derivative``: one order ``K`` or distinct orders ``K1,K2,...``,
    each ``0 <= K <= maximum``, else a one-line error naming the value.

    Examples
    --------
    >>> DerivativeOrders(8)("0,1,2")
    (0, 1, 2)
    >>> DerivativeOrders(8)("1,1")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: '1,1': an order is given twice
    """

    def __init__(self, maximum: int) -> None:
        self.maximum = maximum
        self.__name__ = "orders"

    def __repr__(self) -> str:
        return f"DerivativeOrders({self.maximum})"

    def __call__(self, text: str) -> tuple[int, ...]:
        items = [item.strip() for item in text.split(",")]
        if len(text) > 64 or not all(item.isascii() and item.isdigit() for item in items):
            shown = text if len(text) <= 20 else text[:17] + "..."
            raise argparse.ArgumentTypeError(
                f"{shown!r}: give an order 0..{self.maximum} or distinct orders like 0,1,2"
            )
        orders = [int(item) for item in items]
        if max(orders) > self.maximum:
            raise argparse.ArgumentTypeError(f"{max(orders)} is over the limit of {self.maximum}")
        if len(set(orders)) != len(orders):
            raise argparse.ArgumentTypeError(f"{text!r}: an order is given twice")
        return tuple(orders)  # not a list: the store action reads a list as a dropped "--" value


def _cmd_plot(args: argparse.Namespace) -> int:
    from . import plotting
    from .smoothness import certify_smoothness

    path = _check_output(args.output)
    _check_int("--level", args.level, 0, MAX_LEVEL)
    orders: list[int] = list(args.derivative)
    args.derivative = max(orders)  # the checks below need the highest order
    mask = _mask_from_args(args)
    # bytes before any allocation: the basic limit function has about (len-1)/(m-1) m^level + 1
    # values (a polygon: its points times m^level); each exact value is counted with its
    # denominator's digits (about level log10 m each)
    m = mask.arity
    points = None
    if args.polygon is not None:
        if args.derivative:
            raise SubdivError("--derivative is for the basic limit function, not with --polygon")
        points = plotting.read_polygon(args.polygon)
        steps = args.level if args.iterates is None else args.iterates
        _check_int("--iterates", steps, 0, MAX_LEVEL)
        n_values = 2 * (len(points) + len(mask)) * m**steps
    else:
        if args.closed or args.iterates is not None:
            raise SubdivError("--closed and --iterates need --polygon")
        n_values = (len(mask) // (m - 1) + 2) * m**args.level + 1
    digits = int((args.level + args.derivative + 1) * math.log10(m) * 2) + len(mask)
    need = estimate_bytes(n_values, digits)
    if need > args.max_bytes:
        raise SubdivError(
            f"--level {args.level}: about {n_values:,} exact values, {need:,} bytes, "
            f"over the limit of {args.max_bytes:,} bytes (--max-bytes); use a lower --level"
        )
    steps_option = "--level" if points is None or args.iterates is None else "--iterates"
    budget.check_cost(
        budget.refinement_cost(n_values, mask, digits),
        f"{steps_option} {steps}" if points is not None else f"--level {args.level}",
        f"use a lower {steps_option}",
    )
    max_points = max(1000, args.max_bytes // BYTES_PER_VALUE)
    mask.require_sum_rules("the scheme cannot converge and there is no limit function to plot")
    cert = certify_smoothness(mask, max_L=8)
    if cert.certified_k < args.derivative:
        what = "convergent (C^0)" if args.derivative == 0 else f"C^{args.derivative}"
        msg = (
            f"the scheme is not certified {what} (max_L = 8, certified C^{cert.certified_k}): "
            f"the level-{args.level} values need not approximate a limit"
        )
        if not args.force:
            raise SubdivError(msg + "; use --force to draw them anyway")
        print(f"subdiv: warning: {msg}; drawn anyway (--force)", file=sys.stderr)
    # plotting.save_figure writes through a temporary file of this process and renames it; a failed
    # write is one line "cannot write <path>: <reason>" and removes the temporary file
    if points is None:
        plotting.plot_basic_limit_function(
            mask,
            path,
            level=args.level,
            derivative=orders[0] if len(orders) == 1 else orders,
            max_points=max_points,
        )
    else:
        with Progress(enabled=not args.quiet) as progress:
            if args.iterates is not None:
                progress(f"{args.iterates} refinement steps")
                plotting.plot_refinement(
                    mask, points, args.iterates, path, closed=args.closed, max_points=max_points
                )
            else:
                progress(f"limit curve at level {args.level}")
                plotting.plot_limit_curve(
                    mask, points, path, closed=args.closed, level=args.level, max_points=max_points
                )
    print(f"wrote {args.output}")
    return 0


def _cmd_regularity(args: argparse.Namespace) -> int:
    from .regularity import regularity_bounds

    _check_int("--max-length", args.max_length, 1, 16)
    _check_int("--max-vertices", args.max_vertices, 1, 10000)
    mask = _mask_from_args(args)
    with Progress(enabled=not args.quiet) as progress:
        progress("joint spectral radius bounds")
        reg = regularity_bounds(mask, max_length=args.max_length, max_vertices=args.max_vertices)
    if args.json:
        print(json.dumps(_with_schema("regularity", reg.as_dict()), indent=2))
        return 0
    m, k = reg.arity, reg.k
    print(f"mask: {mask}")
    print(f"difference scheme: d_{k} = {m}^{k} a / (1+z+...+z^{m - 1})^{k + 1}, alpha = {k} - log_{m} JSR")
    print(f"JSR lower: {reg.lower!r}  (rho of product {''.join(map(str, reg.product))})")
    print(
        f"JSR upper: {reg.upper!r}  ({reg.method}, {reg.polytope_size} vertices, "
        f"{'closed' if reg.closed else 'not closed'})"
    )
    print(f"alpha: {reg.alpha_lower!r} <= alpha <= {reg.alpha_upper!r}")
    print(f"exact: {reg.exact + f' = {reg.alpha_exact!r}' if reg.exact else 'not proven (bounds only)'}")
    print(f"time: {reg.seconds:.3f} s")
    return 0


def _cmd_families(args: argparse.Namespace) -> int:
    from .families import FAMILIES

    for name in sorted(FAMILIES):
        fam = FAMILIES[name]
        print(f"{name:28s} params: {', '.join(fam.params) or '-':20s} {fam.source}")
    return 0


class _Parser(argparse.ArgumentParser):
    """Errors as one line ``subdiv COMMAND: error: ...`` (exit 2); an option given twice is an error."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.register("action", None, _StoreOnce)
        self.register("action", "store", _StoreOnce)
        self.register("action", "store_true", _StoreTrueOnce)

    def error(self, message: str) -> Any:
        text = " ".join(message.split())
        self.exit(2, f"{self.prog}: error: {_shown(text, 300)} (see '{self.prog} --help')\n")


def _given_once(
    parser: argparse.ArgumentParser,
    namespace: argparse.Namespace,
    action: argparse.Action,
    option_string: str | None,
) -> None:
    given: set[str] = namespace.__dict__.setdefault("_given", set())
    if action.dest in given:
        parser.error(f"{option_string or action.dest} given twice; give it once")
    given.add(action.dest)


class _GivenOnce(argparse.Action):
    """An option that may be given once: a second use is a one-line error (mixed into a store action)."""

    def __call__(
        self,
        parser: argparse.ArgumentParser,
        namespace: argparse.Namespace,
        values: Any,
        option_string: str | None = None,
    ) -> None:
        if option_string is not None:
            _given_once(parser, namespace, self, option_string)
            # argparse drops a "--" value ("--level=--") and passes [] to an option taking one value
            if self.nargs is None and isinstance(values, list):
                parser.error(f"argument {option_string}: expected one value")
        super().__call__(parser, namespace, values, option_string)


class _StoreOnce(_GivenOnce, argparse._StoreAction):
    pass


class _StoreTrueOnce(_GivenOnce, argparse._StoreTrueAction):
    pass


class _HelpFormatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
    """Epilogs kept as written; every real default (not ``None``/``False``) shown in the help."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        if action.default is None or action.default is False or action.default is argparse.SUPPRESS:
            return action.help
        return super()._get_help_string(action)


def _epilog(command: str, note: str = "") -> str:
    text = "examples:\n" + "\n".join(f"  {line}" for line in EXAMPLES[command])
    return text + (f"\n\n{note}" if note else "")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``subdiv``.

    Examples
    --------
    >>> build_parser().parse_args(["analyse", "--mask", "1 1 1"]).max_L
    8
    """
    parser = _Parser(
        prog="subdiv",
        description="Exact analysis of stationary subdivision schemes.",
        formatter_class=_HelpFormatter,
        epilog="examples:\n"
        + "\n".join(f"  {EXAMPLES[c][0]}" for c in EXAMPLES)
        + "\n\n'subdiv COMMAND --help' shows the options and more examples of each command.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def mask_args(p: argparse.ArgumentParser) -> None:
        p.add_argument("--mask", help='exact coefficients, low to high index, e.g. "1/27 4/27 10/27"')
        p.add_argument(
            "--offset",
            type=budget.IntRange(-MAX_OFFSET, MAX_OFFSET),
            default=0,
            help="index of the first coefficient",
        )
        p.add_argument("--arity", type=budget.IntRange(2, MAX_ARITY), default=3, help="dilation m >= 2")
        p.add_argument("--family", help="a named family instead of --mask (see 'subdiv families')")
        p.add_argument("--param", action="append", metavar="NAME=VALUE", help="family parameter (repeatable)")

    def quiet_arg(p: argparse.ArgumentParser) -> None:
        p.add_argument("--quiet", "-q", action="store_true", help="no progress messages on stderr")

    def json_quiet_args(p: argparse.ArgumentParser, command: str) -> None:
        p.add_argument(
            "--json",
            action="store_true",
            help=f"print one JSON object (schema: subdiv/schemas/{command}.schema.json)",
        )
        quiet_arg(p)

    a = sub.add_parser(
        "analyse",
        aliases=["analyze"],
        help="report the properties of a mask",
        formatter_class=_HelpFormatter,
        epilog=_epilog("analyse"),
        description="Every property of one scheme, each with one line on what it means: the\n"
        "symbol factored over the rationals, the refinement rules, sum rules, symmetry,\n"
        "bell shape, factor power, certified smoothness, the Hölder exponent alpha (exact\n"
        "with its proof, or a certified bracket), polynomial reproduction, shape\n"
        "preservation and phi at the integers.",
    )
    mask_args(a)
    a.add_argument(
        "--rules",
        metavar="TEXT",
        help='the scheme as refinement rules, e.g. "g_{3n} = g_n; g_{3n+1} = 2/3 g_n + 1/3 g_{n+1}; '
        'g_{3n+2} = 1/3 g_n + 2/3 g_{n+1}" (TeX as printed also works: \\frac{1}{27}, '
        "\\lambda_{3\\alpha+1}^{k+1}; symbols such as \\psi_0 from --param psi0=VALUE)",
    )
    a.add_argument("--rules-file", dest="rules_file", metavar="PATH", help="read --rules from a file")
    a.add_argument(
        "--max-L",
        dest="max_L",
        type=budget.IntRange(1, 16),
        default=8,
        help="largest power L in the smoothness test",
    )
    a.add_argument("--latex", action="store_true", help="print the mask, factored symbol and rules as LaTeX")
    a.add_argument(
        "--no-holder",
        dest="no_holder",
        action="store_true",
        help="skip the Hölder exponent (the one step that can take seconds)",
    )
    json_quiet_args(a, "analyse")
    a.set_defaults(func=_cmd_analyse)

    p = sub.add_parser(
        "plot",
        help="plot the basic limit function, or the limit curve of a polygon",
        formatter_class=_HelpFormatter,
        epilog=_epilog(
            "plot",
            "square.csv: one x,y row per control point (a header line is "
            "allowed), e.g.\n  x,y\n  0,0\n  1,0\n  1,1\n  0,1",
        ),
        description="Deterministic PNG/PDF/SVG figures: phi_a (or a derivative), or with\n"
        "--polygon the limit curve of a plane control polygon.",
    )
    mask_args(p)
    p.add_argument("--output", "-o", required=True, help="output file (.png, .pdf or .svg)")
    p.add_argument(
        "--level", type=budget.IntRange(0, MAX_LEVEL), default=5, help="evaluate at points i/m^level"
    )
    p.add_argument(
        "--derivative",
        type=DerivativeOrders(8),
        default="0",
        metavar="K[,K...]",
        help="plot this derivative of phi instead, or several in one figure (0,1,2: phi, phi', phi'')",
    )
    p.add_argument(
        "--polygon", metavar="CSV", help="control points, one x,y row each: plot their limit curve"
    )
    p.add_argument("--closed", action="store_true", help="the polygon is closed (periodic)")
    p.add_argument(
        "--iterates",
        type=budget.IntRange(0, MAX_LEVEL),
        metavar="K",
        help="plot the refinement iterates 0..K instead of the limit",
    )
    p.add_argument(
        "--max-bytes",
        dest="max_bytes",
        type=budget.IntRange(1, budget.MAX_BYTES_OPTION),
        default=DEFAULT_MAX_BYTES,
        help="refuse levels whose exact values would need more memory",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="draw the level values even when the scheme is not certified convergent",
    )
    quiet_arg(p)
    p.set_defaults(func=_cmd_plot)

    r = sub.add_parser(
        "regularity",
        help="Hölder exponent bounds from the joint spectral radius",
        formatter_class=_HelpFormatter,
        epilog=_epilog(
            "regularity",
            "alpha = k - log_m JSR(T_0..T_{m-1}) of d_k = m^k a/(1+z+...+z^(m-1))^(k+1), "
            "k = factor power - 1;\n"
            "the limit is C^j exactly when alpha > j.  'exact' is printed only when proven.",
        ),
    )
    mask_args(r)
    r.add_argument(
        "--max-length",
        dest="max_length",
        type=budget.IntRange(1, 16),
        default=8,
        help="longest product searched for the spectral lower bound",
    )
    r.add_argument(
        "--max-vertices",
        dest="max_vertices",
        type=budget.IntRange(1, 10000),
        default=200,
        help="vertex budget of the invariant polytope",
    )
    json_quiet_args(r, "regularity")
    r.set_defaults(func=_cmd_regularity)

    f = sub.add_parser(
        "families",
        help="list the named mask families",
        formatter_class=_HelpFormatter,
        epilog=_epilog("families"),
    )
    f.set_defaults(func=_cmd_families)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``subdiv`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] = args.func
    try:
        return func(args)
    except SubdivError as err:
        print(f"subdiv: error: {err}", file=sys.stderr)
        return 2
    except OSError as err:  # a write that bypassed the atomic writers: name what is known
        print(f"subdiv: error: {write_error(err.filename or '(output)', err)}", file=sys.stderr)
        return 2
    except MemoryError:
        print("subdiv: error: out of memory (lower --level, --max-L or the mask length)", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
