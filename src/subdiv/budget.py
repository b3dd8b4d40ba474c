"""Cost model of the ``subdiv`` command line: the work a request would do, estimated before computing.

Every command-line input is bounded by what it *costs*, not only by its size: the work and memory
of a request are estimated from the arity, the support, the levels, the product lengths and the
polygon size, and a request over a budget is refused with one line naming the option, its value,
the estimate and the budget, before anything large is allocated.

Budgets (documented in ``docs/cli.rst``, section "Limits"):

- :data:`WORK_BUDGET` -- estimated steps of one command (a step is about a microsecond of one core:
  one residue sum, one limb of one polynomial coefficient, a thousand floating-point operations).
- :data:`MEMORY_BUDGET` -- estimated peak bytes of the exact products of one command.
- :data:`PROBE_WORK` -- the work of the cheap first pass of :func:`certificate_cost`.
- :data:`MAX_COEFFICIENT` -- magnitude of a mask entry (the floating-point spectral tests overflow
  for entries near ``1e77``; no scheme of either paper has an entry over 2).
- :data:`MAX_INPUT_BYTES`, :data:`MAX_POLYGON_POINTS` -- size of a ``--polygon`` file, its points.
- :data:`MAX_COORDINATE`, :data:`MAX_COORDINATE_DIGITS` -- one polygon coordinate.
- :data:`MAX_BYTES_OPTION` -- the largest ``--max-bytes`` a user may ask for.

Contents:

- :class:`Cost` -- an estimate: steps, peak bytes and what dominates it.
- :class:`IntRange` -- an ``argparse`` type: an integer in a documented range, else one line.
- :func:`check_cost` -- refuse a :class:`Cost` over the budgets (:class:`~subdiv.errors.ResourceError`).
- :func:`check_mask` -- a mask from ``--mask`` or a family: length, digits, magnitude.
- :func:`family_mask_length` -- the number of entries of a family's mask, from its parameters.
- :func:`certificate_cost` -- :func:`~subdiv.smoothness.certify_smoothness` with ``L <= max_L``.
- :func:`spectral_test_cost` -- :func:`~subdiv.smoothness.smoothness_upper_bound` (``subdiv analyse``).
- :func:`phi_cost` -- :func:`~subdiv.limit.basic_limit_at_integers` (exact elimination).
- :func:`analyse_cost`, :func:`regularity_cost`, :func:`refinement_cost` -- one command each.
- :func:`affordable` -- the largest value of an option whose cost fits (for the hint).
- :func:`read_text_file` -- a regular UTF-8 text file of bounded size (FIFOs, devices, binary refused).
"""

from __future__ import annotations

import math
import os
import stat
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from typing import TYPE_CHECKING

from .errors import ResourceError, SubdivError
from .limits import DEFAULT_MAX_BYTES, MAX_MASK_DIGITS, MAX_MASK_LENGTH

if TYPE_CHECKING:  # pragma: no cover
    from .mask import Mask

__all__ = [
    "WORK_BUDGET",
    "MEMORY_BUDGET",
    "PROBE_WORK",
    "MAX_COEFFICIENT",
    "MAX_INPUT_BYTES",
    "MAX_POLYGON_POINTS",
    "MAX_COORDINATE",
    "MAX_COORDINATE_DIGITS",
    "MAX_BYTES_OPTION",
    "Cost",
    "IntRange",
    "check_cost",
    "check_mask",
    "family_mask_length",
    "certificate_cost",
    "spectral_test_cost",
    "phi_cost",
    "analyse_cost",
    "regularity_cost",
    "refinement_cost",
    "affordable",
    "read_text_file",
]

#: steps of one command (a step is about a microsecond of one core: 10 CPU-s on the shared machine);
#: ``subdiv analyse --family alshammari --param psi0=5/7 --max-L 14`` fits (computed in the example
#: of :func:`analyse_cost`)
WORK_BUDGET = 10_000_000
#: estimated peak bytes of the exact products (the default of ``plot --max-bytes``)
MEMORY_BUDGET = DEFAULT_MAX_BYTES
#: the certificate's first pass: ``L`` up to the largest level whose worst case costs this much
PROBE_WORK = 300_000
#: magnitude of one mask entry
MAX_COEFFICIENT = 10**6
#: bytes of an input file (a polygon of 10,000 points with 30-character numbers is 600 kB)
MAX_INPUT_BYTES = 1 << 20
#: control points of a polygon
MAX_POLYGON_POINTS = 10_000
#: magnitude of a polygon coordinate, and digits of its numerator and denominator together (the
#: refinement's exact values carry them: the cost of ``plot`` counts the mask's digits only)
MAX_COORDINATE = 10**12
MAX_COORDINATE_DIGITS = 40
#: the largest ``--max-bytes`` (64 GiB)
MAX_BYTES_OPTION = 1 << 36

# calibration (python-flint 0.6, measured on the project machine; see docs/cli.rst, "Limits")
_STEPS_PER_LIMB = 2  # one limb of one coefficient of c(z) c(z^m) ... (product and sums)
_BYTES_PER_COEFFICIENT = 64  # a coefficient as a Python fmpz in a list, before its limbs
_FLOPS_PER_STEP = 1000  # numpy matmul/eigvals
_STEPS_PER_LP = 500  # one HiGHS solve of the invariant polytope (fixed part)
_STEPS_PER_FRACTION = 3  # one exact rational multiply-add (fmpq)
_STEPS_PER_FRACTION_VALUE = 10  # one fractions.Fraction multiply-add in an object array, per limb
_STEPS_PER_POINT = 30  # one value converted to float and drawn


@dataclass(frozen=True)
class Cost:
    """An estimate of the work of a request: ``steps`` (see :data:`WORK_BUDGET`), peak ``bytes``,
    and ``what`` dominates it (a phrase for the message).

    Examples
    --------
    >>> (Cost(10, 100, "a") + Cost(20, 50, "b")).steps, (Cost(10, 100, "a") + Cost(20, 50, "b")).what
    (30, 'b')
    """

    steps: int
    bytes: int
    what: str = ""

    def __add__(self, other: Cost) -> Cost:
        what = other.what if other.steps >= self.steps else self.what
        return Cost(self.steps + other.steps, max(self.bytes, other.bytes), what)

    def fits(self, work: int = WORK_BUDGET, memory: int = MEMORY_BUDGET) -> bool:
        """Within both budgets."""
        return self.steps <= work and self.bytes <= memory


class IntRange:
    """``argparse`` type: an integer ``minimum <= value <= maximum``, else a one-line error naming it.

    The range is part of the option table (``subdiv.cli.build_parser()``), so the tests generate
    the values outside it from the table itself.

    Examples
    --------
    >>> IntRange(0, 20)("7")
    7
    >>> IntRange(0, 20)("21")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: 21 is over the limit of 20
    >>> IntRange(1, 16)("1e3")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: '1e3' is not an integer (use 1..16)
    """

    def __init__(self, minimum: int, maximum: int) -> None:
        self.minimum, self.maximum = minimum, maximum
        self.__name__ = "integer"

    def __repr__(self) -> str:
        return f"IntRange({self.minimum}, {self.maximum})"

    def __call__(self, text: str) -> int:
        import argparse

        digits = text.strip()
        body = digits[1:] if digits[:1] in "+-" else digits
        if body.isascii() and body.isdigit() and len(body) > 30:  # not converted: no 5000-digit ints
            side = "below the minimum of" if digits.startswith("-") else "over the limit of"
            bound = self.minimum if digits.startswith("-") else self.maximum
            sign = "negative " if digits.startswith("-") else ""
            raise argparse.ArgumentTypeError(f"a {len(body)}-digit {sign}number is {side} {bound}")
        if not body.isascii() or not body.isdigit():
            shown = text if len(text) <= 40 else text[:37] + "..."
            raise argparse.ArgumentTypeError(
                f"{shown!r} is not an integer (use {self.minimum}..{self.maximum})"
            )
        value = int(digits)
        if value > self.maximum:
            raise argparse.ArgumentTypeError(f"{value} is over the limit of {self.maximum}")
        if value < self.minimum:
            raise argparse.ArgumentTypeError(f"{value} is below the minimum of {self.minimum}")
        return value


def _number(value: float) -> str:
    return f"{value:.2g}" if value >= 1e6 else f"{int(value):,}"


def check_cost(
    cost: Cost, request: str, hint: str = "", *, work: int = WORK_BUDGET, memory: int = MEMORY_BUDGET
) -> None:
    """Refuse ``cost`` over the budgets: one line naming the ``request``, the estimate and the budget.

    Examples
    --------
    >>> check_cost(Cost(10, 10), "--max-L 3")
    >>> check_cost(Cost(10**9, 10, "3^14 residue sums"), "--max-L 14", "use --max-L 12 or lower")
    Traceback (most recent call last):
    ...
    subdiv.errors.ResourceError: --max-L 14: about 1e+09 steps (3^14 residue sums), over the work budget of 1e+07; use --max-L 12 or lower
    """
    tail = f"; {hint}" if hint else ""
    what = f" ({cost.what})" if cost.what else ""
    if cost.steps > work:
        raise ResourceError(
            f"{request}: about {_number(cost.steps)} steps{what}, over the work budget of "
            f"{_number(work)}{tail}"
        )
    if cost.bytes > memory:
        raise ResourceError(
            f"{request}: about {cost.bytes:,} bytes{what}, over the memory budget of {memory:,} bytes{tail}"
        )


def check_mask(mask: Mask, source: str) -> None:
    """Refuse a mask (from ``--mask`` or a family) longer than :data:`~subdiv.limits.MAX_MASK_LENGTH`
    entries, with more than :data:`~subdiv.limits.MAX_MASK_DIGITS` digits, or with an entry of
    magnitude over :data:`MAX_COEFFICIENT`; ``source`` names the input in the message.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> check_mask(alshammari_rules("5/7"), "--param psi0=5/7")
    >>> check_mask(alshammari_rules(10**9), "--param psi0=1e9")
    Traceback (most recent call last):
    ...
    subdiv.errors.ResourceError: --param psi0=1e9: mask entry a_-5 = 8.6e+07 is over the limit of 1e+06 in magnitude
    """
    values = mask.coefficients
    if len(values) > MAX_MASK_LENGTH:
        raise ResourceError(
            f"{source}: mask of {len(values):,} coefficients: over the limit of {MAX_MASK_LENGTH} entries"
        )
    digits = sum(
        (abs(v.numerator).bit_length() + v.denominator.bit_length()) * 30103 // 100000 + 1 for v in values
    )
    if digits > MAX_MASK_DIGITS:
        raise ResourceError(
            f"{source}: mask of {len(values)} coefficients with about {digits:,} digits: over the "
            f"limit of {MAX_MASK_DIGITS:,} digits in all"
        )
    for index, value in enumerate(values, start=mask.offset):
        if abs(value) > MAX_COEFFICIENT:
            raise ResourceError(
                f"{source}: mask entry a_{index} = {_magnitude_text(value)} is over the limit of "
                f"{float(MAX_COEFFICIENT):.0e} in magnitude"
            )


def _magnitude_text(value: Fraction) -> str:
    """``value`` to two digits, ``8.6e+07``; beyond the range of ``float`` (``mu=1e400``) as a decimal."""
    try:
        return f"{float(value):.2g}"
    except OverflowError:
        return f"{Decimal(value.numerator) / Decimal(value.denominator):.2g}"


def family_mask_length(family: str, params: Mapping[str, object]) -> int | None:
    """Entries of the mask of ``family`` with integer ``params`` (``None`` when it does not grow with
    them); the mask is not built.

    Examples
    --------
    >>> family_mask_length("bspline", {"N": 3, "arity": 3}), family_mask_length("deslauriers_dubuc", {"points": 8, "arity": 16})
    (9, 113)
    """

    def get(name: str, default: int) -> int:
        value = params.get(name, default)
        return value if isinstance(value, int) and not isinstance(value, bool) else default

    if family == "bspline":
        return (get("arity", 3) - 1) * (get("N", 0) + 1) + 1
    if family == "deslauriers_dubuc":
        return get("arity", 3) * (get("points", 4) - 1) + 1
    if family in ("a_gamma_n", "a_gamma_n_coefficients", "bspline_explicit_as_printed"):
        return 2 * get("N", 1) + 3
    if family == "binary_analogue_a_gamma":
        return get("N", 3) + 3
    return None


def _limbs(bits: float) -> int:
    return max(1, math.ceil(bits / 64))


def _certificate_k_cost(ints: list[int], m: int, levels: int, k: int) -> Cost:
    """Worst case of ``first_contractive_level`` for ``c = m^k chain[k+1] / D``, ``L = 1..levels``."""
    n = len(ints)
    top = max((abs(v) for v in ints), default=1) * m**k
    bits_per_level = math.log2(max(2, top)) + math.log2(max(2, n))
    steps, peak = 0, 0
    for level in range(1, levels + 1):
        length = (n - 1) * (m**level - 1) // (m - 1) + 1
        limbs = _limbs(level * bits_per_level)
        steps += m**level + length * limbs * _STEPS_PER_LIMB
        # the product and its previous level, both as flint polynomials and as Python lists
        peak = max(peak, (length + length // (m - 1) + 1) * (_BYTES_PER_COEFFICIENT + 8 * limbs))
    longest = (n - 1) * (m**levels - 1) // (m - 1) + 1
    return Cost(
        steps,
        peak,
        f"{m}^{levels} residue sums, products of up to {longest:,} coefficient{'s' if longest > 1 else ''}",
    )


def certificate_cost(mask: Mask, max_L: int, *, probe: int = PROBE_WORK) -> Cost:
    """Cost of :func:`~subdiv.smoothness.certify_smoothness` ``(mask, max_L)``, an upper bound.

    The test runs ``k = p-1, ..., 0`` (``p`` the factor power) and for each ``L = 1..max_L``
    (product ``c(z) c(z^m) ... c(z^(m^(L-1)))`` of ``(n-1)(m^L-1)/(m-1)+1`` coefficients, then
    ``m^L`` residue sums) until one is contractive.  A first pass with the ``L`` whose worst case
    costs at most ``probe`` finds the ``k`` and ``L`` where it stops if they are that small: the
    ``k`` below are then never run.  Otherwise every ``k`` is counted in full.

    Examples
    --------
    >>> from subdiv.families import alshammari_rules, bspline
    >>> certificate_cost(alshammari_rules("5/7"), 14).steps < WORK_BUDGET    # stops at k = 3, L = 1
    True
    >>> certificate_cost(bspline(1, arity=16), 8).what
    '16^8 residue sums, products of up to 1 coefficient'
    """
    from .mask import box_chain

    if not mask.satisfies_sum_rules():
        return Cost(0, 0)
    chain = box_chain(mask)
    m = mask.arity
    ks = list(range(len(chain) - 2, -1, -1))

    def full(levels: int, upto: list[int]) -> Cost:
        total = Cost(0, 0)
        for k in upto:
            total = total + _certificate_k_cost(chain[k + 1], m, levels, k)
        return total

    probe_levels = 0
    while probe_levels < max_L and full(probe_levels + 1, ks).steps <= probe:
        probe_levels += 1
    if probe_levels == 0:
        return full(max_L, ks)
    from .smoothness import certify_smoothness

    found = certify_smoothness(mask, probe_levels)
    if found.certified_k < 0 or found.L is None:
        return full(max_L, ks)
    above = [k for k in ks if k > found.certified_k]
    return full(max_L, above) + _certificate_k_cost(
        chain[found.certified_k + 1], m, found.L, found.certified_k
    )


def _window(length: int, m: int) -> int:
    return max(1, -(-(length - 1) // (m - 1)))


def _products_cost(m: int, width: int, length: int, eig_share: float = 1.0) -> Cost:
    """All ``m^p`` products ``T_w`` of ``width``-square matrices, ``p <= length``, and eigenvalues."""
    count = sum(m**p for p in range(1, length + 1))
    flops = count * width**3 * (1 + 10 * eig_share)
    return Cost(
        int(flops // _FLOPS_PER_STEP) + count,
        3 * (m**length) * width * width * 8 + count * 16,
        f"{count:,} products of {width}x{width} matrices",
    )


def spectral_test_cost(mask: Mask, length: int = 4) -> Cost:
    """Worst case of :func:`~subdiv.smoothness.smoothness_upper_bound` with products of ``length``.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> spectral_test_cost(bspline(3), 4).what
    '120 products of 3x3 matrices'
    """
    from .mask import box_chain

    if not mask.satisfies_sum_rules():
        return Cost(0, 0)
    chain = box_chain(mask)
    total = Cost(0, 0)
    for k in range(len(chain) - 1):
        total = total + _products_cost(mask.arity, _window(len(chain[k + 1]), mask.arity), length)
    return total


def phi_cost(mask: Mask) -> Cost:
    """:func:`~subdiv.limit.basic_limit_at_integers`: exact Gaussian elimination (``fractions.Fraction``)
    of the ``W x W`` eigenvector system, ``W = (n-1)/(m-1) + 1``: ``2 W^3/3`` multiply-adds whose
    numbers grow to about four times the bits of the mask's common denominator.

    Examples
    --------
    >>> from subdiv.mask import parse_mask
    >>> phi_cost(parse_mask(" ".join(["1/64"] * 128), arity=2)).what    # 13 CPU-s measured under load
    'exact elimination of 128 unknowns'
    """
    if not mask.satisfies_sum_rules():
        return Cost(0, 0)
    unknowns = _window(len(mask), mask.arity) + 1
    _, den = mask.integer_form
    limbs = _limbs(4 * den.bit_length())
    return Cost(
        2 * unknowns**3 // 3 * _STEPS_PER_FRACTION_VALUE * limbs,
        unknowns * unknowns * (64 + 8 * limbs),
        f"exact elimination of {unknowns} unknowns",
    )


def analyse_cost(mask: Mask, max_L: int) -> Cost:
    """``subdiv analyse``: the certificate with ``L <= max_L``, the spectral test of length 4 and
    ``phi_a`` at the integers (the other properties are bounded by the mask's length and digits).

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> cost = analyse_cost(alshammari_rules("5/7"), 14)     # the 3^14 residue sums dominate
    >>> f"{cost.steps:.2g}", cost.steps < WORK_BUDGET, analyse_cost(alshammari_rules("5/7"), 16).fits()
    ('7.2e+06', True, False)
    """
    return certificate_cost(mask, max_L) + spectral_test_cost(mask, 4) + phi_cost(mask)


def regularity_cost(mask: Mask, max_length: int, max_vertices: int) -> Cost:
    """Worst case of :func:`~subdiv.regularity.regularity_bounds` for ``k = p - 1``: the products of
    every word of length ``<= max_length`` (and their Lyndon words), an invariant polytope of up to
    ``max_vertices`` vertices (``m`` LPs and exact checks per vertex) and the norms of products.

    Examples
    --------
    >>> from subdiv.families import deslauriers_dubuc
    >>> regularity_cost(deslauriers_dubuc(4, 2), 8, 200).fits()
    True
    >>> regularity_cost(deslauriers_dubuc(4, 2), 8, 10_000).fits()
    False
    """
    from .mask import box_chain

    if not mask.satisfies_sum_rules():
        return Cost(0, 0)
    m = mask.arity
    chain = box_chain(mask)
    width = _window(len(chain[-1]), m)
    if width == 1:
        return Cost(m, 0, "scalar matrices")
    search = _products_cost(m, width, max_length, eig_share=1.0 / max_length)
    words = sum(m**p for p in range(1, max_length + 1))  # Lyndon words generated and indexed
    search = Cost(search.steps + words, search.bytes + words * 120 // max(1, max_length), search.what)
    lps = max_vertices * m
    polytope = Cost(
        lps * (_STEPS_PER_LP + max_vertices * width // 10) + lps * width**3 * _STEPS_PER_FRACTION,
        max_vertices * width * 8 * 4 + max_vertices * max_vertices * 8 * 2,
        f"{lps:,} polytope LPs with up to {max_vertices:,} vertices",
    )
    norms, count = 0, m
    for _ in range(5):
        norms += count * width**3 * _STEPS_PER_FRACTION
        if count * m > 20000:
            break
        count *= m
    return search + polytope + Cost(norms, count * width * width * 64, f"norms of {count:,} exact products")


def refinement_cost(n_values: int, mask: Mask, digits: int) -> Cost:
    """``subdiv plot``: ``n_values`` exact values of about ``digits`` digits, each from about
    ``1.5 len(mask)/m`` products in the refinement steps and ``(len(mask)-1)/(m-1)`` in the
    convolution with ``phi_a`` at the integers, then drawn.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> refinement_cost(118_099, bspline(3), 18).steps       # level 9: 6.6 CPU-s measured under load
    14171880
    """
    m, n = mask.arity, len(mask)
    products = -(-3 * n // (2 * m)) + _window(n, m)
    per_value = products * _STEPS_PER_FRACTION_VALUE * _limbs(digits * 3.33) + _STEPS_PER_POINT
    return Cost(n_values * per_value, 0, f"{n_values:,} exact values")


def affordable(cost_of: Callable[[int], Cost], lowest: int, highest: int) -> int | None:
    """The largest value in ``lowest..highest`` whose cost fits the budgets (costs grow with it),
    or ``None``.

    Examples
    --------
    >>> affordable(lambda L: Cost(3**L, 0), 1, 16)
    14
    """
    best = None
    lo, hi = lowest, highest
    while lo <= hi:
        mid = (lo + hi) // 2
        if cost_of(mid).fits():
            best, lo = mid, mid + 1
        else:
            hi = mid - 1
    return best


def read_text_file(path: str, what: str, max_bytes: int = MAX_INPUT_BYTES) -> str:
    """The text of a regular file of at most ``max_bytes`` bytes, UTF-8 without NUL bytes.

    A FIFO, a device (``/dev/zero``, ``/dev/urandom``), a directory, a larger or a binary file is
    refused with one line naming ``what`` (the option) and the path, before it is read (the size
    is checked again while reading: a file that grows is not read past the limit).

    Examples
    --------
    >>> read_text_file("/dev/zero", "--polygon")
    Traceback (most recent call last):
    ...
    subdiv.errors.SubdivError: --polygon '/dev/zero': not a regular file (a character device)
    """
    try:
        info = os.stat(path)
    except OSError as err:
        raise SubdivError(f"{what} {path!r}: cannot read it: {err.strerror}") from None
    if not stat.S_ISREG(info.st_mode):
        kind = (
            "a directory"
            if stat.S_ISDIR(info.st_mode)
            else "a FIFO"
            if stat.S_ISFIFO(info.st_mode)
            else "a character device"
            if stat.S_ISCHR(info.st_mode)
            else "a socket"
            if stat.S_ISSOCK(info.st_mode)
            else "a block device"
            if stat.S_ISBLK(info.st_mode)
            else "not a file"
        )
        raise SubdivError(f"{what} {path!r}: not a regular file ({kind})")
    if info.st_size > max_bytes:
        raise ResourceError(
            f"{what} {path!r}: {info.st_size:,} bytes is over the limit of {max_bytes:,} bytes"
        )
    try:
        with open(path, "rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as err:
        raise SubdivError(f"{what} {path!r}: cannot read it: {err.strerror}") from None
    if len(data) > max_bytes:
        raise ResourceError(f"{what} {path!r}: over the limit of {max_bytes:,} bytes")
    nul = data.find(b"\0")
    if nul >= 0:
        raise SubdivError(f"{what} {path!r}: a binary file (NUL byte at offset {nul:,}); give a text file")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise SubdivError(f"{what} {path!r}: not UTF-8 text (byte {err.start:,}); give a text file") from None
