r"""Smoothness of subdivision limits, bracketed from both sides.

Sufficient side (exact, rational arithmetic):

- :func:`iterated_symbol` -- :math:`c(z)\, c(z^m) \cdots c(z^{m^{L-1}})`, the symbol of :math:`S_c^L`.
- :func:`power_norm` -- :math:`\|S_c^L\|_\infty` exactly.
- :func:`certify_smoothness` -- the largest :math:`k` for which
  :math:`\|\frac{1}{m^L} S_{d^{(k+1)}}^L\|_\infty < 1` for some :math:`L \leq` ``max_L``
  (:math:`d^{(k+1)}` the divided-difference mask, Pitolli (2.14); Alshammari Theorems 2-4), i.e.
  :math:`S_{d^{(k)}}` converges and the limit is :math:`C^k`.
- :func:`contractivity_interval_l1` -- for a family affine in one parameter, the exact
  rational open interval of parameters where the ``L = 1`` test certifies ``C^k``.
- :func:`certified_interval` -- the (numerical, bisected) interval where the test with
  ``L <= max_L`` certifies ``C^k``.

Necessary side (floating point):

- :func:`subdivision_matrices` -- :math:`T_\varepsilon = (c_{m i + \varepsilon - j})_{i,j}` on the invariant window.
- :func:`spectral_lower_bound` -- :math:`\max \rho(T_{\varepsilon_1} \cdots T_{\varepsilon_p})^{1/p}` over
  products of length :math:`p \leq` ``max_length``, a lower bound for the joint spectral radius.
- :func:`smoothness_upper_bound` -- the largest ``k`` not excluded: ``C^k`` is impossible when
  the factor power is ``<= k`` or when the spectral bound for ``m^k a/(1+z+...)^(k+1)`` is
  ``>= 1`` (then ``S_(d^k)`` cannot converge).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any, TypedDict

import numpy as np
import numpy.typing as npt

from . import _arith, _exact
from .errors import SubdivError
from .laurent import Laurent
from .limits import require_int
from .mask import Mask, box_chain

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import RationalLike

__all__ = [
    "iterated_symbol",
    "power_norm",
    "SmoothnessCertificate",
    "certify_smoothness",
    "difference_scheme_for_smoothness",
    "contractivity_interval_l1",
    "certified_interval",
    "subdivision_matrices",
    "subdivision_matrices_exact",
    "spectral_lower_bound",
    "smoothness_upper_bound",
]


def _iterated_symbols(mask: Mask, steps: int) -> Iterator[tuple[int, Laurent]]:
    """Yield ``(L, c(z) c(z^m) ... c(z^(m^(L-1))))`` for ``L = 1..steps`` (exact Laurent products)."""
    sym = mask.symbol
    result = sym
    for level in range(1, steps + 1):
        if level > 1:
            result = result * sym.dilate(mask.arity ** (level - 1))
        yield level, result


def iterated_symbol(mask: Mask, steps: int) -> Mask:
    """Mask of ``S_c^L`` (arity ``m^L``): symbol ``c(z) c(z^m) ... c(z^(m^(L-1)))``.

    Examples
    --------
    >>> c = Mask.from_coefficients("1/2 1/2", arity=2)
    >>> iterated_symbol(c, 2).coefficient_strings(), iterated_symbol(c, 2).arity
    (['1/4', '1/4', '1/4', '1/4'], 4)
    """
    steps = require_int(steps, "steps", minimum=1)
    symbol = mask.symbol
    for _, symbol in _iterated_symbols(mask, steps):  # noqa: B007  (keeps the last one)
        pass
    return Mask(symbol, mask.arity**steps)


def power_norm(mask: Mask, steps: int = 1) -> Fraction:
    """``||S_c^L||_inf = max_r sum |(c^[L])_(m^L j + r)|`` exactly (Alshammari Sect. 2 norm).

    Examples
    --------
    >>> power_norm(Mask.from_coefficients("1/3 1/3 1/3"), 1)
    Fraction(1, 3)
    """
    steps = require_int(steps, "steps", minimum=1)
    ints, den = mask.integer_form
    value = 0
    for _, value in _exact.power_residue_sums(ints, mask.offset, mask.arity, steps):  # noqa: B007  (keeps the last one)
        pass
    return Fraction(value, den**steps)


def difference_scheme_for_smoothness(mask: Mask, smoothness: int) -> Mask:
    """``c = (1/m) d^(k+1) = m^k a / (1+z+...+z^(m-1))^(k+1)`` for ``k = smoothness``: contractive
    iff the limit is ``C^k``."""
    k = smoothness
    return Mask(mask.quotient_by_box(k + 1) * Fraction(mask.arity) ** k, mask.arity)


@dataclass(frozen=True)
class SmoothnessCertificate:
    """Result of :func:`certify_smoothness`: ``certified_k = -1`` when not even ``C^0``."""

    certified_k: int
    L: int | None
    norm: Fraction | None

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready form ``{"certified_k", "L", "norm"}`` (norm as exact text)."""
        return {
            "certified_k": self.certified_k,
            "L": self.L,
            "norm": None if self.norm is None else f"{self.norm.numerator}/{self.norm.denominator}",
        }


def _first_contractive_level(c: Mask, max_L: int) -> tuple[int, Fraction] | None:
    if not _arith.ENABLED:
        return _first_contractive_level_fraction(c, max_L)
    ints, den = c.integer_form
    return _exact.first_contractive_level(ints, den, c.offset, c.arity, max_L)


def _first_contractive_level_fraction(c: Mask, max_L: int) -> tuple[int, Fraction] | None:
    """:func:`subdiv._exact.first_contractive_level` from the definition: the residue sums of
    ``|coefficients|`` of the iterated symbol, in Fractions (reference for the tests)."""
    for level, symbol in _iterated_symbols(c, max_L):
        norm = max(symbol.residue_sums(c.arity**level, absolute=True))
        if norm < 1:
            return level, norm
    return None


def certify_smoothness(mask: Mask, max_L: int = 8) -> SmoothnessCertificate:
    """Largest certified ``C^k`` with the ``L`` that certifies it.

    Tests ``||(1/m^L) S_(d^(k+1))^L||_inf < 1`` for ``k = factor_power-1, ..., 0`` and
    ``L = 1..max_L`` (Alshammari Theorem 2 with Pitolli (2.13)).  Sufficient, not necessary.

    Examples
    --------
    >>> from subdiv.families import bspline, alshammari_rules
    >>> certify_smoothness(bspline(3)).certified_k
    2
    >>> cert = certify_smoothness(alshammari_rules("3/4"))
    >>> cert.certified_k, cert.L
    (3, 1)
    """
    max_L = require_int(max_L, "max_L", minimum=1, maximum=16)
    if not _arith.ENABLED:
        return _certify_smoothness_fraction(mask, max_L)
    if not mask.satisfies_sum_rules():
        return SmoothnessCertificate(-1, None, None)
    chain = box_chain(mask)
    _, den = _exact.int_form(mask)
    m = mask.arity
    for k in range(len(chain) - 2, -1, -1):
        # c = m^k a / box^(k+1): integers chain[k+1] * m^k over den
        found = _exact.first_contractive_level([v * m**k for v in chain[k + 1]], den, mask.offset, m, max_L)
        if found is not None:
            return SmoothnessCertificate(k, found[0], found[1])
    return SmoothnessCertificate(-1, None, None)


def _certify_smoothness_fraction(mask: Mask, max_L: int = 8) -> SmoothnessCertificate:
    """:func:`certify_smoothness` in Fraction arithmetic (reference for the tests)."""
    if not mask._satisfies_sum_rules_fraction():
        return SmoothnessCertificate(-1, None, None)
    for k in range(mask._factor_power_fraction() - 1, -1, -1):
        c = Mask(mask._quotient_by_box_fraction(k + 1) * Fraction(mask.arity) ** k, mask.arity)
        found = _first_contractive_level_fraction(c, max_L)
        if found is not None:
            return SmoothnessCertificate(k, found[0], found[1])
    return SmoothnessCertificate(-1, None, None)


def _affine_parts(
    family: Callable[[Fraction], Mask], k: int
) -> tuple[int, list[Fraction], list[Fraction], int]:
    c0 = difference_scheme_for_smoothness(family(Fraction(0)), k)
    c1 = difference_scheme_for_smoothness(family(Fraction(1)), k)
    c2 = difference_scheme_for_smoothness(family(Fraction(2)), k)
    low = min(c0.offset, c1.offset, c2.offset)
    high = max(c0.support[1], c1.support[1], c2.support[1])
    u = [c0.symbol.coefficient(p) for p in range(low, high + 1)]
    v = [c1.symbol.coefficient(p) - c0.symbol.coefficient(p) for p in range(low, high + 1)]
    if any(u_ + 2 * v_ != c2.symbol.coefficient(p) for u_, v_, p in zip(u, v, range(low, high + 1))):
        raise SubdivError("family is not affine in its parameter")
    return low, u, v, c0.arity


def contractivity_interval_l1(
    family: Callable[[Fraction], Mask], smoothness: int
) -> tuple[Fraction | None, Fraction | None] | None:
    """Exact open interval of ``t`` where ``||(1/m) S_(d^(k+1))(t)||_inf < 1`` (``L = 1``), i.e.
    where ``C^k`` (``k = smoothness``) is certified with ``L = 1``.

    ``family(t)`` must be affine in ``t`` (checked) and divisible by ``(1+z+...)^(k+1)`` for
    every ``t``.  Returns ``(lo, hi)`` with ``None`` for an infinite end, or ``None`` if empty.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> contractivity_interval_l1(alshammari_rules, 3)      # Alshammari Theorem 4: 4/7 < psi0 < 1
    (Fraction(4, 7), Fraction(1, 1))
    """
    low, u, v, m = _affine_parts(family, smoothness)
    classes = [[j for j in range(len(u)) if (low + j) % m == r] for r in range(m)]
    breaks = sorted({-u[j] / v[j] for j in range(len(u)) if v[j] != 0})
    edges: list[Fraction | None] = [None, *breaks, None]
    pieces: list[tuple[Fraction | None, Fraction | None]] = []
    for a, b in zip(edges[:-1], edges[1:]):
        mid = _point_inside(a, b)
        lo, hi = a, b
        ok = True
        for cls in classes:
            # sum_j s_j (u_j + v_j t) < 1 on this piece
            su = sum((u[j] if u[j] + v[j] * mid >= 0 else -u[j]) for j in cls)
            sv = sum((v[j] if u[j] + v[j] * mid >= 0 else -v[j]) for j in cls)
            if sv == 0:
                if not su < 1:
                    ok = False
                continue
            root = (1 - su) / sv
            if sv > 0:
                hi = root if hi is None else min(hi, root)
            else:
                lo = root if lo is None else max(lo, root)
        if ok and (lo is None or hi is None or lo < hi):
            pieces.append((lo, hi))
    if not pieces:
        return None
    finite_lo = [p[0] for p in pieces if p[0] is not None]
    finite_hi = [p[1] for p in pieces if p[1] is not None]
    return (
        min(finite_lo) if len(finite_lo) == len(pieces) else None,
        max(finite_hi) if len(finite_hi) == len(pieces) else None,
    )


def _point_inside(lo: Fraction | None, hi: Fraction | None) -> Fraction:
    """A rational point of the open interval ``(lo, hi)`` (``None``: infinite end)."""
    if lo is None:
        return Fraction(0) if hi is None else hi - 1
    return lo + 1 if hi is None else (lo + hi) / 2


def _certifies(family: Callable[[Fraction], Mask], t: Fraction, k: int, max_L: int) -> bool:
    mask = family(t)
    if mask.factor_power() < k + 1 or not mask.satisfies_sum_rules():
        return False
    return _first_contractive_level(difference_scheme_for_smoothness(mask, k), max_L) is not None


def certified_interval(
    family: Callable[[Fraction], Mask],
    smoothness: int,
    lo: RationalLike,
    hi: RationalLike,
    *,
    max_L: int = 4,
    grid: int = 24,
    tol: RationalLike = Fraction(1, 1000),
) -> tuple[Fraction, Fraction, Fraction | None, Fraction | None] | None:
    """Numerical interval of parameters in ``[lo, hi]`` where ``C^k`` (``k = smoothness``) is
    certified with ``L <= max_L``.

    Scans ``grid + 1`` equispaced rational points, then bisects each end of the certified run
    down to ``tol``.  Each tested point is certified exactly; only the ends are approximate.
    Returns ``(inner_lo, inner_hi, outer_lo, outer_hi)``: certified at the inner ends, not at the
    outer ends (``None`` where the run reaches the scan boundary), or ``None`` if no point certifies.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> r = certified_interval(alshammari_rules, 3, 0, 2, max_L=1, grid=8, tol=Fraction(1, 64))
    >>> float(r[0]) > 4/7 > float(r[2]), float(r[1]) < 1 <= float(r[3])
    (True, True)
    """
    k = smoothness
    lo, hi, tol = Fraction(lo), Fraction(hi), Fraction(tol)
    pts = [lo + (hi - lo) * i / grid for i in range(grid + 1)]
    flags = [_certifies(family, t, k, max_L) for t in pts]
    if not any(flags):
        return None
    first = flags.index(True)
    last = len(flags) - 1 - flags[::-1].index(True)

    def bisect(good: Fraction, bad: Fraction) -> tuple[Fraction, Fraction]:
        while abs(bad - good) > tol:
            mid = (good + bad) / 2
            if _certifies(family, mid, k, max_L):
                good = mid
            else:
                bad = mid
        return good, bad

    if first > 0:
        inner_lo, outer_lo = bisect(pts[first], pts[first - 1])
    else:
        inner_lo, outer_lo = pts[0], None
    if last < grid:
        inner_hi, outer_hi = bisect(pts[last], pts[last + 1])
    else:
        inner_hi, outer_hi = pts[-1], None
    return inner_lo, inner_hi, outer_lo, outer_hi


def subdivision_matrices_exact(mask: Mask) -> list[list[list[Fraction]]]:
    """``T_eps = (c_(m i + eps - j))_(i,j=0..W-1)``, ``eps = 0..m-1`` (support shifted to ``[0, N]``,
    ``W = max(1, ceil(N/(m-1)))``), exact: level-``k+1`` values on a window from level-``k`` values.

    Examples
    --------
    >>> [[[str(x) for x in row] for row in t] for t in subdivision_matrices_exact(Mask.from_coefficients("1/3 1/3 1/3"))]
    [[['1/3']], [['1/3']], [['1/3']]]
    """
    m = mask.arity
    coeffs = list(mask.coefficients)
    n = len(coeffs) - 1
    width = max(1, -(-n // (m - 1)))
    mats = []
    for eps in range(m):
        t = [[Fraction(0)] * width for _ in range(width)]
        for i in range(width):
            for j in range(width):
                idx = m * i + eps - j
                if 0 <= idx <= n:
                    t[i][j] = coeffs[idx]
        mats.append(t)
    return mats


def subdivision_matrices(mask: Mask) -> list[npt.NDArray[np.float64]]:
    """:func:`subdivision_matrices_exact` in float64 (for spectral radii)."""
    return [
        np.array([[float(x) for x in row] for row in t], dtype=np.float64)
        for t in subdivision_matrices_exact(mask)
    ]


def spectral_lower_bound(mask: Mask, max_length: int = 4) -> float:
    """``max_(p <= max_length) max rho(T_(e_1) ... T_(e_p))^(1/p)`` -- a lower bound for the joint
    spectral radius of :func:`subdivision_matrices` (numerical).

    Examples
    --------
    >>> round(spectral_lower_bound(Mask.from_coefficients("1/3 1/3 1/3"), 2), 12)
    0.333333333333
    """
    mats = subdivision_matrices(mask)
    best = 0.0
    for p in range(1, max_length + 1):
        for word in itertools.product(range(len(mats)), repeat=p):
            prod = mats[word[0]]
            for e in word[1:]:
                prod = prod @ mats[e]
            rho = float(np.max(np.abs(np.linalg.eigvals(prod)))) if prod.size else 0.0
            best = max(best, rho ** (1.0 / p))
    return best


class UpperBound(TypedDict):
    """:func:`smoothness_upper_bound`: ``C^upper_k`` is not excluded, ``C^excluded_k`` is, and why."""

    upper_k: int
    excluded_k: int
    reason: str
    spectral_bound: float | None


def _first_excluded(mask: Mask, max_length: int, tol: float, value: bool = True) -> tuple[int, float | None]:
    """``(k, rho)``: the smallest ``k`` whose ``m^k a/(1+z+...)^(k+1)`` has a spectral bound
    ``rho >= 1 - tol``, or ``(factor power, None)`` when none has (sum rules assumed).
    ``value=False``: ``rho`` only decides (it is ``1.0``, not the bound)."""
    m = mask.arity
    if not _arith.ENABLED:
        fp = mask._factor_power_fraction()
        for k in range(fp):
            c = Mask(mask._quotient_by_box_fraction(k + 1) * Fraction(m) ** k, m)
            rho = spectral_lower_bound(c, max_length)
            if rho >= 1 - tol:
                return k, rho
        return fp, None
    chain = box_chain(mask)
    _, den = mask.integer_form
    for k in range(len(chain) - 1):
        coeffs = [v * m**k / den for v in chain[k + 1]]  # int / int: correctly rounded, as float(Fraction)
        bound = _exact.spectral_excludes(coeffs, m, max_length, tol, value=value)
        if bound is not None:
            return k, bound
    return len(chain) - 1, None


def smoothness_upper_bound(mask: Mask, max_length: int = 4, tol: float = 1e-9) -> UpperBound:
    """Largest ``k`` that necessary conditions do not exclude, and why the next one is excluded.

    Returns ``{"upper_k", "excluded_k", "reason", "spectral_bound"}``; ``upper_k = -1`` if
    even continuity is excluded.  The spectral test is floating point (tolerance ``tol``) over
    products of length ``<= max_length``.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> smoothness_upper_bound(bspline(3))["upper_k"]    # cubic B-spline: C^2, not C^3
    2
    """
    if not mask.satisfies_sum_rules():
        return {"upper_k": -1, "excluded_k": 0, "reason": "sum rules (2.8) fail", "spectral_bound": None}
    k, rho = _first_excluded(mask, max_length, tol)
    if rho is not None:
        return {
            "upper_k": k - 1,
            "excluded_k": k,
            "reason": f"spectral radius bound {rho:.6g} >= 1 for m^{k} a/(1+z+...)^{k + 1}",
            "spectral_bound": rho,
        }
    return {
        "upper_k": k - 1,
        "excluded_k": k,
        "reason": f"symbol has only {k} factors (1+z+...+z^{mask.arity - 1})",
        "spectral_bound": None,
    }


def upper_k(mask: Mask, max_length: int = 4, tol: float = 1e-9) -> int:
    """``smoothness_upper_bound(mask, max_length, tol)["upper_k"]`` without forming the bound's value
    for the report (the decision at each ``k`` is the same)."""
    if not mask.satisfies_sum_rules():
        return -1
    return _first_excluded(mask, max_length, tol, value=False)[0] - 1


def _smoothness_upper_bound_fraction(mask: Mask, max_length: int = 4, tol: float = 1e-9) -> UpperBound:
    """:func:`smoothness_upper_bound` through Fraction masks (reference for the tests)."""
    with _arith.fraction_arithmetic():
        return smoothness_upper_bound(mask, max_length, tol)
