"""Shape preservation: signs of differences under refinement (exact).

- :func:`sign_pattern` -- ``'+'``, ``'0'``, ``'-'`` per entry.
- :func:`difference_mask_nonnegative` -- sufficient condition: ``a/(1+z+...)^l >= 0`` means
  ``S_a`` keeps the sign of ``Delta^l lam`` (Pitolli (3.2)-(3.3), (4.3)-(4.4)).
- :func:`shape_preservation_order` -- largest ``l`` with that condition for ``1..l``.
- :func:`differences_keep_sign` -- refine given data exactly ``k`` steps and check that
  ``Delta^l lam^k`` keeps the sign of ``Delta^l lam^0`` (Pitolli Definitions 1 and 2).
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING, Any

from . import _arith, _exact
from ._exact import sign_pattern
from .limit import differences
from .mask import Mask, box_chain
from .refine import Sequence, refine

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import DataLike

__all__ = [
    "sign_pattern",
    "difference_mask_nonnegative",
    "shape_preservation_order",
    "differences_keep_sign",
    "keeps_sign",
]


def difference_mask_nonnegative(mask: Mask, order: int) -> bool:
    """True if the order-``l`` difference mask ``a/(1+z+...)^l`` exists and has no negative entry."""
    if mask.factor_power() < order:
        return False
    return mask.difference_mask(order).is_nonnegative()


def shape_preservation_order(mask: Mask) -> int:
    """Largest ``l`` such that the difference masks of orders ``1..l`` are all nonnegative.

    ``0`` when the first difference mask has a negative entry (or does not exist).  This is the
    sufficient, data-independent condition; a scheme may still preserve shape on special data.

    Examples
    --------
    >>> from subdiv.families import bspline, a_tilde
    >>> shape_preservation_order(bspline(3)), shape_preservation_order(a_tilde())
    (4, 1)
    """
    if not _arith.ENABLED:
        return _shape_preservation_order_fraction(mask)
    chain = box_chain(mask)
    order = 0
    while order + 1 < len(chain) and all(v >= 0 for v in chain[order + 1]):
        order += 1
    return order


def _shape_preservation_order_fraction(mask: Mask) -> int:
    order = 0
    while order + 1 <= mask._factor_power_fraction() and _difference_mask_nonnegative_fraction(
        mask, order + 1
    ):
        order += 1
    return order


def _difference_mask_nonnegative_fraction(mask: Mask, order: int) -> bool:
    if mask._factor_power_fraction() < order:
        return False
    return Mask(mask._quotient_by_box_fraction(order), mask.arity).is_nonnegative()


def differences_keep_sign(
    mask: Mask, data: Sequence | DataLike, order: int, steps: int, *, start: int = 0
) -> dict[str, Any]:
    """Refine exact ``data`` ``steps`` times and compare signs of ``Delta^order``.

    Returns ``{"initial_sign": +1|-1|0, "kept": bool, "first_violation": (level, index) | None,
    "patterns": [sign pattern of Delta^order lam^k for k = 0..steps]}``.  ``initial_sign`` is
    ``+1`` if ``Delta^order lam^0 >= 0`` (not all zero), ``-1`` if ``<= 0``, ``0`` otherwise.

    Examples
    --------
    >>> from subdiv.families import bspline, a_tilde
    >>> lam = [0, 5, 8, 9, 8, 5, 0]                       # Pitolli Fig. 1 (concave)
    >>> differences_keep_sign(bspline(3), lam, 2, 3)["kept"], differences_keep_sign(a_tilde(), lam, 2, 3)["kept"]
    (True, False)
    """
    seq = _exact_data(data, start)
    fast = _integer_keep_sign(mask, seq, order, steps, decision_only=False)
    return fast if fast is not None else _differences_keep_sign_fraction(mask, seq, order, steps)


def keeps_sign(mask: Mask, data: Sequence | DataLike, order: int, steps: int, *, start: int = 0) -> bool:
    """``differences_keep_sign(...)["kept"]`` without the sign patterns (stops at the first
    violation; the same answer)."""
    seq = _exact_data(data, start)
    fast = _integer_keep_sign(mask, seq, order, steps, decision_only=True)
    kept: bool = (fast if fast is not None else differences_keep_sign(mask, seq, order, steps))["kept"]
    return kept


def _exact_data(data: Sequence | DataLike, start: int) -> Sequence:
    return data if isinstance(data, Sequence) else Sequence.from_values([Fraction(v) for v in data], start)


def _integer_keep_sign(
    mask: Mask, seq: Sequence, order: int, steps: int, *, decision_only: bool
) -> dict[str, Any] | None:
    """The integer kernel :func:`subdiv._exact.refine_keep_sign` where it applies (1-D Fraction
    data, kernels enabled), else ``None``."""
    if (
        _arith.ENABLED
        and seq.values.ndim == 1
        and seq.values.dtype == object
        and all(isinstance(v, Fraction) for v in seq.values)
    ):
        return _exact.refine_keep_sign(mask, list(seq.values), seq.start, order, steps, decision_only)
    return None


def _differences_keep_sign_fraction(
    mask: Mask, data: Sequence | DataLike, order: int, steps: int, *, start: int = 0
) -> dict[str, Any]:
    seq = _exact_data(data, start)
    d0 = differences(seq, order).values
    sign = _exact.constant_sign(d0)
    patterns = [sign_pattern(d0)]
    first = None
    current = seq
    for level in range(1, steps + 1):
        current = refine(mask, current, 1)
        diff = differences(current, order)
        patterns.append(sign_pattern(diff.values))
        if sign and first is None:
            for idx, v in zip(diff.indices(), diff.values):
                if v * sign < 0:
                    first = (level, int(idx))
                    break
    return {
        "initial_sign": sign,
        "kept": sign != 0 and first is None,
        "first_violation": first,
        "patterns": patterns,
    }
