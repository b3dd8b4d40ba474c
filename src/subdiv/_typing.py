"""Type aliases of the public signatures (for annotations only; nothing here runs numerics).

- ``RationalLike`` -- one exact number as :func:`subdiv.rational.parse_rational` reads it:
  a :class:`~fractions.Fraction`, an ``int``, a ``float`` given exactly, or text ``"p/q"``.
- ``RationalsLike`` -- several of them: text ``"1/27 4/27 ..."`` or an iterable.
- ``DataLike`` -- data for refinement: anything :func:`numpy.asarray` accepts, lists and
  object arrays of Fractions or mpmath numbers included (``numpy.typing.ArrayLike`` does not
  model those, hence ``Any``).
- ``RationalMatrix`` -- a matrix as a list of rows of Fractions.
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction
from typing import Any

__all__ = ["RationalLike", "RationalsLike", "DataLike", "RationalMatrix"]

RationalLike = Fraction | int | float | str
RationalsLike = str | Iterable[RationalLike]
RationalMatrix = list[list[Fraction]]
DataLike = Any
