"""Polynomial generation, reproduction and approximation order (exact).

- :func:`generation_degree` -- ``factor_power - 1`` (Strang--Fix; Alshammari Sect. 3.2).
- :func:`limit_of_polynomial` -- exact coefficients of ``S_a^inf q^0`` for samples ``q(j)``
  (Alshammari Theorem 1 is tested with it).
- :func:`reproduces` -- does the limit of ``q(j)`` equal ``q(x - tau)`` for ``q = x^d``, with
  ``tau`` the centre of :meth:`~subdiv.mask.Mask.moment_centre` (``tau = 0`` for masks centred on 0)?
- :func:`reproduction_degree`, :func:`approximation_order` (``reproduction degree + 1``).

Polynomials are coefficient lists, low to high, as in :mod:`numpy.polynomial`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from fractions import Fraction
from typing import TYPE_CHECKING

from . import _arith
from .errors import SubdivError, SumRuleError
from .limit import basic_limit_at_integers, basic_limit_ints, limit_values
from .mask import Mask
from .refine import Sequence

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import RationalLike

__all__ = [
    "generation_degree",
    "limit_of_polynomial",
    "reproduces",
    "reproduction_degree",
    "approximation_order",
    "poly_eval",
]


def poly_eval(coeffs: Iterable[RationalLike], point: Fraction | int) -> Fraction:
    """Horner evaluation of ``sum_k coeffs[k] point^k``.

    Examples
    --------
    >>> poly_eval([1, 0, 2], Fraction(1, 2))
    Fraction(3, 2)
    """
    total = Fraction(0)
    for c in reversed(list(coeffs)):
        total = total * point + Fraction(c)
    return total


def generation_degree(mask: Mask) -> int:
    """Degree of polynomials the scheme generates: ``factor_power - 1`` (``-1`` if (2.8) fails)."""
    if not mask.satisfies_sum_rules():
        return -1
    return mask.factor_power() - 1


def _interpolate(xs: list[Fraction], ys: list[Fraction]) -> list[Fraction]:
    """Exact Newton interpolation, returned as monomial coefficients low to high."""
    n = len(xs)
    coef = list(ys)
    for j in range(1, n):
        for i in range(n - 1, j - 1, -1):
            coef[i] = (coef[i] - coef[i - 1]) / (xs[i] - xs[i - j])
    poly = [Fraction(0)] * n
    for k in range(n - 1, -1, -1):
        # poly = poly * (x - xs[k]) + coef[k]
        new = [Fraction(0)] * n
        for i, p in enumerate(poly[:-1]):
            new[i + 1] += p
            new[i] -= p * xs[k]
        new[0] += coef[k]
        poly = new
    return poly


def limit_of_polynomial(mask: Mask, polynomial: Iterable[RationalLike]) -> list[Fraction]:
    """Exact coefficients (low to high) of the limit ``f`` of the samples ``lam_j = q(j)``,
    ``q`` the ``polynomial`` (coefficients low to high).

    ``f`` is found from its values at the integers and checked at the level-1 points; a
    :class:`SubdivError` says so if ``f`` is not a polynomial of degree ``deg q`` there.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> [str(c) for c in limit_of_polynomial(alshammari_rules("3/4"), [0, 0, 1])]   # x^2 + (7 psi0/24) * 2
    ['7/16', '0', '1']
    """
    q = [Fraction(c) for c in polynomial]
    deg = len(q) - 1
    mask.require_sum_rules()
    phi = basic_limit_at_integers(mask)
    radius = len(mask) + 2 * deg + 6
    data = Sequence.from_values([poly_eval(q, Fraction(j)) for j in range(-radius, radius + 1)], -radius)
    f0 = limit_values(mask, data, 0, phi=phi)
    f1 = limit_values(mask, data, 1, phi=phi)
    pts0 = f0.points(0, mask.arity)
    if len(pts0) < deg + 2:
        raise SubdivError("too few determined points to identify the limit polynomial")
    coeffs = _interpolate(pts0[: deg + 1], list(f0.values[: deg + 1]))
    for x, y in list(zip(pts0, f0.values)) + list(zip(f1.points(1, mask.arity), f1.values)):
        if poly_eval(coeffs, x) != y:
            raise SubdivError(f"limit of degree-{deg} samples is not a polynomial of degree {deg}")
    return coeffs


def _shifted_monomial(d: int, tau: Fraction) -> list[Fraction]:
    from math import comb

    return [Fraction(comb(d, k)) * (-tau) ** (d - k) for k in range(d + 1)]


def reproduces(mask: Mask, degree: int) -> bool:
    """True if samples of ``x^degree`` at the integers have limit ``(x - tau)^degree`` exactly.

    Examples
    --------
    >>> from subdiv.families import bspline, deslauriers_dubuc
    >>> reproduces(bspline(3), 1), reproduces(bspline(3), 2)
    (True, False)
    >>> reproduces(deslauriers_dubuc(4, 3), 3)
    True
    """
    if not _arith.ENABLED:
        return _reproduces_fraction(mask, degree)
    if degree > generation_degree(mask):
        return False
    return _reproduces_integers(mask, degree)


def _reproduces_fraction(mask: Mask, degree: int) -> bool:
    """:func:`reproduces` through exact Fraction limits (reference for the tests)."""
    if degree > generation_degree(mask):
        return False
    q = [Fraction(0)] * degree + [Fraction(1)]
    try:
        f = limit_of_polynomial(mask, q)
    except SubdivError:
        return False
    return f == _shifted_monomial(degree, mask.moment_centre())


def _reproduces_integers(mask: Mask, degree: int) -> bool:
    """:func:`reproduces` (for ``degree <= generation degree``) in integers.

    The Fraction version interpolates the limit values at the integers, checks all level-0 and
    level-1 values against the interpolant and compares it with ``(x - tau)^d``; that holds iff
    every one of those values equals ``(x - tau)^d``, which is checked here directly."""
    phi = basic_limit_ints(mask)
    if phi is None:
        return False
    phiv, p_den, phi_start = phi
    nums, den = mask.integer_form
    m, low = mask.arity, mask.offset
    d = degree
    radius = len(nums) + 2 * d + 6
    data = [j**d for j in range(-radius, radius + 1)]
    n = len(data)
    k = len(phiv)
    if n < k:
        return False
    # tau = a'(1) / a(1) / (m - 1)
    total = sum(nums)
    if total == 0:
        raise SumRuleError("mask sums to zero; the basic limit function has no centre")
    tau = Fraction(sum((low + i) * c for i, c in enumerate(nums)), total * (m - 1))
    t_num, t_den = tau.numerator, tau.denominator
    # level 0: f(x) = sum_j data_j phi(x - j), valid part (only the values compared are formed)
    start0 = -radius + phi_start + k - 1
    count0 = n - k + 1
    if count0 < d + 2:
        return False
    scale0 = t_den**d
    for i in _enough_points(count0, 1, start0, d):
        v = sum(phiv[t] * data[k - 1 + i - t] for t in range(k))
        if v * scale0 != p_den * ((start0 + i) * t_den - t_num) ** d:
            return False
    # level 1: one determined refinement step, then the valid convolution with phi
    length = len(nums)
    first = m * (-radius) + low
    lo, hi = max(length - m, 0), m * n
    if hi <= lo:
        return False
    s1 = first + lo
    n1 = hi - lo
    if n1 < k:
        return False

    def refined(u: int) -> int:  # entry u of the full refinement sum_beta data_beta A_(u - m beta)
        b_lo, b_hi = max(0, -((length - 1 - u) // m)), min(n - 1, u // m)
        return sum(data[b] * nums[u - m * b] for b in range(b_lo, b_hi + 1))

    start1 = s1 + phi_start + k - 1
    scale1 = (m * t_den) ** d
    rhs = den * p_den
    for i in _enough_points(n1 - k + 1, m, start1, d):
        v = sum(phiv[t] * refined(lo + k - 1 + i - t) for t in range(k))
        if v * scale1 != rhs * ((start1 + i) * t_den - m * t_num) ** d:
            return False
    return True


def _enough_points(count: int, m: int, start: int, d: int) -> list[int]:
    """Positions to compare in a window of ``count`` fully determined limit values.

    At level 0 the values ``f(i) = sum_t phi_t (i - t)^d`` are a polynomial of degree ``<= d`` in
    ``i``; at level 1 they are one such polynomial in ``q`` per residue class ``i = m q + r``
    (the refined samples are).  So ``f == (x - tau)^d`` on the whole window iff it holds at
    ``d + 1`` points of each class (all of a class if it has fewer): the same answer as checking
    every value, as the Fraction version does."""
    out = []
    for r in range(m):
        first = (r - start) % m
        out += list(range(first, count, m))[: d + 1]
    return sorted(out)


def reproduction_degree(mask: Mask) -> int:
    """Largest ``d`` such that all of ``1, x, ..., x^d`` are reproduced (``-1`` if none, e.g.
    when the sum rules fail)."""
    return _reproduction_degree(mask, reproduces)


def _reproduction_degree_fraction(mask: Mask) -> int:
    return _reproduction_degree(mask, _reproduces_fraction)


def _reproduction_degree(mask: Mask, test: Callable[[Mask, int], bool]) -> int:
    top = generation_degree(mask)
    d = -1
    while d + 1 <= top and test(mask, d + 1):
        d += 1
    return d


def approximation_order(mask: Mask) -> int:
    """``reproduction_degree + 1``: the order of a stationary scheme (Alshammari Sect. 2)."""
    return reproduction_degree(mask) + 1
