"""The maximum error of a subdivision limit on an interval, found adaptively, with proven bounds.

For data ``lam_n = g(x0 + n h)`` sampled from a function ``g``, the limit is
``f(t) = sum_n lam_n phi_a(t - n)`` (Pitolli (2.7)) in the level-0 index variable ``t``; the point
``t`` corresponds to ``x(t) = x0 + h (t - tau)`` with ``tau = a'(1)/(m(m-1))`` the centre of
``phi_a`` (``tau = 0`` for masks centred on 0, such as Alshammari's ``R_A``).
:func:`max_limit_error` returns ``sup |f - g|`` over an interval ``[xa, xb]``, enclosed from both
sides:

- :func:`lebesgue_bound` -- a proven upper bound on ``Lambda_a = sup_s sum_n |phi_a(s - n)|``.
- :func:`max_limit_error` -- the adaptive search; returns a :class:`SupremumResult`.
- :class:`SampledFunction`, :func:`power_function`, :func:`x4_cos` -- ``g`` with ball
  enclosures of ``g`` and its derivatives (python-flint ``arb``), and exact rational values when
  ``g`` has them.
- :func:`shared_digits`, :func:`significant_digits` -- the digits two ends share; a value to ``n``
  significant digits.

**Lower end (always proven).**  Limit values at the level-``K`` points ``t = i/m^K`` are computed
exactly: ``f(i/m^K) = sum_n (S_a^K lam)_n phi_a(i - n)`` with ``phi_a`` at the integers the exact
eigenvector, ``S_a^K lam`` refined in exact integer arithmetic *locally* (a window of constant
width around each candidate cell).  Data that are not rational (``x^4 cos x``) are rounded once to
``P``-bit fixed point, with the rounding error ``delta`` enclosed; ``g`` at the points is an
``arb`` ball.  Every ``|f - g|`` at a point is an enclosure, so the maximum of their lower ends is
``<= sup |f - g|``: the lower end is proven and never decreases with more levels.

**Upper end (proven when the cells close).**  Let ``d`` be the generation degree (Strang-Fix:
``d = min(3, factor power - 1)``), so that ``sum_n P(n) phi_a(s - n) = Q(s) := sum_k mu_k P^(k)(s)/k!``
exactly for every polynomial ``P`` of degree ``<= d``, with ``mu_k = sum_i (-i)^k phi_a(i)``.  On a
cell ``C = [j, j + 1]`` of level ``K`` (in level-``K`` index units ``s``), with ``v = S_a^K lam~``:

``sup_C |f~ - g| <= sup_(|u| <= 1/2) |T(u)| + (h m^-K)^(d+1) sup_C |g^(d+1)| / (2^(d+1) (d+1)!) + Lambda_a r``

where ``P`` is the least-squares polynomial of degree ``d`` through the window values ``v_n``
(``n`` with ``phi_a(s - n) != 0`` on ``C``), ``r = max_n |v_n - P(n)|``, ``f~ - Q`` is the limit of
``v - P`` and so bounded by ``Lambda_a r``, and ``T`` is the degree-``d`` Taylor polynomial of
``Q(s) - g(x(s))`` at the cell centre (``arb`` coefficients; its supremum is bounded on 8 pieces by
the mean-value form).  ``Lambda_a`` is the proven bound of :func:`lebesgue_bound`.  The sum rules give ``d >= 0``, so
this bound applies to every cell of every convergent mask.  The upper end is *reported* only when
``f`` is certified ``C^1`` (the divided-difference scheme ``d1`` has a proven Lebesgue bound); the cell
bounds prune cells in either case.  Finally ``|f - f~| <= delta Lambda_a``
for rounded data.  The upper end is the maximum of these cell bounds over all leaf cells that meet
``[xa, xb]``; a cell whose bound is below the lower end cannot hold the maximum and is dropped.

**Proven or converged.**  Cells are refined level by level, the candidates first (every cell
whose point values lie within ``margin`` of the current maximum), then the cells with the largest
bounds, at most ``max_cells`` a level.  A digit is reported as *proven* only when the lower and
the upper end round to it alike.  When the upper end does not close within the budget, the
result says *converged over levels K..K+j*: the lower end's reported digits did not change over
those levels of local refinement (evidence, not a proof).

:func:`lebesgue_bound` uses: ``Lambda_a <= ||S_a^K||_inf + N kappa sigma/(1 - mu) ||Delta S_a^K delta||_inf``
where ``Phi^K`` is the piecewise-linear interpolant of ``S_a^K delta`` (whose ``sum_n |Phi^K(. - n)|``
has maximum ``||S_a^K||_inf``, attained at the nodes), ``kappa = max_i sum |gamma_i|`` writes one
refinement step minus linear interpolation as a combination of first differences,
``mu = ||S_d^L||_inf < 1`` for the difference mask ``d = a/(1+z+...)`` (contractivity, Pitolli
Sect. 2), ``sigma = sum_(l<L) ||S_d^l||_inf``, and ``N`` bounds how many ``n`` give non-zero terms.

**Cost.**  Everything that depends on the mask alone (``phi_a`` at the integers, ``Lambda_a``, the
least-squares and Taylor functionals) is computed once per mask and cached.  At each level the
exact integer work of all cells (limit values at the nodes, residuals ``r``, Taylor coefficients of
``Q``) is one ``fmpz_mat`` product of the cells' windows with a fixed integer matrix; ``g`` is
enclosed once per node (a node of level ``K`` is node ``m i`` of level ``K + 1``, and is reused).
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Callable, Protocol, TypeVar

import flint
from flint import arb, fmpq, fmpz, fmpz_mat, fmpz_poly

from .errors import SubdivError
from .limit import basic_limit_at_integers
from .mask import Mask
from .rational import over_common_denominator
from .smoothness import power_norm

__all__ = [
    "SampledFunction",
    "power_function",
    "x4_cos",
    "lebesgue_bound",
    "SupremumResult",
    "max_limit_error",
    "shared_digits",
    "significant_digits",
]

#: An exact rational: Python's ``Fraction`` or python-flint's ``fmpq`` (the search uses ``fmpq``).
_Q = TypeVar("_Q", Fraction, fmpq)
#: A real number whose significant digits can be compared (:func:`shared_digits`).
Real = arb | float | Fraction


class ExactFunction(Protocol):
    """``g(x)`` exactly at an exact rational ``x``, of the same type (``Fraction`` or ``fmpq``)."""

    def __call__(self, x: _Q, /) -> _Q: ...


#: ``derivatives(x, order)``: balls ``[g(x), g'(x), ..., g^(order)(x)]``.
Derivatives = Callable[[arb, int], list[arb]]


# ----------------------------------------------------------------------------------------
# functions with enclosures
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SampledFunction:
    """A function ``g`` given by ball enclosures of its derivatives on ``arb`` arguments.

    ``derivatives(x, order)`` returns ``[g(x), g'(x), ..., g^(order)(x)]`` as balls (for a ball
    ``x`` they enclose the values on the whole ball); ``exact`` (optional) returns ``g(x)``
    exactly for rational ``x`` (then data and the error at the points are exact); ``derivative``
    (optional) returns the single ball ``g^(k)(x)``, equal to ``derivatives(x, k)[k]`` but
    without computing the lower orders.
    """

    name: str
    derivatives: Derivatives
    exact: ExactFunction | None = None
    derivative: Callable[[arb, int], arb] | None = None

    def ball(self, x: arb) -> arb:
        """Enclosure of ``g`` on the ball ``x``."""
        return self.nth_derivative_ball(x, 0)

    def derivative_ball(self, x: arb) -> arb:
        """Enclosure of ``g'`` on the ball ``x``."""
        return self.nth_derivative_ball(x, 1)

    def nth_derivative_ball(self, x: arb, k: int) -> arb:
        """Enclosure of ``g^(k)`` on the ball ``x``."""
        if self.derivative is not None:
            return self.derivative(x, k)
        return self.derivatives(x, k)[k]


def _powers(x: arb, p: int) -> list[arb]:
    """``[1, x, ..., x^p]`` by repeated multiplication (``arb ** int`` goes through the real
    power: NaN for ``x < 0``)."""
    out = [arb(1)]
    for _ in range(p):
        out.append(out[-1] * x)
    return out


def _power_derivatives(p: int, x: arb, order: int) -> list[arb]:
    """``[(x^p)^(k) for k = 0..order]``."""
    pw = _powers(x, p)
    return [arb(0) if k > p else math.perm(p, k) * pw[p - k] for k in range(order + 1)]


def power_function(p: int) -> SampledFunction:
    """``g(x) = x^p`` (exact at rational points).

    Examples
    --------
    >>> g = power_function(4)
    >>> g.exact(Fraction(1, 3)), g.name, [float(v) for v in g.derivatives(flint.arb(1), 5)]
    (Fraction(1, 81), 'x^4', [1.0, 4.0, 12.0, 24.0, 24.0, 0.0])
    """
    if p < 0:
        raise SubdivError(f"power {p} must be >= 0")

    def exact(x: _Q) -> _Q:
        return x**p

    def derivatives(x: arb, order: int) -> list[arb]:
        return _power_derivatives(p, x, order)

    def derivative(x: arb, k: int) -> arb:
        return arb(0) if k > p else math.perm(p, k) * _powers(x, p - k)[-1]

    return SampledFunction(name=f"x^{p}", derivatives=derivatives, exact=exact, derivative=derivative)


def _leibniz_x4_cos(k: int, powers: list[arb], cos_d: list[arb]) -> arb:
    # (x^4 cos x)^(k) = sum_i C(k, i) (x^4)^(i) cos^(k-i)(x), cos^(l) = cos, -sin, -cos, sin
    total = arb(0)
    for i in range(min(k, 4) + 1):
        total = total + math.comb(k, i) * powers[i] * cos_d[(k - i) % 4]
    return total


def _x4_cos_derivatives(x: arb, order: int) -> list[arb]:
    s, c = x.sin(), x.cos()
    cos_d = [c, -s, -c, s]
    powers = _power_derivatives(4, x, order)
    return [_leibniz_x4_cos(k, powers, cos_d) for k in range(order + 1)]


def _x4_cos_derivative(x: arb, k: int) -> arb:
    c = x.cos()
    s = x.sin() if k > 0 else c  # g itself needs only cos
    return _leibniz_x4_cos(k, _power_derivatives(4, x, min(k, 4)), [c, -s, -c, s])


def x4_cos() -> SampledFunction:
    """``g(x) = x^4 cos x`` (Alshammari Example 1, ``g_2``), enclosed in ``arb`` balls.

    Examples
    --------
    >>> g = x4_cos()
    >>> g.ball(flint.arb(0)).is_zero(), g.exact is None, float(g.derivatives(flint.arb(0), 4)[4])
    (True, True, 24.0)
    """
    return SampledFunction(name="x^4 cos x", derivatives=_x4_cos_derivatives, derivative=_x4_cos_derivative)


def _arb(q: Fraction) -> arb:
    return arb(_fmpq(q))


def _fmpq(q: Fraction) -> fmpq:
    return fmpq(q.numerator, q.denominator)


def _fraction(q: fmpq) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def _dyadic(point: arb) -> fmpq:
    """The exact ``fmpq`` value of an ``arb`` of radius 0 (a midpoint or an end)."""
    man, exp = (int(v) for v in point.mid().man_exp())
    return fmpq(man << exp) if exp >= 0 else fmpq(man, 1 << -exp)


def _fmpq_upper(x: arb) -> fmpq:
    """An ``fmpq >= |every point of the ball|``."""
    return _dyadic(x.abs_upper())


def _fmpq_lower(x: arb) -> fmpq:
    """An ``fmpq <= |every point of the ball|`` (0 if the ball contains 0)."""
    return _dyadic(x.abs_lower())


def _lcm(values: list[int]) -> int:
    out = 1
    for v in values:
        out = out * v // math.gcd(out, v)
    return out


# ----------------------------------------------------------------------------------------
# a proven bound on the Lebesgue constant of phi_a
# ----------------------------------------------------------------------------------------
def _int_form(mask: Mask) -> tuple[list[int], int]:
    return over_common_denominator(mask.coefficients)


def _kappa(mask: Mask) -> Fraction:
    """``max_i sum_beta |gamma_beta|`` with ``(S u)_i - interp(u)_i = sum gamma_beta (Delta u)_beta``."""
    m = mask.arity
    tau = mask.moment_centre()
    lo, hi = mask.support
    best = Fraction(0)
    for i in range(m):  # one period of output indices; others are shifts
        weights: dict[int, Fraction] = {}
        for beta in range(-(hi // m) - 2, (-lo) // m + 3):
            c = mask.symbol.coefficient(i - m * beta)
            if c:
                weights[beta] = weights.get(beta, Fraction(0)) + c
        pos = (i + tau) / m - tau  # position of u^(r+1)_i in level-r index units
        b0 = math.floor(pos)
        theta = pos - b0
        weights[b0] = weights.get(b0, Fraction(0)) - (1 - theta)
        weights[b0 + 1] = weights.get(b0 + 1, Fraction(0)) - theta
        if sum(weights.values()) != 0:
            raise SubdivError("mask breaks the sum rules: refinement does not reproduce constants")
        acc, total = Fraction(0), Fraction(0)
        for beta in range(min(weights), max(weights) + 1):
            # gamma_beta = -sum_(beta' < beta) w_beta'
            total += abs(acc)
            acc -= weights.get(beta, Fraction(0))
        best = max(best, total)
    return best


def lebesgue_bound(mask: Mask, *, level: int = 4, max_L: int = 8) -> Fraction:
    """A proven upper bound on ``Lambda_a = sup_s sum_n |phi_a(s - n)|`` (exact rational).

    Raises :class:`SubdivError` when the difference scheme is not certified contractive with
    ``L <= max_L`` (then ``phi_a`` is not certified continuous and no bound is given).

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> b = lebesgue_bound(bspline(3))        # B-splines: Lambda = 1 (positive partition of unity)
    >>> 1 <= b < Fraction(11, 10)
    True
    """
    return _lebesgue_bound(mask, level, max_L)


@functools.lru_cache(maxsize=64)
def _lebesgue_bound(mask: Mask, level: int, max_L: int) -> Fraction:
    mask.require_sum_rules()
    m = mask.arity
    d = mask.difference_mask(1)
    norms = [Fraction(1)]
    mu = None
    for L in range(1, max_L + 1):
        nL = power_norm(d, L)
        if nL < 1:
            mu = nL
            break
        norms.append(nL)
    if mu is None:
        raise SubdivError(f"difference scheme not contractive within L <= {max_L}: phi_a not certified continuous")
    sigma = sum(norms, Fraction(0))
    kappa = _kappa(mask)
    # u = S^level delta, exactly (integers over den**level)
    ints, den = _int_form(mask)
    u: list[int] = [1]
    for _ in range(level):
        u = _upsample_convolve(u, ints, m)
    scale = den**level
    max_diff = max(abs(b - a) for a, b in zip([0] + u, u + [0]))
    delta_norm = Fraction(max_diff, scale)
    lo_s, hi_s = mask.support
    n_terms = Fraction(hi_s - lo_s, m - 1) + 3
    return power_norm(mask, level) + n_terms * kappa * sigma / (1 - mu) * delta_norm


def _upsample_convolve(values: list[int], ints: list[int], m: int) -> list[int]:
    """``sum_b values[b] z^(m b)`` times ``sum_j ints[j] z^j``: all ``m (len(values) - 1) + len(ints)``
    coefficients of one refinement step (exact integers, by flint)."""
    up = [0] * (m * (len(values) - 1) + 1)
    up[::m] = values
    out = [int(c) for c in (fmpz_poly(up) * fmpz_poly(ints)).coeffs()]
    return out + [0] * (len(up) + len(ints) - 1 - len(out))  # coeffs() drops trailing zeros


# ----------------------------------------------------------------------------------------
# significant digits
# ----------------------------------------------------------------------------------------
def significant_digits(value: Fraction, digits: int) -> str:
    """``value`` rounded to ``digits`` significant digits (mpmath ``nstr`` at 60 digits).

    Examples
    --------
    >>> significant_digits(Fraction(2, 3), 4), significant_digits(Fraction(-1, 30000), 2)
    ('6.667e-1', '-3.3e-5')
    """
    import mpmath

    with mpmath.workdps(60):
        return str(mpmath.nstr(mpmath.mpf(value.numerator) / value.denominator, digits, min_fixed=1, max_fixed=0))


def shared_digits(lower: Real, upper: Real, max_digits: int = 30) -> int:
    """How many significant digits ``lower`` and ``upper`` round to alike (``0`` if none).

    Rounding is monotone, so every number between them rounds to the same digits.  Both are read
    at mpmath's current working precision.

    Examples
    --------
    >>> shared_digits(1.2344, 1.2346, 10), shared_digits(1.23449, 1.23451, 10)
    (3, 5)
    """
    import mpmath

    a, b = (mpmath.mpf(_mid_str(v)) for v in (lower, upper))
    return _agreeing_digits(a, b, max_digits)


def _agreeing_digits(a: Any, b: Any, max_digits: int) -> int:
    """The largest ``n <= max_digits`` at which ``nstr(a, n) == nstr(b, n)`` (mpmath numbers), else 0.

    Two numbers that print alike to ``n`` digits differ by at most ``10^(e - n + 1)``, ``e`` the
    decimal exponent of the larger; lengths whose unit is far (100x) below ``|a - b|`` are
    skipped without printing.
    """
    import mpmath

    start = max_digits
    diff, top = abs(a - b), max(abs(a), abs(b))
    if diff and top:
        start = min(max_digits, int(mpmath.floor(mpmath.log10(top / diff))) + 4)
    for n in range(start, 0, -1):
        if mpmath.nstr(a, n, min_fixed=1, max_fixed=0) == mpmath.nstr(b, n, min_fixed=1, max_fixed=0):
            return n
    return 0


def _mid_str(v: Real) -> str:
    if isinstance(v, arb):
        return str(v.mid().str(40, radius=False))
    if isinstance(v, Fraction):
        import mpmath

        with mpmath.workdps(60):
            return str(mpmath.nstr(mpmath.mpf(v.numerator) / v.denominator, 50))
    return repr(v)


# ----------------------------------------------------------------------------------------
# the adaptive search
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SupremumResult:
    """Result of :func:`max_limit_error`.

    ``lower`` / ``upper``: exact rationals with ``lower <= sup |f - g| <= upper`` (``upper`` is
    ``None`` when no proven bound is available); ``argmax``: the point ``x`` whose error gave
    ``lower``; ``status``: ``"proven"`` (``digits`` shared by both ends) or ``"converged"`` (the
    lower end stable to ``digits`` over ``converged_levels``); ``history``: per level
    ``(level, lower, upper, cells refined)``.
    """

    lower: Fraction
    upper: Fraction | None
    argmax: Fraction
    status: str
    digits: int
    converged_levels: tuple[int, int] | None
    levels: int
    cells: int
    history: tuple[tuple[int, Fraction, Fraction | None, int], ...] = field(repr=False)
    seconds: float = 0.0

    def describe(self) -> str:
        """One phrase: ``proven to 4 digits`` or ``converged over levels 6..9``."""
        if self.status == "proven" and self.digits == 0:
            return f"proven to be at most {float(self.upper or 0):.2g}"
        if self.status == "proven":
            return f"proven to {self.digits} digits"
        a, b = self.converged_levels or (self.levels, self.levels)
        return f"converged over levels {a}..{b} ({self.digits} digits)"


@dataclass(frozen=True, eq=False)
class _Scheme:
    """What the search needs of a mask, computed once per mask (:func:`_scheme`).

    ``functionals``: integer matrix mapping a cell's window (``2 wr + 2`` refined values from
    index ``j - wr``) to the columns ``f(j)``, ``f(j + 1)`` (over ``phi_den``), the residuals
    ``v_o - P(o)`` (over ``res_den``) and ``Q^(k)(1/2)``, ``k = 0..deg`` (over ``q_dens[k]``).
    """

    arity: int
    tau: Fraction
    mask_poly: fmpz_poly
    den: int
    support: tuple[int, int]
    phi_den: int
    lam_a: Fraction
    lam_d1: Fraction | None
    wr: int
    deg: int
    n_res: int
    res_den: int
    q_dens: tuple[int, ...]
    functionals: fmpz_mat


def _phi_ints(mask: Mask) -> tuple[list[int], int, int]:
    phi = basic_limit_at_integers(mask)
    ints, den = over_common_denominator(phi.values)
    return ints, phi.start, den


def _ceil_div(a: int, b: int) -> int:
    return -(-a // b)


@functools.lru_cache(maxsize=16)
def _scheme(mask: Mask, lebesgue_level: int) -> _Scheme:
    m = mask.arity
    ints, dm = _int_form(mask)
    a_lo, a_hi = mask.support
    phi, phi_lo, dphi = _phi_ints(mask)
    phi_hi = phi_lo + len(phi) - 1
    lam_a = lebesgue_bound(mask, level=lebesgue_level)
    lam_d1: Fraction | None
    try:
        if mask.factor_power() < 2:
            raise SubdivError("factor power < 2")
        d1 = mask.divided_difference_mask(1)
        lam_d1 = lebesgue_bound(d1, level=lebesgue_level)
        phi1, phi1_lo, _ = _phi_ints(d1)
        d1_lo, d1_hi = d1.support
    except SubdivError:
        lam_d1 = None
        phi1, phi1_lo, d1_lo, d1_hi = [0], 0, 0, 0
    phi1_hi = phi1_lo + len(phi1) - 1
    # window radius: covers phi, phi_d1 (with the difference), and one refinement step
    wr = max(_ceil_div(a_hi, 2), _ceil_div(-a_lo, 2), phi_hi + 2, 1 - phi_lo + 1,
             _ceil_div(d1_hi, 2) + 2, _ceil_div(-d1_lo, 2) + 2, phi1_hi + 2, 1 - phi1_lo + 1) + 1
    # polynomial-generation bound: the generation degree d (Strang-Fix) gives
    # sum_n P(n) phi(s - n) = sum_k mu_k P^(k)(s)/k! exactly for deg P <= d; the sum rules give
    # d >= 0 for every mask that reaches here
    deg = min(3, mask.factor_power() - 1)
    offsets = list(range(math.floor(-Fraction(a_hi, m - 1)), math.ceil(1 - Fraction(a_lo, m - 1)) + 1))
    wr = max(wr, -offsets[0], offsets[-1] - 1)
    res_rows, res_den, q_rows, q_dens = _generation_functionals(offsets, deg, phi, phi_lo, dphi)
    width = 2 * wr + 2
    columns: list[list[int]] = []
    for node in (0, 1):  # f(j + node) = sum_n values[n - start] phi(j + node - n)
        columns.append([phi[wr + node - p - phi_lo] if 0 <= wr + node - p - phi_lo < len(phi) else 0
                        for p in range(width)])
    for row in res_rows + q_rows:  # window values v_(j + o) sit at position wr + o
        col = [0] * width
        for o, c in zip(offsets, row):
            col[wr + o] = c
        columns.append(col)
    functionals = fmpz_mat([[col[p] for col in columns] for p in range(width)])
    return _Scheme(arity=m, tau=mask.moment_centre(), mask_poly=fmpz_poly(ints), den=dm, support=(a_lo, a_hi),
                   phi_den=dphi, lam_a=lam_a, lam_d1=lam_d1, wr=wr, deg=deg, n_res=len(res_rows), res_den=res_den,
                   q_dens=tuple(q_dens), functionals=functionals)


def _initial_data(g: SampledFunction, x0: Fraction, h: Fraction, n_lo: int, n_hi: int,
                  prec: int) -> tuple[list[int], int, Fraction]:
    """Level-0 data ``g(x0 + n h)``, ``n = n_lo..n_hi``, as integers over ``s0``, and the rounding error.

    Exact rationals over their common denominator (error 0) when ``g`` is exact; otherwise
    ``prec``-bit fixed point with ``delta >= |data - g|`` (rounding plus the ball radius).
    """
    if g.exact is not None:
        ints, s0 = over_common_denominator([g.exact(x0 + n * h) for n in range(n_lo, n_hi + 1)])
        return ints, s0, Fraction(0)
    s0 = 1 << prec
    two_p = arb(2) ** prec
    data: list[int] = []
    delta = Fraction(0)
    h_arb, x0_arb = _arb(h), _arb(x0)
    for n in range(n_lo, n_hi + 1):
        ball = g.ball(x0_arb + n * h_arb) * two_p
        q = _fraction(_dyadic(ball.mid()))
        r = round(q)
        data.append(r)
        err = abs(q - r) + _fraction(_dyadic(ball.rad().upper()))
        delta = max(delta, err / s0)
    return data, s0, delta


#: One cell of a level: (j, start of its window, the window's 2 wr + 2 refined values).
_Cell = tuple[int, int, list[fmpz]]
#: An evaluated cell: the cell, its proven bound, and the largest lower end of its nodes (or None).
_Evaluated = tuple[int, int, list[fmpz], fmpq, fmpq | None]
#: A node: (|e~| ball, x, arb(x), lower end of |e| there if x lies in the interval, else None).
_Node = tuple[arb, fmpq, arb, fmpq | None]

# the 8 pieces of [-1/2, 1/2] on which _sup_taylor bounds the Taylor polynomial (exact dyadics)
_PIECES = 8
_HALF_WIDTH = arb(1) / (2 * _PIECES)
_MIDS = [arb(2 * i + 1 - _PIECES) / (2 * _PIECES) for i in range(_PIECES)]
_SPANS = [(mid - _HALF_WIDTH).union(mid + _HALF_WIDTH) for mid in _MIDS]


def _sup_taylor(q: list[arb]) -> arb:
    """An upper bound of ``sup_(|u| <= 1/2) |sum_k q_k u^k / k!|`` (mean-value form on 8 pieces).

    On the piece ``|u - c| <= w``: ``|p(u)| <= |p(c)| + w sup |p'|`` with ``p'`` enclosed by
    Horner's rule on the ball of the piece.
    """
    coeffs = [qk / math.factorial(k) for k, qk in enumerate(q)]
    dcoeffs = [k * c for k, c in enumerate(coeffs)][1:]
    best = arb(0)
    for mid, span in zip(_MIDS, _SPANS):
        acc = coeffs[-1]
        for c in coeffs[-2::-1]:  # Horner
            acc = acc * mid + c
        value = abs(acc).upper()
        if dcoeffs:
            acc = dcoeffs[-1]
            for c in dcoeffs[-2::-1]:
                acc = acc * span + c
            value = value + (abs(acc) * _HALF_WIDTH).upper()
        best = value if value > best else best
    return best


class _Search:
    """The state of one :func:`max_limit_error` search: exact values, node cache, cell bounds."""

    def __init__(self, scheme: _Scheme, g: SampledFunction, h: Fraction, x0: Fraction,
                 interval: tuple[Fraction, Fraction], s0: int, data_err: Fraction) -> None:
        self.scheme, self.g, self.s0 = scheme, g, s0
        self.h_q = _fmpq(h)
        self.c0 = _fmpq(x0) - self.h_q * _fmpq(scheme.tau)   # x(t) = c0 + h t
        self.xa_q, self.xb_q = _fmpq(interval[0]), _fmpq(interval[1])
        self.data_err_q = _fmpq(data_err)
        self.lam_a_arb = _arb(scheme.lam_a)
        self.tail_factor = 2 ** (scheme.deg + 1) * math.factorial(scheme.deg + 1)
        self.nodes: dict[int, _Node] = {}      # this level's nodes, by index
        self.previous: dict[int, _Node] = {}   # the level above: node i there is node m i here

    def xq(self, i: int, den: int) -> fmpq:
        """``x`` of the level-0 index ``t = i / den``."""
        return self.c0 + self.h_q * fmpq(i, den)

    def refine(self, start: int, values: list[fmpz]) -> tuple[int, list[fmpz]]:
        """One refinement step of a window: the refined values that the window determines."""
        sch = self.scheme
        m, (a_lo, a_hi) = sch.arity, sch.support
        up: list[int | fmpz] = [0] * (m * (len(values) - 1) + 1)
        up[::m] = values
        full = (fmpz_poly(up) * sch.mask_poly).coeffs()
        count = m * (len(values) - 1) - (a_hi - a_lo) + 1
        out = full[a_hi - a_lo: a_hi - a_lo + count]
        return m * start + a_hi, out + [fmpz(0)] * (count - len(out))  # coeffs() drops trailing zeros

    def next_level(self) -> None:
        self.previous, self.nodes = self.nodes, {}

    def node(self, level: int, i: int, f_num: fmpz, node_den: int) -> _Node:
        """The node ``t = i / m^level`` with ``f~ = f_num / node_den`` there (cached, also across levels)."""
        hit = self.nodes.get(i)
        if hit is None and i % self.scheme.arity == 0:
            hit = self.previous.get(i // self.scheme.arity)   # the same point, one level up
        if hit is not None:
            self.nodes[i] = hit
            return hit
        x = self.xq(i, self.scheme.arity**level)
        x_arb = arb(x)
        f_val = arb(fmpq(f_num, node_den))
        g = self.g
        err_ball = abs(f_val - arb(g.exact(x))) if g.exact is not None else abs(f_val - g.ball(x_arb))
        low = _fmpq_lower(err_ball) - self.data_err_q if self.xa_q <= x <= self.xb_q else None
        out = (err_ball, x, x_arb, low)
        self.nodes[i] = out
        return out

    def evaluate(self, level: int, cells: list[_Cell]) -> list[tuple[_Cell, fmpq, list[tuple[fmpq, fmpq]]]]:
        """Each cell with its proven bound and the lower ends ``(value, x)`` of its nodes in the interval.

        All the exact integer work of the level (node values, residuals, Taylor coefficients)
        is one product of the windows with :attr:`_Scheme.functionals`.
        """
        sch, g = self.scheme, self.g
        m, deg, n_res = sch.arity, sch.deg, sch.n_res
        scale = self.s0 * sch.den**level
        node_den, res_den = scale * sch.phi_den, sch.res_den * scale
        q_dens = [qd * scale for qd in sch.q_dens]
        hd = arb(self.h_q / m**level)
        hd_pows = [arb(1)]
        for _ in range(deg + 1):
            hd_pows.append(hd_pows[-1] * hd)
        half_step = self.h_q / (2 * m**level)
        centre0 = self.c0 + half_step   # x of the centre of cell j: centre0 + 2 j half_step
        width = len(cells[0][2])
        products = (fmpz_mat(len(cells), width, [v for cell in cells for v in cell[2]]) * sch.functionals).entries()
        n_cols = 2 + n_res + deg + 1
        lam_a_arb, tail_factor, data_err_q = self.lam_a_arb, self.tail_factor, self.data_err_q
        out = []
        for idx, cell in enumerate(cells):
            j = cell[0]
            row = products[idx * n_cols: (idx + 1) * n_cols]
            _, xa, xa_arb, low_a = self.node(level, j, row[0], node_den)
            _, xb, xb_arb, low_b = self.node(level, j + 1, row[1], node_den)
            lows = [(low, x) for low, x in ((low_a, xa), (low_b, xb)) if low is not None]
            # the Taylor-model bound of the module docstring
            r = max(abs(v) for v in row[2: 2 + n_res])
            gd = g.derivatives(arb(centre0 + 2 * j * half_step), deg)
            q = [arb(fmpq(row[2 + n_res + k], q_dens[k])) - hd_pows[k] * gd[k] for k in range(deg + 1)]
            top = g.nth_derivative_ball(xa_arb.union(xb_arb), deg + 1)
            remainder = abs(hd_pows[deg + 1] * top) / tail_factor
            total = _sup_taylor(q) + remainder + lam_a_arb * arb(fmpq(r, res_den))
            out.append((cell, _fmpq_upper(total) + data_err_q, lows))
        return out


def max_limit_error(mask: Mask, g: SampledFunction, h: Fraction, interval: tuple[Fraction, Fraction], *,
                    x0: Fraction = Fraction(0), digits: int = 4, prec: int = 256, margin: Fraction = Fraction(1, 20),
                    stable_levels: int = 3, max_levels: int = 30, max_cells: int = 8000,
                    lebesgue_level: int = 4) -> SupremumResult:
    """``sup_(x in [xa, xb]) |S_a^inf lam - g|`` for ``lam_n = g(x0 + n h)``, bracketed.

    Parameters
    ----------
    mask : Mask
        A convergent mask (sum rules (2.8)); an upper end needs ``f`` in ``C^1``.
    g : SampledFunction
        The sampled function, with ball enclosures of ``g`` and its derivatives.
    h : Fraction
        The sampling step.
    interval : (Fraction, Fraction)
        ``[xa, xb]``.
    digits : int
        Significant digits wanted; the search stops when both ends share them (proven), or when the
        lower end has kept them over ``stable_levels`` levels and the upper end cannot close.
    prec : int
        Working precision in bits of the ball arithmetic and of the fixed-point data.
    margin : Fraction
        Cells whose point errors lie within ``margin`` (relative) of the current maximum are
        always refined.
    max_levels, max_cells : int
        Budgets: levels of refinement, and cells refined per level.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> r = max_limit_error(bspline(3), power_function(2), Fraction(1), (Fraction(0), Fraction(4)))
    >>> r.status, float(r.lower), float(r.upper)   # cubic B-spline: f = x^2 + 1/3 exactly
    ('proven', 0.3333333333333333, 0.3333333333333333)
    """
    started = time.perf_counter()
    if h <= 0:
        raise SubdivError(f"sampling step h = {h} must be > 0")
    xa, xb = Fraction(interval[0]), Fraction(interval[1])
    if xb < xa:
        raise SubdivError(f"interval [{xa}, {xb}] is empty")
    if not 1 <= digits <= 30:
        raise SubdivError(f"digits = {digits} must be in 1..30")
    mask.require_sum_rules()
    flint.ctx.prec = prec
    sch = _scheme(mask, lebesgue_level)
    m, wr = sch.arity, sch.wr

    ta, tb = (xa - x0) / h + sch.tau, (xb - x0) / h + sch.tau
    j_first, j_last = math.floor(ta), math.ceil(tb) - 1
    if j_last < j_first:
        j_last = j_first
    n_lo, n_hi = j_first - wr, j_last + 1 + wr
    data, s0, delta = _initial_data(g, x0, h, n_lo, n_hi, prec)
    search = _Search(sch, g, h, x0, (xa, xb), s0, delta * sch.lam_a)  # |f - f~| <= delta Lambda_a everywhere
    zero = fmpq(0)

    # level 0 cells
    level = 0
    cells: list[_Cell] = [(j, j - wr, [fmpz(v) for v in data[j - wr - n_lo: j + 2 + wr - n_lo]])
                          for j in range(j_first, j_last + 1)]
    lower, argmax = fmpq(-1), search.xq(j_first, 1)
    margin_q = _fmpq(margin)
    frozen_upper = zero  # largest bound of cells dropped by the budget (not by proof)
    history: list[tuple[int, Fraction, Fraction | None, int]] = []
    stable, last_text, last_gap = 0, "", None
    total_cells = 0
    status, n_digits, conv = "converged", 0, None
    upper: fmpq | None = None
    budget = max_cells // m
    while True:
        evaluated: list[_Evaluated] = []
        for (j, start, values), up, lows in search.evaluate(level, cells):
            for value, x in lows:
                if value > lower:
                    lower, argmax = value, x
            evaluated.append((j, start, values, up, max((v for v, _ in lows), default=None)))
        total_cells += len(evaluated)
        search.next_level()
        # prune cells that provably cannot hold the maximum
        alive = [c for c in evaluated if c[3] >= lower]
        upper = max([c[3] for c in alive] + [frozen_upper, max(lower, zero)]) if sch.lam_d1 is not None else None
        lower_f = _fraction(lower)
        history.append((level, lower_f, None if upper is None else _fraction(upper), len(evaluated)))
        text = significant_digits(lower_f, digits)
        stable = stable + 1 if text == last_text else 0
        last_text = text
        if upper is not None and lower <= 0 and upper <= fmpq(1, 2 ** (prec // 2)):
            status, n_digits, conv = "proven", 0, None   # zero up to the working precision
            break
        if upper is not None and lower > 0:
            shared = shared_digits(lower_f, _fraction(upper), 30)
            if shared >= digits:
                status, n_digits, conv = "proven", shared, None
                break
        gap = None if upper is None else upper - lower
        closing = gap is not None and last_gap is not None and gap * 2 <= last_gap
        last_gap = gap
        give_up = stable >= stable_levels and not closing
        if level >= max_levels or give_up:
            n_digits = digits if stable >= stable_levels else _stable_digits(history, stable_levels)
            status, conv = "converged", (level - stable, level)
            break
        hopeless = upper is None or frozen_upper > lower * (1 + fmpq(1, 10**digits))
        chosen, others = _choose(alive, lower, margin_q / m**level, hopeless, budget)
        frozen_upper = max([frozen_upper] + [c[3] for c in others])
        nxt: list[_Cell] = []
        for j, start, values, _, _ in chosen:
            cstart, cvalues = search.refine(start, values)
            for r in range(m):
                child = m * j + r
                t_lo, t_hi = Fraction(child, m ** (level + 1)), Fraction(child + 1, m ** (level + 1))
                if t_hi < ta or t_lo > tb:
                    continue
                off = child - wr - cstart
                nxt.append((child, child - wr, cvalues[off: off + len(values)]))
        level += 1
        cells = nxt
        if not cells:
            status, n_digits = "proven" if upper is not None else "converged", digits
            break
    return SupremumResult(lower=max(_fraction(lower), Fraction(0)), upper=None if upper is None else _fraction(upper),
                          argmax=_fraction(argmax), status=status,
                          digits=n_digits, converged_levels=conv, levels=level, cells=total_cells,
                          history=tuple(history), seconds=time.perf_counter() - started)


def _choose(alive: list[_Evaluated], lower: fmpq, margin: fmpq, hopeless: bool,
            budget: int) -> tuple[list[_Evaluated], list[_Evaluated]]:
    """The cells to refine, and the others (whose bounds stay as they are).

    Candidates first (point values within the relative ``margin``, which shrinks with the cell
    width, of the current maximum); then -- while a proof is still within reach (not
    ``hopeless``) -- the cells with the largest bounds, ``budget`` cells in all.
    """
    threshold = lower * (1 - margin)
    is_cand = [c[4] is not None and c[4] > 0 and c[4] >= threshold for c in alive]
    cand = sorted((c for c, flag in zip(alive, is_cand) if flag), key=lambda c: (-_low(c), c[0]))
    if len(cand) > budget:  # keep the best candidates; the others keep their bounds
        kept = {c[0] for c in cand[:budget]}
        is_cand = [flag and c[0] in kept for c, flag in zip(alive, is_cand)]
        cand = cand[:budget]
    if hopeless and cand:
        return cand, [c for c, flag in zip(alive, is_cand) if not flag]
    if hopeless:  # nothing stands out yet (e.g. every value so far is 0): refine the largest
        ranked = sorted(alive, key=lambda c: (-(c[4] if c[4] is not None else fmpq(-1)), c[0]))
        return ranked[:budget], ranked[budget:]
    others = sorted((c for c, flag in zip(alive, is_cand) if not flag), key=lambda c: (-c[3], c[0]))
    room = max(0, budget - len(cand))
    return cand + others[:room], others[room:]


def _low(c: _Evaluated) -> fmpq:
    return c[4] if c[4] is not None else fmpq(-1)


def _generation_functionals(offsets: list[int], deg: int, phi: list[int], phi_lo: int,
                            dphi: int) -> tuple[list[list[int]], int, list[list[int]], list[int]]:
    """Linear maps of the window values (offsets from the cell start ``j``) for the generation bound.

    A least-squares polynomial ``P`` of degree ``deg`` is fitted to the window; returned are the
    residual rows ``v_o - P(o)`` (integers over one denominator) and the rows of
    ``Q^(k)(1/2)``, ``Q = sum_i mu_i P^(i)/i!`` with ``mu_i = sum_n (-n)^i phi(n)``, each over
    its own denominator.  Exact rational linear algebra (python-flint ``fmpq_mat``).
    """
    n = len(offsets)
    vander = flint.fmpq_mat([[o**i for i in range(deg + 1)] for o in offsets])      # n x (deg + 1)
    coef = (vander.transpose() * vander).solve(vander.transpose())                 # P's coefficients
    residual = flint.fmpq_mat([[int(r == c) for c in range(n)] for r in range(n)]) - vander * coef
    # P^(l)(1/2) = sum_i coef_i perm(i, l) (1/2)^(i - l)
    half = fmpq(1, 2)
    p_rows = [[sum((coef[i, r] * math.perm(i, l) * half ** (i - l) for i in range(l, deg + 1)), fmpq(0))
               for r in range(n)] for l in range(deg + 1)]
    mu = [fmpq(sum((-(phi_lo + idx)) ** k * v for idx, v in enumerate(phi)), dphi) for k in range(deg + 1)]
    q_rows = [[sum((mu[i] / math.factorial(i) * p_rows[k + i][r] for i in range(deg + 1 - k)), fmpq(0))
               for r in range(n)] for k in range(deg + 1)]
    residual_rows = [[residual[r, c] for c in range(n)] for r in range(n)]
    res_den = _lcm([int(v.q) for row in residual_rows for v in row])
    res_ints = [[int(v.p) * (res_den // int(v.q)) for v in row] for row in residual_rows]
    q_ints, q_dens = [], []
    for row in q_rows:
        den = _lcm([int(v.q) for v in row])
        q_ints.append([int(v.p) * (den // int(v.q)) for v in row])
        q_dens.append(den)
    return res_ints, res_den, q_ints, q_dens


def _stable_digits(history: list[tuple[int, Fraction, Fraction | None, int]], levels: int) -> int:
    if len(history) <= levels:
        return 0
    tail = [h[1] for h in history[-(levels + 1):]]
    for n in range(30, 0, -1):
        if len({significant_digits(v, n) for v in tail}) == 1:
            return n
    return 0
