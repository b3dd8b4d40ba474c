"""Budgets checked before any work: every user input is bounded before it is used.

Each limit is refused with one line naming the size and the limit (a
:class:`~subdiv.errors.ResourceError`), in the command line before computing and, for the
workflow, at parse time (``subdiv.repro.config``).

- :data:`MAX_NUMBER_CHARS` -- characters of one exact number (``"1/27"``); Python refuses
  int strings over 4300 digits with a traceback, and ``1e999999999`` would never finish.
- :data:`MAX_EXPONENT` -- ``|e|`` of a decimal exponent (``"2.5e-1"``).
- :data:`MAX_MASK_LENGTH` -- coefficients of a mask given explicitly (exact elimination on
  masks of 300+ entries takes minutes).
- :data:`MAX_ARITY` -- the dilation ``m``.
- :data:`MAX_FAMILY_INT` -- integer family parameters (``N``, ``points``).
- :data:`BYTES_PER_VALUE` -- bytes one exact value is counted for in a byte budget.
- :func:`require_int` -- an integer argument (not a bool) in its domain, else one-line error.
"""

from __future__ import annotations

from numbers import Integral

from .errors import ResourceError, SubdivError

__all__ = [
    "MAX_NUMBER_CHARS",
    "MAX_EXPONENT",
    "MAX_MASK_LENGTH",
    "MAX_MASK_DIGITS",
    "MAX_ARITY",
    "MAX_FAMILY_INT",
    "BYTES_PER_VALUE",
    "DEFAULT_MAX_BYTES",
    "check_size",
    "estimate_bytes",
    "require_int",
]

MAX_NUMBER_CHARS = 400
MAX_EXPONENT = 400
MAX_MASK_LENGTH = 128
# digits of all numerators and denominators of a mask together (a 127-entry mask of 3800 digits
# analyses in 6 s; 199 entries of 9000 digits took minutes)
MAX_MASK_DIGITS = 4000
MAX_ARITY = 16
MAX_FAMILY_INT = {"N": 40, "points": 40, "arity": MAX_ARITY}
MIN_FAMILY_INT = {"N": 0, "points": 2, "arity": 2}
# an exact value (Fraction: object + two ints of a few limbs) plus its list slot, conservatively
BYTES_PER_VALUE = 256
DEFAULT_MAX_BYTES = 1 << 29  # 512 MiB


def check_size(what: str, size: int, limit: int, unit: str = "") -> None:
    """Raise :class:`ResourceError` ``"<what>: <size> <unit> is over the limit of <limit>"``."""
    if size > limit:
        unit = f" {unit}" if unit else ""
        raise ResourceError(f"{what}: {size:,}{unit} is over the limit of {limit:,}{unit}")


def estimate_bytes(n_values: int, digits: int = 0) -> int:
    """Bytes of ``n_values`` exact values whose numerators/denominators have about ``digits`` digits."""
    return n_values * (BYTES_PER_VALUE + (digits * 7) // 8)


def require_int(
    value: object,
    name: str,
    *,
    minimum: int | None = None,
    maximum: int | None = None,
    limit: int | None = None,
    sep: str = "=",
) -> int:
    """``value`` as an ``int``, checked: an integer (``bool`` is not one) with ``minimum <= value <= maximum``.

    Parameters
    ----------
    value : object
        The argument as given (Python or numpy integers pass).
    name : str
        Its name in the message, ``"<name><sep><value> is invalid: ..."``.
    minimum, maximum : int, optional
        The domain; outside it (or not an integer) a :class:`~subdiv.errors.SubdivError`.
    limit : int, optional
        A budget rather than a domain: above it a :class:`~subdiv.errors.ResourceError`
        ``"<name><sep><value> is over the limit of <limit>"``.
    sep : str
        Between name and value (``"arity 1"`` reads better than ``"arity=1"``).

    Examples
    --------
    >>> require_int(3, "steps", minimum=0)
    3
    >>> require_int(True, "steps", minimum=0)
    Traceback (most recent call last):
    ...
    subdiv.errors.SubdivError: steps=True is invalid: it must be an integer >= 0
    >>> require_int(100, "arity", minimum=2, limit=16, sep=" ")
    Traceback (most recent call last):
    ...
    subdiv.errors.ResourceError: arity 100 is over the limit of 16
    """
    if isinstance(value, bool) or not isinstance(value, Integral):
        ok = False
    else:
        number = int(value)
        ok = (minimum is None or number >= minimum) and (maximum is None or number <= maximum)
    if not ok:
        if minimum is not None and maximum is not None:
            domain = f"an integer in {minimum}..{maximum}"
        elif minimum is not None:
            domain = f"an integer >= {minimum}"
        elif maximum is not None:
            domain = f"an integer <= {maximum}"
        else:
            domain = "an integer"
        raise SubdivError(f"{name}{sep}{value!r} is invalid: it must be {domain}")
    if limit is not None and number > limit:
        raise ResourceError(f"{name}{sep}{number:,} is over the limit of {limit:,}")
    return number
