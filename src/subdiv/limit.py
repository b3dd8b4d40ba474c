r"""Exact values of limit functions, not just iterates.

- :func:`basic_limit_at_integers` -- :math:`\varphi_a` at the integers: the eigenvector for eigenvalue 1
  of the subdivision matrix :math:`(a_{m i - j})_{i,j}` on the support, normalised to sum 1
  (refinement equation, Pitolli (2.6)); exact in Fractions.
- :func:`basic_limit_function` -- :math:`\varphi_a` at all points :math:`i / m^k` of level :math:`k`.
- :func:`limit_values` -- :math:`f_\lambda = S_a^\infty \lambda` (Pitolli (2.7)) at the level-:math:`k` points:
  the level-:math:`k` iterate convolved with :math:`\varphi_a` at the integers, exact for exact data.
- :func:`differences` -- backward differences :math:`\Delta^\ell` (Pitolli (2.12), (4.2)).
- :func:`basic_limit_ints` -- :math:`\varphi_a` at the integers as integers over one denominator
  (the python-flint kernel behind the integer paths of :mod:`subdiv.polynomials` and
  :mod:`subdiv.supremum`).

Derivatives of limit functions, which need a smoothness certificate, are in :mod:`subdiv.derivative`.
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING

import numpy as np

from ._arith import nonzero_span
from ._exact import backward_differences
from .errors import SubdivError
from .mask import Mask
from .rational import over_common_denominator
from .refine import Sequence, as_mpf, convolve, is_high_precision, refine

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import DataLike

try:  # python-flint: the exact solve of basic_limit_ints (a dependency; Fraction fallback)
    import flint as _flint
except ImportError:  # pragma: no cover - depends on the environment
    _flint = None  # type: ignore[assignment]  # no python-flint: basic_limit_ints solves in Fractions

__all__ = [
    "basic_limit_at_integers",
    "basic_limit_function",
    "limit_values",
    "differences",
    "support_of_basic_limit_function",
]


def support_of_basic_limit_function(mask: Mask) -> tuple[Fraction, Fraction]:
    """``supp phi_a = [low/(m-1), high/(m-1)]`` for a mask supported on ``[low, high]``.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> support_of_basic_limit_function(alshammari_rules(0))
    (Fraction(-5, 2), Fraction(5, 2))
    """
    low, high = mask.support
    return Fraction(low, mask.arity - 1), Fraction(high, mask.arity - 1)


def _solve_exact(matrix: list[list[Fraction]], rhs: list[Fraction]) -> list[Fraction]:
    """Exact least-squares-free solve of an overdetermined consistent system (Gauss-Jordan)."""
    rows = [list(r) + [b] for r, b in zip(matrix, rhs)]
    n_cols = len(matrix[0])
    pivot_row = 0
    pivots = []
    for col in range(n_cols):
        pr = next((r for r in range(pivot_row, len(rows)) if rows[r][col] != 0), None)
        if pr is None:
            continue
        rows[pivot_row], rows[pr] = rows[pr], rows[pivot_row]
        pv = rows[pivot_row][col]
        rows[pivot_row] = [v / pv for v in rows[pivot_row]]
        for r in range(len(rows)):
            if r != pivot_row and rows[r][col] != 0:
                f = rows[r][col]
                rows[r] = [a - f * b for a, b in zip(rows[r], rows[pivot_row])]
        pivots.append(col)
        pivot_row += 1
    for r in range(pivot_row, len(rows)):
        if rows[r][-1] != 0:
            raise SubdivError("inconsistent system")
    if len(pivots) < n_cols:
        raise SubdivError("eigenvalue 1 of the subdivision matrix is not simple")
    solution = [Fraction(0)] * n_cols
    for r, col in enumerate(pivots):
        solution[col] = rows[r][-1]
    return solution


def basic_limit_at_integers(mask: Mask) -> Sequence:
    """Values ``phi_a(i)`` at the integers of the support, exactly.

    Solves ``phi(i) = sum_j a_(m i - j) phi(j)`` with ``sum_j phi(j) = 1``.  The mask must
    satisfy the sum rules (2.8); the answer is the limit only if the scheme converges
    (check with :func:`subdiv.smoothness.certify_smoothness`).

    Returns
    -------
    Sequence
        Exact Fractions, ``start`` = first integer of the support.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> phi = basic_limit_at_integers(bspline(3))     # cubic B-spline: 1/6, 2/3, 1/6 at 1, 2, 3
    >>> [str(v) for v in phi.values], phi.start
    (['1/6', '2/3', '1/6'], 1)
    """
    mask.require_sum_rules()
    lo, hi = support_of_basic_limit_function(mask)
    first = -((-lo.numerator) // lo.denominator)  # ceil
    last = hi.numerator // hi.denominator  # floor
    ints = list(range(first, last + 1))
    m = mask.arity
    matrix = []
    for i in ints:
        row = []
        for j in ints:
            row.append(mask.symbol.coefficient(m * i - j) - (1 if i == j else 0))
        matrix.append(row)
    matrix.append([Fraction(1)] * len(ints))
    rhs = [Fraction(0)] * len(ints) + [Fraction(1)]
    try:
        values = _solve_exact(matrix, rhs)
    except SubdivError as err:
        raise SubdivError(f"basic limit function at the integers is not unique: {err}") from None
    # strip exact zeros at both ends (endpoints of the support of a continuous phi)
    k0, k1 = nonzero_span(values)
    return Sequence(np.array(values[k0:k1], dtype=object), first + k0, m, 0)


def _phi_like(phi: Sequence, data: Sequence) -> Sequence:
    if data.values.dtype == object:
        if is_high_precision(next(iter(data.values.flat))):
            return Sequence(as_mpf(phi.values), phi.start)
        return phi
    return Sequence(np.array([float(v) for v in phi.values]), phi.start)


def limit_values(
    mask: Mask,
    data: Sequence | DataLike,
    level: int = 0,
    *,
    start: int = 0,
    boundary: str = "determined",
    phi: Sequence | None = None,
    max_points: int | None = None,
) -> Sequence:
    """Values of the limit ``f = S_a^inf lam`` at the points ``i / m^level``.

    ``f(i/m^k) = sum_j (S_a^k lam)_j phi_a(i - j)`` (from (2.6)-(2.7)).  With
    ``boundary="determined"`` only points whose value the finite data fully determine are
    returned; with ``"full"`` the data are extended by zeros (finitely supported data); with
    ``"periodic"`` the data are one period (closed curves) and ``m^level n`` values are returned.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> f = limit_values(bspline(3), [0, 1, 8, 27, 64, 125], level=0)
    >>> [str(v) for v in f.values], f.start     # samples of j^3 give f(x) = (x-2)^3 + (x-2)
    (['2', '10', '30', '68'], 3)
    """
    seq = data if isinstance(data, Sequence) else Sequence.from_values(data, start)
    if phi is None:
        phi = basic_limit_at_integers(mask)
    iterate = refine(mask, seq, level, boundary=boundary, max_points=max_points)
    kernel = _phi_like(phi, iterate)
    if boundary == "periodic":
        n = len(iterate)
        reps = -(-len(kernel) // n) + 1
        tiled = np.concatenate([iterate.values] * (2 * reps + 1))
        wide = convolve(Sequence(tiled, -reps * n), kernel, mode="full")
        return iterate.with_values(wide.values[-wide.start : -wide.start + n], 0)
    out = convolve(iterate, kernel, mode="full" if boundary == "full" else "valid")
    return iterate.with_values(out.values, out.start)


def basic_limit_function(mask: Mask, level: int = 4, *, max_points: int | None = None) -> Sequence:
    """``phi_a`` at every point ``i / m^level`` of its support (exact Fractions); ``max_points``
    as for :func:`~subdiv.refine.refine`.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> phi = basic_limit_function(bspline(1), level=1)      # hat function on [0, 2]
    >>> [str(v) for v in phi.values], phi.start
    (['1/3', '2/3', '1', '2/3', '1/3'], 1)
    """
    return limit_values(mask, Sequence.from_values([1]), level, boundary="full", max_points=max_points)


def differences(seq: Sequence, order: int = 1) -> Sequence:
    """``Delta^l lam`` with ``(Delta lam)_alpha = lam_alpha - lam_(alpha-1)`` (Pitolli (2.12)).

    Examples
    --------
    >>> d = differences(Sequence.from_values([0, 1, 4, 9]), 2)
    >>> [int(v) for v in d.values], d.start
    ([2, 2], 2)
    """
    return seq.with_values(backward_differences(seq.values, order), seq.start + order)


# -- the integer kernel of basic_limit_at_integers ------------------------------------------
#: ``(Phi, P, start)``: ``phi_a(start + i) = Phi[i] / P``
PhiInts = tuple[list[int], int, int]


def basic_limit_ints(mask: Mask) -> PhiInts | None:
    """``(Phi, P, start)`` with ``phi_a(start + i) = Phi[i] / P`` (end zeros stripped), or ``None``
    when :func:`basic_limit_at_integers` raises (eigenvalue 1 not simple, or an inconsistent
    system).  The mask must satisfy the sum rules.  One ``flint.fmpq_mat`` reduction on the
    integer entries; cached on the mask.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> basic_limit_ints(bspline(1))        # the hat function on [0, 2]: phi(1) = 1
    ([1], 1, 1)
    """
    cache = mask._exact_cache
    if "phi" in cache:
        cached: PhiInts | None = cache["phi"]
        return cached
    nums, den = mask.integer_form
    m, low = mask.arity, mask.offset
    high = low + len(nums) - 1
    first = -((-low) // (m - 1))
    last = high // (m - 1)
    ints = list(range(first, last + 1))
    n = len(ints)
    rows = []
    for i in ints:
        for j in ints:
            k = m * i - j - low
            a = nums[k] if 0 <= k < len(nums) else 0
            rows.append(a - (den if i == j else 0))
        rows.append(0)
    rows += [1] * n + [1]
    if _flint is None:  # pragma: no cover - fallback without python-flint
        try:
            phi = basic_limit_at_integers(mask)
        except SubdivError:
            cache["phi"] = None
            return None
        vals, start = [Fraction(v) for v in phi.values], phi.start
    else:
        aug = _flint.fmpq_mat(n + 1, n + 1, rows)
        red, rank_aug = aug.rref()
        rank_a = _flint.fmpq_mat(
            n + 1, n, [rows[r * (n + 1) + c] for r in range(n + 1) for c in range(n)]
        ).rank()
        if rank_a != n or rank_aug != n:
            cache["phi"] = None
            return None
        result = [Fraction(int(red[r, n].p), int(red[r, n].q)) for r in range(n)]
        k0, k1 = nonzero_span(result)
        vals, start = result[k0:k1], first + k0
    numerators, p = over_common_denominator(vals)
    out = (numerators, p, start)
    cache["phi"] = out
    return out
