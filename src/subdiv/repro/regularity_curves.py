"""Hölder-regularity curves ``alpha(param)`` of one-parameter families and their exact ``C^k`` ranges.

- :data:`CURVES` -- the curves: family, parameter, its domain, the start of the scan, and which
  published table of ``config/claims.yaml`` holds the paper's claimed ``C^k`` ranges (Alshammari Theorem 4; Pitolli Sect. 5, ``a_{gamma,N}`` is
  ``C^(N-1)`` on the admissible ``gamma`` range; none for the 4-point scheme (5.5), whose
  ``C^2`` Pitolli states "for suitable values of the parameter mu [4]" without a range).
  ``unclaimed`` quotes what a paper says about a ``k`` without printing a range.
- :func:`domain` -- the family's parameter domain, computed from the mask where it is bounded
  (``a_{gamma,N}``: the factor ``gamma, 3 - 2 gamma, gamma`` of (5.4) is ``>= 0``).
- :func:`smoothness_orders` -- the ``k`` examined: below the factor power at a generic parameter.
- :func:`scan_start` -- where the scan starts: computed from the family (the 4-point scheme (5.5):
  where an outer rule weight ``-1 -+ 3 mu`` vanishes) or a stated choice (``R_A``).
- :func:`scan_interval` -- the scanned interval, from the family: the domain where it is bounded
  (``0 <= gamma <= 3/2``), otherwise the start extended until ``alpha <= 0`` is proven.
- :func:`claimed_ranges` -- the paper's claimed ranges, read from the published tables.
- :func:`curve_points` -- ``points`` equispaced exact rationals over the scan interval.
- :func:`n_chunks`, :func:`run_chunk`, :func:`aggregate` -- chunked evaluation for Snakemake.
- :func:`evaluate` -- one row: proven bounds of ``alpha`` (:func:`subdiv.regularity.regularity_bounds`).
- :func:`exact_ranges` -- every end of ``{param : alpha > k}``, exactly (:func:`subdiv.exact_ends.solve_end`).
- :func:`special_points`, :func:`add_points` -- the range ends and the parameters where the dominant
  matrix changes (``gamma = 1``, ``psi0 = 5/7``: B-splines, ``alpha`` = its maximum), added to the grid.
- :func:`ranges_csv` -- the entries as CSV.
- :func:`plot_curve` -- ``alpha`` (a line where the proven bounds coincide, a band otherwise) with the
  claimed and proven ranges drawn.
- :data:`COLUMNS` -- the columns of a curve's CSV (:func:`run_chunk`, :func:`aggregate`).

``C^k`` is decided from the exact rational JSR bounds of ``T_eps(d_K)``, ``K = p - 1`` with ``p`` the
mask's factor power (:func:`subdiv.regularity.smoothness_decision`): proven when
``JSR_upper < m^(K-k)`` (i.e. ``alpha > k``), excluded when ``JSR_lower >= m^(K-k)`` or ``k >= p``.
The same ``K`` is the one of the CSV's ``exact`` column (``"K - log_3(rho)"``, ``K = k_used``) and of
the figures' titles.

Format of ``results/regularity/exact_ranges.json`` (a list, sorted by curve then ``k`` then run)::

    {"curve": "alshammari", "family": "alshammari", "param": "psi0", "k": 3,
     "scan": ["-5", "7"], "domain": [null, null], "points": 500,
     "lower": END, "upper": END,
     "paper": {"range": ["4/7", "1"], "closed": false, "source": "Alshammari Theorem 4"} | null,
     "all_closed": true, "undecided": 0}

    END = {"kind": "proven end" | "domain end",
           "exact": "4/7" | "root of <poly> in [a, b]" | "in [a, b]",
           "decimal": "0.571428571428571",            # 15 significant digits
           "form": "rational" | "algebraic" | "bracket",
           "polynomial": "7*psi0 - 4" | null,          # minimal polynomial over Q (primitive, integer)
           "interval": ["p/q", "p/q"],                 # exact isolating interval (a point if rational)
           "closed": false,                            # the end itself belongs to the C^k range
           "inside": "p/q", "inside_proof": "C^3 proven at ...: JSR(T(d_3)) <= ... < 3^(3-3)",
           "outside": "p/q" | null, "outside_proof": "excluded at 4/7: ..." | null,
           "width": float | null,                      # |outside - inside|
           "closed_form": "identity" | "sides" | null, "product": [1] | null}

One entry per maximal run of grid points where ``C^k`` is proven.  A *proven end* solves
``rho(T_w(p)) = m^((K-k)|w|)`` exactly (:mod:`subdiv.exact_ends`): ``inside`` is a rational where
``C^k`` is proven (``1e-12`` from the end, or the inside end of the isolating interval), ``outside``
one where it is excluded (the end itself when rational -- then ``alpha = k`` there -- or the outside
end of the isolating interval).  ``closed_form = "identity"``: ``1 x 1`` matrices, ``JSR(p) =
max_eps |t_eps(p)|`` for every ``p``, so the end is exact with no gap; ``"sides"``: the closed form of
the product ``product`` is proven at the two sides only.  ``form = "bracket"`` (no closed form
found): ``inside``/``outside`` bracket the end within ``1e-6`` by bisection, as before.  A *domain
end* is an end of the family's domain (``gamma = 0`` or ``3/2``): there ``closed`` says whether ``C^k``
holds at the end (``inside`` is the end) or not (``outside`` is the end, ``alpha = k`` there).  A
scan end is never a range end: the scan extends until ``alpha <= 0`` (:func:`scan_interval`).
``all_closed``: every polytope evaluated on the grid closed.  If no grid point proves ``C^k`` there
is one entry with ``lower`` and ``upper`` null.
"""

from __future__ import annotations

import csv
import io
from fractions import Fraction
from functools import cache

from ..errors import SubdivError
from ..exact_ends import AlgebraicNumber, bounds_at, decide, mask_at, solve_end
from ..families import FAMILIES
from ..rational import format_rational
from ..regularity import smoothness_decision
from .io import merge_csv_text

__all__ = [
    "CURVES",
    "domain",
    "scan_start",
    "smoothness_orders",
    "scan_interval",
    "claimed_ranges",
    "curve_points",
    "n_chunks",
    "evaluate",
    "run_chunk",
    "aggregate",
    "exact_ranges",
    "special_points",
    "add_points",
    "ranges_csv",
    "plot_curve",
    "COLUMNS",
]


#: The curves.  ``domain`` and ``start`` are either literals or the name of a derivation from the
#: family (:func:`domain`, :func:`scan_start`): ``"nonnegative factor"`` -- where every coefficient
#: of ``a(z) / (1+z+z^2)^K`` is ``>= 0`` (Pitolli (5.4): ``gamma, 3 - 2 gamma, gamma``, so
#: ``0 <= gamma <= 3/2``, the shape parameter's range after (5.3)); ``"outer weights vanish"`` --
#: the parameters where the first or last weight of a refinement rule vanishes (the 4-point scheme
#: (5.5): ``-1 - 3 mu`` and ``-1 + 3 mu``).  Alshammari's start ``(-2, 4)`` is a choice of the
#: algorithm, not a result: the scan extends outward until ``C^0`` is excluded, so only the grid
#: depends on it.
CURVES: dict[str, dict] = {
    "alshammari": {
        "family": "alshammari",
        "param": "psi0",
        "fixed": {},
        "domain": (None, None),
        "start": (Fraction(-2), Fraction(4)),
        "claimed": "alshammari2025_theorem4",
    },
    **{
        f"a_gamma_n_N{n}": {
            "family": "a_gamma_n",
            "param": "gamma",
            "fixed": {"N": n},
            "domain": "nonnegative factor",
            "start": "nonnegative factor",
            "claimed": "pitolli2014_a_gamma_range",
        }
        for n in (2, 3, 4, 5, 6)
    },
    "four_point": {
        "family": "four_point_ternary",
        "param": "mu",
        "fixed": {},
        "domain": (None, None),
        "start": "outer weights vanish",
        "claimed": None,
        "unclaimed": {
            2: "Pitolli Sect. 5, after (5.5): 'The linear 4-point scheme is C^2 and convexity preserving "
            "for suitable values of the parameter mu [4]' (no range printed; Fig. 5 uses mu = 7/81)"
        },
    },
}


COLUMNS = [
    "point",
    "param",
    "factor_power",
    "k_used",
    "alpha_lower",
    "alpha_upper",
    "jsr_lower",
    "jsr_upper",
    "exact",
    "product",
    "polytope_size",
    "closed",
    "method",
]


def claimed_ranges(curve: str, tables: dict) -> dict[int, dict]:
    """The paper's claimed ``C^k`` ranges of a curve, from the published tables of ``config/claims.yaml``.

    Alshammari's Theorem 4 ranges are open intervals; for ``a_{gamma,N}`` Pitolli's admissible
    ``gamma`` range is claimed ``C^(N-1)`` (closed).

    Parameters
    ----------
    curve : str
        The curve whose claims are wanted (a key of :data:`CURVES`).
    tables : dict
        The ``tables`` of ``config/claims.yaml`` (table name -> published table).

    Returns
    -------
    dict of int to dict
        ``{k: {"range": [lo, hi], "closed": bool, "source": text}}``, the printed text kept.

    Raises
    ------
    SubdivError
        For an unknown curve or a missing table.

    Examples
    --------
    >>> claimed_ranges("a_gamma_n_N3", {"pitolli2014_a_gamma_range": {"location": "Sect. 5", "gamma": ["0", "3/2"]}})
    {2: {'range': ['0', '3/2'], 'closed': True, 'source': 'Sect. 5'}}
    >>> claimed_ranges("four_point", {})          # Pitolli (5.5): C^2 "for suitable mu", no range printed
    {}
    """
    spec = _spec(curve)
    if spec["claimed"] is None:
        return {}
    table = tables.get(spec["claimed"])
    if table is None:
        raise SubdivError(
            f"config/claims.yaml: tables.{spec['claimed']}: missing (the claimed ranges of curve {curve!r})"
        )
    if spec["claimed"] == "alshammari2025_theorem4":
        return {
            int(r["k"]): {
                "range": [str(v) for v in r["printed"]],
                "closed": False,
                "source": table["location"],
            }
            for r in table["ranges"]
        }
    n = int(spec["fixed"]["N"])
    return {n - 1: {"range": [str(v) for v in table["gamma"]], "closed": True, "source": table["location"]}}


def _spec(curve: str) -> dict:
    if curve not in CURVES:
        raise SubdivError(f"unknown regularity curve {curve!r}; known: {', '.join(sorted(CURVES))}")
    return CURVES[curve]


@cache
def _builder(curve: str):
    """The curve's mask at a parameter; one function per curve (the key of exact_ends.bounds_at)."""
    spec = _spec(curve)

    def build(value):
        return FAMILIES[spec["family"]](**{**spec["fixed"], spec["param"]: value})

    return build


def _affine_parts(
    curve: str, laurent_of, indices: list[int] | None = None
) -> list[tuple[Fraction, Fraction]]:
    """``(c0, c1)`` with ``c(p) = c0 + c1 p`` for the coefficients of ``laurent_of(mask)`` at
    ``indices`` (default: the support at a generic parameter), read at ``p = 0, 1`` and checked
    at ``p = 2, -3`` (the families of :data:`CURVES` are affine in their parameter)."""
    build = _builder(curve)
    if indices is None:
        generic = laurent_of(build(_GENERIC))
        indices = list(range(generic.low, generic.high + 1))
    at = {p: [laurent_of(build(Fraction(p))).coefficient(i) for i in indices] for p in (0, 1, 2, -3)}
    parts = [(c0, c1 - c0) for c0, c1 in zip(at[0], at[1], strict=True)]
    for p in (2, -3):
        if [c0 + c1 * p for c0, c1 in parts] != at[p]:
            raise SubdivError(f"regularity curve {curve}: the coefficients are not affine in the parameter")
    return parts


def _generic_factor_power(curve: str) -> int:
    build = _builder(curve)
    return min(build(Fraction(p)).factor_power() for p in (0, 1, 2, -3))


#: A parameter value where no mask entry of the curves' families vanishes (their zeros are
#: simple rationals with small denominators: 0, 1, 4/7, 5/14, +-1/3, 3/2, ...).
_GENERIC = Fraction(1, 1009)


def _outer_indices(mask) -> list[int]:
    """The indices of the first and last weight of each refinement rule: the extreme indices of
    each residue class modulo the arity within the mask's support."""
    lo, hi = mask.support
    out = []
    for r in range(mask.arity):
        idx = [i for i in range(lo, hi + 1) if i % mask.arity == r and mask.symbol.coefficient(i) != 0]
        if idx:
            out += sorted({idx[0], idx[-1]})
    return out


@cache
def domain(curve: str) -> tuple[Fraction | None, Fraction | None]:
    """The family's parameter domain of a curve (``None``: unbounded on that side).

    ``"nonnegative factor"``: the interval where every coefficient of the symbol's factor
    ``a(z) / (1+z+z^2)^K`` (``K`` the factor power at a generic parameter) is ``>= 0``, solved
    exactly from the coefficients' affine dependence on the parameter.

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).

    Returns
    -------
    tuple
        ``(lo, hi)``, Fractions or None.

    Raises
    ------
    SubdivError
        For an unknown curve, or an empty domain.

    Examples
    --------
    >>> [str(v) for v in domain("a_gamma_n_N3")]    # Pitolli (5.4): gamma, 3 - 2 gamma, gamma >= 0
    ['0', '3/2']
    >>> domain("alshammari")
    (None, None)
    """
    spec = _spec(curve)
    if spec["domain"] != "nonnegative factor":
        return tuple(spec["domain"])
    power = _generic_factor_power(curve)
    lo: Fraction | None = None
    hi: Fraction | None = None
    for c0, c1 in _affine_parts(curve, lambda m: m.quotient_by_box(power)):
        if c1 > 0:  # c0 + c1 p >= 0  <=>  p >= -c0/c1
            lo = -c0 / c1 if lo is None else max(lo, -c0 / c1)
        elif c1 < 0:
            hi = -c0 / c1 if hi is None else min(hi, -c0 / c1)
        elif c0 < 0:
            raise SubdivError(f"regularity curve {curve}: a coefficient of the factor is negative everywhere")
    if lo is not None and hi is not None and lo > hi:
        raise SubdivError(f"regularity curve {curve}: empty domain [{lo}, {hi}]")
    return lo, hi


@cache
def smoothness_orders(curve: str) -> list[int]:
    """The orders ``k`` whose ``C^k`` ranges are solved: ``0 .. p - 1`` with ``p`` the factor power
    at a generic parameter (``C^k`` needs ``k < p``; where ``p`` is larger -- the B-splines ``gamma =
    1``, ``psi0 = 5/7`` -- ``alpha = p`` exactly, so ``C^p`` fails there too).

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).

    Returns
    -------
    list of int
        ``[0, 1, ..., p - 1]``.

    Examples
    --------
    >>> smoothness_orders("alshammari"), smoothness_orders("a_gamma_n_N3"), smoothness_orders("four_point")
    ([0, 1, 2, 3], [0, 1, 2], [0, 1, 2])
    """
    return list(range(_generic_factor_power(curve)))


@cache
def scan_start(curve: str) -> tuple[Fraction, Fraction]:
    """Where the scan of a curve starts (:func:`scan_interval` extends it).

    A literal pair; the :func:`domain` for ``"nonnegative factor"``; for ``"outer weights
    vanish"`` the smallest and largest parameter where the first or last weight of a
    refinement rule is zero (each weight is affine in the parameter).

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).

    Returns
    -------
    tuple of Fraction
        ``(lo, hi)``.

    Raises
    ------
    SubdivError
        For an unknown curve, or fewer than two distinct such parameters.

    Examples
    --------
    >>> [str(v) for v in scan_start("four_point")]    # Pitolli (5.5): -1 - 3 mu = 0, -1 + 3 mu = 0
    ['-1/3', '1/3']
    """
    spec = _spec(curve)
    start = spec["start"]
    if start == "nonnegative factor":
        lo, hi = domain(curve)
        if lo is None or hi is None:
            raise SubdivError(f"regularity curve {curve}: the domain is unbounded; give a start")
        return lo, hi
    if start == "outer weights vanish":
        indices = _outer_indices(_builder(curve)(_GENERIC))
        zeros = sorted({-c0 / c1 for c0, c1 in _affine_parts(curve, lambda m: m.symbol, indices) if c1})
        if len(zeros) < 2:
            raise SubdivError(f"regularity curve {curve}: fewer than two outer weights vanish")
        return zeros[0], zeros[-1]
    return start[0], start[1]


@cache
def scan_interval(curve: str) -> tuple[Fraction, Fraction]:
    """The scanned interval of a curve, from its family.

    A bounded side of the domain is the scan end (``a_{gamma,N}``: ``0 <= gamma <= 3/2``, Pitolli
    Sect. 5).  An unbounded side starts at the curve's ``start`` and steps outward by half its width
    until ``C^0`` is excluded -- ``alpha <= 0`` proven by the exact JSR lower bound -- so every ``C^k``
    range ends inside the scan (for ``1 x 1`` difference matrices ``JSR(p) = max |t_eps(p)|`` is convex
    in ``p``, so ``alpha`` stays ``<= 0`` beyond; for the 4-point scheme (5.5) ``T_0(d_2)`` is triangular
    with the eigenvalue ``9 mu``, so ``JSR >= 9|mu| >= 9`` and ``alpha <= 0`` for ``|mu| >= 1``).

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).

    Returns
    -------
    tuple of Fraction
        ``(lo, hi)``.

    Raises
    ------
    SubdivError
        For an unknown curve, or if ``alpha > 0`` persists over 200 steps.

    Examples
    --------
    >>> [str(v) for v in scan_interval("alshammari")]     # C^0 ends -5, 46/7 (Alshammari Theorem 4 family)
    ['-5', '7']
    >>> [str(v) for v in scan_interval("a_gamma_n_N2")]   # the domain 0 <= gamma <= 3/2 (Pitolli Sect. 5)
    ['0', '3/2']
    >>> [str(v) for v in scan_interval("four_point")]     # Pitolli (5.5): C^0 excluded at mu = -1 and 1
    ['-1', '1']
    """
    spec = _spec(curve)
    build = _builder(curve)
    (lo, hi), (dlo, dhi) = scan_start(curve), domain(curve)
    step = (hi - lo) / 2
    ends = []
    for end, bound, sign in ((lo, dlo, -1), (hi, dhi, 1)):
        if bound is not None:
            ends.append(bound)
            continue
        for _ in range(200):
            if decide(build, end, 0)[0] is False:
                break
            end += sign * step
        else:
            raise SubdivError(
                f"regularity curve {curve}: alpha > 0 over 200 steps of {step} from {spec['start']}"
            )
        ends.append(end)
    return ends[0], ends[1]


def curve_points(curve: str, points: int) -> list[Fraction]:
    """Equispaced exact parameters from the start to the end of a curve's scan (both included).

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`) whose scan interval is divided.
    points : int
        How many, at least 2.

    Returns
    -------
    list of Fraction
        The parameters, increasing.

    Raises
    ------
    SubdivError
        For an unknown curve or ``points`` not an integer >= 2.

    Examples
    --------
    >>> [str(p) for p in curve_points("alshammari", 4)]
    ['-5', '-1', '3', '7']
    """
    if isinstance(points, bool) or not isinstance(points, int) or points < 2:
        raise SubdivError(f"regularity.points={points!r} is invalid: use an integer >= 2")
    lo, hi = scan_interval(curve)
    return [lo + (hi - lo) * i / (points - 1) for i in range(points)]


def n_chunks(points: int, chunk_size: int) -> int:
    """The number of chunk jobs of one curve.

    Parameters
    ----------
    points : int
        The curve's number of points (``regularity.points``).
    chunk_size : int
        Its ``regularity.chunk_size``.

    Returns
    -------
    int
        ``ceil(points / chunk_size)``, as :func:`subdiv.repro.sweeps.n_chunks` for a sweep.

    Examples
    --------
    >>> n_chunks(500, 40)
    13
    """
    return -(-points // chunk_size)


def _mask(curve: str, value: Fraction):
    return _builder(curve)(value)


def evaluate(curve: str, value: Fraction) -> tuple:
    """The proven regularity bounds of a curve at one parameter value.

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`) that fixes the family and its other parameters.
    value : Fraction
        The curve's parameter.

    Returns
    -------
    tuple
        ``(row, regularity, factor_power)``: the CSV cells of :data:`COLUMNS` except ``point``
        (a dict of text and ints), the result of :func:`subdiv.regularity.regularity_bounds`, and
        the mask's factor power.
    """
    build = _builder(curve)
    mask = mask_at(build, value)
    reg = bounds_at(build, value)  # once per parameter: the scan and the range ends meet grid points too
    row = {
        "param": format_rational(value),
        "factor_power": mask.factor_power(),
        "k_used": reg.k,
        "alpha_lower": repr(reg.alpha_lower),
        "alpha_upper": repr(reg.alpha_upper),
        "jsr_lower": format_rational(reg.lower_q),
        "jsr_upper": format_rational(reg.upper_q),
        "exact": reg.exact or "",
        "product": " ".join(map(str, reg.product)),
        "polytope_size": reg.polytope_size,
        "closed": "true" if reg.closed else "false",
        "method": reg.method,
    }
    return row, reg, mask.factor_power()


def run_chunk(curve: str, chunk: int, chunk_size: int, points: int, progress=None) -> str:
    """The CSV text of one chunk of a curve (deterministic: no timings).

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).
    chunk : int
        Which chunk, from 0: points ``chunk * chunk_size`` up to the next chunk's first.
    chunk_size : int
        Points per chunk.
    points : int
        The curve's number of points (see :func:`curve_points`).
    progress : callable, optional
        Called with a message every 50 points.

    Returns
    -------
    str
        CSV with header :data:`COLUMNS`, one row per point of the chunk.

    Raises
    ------
    SubdivError
        If the chunk is empty, the curve unknown or ``points`` invalid.
    """
    values = curve_points(curve, points)
    todo = list(enumerate(values))[chunk * chunk_size : (chunk + 1) * chunk_size]
    if not todo:
        raise SubdivError(
            f"regularity curve {curve}: chunk {chunk} is empty ({points} points, chunk size {chunk_size})"
        )
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(COLUMNS)
    for n, (i, value) in enumerate(todo):
        row, _, _ = evaluate(curve, value)
        row["point"] = i
        writer.writerow([row[c] for c in COLUMNS])
        if progress and (n + 1) % 50 == 0:
            progress(f"{curve} chunk {chunk}: {n + 1}/{len(todo)} points")
    return buf.getvalue()


def aggregate(chunk_texts: list[str]) -> str:
    r"""Concatenate the chunk CSVs of a curve (one header), sorted by point number.

    Parameters
    ----------
    chunk_texts : list of str
        The CSV texts :func:`run_chunk` wrote for the curve's chunks, in any order.

    Returns
    -------
    str
        One CSV.

    Raises
    ------
    SubdivError
        If the chunks' columns differ.

    Examples
    --------
    >>> aggregate(["point,alpha\n1,b\n", "point,alpha\n0,a\n"])
    'point,alpha\n0,a\n1,b\n'
    """
    return merge_csv_text(chunk_texts, "regularity chunks")


def _decide_row(row: dict, k: int, arity: int):
    from types import SimpleNamespace

    reg = SimpleNamespace(
        k=int(row["k_used"]),
        arity=arity,
        lower_q=Fraction(row["jsr_lower"]),
        upper_q=Fraction(row["jsr_upper"]),
    )
    return smoothness_decision(reg, k, int(row["factor_power"]))


def _bisect_end(curve: str, k: int, good: Fraction, bad: Fraction, tol: Fraction, state: dict) -> dict:
    """Fallback bracket (no closed form proven): exact bisection to ``tol``."""
    build = _builder(curve)
    proof_out = None
    while abs(bad - good) > tol:
        mid = (good + bad) / 2
        verdict, text = decide(build, mid, k)
        state["undecided"] += verdict is None
        if verdict is True:
            good = mid
        else:
            bad, proof_out = mid, text
    proof_in = decide(build, good, k)[1]
    if proof_out is None:
        proof_out = decide(build, bad, k)[1]
    lo, hi = min(good, bad), max(good, bad)
    return {
        "kind": "proven end",
        "exact": f"in [{format_rational(lo)}, {format_rational(hi)}]",
        "decimal": AlgebraicNumber(None, (lo + hi) / 2, (lo + hi) / 2).decimal(),
        "form": "bracket",
        "polynomial": None,
        "interval": [format_rational(lo), format_rational(hi)],
        "closed": False,
        "inside": format_rational(good),
        "inside_proof": proof_in,
        "outside": format_rational(bad),
        "outside_proof": proof_out,
        "width": float(abs(bad - good)),
        "closed_form": None,
        "product": None,
    }


def _end(curve: str, k: int, good: Fraction, bad: Fraction, words: tuple, tol: Fraction, state: dict) -> dict:
    """One end of a run between the proven grid point ``good`` and the unproven neighbour ``bad``."""
    spec = _spec(curve)
    found = solve_end(_builder(curve), k, good, bad, words=words)
    if found is None:
        return _bisect_end(curve, k, good, bad, tol, state)
    num = found["end"]
    data = num.as_dict(spec["param"])
    ends = [d for d in domain(curve) if d is not None]
    kind = "domain end" if num.rational is not None and num.rational in ends else "proven end"
    return {
        "kind": kind,
        **data,
        "closed": False,
        "inside": format_rational(found["inside"]),
        "inside_proof": found["inside_proof"],
        "outside": format_rational(found["outside"]),
        "outside_proof": found["outside_proof"],
        "width": float(abs(found["outside"] - found["inside"])),
        "closed_form": found["closed_form"],
        "product": list(found["word"]),
    }


def _domain_end(curve: str, k: int, value: Fraction) -> dict:
    """A run reaching a grid end: it must be a domain end, where ``C^k`` is proven."""
    if value not in domain(curve):
        raise SubdivError(
            f"regularity curve {curve}: C^{k} proven at the scan end {value}, which is not a domain "
            "end; a scan end is never a range end (extend the scan)"
        )
    num = AlgebraicNumber(None, value, value)
    return {
        "kind": "domain end",
        "exact": format_rational(value),
        "decimal": num.decimal(),
        "form": "rational",
        "polynomial": None,
        "interval": [format_rational(value)] * 2,
        "closed": True,
        "inside": format_rational(value),
        "inside_proof": decide(_builder(curve), value, k)[1],
        "outside": None,
        "outside_proof": None,
        "width": None,
        "closed_form": None,
        "product": None,
    }


def exact_ranges(
    curve: str,
    csv_text: str,
    claimed: dict[int, dict] | None = None,
    tol: Fraction = Fraction(1, 10**6),
    progress=None,
) -> list[dict]:
    """The entries of ``exact_ranges.json`` for one curve (format in the module docstring).

    For every ``k`` of the curve, each maximal run of grid points where ``C^k`` is proven is
    ended exactly on both sides (:func:`subdiv.exact_ends.solve_end`: the root of
    ``rho(T_w(p)) = m^((K-k)|w|)`` nearest the run, proven on both sides); a run reaching the end
    of the grid ends at a domain end.  Without a proven closed form the end is bracketed by
    bisection within ``tol``.

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).
    csv_text : str
        The aggregated CSV of the curve (:func:`aggregate`).
    claimed : dict of int to dict, optional
        The paper's ranges from :func:`claimed_ranges`; None: no paper column.
    tol : Fraction, optional
        The bracket width of the bisection fallback; default ``1/10**6``.
    progress : callable, optional
        Called with a message after each ``k``.

    Returns
    -------
    list of dict
        The entries, by ``k`` then run.

    Raises
    ------
    SubdivError
        If the CSV has no rows, the curve is unknown, or a run reaches a scan end that is not a
        domain end.

    Examples
    --------
    >>> text = aggregate([run_chunk("alshammari", 0, 49, 49)])     # Alshammari Theorem 4: C^3 on (4/7, 1)
    >>> [(e["lower"]["exact"], e["upper"]["exact"]) for e in exact_ranges("alshammari", text) if e["k"] == 3]
    [('4/7', '1')]
    """
    spec = _spec(curve)
    claimed = claimed or {}
    rows = list(csv.DictReader(io.StringIO(csv_text)))
    values = [Fraction(r["param"]) for r in rows]
    if not values:
        raise SubdivError(f"regularity curve {curve}: no rows to bracket")
    arity = _mask(curve, values[0]).arity
    words = [tuple(int(x) for x in r["product"].split()) for r in rows]
    out = []
    for k in smoothness_orders(curve):
        flags = [_decide_row(r, k, arity) for r in rows]
        state = {
            "closed": all(r["closed"] == "true" for r in rows),
            "undecided": sum(f is None for f in flags),
        }
        runs, i = [], 0
        while i < len(flags):
            if flags[i] is True:
                j = i
                while j + 1 < len(flags) and flags[j + 1] is True:
                    j += 1
                runs.append((i, j))
                i = j + 1
            else:
                i += 1
        claim = claimed.get(k)
        paper = (
            None
            if claim is None
            else {
                "range": [format_rational(Fraction(v)) for v in claim["range"]],
                "closed": bool(claim["closed"]),
                "source": claim["source"],
            }
        )
        base = {
            "curve": curve,
            "family": spec["family"],
            "param": spec["param"],
            "k": k,
            "scan": [format_rational(v) for v in scan_interval(curve)],
            "domain": [None if d is None else format_rational(d) for d in domain(curve)],
            "points": len(rows),
            "paper": paper,
        }
        if not runs:
            out.append(
                {
                    **base,
                    "lower": None,
                    "upper": None,
                    "all_closed": state["closed"],
                    "undecided": state["undecided"],
                }
            )
            continue
        for a, b in runs:
            lower = (
                _end(curve, k, values[a], values[a - 1], (words[a], words[a - 1]), tol, state)
                if a > 0
                else _domain_end(curve, k, values[a])
            )
            upper = (
                _end(curve, k, values[b], values[b + 1], (words[b], words[b + 1]), tol, state)
                if b + 1 < len(values)
                else _domain_end(curve, k, values[b])
            )
            out.append(
                {
                    **base,
                    "lower": lower,
                    "upper": upper,
                    "all_closed": state["closed"],
                    "undecided": state["undecided"],
                }
            )
        if progress:
            progress(f"{curve}: C^{k} range ends solved ({len(runs)} run(s))")
    return out


def special_points(curve: str, csv_text: str, entries: list[dict]) -> list[Fraction]:
    """The parameters a curve's figure must contain: every rational range end and the rational
    points on both sides of every end (``inside``/``outside``), and every parameter where the
    dominant matrix changes on a ``1 x 1`` curve (``|t_i(p)| = |t_j(p)|``: the maxima of ``alpha``,
    e.g. the B-splines ``gamma = 1``, ``psi0 = 5/7`` where ``alpha = N`` resp. ``4``).  For larger
    matrices :func:`subdiv.repro.regularity_table.switch_points` gives the switches (the 4-point
    maximum ``mu = 1/11``).

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).
    csv_text : str
        Its aggregated CSV (grid rows).
    entries : list of dict
        Its entries of :func:`exact_ranges`.

    Returns
    -------
    list of Fraction
        Sorted, without duplicates; inside the scan interval.

    Examples
    --------
    >>> text = aggregate([run_chunk("a_gamma_n_N2", 0, 7, 7)])
    >>> [str(p) for p in special_points("a_gamma_n_N2", text, []) ]     # Pitolli Sect. 5: a_{1,N} = b_N
    ['1']
    """
    from ..exact_ends import affine_matrices, generic_samples

    lo, hi = scan_interval(curve)
    out = set()
    for e in entries:
        for side in ("lower", "upper"):
            end = e.get(side)
            if not end:
                continue
            for key in ("inside", "outside"):
                if end.get(key) is not None:
                    out.add(Fraction(end[key]))
            if end["form"] == "rational":
                out.add(Fraction(end["exact"]))
    rows = list(csv.DictReader(io.StringIO(csv_text)))
    values = sorted(Fraction(r["param"]) for r in rows)
    build = _builder(curve)
    step = max(1, len(values) // 12)
    samples = generic_samples(build, values[::step]) or generic_samples(build, values)
    A = None
    if samples is not None:
        K = build(samples[0]).factor_power() - 1
        A, B = affine_matrices(build, K, samples)
    if A is not None and A[0].nrows() == 1:
        lines = [
            (Fraction(int(a[0, 0].p), int(a[0, 0].q)), Fraction(int(b[0, 0].p), int(b[0, 0].q)))
            for a, b in zip(A, B)
        ]

        def dominant(p):
            vals = [a + b * p for a, b in lines]
            i = max(range(len(vals)), key=lambda j: (abs(vals[j]), -j))
            return i, 1 if vals[i] >= 0 else -1

        for p, q in zip(values, values[1:]):
            (i, si), (j, sj) = dominant(p), dominant(q)
            if (i, si) == (j, sj):
                continue
            (ai, bi), (aj, bj) = lines[i], lines[j]
            # si (ai + bi x) = sj (aj + bj x)
            den = si * bi - sj * bj
            if den != 0:
                x = (sj * aj - si * ai) / den
                if p <= x <= q:
                    out.add(x)
    return sorted(v for v in out if lo <= v <= hi)


def add_points(curve: str, csv_text: str, extra: list[Fraction]) -> str:
    """The curve's CSV with rows for the parameters ``extra`` (not yet in it) merged in parameter
    order; ``point`` renumbered ``0..n-1``.

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`).
    csv_text : str
        Its CSV (header :data:`COLUMNS`).
    extra : list of Fraction
        Parameters to add (see :func:`special_points`).

    Returns
    -------
    str
        The CSV text, deterministic.
    """
    rows = list(csv.DictReader(io.StringIO(csv_text)))
    have = {Fraction(r["param"]) for r in rows}
    for value in sorted(set(extra) - have):
        row, _, _ = evaluate(curve, value)
        rows.append(row)
    rows.sort(key=lambda r: Fraction(r["param"]))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(COLUMNS)
    for i, r in enumerate(rows):
        r["point"] = i
        writer.writerow([r[c] for c in COLUMNS])
    return buf.getvalue()


RANGE_COLUMNS = [
    "curve",
    "family",
    "param",
    "k",
    "lower_kind",
    "lower_exact",
    "lower_decimal",
    "lower_closed",
    "lower_inside",
    "lower_outside",
    "lower_proof",
    "upper_kind",
    "upper_exact",
    "upper_decimal",
    "upper_closed",
    "upper_inside",
    "upper_outside",
    "upper_proof",
    "paper_lower",
    "paper_upper",
    "paper_closed",
    "paper_source",
    "all_closed",
    "undecided",
]


def _proof_text(end: dict) -> str:
    parts = [end["inside_proof"]] + ([end["outside_proof"]] if end.get("outside_proof") else [])
    if end.get("closed_form") == "identity":
        parts.append("closed form exact for every parameter (1 x 1 matrices)")
    return "; ".join(p for p in parts if p)


def ranges_csv(entries: list[dict]) -> str:
    """The text of ``exact_ranges.csv``: one line per entry of :func:`exact_ranges`.

    Parameters
    ----------
    entries : list of dict
        The entries.

    Returns
    -------
    str
        CSV with the columns ``RANGE_COLUMNS``: per end its kind (``proven end`` / ``domain end``),
        exact value (rational or ``root of <poly> in [a, b]``), 15-digit decimal, whether it belongs
        to the range, the proven inside/outside points and the proofs; the paper's range, closedness
        and source, ``all_closed`` and ``undecided``.
    """
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(RANGE_COLUMNS)
    for e in entries:
        paper = e["paper"] or {}
        rng = paper.get("range", ["", ""])
        cells = [e["curve"], e["family"], e["param"], e["k"]]
        for side in ("lower", "upper"):
            end = e[side] or {}
            cells += [
                end.get("kind", ""),
                end.get("exact", ""),
                end.get("decimal", ""),
                "" if not end else str(end["closed"]).lower(),
                end.get("inside") or "",
                end.get("outside") or "",
                _proof_text(end) if end else "",
            ]
        cells += [
            rng[0],
            rng[1],
            "" if not paper else str(paper["closed"]).lower(),
            paper.get("source", ""),
            str(e["all_closed"]).lower(),
            e["undecided"],
        ]
        writer.writerow(cells)
    return buf.getvalue()


def plot_curve(
    curve: str, csv_text: str, entries: list[dict], figures: list, special: list | None = None
) -> None:
    """Plot ``alpha(param)`` of one curve with the integers ``k``, the claimed and the proven ranges.

    ``alpha`` is one line labelled "exact: lower = upper" where the proven bounds coincide and a
    band where they do not; the special parameters (:func:`special_points`) are grid points,
    marked.  The paper's claimed ``C^k`` ranges are drawn in red just below height ``k``, the
    proven ones (``alpha > k``) in green just above, with filled end markers where the end belongs
    to the range and open ones where it does not (``gamma = 0`` for ``k = N - 1``).  The legend is
    outside the axes, so never over the data.

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`CURVES`), named in the title.
    csv_text : str
        Its CSV with the special points (:func:`add_points`).
    entries : list of dict
        The entries of :func:`exact_ranges`.
    figures : list of str or Path
        The files to write (see :func:`subdiv.repro.common.save_all`).
    special : list of Fraction, optional
        The parameters to mark; default :func:`special_points`.
    """
    import numpy as np

    from ..plotting import new_figure, tex_label
    from .common import FAMILY_TEX, save_all

    spec = _spec(curve)
    rows = sorted(csv.DictReader(io.StringIO(csv_text)), key=lambda r: Fraction(r["param"]))
    xs = np.array([float(Fraction(r["param"])) for r in rows])
    lo = np.array([float(r["alpha_lower"]) for r in rows])
    hi = np.array([float(r["alpha_upper"]) for r in rows])
    equal = np.array([r["jsr_lower"] == r["jsr_upper"] for r in rows])
    fig, axes = new_figure(1, 1, width=9.4, height=4.2)
    ax = axes[0][0]
    if equal.all():
        ax.plot(xs, lo, color="tab:blue", linewidth=1.1, label=r"$\alpha$ (exact: lower = upper)")
    else:
        ax.fill_between(
            xs,
            lo,
            hi,
            where=~equal,
            color="tab:blue",
            alpha=0.35,
            linewidth=0,
            label=r"proven bounds of $\alpha$ (lower < upper)",
        )
        ax.plot(
            xs,
            np.where(equal, lo, np.nan),
            color="tab:blue",
            linewidth=1.1,
            label=r"$\alpha$ (exact: lower = upper)",
        )
    special = set(special_points(curve, csv_text, entries) if special is None else special)
    marks = [
        i
        for i, r in enumerate(rows)
        if Fraction(r["param"]) in special and Fraction(r["param"]).denominator < 10**6
    ]
    if marks:
        ax.plot(
            xs[marks],
            lo[marks],
            "o",
            color="tab:blue",
            markersize=3,
            label="special parameters (range ends, maxima of $\\alpha$)",
        )
    for k in smoothness_orders(curve):
        ax.axhline(k, color="grey", linewidth=0.4, linestyle=":")
    for e in sorted((e for e in entries if e["paper"]), key=lambda e: e["k"]):
        k, (a, b) = e["k"], (Fraction(v) for v in e["paper"]["range"])
        ax.hlines(k - 0.12, float(a), float(b), colors="red", linewidth=3, alpha=0.6)
        brackets = "[]" if e["paper"]["closed"] else "()"
        ax.text(
            float(a),
            k - 0.38,
            f"paper: $C^{k}$ on ${brackets[0]}{format_rational(a)}, {format_rational(b)}{brackets[1]}$",
            color="red",
            fontsize=6,
        )
    for e in entries:
        if e["lower"] is None:
            continue
        k = e["k"]
        a, b = float(e["lower"]["decimal"]), float(e["upper"]["decimal"])
        ax.hlines(k + 0.12, a, b, colors="green", linewidth=2, alpha=0.8)
        for x, end in ((a, e["lower"]), (b, e["upper"])):
            ax.plot(
                [x],
                [k + 0.12],
                "o",
                markersize=4,
                color="green",
                markerfacecolor="green" if end["closed"] else "white",
            )
    ax.plot([], [], color="red", linewidth=3, alpha=0.6, label="claimed $C^k$ range (at height $k$)")
    ax.plot(
        [],
        [],
        color="green",
        linewidth=2,
        marker="o",
        markersize=4,
        label=r"proven $C^k$ range: $\alpha > k$ (exact ends)",
    )
    ax.plot(
        [],
        [],
        "o",
        color="green",
        markerfacecolor="white",
        markersize=4,
        linestyle="none",
        label=r"open end ($\alpha = k$ there)",
    )
    fixed = ", ".join(f"${k} = {v}$" for k, v in spec["fixed"].items())
    ax.set_title(
        f"Hölder exponent of {FAMILY_TEX.get(spec['family'], spec['family'])}"
        f"{' (' + fixed + ')' if fixed else ''}: "
        r"$\alpha = K - \log_3 \rho(T_\varepsilon(d_K))$, $K$ = factor power $- 1$",
        fontsize=8,
    )
    ax.set_ylim(bottom=min(-0.6, float(np.nanmin(lo)) - 0.2))
    ax.set_xlabel(tex_label(spec["param"]))
    ax.set_ylabel(r"$\alpha$")
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.subplots_adjust(right=0.72)
    save_all(fig, figures)
