"""Exact rational numbers read from and written to text.

- :func:`parse_rational` -- ``"1/27"``, ``"-4/81"``, ``"3"``, ``"0.25"``, ``"1e-3"`` to an exact
  :class:`fractions.Fraction` (decimals are taken exactly, never through float).
- :func:`parse_rational_list` -- a whitespace/comma separated list of such numbers.
- :func:`format_rational` -- the canonical text ``"p/q"`` (or ``"p"``) of a Fraction.
- :func:`over_common_denominator` -- rationals as integers over their least common denominator.
"""

from __future__ import annotations

import re
from fractions import Fraction
from math import gcd
from numbers import Rational
from typing import TYPE_CHECKING

from .errors import MaskSyntaxError
from .limits import MAX_EXPONENT, MAX_NUMBER_CHARS

if TYPE_CHECKING:  # pragma: no cover
    from collections.abc import Iterable

    from ._typing import RationalLike, RationalsLike

__all__ = [
    "parse_rational",
    "parse_rational_list",
    "format_rational",
    "over_common_denominator",
    "printed_digits",
]

_DECIMAL = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")
_RATIO = re.compile(r"^[+-]?\d+\s*/\s*[+-]?\d+$")


def parse_rational(value: RationalLike | Rational, *, what: str = "coefficient") -> Fraction:
    """Read one exact rational number.

    Parameters
    ----------
    value : str, int or Fraction
        ``"1/27"``, ``"-4/81"``, ``"7"``, ``"0.25"`` or ``"2.5e-1"``; ints and Fractions pass
        through.  Floats are refused: they are not exact (write the number as text).
    what : str
        Name used in the error message.

    Returns
    -------
    Fraction

    Raises
    ------
    MaskSyntaxError
        For text that is not a finite rational number (``"abc"``, ``"1/0"``, ``"nan"``).

    Examples
    --------
    >>> parse_rational("-4/81")
    Fraction(-4, 81)
    >>> parse_rational("0.25")
    Fraction(1, 4)
    >>> parse_rational(3)
    Fraction(3, 1)
    """
    if isinstance(value, bool):
        raise MaskSyntaxError(f"{what} {value!r} is not a number")
    if isinstance(value, Rational):
        return Fraction(value)
    if isinstance(value, float):
        raise MaskSyntaxError(f'{what} {value!r} is a float; write it as exact text, e.g. "1/3" or "0.25"')
    if not isinstance(value, str):
        raise MaskSyntaxError(f"{what} {value!r} is not a number")
    text = value.strip()
    if len(text) > MAX_NUMBER_CHARS:
        raise MaskSyntaxError(
            f"{what} {text[:12]!r}...: {len(text):,} characters is over the limit of "
            f"{MAX_NUMBER_CHARS:,} for one exact number"
        )
    if _RATIO.match(text):
        num, den = (int(part) for part in text.replace(" ", "").split("/"))
        if den == 0:
            raise MaskSyntaxError(f"{what} {value!r} divides by zero")
        return Fraction(num, den)
    match = _DECIMAL.match(text)
    if match:
        if match.group(3) and abs(int(match.group(3)[1:])) > MAX_EXPONENT:
            raise MaskSyntaxError(
                f"{what} {value!r}: exponent {match.group(3)[1:]} is over the limit of "
                f"{MAX_EXPONENT} (|e| <= {MAX_EXPONENT})"
            )
        return Fraction(text)
    raise MaskSyntaxError(f'{what} {value!r} is not an exact rational number (e.g. "1/27", "0.25")')


def parse_rational_list(text: RationalsLike, *, what: str = "mask") -> list[Fraction]:
    """Read a list of rationals separated by whitespace and/or commas.

    Examples
    --------
    >>> parse_rational_list("1/3, 2/3 1")
    [Fraction(1, 3), Fraction(2, 3), Fraction(1, 1)]
    """
    if isinstance(text, (list, tuple)):
        items = list(text)
    elif isinstance(text, str):
        items = [tok for tok in re.split(r"[\s,]+", text.strip().strip("{}[]")) if tok]
    else:
        raise MaskSyntaxError(f"{what} {text!r} is neither a string nor a list of numbers")
    if not items:
        raise MaskSyntaxError(f"{what} {text!r} is empty")
    return [parse_rational(item, what=f"{what} entry") for item in items]


def format_rational(value: Fraction) -> str:
    """Canonical exact text of a rational: ``"p/q"`` in lowest terms, or ``"p"``.

    Examples
    --------
    >>> format_rational(Fraction(6, 81))
    '2/27'
    >>> format_rational(Fraction(3))
    '3'
    """
    value = Fraction(value)
    return str(value.numerator) if value.denominator == 1 else f"{value.numerator}/{value.denominator}"


def over_common_denominator(values: Iterable[Rational | int]) -> tuple[list[int], int]:
    """``(ints, D)`` with ``values[i] == ints[i] / D`` and ``D > 0`` the least common denominator.

    The one place that puts rationals over a common denominator (masks, symbols, data).

    Examples
    --------
    >>> over_common_denominator([Fraction(1, 6), Fraction(2, 3), 1])
    ([1, 4, 6], 6)
    """
    fractions = [v if isinstance(v, Fraction) else Fraction(v) for v in values]
    den = 1
    for v in fractions:
        den = den * v.denominator // gcd(den, v.denominator)
    return [v.numerator * (den // v.denominator) for v in fractions], den


def printed_digits(printed: str) -> int:
    """How many significant digits a printed decimal carries (at least 1).

    Parameters
    ----------
    printed : str
        A number as printed, e.g. ``"1.17e-6"`` or ``"0.0067"``.

    Returns
    -------
    int

    Examples
    --------
    >>> printed_digits("1.17e-6"), printed_digits("0.0067"), printed_digits("4.0"), printed_digits("0")
    (3, 2, 2, 1)
    """
    mantissa = (
        str(printed).lower().split("e")[0].replace("-", "").replace("+", "").replace(".", "").lstrip("0")
    )
    return max(1, len(mantissa))
