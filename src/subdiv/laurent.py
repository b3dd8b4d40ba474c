"""Exact Laurent polynomials with rational coefficients.

- :class:`Laurent` -- ``sum_k c_k z^(low+k)``, coefficients low to high as
  :class:`fractions.Fraction`, with an explicit lowest power ``low``.
- :func:`box` -- the "box" factor ``1 + z + ... + z^(m-1)`` whose powers carry the sum rules.

Arithmetic (``+ - *``, scalar multiplication, :meth:`Laurent.divmod_exact`,
:meth:`Laurent.dilate`) is exact.  Leading and trailing zeros are stripped, so two equal
polynomials compare equal whatever their construction.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from . import _arith
from ._arith import nonzero_span
from .errors import NotDivisibleError
from .rational import format_rational, over_common_denominator

__all__ = ["Laurent", "box"]


def _strip(coeffs: list[Fraction], low: int) -> tuple[tuple[Fraction, ...], int]:
    start, end = nonzero_span(coeffs)
    if start == end:
        return (), 0
    return tuple(coeffs[start:end]), low + start


@dataclass(frozen=True)
class Laurent:
    """An exact Laurent polynomial ``sum_k coeffs[k] * z**(low + k)``.

    Parameters
    ----------
    coeffs : iterable of Fraction-compatible numbers, low to high
    low : int
        Exponent of ``coeffs[0]``.

    Attributes
    ----------
    coeffs : tuple of Fraction
        The coefficients, low to high (also available as :attr:`coefficients`, the name
        :class:`~subdiv.mask.Mask` uses).
    low : int
        Lowest power (``0`` for the zero polynomial).

    Examples
    --------
    >>> p = Laurent([1, 2, 1], low=-1)          # z^-1 + 2 + z
    >>> p.high, p(1)
    (1, Fraction(4, 1))
    >>> (p * p).coefficients == Laurent([1, 4, 6, 4, 1], -2).coefficients
    True

    ``str`` reads like the papers, ``repr`` evaluates back to an equal polynomial:

    >>> q = Laurent(["1/3", "2/3", 1, "2/3", "1/3"], low=-2)
    >>> print(q)
    (1/3)(z^-2 + 2z^-1 + 3 + 2z + z^2)
    >>> q
    Laurent(['1/3', '2/3', 1, '2/3', '1/3'], low=-2)
    >>> eval(repr(q)) == q
    True
    """

    coeffs: tuple[Fraction, ...]
    low: int = 0

    def __init__(self, coeffs: Iterable[Fraction | int | str] = (), low: int = 0) -> None:
        stripped, new_low = _strip([Fraction(c) for c in coeffs], int(low))
        object.__setattr__(self, "coeffs", stripped)
        object.__setattr__(self, "low", new_low)

    # -- basic queries -------------------------------------------------------------
    @property
    def is_zero(self) -> bool:
        """True for the zero polynomial."""
        return not self.coeffs

    @property
    def high(self) -> int:
        """Exponent of the highest nonzero coefficient."""
        return self.low + len(self.coeffs) - 1

    @property
    def coefficients(self) -> tuple[Fraction, ...]:
        """The coefficients, low to high (the same tuple as :attr:`coeffs`)."""
        return self.coeffs

    def coefficient_strings(self) -> list[str]:
        """Coefficients as exact text (``"p/q"``), low to high.

        Examples
        --------
        >>> Laurent([Fraction(1, 2), 1]).coefficient_strings()
        ['1/2', '1']
        """
        return [format_rational(c) for c in self.coeffs]

    def __len__(self) -> int:
        return len(self.coeffs)

    def __repr__(self) -> str:
        items = ", ".join(str(c.numerator) if c.denominator == 1 else f"'{c}'" for c in self.coeffs)
        return f"Laurent([{items}], low={self.low})"

    def __str__(self) -> str:
        """``(1/D)(n_0 z^low + ... )`` with the common denominator ``D`` factored out.

        Examples
        --------
        >>> print(Laurent([1, -2, 1], low=-1))
        z^-1 - 2 + z
        >>> print(Laurent([Fraction(-1, 16), 0, Fraction(9, 16)], low=1))
        (1/16)(-z + 9z^3)
        >>> print(Laurent())
        0
        """
        if self.is_zero:
            return "0"
        numerators, den = over_common_denominator(self.coeffs)
        terms: list[str] = []
        for k, n in enumerate(numerators):
            if n == 0:
                continue
            power = self.low + k
            monomial = "" if power == 0 else ("z" if power == 1 else f"z^{power}")
            size = abs(n)
            body = f"{size}{monomial}" if size != 1 or not monomial else monomial
            if not terms:
                terms.append(("-" if n < 0 else "") + body)
            else:
                terms.append((" - " if n < 0 else " + ") + body)
        text = "".join(terms)
        return text if den == 1 else f"(1/{den})({text})"

    def coefficient(self, power: int) -> Fraction:
        """Coefficient of ``z**power`` (zero outside the support)."""
        k = power - self.low
        return self.coeffs[k] if 0 <= k < len(self.coeffs) else Fraction(0)

    def items(self) -> list[tuple[int, Fraction]]:
        """Pairs ``(power, coefficient)`` for the whole support, low to high."""
        return [(self.low + k, c) for k, c in enumerate(self.coeffs)]

    def __call__(self, point: Any) -> Any:
        """Evaluate the symbol at ``point`` (exact for a rational point)."""
        total: Any = 0
        for power, c in self.items():
            total += c * (Fraction(point) ** power if isinstance(point, (int, Fraction)) else point**power)
        return total

    def residue_sums(self, period: int, *, absolute: bool = False) -> list[Fraction]:
        """``[sum_(k = r mod period) c_k for r in 0..period-1]`` (of ``|c_k|`` with ``absolute``).

        Examples
        --------
        >>> Laurent([1, -2, 3], low=-1).residue_sums(2), Laurent([1, -2, 3], low=-1).residue_sums(2, absolute=True)
        ([Fraction(-2, 1), Fraction(4, 1)], [Fraction(2, 1), Fraction(4, 1)])
        """
        sums = [Fraction(0)] * period
        for power, c in self.items():
            sums[power % period] += abs(c) if absolute else c
        return sums

    def derivative_at_one(self) -> Fraction:
        """``p'(1) = sum_k k c_k``, exactly."""
        return sum((power * c for power, c in self.items()), Fraction(0))

    # -- arithmetic ----------------------------------------------------------------
    def __add__(self, other: Laurent) -> Laurent:
        if self.is_zero:
            return other
        if other.is_zero:
            return self
        low = min(self.low, other.low)
        high = max(self.high, other.high)
        return Laurent([self.coefficient(p) + other.coefficient(p) for p in range(low, high + 1)], low)

    def __neg__(self) -> Laurent:
        return Laurent([-c for c in self.coeffs], self.low)

    def __sub__(self, other: Laurent) -> Laurent:
        return self + (-other)

    def __mul__(self, other: Laurent | Fraction | int | str) -> Laurent:
        if not isinstance(other, Laurent):
            return Laurent([c * Fraction(other) for c in self.coeffs], self.low)
        if self.is_zero or other.is_zero:
            return Laurent()
        # integer numerators over one common denominator per factor, one integer convolution
        if not _arith.ENABLED:
            return self._mul_fraction(other)
        na, da = over_common_denominator(self.coeffs)
        nb, db = over_common_denominator(other.coeffs)
        den = da * db
        return Laurent._from_stripped([Fraction(v, den) for v in _arith.conv(na, nb)], self.low + other.low)

    def _mul_fraction(self, other: Laurent) -> Laurent:
        out = [Fraction(0)] * (len(self.coeffs) + len(other.coeffs) - 1)
        for i, a in enumerate(self.coeffs):
            if a:
                for j, b in enumerate(other.coeffs):
                    out[i + j] += a * b
        return Laurent(out, self.low + other.low)

    @classmethod
    def _from_stripped(cls, coeffs: list[Fraction], low: int) -> Laurent:
        """From Fractions whose first and last entries are nonzero (no conversion, no strip)."""
        obj = object.__new__(cls)
        object.__setattr__(obj, "coeffs", tuple(coeffs))
        object.__setattr__(obj, "low", int(low))
        return obj

    __rmul__ = __mul__

    def __pow__(self, exponent: int) -> Laurent:
        result = Laurent([1])
        for _ in range(int(exponent)):
            result = result * self
        return result

    def shift(self, power: int) -> Laurent:
        """Multiply by ``z**power``."""
        return Laurent(self.coeffs, self.low + power)

    def dilate(self, factor: int) -> Laurent:
        """The polynomial ``p(z**factor)``.

        Examples
        --------
        >>> Laurent([1, 1]).dilate(3).coeffs
        (Fraction(1, 1), Fraction(0, 1), Fraction(0, 1), Fraction(1, 1))
        """
        out = [Fraction(0)] * ((len(self.coeffs) - 1) * factor + 1) if self.coeffs else []
        for k, c in enumerate(self.coeffs):
            out[k * factor] = c
        return Laurent(out, self.low * factor)

    def divmod_exact(self, divisor: Laurent) -> tuple[Laurent, Laurent]:
        """Polynomial long division ``self = q * divisor + r`` with ``0 <= deg r < deg divisor``.

        Both are treated as ``z^low`` times an ordinary polynomial; the quotient keeps
        ``self.low - divisor.low`` as its lowest power, so that ``q * divisor + r == self``.

        Examples
        --------
        >>> q, r = Laurent([1, 2, 1]).divmod_exact(Laurent([1, 1]))
        >>> q.coeffs, r.is_zero
        ((Fraction(1, 1), Fraction(1, 1)), True)
        """
        if divisor.is_zero:
            raise ZeroDivisionError("division by the zero polynomial")
        if self.is_zero:
            return Laurent(), Laurent()
        num = list(self.coeffs)
        den = divisor.coeffs
        n_q = len(num) - len(den) + 1
        if n_q <= 0:
            return Laurent(), self
        quot = [Fraction(0)] * n_q
        lead = den[-1]
        for i in range(n_q - 1, -1, -1):
            c = num[i + len(den) - 1] / lead
            quot[i] = c
            if c:
                for j, d in enumerate(den):
                    num[i + j] -= c * d
        q = Laurent(quot, self.low - divisor.low)
        r = Laurent(num[: len(den) - 1], self.low)
        return q, r

    def divide_exact(self, divisor: Laurent) -> Laurent:
        """Exact quotient; raises :class:`NotDivisibleError` if the remainder is nonzero."""
        q, r = self.divmod_exact(divisor)
        if not r.is_zero:
            raise NotDivisibleError("symbol is not divisible by the given factor")
        return q

    def is_palindromic(self) -> bool:
        """True if the coefficient list reads the same backwards (symmetric mask)."""
        return self.coeffs == self.coeffs[::-1]


def box(arity: int) -> Laurent:
    """The factor ``1 + z + ... + z^(m-1)`` (``1+z+z^2`` for ternary schemes).

    Examples
    --------
    >>> box(3).coeffs
    (Fraction(1, 1), Fraction(1, 1), Fraction(1, 1))
    """
    return Laurent([1] * arity, 0)
