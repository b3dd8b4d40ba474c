"""Deterministic matplotlib output.

- :func:`new_figure` -- a figure with the project style (Agg backend, fixed fonts and size).
- :func:`save_figure` -- write PDF/PNG/SVG with fixed metadata (no dates, no version strings;
  SVG ids from the fixed ``svg.hashsalt``), so that the same data gives byte-identical files.
- :func:`plot_basic_limit_function` -- ``phi_a`` (or a derivative, or ``phi_a`` and several
  derivatives in one figure) of one mask, from exact limit values.
- :func:`plot_limit_curve` -- the limit curve of an open or closed 2-D control polygon, with
  the polygon drawn as in the papers' figures (red circles, thin line).
- :func:`plot_refinement` -- the refinement iterates ``lam^0, ..., lam^k`` of data or of a
  polygon.
- :func:`read_polygon` -- control points from a CSV file of ``x,y`` rows (exact rationals).
- :func:`tex_label` -- a label in the configs' plain notation (``psi0 = 5/7``, ``S_{a_{gamma,2}}``,
  ``C^(N-1)``) as matplotlib mathtext in the papers' notation (``$\\psi_0 = 5/7$``).
- :func:`mask_tex` -- the symbol of a mask as mathtext (``$\\frac{1}{9}(1 + 3z + \\cdots)$``).

Every title, axis label and legend entry of the figures is mathtext (``$...$``, rendered by
matplotlib itself: no LaTeX installation, the same bytes on every machine).

Every ``plot_*`` function returns the :class:`~matplotlib.figure.Figure` when ``output`` is
``None`` and otherwise writes the file with :func:`save_figure` and returns its path.
"""

from __future__ import annotations

import csv
import os
import re
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ._atomic import replaced_atomically

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from .mask import Mask

__all__ = [
    "new_figure",
    "save_figure",
    "plot_basic_limit_function",
    "plot_limit_curve",
    "plot_refinement",
    "read_polygon",
    "tex_label",
    "mask_tex",
    "STYLE",
    "CURVE_COLOR",
    "POLYGON_STYLE",
]

#: colour of limit curves and refined points (the papers' figures are black on white)
CURVE_COLOR = "black"
#: how control points and polygons are drawn (as in Pitolli Fig. 1 and Alshammari Fig. 2)
POLYGON_STYLE: dict[str, Any] = {
    "color": "red",
    "linewidth": 0.6,
    "marker": "o",
    "markersize": 3.5,
    "markerfacecolor": "none",
}

STYLE: dict[str, Any] = {
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "lines.linewidth": 1.2,
    "svg.hashsalt": "ternary-repro",
    "pdf.fonttype": 42,
    "path.simplify": False,
}


def _pyplot() -> Any:
    """``matplotlib.pyplot`` on the Agg backend, imported on first use: importing this module
    (and the table jobs that only format labels) costs no matplotlib start-up (~1 s)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def new_figure(
    ncols: int = 1, nrows: int = 1, *, width: float = 6.4, height: float = 3.6, **kwargs: Any
) -> tuple[Figure, Any]:
    """``plt.subplots`` under the project style; returns ``(fig, axes)`` (axes always 2-D).

    Examples
    --------
    >>> fig, axes = new_figure(2, 1)
    >>> axes.shape
    (1, 2)
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    plt = _pyplot()
    with plt.rc_context(STYLE):
        fig: Figure
        fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False, **kwargs)
        return fig, axes


def save_figure(fig: Figure, path: str | os.PathLike[str], *, close: bool = True) -> Path:
    """Save ``fig`` to ``path`` (format from the suffix) with deterministic metadata.

    Written to a temporary name of this process and renamed, so an interrupted run leaves no half
    file; a failed write (disk full, no permission) raises :class:`~subdiv.errors.SubdivError`
    ``cannot write <path>: <reason>`` and leaves no temporary file.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    metadata = {
        "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
        "png": {"Software": None},
        "svg": {"Date": None, "Creator": None},
    }.get(suffix[1:], None)
    if metadata is None:
        raise ValueError(f"unsupported figure format {suffix!r}: use .png, .pdf or .svg")
    path.parent.mkdir(parents=True, exist_ok=True)
    plt = _pyplot()
    try:
        with replaced_atomically(path) as tmp, plt.rc_context(STYLE):
            fig.savefig(tmp, metadata=metadata)
    finally:
        if close:
            plt.close(fig)
    return path


_GREEK = (
    "alpha",
    "beta",
    "gamma",
    "delta",
    "Delta",
    "epsilon",
    "zeta",
    "eta",
    "theta",
    "lambda",
    "mu",
    "nu",
    "xi",
    "pi",
    "rho",
    "sigma",
    "tau",
    "phi",
    "varphi",
    "chi",
    "psi",
    "omega",
    "nabla",
)
_GREEK_WORD = re.compile(r"(?<![A-Za-z\\])(" + "|".join(_GREEK) + r")(\d*)(?![A-Za-z])")
_OPERATORS = {"=": "=", "<": "<", ">": ">", "<=": r"\leq", ">=": r"\geq", "!=": r"\neq", "->": r"\to"}
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:/\d+)?")
_LETTER = re.compile(r"[A-Za-z]")


def _math_word(word: str) -> str:
    """One word of a label in mathtext: Greek names, ``x0`` subscripts, ``^(..)`` and ``^-i0`` groups."""
    word = _GREEK_WORD.sub(
        lambda m: (
            "\\"
            + m.group(1)
            + (f"_{{{m.group(2)}}}" if len(m.group(2)) > 1 else f"_{m.group(2)}" if m.group(2) else "")
        ),
        word,
    )
    word = re.sub(r"(?<![A-Za-z\\])([a-z])(\d)(?![\d}])", r"\1_\2", word)  # i0 -> i_0
    word = re.sub(r"([\^_])\(([^()]*)\)", r"\1{\2}", word)  # C^(N-1) -> C^{N-1}
    return re.sub(r"([\^_])(-[A-Za-z0-9]+(?:_\d)?)", r"\1{\2}", word)  # 3^-i_0 -> 3^{-i_0}


def _is_math_word(word: str) -> bool:
    return bool(re.search(r"[\^_]", word) or _GREEK_WORD.fullmatch(word))


def tex_label(text: str) -> str:
    r"""A label in the configs' plain notation as matplotlib mathtext in the papers' notation.

    The words with ``^`` or ``_`` and the Greek names (``gamma``, ``psi0``, ``lambda``, ``mu``, ...)
    are formulas, joined with the relations between them (``=``, ``<=``, ...) and the numbers and
    single letters these relate; the rest stays text.  Plain names of the configs (the keys of the
    figures' JSON files) stay as they are; only what is drawn changes.

    Parameters
    ----------
    text : str
        E.g. ``"C^1: S_{a_{gamma,2}}"`` or ``"psi0 = 5/7 (text)"``.

    Returns
    -------
    str
        Mathtext: ``$...$`` around each formula.

    Examples
    --------
    >>> tex_label("C^1: S_{a_{gamma,2}}")
    '$C^1$: $S_{a_{\\gamma,2}}$'
    >>> tex_label("(a) R_A (psi0 = 5/7) vs R_B (psi0 = 1)")
    '(a) $R_A$ ($\\psi_0 = 5/7$) vs $R_B$ ($\\psi_0 = 1$)'
    >>> tex_label("Pitolli: C^(N-1) for 0 <= gamma <= 3/2 (N = 2)")
    'Pitolli: $C^{N-1}$ for $0 \\leq \\gamma \\leq 3/2$ ($N = 2$)'
    >>> tex_label("B-spline b_2"), tex_label("4-point (5.5), mu = 7/81"), tex_label("i0 (density 3^-i0)")
    ('B-spline $b_2$', '4-point (5.5), $\\mu = 7/81$', 'i0 (density $3^{-i_0}$)')
    """
    out: list[str] = []
    chain: list[str] = []  # the formula being built: operands and operators
    pending: list[str] = []  # text between a formula and what may continue it

    def close() -> None:
        if chain:
            while chain and chain[-1] in _OPERATORS.values():  # a trailing relation is text
                pending.insert(0, chain.pop())
            formula = " ".join(chain)
            if any(_is_math_word(c) or c.startswith("\\") or "^" in c or "_" in c for c in chain) or any(
                c in _OPERATORS.values() for c in chain
            ):
                out.append(f"${formula}$")
            else:
                out.append(formula)
            chain.clear()

    for token in re.split(r"(\s+)", text):
        if not token or token.isspace():
            pending.append(token)
            continue
        lead = re.match(r"^\(*", token).group()  # type: ignore[union-attr]
        core = token[len(lead) :]
        trail = ""
        while core and core[-1] in ",:;)" and (core[-1] != ")" or core.count("(") < core.count(")")):
            trail, core = core[-1] + trail, core[:-1]
        if core in _OPERATORS and chain and not lead:
            chain.append(_OPERATORS[core])
            pending.clear()
        elif core and (
            _is_math_word(core)
            or (
                (_NUMBER.fullmatch(core) or len(core) == 1 and _LETTER.match(core))
                and (not chain or chain[-1] in _OPERATORS.values() or lead)
            )
        ):
            if chain and (lead or chain[-1] not in _OPERATORS.values()):
                close()
            if not chain:
                out.append("".join(pending) + lead)
                pending.clear()
            chain.append(_math_word(core) if _is_math_word(core) else core)
            pending.clear()
        else:
            close()
            out.append("".join(pending) + token)
            pending.clear()
            continue
        if trail:
            close()
            pending.append(trail)
    close()
    out.append("".join(pending))
    return _single_formulas("".join(out))


def _single_formulas(text: str) -> str:
    """A formula of one number or one letter is text again (``(5.5)``, ``k``)."""
    return re.sub(r"\$([A-Za-z]|-?\d+(?:\.\d+)?(?:/\d+)?)\$", r"\1", text)


def mask_tex(mask: Mask, max_terms: int = 6) -> str:
    r"""The symbol of a mask as mathtext, cut after ``max_terms`` terms (``\cdots``).

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> mask_tex(bspline(2), max_terms=3)
    '$\\frac{1}{9}(1 + 3z + 6z^{2} + \\cdots)$'
    >>> from subdiv.mask import Mask
    >>> mask_tex(Mask.from_coefficients([1, 1], arity=2))
    '$1 + z$'
    """
    text = str(mask.symbol)
    factor, body = "", text
    m = re.fullmatch(r"\((1/\d+)\)\((.*)\)", text)
    if m:
        num, den = m.group(1).split("/")
        factor, body = rf"\frac{{{num}}}{{{den}}}", m.group(2)
    terms = re.split(r" (?=[+-] )", body)
    if len(terms) > max_terms + 1:
        terms = [*terms[:max_terms], r"+ \cdots"]
    body = re.sub(r"\^(-?\d+)", r"^{\1}", " ".join(terms))
    return f"${factor}({body})$" if factor else f"${body}$"


def _finish(fig: Figure, output: str | os.PathLike[str] | None) -> Figure | Path:
    return fig if output is None else save_figure(fig, output)


def _finish_with_legend(
    fig: Figure, ax: Any, title: str, output: str | os.PathLike[str] | None
) -> Figure | Path:
    """Small title and legend of a curve/iterates plot, then save (or return) the figure."""
    ax.set_title(title, fontsize=8)
    ax.legend(loc="best", fontsize=7, frameon=False)
    return _finish(fig, output)


def _mask_label(mask: Mask) -> str:
    return mask_tex(mask)


def _derivative_label(order: int) -> str:
    return r"$\varphi" + ("'" * order if order <= 2 else f"^{{({order})}}") + "$"


def _basic_limit_values(
    mask: Mask, level: int, derivative: int, max_points: int | None
) -> tuple[list[float], list[float]]:
    from .derivative import limit_derivative
    from .limit import basic_limit_function
    from .refine import Sequence

    if derivative:
        seq = limit_derivative(
            mask, Sequence.from_values([1]), derivative, level, boundary="full", max_points=max_points
        )
    else:
        seq = basic_limit_function(mask, level, max_points=max_points)
    return [float(x) for x in seq.points(level, mask.arity)], [float(v) for v in seq.values]


def plot_basic_limit_function(
    mask: Mask,
    output: str | os.PathLike[str] | None = None,
    *,
    level: int = 5,
    derivative: int | list[int] | tuple[int, ...] = 0,
    max_points: int | None = None,
) -> Figure | Path:
    """Plot ``phi_a`` (``derivative=0``) or ``phi_a^(l)`` at the level-``level`` points; a list
    of orders (``[0, 1, 2]``) draws ``phi_a`` and its derivatives in one figure, one panel each
    (shared ``x`` axis).

    Parameters
    ----------
    mask : Mask
    output : path, optional
        ``.png``, ``.pdf`` or ``.svg``; ``None`` returns the figure instead of saving it.
    level : int
        Evaluate exactly at the points ``i / m^level``.
    derivative : int or sequence of int
        Order ``l`` of the derivative (the limit must be certified ``C^l``), or several orders.
    max_points : int, optional
        Refuse refinements with more values (:func:`subdiv.refine.refine`).

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> fig = plot_basic_limit_function(bspline(2), level=3, derivative=1)
    >>> fig.axes[0].get_title()
    "$\\\\varphi'$ of $\\\\frac{1}{9}(1 + 3z + 6z^{2} + 7z^{3} + 6z^{4} + 3z^{5} + z^{6})$"
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    >>> fig = plot_basic_limit_function(bspline(3), level=3, derivative=[0, 1, 2])
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['$\\\\varphi$', "$\\\\varphi'$", "$\\\\varphi''$"]
    >>> plt.close(fig)
    """
    if isinstance(derivative, int):
        xs, ys = _basic_limit_values(mask, level, derivative, max_points)
        fig, axes = new_figure()
        ax = axes[0][0]
        ax.plot(xs, ys, color=CURVE_COLOR)
        ax.set_title(f"{_derivative_label(derivative)} of {_mask_label(mask)}")
        ax.set_xlabel("$x$")
        return _finish(fig, output)
    orders = list(derivative)
    if not orders or len(set(orders)) != len(orders):
        raise ValueError(f"derivative orders {orders}: give distinct orders, at least one")
    fig, axes = new_figure(1, len(orders), height=1.2 + 1.6 * len(orders), sharex=True)
    for row, order in enumerate(orders):
        xs, ys = _basic_limit_values(mask, level, order, max_points)
        ax = axes[row][0]
        ax.plot(xs, ys, color=CURVE_COLOR)
        ax.set_ylabel(_derivative_label(order))
    labels = ", ".join(_derivative_label(order) for order in orders)
    axes[0][0].set_title(f"{labels} of {_mask_label(mask)}")
    axes[-1][0].set_xlabel("$x$")
    return _finish(fig, output)


def _polygon_array(points: Any) -> Any:
    import numpy as np

    from .errors import SubdivError
    from .refine import Sequence

    seq = points if isinstance(points, Sequence) else Sequence.from_values(points)
    arr = seq.values
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise SubdivError(f"a plane polygon must be an (n, 2) array of x, y vertices, got shape {arr.shape}")
    return np.asarray(arr)


def _plane_xy(values: Any, closed: bool) -> tuple[list[float], list[float]]:
    """x and y of ``(n, 2)`` points as floats, the first point repeated at the end if ``closed``."""
    xs = [float(v) for v in values[:, 0]]
    ys = [float(v) for v in values[:, 1]]
    return (xs + xs[:1], ys + ys[:1]) if closed else (xs, ys)


def _draw_polygon(ax: Any, arr: Any, closed: bool) -> None:
    xs, ys = _plane_xy(arr, closed)
    ax.plot(xs, ys, label="control polygon", **POLYGON_STYLE)


def plot_limit_curve(
    mask: Mask,
    points: Any,
    output: str | os.PathLike[str] | None = None,
    *,
    closed: bool = False,
    level: int = 5,
    show_polygon: bool = True,
    max_points: int | None = None,
) -> Figure | Path:
    """Plot the limit curve of a plane control polygon (points of the limit, exactly computed).

    Parameters
    ----------
    mask : Mask
    points : (n, 2) array-like or Sequence
        Control points ``(x, y)``; ints/Fractions give exact limit points, floats float64.
    output : path, optional
        ``None`` returns the figure.
    closed : bool
        Closed (periodic) polygon: the curve is closed too.  Open polygons give the part of the
        curve their points determine.
    level : int
        Limit points at parameters ``i / m^level``.
    show_polygon : bool
        Draw the control polygon.
    max_points : int, optional
        As for :func:`plot_basic_limit_function`.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> fig = plot_limit_curve(bspline(2), square, closed=True, level=3)
    >>> line = fig.axes[0].lines[0]
    >>> len(line.get_xdata())                  # 4 * 3^3 points, closed up
    109
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    from .limit import limit_values

    arr = _polygon_array(points)
    curve = limit_values(
        mask, arr, level, boundary="periodic" if closed else "determined", max_points=max_points
    )
    xs, ys = _plane_xy(curve.values, closed)
    fig, axes = new_figure(width=4.8, height=4.8)
    ax = axes[0][0]
    ax.plot(xs, ys, color=CURVE_COLOR, label="limit curve")
    if show_polygon:
        _draw_polygon(ax, arr, closed)
    ax.set_aspect("equal", adjustable="datalim")
    return _finish_with_legend(fig, ax, f"limit curve of {_mask_label(mask)}", output)


def plot_refinement(
    mask: Mask,
    data: Any,
    steps: int = 3,
    output: str | os.PathLike[str] | None = None,
    *,
    closed: bool = False,
    max_points: int | None = None,
) -> Figure | Path:
    """Plot the iterates ``lam^0, ..., lam^steps`` of ``S_a`` (as in Pitolli Fig. 1).

    1-D data are drawn against their parameters ``alpha / m^k - tau`` (``tau`` the centre of
    ``phi_a``, :meth:`~subdiv.mask.Mask.moment_centre`), so all levels line up with the data;
    an ``(n, 2)`` polygon is drawn in the plane.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> fig = plot_refinement(bspline(2), [0, 1, 0, 2, 0, 1, 0], steps=2)
    >>> len(fig.axes[0].lines)                # data + 2 iterates
    3
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    import numpy as np

    from .refine import Sequence, refine

    seq = data if isinstance(data, Sequence) else Sequence.from_values(data)
    plane = seq.values.ndim == 2
    if plane:
        _polygon_array(seq)
    fig, axes = new_figure(width=4.8 if plane else 6.4, height=4.8 if plane else 3.6)
    ax = axes[0][0]
    tau = mask.moment_centre()
    greys = np.linspace(0.65, 0.0, max(steps, 1))
    current = seq
    for k in range(steps + 1):
        if k:
            current = refine(
                mask, current, 1, boundary="periodic" if closed else "determined", max_points=max_points
            )
        if plane:
            xs, ys = _plane_xy(current.values, closed)
        else:
            shift = tau * sum(Fraction(1, mask.arity**j) for j in range(1, k + 1))
            xs = [float(p - shift) for p in current.points(k, mask.arity)]
            ys = [float(v) for v in current.values]
        if k == 0:
            ax.plot(xs, ys, label="data", **POLYGON_STYLE)
        else:
            ax.plot(
                xs,
                ys,
                ".-" if plane else ".",
                color=str(greys[k - 1]),
                markersize=2,
                linewidth=0.4,
                label=f"$k = {k}$",
            )
    if plane:
        ax.set_aspect("equal", adjustable="datalim")
    return _finish_with_legend(fig, ax, f"refinement of {_mask_label(mask)}", output)


def read_polygon(path: str | os.PathLike[str]) -> list[list[Fraction]]:
    r"""Control points from a CSV file with one ``x,y`` row per vertex (a header line is allowed).

    Values are read exactly (``1/3``, ``0.25``, ``2``), so limit points are exact.  The file must
    be a regular UTF-8 text file of at most :data:`subdiv.budget.MAX_INPUT_BYTES` bytes with at
    most :data:`subdiv.budget.MAX_POLYGON_POINTS` points (FIFOs, devices and binary files are
    refused before they are read; :func:`subdiv.budget.read_text_file`), each coordinate within
    :data:`subdiv.budget.MAX_COORDINATE` and :data:`subdiv.budget.MAX_COORDINATE_DIGITS`.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
    >>> _ = f.write_text("x,y\n0,0\n1/2,1\n1,0\n")
    >>> [[str(v) for v in row] for row in read_polygon(f)]
    [['0', '0'], ['1/2', '1'], ['1', '0']]
    """
    from .budget import MAX_COORDINATE, MAX_COORDINATE_DIGITS, MAX_POLYGON_POINTS, read_text_file
    from .errors import ResourceError, SubdivError
    from .rational import parse_rational

    text = read_text_file(os.fspath(path), "--polygon")
    where = (
        f"--polygon {os.fspath(path)!r}"  # every error names the option and the file, as read_text_file does
    )
    rows: list[list[Fraction]] = []
    try:
        for number, row in enumerate(csv.reader(text.splitlines()), start=1):
            cells = [c.strip() for c in row if c.strip()]
            if not cells or cells[0].startswith("#"):
                continue
            if len(cells) != 2:
                raise SubdivError(f"{where}: line {number}: expected two values x,y, got {len(cells)}")
            if len(rows) == MAX_POLYGON_POINTS:
                raise ResourceError(f"{where}: more than {MAX_POLYGON_POINTS:,} points (the limit)")
            try:
                rows.append([parse_rational(cells[0], what="x"), parse_rational(cells[1], what="y")])
            except SubdivError:
                if not rows and number == 1:
                    continue  # header line
                raise SubdivError(
                    f"{where}: line {number}: {_short(repr(row))} is not a pair of numbers"
                ) from None
            for value in rows[-1]:
                digits = len(str(abs(value.numerator))) + len(str(value.denominator))
                if abs(value) > MAX_COORDINATE or digits > MAX_COORDINATE_DIGITS:
                    raise ResourceError(
                        f"{where}: line {number}: coordinate {_short(str(value), 30)} is over the limit "
                        f"(|x| <= {MAX_COORDINATE:.0e}, {MAX_COORDINATE_DIGITS} digits)"
                    )
    except csv.Error as err:
        raise SubdivError(f"{where}: not a CSV file of x,y rows ({err})") from None
    if len(rows) < 2:
        raise SubdivError(f"{where}: a polygon needs at least 2 points, found {len(rows)}")
    return rows


def _short(text: str, width: int = 60) -> str:
    return text if len(text) <= width else text[: width - 3] + "..."
