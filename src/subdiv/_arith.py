"""Integer primitives shared by every layer of the core, and the switch of the integer kernels.

- :data:`ENABLED` -- when False, the public functions run their Fraction versions (the code
  before the integer kernels of :mod:`subdiv._exact`).
- :class:`fraction_arithmetic` -- context manager that sets :data:`ENABLED` to False inside it.
- :func:`conv` -- full integer convolution (python-flint for long inputs).
- :func:`nonzero_span` -- the slice of a run of values without its end zeros.

It imports nothing of ``subdiv`` (besides the standard library only python-flint, optionally),
so :mod:`subdiv.laurent` and :mod:`subdiv.mask` use it from below the kernels.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

try:  # python-flint: fast exact polynomials (a dependency; pure-Python fallback)
    import flint as _flint
except ImportError:  # pragma: no cover - depends on the environment
    _flint = None  # type: ignore[assignment]  # no python-flint: conv takes its pure-Python path

__all__ = ["ENABLED", "fraction_arithmetic", "conv", "nonzero_span"]

#: when False, the public functions run their Fraction versions (see :func:`fraction_arithmetic`)
ENABLED = True


class fraction_arithmetic:
    """Context manager: inside it every dispatching function takes its Fraction path (the code
    before the integer kernels), e.g. to time the baseline or to compare answers.

    Examples
    --------
    >>> from subdiv import _arith
    >>> with fraction_arithmetic():
    ...     _arith.ENABLED
    False
    >>> _arith.ENABLED
    True
    """

    def __enter__(self) -> fraction_arithmetic:
        global ENABLED
        self._saved, ENABLED = ENABLED, False
        return self

    def __exit__(self, *exc: object) -> None:
        global ENABLED
        ENABLED = self._saved


def nonzero_span(values: Iterable[Any]) -> tuple[int, int]:
    """``(first, stop)``: the slice of ``values`` without its leading and trailing zeros
    (``(0, 0)`` when all are zero).

    Examples
    --------
    >>> nonzero_span([0, 0, 1, 0, 2, 0])
    (2, 5)
    >>> nonzero_span([0, 0])
    (0, 0)
    """
    values = list(values)
    first, stop = 0, len(values)
    while first < stop and values[first] == 0:
        first += 1
    while stop > first and values[stop - 1] == 0:
        stop -= 1
    return (first, stop) if first < stop else (0, 0)


def conv(a: list[int], b: list[int]) -> list[int]:
    """Full integer convolution, exactly ``len(a) + len(b) - 1`` entries.

    Examples
    --------
    >>> conv([1, 1], [1, 2, 1])
    [1, 3, 3, 1]
    """
    n = len(a) + len(b) - 1
    if _flint is not None and len(a) * len(b) > 64:
        out = [int(v) for v in (_flint.fmpz_poly(a) * _flint.fmpz_poly(b)).coeffs()]
        if len(out) < n:
            out += [0] * (n - len(out))
        return out
    out = [0] * n
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return out
