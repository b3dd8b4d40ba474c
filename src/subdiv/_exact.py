"""Fast exact kernels: integer arithmetic over a common denominator (python-flint where it pays).

A mask ``a`` with rational entries is held as integers ``A_alpha = D a_alpha`` over one common
denominator ``D > 0`` (the lcm of the entries' denominators).  Everything the sweeps ask per point
is then integer arithmetic: powers ``c(z) c(z^m) ...`` are integer polynomial products
(``flint.fmpz_poly``); refinement of exact data is an integer convolution.  Answers are
*identical* to the :class:`fractions.Fraction` code paths (``tests/test_exact_fast.py`` compares
them on random exact masks); only the arithmetic is different.

- :func:`int_form` -- the integer entries and their common denominator.
- :func:`power_residue_sums`, :func:`first_contractive_level` -- norms of ``S_c^L`` in integers.
- :func:`spectral_lower_bound_coeffs`, :func:`spectral_excludes` -- the spectral lower bound of
  :mod:`subdiv.smoothness` on stacked float products.
- :func:`refine_keep_sign` -- signs of differences under exact refinement, in integers.
- :func:`constant_sign`, :func:`sign_pattern`, :func:`backward_differences` -- small sequence helpers.

The public functions of :mod:`subdiv.smoothness`, :mod:`subdiv.shape` and :mod:`subdiv.supremum`
call these; the Fraction versions are kept there as ``*_fraction``.  The integer kernels that
the layers below need live there: the switch :data:`subdiv._arith.ENABLED`, :func:`subdiv._arith.conv`
and :func:`subdiv._arith.nonzero_span` in :mod:`subdiv._arith`; the box quotients, sum rules and
bell shape in :mod:`subdiv.mask`; ``phi_a`` at the integers in
:func:`subdiv.limit.basic_limit_ints`; polynomial reproduction in :mod:`subdiv.polynomials`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from fractions import Fraction
from typing import TYPE_CHECKING, Any, Literal, TypeVar

import numpy as np
import numpy.typing as npt

from ._arith import conv
from .errors import SubdivError
from .rational import over_common_denominator

if TYPE_CHECKING:  # pragma: no cover
    from .mask import Mask

try:  # python-flint: fast exact polynomials and matrices (a dependency; pure-Python fallback)
    import flint as _flint
except ImportError:  # pragma: no cover - depends on the environment
    _flint = None  # type: ignore[assignment]  # no python-flint: every caller takes its pure-Python path

__all__ = [
    "int_form",
    "first_contractive_level",
    "spectral_lower_bound_coeffs",
    "spectral_excludes",
    "constant_sign",
    "sign_pattern",
    "backward_differences",
    "power_residue_sums",
    "refine_keep_sign",
]

#: a 1-D run of numbers: a list (ints, Fractions, ...) or a numpy array
Values = TypeVar("Values", list[Any], "npt.NDArray[Any]")
IntArray = npt.NDArray[np.int64]


def constant_sign(values: Iterable[Any]) -> int:
    """``1`` if all values are ``>= 0`` and one is ``> 0``, ``-1`` for the mirror case, else ``0``.

    The sign a shape-preserving scheme must keep (Pitolli Definitions 1 and 2).

    Examples
    --------
    >>> constant_sign([0, 1, 2]), constant_sign([0, -1]), constant_sign([1, -1]), constant_sign([0, 0])
    (1, -1, 0, 0)
    """
    if isinstance(values, np.ndarray) and values.dtype.kind in "iu":
        lo, hi = (int(values.min()), int(values.max())) if values.size else (0, 0)
        return 1 if lo >= 0 and hi > 0 else -1 if hi <= 0 and lo < 0 else 0
    values = list(values)
    if all(v >= 0 for v in values) and any(v > 0 for v in values):
        return 1
    if all(v <= 0 for v in values) and any(v < 0 for v in values):
        return -1
    return 0


_SIGN_CHARS = np.frombuffer(b"-0+", dtype=np.uint8)


def sign_pattern(values: Iterable[Any]) -> str:
    """Signs as a string: ``+``, ``-`` or ``0`` per value.

    Examples
    --------
    >>> sign_pattern([1, 0, -Fraction(1, 2)])
    '+0-'
    >>> sign_pattern(np.array([3, 0, -2]))
    '+0-'
    """
    if isinstance(values, np.ndarray) and values.dtype.kind in "iu":
        chars: bytes = _SIGN_CHARS[np.sign(values) + 1].tobytes()
        return chars.decode("ascii")
    return "".join("+" if v > 0 else "-" if v < 0 else "0" for v in values)


def backward_differences(values: Values, order: int = 1) -> Values:
    """``Delta^order`` of a run of values, ``(Delta lam)_i = lam_i - lam_(i-1)`` (Pitolli (2.12)).

    The result is ``order`` values shorter (its first entry belongs to index ``start + order``);
    lists stay lists, numpy arrays stay arrays (of any shape: differences along the first axis).

    Raises
    ------
    SubdivError
        When fewer than ``order + 1`` values are given.

    Examples
    --------
    >>> backward_differences([0, 1, 4, 9], 2)
    [2, 2]
    >>> backward_differences(np.array([0, 1, 4, 9]), 1).tolist()
    [1, 3, 5]
    """
    for _ in range(order):
        if len(values) < 2:
            raise SubdivError("too few values to take differences")
        if isinstance(values, np.ndarray):
            values = values[1:] - values[:-1]
        else:
            values = [b - a for a, b in zip(values[:-1], values[1:])]
    return values


def int_form(mask: Mask) -> tuple[list[int], int]:
    """``(A, D)``: integer entries and the common denominator (:attr:`Mask.integer_form`, cached)."""
    return mask.integer_form


def _upsample(values: list[int], m: int) -> list[int]:
    out = [0] * (m * (len(values) - 1) + 1)
    out[::m] = values
    return out


def power_residue_sums(ints: list[int], low: int, arity: int, steps: int) -> Iterator[tuple[int, int]]:
    """Yield ``(L, max_r sum_j |P_(m^L j + r)|)`` for ``L = 1..steps``, where
    ``P(z) = C(z) C(z^m) ... C(z^(m^(L-1)))`` and ``C(z) = sum_i ints[i] z^(low + i)``.

    With ``c = C / D`` the ``L``-th value over ``D^L`` is ``||S_c^L||_inf`` (Alshammari Sect. 2).

    Examples
    --------
    >>> list(power_residue_sums([1, 1, 1], 0, 3, 2))
    [(1, 1), (2, 1)]
    """
    prev: list[Any] = list(ints)
    cur_low = low
    poly = _flint.fmpz_poly(ints) if _flint is not None else None
    for level in range(1, steps + 1):
        if level > 1:
            spacing = arity ** (level - 1)
            cur_low = cur_low + low * spacing
            if poly is not None:
                poly = poly * _flint.fmpz_poly(_upsample(ints, spacing))
                expected = len(prev) + (len(ints) - 1) * spacing
                prev = list(poly.coeffs())  # fmpz entries: abs and sums stay in flint
                if len(prev) < expected:
                    prev += [0] * (expected - len(prev))
            else:
                prev = conv(prev, _upsample(ints, spacing))
        period = arity**level
        shift = cur_low % period
        # residue r of the power cur_low + i holds prev[i] for i = r - shift (mod period)
        yield level, int(max(sum(map(abs, prev[(r - shift) % period :: period])) for r in range(period)))


def first_contractive_level(
    ints: list[int], den: int, low: int, arity: int, max_L: int
) -> tuple[int, Fraction] | None:
    """First ``L <= max_L`` with ``||S_c^L||_inf < 1`` and the exact norm, or ``None``
    (``c = ints / den``; the norms of :func:`power_residue_sums`)."""
    for level, value in power_residue_sums(ints, low, arity, max_L):
        scale = den**level
        if value < scale:
            return level, Fraction(value, scale)
    return None


FloatArray = npt.NDArray[np.float64]


def _subdivision_stacks(coeffs: list[float], m: int, max_length: int) -> list[FloatArray]:
    n = len(coeffs) - 1
    width = max(1, -(-n // (m - 1)))
    c = np.asarray(coeffs, dtype=float)
    idx = m * np.arange(width)[None, :, None] + np.arange(m)[:, None, None] - np.arange(width)[None, None, :]
    mats: FloatArray = np.where((idx >= 0) & (idx <= n), c[np.clip(idx, 0, n)], 0.0)  # (m, W, W): T_eps
    stacks = [mats]
    for _ in range(2, max_length + 1):
        stacks.append(np.matmul(stacks[-1][:, None], mats[None, :]).reshape(-1, width, width))
    return stacks


def _best(stacks: list[FloatArray], rhos: list[float]) -> float:
    best = 0.0
    pos = 0
    for p, stack in enumerate(stacks, start=1):
        for rho in rhos[pos : pos + stack.shape[0]]:
            best = max(best, rho ** (1.0 / p))
        pos += stack.shape[0]
    return best


def _spectral_radii(products: FloatArray) -> FloatArray:
    radii: FloatArray = np.max(np.abs(np.linalg.eigvals(products)), axis=1)
    return radii


def spectral_lower_bound_coeffs(coeffs: list[float], m: int, max_length: int) -> float:
    """:func:`subdiv.smoothness.spectral_lower_bound` from float coefficients: the same products
    ``T_(e_1) ... T_(e_p)`` (left to right, each extending its prefix, all words of one length
    in one stacked matmul) and the same eigenvalue routine, so the result is bit-for-bit the same
    (``tests/test_exact_fast.py`` compares the bounds exactly)."""
    stacks = _subdivision_stacks(coeffs, m, max_length)
    rhos: list[float] = _spectral_radii(np.concatenate(stacks)).tolist()
    return _best(stacks, rhos)


def spectral_excludes(
    coeffs: list[float], m: int, max_length: int, tol: float, value: bool = True
) -> float | None:
    """The spectral bound if it is ``>= 1 - tol`` (the bit-identical value of
    :func:`spectral_lower_bound_coeffs`), else ``None``.

    A word whose product has ``min(||P||_1, ||P||_inf) < (1 - tol)^p (1 - 1e-9)`` cannot reach the
    threshold (a computed eigenvalue is an exact one of ``P + E`` with ``||E|| ~ 1e-15 ||P||``), so
    its eigenvalues are computed only when some other word does reach it.  ``value=False``: return
    ``1.0`` instead of the bound when it reaches the threshold (the decision only)."""
    stacks = _subdivision_stacks(coeffs, m, max_length)
    threshold = 1 - tol
    allp = np.concatenate(stacks)
    powers = np.concatenate([np.full(st.shape[0], p) for p, st in enumerate(stacks, start=1)])
    a = np.abs(allp)
    bound = np.minimum(a.sum(axis=2).max(axis=1), a.sum(axis=1).max(axis=1))
    need = bound >= threshold**powers * (1 - 1e-9)
    if not need.any():
        return None
    rho_need = _spectral_radii(allp[need])
    if not any(r ** (1.0 / p) >= threshold for r, p in zip(rho_need.tolist(), powers[need].tolist())):
        return None
    if not value:  # only the decision is asked for
        return 1.0
    rhos = np.empty(allp.shape[0])
    rhos[need] = rho_need
    if not need.all():
        rhos[~need] = _spectral_radii(allp[~need])
    return _best(stacks, rhos.tolist())


_INT64_LIMIT = 2**62

#: one exact refinement step ``(values, start) -> (determined values, start)``, ``None`` when
#: no value is determined
_Step = Callable[[Values, int], tuple[Values, int] | None]
#: :func:`subdiv.shape.differences_keep_sign`'s dict (``{"kept"}`` only for a decision)
SignReport = dict[str, Any]


def _determined(full: Values, n: int, start: int, m: int, low: int, length: int) -> tuple[Values, int] | None:
    """The values of one full refinement step of ``n`` values from index ``start`` whose whole
    stencil lies in the data (``boundary="determined"`` of :func:`subdiv.refine.refine`)."""
    lo, hi = max(length - m, 0), m * n
    if hi <= lo:
        return None
    return full[lo:hi], m * start + low + lo


def _all_steps_determined(n: int, m: int, length: int, order: int, steps: int) -> bool:
    """Every one of ``steps`` determined steps from ``n`` values leaves ``order + 1`` values or more
    (so a decision may stop early: the full computation could not fail later)."""
    for _ in range(steps):
        lo, hi = max(length - m, 0), m * n
        if hi <= lo or hi - lo < order + 1:
            return False
        n = hi - lo
    return True


def _first_against(diffs: Values, sign: int) -> int | None:
    """Position of the first difference of the sign opposite to ``sign`` (``None``: none, or ``sign == 0``)."""
    if not sign:
        return None
    if isinstance(diffs, np.ndarray):
        bad = np.flatnonzero(diffs * sign < 0)
        return int(bad[0]) if bad.size else None
    return next((i for i, v in enumerate(diffs) if v * sign < 0), None)


def _track_signs(
    step: _Step[Values], values: Values, start: int, order: int, steps: int, stop_early: bool
) -> SignReport | None:
    """Sign patterns of ``Delta^order`` over ``steps`` refinement steps (the loop shared by the
    int64 and the Python-int paths); ``stop_early``: only ``{"kept"}``, at the first violation."""
    d0 = backward_differences(values, order)
    sign = constant_sign(d0)
    if stop_early and sign == 0:
        return {"kept": False}
    patterns = [] if stop_early else [sign_pattern(d0)]
    first_bad = None
    for level in range(1, steps + 1):
        got = step(values, start)
        if got is None:
            return None
        values, start = got
        diffs = backward_differences(values, order)
        bad = _first_against(diffs, sign)
        if stop_early:
            if bad is not None:
                return {"kept": False}
            continue
        patterns.append(sign_pattern(diffs))
        if first_bad is None and bad is not None:
            first_bad = (level, start + order + bad)
    if stop_early:
        return {"kept": True}
    return {
        "initial_sign": sign,
        "kept": sign != 0 and first_bad is None,
        "first_violation": first_bad,
        "patterns": patterns,
    }


def _keep_sign_int64(
    cur: list[int],
    s: int,
    nums: list[int],
    m: int,
    low: int,
    order: int,
    steps: int,
    decision_only: bool = False,
) -> SignReport | None | Literal[False]:
    """:func:`refine_keep_sign` in int64 numpy arrays when every value provably fits (the bound
    ``sum |A| * max |values| * 2^order`` is checked before each step; ``np.convolve`` of int64
    arrays is exact integer arithmetic).  ``False`` if the bound fails."""
    weight = sum(abs(v) for v in nums)
    biggest = max(abs(v) for v in cur)
    if biggest * 2**order >= _INT64_LIMIT or weight >= _INT64_LIMIT:
        return False
    bound = biggest
    for _ in range(steps):
        bound *= weight
        if bound * 2**order >= _INT64_LIMIT:
            return False
    taps = np.array(nums, dtype=np.int64)

    def step(vals: IntArray, start: int) -> tuple[IntArray, int] | None:
        up = np.zeros(m * (vals.shape[0] - 1) + 1, dtype=np.int64)
        up[::m] = vals
        return _determined(np.convolve(up, taps), vals.shape[0], start, m, low, len(nums))

    stop_early = decision_only and _all_steps_determined(len(cur), m, len(nums), order, steps)
    return _track_signs(step, np.array(cur, dtype=np.int64), s, order, steps, stop_early)


def refine_keep_sign(
    mask: Mask, values: list[Fraction], start: int, order: int, steps: int, decision_only: bool = False
) -> SignReport | None:
    """:func:`subdiv.shape.differences_keep_sign` on exact data, in integers (data over their
    common denominator, the mask over ``D``: all scales are positive, so signs are unchanged).

    Returns the same dict (only ``{"kept"}`` with ``decision_only``), or ``None`` if a step has no
    determined value (the caller then runs the Fraction path, which raises the usual error)."""
    cur, _ = over_common_denominator(values)
    nums, _ = int_form(mask)
    m, low = mask.arity, mask.offset
    fast = _keep_sign_int64(cur, start, nums, m, low, order, steps, decision_only)
    if fast is not False:
        return fast

    def step(vals: list[int], st: int) -> tuple[list[int], int] | None:
        return _determined(conv(_upsample(vals, m), nums), len(vals), st, m, low, len(nums))

    stop_early = decision_only and _all_steps_determined(len(cur), m, len(nums), order, steps)
    return _track_signs(step, cur, start, order, steps, stop_early)
