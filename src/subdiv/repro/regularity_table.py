r"""The closed-form regularity table: ``alpha(p)`` piece by piece, the exact ``C^k`` ranges, the paper's.

For a curve of :mod:`subdiv.repro.regularity_curves` the difference matrices are affine in the
parameter, ``T_eps(d_K)(p) = A_eps + p B_eps`` (:func:`subdiv.exact_ends.affine_matrices`).  On each
*piece* of the scanned parameter line one product ``T_w`` (the maximiser of the grid's JSR search,
column ``product``) and one irreducible factor of its characteristic polynomial
``det(x I - T_w(p))`` over ``Q[x, p]`` attain the JSR, so there

.. math::

    \alpha(p) = K - \frac{1}{|w|} \log_3 |t(p)|

with ``t(p)`` the root of that factor -- a polynomial in ``p`` when the factor is linear in ``x``
(every curve of both papers: ``R_A`` and ``a_{gamma,N}`` have ``1 x 1`` matrices, the 4-point scheme
(5.5) triangular and symmetric ``2 x 2`` ones), otherwise its largest root in modulus, and the factor
is printed.  Neighbouring pieces meet where ``|t_i(p)|^{|w_j|} = |t_j(p)|^{|w_i|}``, solved exactly
(:func:`subdiv.exact_ends.real_roots`); a bracket of grid points otherwise.  Grid points whose mask
has another support or factor power (``gamma = 1``, ``psi0 = 5/7``: B-splines; ``mu = +-1/3``: an
outer weight of (5.5) vanishes) are not used to find the pieces but are checked against them.

Contents

- :func:`charpoly_factors` -- the irreducible factors of ``det(x I - T_w(p))`` in ``Q[x, p]``.
- :func:`closed_form` -- one curve's table: ``{"curve", ..., "pieces": [...], "ranges": [...]}``.
- :func:`switch_points` -- the rational switches of the attaining eigenvalue (marked on the figures).
- :func:`closed_form_csv`, :func:`closed_form_md` -- ``results/regularity/closed_form.{csv,md}``.
- :func:`poly_tex`, :func:`poly_plain`, :func:`end_tex` -- TeX and text of a polynomial in ``p``, TeX of a range end.
- :data:`CSV_COLUMNS` -- the columns of ``closed_form.csv``.

Format of one piece (``closed_form.json``: a list of curves, each with ``pieces`` and ``ranges``)::

    {"from": END, "to": END, "product": [1], "product_tex": "$T_{1}$", "factor": "2*x + 15*mu - 3", "t": "(3 - 15*mu)/2" | null,
     "alpha": "2 - log_3|(15*mu - 3)/2|", "alpha_tex": "$\\alpha(\\mu) = 2 - \\log_3 ...$",
     "grid_points": 63, "exact_points": 63, "status": "JSR exact (lower = upper) at all 63 grid points"}
    END = {"exact": "1/11" | "root of ... in [a, b]" | "in [a, b]", "decimal": ..., "tex": ...,
           "form": "rational" | "algebraic" | "bracket", "interval": [a, b], "polynomial": ... | null,
           "kind": "scan end" | "switch" | "switch (bracket)"}

and of one range (from ``exact_ranges.json``)::

    {"k": 2, "range": "(1/15, 1/9)", "range_tex": "$(\\frac{1}{15}, \\frac{1}{9})$",
     "paper": "none printed ..." | "(1/7, 10/7)", "paper_tex": ..., "paper_source": ...,
     "status": "proven both sides" | "exact for every parameter" | "bracket (width ...)"}
"""

from __future__ import annotations

import csv
import io
import math
from fractions import Fraction
from typing import Any

from ..errors import SubdivError
from ..exact_ends import affine_matrices, generic_samples, real_roots
from ..rational import format_rational
from .mathml import PARAMETER_TEX
from .regularity_curves import CURVES, scan_interval

__all__ = [
    "charpoly_factors",
    "closed_form",
    "switch_points",
    "closed_form_csv",
    "closed_form_md",
    "poly_tex",
    "poly_plain",
    "end_tex",
    "CSV_COLUMNS",
]

CSV_COLUMNS = [
    "curve",
    "family",
    "param",
    "row",
    "k",
    "from",
    "to",
    "product",
    "factor",
    "formula",
    "formula_tex",
    "paper",
    "paper_source",
    "status",
]


def _fq(x: Fraction) -> Any:
    from flint import fmpq

    return fmpq(x.numerator, x.denominator)


def _fr(q: Any) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def _interpolate(xs: list[Fraction], ys: list[Fraction]) -> Any:
    """The ``fmpq_poly`` of degree ``< len(xs)`` through the points (Newton divided differences)."""
    from flint import fmpq_poly

    coef = [_fq(y) for y in ys]
    qs = [_fq(x) for x in xs]
    for j in range(1, len(qs)):
        for i in range(len(qs) - 1, j - 1, -1):
            coef[i] = (coef[i] - coef[i - 1]) / (qs[i] - qs[i - j])
    poly = fmpq_poly([coef[-1]])
    for i in range(len(qs) - 2, -1, -1):
        poly = poly * fmpq_poly([-qs[i], 1]) + coef[i]
    return poly


def charpoly_factors(A: list[Any], B: list[Any], word: tuple[int, ...], param: str = "p") -> list[Any]:
    """The irreducible factors (over Q, monic in ``x`` up to a constant) of ``det(x I - T_w(p))``,
    ``T_w = T_{w_1} ... T_{w_L}``, ``T_eps = A_eps + p B_eps``, as python-flint ``fmpq_mpoly`` in ``(x, param)``.

    The coefficient of ``x^(W-j)`` has degree ``<= j |w|`` in ``p``; it is interpolated exactly from
    ``W |w| + 1`` integer parameters.

    Examples
    --------
    >>> from flint import fmpq_mat
    >>> A = [fmpq_mat([[-1, 0], [2, 0]])]; B = [fmpq_mat([[3, 0], [-12, 18]])]   # triangular: -1 + 3p, 18p
    >>> sorted(str(f) for f in charpoly_factors(A, B, (0,), "mu"))
    ['x - 18*mu', 'x - 3*mu + 1']
    """
    from flint import fmpq, fmpq_mpoly_ctx

    width = A[0].nrows()
    degree = width * len(word)
    xs = [Fraction(j) for j in range(degree + 1)]
    table = []
    for x in xs:
        q = fmpq(x.numerator, x.denominator)
        prod = A[word[0]] + B[word[0]] * q
        for e in word[1:]:
            prod = prod * (A[e] + B[e] * q)
        coeffs = [_fr(c) for c in prod.charpoly().coeffs()]  # constant term first, monic
        table.append(coeffs)
    ctx = fmpq_mpoly_ctx.get(("x", param), "lex")
    terms: dict[tuple[int, int], Any] = {}
    for power in range(width + 1):
        poly = _interpolate(xs, [row[power] for row in table])
        for ep, c in enumerate(poly.coeffs()):
            if c != 0:
                terms[(power, ep)] = c
    full = ctx.from_dict(terms)
    return [f for f, _ in full.factor()[1]]


def _x_coefficients(factor: Any) -> dict[int, Any]:
    """``{power of x: fmpq_poly in p}`` of a bivariate factor."""
    from flint import fmpq_poly

    out: dict[int, list[Any]] = {}
    for (ex, ep), c in factor.terms():
        coeffs = out.setdefault(ex, [])
        coeffs += [0] * (ep + 1 - len(coeffs))
        coeffs[ep] = c
    return {ex: fmpq_poly(c) for ex, c in out.items()}


def _linear_root(factor: Any) -> Any | None:
    """``t(p)`` (an ``fmpq_poly``) if the factor is ``c x - b(p)`` with a constant ``c``, else None."""
    coeffs = _x_coefficients(factor)
    if max(coeffs) != 1 or coeffs[1].degree() != 0:
        return None
    lead = coeffs[1].coeffs()[0]
    return -coeffs.get(0, coeffs[1] * 0) / lead


def _spectral_radius(factor: Any, value: Fraction) -> float:
    """The largest modulus of the roots in ``x`` of the factor at ``p = value`` (ball arithmetic, float)."""
    from flint import fmpq_poly

    coeffs = _x_coefficients(factor)
    q = _fq(value)
    poly = fmpq_poly([coeffs.get(e, fmpq_poly([0]))(q) for e in range(max(coeffs) + 1)])
    if poly.degree() < 1:
        return 0.0
    return max(float(abs(r).mid()) for r, _ in poly.complex_roots())


def _integer_terms(poly: Any, var: str, times: str, power_fmt: str) -> tuple[str, int]:
    """``(numerator text, denominator)`` of a rational polynomial: integer coefficients over their common
    denominator, highest power first (the positive constant first when the leading one is negative)."""
    coeffs = [_fr(c) for c in poly.coeffs()]
    den = 1
    for c in coeffs:
        den = den * c.denominator // math.gcd(den, c.denominator)
    ints = [int(c * den) for c in coeffs]
    terms = []
    for power in range(len(ints) - 1, -1, -1):
        c = ints[power]
        if c == 0:
            continue
        mono = "" if power == 0 else var if power == 1 else power_fmt.format(var=var, power=power)
        body = str(abs(c)) if not mono else (mono if abs(c) == 1 else f"{abs(c)}{times}{mono}")
        terms.append(("-" if c < 0 else "+", body))
    if not terms:
        return "0", 1
    if len(terms) > 1 and terms[0][0] == "-" and terms[-1][0] == "+":
        terms = terms[::-1]
    return ("-" if terms[0][0] == "-" else "") + terms[0][1] + "".join(f" {s} {b}" for s, b in terms[1:]), den


def poly_tex(poly: Any, var: str) -> str:
    r"""TeX of a rational polynomial (``fmpq_poly``), as ``\frac{...}{d}`` when not integral.

    Examples
    --------
    >>> from flint import fmpq_poly
    >>> poly_tex(fmpq_poly([3, -15]) / 2, r"\mu")
    '\\frac{3 - 15\\mu}{2}'
    >>> poly_tex(fmpq_poly([0, 9]), r"\mu")
    '9\\mu'
    """
    text, den = _integer_terms(poly, var, "", "{var}^{{{power}}}")
    return text if den == 1 else f"\\frac{{{text}}}{{{den}}}"


def poly_plain(poly: Any, var: str) -> str:
    """Plain text of a rational polynomial, ``(...)/d`` when not integral.

    Examples
    --------
    >>> from flint import fmpq_poly
    >>> poly_plain(fmpq_poly([-11, 14]) / 3, "psi0")
    '(14*psi0 - 11)/3'
    >>> poly_plain(fmpq_poly([1]) / 3, "psi0")
    '1/3'
    """
    text, den = _integer_terms(poly, var, "*", "{var}^{power}")
    if den == 1:
        return text
    return f"{text}/{den}" if " " not in text else f"({text})/{den}"


def _mpoly_tex(factor: Any, var: str) -> str:
    """TeX of a bivariate factor in ``x`` and the parameter."""
    parts = []
    for (ex, ep), c in sorted(factor.terms(), key=lambda t: (-t[0][0], -t[0][1])):
        q = _fr(c)
        mono = "".join(
            s
            for s in (
                "" if ex == 0 else "x" if ex == 1 else f"x^{{{ex}}}",
                "" if ep == 0 else var if ep == 1 else f"{var}^{{{ep}}}",
            )
        )
        mag = abs(q)
        coef = (
            ""
            if mag == 1 and mono
            else (
                format_rational(mag)
                if mag.denominator == 1
                else f"\\frac{{{mag.numerator}}}{{{mag.denominator}}}"
            )
        )
        parts.append(("-" if q < 0 else "+", coef + mono))
    text = ("-" if parts[0][0] == "-" else "") + parts[0][1]
    return text + "".join(f" {s} {b}" for s, b in parts[1:])


def _frac_tex(value: Fraction) -> str:
    if value.denominator == 1:
        return str(value.numerator)
    sign = "-" if value < 0 else ""
    return f"{sign}\\frac{{{abs(value.numerator)}}}{{{value.denominator}}}"


def end_tex(end: dict | None) -> str:
    r"""TeX (no ``$``) of an end of ``exact_ranges.json`` or of a piece: a fraction, ``\text{root of } P``
    with its isolating interval, or a bracket.

    Examples
    --------
    >>> end_tex({"form": "rational", "exact": "-8/7"})
    '-\\frac{8}{7}'
    >>> end_tex({"form": "bracket", "exact": "in [1/3, 1/2]", "interval": ["1/3", "1/2"]})
    '\\in [\\frac{1}{3}, \\frac{1}{2}]'
    """
    if end is None:
        return ""
    if end["form"] == "rational":
        return _frac_tex(Fraction(end["exact"]))
    lo, hi = (_frac_tex(Fraction(v)) for v in end["interval"])
    if end["form"] == "bracket":
        return f"\\in [{lo}, {hi}]"
    body, _, rest = end["exact"].partition(" in [")
    poly = body.removeprefix("root of ")
    a, b = rest.rstrip("]").split(", ")
    return f"\\text{{root of }} {poly.replace('*', '')} \\text{{ in }} [{a}, {b}]"


def _range_text(entry: dict) -> tuple[str, str]:
    """An entry's range as plain text and TeX (no ``$``), brackets closed where the end belongs to it."""
    lo, hi = entry["lower"], entry["upper"]
    if lo is None:
        return "none on the scan", r"\emptyset"
    left, right = ("[" if lo["closed"] else "("), ("]" if hi["closed"] else ")")
    return f"{left}{lo['exact']}, {hi['exact']}{right}", f"{left}{end_tex(lo)}, {end_tex(hi)}{right}"


def _range_status(entry: dict) -> str:
    ends = [entry["lower"], entry["upper"]]
    if ends[0] is None:
        return "C^k excluded or undecided at every grid point"
    forms = {e["form"] for e in ends}
    if "bracket" in forms:
        width = max(e["width"] or 0 for e in ends if e["form"] == "bracket")
        return f"bracket (width <= {width:.1e}), both sides proven"
    proven = [e for e in ends if e["kind"] == "proven end"]
    if proven and all(e.get("closed_form") == "identity" for e in proven):
        return "exact, proven both sides (closed form exact for every parameter)"
    return "exact, proven both sides"


def _paper_cells(entry: dict, spec: dict) -> tuple[str, str, str]:
    paper = entry.get("paper")
    if not paper:
        return "none printed", r"\text{none printed}", spec.get("unclaimed", {}).get(entry["k"], "")
    a, b = paper["range"]
    left, right = ("[", "]") if paper["closed"] else ("(", ")")
    tex = f"{left}{_frac_tex(Fraction(a))}, {_frac_tex(Fraction(b))}{right}"
    return f"{left}{a}, {b}{right}", tex, paper["source"]


def _generic(curve: str, rows: list[dict]) -> tuple[Any, int, list[Any], list[Any], tuple]:
    from .regularity_curves import _builder

    build = _builder(curve)
    values = [Fraction(r["param"]) for r in rows]
    step = max(1, len(values) // 12)
    samples = generic_samples(build, values[::step]) or generic_samples(build, values)
    if samples is None:
        raise SubdivError(f"regularity curve {curve}: no three grid points share a support")
    K = build(samples[0]).factor_power() - 1
    A, B = affine_matrices(build, K, samples)
    return build, K, A, B, build(samples[0]).support


def _switch(prev: dict, nxt: dict, lo: Fraction, hi: Fraction, var: str) -> dict:
    """Where the attaining factor changes between the grid points ``lo < hi``."""
    from ..exact_ends import AlgebraicNumber

    t1, t2 = prev["t_poly"], nxt["t_poly"]
    if t1 is not None and t2 is not None:
        l1, l2 = len(prev["product"]), len(nxt["product"])
        equation = t1 ** (2 * l2) - t2 ** (2 * l1)
        if not equation.is_zero():
            roots = real_roots(equation, lo, hi)
            if len(roots) == 1:
                num = roots[0]
                data = num.as_dict(var)
                return {**data, "kind": "switch", "tex": end_tex(data)}
    mid = AlgebraicNumber(None, (lo + hi) / 2, (lo + hi) / 2)
    data = {
        "exact": f"in [{format_rational(lo)}, {format_rational(hi)}]",
        "decimal": mid.decimal(),
        "form": "bracket",
        "interval": [format_rational(lo), format_rational(hi)],
        "polynomial": None,
    }
    return {**data, "kind": "switch (bracket)", "tex": end_tex(data)}


def _scan_end(value: Fraction) -> dict:
    from ..exact_ends import AlgebraicNumber

    data = {
        "exact": format_rational(value),
        "decimal": AlgebraicNumber(None, value, value).decimal(),
        "form": "rational",
        "interval": [format_rational(value)] * 2,
        "polynomial": None,
    }
    return {**data, "kind": "scan end", "tex": end_tex(data)}


def _alpha_texts(K: int, word: tuple[int, ...], t_poly: Any, factor: Any, param: str) -> tuple[str, str]:
    """``alpha(p)`` of a piece as plain text and as TeX ``$...$``."""
    var = PARAMETER_TEX.get(param, param)
    scale = "" if len(word) == 1 else f"\\frac{{1}}{{{len(word)}}}"
    scale_text = "" if len(word) == 1 else f"(1/{len(word)}) "
    if t_poly is not None:
        text = f"{K} - {scale_text}log_3|{poly_plain(t_poly, param)}|"
        tex = f"$\\alpha({var}) = {K} - {scale}\\log_3 \\left|{poly_tex(t_poly, var)}\\right|$"
        return text, tex
    text = f"{K} - {scale_text}log_3 rho, rho the largest |root| in x of {factor}"
    tex = (
        f"$\\alpha({var}) = {K} - {scale}\\log_3 \\rho({var})$, $\\rho({var})$ the largest modulus of a root "
        f"of ${_mpoly_tex(factor, var)}$"
    )
    return text, tex


def _candidates(
    curve: str, rows: list[dict], build: Any, support: Any, K: int, A: list[Any], B: list[Any], param: str
) -> list[dict]:
    """The attaining factors: of every single matrix and of every product the grid's JSR search chose
    (generic grid points), deduplicated, in order of first appearance."""
    words = [(i,) for i in range(len(A))]
    for r in rows:
        if not r["product"] or int(r["k_used"]) != K:
            continue
        word = tuple(int(x) for x in r["product"].split())
        # the mask is built (the costly test) only for a product not seen yet
        if word not in words and build(Fraction(r["param"])).support == support:
            words.append(word)
    out, seen = [], set()
    for word in words:
        for factor in charpoly_factors(A, B, word, param):
            t_poly = _linear_root(factor)
            key = (len(word), str(factor) if t_poly is None else str(t_poly * t_poly))  # |t| identifies it
            if key in seen:
                continue
            seen.add(key)
            out.append({"product": list(word), "factor_obj": factor, "t_poly": t_poly})
    return out


def _radius(c: dict, value: Fraction) -> float:
    if c["t_poly"] is not None:
        return float(abs(_fr(c["t_poly"](_fq(value))))) ** (1 / len(c["product"]))
    return _spectral_radius(c["factor_obj"], value) ** (1 / len(c["product"]))


def _exact_abs_power(c: dict, value: Fraction, power: int) -> Fraction:
    """``|t(value)|^power`` exactly (a linear factor)."""
    return abs(_fr(c["t_poly"](_fq(value)))) ** power


def _envelope(
    candidates: list[dict], lo: Fraction, hi: Fraction, param: str
) -> tuple[list[dict], list[dict]]:
    """Pieces of ``max_c |t_c(p)|^(1/|w_c|)`` on ``[lo, hi]``, exactly: the breakpoints are the real roots of
    ``t_i^(2|w_j|) - t_j^(2|w_i|)``; between two of them the maximiser is decided at the midpoint with
    exact rationals (``|t_i|^(|w_j|)`` against ``|t_j|^(|w_i|)``)."""
    roots = []
    for i, a in enumerate(candidates):
        for b in candidates[i + 1 :]:
            la, lb = len(a["product"]), len(b["product"])
            equation = a["t_poly"] ** (2 * lb) - b["t_poly"] ** (2 * la)
            if not equation.is_zero():
                roots += [
                    r for r in real_roots(equation, lo, hi) if (r.rational is None or lo < r.rational < hi)
                ]
    uniq: list[Any] = []
    for r in sorted(roots):
        if uniq and str(uniq[-1].poly) == str(r.poly) and uniq[-1].lo <= r.hi and r.lo <= uniq[-1].hi:
            continue  # the same number from another pair
        uniq.append(r)
    span = 1
    for c in candidates:
        span = span * len(c["product"]) // math.gcd(span, len(c["product"]))

    def best(value: Fraction) -> int:
        vals = [_exact_abs_power(c, value, span // len(c["product"])) for c in candidates]
        top = max(vals)
        return vals.index(top)

    bounds = [_scan_end(lo)] + [{**r.as_dict(param), "kind": "switch"} for r in uniq] + [_scan_end(hi)]
    for b in bounds[1:-1]:
        b["tex"] = end_tex(b)
    owners = []
    for i in range(len(uniq) + 1):
        a = lo if i == 0 else _just_right(uniq[i - 1])
        b = hi if i == len(uniq) else uniq[i].narrowed(Fraction(1, 10**30)).lo
        owners.append(best((a + b) / 2))
    pieces, ends = [], [bounds[0]]
    for i, owner in enumerate(owners):
        if pieces and pieces[-1] is candidates[owner]:
            ends[-1] = bounds[i + 1]
            continue
        pieces.append(candidates[owner])
        ends.append(bounds[i + 1])
    return pieces, ends


def _just_right(root: Any) -> Fraction:
    """A rational just right of an algebraic number (its isolating interval's right end, narrowed)."""
    return root.rational if root.rational is not None else root.narrowed(Fraction(1, 10**30)).hi


def _grid_pieces(
    candidates: list[dict],
    rows: list[dict],
    build: Any,
    support: Any,
    K: int,
    lo: Fraction,
    hi: Fraction,
    param: str,
) -> tuple[list[dict], list[dict]]:
    """Pieces from the grid (a factor of degree >= 2 in ``x``): the maximiser per generic grid point, a
    tie kept with the current piece; switches solved where both factors are linear, else bracketed."""
    pieces: list[dict] = []
    spans: list[list[Fraction]] = []
    values = [
        Fraction(r["param"])
        for r in rows
        if int(r["k_used"]) == K and build(Fraction(r["param"])).support == support
    ]
    radii_at = [[_radius(c, value) for c in candidates] for value in values]
    for i, (value, radii) in enumerate(zip(values, radii_at)):
        top = max(radii)
        tied = [j for j, r in enumerate(radii) if r >= top * (1 - 1e-12)]
        if pieces and candidates.index(pieces[-1]) in tied:
            spans[-1][1] = value
            continue
        # a tie starts the piece that is largest at the next grid point
        after = radii_at[i + 1] if i + 1 < len(values) else radii
        pieces.append(candidates[max(tied, key=lambda j: (after[j], -j))])
        spans.append([value, value])
    ends = (
        [_scan_end(lo)]
        + [_switch(a, b, sa[1], sb[0], param) for a, b, sa, sb in zip(pieces, pieces[1:], spans, spans[1:])]
        + [_scan_end(hi)]
    )
    return pieces, ends


def _scan(curve: str, entries: list[dict]) -> tuple[Fraction, Fraction]:
    """The scan interval of a curve: the one its entries of ``exact_ranges.json`` record (the exact JSR
    decisions of :func:`subdiv.repro.regularity_curves.scan_interval` made once, by that job), else
    computed; entries that disagree are an error."""
    scans = {tuple(e["scan"]) for e in entries}
    if not scans:
        return scan_interval(curve)
    if len(scans) > 1:
        raise SubdivError(f"regularity curve {curve}: its entries record different scans {sorted(scans)}")
    ((lo, hi),) = scans
    return Fraction(lo), Fraction(hi)


def closed_form(curve: str, csv_text: str, entries: list[dict]) -> dict:
    """One curve's closed-form table: the pieces of ``alpha(p)`` and the exact ``C^k`` ranges.

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`subdiv.repro.regularity_curves.CURVES`).
    csv_text : str
        Its CSV (grid rows with the special points, :func:`subdiv.repro.regularity_curves.add_points`).
    entries : list of dict
        Its entries of ``exact_ranges.json`` (:func:`subdiv.repro.regularity_curves.exact_ranges`);
        their ``scan`` is the scan interval (computed when there are none).

    Returns
    -------
    dict
        ``{"curve", "family", "param", "K", "scan", "pieces": [...], "ranges": [...], "checked": n}``
        (format in the module docstring); ``checked``: grid points where the closed form lies within
        the proven bounds of ``alpha`` (all of them, else :class:`SubdivError`).

    Raises
    ------
    SubdivError
        If the closed form leaves the proven bounds at a grid point.

    Examples
    --------
    >>> from subdiv.repro.regularity_curves import aggregate, exact_ranges, run_chunk
    >>> text = aggregate([run_chunk("alshammari", 0, 25, 25)])     # Alshammari Theorem 4 family
    >>> table = closed_form("alshammari", text, exact_ranges("alshammari", text))
    >>> [(p["from"]["exact"], p["to"]["exact"], p["alpha"]) for p in table["pieces"]]
    [('-5', '5/7', '3 - log_3|(11 - 14*psi0)/3|'), ('5/7', '1', '3 - log_3|(7*psi0 - 4)/3|'), ('1', '7', '3 - log_3|(11 - 14*psi0)/3|')]
    """
    spec = CURVES[curve]
    param = spec["param"]
    rows = sorted(csv.DictReader(io.StringIO(csv_text)), key=lambda r: Fraction(r["param"]))
    build, K, A, B, support = _generic(curve, rows)
    candidates = _candidates(curve, rows, build, support, K, A, B, param)
    lo, hi = _scan(curve, entries)
    if all(c["t_poly"] is not None for c in candidates):
        pieces, ends = _envelope(candidates, lo, hi, param)
    else:
        pieces, ends = _grid_pieces(candidates, rows, build, support, K, lo, hi, param)
    values = [Fraction(r["param"]) for r in rows]
    out_pieces = []
    for i, p in enumerate(pieces):
        text, tex = _alpha_texts(K, tuple(p["product"]), p["t_poly"], p["factor_obj"], param)
        start, stop = Fraction(ends[i]["interval"][0]), Fraction(ends[i + 1]["interval"][1])
        inside = [r for r, value in zip(rows, values) if start <= value <= stop]
        exact = sum(r["jsr_lower"] == r["jsr_upper"] for r in inside)
        status = (
            f"JSR exact (lower = upper) at all {len(inside)} grid points"
            if exact == len(inside)
            else f"JSR exact (lower = upper) at {exact} of {len(inside)} grid points, "
            "the formula within the proven bounds at all"
        )
        out_pieces.append(
            {
                "from": ends[i],
                "to": ends[i + 1],
                "product": p["product"],
                "product_tex": "$" + " ".join(f"T_{{{e}}}" for e in p["product"]) + "$",
                "factor": str(p["factor_obj"]),
                "t": None if p["t_poly"] is None else poly_plain(p["t_poly"], param),
                "alpha": text,
                "alpha_tex": tex,
                "grid_points": len(inside),
                "exact_points": exact,
                "status": status,
            }
        )
    checked = _check_rows(curve, rows, K, pieces, ends)
    ranges = []
    for e in entries:
        rng, rng_tex = _range_text(e)
        paper, paper_tex, source = _paper_cells(e, spec)
        ranges.append(
            {
                "k": e["k"],
                "range": rng,
                "range_tex": f"${rng_tex}$",
                "paper": paper,
                "paper_tex": f"${paper_tex}$",
                "paper_source": source,
                "status": _range_status(e),
            }
        )
    return {
        "curve": curve,
        "family": spec["family"],
        "param": param,
        "K": K,
        "scan": [format_rational(lo), format_rational(hi)],
        "pieces": out_pieces,
        "ranges": ranges,
        "checked": checked,
    }


def switch_points(curve: str, csv_text: str) -> list[Fraction]:
    """The rational parameters where the attaining eigenvalue of the closed form changes (the maxima
    of ``alpha`` and its kinks), for the figure's grid; empty when a factor is not linear in ``x``.

    Parameters
    ----------
    curve : str
        The curve (a key of :data:`subdiv.repro.regularity_curves.CURVES`).
    csv_text : str
        Its grid CSV (:func:`subdiv.repro.regularity_curves.aggregate`).

    Returns
    -------
    list of Fraction
        Sorted, inside the scan.

    Examples
    --------
    >>> from subdiv.repro.regularity_curves import COLUMNS, add_points
    >>> text = add_points("four_point", ",".join(COLUMNS) + "\\n", [Fraction(i, 5) for i in range(-5, 6)])
    >>> switch_points("four_point", text)          # Pitolli (5.5): |3 - 15 mu|/2 = 9|mu|, alpha largest
    [Fraction(1, 11)]
    """
    param = CURVES[curve]["param"]
    rows = sorted(csv.DictReader(io.StringIO(csv_text)), key=lambda r: Fraction(r["param"]))
    build, K, A, B, support = _generic(curve, rows)
    candidates = _candidates(curve, rows, build, support, K, A, B, param)
    if not all(c["t_poly"] is not None for c in candidates):
        return []
    _, ends = _envelope(candidates, *scan_interval(curve), param)
    return [Fraction(e["exact"]) for e in ends[1:-1] if e["form"] == "rational"]


def _alpha_of(K: int, piece: dict, value: Fraction) -> float:
    if piece["t_poly"] is not None:
        t = abs(_fr(piece["t_poly"](_fq(value))))
        return math.inf if t == 0 else K - math.log(float(t), 3) / len(piece["product"])
    rho = _spectral_radius(piece["factor_obj"], value)
    return math.inf if rho == 0 else K - math.log(rho, 3) / len(piece["product"])


def _check_rows(curve: str, rows: list[dict], K: int, pieces: list[dict], ends: list[dict]) -> int:
    """Every grid point against the closed form: the maximum over the pieces' formulas (the JSR is at
    least each attaining eigenvalue) must lie within the row's proven ``alpha`` bounds (``1e-9``)."""
    checked = 0
    for r in rows:
        value = Fraction(r["param"])
        alpha = min(_alpha_of(K, p, value) for p in pieces)
        lo, hi = float(r["alpha_lower"]), float(r["alpha_upper"])
        if not lo - 1e-9 <= alpha <= hi + 1e-9:
            raise SubdivError(
                f"regularity curve {curve}: the closed form gives alpha = {alpha!r} at "
                f"{r['param']}, outside the proven [{lo!r}, {hi!r}]"
            )
        checked += 1
    return checked


def closed_form_csv(tables: list[dict]) -> str:
    """The text of ``closed_form.csv``: per curve one ``alpha`` row per piece, then one ``C^k`` row per range.

    Parameters
    ----------
    tables : list of dict
        The tables of :func:`closed_form`, in curve order.

    Returns
    -------
    str
        CSV with :data:`CSV_COLUMNS`.
    """
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for t in tables:
        for p in t["pieces"]:
            writer.writerow(
                [
                    t["curve"],
                    t["family"],
                    t["param"],
                    "alpha",
                    "",
                    p["from"]["exact"],
                    p["to"]["exact"],
                    " ".join(map(str, p["product"])),
                    p["factor"],
                    p["alpha"],
                    p["alpha_tex"],
                    "",
                    "",
                    p["status"],
                ]
            )
        for g in t["ranges"]:
            writer.writerow(
                [
                    t["curve"],
                    t["family"],
                    t["param"],
                    "C^k",
                    g["k"],
                    "",
                    "",
                    "",
                    "",
                    g["range"],
                    g["range_tex"],
                    g["paper"],
                    g["paper_source"],
                    g["status"],
                ]
            )
    return buf.getvalue()


def _cell(text: str) -> str:
    r"""A Markdown table cell: ``|`` escaped (``\left|`` of a formula included)."""
    return text.replace("|", "\\|")


def closed_form_md(tables: list[dict]) -> str:
    """The text of ``closed_form.md``: per curve a table of the pieces of ``alpha`` and one of the ranges.

    Parameters
    ----------
    tables : list of dict
        The tables of :func:`closed_form`.

    Returns
    -------
    str
        Markdown with TeX ``$...$`` formulas.
    """
    lines = [
        "# Closed-form Hölder regularity",
        "",
        r"$\alpha(p) = K - \frac{1}{|w|} \log_3 |t(p)|$ on each piece, $t(p)$ the eigenvalue of the product "
        r"$T_w(p)$ of the difference matrices that attains the joint spectral radius; the exact $C^k$ ranges "
        "beside the paper's (sufficient) ranges.",
        "",
    ]
    for t in tables:
        var = PARAMETER_TEX.get(t["param"], t["param"])
        scan_tex = [_frac_tex(Fraction(v)) for v in t["scan"]]
        lines += [
            f"## {t['curve']} (`{t['family']}`, ${var} \\in [{scan_tex[0]}, {scan_tex[1]}]$, $K = {t['K']}$)",
            "",
            f"| piece | product | $\\alpha({var})$ | status |",
            "|---|---|---|---|",
        ]
        for p in t["pieces"]:
            lines.append(
                f"| ${var} \\in [{p['from']['tex']}, {p['to']['tex']}]$ | {p['product_tex']} | "
                f"{_cell(p['alpha_tex'])} | {p['status']} |"
            )
        lines += ["", "| k | exact $C^k$ range | paper | status |", "|---|---|---|---|"]
        for g in t["ranges"]:
            paper = g["paper_tex"] + (f" ({g['paper_source']})" if g["paper_source"] else "")
            lines.append(f"| {g['k']} | {g['range_tex']} | {_cell(paper)} | {g['status']} |")
        lines.append("")
    return "\n".join(lines)
