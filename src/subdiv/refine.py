"""Refinement of sequences and control polygons: ``lam^(k+1) = S_a lam^k`` (Pitolli (2.1)-(2.2)).

- :class:`Sequence` -- values with the integer index of the first one (``start``); values
  are a numpy array of shape ``(n,)`` or ``(n, d)`` (``d`` coordinates of a polygon).
- :func:`refine` -- ``k`` steps of ``S_a`` on a :class:`Sequence`.  One code path serves all
  number types: float64 arrays (the compiled single-pass kernel of :mod:`subdiv._kernels`,
  threads chosen by size and free cores; without numba one ``np.convolve`` per phase sub-mask)
  and object arrays of :class:`fractions.Fraction` or :class:`mpmath.mpf` (exact / high
  precision), so indexing is identical by construction.  Fraction data are refined in
  Python-int arithmetic over common denominators and reduced once per step (the very Fractions
  that Fraction arithmetic gives).
- :func:`refine_polygon` -- open or closed (periodic) 2-D control polygons.
- :func:`convolve` -- the valid or full discrete convolution of two indexed sequences.
- :func:`as_exact`, :func:`as_mpf` -- convert data to Fractions or to mpmath numbers;
  :func:`is_high_precision` -- is a value an mpmath number?

Resource limits are passed explicitly: every function that allocates refined values takes
``max_points=`` (default :data:`DEFAULT_MAX_POINTS`) and refuses larger outputs before allocating.

Boundary handling (``boundary=``):

``"determined"`` (default)
    keep only the points of ``S_a lam`` whose whole stencil lies inside the data, so every
    value returned is exactly what the bi-infinite scheme would give for *any* extension.
``"full"``
    the full convolution, i.e. the data extended by zeros (right for finitely supported
    data such as the delta sequence).
``"periodic"``
    the data are one period of a periodic sequence (closed polygons); ``m n`` values, start 0.
"""

from __future__ import annotations

import math
import sys
import warnings
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from .errors import ResourceError, SubdivError
from .limits import require_int
from .mask import Mask

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import DataLike

__all__ = [
    "Sequence",
    "refine",
    "refine_integer",
    "refine_polygon",
    "convolve",
    "as_exact",
    "as_mpf",
    "is_high_precision",
    "DEFAULT_MAX_POINTS",
]

#: values of a sequence: float64, or objects (Fractions, Python ints, mpmath numbers)
Array = npt.NDArray[Any]

#: Largest number of output values (times coordinates) that :func:`refine` will allocate.
DEFAULT_MAX_POINTS = 200_000_000

BOUNDARIES = ("determined", "full", "periodic")


@dataclass(frozen=True)
class Sequence:
    """A finite piece ``lam_start, ..., lam_(start+n-1)`` of a sequence on ``Z``.

    A sequence produced by :func:`refine` or :func:`~subdiv.limit.limit_values` knows where
    its values sit: value ``i`` belongs to the parameter ``x_i = i / arity**level`` (the
    primal parametrisation of Pitolli (2.6)-(2.7)), so :meth:`points` needs no argument.

    Parameters
    ----------
    values : numpy.ndarray
        Shape ``(n,)`` or ``(n, d)``; float64, or objects (Fractions, mpmath numbers).
    start : int
        Index of ``values[0]``.
    arity : int or None
        Arity ``m`` of the scheme that produced the values (``None``: not known, e.g. data).
    level : int
        Number of refinement steps behind the values (``0`` for data).

    Examples
    --------
    >>> s = Sequence.from_values([0, 1, 0], start=-1)
    >>> s.indices().tolist()
    [-1, 0, 1]
    >>> from subdiv.families import bspline
    >>> r = refine(bspline(1), s, steps=1, boundary="full")
    >>> r.arity, r.level, [str(x) for x in r.points()][:3]
    (3, 1, ['-1', '-2/3', '-1/3'])
    """

    values: Array
    start: int = 0
    arity: int | None = None
    level: int = 0

    @classmethod
    def from_values(cls, values: Any, start: int = 0, *, exact: bool | None = None) -> Sequence:
        """Build from a list/array. ``exact=True`` converts to Fractions, ``False`` to float64,
        ``None`` keeps Fractions/ints as exact objects and floats as float64."""
        arr = np.asarray(values, dtype=object if _is_exact_input(values) else None)
        if exact is True:
            arr = as_exact(arr)
        elif exact is False:
            arr = np.asarray(arr, dtype=np.float64)
        elif arr.dtype.kind in "iub":
            arr = as_exact(arr)
        if arr.ndim not in (1, 2) or arr.shape[0] == 0:
            raise SubdivError(
                f"data must be a non-empty 1-D sequence or an (n, d) polygon, got shape {arr.shape}"
            )
        return cls(arr, int(start))

    def __len__(self) -> int:
        return int(self.values.shape[0])

    @property
    def stop(self) -> int:
        """One past the last index."""
        return self.start + len(self)

    def indices(self) -> npt.NDArray[np.int_]:
        """Integer indices of the values."""
        return np.arange(self.start, self.stop)

    def points(self, level: int | None = None, arity: int | None = None) -> list[Fraction]:
        """Exact abscissae ``index / m^level`` of the values.

        Parameters
        ----------
        level : int, optional
            Refinement level; default :attr:`level`.
        arity : int, optional
            The ``m``; default :attr:`arity`, or 3 (ternary) when that is not known.

        Examples
        --------
        >>> Sequence.from_values([1, 2], start=3).points(1)
        [Fraction(1, 1), Fraction(4, 3)]
        """
        level = self.level if level is None else level
        arity = arity if arity is not None else (self.arity if self.arity is not None else 3)
        scale = arity**level
        return [Fraction(int(i), scale) for i in self.indices()]

    def with_values(self, values: Array, start: int | None = None) -> Sequence:
        """The same arity and level with new values (and first index ``start``)."""
        return Sequence(values, self.start if start is None else start, self.arity, self.level)


def is_high_precision(value: object) -> bool:
    """True for an :mod:`mpmath` number (``mpf`` or ``mpc``); mpmath is not imported for the test
    (a value cannot be an mpmath number unless mpmath is loaded).

    Examples
    --------
    >>> import mpmath
    >>> is_high_precision(mpmath.mpf(1)), is_high_precision(Fraction(1)), is_high_precision(1.0)
    (True, False, False)
    """
    mpmath = sys.modules.get("mpmath")
    return mpmath is not None and isinstance(value, (mpmath.mpf, mpmath.mpc))


def _is_exact_input(values: DataLike) -> bool:
    if isinstance(values, np.ndarray):
        return bool(values.dtype == object)
    flat = values
    while isinstance(flat, (list, tuple)) and flat:
        if any(isinstance(v, Fraction) or is_high_precision(v) for v in flat):
            return True
        flat = flat[0]
    return False


def as_exact(values: DataLike) -> Array:
    """Object array of Fractions (ints and Fractions only; floats are refused)."""
    arr = np.asarray(values, dtype=object)
    out = np.empty(arr.shape, dtype=object)
    for idx, v in np.ndenumerate(arr):
        if isinstance(v, float) or isinstance(v, np.floating):
            raise SubdivError(f"value {v!r} is a float; exact refinement needs ints or Fractions")
        out[idx] = Fraction(int(v)) if isinstance(v, (int, np.integer)) else Fraction(v)
    return out


def as_mpf(values: DataLike) -> Array:
    """Object array of :class:`mpmath.mpf` at the current ``mpmath.mp`` precision (Fractions
    are divided in mpmath, never through float)."""
    import mpmath

    arr = np.asarray(values, dtype=object)
    out = np.empty(arr.shape, dtype=object)
    for idx, v in np.ndenumerate(arr):
        if isinstance(v, Fraction):
            out[idx] = mpmath.mpf(v.numerator) / v.denominator
        else:
            out[idx] = mpmath.mpf(v)
    return out


def coefficients_like(values: Array, coefficients: tuple[Fraction, ...] | list[Fraction]) -> list[Any]:
    """Exact ``coefficients`` in the number type of ``values``: floats for float data, mpmath
    numbers for high-precision data (:func:`is_high_precision`), the Fractions themselves for
    exact data."""
    if values.dtype == object:
        if is_high_precision(next((v for v in values.flat), None)):
            return list(as_mpf(list(coefficients)))
        return list(coefficients)
    return [float(c) for c in coefficients]


def _full_step(values: Array, coeffs: list[Any], arity: int) -> Array:
    """Full convolution ``sum_i a[t - m i] x[i]``: compiled single pass for float64 data (numba
    is imported here, on the first float refinement, never for exact data), else polyphase."""
    if values.dtype == np.float64 and values.shape[0] >= _KERNEL_MIN_POINTS:
        from . import _kernels

        if _kernels.full_step_float is not None:
            out: Array = _kernels.full_step_float(values, coeffs, arity)
            return out
    return _full_step_numpy(values, coeffs, arity)


#: smallest input handed to the compiled kernel (``subdiv._kernels.MIN_POINTS``, kept here so
#: that exact refinements never import the kernel module)
_KERNEL_MIN_POINTS = 512


def _full_step_numpy(values: Array, coeffs: list[Any], arity: int) -> Array:
    """Pure-numpy polyphase full convolution (the fallback, and the path for exact objects).

    Output ``t = m q + r`` only sees the phase sub-mask ``a[r::m]``, so float data take one
    ``np.convolve`` per phase (``m`` calls, written straight into the strided output)."""
    n = values.shape[0]
    length = len(coeffs)
    out_len = arity * (n - 1) + length
    out = np.zeros((out_len,) + values.shape[1:], dtype=values.dtype)
    if values.dtype == object:
        exact = _full_step_rational(values, coeffs, arity, out_len)
        if exact is not None:
            return exact
        out[...] = 0
        for r in range(arity):
            phase = coeffs[r::arity]
            acc = out[r::arity]  # view; length n - 1 + len(phase)
            for j, c in enumerate(phase):
                if c != 0:
                    acc[j : j + n] = acc[j : j + n] + values * c
        return out
    for r in range(arity):
        taps = np.asarray(coeffs[r::arity], dtype=values.dtype)
        if not taps.size:
            continue
        if values.ndim == 1:
            out[r::arity] = np.convolve(values, taps)
        else:
            for k in range(values.shape[1]):
                out[r::arity, k] = np.convolve(values[:, k], taps)
    return out


def _common_denominator(items: Any) -> int | None:
    """The lcm of the denominators if every item is a :class:`~fractions.Fraction`, else None."""
    den = 1
    for v in items:
        if type(v) is not Fraction:
            return None
        d = v.denominator
        if den % d:
            den = math.lcm(den, d)
    return den


def _full_step_rational(values: Array, coeffs: list[Any], arity: int, out_len: int) -> Array | None:
    """:func:`_full_step_numpy` for Fraction data and Fraction taps in Python-int arithmetic.

    Values and taps are written over their common denominators ``D`` and ``E``; the integer
    polyphase sums are divided by ``D E`` once at the end.  ``Fraction(num, D E)`` is reduced, so
    every value is the very Fraction (numerator and denominator) that Fraction arithmetic gives,
    several times faster; positions no nonzero tap reaches stay the int ``0``, as there.  None
    (use the general path) unless every value and tap is a Fraction.
    """
    den_c = _common_denominator(coeffs)
    flat = values.reshape(-1)
    den_v = _common_denominator(flat) if den_c is not None else None
    if den_c is None or den_v is None:
        return None
    flat_ints: Array = np.empty(flat.shape, dtype=object)
    flat_ints[:] = [v.numerator * (den_v // v.denominator) for v in flat]
    ints: Array = flat_ints.reshape(values.shape)
    n = values.shape[0]
    acc_all = np.zeros((out_len,) + values.shape[1:], dtype=object)
    acc_all[...] = 0
    touched = np.zeros(out_len, dtype=bool)
    for r in range(arity):
        acc = acc_all[r::arity]
        hit = touched[r::arity]
        for j, c in enumerate(coeffs[r::arity]):
            if c != 0:
                acc[j : j + n] = acc[j : j + n] + ints * (c.numerator * (den_c // c.denominator))
                hit[j : j + n] = True
    den = den_v * den_c
    out = np.empty(acc_all.shape, dtype=object)
    out[...] = 0
    rows = np.flatnonzero(touched)
    if rows.size:
        block = acc_all[rows].reshape(-1)
        fracs = np.empty(block.shape, dtype=object)
        fracs[:] = [Fraction(v, den) for v in block]
        out[rows] = fracs.reshape((rows.size,) + values.shape[1:])
    return out


def set_memory_budget(max_points: int) -> None:
    """Deprecated, and without effect: pass ``max_points=`` to :func:`refine` (and to the
    functions that call it) instead.  There is no process-wide budget any more; the argument is
    still checked so that a bad configuration fails as before."""
    require_int(max_points, "max_points", minimum=1)
    warnings.warn(
        "subdiv.refine.set_memory_budget() has no effect: pass max_points= to refine(), "
        "refine_polygon(), limit_values() ... instead",
        DeprecationWarning,
        stacklevel=2,
    )


def _check_budget(n_out: int, width: int, max_points: int | None) -> None:
    limit = DEFAULT_MAX_POINTS if max_points is None else require_int(max_points, "max_points", minimum=1)
    if n_out * width > limit:
        raise ResourceError(
            f"refinement would produce {n_out * width:,} values, over the budget of {limit:,} "
            f"(max_points); use fewer levels or less data"
        )


def refine(
    mask: Mask,
    data: Sequence | DataLike,
    steps: int = 1,
    *,
    start: int = 0,
    boundary: str = "determined",
    max_points: int | None = None,
) -> Sequence:
    """Apply ``S_a`` ``steps`` times (Pitolli (2.1)-(2.2)).

    Parameters
    ----------
    mask : Mask
    data : Sequence or array-like
        ``(n,)`` values or an ``(n, d)`` polygon; Fractions/ints give exact results, floats
        float64, mpmath numbers high precision.
    steps : int
        Number of refinement steps ``k >= 0``.
    start : int
        Index of the first value when ``data`` is not a :class:`Sequence`.
    boundary : {"determined", "full", "periodic"}
        See the module docstring.
    max_points : int, optional
        Refuse (before allocating) outputs with more values than this (times the coordinates
        of a polygon); default :data:`DEFAULT_MAX_POINTS`.

    Returns
    -------
    Sequence
        ``lam^k`` with the index of its first value.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> s = refine(bspline(1), [0, 3, 6], steps=1)     # linear data are reproduced
    >>> [str(v) for v in s.values], s.start
    (['0', '1', '2', '3', '4', '5', '6'], 2)
    >>> refine(bspline(1), [1], boundary="full").values.tolist()
    [Fraction(1, 3), Fraction(2, 3), Fraction(1, 1), Fraction(2, 3), Fraction(1, 3)]
    """
    if boundary not in BOUNDARIES:
        raise SubdivError(f"boundary={boundary!r} is invalid: use one of {', '.join(BOUNDARIES)}")
    steps = require_int(steps, "steps", minimum=0)
    seq = data if isinstance(data, Sequence) else Sequence.from_values(data, start)
    width = int(np.prod(seq.values.shape[1:])) if seq.values.ndim > 1 else 1
    _check_budget(len(seq) * mask.arity**steps, width, max_points)
    out = _refine_with(
        coefficients_like(seq.values, mask.coefficients), mask.arity, mask.offset, seq, steps, boundary
    )
    return _placed(out, seq, mask.arity, steps)


def _placed(out: Sequence, source: Sequence, arity: int, steps: int) -> Sequence:
    """``out`` with arity and level: ``steps`` more levels than ``source`` (if the arity agrees)."""
    level = source.level + steps if source.arity in (None, arity) else steps
    return Sequence(out.values, out.start, arity, level)


def _refine_with(
    coeffs: list[Any], arity: int, offset: int, seq: Sequence, steps: int, boundary: str
) -> Sequence:
    m, o = arity, offset
    length = len(coeffs)
    values, s = seq.values, seq.start
    for _ in range(steps):
        n = values.shape[0]
        if boundary == "periodic":
            low_need = max(o + length - m, -o, 0)
            pad = -(-low_need // m) + 1
            idx = np.arange(-pad, n + pad) % n
            full = _full_step(values[idx], coeffs, m)
            first = m * (-pad) + o
            values, s = full[-first : -first + m * n], 0
            continue
        full = _full_step(values, coeffs, m)
        first = m * s + o
        if boundary == "full":
            values, s = full, first
            continue
        lo = max(length - m, 0)
        hi = m * n  # exclusive, relative to `first`
        if hi <= lo:
            raise SubdivError(
                f"{n} data points are too few for a mask of {length} entries: no refined value is "
                f"fully determined (need at least {-(-(length - m + 1) // m)} points, or boundary='full')"
            )
        values, s = full[lo:hi], first + lo
    return Sequence(values, s)


def refine_integer(
    mask: Mask, data: Sequence, steps: int = 1, *, boundary: str = "determined", max_points: int | None = None
) -> tuple[Sequence, int]:
    """Exact refinement of integer data with the integer mask ``D a`` (``D`` = common denominator).

    Returns ``(S, D)`` where the true ``lam^k`` is ``S.values / D**steps``: the same result as
    :func:`refine` on Fractions, with Python-int arithmetic only (several times faster).  Used
    for big-integer fixed-point evaluation (data scaled by ``2**bits`` and rounded once).

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> s, d = refine_integer(bspline(1), Sequence(np.array([0, 3, 6], dtype=object)), 1)
    >>> [v / d for v in s.values] == [int(v) for v in refine(bspline(1), [0, 3, 6]).values]
    True
    """
    if boundary not in BOUNDARIES:
        raise SubdivError(f"boundary={boundary!r} is invalid: use one of {', '.join(BOUNDARIES)}")
    steps = require_int(steps, "steps", minimum=0)
    coeffs, den = mask.integer_form
    _check_budget(len(data) * mask.arity**steps, 1, max_points)
    out = _refine_with(list(coeffs), mask.arity, mask.offset, data, steps, boundary)
    return _placed(out, data, mask.arity, steps), den


def refine_polygon(
    mask: Mask, points: DataLike, steps: int = 1, *, closed: bool = False, max_points: int | None = None
) -> Sequence:
    """Refine a control polygon given as an ``(n, d)`` array of vertices.

    Open polygons keep only the determined points; closed polygons are treated as periodic.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> square = np.array([[0., 0.], [1., 0.], [1., 1.], [0., 1.]])
    >>> refine_polygon(bspline(2), square, 2, closed=True).values.shape
    (36, 2)
    """
    arr = np.asarray(points)
    if arr.ndim != 2:
        raise SubdivError(f"a polygon must be an (n, d) array of vertices, got shape {arr.shape}")
    return refine(
        mask,
        Sequence.from_values(arr),
        steps,
        boundary="periodic" if closed else "determined",
        max_points=max_points,
    )


def convolve(data: Sequence, kernel: Sequence, *, mode: str = "valid") -> Sequence:
    """``(data * kernel)_i = sum_j data_j kernel_(i-j)`` on ``Z``, with indices tracked.

    ``mode="valid"`` keeps only indices whose whole stencil lies inside ``data``;
    ``mode="full"`` treats ``data`` as zero outside.  Works for float and object arrays.

    Examples
    --------
    >>> c = convolve(Sequence.from_values([1, 2, 3]), Sequence.from_values([1, 1], start=-1))
    >>> [int(v) for v in c.values], c.start
    ([3, 5], 0)
    """
    kvals = list(kernel.values)
    n = len(data)
    full = _full_step(data.values, kvals, 1)  # a convolution is a refinement of arity 1
    first = data.start + kernel.start
    if mode == "full":
        return Sequence(full, first)
    if mode != "valid":
        raise SubdivError(f"mode={mode!r} is invalid: use 'valid' or 'full'")
    k = len(kvals)
    if n < k:
        raise SubdivError(f"{n} data values are too few for a kernel of {k}: no value is fully determined")
    return Sequence(full[k - 1 : n], first + k - 1)
