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
- :func:`shared_digits`, :func:`agreeing_digits`, :func:`significant_digits` -- the digits two
  numbers share; a value to ``n`` significant digits.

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
A cell's bound itself is computed only when two cheaper proven enclosures of it (from the same
coefficient balls, compared as balls) cannot decide: whether the cell is pruned, and whether it
can raise the upper end.
"""

from __future__ import annotations

import functools
import gc
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Protocol, TypeVar, cast

import flint
from flint import arb, fmpq, fmpz, fmpz_mat, fmpz_poly

from . import _exact
from .errors import SubdivError
from .limit import basic_limit_at_integers, basic_limit_ints
from .mask import Mask
from .smoothness import power_norm

__all__ = [
    "SampledFunction",
    "power_function",
    "x4_cos",
    "lebesgue_bound",
    "SupremumResult",
    "max_limit_error",
    "shared_digits",
    "agreeing_digits",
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
    without computing the lower orders; ``taylor`` (optional) returns enclosures of the Taylor
    coefficients ``s^k g^(k)(x) / k!``, ``k = 0..n``, of ``u -> g(x + s u)`` (e.g. by power series);
    ``taylor_many`` (optional) the same for many points ``x`` with one ``s`` (what depends on ``s``
    alone made once).
    """

    name: str
    derivatives: Derivatives
    exact: ExactFunction | None = None
    derivative: Callable[[arb, int], arb] | None = None
    taylor: Callable[[arb, arb, int], list[arb]] | None = None
    taylor_many: Callable[[list[arb], arb, int], list[list[arb]]] | None = None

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

    def taylor_balls(self, x: arb, step: arb, n: int) -> list[arb]:
        """Enclosures of ``step^k g^(k)(x) / k!``, ``k = 0..n``."""
        if self.taylor is not None:
            return self.taylor(x, step, n)
        powers = _powers(step, n)
        return [powers[k] * d / math.factorial(k) for k, d in enumerate(self.derivatives(x, n))]

    def taylor_balls_many(self, xs: list[arb], step: arb, n: int) -> list[list[arb]]:
        """:meth:`taylor_balls` at every point of ``xs`` (the same ``step``)."""
        if self.taylor_many is not None:
            return self.taylor_many(xs, step, n)
        return [self.taylor_balls(x, step, n) for x in xs]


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

    def taylor(x: arb, step: arb, n: int) -> list[arb]:  # (x + step u)^p as a power series
        return _series_coeffs(_series_power(flint.arb_series([x, step], prec=n + 1), p), n)

    def taylor_many(xs: list[arb], step: arb, n: int) -> list[list[arb]]:
        return _power_taylor_many(p, xs, step, n)

    return SampledFunction(
        name=f"x^{p}",
        derivatives=derivatives,
        exact=exact,
        derivative=derivative,
        taylor=taylor,
        taylor_many=taylor_many,
    )


def _power_taylor_many(p: int, xs: list[arb], step: arb, n: int) -> list[list[arb]]:
    """The coefficients ``C(p, k) x^(p-k) step^k``, ``k = 0..n``, of ``(x + step u)^p`` at each
    ``x`` (products of balls: enclosures)."""
    top = min(n, p)
    scales = [math.comb(p, k) * s for k, s in enumerate(_powers(step, top))]
    zeros = [arb(0)] * (n - top)
    out = []
    for x in xs:
        pw = [arb(1), x]
        for _ in range(p - 1):
            pw.append(pw[-1] * x)
        out.append([pw[p]] + [pw[p - k] * scales[k] for k in range(1, top + 1)] + zeros)
    return out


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
    if k == 0:  # what the general case computes for k = 0, without the lists (same balls, bit for bit)
        p = arb(1) * x
        p = p * x
        p = p * x
        p = p * x
        return arb(0) + (1 * (1 * p)) * x.cos()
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
    return SampledFunction(
        name="x^4 cos x",
        derivatives=_x4_cos_derivatives,
        derivative=_x4_cos_derivative,
        taylor=_x4_cos_taylor,
        taylor_many=_x4_cos_taylor_many,
    )


def _x4_cos_taylor_many(xs: list[arb], step: arb, n: int) -> list[list[arb]]:
    """The Taylor coefficients of ``u -> g(x + step u)``, ``g = x^4 cos x``, at each ``x``: the
    product of the coefficients of ``(x + step u)^4`` and of ``cos(x + step u)``, which are
    ``cos x``, ``-sin x``, ``-cos x``, ``sin x`` (in turn) times ``step^k / k!``."""
    quartic = _power_taylor_many(4, xs, step, n)
    scales = [s / math.factorial(k) for k, s in enumerate(_powers(step, n))]
    signs = [1, -1, -1, 1]
    scales = [scales[k] if signs[k % 4] > 0 else -scales[k] for k in range(n + 1)]
    out = []
    for x, a in zip(xs, quartic):
        sin, cos = x.sin_cos()
        b = [cos] + [(sin if k % 2 else cos) * scales[k] for k in range(1, n + 1)]
        coeffs = []
        for k in range(n + 1):
            total = a[0] * b[k]
            for i in range(1, min(k, 4) + 1):
                total = total + a[i] * b[k - i]
            coeffs.append(total)
        out.append(coeffs)
    return out


def _x4_cos_taylor(x: arb, step: arb, n: int) -> list[arb]:
    s = flint.arb_series([x, step], prec=n + 1)
    return _series_coeffs(_series_power(s, 4) * s.cos(), n)


def _series_power(s: flint.arb_series, p: int) -> flint.arb_series:
    """``s^p`` by repeated squaring (series products only)."""
    out: flint.arb_series | None = None
    base = s
    while p:
        if p & 1:
            out = base if out is None else out * base
        p >>= 1
        if p:
            base = base * base
    return flint.arb_series([1], prec=s.prec) if out is None else out


def _series_coeffs(s: flint.arb_series, n: int) -> list[arb]:
    coeffs = s.coeffs()[: n + 1]
    return coeffs + [arb(0)] * (n + 1 - len(coeffs))  # coeffs() drops trailing zeros


def _arb(q: Fraction) -> arb:
    return arb(_fmpq(q))


def _fmpq(q: Fraction) -> fmpq:
    return fmpq(q.numerator, q.denominator)


def _fraction(q: fmpq) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def _dyadic(point: arb) -> fmpq:
    """The exact ``fmpq`` value of an ``arb`` of radius 0 (a midpoint or an end)."""
    return point.fmpq()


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
    ints, den = mask.integer_form
    return list(ints), den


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
    d_ints, d_den = _int_form(d)
    for L, scaled in _exact.power_residue_sums(
        d_ints, d.offset, m, max_L
    ):  # ||S_d^L||_inf = scaled / d_den^L
        nL = Fraction(int(scaled), d_den**L)
        if nL < 1:
            mu = nL
            break
        norms.append(nL)
    if mu is None:
        raise SubdivError(
            f"difference scheme not contractive within L <= {max_L}: phi_a not certified continuous"
        )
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
@functools.lru_cache(maxsize=4096)  # a search prints the same lower end at many levels
def significant_digits(value: Fraction, digits: int) -> str:
    """``value`` rounded to ``digits`` significant digits (mpmath ``nstr`` at 60 digits).

    Examples
    --------
    >>> significant_digits(Fraction(2, 3), 4), significant_digits(Fraction(-1, 30000), 2)
    ('6.667e-1', '-3.3e-5')
    """
    import mpmath

    with mpmath.workdps(60):
        return str(
            mpmath.nstr(mpmath.mpf(value.numerator) / value.denominator, digits, min_fixed=1, max_fixed=0)
        )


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
    return agreeing_digits(a, b, max_digits)


def agreeing_digits(a: Any, b: Any, max_digits: int) -> int:
    """The largest ``n <= max_digits`` at which mpmath prints ``a`` and ``b`` alike, else 0.

    ``a``, ``b`` are mpmath numbers; printing is ``nstr(., n, min_fixed=1, max_fixed=0)``.  Two
    numbers that print alike to ``n`` digits differ by at most ``10^(e - n + 1)``, ``e`` the
    decimal exponent of the larger; lengths whose unit is far (100x) below ``|a - b|`` are
    skipped without printing (``n > log10(max / |a - b|) + 1`` cannot agree).

    Examples
    --------
    >>> import mpmath
    >>> agreeing_digits(mpmath.mpf("1.23456"), mpmath.mpf("1.23457"), 10)
    5
    """
    import mpmath

    start = max_digits
    diff, top = abs(a - b), max(abs(a), abs(b))
    if diff and top:
        start = min(max_digits, int(mpmath.floor(mpmath.log10(top / diff))) + 2)
    for n in range(start, 0, -1):
        if mpmath.nstr(a, n, min_fixed=1, max_fixed=0) == mpmath.nstr(b, n, min_fixed=1, max_fixed=0):
            return n
    return 0


def _mid_str(v: Real) -> str:
    if isinstance(v, arb):
        return str(v.mid().str(40, radius=False))
    if isinstance(v, Fraction):
        return _fraction_str(v)
    return repr(v)


@functools.lru_cache(maxsize=4096)  # the lower end of a search is compared at many levels
def _fraction_str(v: Fraction) -> str:
    import mpmath

    with mpmath.workdps(60):
        return str(mpmath.nstr(mpmath.mpf(v.numerator) / v.denominator, 50))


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
    ``children``: the window of cell ``j`` to the functionals of its children ``m j + r``,
    ``r = 0..m-1``; ``steps[r]``: to the window of child ``r`` (one refinement step, exact).
    """

    arity: int
    tau: Fraction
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
    children: fmpz_mat
    steps: tuple[fmpz_mat, ...]


def clear_caches() -> None:
    """Forget the per-mask data and the printed digits kept between searches (for timing a
    search from cold)."""
    _scheme.cache_clear()
    _lebesgue_bound.cache_clear()
    significant_digits.cache_clear()
    _fraction_str.cache_clear()


# (Phi, P, start) with phi(start + i) = Phi[i] / P, or None
_basic_limit_ints: Callable[[Mask], tuple[list[int], int, int] | None] = basic_limit_ints


def _phi_ints(mask: Mask) -> tuple[list[int], int, int]:
    """``phi_a`` at the integers as ``(ints, start, den)`` (python-flint's exact solve; the
    Fraction solve of :func:`~subdiv.limit.basic_limit_at_integers` only to raise its error)."""
    fast = _basic_limit_ints(mask)
    if fast is None:
        basic_limit_at_integers(mask)  # raises the reason
        raise SubdivError("phi_a at the integers: no unique solution")  # pragma: no cover
    ints, den, start = fast
    return list(ints), start, den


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
    wr = (
        max(
            _ceil_div(a_hi, 2),
            _ceil_div(-a_lo, 2),
            phi_hi + 2,
            1 - phi_lo + 1,
            _ceil_div(d1_hi, 2) + 2,
            _ceil_div(-d1_lo, 2) + 2,
            phi1_hi + 2,
            1 - phi1_lo + 1,
        )
        + 1
    )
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
        columns.append(
            [
                phi[wr + node - p - phi_lo] if 0 <= wr + node - p - phi_lo < len(phi) else 0
                for p in range(width)
            ]
        )
    for row in res_rows + q_rows:  # window values v_(j + o) sit at position wr + o
        col = [0] * width
        for o, c in zip(offsets, row):
            col[wr + o] = c
        columns.append(col)
    functionals = fmpz_mat([[col[p] for col in columns] for p in range(width)])
    # child r of cell j is cell m j + r of the next level; its window (from m j + r - wr) is the
    # parent's window (from j - wr) times step_r: (S v)_i = sum_b a_(i - m b) v_b with
    # i - m b = r + (m - 1) wr + p_child - m p_parent
    steps = []
    for r in range(m):
        step = [[0] * width for _ in range(width)]
        for pc in range(width):
            t = r + (m - 1) * wr + pc - a_lo
            for pp in range(-((a_hi - a_lo - t) // m), t // m + 1):  # every tap of output pc
                if not 0 <= pp < width:
                    raise SubdivError(
                        "supremum: a refined window is not determined by its parent (window too small)"
                    )
                step[pp][pc] = ints[t - m * pp]
        steps.append(fmpz_mat(step))
    # one product per level gives each child's functionals and window
    tables = [(step * functionals).table() for step in steps]
    children = fmpz_mat([[v for t in tables for v in t[pp]] for pp in range(width)])
    return _Scheme(
        arity=m,
        tau=mask.moment_centre(),
        den=dm,
        support=(a_lo, a_hi),
        phi_den=dphi,
        lam_a=lam_a,
        lam_d1=lam_d1,
        wr=wr,
        deg=deg,
        n_res=len(res_rows),
        res_den=res_den,
        q_dens=tuple(q_dens),
        functionals=functionals,
        children=children,
        steps=tuple(steps),
    )


def _initial_data(
    g: SampledFunction, x0: Fraction, h: Fraction, n_lo: int, n_hi: int, prec: int
) -> tuple[list[int], int, Fraction]:
    """Level-0 data ``g(x0 + n h)``, ``n = n_lo..n_hi``, as integers over ``s0``, and the rounding error.

    Exact rationals over their common denominator (error 0) when ``g`` is exact; otherwise
    ``prec``-bit fixed point with ``delta >= |data - g|`` (rounding plus the ball radius).
    """
    x0_q, h_q = _fmpq(x0), _fmpq(h)
    if g.exact is not None:
        vals = [g.exact(x0_q + h_q * n) for n in range(n_lo, n_hi + 1)]
        s0 = _lcm([int(v.q) for v in vals])
        return [int(v.p) * (s0 // int(v.q)) for v in vals], s0, Fraction(0)
    s0 = 1 << prec
    two_p = arb(2) ** prec
    data: list[int] = []
    worst = fmpq(0)
    h_arb, x0_arb = arb(h_q), arb(x0_q)
    for n in range(n_lo, n_hi + 1):
        ball = g.ball(x0_arb + n * h_arb) * two_p
        q = _dyadic(ball.mid())
        r = round(q)  # half to even, as round(Fraction)
        data.append(int(r))
        worst = max(worst, abs(q - r) + _dyadic(ball.rad().upper()))
    return data, s0, _fraction(worst) / s0


#: One cell of a level: (j, its window (the 2 wr + 2 refined values from index j - wr), or the
#: parent's window and r until it is needed, the window's functionals (see _Scheme), its rank).
_Window = list[fmpz] | tuple[list[fmpz], int]
_Cell = tuple[int, _Window, list[fmpz], "_Rank"]
#: A node: (x, and if x lies in the interval: the lower end of |e| there, and the same plus
#: delta Lambda_a as an exact ball (the order of the nodes, compared fast); else None).
_Node = tuple[fmpq, tuple[fmpq, arb] | None]

# the 8 pieces of [-1/2, 1/2] on which _sup_taylor bounds the Taylor polynomial (exact dyadics)
_PIECES = 8
_HALF_WIDTH = arb(1) / (2 * _PIECES)
_MIDS = [arb(2 * i + 1 - _PIECES) / (2 * _PIECES) for i in range(_PIECES)]
_SPANS = [(mid - _HALF_WIDTH).union(mid + _HALF_WIDTH) for mid in _MIDS]
# sup over the pieces of |mid|^k + w k (|mid| + w)^(k-1) (the outer pieces, |mid| = 7/16, w = 1/16)
_OMEGA = [
    arb(fmpq(_PIECES - 1, 2 * _PIECES) ** k + (fmpq(k, 2 * _PIECES) * fmpq(1, 2) ** (k - 1) if k else 0))
    for k in range(8)
]
# the centre 7/16 of the outer pieces; as |c_0 + c_2 c^2| <= max(|c_0|, |c_0 + c_2 (7/16)^2|) on
# every piece, cheap keeps of c_2's omega only the derivative part w 2 (|c| + w) <= w
_EDGE = _MIDS[-1]
_EDGE_SQUARED = _EDGE * _EDGE
_OMEGA_SPLIT = [_OMEGA[0], _OMEGA[1], _HALF_WIDTH] + _OMEGA[3:]
# the pieces in pairs +-c (the bound is even in c): |c|, c^2 and |c| + w, exact dyadics
_ABS_MIDS = _MIDS[_PIECES // 2 :]
_ABS_MIDS_SQUARED = [mid * mid for mid in _ABS_MIDS]
_ABS_REACH = [mid + _HALF_WIDTH for mid in _ABS_MIDS]


def _sup_taylor(q: list[arb]) -> arb:
    """An upper bound of ``sup_(|u| <= 1/2) |sum_k q_k u^k / k!|`` (mean-value form on 8 pieces).

    On the piece ``|u - c| <= w``: ``|p(u)| <= |p(c)| + w sup |p'|`` with ``p'`` enclosed by
    Horner's rule on the ball of the piece.
    """
    coeffs = [qk / math.factorial(k) for k, qk in enumerate(q)]
    dcoeffs = [k * c for k, c in enumerate(coeffs)][1:]
    best = arb(0)
    for mid, span in zip(_MIDS, _SPANS):
        value = abs(_horner(coeffs, mid)).upper()
        if dcoeffs:
            value = value + (abs(_horner(dcoeffs, span)) * _HALF_WIDTH).upper()
        best = value if value > best else best
    return best


def _sup_taylor_above(c: list[arb]) -> arb:
    """An upper bound (up to the radii and rounding of its own coefficients) of what
    :func:`_sup_taylor` gives for the polynomial ``p(u) = sum_k c_k u^k`` enclosed by ``c``.

    On the pieces ``+-c`` of half width ``w``, ``max |p(+-c)| = |E(c^2)| + |c O(c^2)|`` with
    ``p(u) = E(u^2) + u O(u^2)``, and Horner's rule on the ball ``+-c + [-w, w]`` bounds ``|p'|`` by
    ``sum_k k |c_k| (|c| + w)^(k-1)``; the largest of the four sums is returned (an ``arb`` point).
    """
    even, odd = c[0::2], c[1::2]
    slopes = [k * abs(ck) for k, ck in enumerate(c)][1:]
    best = arb(0)
    for mu, mu2, reach in zip(_ABS_MIDS, _ABS_MIDS_SQUARED, _ABS_REACH):
        value = abs(_horner(even, mu2))
        if odd:
            value = value + abs(_horner(odd, mu2) * mu) + _horner(slopes, reach) * _HALF_WIDTH
        value = value.upper()
        best = value if value > best else best
    return best


def _horner(coeffs: list[arb], u: arb) -> arb:
    acc = coeffs[-1]
    for c in coeffs[-2::-1]:
        acc = acc * u + c
    return acc


@dataclass(frozen=True, eq=False)
class _Level:
    """Constants of one level of the search (scales of the exact integers, powers of the step)."""

    level: int
    node_den_arb: arb  # f~(node) = integer / node_den (exact ball)
    node_x: tuple[int, int, int]  # node i is at x = c0 + i node_step = (a + b i) / d, as (a, b, d)
    node_range: tuple[int, int]  # the nodes i in the interval [xa, xb]
    res_den: arb  # r = integer / res_den (exact ball)
    q_dens: list[int]  # Q^(k)(1/2) = integer / q_dens[k]
    inv_c_dens: list[arb]  # Q^(k)(1/2) / k! = integer / c_dens[k]: balls around 1 / c_dens[k]
    hd_pows: list[arb]  # (h m^-K)^k, k = 0..deg+1, as the bound multiplies them
    centre0: fmpq  # x of the centre of cell 0; cell j: centre0 + j step
    step: fmpq
    centre0_arb: arb  # the same as balls (the enclosures need no exact centre)
    step_arb: arb
    extra: arb  # >= remainder + radii of the bound's coefficients, every cell of the level


class _Bound:
    """The proven bound of one cell (the module docstring's inequality), computed only when needed.

    ``cheap >= value() >= floor`` and ``close() >= value()`` always (see :meth:`_Search.evaluate`
    and :meth:`close`), so a cell is pruned when ``cheap < lower`` and kept when ``floor >= lower``
    without the bound itself; ``value()`` is the bound, computed as the search defines it.
    ``close()`` (nearer ``value()`` than ``cheap``: on the Table 2 cells near the maximum parts in
    ``10^5`` where ``cheap`` is off by about one per cent; at a fraction of the cost of ``value()``,
    and computed only when ``cheap`` does not decide) settles most cells that ``cheap`` leaves
    open.  ``cheap``, ``close()`` and ``floor`` are kept without the data error ``delta Lambda_a``
    that every bound adds; comparisons with them are ball comparisons (true only when certain), so
    an undecided one falls back on ``value()``.
    """

    __slots__ = ("search", "lv", "j", "row", "xa", "xb", "lam_r", "cheap", "coeffs", "_value", "_close")

    def __init__(
        self,
        search: _Search,
        lv: _Level,
        j: int,
        row: list[fmpz],
        xa: fmpq,
        xb: fmpq,
        lam_r: arb,
        cheap: arb,
        coeffs: list[arb],
    ) -> None:
        self.search, self.lv, self.j, self.row = search, lv, j, row
        self.xa, self.xb, self.lam_r, self.cheap, self.coeffs = xa, xb, lam_r, cheap, coeffs
        self._value: fmpq | None = None
        self._close: arb | None = None

    def value(self) -> fmpq:
        if self._value is None:
            self._value = self.search.full_bound(self)
        return self._value

    def close(self) -> arb:
        """A ball whose upper end is ``>= value() - delta Lambda_a`` (an ``arb`` point).

        As ``cheap``, with the sum ``sum_k |c_k| omega_k`` replaced by :func:`_sup_taylor_above`
        of the coefficient enclosures: the largest piece of :func:`_sup_taylor` up to the radii of
        the bound's own coefficients (``eps_terms`` in ``extra``) and its rounding (relative
        ``2^-prec`` of terms at most a fixed multiple of the supremum of a cubic: within the
        factor ``1 + 2^-16``).
        """
        if self._close is None:
            total = _sup_taylor_above(self.coeffs) + self.lv.extra + self.lam_r.upper()
            self._close = (total * _UP_SLACK).upper()
        return self._close

    def floor(self) -> arb:
        """A ball whose lower end is ``<= value() - delta Lambda_a``.

        ``max |p(+-c)| = |E(c^2)| + |c O(c^2)|`` (``p(u) = E(u^2) + u O(u^2)``) at the centre
        ``c = 7/16`` of the outer pieces, whose values the bound is at least.
        """
        c = self.coeffs
        at_ends = _horner(c[0::2], _EDGE_SQUARED).abs_lower()
        if len(c) > 1:
            at_ends = at_ends + (_horner(c[1::2], _EDGE_SQUARED) * _EDGE).abs_lower()
        return (at_ends + self.lam_r.mid()) * _DOWN_SLACK

    def at_least(self, lower: fmpq, threshold: arb) -> bool:
        """``value() >= lower``; ``threshold`` encloses ``lower - delta Lambda_a``."""
        if self.cheap < threshold:
            return False
        if self.floor() >= threshold:
            return True
        if self.close() < threshold:
            return False
        return self.value() >= lower  # decided by the exact bound: a float estimate never prunes a cell


_DOWN_SLACK = arb(1 - fmpq(1, 2**60))
_UP_SLACK = arb(1 + fmpq(1, 2**16))


def _lazy_max(bounds: list[_Bound], start: fmpq, data_err: fmpq) -> fmpq:
    """``max(start, max(b.value() for b in bounds))``, computing only the values that can matter."""
    best = start
    skip = arb(best - data_err)  # the same ball as before, made once per value of best
    # the cells that cheap leaves open, likely largest first (cheap is within about one per cent
    # of the bound): only the order of the work, every skip is one of the proven tests below
    open_ = sorted((b for b in bounds if not b.cheap <= skip), key=lambda b: float(b.cheap), reverse=True)
    for bound in open_:
        if bound.cheap <= skip or bound.close() <= skip:  # value() <= close() + data_err <= best
            continue
        v = bound.value()
        if v > best:
            best = v
            skip = arb(best - data_err)
    return best


class _Position:
    """Where a refined cell stood in the list of cells chosen for refinement.

    The chosen list is: candidates by ``(-point value, j)``, then the other cells by
    ``(-bound, j)`` (or one list by ``(-point value, j)``); the bounds of the others are computed
    only if two positions are compared (a tie of the lower end, see :func:`_update_lower`).
    """

    __slots__ = ("group", "key", "bound")

    def __init__(self, group: int, key: tuple[fmpq | int, int], bound: _Bound | None = None) -> None:
        self.group, self.key, self.bound = group, key, bound

    def sort_key(self) -> tuple[int, fmpq | int, int]:
        if self.bound is not None:
            return (self.group, -self.bound.value(), self.key[1])
        return (self.group, self.key[0], self.key[1])

    def __lt__(self, other: _Position) -> bool:
        return self is not other and self.sort_key() < other.sort_key()

    def __eq__(self, other: object) -> bool:
        return self is other

    def __hash__(self) -> int:
        return id(self)


#: The order of a cell within its level: the position of its parent and which child it is.
_Rank = tuple[_Position, int]


class _Leaf:
    """An evaluated cell: window, bound, node lower ends ``(value, x)`` and rank.

    ``low`` is the largest of ``lows`` (``None`` if none), ``key`` the same plus
    ``delta Lambda_a`` (the same for every node) as an exact ``arb``: lower ends are ordered by
    their keys (exact comparisons of dyadic points, much faster than those of ``fmpq``).
    """

    __slots__ = ("j", "window", "row", "bound", "lows", "low", "key", "rank")

    def __init__(
        self,
        cell: _Cell,
        bound: _Bound,
        lows: list[tuple[fmpq, fmpq]],
        low: fmpq | None,
        key: arb | None,
    ) -> None:
        self.j, self.window, self.row, self.rank = cell
        self.bound, self.lows, self.low, self.key = bound, lows, low, key


class _Search:
    """The state of one :func:`max_limit_error` search: exact values, node cache, cell bounds."""

    def __init__(
        self,
        scheme: _Scheme,
        g: SampledFunction,
        h: Fraction,
        x0: Fraction,
        interval: tuple[Fraction, Fraction],
        s0: int,
        data_err: Fraction,
        prec: int,
        cells_x: tuple[fmpq, fmpq],
    ) -> None:
        self.scheme, self.g, self.s0 = scheme, g, s0
        self.h_q = _fmpq(h)
        self.c0 = _fmpq(x0) - self.h_q * _fmpq(scheme.tau)  # x(t) = c0 + h t
        self.xa, self.xb = interval
        self.data_err_q = _fmpq(data_err)
        self.lam_a_arb = _arb(scheme.lam_a)
        self.tail_factor = 2 ** (scheme.deg + 1) * math.factorial(scheme.deg + 1)
        self.nodes: dict[int, _Node] = {}  # this level's nodes, by index
        self.previous: dict[int, _Node] = {}  # the level above: node i there is node m i here
        # |g^(k)|, k = 0..d+1, on every cell of every level (they all lie in the level-0 cells)
        everywhere = g.derivatives(arb(cells_x[0]).union(arb(cells_x[1])), scheme.deg + 1)
        self.sup_g = [abs(v).upper() * arb(1 + fmpq(1, 2**10)) for v in everywhere]
        self.eps = arb(
            fmpq(1, 2 ** (prec // 2))
        )  # relative size of the radii of the full bound's coefficients

    def xq(self, i: int, den: int) -> fmpq:
        """``x`` of the level-0 index ``t = i / den``."""
        return self.c0 + self.h_q * fmpq(i, den)

    def children(self, chosen: list[tuple[_Leaf, _Position]], c_lo: int, c_hi: int) -> list[_Cell]:
        """The children ``m j + r`` in ``[c_lo, c_hi]`` of the chosen cells, each with its
        functionals (one exact product with :attr:`_Scheme.children`); a child's window is made
        from its parent's (:attr:`_Scheme.steps`) only if the child is chosen in turn."""
        sch = self.scheme
        if not chosen:
            return []
        m, width = sch.arity, 2 * sch.wr + 2
        n_cols = sch.functionals.ncols()
        windows = self.windows([leaf.window for leaf, _ in chosen])
        ents = (fmpz_mat(len(chosen), width, [v for w in windows for v in w]) * sch.children).entries()
        out: list[_Cell] = []
        for idx, ((leaf, position), window) in enumerate(zip(chosen, windows)):
            base = idx * m * n_cols
            for r in range(m):
                child = m * leaf.j + r
                if c_lo <= child <= c_hi:
                    out.append(
                        (child, (window, r), ents[base + r * n_cols : base + (r + 1) * n_cols], (position, r))
                    )
        return out

    def windows(self, cells: list[_Window]) -> list[list[fmpz]]:
        """The windows themselves: from the parents' by one product per child index ``r``."""
        sch = self.scheme
        width = 2 * sch.wr + 2
        out: list[list[fmpz] | None] = [w if isinstance(w, list) else None for w in cells]
        for r, step in enumerate(sch.steps):
            todo = [i for i, w in enumerate(cells) if isinstance(w, tuple) and w[1] == r]
            if todo:
                parents = [v for i in todo for v in cast(tuple[list[fmpz], int], cells[i])[0]]
                ents = (fmpz_mat(len(todo), width, parents) * step).entries()
                for k, i in enumerate(todo):
                    out[i] = ents[k * width : (k + 1) * width]
        return [w for w in out if w is not None]

    def next_level(self) -> None:
        self.previous, self.nodes = self.nodes, {}

    def add_nodes(self, lv: _Level, cells: list[_Cell]) -> None:
        """Both nodes of every cell into :attr:`nodes`: node ``t = i / m^K`` of cell ``j`` is
        ``i = j`` or ``j + 1``, with ``f~ = f_num / node_den`` there (``f_num`` the cell's first or
        second functional; the nodes of the level above are reused)."""
        nodes, previous, m = self.nodes, self.previous, self.scheme.arity
        g, data_err = self.g, self.data_err_q
        exact, ball = g.exact, g.ball
        x_num, x_step, x_den = lv.node_x
        i_first, i_last = lv.node_range
        node_den = lv.node_den_arb
        for cell in cells:
            j, row = cell[0], cell[2]
            for i, f_num in ((j, row[0]), (j + 1, row[1])):
                if i in nodes:
                    continue
                hit = previous.get(i // m) if i % m == 0 else None  # the same point, one level up
                if hit is not None:
                    nodes[i] = hit
                    continue
                x = fmpq(x_num + x_step * i, x_den)  # = c0 + node_step i
                if not i_first <= i <= i_last:  # outside the interval: no lower end
                    nodes[i] = (x, None)
                    continue
                f_val = arb(f_num) / node_den  # = arb(fmpq(f_num, node_den)), bit for bit, without the gcd
                err_ball = abs(f_val - arb(exact(x))) if exact is not None else abs(f_val - ball(arb(x)))
                key = err_ball.abs_lower()
                low = key.fmpq()
                nodes[i] = (x, (low - data_err if data_err else low, key))

    def level_constants(self, level: int) -> _Level:
        sch, deg = self.scheme, self.scheme.deg
        m = sch.arity
        scale = self.s0 * sch.den**level
        hd = arb(self.h_q / m**level)
        hd_pows = [arb(1)]
        for _ in range(deg + 1):
            hd_pows.append(hd_pows[-1] * hd)
        half_step = self.h_q / (2 * m**level)
        q_dens = [qd * scale for qd in sch.q_dens]
        # the remainder term, and 2 eps sum_k omega_k |h_K^k g^(k)| / k! for the radii (see evaluate)
        hd_abs = [abs(v).upper() for v in hd_pows]
        extra = hd_abs[deg + 1] * self.sup_g[deg + 1] / self.tail_factor
        for k in range(deg + 1):
            extra = extra + 2 * self.eps * _OMEGA[k] * hd_abs[k] * self.sup_g[k] / math.factorial(k)
        centre0 = self.c0 + half_step
        c0, node_step = _fraction(self.c0), _fraction(self.h_q) / m**level
        node_x = (
            c0.numerator * node_step.denominator,
            node_step.numerator * c0.denominator,
            c0.denominator * node_step.denominator,
        )
        return _Level(
            level=level,
            node_den_arb=arb(scale * sch.phi_den),
            node_x=node_x,
            node_range=(math.ceil((self.xa - c0) / node_step), math.floor((self.xb - c0) / node_step)),
            res_den=arb(sch.res_den * scale),
            q_dens=q_dens,
            inv_c_dens=[1 / arb(qd * math.factorial(k)) for k, qd in enumerate(q_dens)],
            hd_pows=hd_pows,
            centre0=centre0,
            step=2 * half_step,
            centre0_arb=arb(centre0),
            step_arb=arb(2 * half_step),
            extra=extra,
        )

    def evaluate(self, level: int, cells: list[_Cell]) -> list[_Leaf]:
        """Each cell with the enclosures of its bound and the lower ends of its nodes in the interval.

        All the exact integer work of the level (node values, residuals, Taylor coefficients)
        is one product of the windows with :attr:`_Scheme.functionals`.  The bound itself is left
        to :meth:`full_bound`; here only enclosures of it (:class:`_Bound`).  Let
        ``p(u) = sum_k c_k u^k`` be the Taylor polynomial of ``Q - g`` at the centre, in the cell
        variable ``|u| <= 1/2``; ``c_k`` is enclosed from the Taylor coefficients of ``g`` at the
        centre (:meth:`SampledFunction.taylor_balls_many`, once for all cells of the level);
        ``lam_r = Lambda_a r`` is computed as in the bound.  Horner's rule in ball arithmetic
        gives ``|p(c)| + w |p'(piece)| <= |c_0 + c_2 c^2| + sum_(k != 0, 2) |c_k| |c|^k +
        w sum_k k |c_k| (|c| + w)^(k-1)`` up to rounding on the piece of centre ``c``, and
        ``|c_0 + c_2 c^2| <= e := max(|c_0|, |c_0 + c_2 (7/16)^2|)`` (it is linear in ``c^2``), so

        ``bound - delta Lambda_a <= (e + sum_(k >= 1) |c_k| omega_k + rem + eps_terms + |lam_r|) (1 + 2^-16)``

        with ``omega_k`` the largest ``|c|^k + w k (|c| + w)^(k-1)`` over the 8 pieces (for ``k = 2``
        only the second term, ``w``: the first is in ``e``), ``rem`` the Taylor remainder bounded
        by ``|g^(d+1)|`` over all cells, and ``eps_terms`` ``2^(-prec/2)`` times the sizes of the
        terms of the bound's own coefficients (their radii are ``~2^-prec`` of those); and, as the
        bound is at least its value on the outer pieces,
        ``bound - delta Lambda_a >= max |p(+-7/16)| + mid(lam_r)``.
        """
        sch, g = self.scheme, self.g
        deg, n_res = sch.deg, sch.n_res
        lv = self.level_constants(level)
        qb = 2 + n_res
        lam_a_arb = self.lam_a_arb
        split = deg >= 2  # p has a term c_2 u^2 (then e is not |c_0|)
        omega = (_OMEGA_SPLIT if split else _OMEGA)[1:]
        hd, inv_c_dens, res_den, extra = lv.hd_pows[1], lv.inv_c_dens, lv.res_den, lv.extra
        centre0, step = lv.centre0_arb, lv.step_arb
        out = []
        nodes = self.nodes
        self.add_nodes(lv, cells)
        all_series = g.taylor_balls_many([centre0 + step * cell[0] for cell in cells], hd, deg)
        for cell, series in zip(cells, all_series):
            j, row = cell[0], cell[2]
            xa, end_a = nodes[j]
            xb, end_b = nodes[j + 1]
            low: fmpq | None
            key: arb | None
            if end_a is None:
                lows, (low, key) = ([], (None, None)) if end_b is None else ([(end_b[0], xb)], end_b)
            elif end_b is None:
                lows, (low, key) = [(end_a[0], xa)], end_a
            else:
                lows = [(end_a[0], xa), (end_b[0], xb)]
                low, key = end_b if end_b[1] > end_a[1] else end_a
            residuals = row[2:qb]
            largest, smallest = max(residuals), min(residuals)
            lam_r = lam_a_arb * (arb(largest if largest >= -smallest else -smallest) / res_den)
            total = extra + lam_r.upper()  # lam_r >= 0
            coeffs = [arb(q) * inv - t for q, inv, t in zip(row[qb:], inv_c_dens, series)]
            head = coeffs[0].abs_upper()
            if split:
                edge = (coeffs[0] + coeffs[2] * _EDGE_SQUARED).abs_upper()
                head = edge if edge > head else head
            total = total + head
            for ck, w in zip(coeffs[1:], omega):
                total = total + ck.abs_upper() * w
            cheap = (total * _UP_SLACK).upper()
            bound = _Bound(self, lv, j, row[qb:], xa, xb, lam_r, cheap, coeffs)
            out.append(_Leaf(cell, bound, lows, low, key))
        return out

    def full_bound(self, b: _Bound) -> fmpq:
        """The bound of the module docstring for one cell (``arb``; its upper end as ``fmpq``)."""
        g, lv, deg = self.g, b.lv, self.scheme.deg
        gd = g.derivatives(arb(lv.centre0 + lv.step * b.j), deg)
        q = [arb(b.row[k]) / arb(lv.q_dens[k]) - lv.hd_pows[k] * gd[k] for k in range(deg + 1)]
        top = g.nth_derivative_ball(arb(b.xa).union(arb(b.xb)), deg + 1)
        remainder = abs(lv.hd_pows[deg + 1] * top) / self.tail_factor
        total = _sup_taylor(q) + remainder + b.lam_r
        return _fmpq_upper(total) + self.data_err_q


def _update_lower(leaves: list[_Leaf], lower: fmpq, argmax: fmpq) -> tuple[fmpq, fmpq]:
    """The largest node lower end of the level if it exceeds ``lower``, at the first node (in the
    order of the chosen cells, each cell's left node first) that attains it."""
    best_val: fmpq | None = None  # the largest lower end (found by the keys: the same order)
    best_key: arb | None = None
    for leaf in leaves:
        key = leaf.key
        if key is not None and (best_key is None or key > best_key):
            best_val, best_key = leaf.low, key
    if best_val is None or not best_val > lower:
        return lower, argmax
    best = [
        (leaf.rank, k, x)
        for leaf in leaves
        if leaf.key is not None and leaf.key == best_key
        for k, (value, x) in enumerate(leaf.lows)
        if value == best_val
    ]
    return best_val, min(best, key=lambda t: (t[0], t[1]))[2]


def max_limit_error(
    mask: Mask,
    g: SampledFunction,
    h: Fraction,
    interval: tuple[Fraction, Fraction],
    *,
    x0: Fraction = Fraction(0),
    digits: int = 4,
    prec: int = 256,
    margin: Fraction = Fraction(1, 20),
    stable_levels: int = 3,
    max_levels: int = 30,
    max_cells: int = 8000,
    lebesgue_level: int = 4,
) -> SupremumResult:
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
    # the search allocates many small acyclic objects: the cyclic garbage collector would only
    # walk them (and everything else alive in the process) again and again
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        return _max_limit_error(
            mask,
            g,
            h,
            interval,
            x0=x0,
            digits=digits,
            prec=prec,
            margin=margin,
            stable_levels=stable_levels,
            max_levels=max_levels,
            max_cells=max_cells,
            lebesgue_level=lebesgue_level,
        )
    finally:
        if was_enabled:
            gc.enable()


def _max_limit_error(
    mask: Mask,
    g: SampledFunction,
    h: Fraction,
    interval: tuple[Fraction, Fraction],
    *,
    x0: Fraction,
    digits: int,
    prec: int,
    margin: Fraction,
    stable_levels: int,
    max_levels: int,
    max_cells: int,
    lebesgue_level: int,
) -> SupremumResult:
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
    x_of = _fmpq(x0 - h * sch.tau)
    search = _Search(
        sch,
        g,
        h,
        x0,
        (xa, xb),
        s0,
        delta * sch.lam_a,  # |f - f~| <= delta Lambda_a everywhere
        prec,
        (x_of + _fmpq(h) * j_first, x_of + _fmpq(h) * (j_last + 1)),
    )
    zero = fmpq(0)

    # level 0 cells, in order of j
    level = 0
    data_z = [fmpz(v) for v in data]
    windows = [data_z[j - wr - n_lo : j + 2 + wr - n_lo] for j in range(j_first, j_last + 1)]
    n_cols = sch.functionals.ncols()
    rows = (fmpz_mat(len(windows), 2 * wr + 2, [v for w in windows for v in w]) * sch.functionals).entries()
    cells: list[_Cell] = [
        (j, w, rows[idx * n_cols : (idx + 1) * n_cols], (_Position(0, (j, j)), 0))
        for idx, (j, w) in enumerate(zip(range(j_first, j_last + 1), windows))
    ]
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
        leaves = search.evaluate(level, cells)
        lower, argmax = _update_lower(leaves, lower, argmax)
        total_cells += len(leaves)
        search.next_level()
        # prune cells that provably cannot hold the maximum
        threshold = arb(lower - search.data_err_q)
        alive = [leaf for leaf in leaves if leaf.bound.at_least(lower, threshold)]
        if sch.lam_d1 is not None:
            upper = _lazy_max(
                [leaf.bound for leaf in alive], max(frozen_upper, max(lower, zero)), search.data_err_q
            )
        lower_f = _fraction(lower)
        history.append((level, lower_f, None if upper is None else _fraction(upper), len(leaves)))
        text = significant_digits(lower_f, digits)
        stable = stable + 1 if text == last_text else 0
        last_text = text
        if upper is not None and lower <= 0 and upper <= fmpq(1, 2 ** (prec // 2)):
            status, n_digits, conv = "proven", 0, None  # zero up to the working precision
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
        frozen_upper = _lazy_max([leaf.bound for leaf in others], frozen_upper, search.data_err_q)
        # children [c, c + 1] / m^(K+1) that meet [ta, tb]: c + 1 >= ta m^(K+1) and c <= tb m^(K+1)
        cells = search.children(
            chosen, math.ceil(ta * m ** (level + 1)) - 1, math.floor(tb * m ** (level + 1))
        )
        level += 1
        if not cells:
            status, n_digits = "proven" if upper is not None else "converged", digits
            break
    return SupremumResult(
        lower=max(_fraction(lower), Fraction(0)),
        upper=None if upper is None else _fraction(upper),
        argmax=_fraction(argmax),
        status=status,
        digits=n_digits,
        converged_levels=conv,
        levels=level,
        cells=total_cells,
        history=tuple(history),
        seconds=time.perf_counter() - started,
    )


def _choose(
    alive: list[_Leaf], lower: fmpq, margin: fmpq, hopeless: bool, budget: int
) -> tuple[list[tuple[_Leaf, _Position]], list[_Leaf]]:
    """The cells to refine (with their positions in that list), and the others (whose bounds stay).

    Candidates first (point values within the relative ``margin``, which shrinks with the cell
    width, of the current maximum); then -- while a proof is still within reach (not
    ``hopeless``) -- the cells with the largest bounds, ``budget`` cells in all.
    """
    threshold = lower * (1 - margin)
    is_cand = [leaf.low is not None and leaf.low > 0 and leaf.low >= threshold for leaf in alive]
    cand = sorted(
        (leaf for leaf, flag in zip(alive, is_cand) if flag), key=lambda leaf: (-_low(leaf), leaf.j)
    )
    if len(cand) > budget:  # keep the best candidates; the others keep their bounds
        kept = {leaf.j for leaf in cand[:budget]}
        is_cand = [flag and leaf.j in kept for leaf, flag in zip(alive, is_cand)]
        cand = cand[:budget]
    chosen = [(leaf, _Position(0, (-_low(leaf), leaf.j))) for leaf in cand]
    if hopeless and cand:
        return chosen, [leaf for leaf, flag in zip(alive, is_cand) if not flag]
    if hopeless:  # nothing stands out yet (e.g. every value so far is 0): refine the largest
        ranked = sorted(alive, key=lambda leaf: (-_low(leaf), leaf.j))
        return [(leaf, _Position(2, (-_low(leaf), leaf.j))) for leaf in ranked[:budget]], ranked[budget:]
    others = [leaf for leaf, flag in zip(alive, is_cand) if not flag]
    room = max(0, budget - len(cand))
    if len(others) > room:  # the budget binds: the largest bounds are refined
        others.sort(key=lambda leaf: (-leaf.bound.value(), leaf.j))
    return chosen + [(leaf, _Position(1, (0, leaf.j), leaf.bound)) for leaf in others[:room]], others[room:]


def _low(leaf: _Leaf) -> fmpq:
    return leaf.low if leaf.low is not None else fmpq(-1)


def _generation_functionals(
    offsets: list[int], deg: int, phi: list[int], phi_lo: int, dphi: int
) -> tuple[list[list[int]], int, list[list[int]], list[int]]:
    """Linear maps of the window values (offsets from the cell start ``j``) for the generation bound.

    A least-squares polynomial ``P`` of degree ``deg`` is fitted to the window; returned are the
    residual rows ``v_o - P(o)`` (integers over one denominator) and the rows of
    ``Q^(k)(1/2)``, ``Q = sum_i mu_i P^(i)/i!`` with ``mu_i = sum_n (-n)^i phi(n)``, each over
    its own denominator.  Exact rational linear algebra (python-flint ``fmpq_mat``).
    """
    n = len(offsets)
    vander = flint.fmpq_mat([[o**i for i in range(deg + 1)] for o in offsets])  # n x (deg + 1)
    coef = (vander.transpose() * vander).solve(vander.transpose())  # P's coefficients
    residual = flint.fmpq_mat([[int(r == c) for c in range(n)] for r in range(n)]) - vander * coef
    # P^(l)(1/2) = sum_i coef_i perm(i, l) (1/2)^(i - l)
    half = fmpq(1, 2)
    p_rows = [
        [
            sum((coef[i, r] * math.perm(i, j) * half ** (i - j) for i in range(j, deg + 1)), fmpq(0))
            for r in range(n)
        ]
        for j in range(deg + 1)
    ]
    mu = [fmpq(sum((-(phi_lo + idx)) ** k * v for idx, v in enumerate(phi)), dphi) for k in range(deg + 1)]
    q_rows = [
        [
            sum((mu[i] / math.factorial(i) * p_rows[k + i][r] for i in range(deg + 1 - k)), fmpq(0))
            for r in range(n)
        ]
        for k in range(deg + 1)
    ]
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
    tail = [h[1] for h in history[-(levels + 1) :]]
    for n in range(30, 0, -1):
        if len({significant_digits(v, n) for v in tail}) == 1:
            return n
    return 0
