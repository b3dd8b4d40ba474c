"""Refinement masks of stationary univariate subdivision schemes of arity ``m >= 2``.

- :class:`Mask` -- an exact mask: a :class:`~subdiv.laurent.Laurent` symbol and an arity.
  Its methods implement the algebra of Pitolli (2014), Section 2:
  residue sums and the basic sum rules (2.8), symmetry, positivity, the bell shape (2.15),
  interpolation, the factor power of ``1+z+...+z^(m-1)``, difference masks (3.3) and
  divided-difference masks (2.14).
- :func:`parse_mask` -- a mask from config/CLI text such as ``"1/27 4/27 10/27 ..."``.
- :func:`box_chain` -- the integer quotients ``A, A/box, A/box^2, ...`` of the entries over
  their common denominator (cached on the mask; the integer kernels of the sum rules, the bell
  shape and the factor power use them and the integer entries).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import RationalsLike

from . import _arith
from .errors import MaskSyntaxError, NotDivisibleError, ResourceError, SubdivError, SumRuleError
from .laurent import Laurent, box
from .limits import MAX_ARITY, MAX_MASK_DIGITS, MAX_MASK_LENGTH, require_int
from .rational import format_rational, over_common_denominator, parse_rational_list

__all__ = ["Mask", "parse_mask"]

#: largest ``|offset|`` (index of the first entry) of a mask read from text
MAX_OFFSET = 10**6


def _require_arity(arity: object) -> int:
    return require_int(arity, "arity", minimum=2, limit=MAX_ARITY, sep=" ")


@dataclass(frozen=True)
class Mask:
    r"""An exact refinement mask :math:`a = \{a_\alpha\}` with symbol :math:`a(z) = \sum_\alpha a_\alpha z^\alpha`.

    The subdivision operator is :math:`(S_a \lambda)_\alpha = \sum_\beta a_{\alpha - m \beta} \lambda_\beta`
    (Pitolli eq. (2.2); Alshammari Sect. 1 for ``m = 3``).

    Parameters
    ----------
    symbol : Laurent
        The symbol; ``symbol.low`` is the index of the first mask entry.
    arity : int
        The dilation ``m >= 2``.

    Examples
    --------
    >>> b3 = Mask.from_coefficients("1/27 4/27 10/27 16/27 19/27 16/27 10/27 4/27 1/27")
    >>> b3.satisfies_sum_rules(), b3.is_bell_shaped(), b3.factor_power()
    (True, True, 4)
    >>> [str(c) for c in b3.divided_difference_mask(1).coefficients]
    ['1/9', '1/3', '2/3', '7/9', '2/3', '1/3', '1/9']

    ``str`` shows the symbol as in the papers, ``repr`` evaluates back to an equal mask:

    >>> b1 = Mask.from_coefficients("1/3 2/3 1 2/3 1/3", offset=-2)
    >>> print(b1)
    a(z) = (1/3)(z^-2 + 2z^-1 + 3 + 2z + z^2), arity 3
    >>> b1
    Mask(Laurent(['1/3', '2/3', 1, '2/3', '1/3'], low=-2), arity=3)
    >>> eval(repr(b1)) == b1
    True
    """

    symbol: Laurent
    arity: int = 3

    def __post_init__(self) -> None:
        _require_arity(self.arity)
        if self.symbol.is_zero:
            raise MaskSyntaxError("mask is empty (all coefficients are zero)")

    # -- construction ----------------------------------------------------------------
    @classmethod
    def from_coefficients(cls, coefficients: RationalsLike, offset: int = 0, arity: int = 3) -> Mask:
        """Mask from exact coefficients (text, ints or Fractions), ``offset`` = first index."""
        if isinstance(coefficients, (list, tuple)):
            n = len(coefficients)
        elif isinstance(coefficients, str):
            n = len(coefficients.replace(",", " ").split())
        else:
            n = 0
        if n > MAX_MASK_LENGTH:
            raise ResourceError(f"mask of {n:,} coefficients: over the limit of {MAX_MASK_LENGTH} entries")
        _require_arity(arity)
        require_int(offset, "offset", minimum=-MAX_OFFSET, maximum=MAX_OFFSET, sep=" ")
        values = parse_rational_list(coefficients)
        digits = sum(
            (abs(v.numerator).bit_length() + v.denominator.bit_length()) * 30103 // 100000 + 1 for v in values
        )
        if digits > MAX_MASK_DIGITS:
            raise ResourceError(
                f"mask of {len(values)} coefficients with about {digits:,} digits: over the limit of "
                f"{MAX_MASK_DIGITS:,} digits in all"
            )
        return cls(Laurent(values, offset), arity)

    # -- views -----------------------------------------------------------------------
    @property
    def coefficients(self) -> tuple[Fraction, ...]:
        """Mask entries, low to high index."""
        return self.symbol.coeffs

    @property
    def offset(self) -> int:
        """Index of the first (nonzero) entry."""
        return self.symbol.low

    @property
    def support(self) -> tuple[int, int]:
        """First and last index of the mask."""
        return self.symbol.low, self.symbol.high

    def __len__(self) -> int:
        return len(self.symbol)

    def coefficient_strings(self) -> list[str]:
        """Entries as exact text (``"p/q"``), low to high index."""
        return self.symbol.coefficient_strings()

    def __str__(self) -> str:
        return f"a(z) = {self.symbol}, arity {self.arity}"

    def __repr__(self) -> str:
        return f"Mask({self.symbol!r}, arity={self.arity})"

    @property
    def coeffs(self) -> tuple[Fraction, ...]:
        """Alias of :attr:`coefficients` (the name :class:`~subdiv.laurent.Laurent` uses)."""
        return self.symbol.coeffs

    def shifted(self, shift: int) -> Mask:
        """The same mask with indices moved by ``shift`` (symbol times ``z**shift``)."""
        return Mask(self.symbol.shift(shift), self.arity)

    def centered(self) -> Mask:
        """Shift so the support is as symmetric about 0 as possible (offset ``-(len-1)//2``)."""
        return self.shifted(-(len(self) - 1) // 2 - self.offset)

    # -- exact invariants (computed once: a Mask is immutable) ------------------------
    @cached_property
    def integer_form(self) -> tuple[list[int], int]:
        """``(A, D)``: the entries as integers ``A`` over their least common denominator ``D``
        (``a_alpha = A[alpha - offset] / D``), computed once per mask; do not modify ``A``.

        Examples
        --------
        >>> Mask.from_coefficients("1/6 2/3 1/6").integer_form
        ([1, 4, 1], 6)
        """
        return over_common_denominator(self.coefficients)

    @cached_property
    def _exact_cache(self) -> dict[str, Any]:
        """Invariants of :mod:`subdiv._exact` (box chain, sum rules, phi), computed once per mask."""
        return {}

    # -- sum rules and symmetry ------------------------------------------------------
    def residue_sums(self) -> list[Fraction]:
        """``sum_alpha a_(m alpha + r)`` for ``r = 0..m-1`` (left side of Pitolli (2.8)).

        Examples
        --------
        >>> Mask.from_coefficients("1 1 1").residue_sums()
        [Fraction(1, 1), Fraction(1, 1), Fraction(1, 1)]
        """
        return self.symbol.residue_sums(self.arity)

    def satisfies_sum_rules(self) -> bool:
        """Basic sum rules: every residue sum equals 1 (Pitolli (2.8))."""
        if not _arith.ENABLED:
            return self._satisfies_sum_rules_fraction()
        return _integer_sum_rules(self)

    def _satisfies_sum_rules_fraction(self) -> bool:
        return all(s == 1 for s in self.residue_sums())

    def require_sum_rules(self, consequence: str = "the scheme cannot converge") -> None:
        """Raise :class:`SumRuleError` unless the sum rules (2.8) hold.

        The one-line message names the residue sums and ends with ``consequence``.

        Examples
        --------
        >>> Mask.from_coefficients("1 1").require_sum_rules("there is no limit to plot")
        Traceback (most recent call last):
        ...
        subdiv.errors.SumRuleError: mask breaks the basic sum rules (2.8): residue sums are [1, 1, 0], all must be 1, so there is no limit to plot
        """
        if not self.satisfies_sum_rules():
            sums = ", ".join(format_rational(s) for s in self.residue_sums())
            raise SumRuleError(
                f"mask breaks the basic sum rules (2.8): residue sums are [{sums}], "
                f"all must be 1, so {consequence}"
            )

    def is_symmetric(self) -> bool:
        """Coefficients are palindromic (``a_alpha = a_(2c - alpha)`` about the support centre)."""
        return self.symbol.is_palindromic()

    def is_positive(self) -> bool:
        """All entries on the support are strictly positive."""
        return all(c > 0 for c in self.coefficients)

    def is_nonnegative(self) -> bool:
        """No entry is negative."""
        return all(c >= 0 for c in self.coefficients)

    def is_bell_shaped(self) -> bool:
        """Bell shape in the sense of Pitolli (2.15), wherever the support starts.

        The support has ``2(N+1)+1`` entries (``N >= 0``), all positive, symmetric, and
        strictly increasing up to the centre: ``a_0 < a_1 < ... < a_(N+1)``.

        Examples
        --------
        >>> Mask.from_coefficients("1 1 1").is_bell_shaped()    # b_0 is not (Pitolli Sect. 2)
        False
        >>> Mask.from_coefficients("1/3 2/3 1 2/3 1/3", offset=-2).is_bell_shaped()
        True
        """
        if not _arith.ENABLED:
            return self._is_bell_shaped_fraction()
        return _integer_bell_shaped(self)

    def _is_bell_shaped_fraction(self) -> bool:
        c = self.coefficients
        n = len(c)
        if n < 3 or n % 2 == 0:
            return False
        if not (self.is_positive() and self.is_symmetric()):
            return False
        centre = n // 2
        return all(c[i] < c[i + 1] for i in range(centre))

    def is_interpolatory(self) -> bool:
        """One residue class holds a single nonzero entry, equal to 1.

        Then, with the data placed on that class, ``(S_a lam)_(m alpha + r) = lam_(alpha + s)``:
        old points are kept (e.g. the 4-point scheme (5.5), ``R_A`` at ``psi_0 = 0``).
        """
        classes: dict[int, list[Fraction]] = {}
        for power, c in self.symbol.items():
            if c != 0:
                classes.setdefault(power % self.arity, []).append(c)
        return any(v == [1] for v in classes.values())

    # -- factorisation ---------------------------------------------------------------
    def factor_power(self) -> int:
        """Largest ``k`` with ``(1+z+...+z^(m-1))^k`` dividing the symbol exactly.

        The sum rules (2.8) hold iff this is ``>= 1`` and ``a(1) = m``.

        Examples
        --------
        >>> Mask.from_coefficients("1/8 3/16 3/8 1/2 5/8 1/2 3/8 3/16 1/8").factor_power()
        1
        """
        if not _arith.ENABLED:
            return self._factor_power_fraction()
        return len(box_chain(self)) - 1

    def _factor_power_fraction(self) -> int:
        k = 0
        sym = self.symbol
        factor = box(self.arity)
        while len(sym) > len(factor) - 1:
            q, r = sym.divmod_exact(factor)
            if not r.is_zero:
                break
            sym = q
            k += 1
        return k

    def quotient_by_box(self, power: int) -> Laurent:
        """``a(z) / (1+z+...+z^(m-1))^power`` exactly; :class:`NotDivisibleError` if impossible."""
        if power < 0:
            raise SubdivError(f"power {power} must be >= 0")
        if not _arith.ENABLED:
            return self._quotient_by_box_fraction(power)
        chain = box_chain(self)
        if power < len(chain):
            _, den = self.integer_form
            return Laurent([Fraction(v, den) for v in chain[power]], self.offset)
        return self._quotient_by_box_fraction(power)

    def _quotient_by_box_fraction(self, k: int) -> Laurent:
        if k < 0:
            raise SubdivError(f"power {k} must be >= 0")
        sym = self.symbol
        factor = box(self.arity)
        for step in range(k):
            q, r = sym.divmod_exact(factor)
            if not r.is_zero or q.is_zero:
                raise NotDivisibleError(
                    f"symbol is divisible by (1+z+...+z^{self.arity - 1})^{step} but not ^{step + 1} "
                    f"(factor power {self.factor_power()}); cannot form order-{k} difference mask"
                )
            sym = q
        return sym

    def difference_mask(self, order: int = 1) -> Mask:
        """``a(z)/(1+z+z^2)^order`` -- the scheme acting on ``Delta^order lam`` (Pitolli (3.3), (4.3)).

        With this indexing ``Delta^l (S_a lam) = S_d (Delta^l lam)`` holds index by index, for
        the backward difference ``(Delta lam)_alpha = lam_alpha - lam_(alpha-1)`` (2.12).
        """
        return Mask(self.quotient_by_box(order), self.arity)

    def divided_difference_mask(self, order: int = 1) -> Mask:
        """``m^order a(z)/(1+z+z^2)^order`` -- Pitolli (2.14); Alshammari's ``m^[order]``."""
        return Mask(self.quotient_by_box(order) * Fraction(self.arity) ** order, self.arity)

    def scheme_norm(self) -> Fraction:
        r""":math:`\|S_a\|_\infty = \max_r \sum_\alpha |a_{m \alpha + r}|` (Alshammari Sect. 2), exact."""
        return max(self.symbol.residue_sums(self.arity, absolute=True))

    def moment_centre(self) -> Fraction:
        """``a'(1) / (m (m-1))``: centre of mass of the basic limit function (exact).

        For a symmetric mask this is the centre of the support of ``phi_a``; it is the
        parametrisation shift used to test polynomial reproduction.
        """
        total = sum(self.coefficients, Fraction(0))
        if total == 0:
            raise SumRuleError("mask sums to zero; the basic limit function has no centre")
        # a'(1) / a(1) / (m-1) with a(1) = m under the sum rules
        return self.symbol.derivative_at_one() / total / (self.arity - 1)


def parse_mask(text: RationalsLike, *, offset: int = 0, arity: int = 3) -> Mask:
    """Parse a mask given as exact text, e.g. ``"1/27 4/27 10/27"`` or ``["1/3", "2/3"]``.

    Examples
    --------
    >>> parse_mask("-4/81 -5/81 0 30/81 60/81 1 60/81 30/81 0 -5/81 -4/81", offset=-5).is_interpolatory()
    True
    """
    return Mask.from_coefficients(coefficients=text, offset=offset, arity=arity)


# -- integer forms: the kernels behind satisfies_sum_rules, is_bell_shaped, factor_power --------
def _divide_box(num: list[int], m: int) -> tuple[list[int], bool]:
    """Quotient of ``num`` by ``1+z+...+z^(m-1)`` and whether the remainder is zero."""
    num = list(num)
    n_q = len(num) - m + 1
    quot = [0] * n_q
    for i in range(n_q - 1, -1, -1):
        c = num[i + m - 1]
        quot[i] = c
        if c:
            for j in range(i, i + m):
                num[j] -= c
    return quot, not any(num[: m - 1])


def box_chain(mask: Mask) -> list[list[int]]:
    """``[A, A/box, A/box^2, ..., A/box^p]`` (integer entries over ``D``; ``p`` = factor power).

    Every quotient keeps the mask's lowest power (its first entry equals ``A``'s first entry).

    Examples
    --------
    >>> box_chain(Mask.from_coefficients("1 2 3 2 1"))    # (1 + z + z^2)^2
    [[1, 2, 3, 2, 1], [1, 1, 1], [1]]
    """
    cache = mask._exact_cache
    chain: list[list[int]] | None = cache.get("chain")
    if chain is None:
        nums, _ = mask.integer_form
        m = mask.arity
        chain = [nums]
        sym = nums
        while len(sym) > m - 1:
            q, exact = _divide_box(sym, m)
            if not exact:
                break
            chain.append(q)
            sym = q
        cache["chain"] = chain
    return chain


def _integer_sum_rules(mask: Mask) -> bool:
    """Every residue sum of the entries equals 1 (Pitolli (2.8))."""
    cache = mask._exact_cache
    got: bool | None = cache.get("sum_rules")
    if got is None:
        nums, den = mask.integer_form
        m, low = mask.arity, mask.offset
        got = all(sum(nums[(r - low) % m :: m]) == den for r in range(m))
        cache["sum_rules"] = got
    return got


def _integer_bell_shaped(mask: Mask) -> bool:
    """Pitolli (2.15) on the integer entries (same order relations: ``D > 0``)."""
    c, _ = mask.integer_form
    n = len(c)
    if n < 3 or n % 2 == 0:
        return False
    if not (all(v > 0 for v in c) and c == c[::-1]):
        return False
    return all(c[i] < c[i + 1] for i in range(n // 2))
