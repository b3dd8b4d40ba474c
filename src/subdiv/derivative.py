r"""Derivatives of limit functions, evaluated exactly where the scheme is certified smooth enough.

- :func:`limit_derivative` -- :math:`f_\lambda^{(\ell)}` at level-:math:`k` points through the
  divided-difference scheme :math:`d^{(\ell)}` (Pitolli (2.13)-(2.14)):
  :math:`f^{(\ell)} = \sum_j (\Delta^\ell \lambda)_j \, \varphi_{d^{(\ell)}}(\cdot - j)`.

It sits above :mod:`subdiv.limit` (the values) and :mod:`subdiv.smoothness` (the certificate
that :math:`d^{(\ell)}` converges, so that the derivative exists).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .errors import SubdivError, SumRuleError
from .limit import differences, limit_values
from .mask import Mask
from .refine import Sequence
from .smoothness import certify_smoothness

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import DataLike

__all__ = ["limit_derivative"]


def limit_derivative(
    mask: Mask,
    data: Sequence | DataLike,
    order: int = 1,
    level: int = 0,
    *,
    start: int = 0,
    boundary: str = "determined",
    max_points: int | None = None,
) -> Sequence:
    """Values of ``f_lam^(l)`` at the points ``i / m^level``.

    Uses Pitolli (2.13)-(2.14): ``f^(l) = sum_j (Delta^l lam)_j phi_(d^l)(. - j)`` with the
    divided-difference mask ``d^l = m^l a / (1+z+...)^l``.  Requires ``d^l`` to satisfy the sum
    rules (factor power ``>= l + 1``) and the ``d^l`` scheme to converge (``f`` is ``C^l``).

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> d1 = limit_derivative(bspline(3), [0, 1, 8, 27, 64, 125], order=1)
    >>> [str(v) for v in d1.values], d1.start        # f(x) = (x-2)^3 + (x-2): f' = 3(x-2)^2 + 1
    (['4', '13', '28', '49'], 3)
    """
    seq = data if isinstance(data, Sequence) else Sequence.from_values(data, start)
    if order < 0:
        raise SubdivError(f"derivative order {order} must be >= 0")
    if order == 0:
        return limit_values(mask, seq, level, boundary=boundary, max_points=max_points)
    dmask = mask.divided_difference_mask(order)
    if not dmask.satisfies_sum_rules():
        raise SumRuleError(
            f"the order-{order} divided-difference mask breaks the sum rules (factor power "
            f"{mask.factor_power()} < {order + 1}): the limit is not C^{order}"
        )
    if certify_smoothness(dmask, max_L=6).certified_k < 0:
        raise SubdivError(
            f"the order-{order} divided-difference scheme is not certified convergent: "
            f"the limit is not certified C^{order}, so its derivative is not evaluated"
        )
    diff = differences(seq, order) if boundary != "full" else _full_differences(seq, order)
    return limit_values(dmask, diff, level, boundary=boundary, max_points=max_points)


def _full_differences(seq: Sequence, order: int) -> Sequence:
    values = seq.values
    pad = np.zeros((order,) + values.shape[1:], dtype=values.dtype)
    if values.dtype == object:
        pad[...] = 0
    extended = np.concatenate([pad, values, pad])
    return differences(seq.with_values(extended, seq.start - order), order)
