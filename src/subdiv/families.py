"""Named masks and mask families of both papers, evaluated exactly at rational parameters.

Pitolli (2014):

- :func:`bspline` -- ``b_N(z) = (1+z+...+z^(m-1))^(N+1) / m^N`` (eq. (2.16); any arity).
- :func:`bspline_explicit_as_printed` -- the explicit formula (2.17) exactly as printed.
- :func:`bspline_explicit_corrected` -- (2.17) with the lower summation limit ``ceil(alpha/2)``.
- :func:`pitolli_abc` -- the bell-shaped family ``a(gamma, zeta, eta)`` of Section 3.
- :func:`a_tilde` -- ``a(1/8, 3/16, 3/8)`` (Section 3, Fig. 1).
- :func:`a_tilde_2`, :func:`a_tilde_4` -- masks (5.1) and (5.2) as printed.
- :func:`a_gamma_n_coefficients` -- ``a_{gamma,N}`` by the coefficient formula (5.3).
- :func:`a_gamma_n_symbol` -- ``a_{gamma,N}`` by the symbol (5.4).
- :func:`four_point_ternary` -- the ternary interpolatory 4-point scheme (5.5) with ``mu``.
- :func:`binary_analogue_a_gamma` -- the binary analogue of (5.3) used for Fig. 6 (see there).

Alshammari et al. (2025):

- :func:`alshammari_rules` -- ``R_A(psi_0)`` read off the refinement rules (4).
- :func:`alshammari_symbol` -- ``R_A(psi_0)`` read off the symbol (8).
- :func:`alshammari_b_mask_sect5` -- the ``B`` mask of Section 5 as printed.
- :func:`deslauriers_dubuc` -- the ``2n``-point Deslauriers--Dubuc scheme of any arity, built
  independently from Lagrange interpolation (``R_D`` is the ternary 4-point case).

Refinement rules (how papers print a scheme):

- :func:`mask_from_rules` -- the mask of the rules ``lam_(m n + r) = sum_j w_(r,j) lam_(n + j)``.
- :func:`rules_from_mask` -- the inverse: the ``m`` rules of a mask (text and TeX forms of the
  rules are in :mod:`subdiv.rules`).

Registry: :data:`FAMILIES` (used by configs and sweeps), :func:`make_mask`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from fractions import Fraction
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import RationalLike

from .errors import SubdivError
from .laurent import Laurent, box
from .limits import MAX_FAMILY_INT, MIN_FAMILY_INT, require_int
from .mask import Mask
from .rational import parse_rational

__all__ = [
    "bspline",
    "bspline_explicit_as_printed",
    "bspline_explicit_corrected",
    "pitolli_abc",
    "a_tilde",
    "a_tilde_2",
    "a_tilde_4",
    "a_gamma_n_coefficients",
    "a_gamma_n_symbol",
    "four_point_ternary",
    "binary_analogue_a_gamma",
    "alshammari_rules",
    "alshammari_symbol",
    "alshammari_b_mask_sect5",
    "deslauriers_dubuc",
    "mask_from_rules",
    "rules_from_mask",
    "FAMILIES",
    "Family",
    "make_mask",
]


def mask_from_rules(rules: dict[int, dict[int, Fraction]], arity: int) -> Mask:
    """Mask of the scheme ``lam^(k+1)_(m n + r) = sum_j rules[r][j] * lam^k_(n + j)``.

    The entry is ``a_(r - m j) = rules[r][j]`` (Pitolli (2.2), Alshammari (3)).  Every residue
    ``r`` must be one of ``0..m-1``; a mask index given twice, or no weight at all, is an error.
    Zero end entries are dropped (the support is that of the nonzero weights).

    Parameters
    ----------
    rules : dict
        ``{r: {j: weight}}`` for the residues ``r = 0..m-1`` (a missing ``r`` is the rule ``0``).
    arity : int
        The dilation ``m >= 2``.

    Examples
    --------
    >>> mask_from_rules({0: {0: 1}, 1: {0: Fraction(1, 2), 1: Fraction(1, 2)}}, arity=2).coefficient_strings()
    ['1/2', '1', '1/2']
    >>> mask_from_rules({0: {0: 1}, 1: {0: 1}, 2: {0: 1}}, arity=3)     # the rules of b_0
    Mask(Laurent([1, 1, 1], low=0), arity=3)
    """
    arity = require_int(arity, "arity", minimum=2)
    coeffs: dict[int, Fraction] = {}
    for r, rule in rules.items():
        if not 0 <= r < arity:
            raise SubdivError(
                f"rule residue r={r} is invalid: use 0..{arity - 1} (lam_(m n + r), m = {arity})"
            )
        for j, w in rule.items():
            index = r - arity * j
            if index in coeffs:
                raise SubdivError(f"rules give mask index {index} twice")
            coeffs[index] = Fraction(w)
    if not any(coeffs.values()):
        raise SubdivError("the rules have no nonzero weight: there is no mask")
    low, high = min(coeffs), max(coeffs)
    return Mask(Laurent([coeffs.get(i, Fraction(0)) for i in range(low, high + 1)], low), arity)


def rules_from_mask(mask: Mask) -> dict[int, dict[int, Fraction]]:
    """The refinement rules of ``mask``: ``rules[r][j] = a_(r - m j)``, nonzero weights only.

    The inverse of :func:`mask_from_rules`: ``lam_(m n + r) = sum_j rules[r][j] lam_(n + j)``
    for ``r = 0..m-1``, each rule's shifts ``j`` in increasing order (a residue with no nonzero
    weight has an empty rule).

    Examples
    --------
    >>> rules = rules_from_mask(bspline(2))        # quadratic B-spline, support [0, 6]
    >>> {r: {j: str(w) for j, w in rule.items()} for r, rule in rules.items()}
    {0: {-2: '1/9', -1: '7/9', 0: '1/9'}, 1: {-1: '2/3', 0: '1/3'}, 2: {-1: '1/3', 0: '2/3'}}
    >>> mask_from_rules(rules, 3) == bspline(2)
    True
    """
    m = mask.arity
    rules: dict[int, dict[int, Fraction]] = {r: {} for r in range(m)}
    low, high = mask.support
    for r in range(m):
        # a_(r - m j) != 0 needs low <= r - m j <= high
        for j in range(-((high - r) // m), (r - low) // m + 1):
            weight = mask.symbol.coefficient(r - m * j)
            if weight:
                rules[r][j] = weight
    return rules


# -- Pitolli (2014) ------------------------------------------------------------------
def bspline(degree: int, arity: int = 3) -> Mask:
    """B-spline mask ``b_N(z) = (1+z+...+z^(m-1))^(N+1) / m^N`` (Pitolli (2.16) for ``m = 3``).

    Support ``[0, (m-1)(N+1)]``; the basic limit function is the cardinal B-spline of degree
    ``N``.  ``arity=2`` gives the binary B-spline masks ``(1+z)^(N+1)/2^N``.

    Examples
    --------
    >>> bspline(3).coefficient_strings()
    ['1/27', '4/27', '10/27', '16/27', '19/27', '16/27', '10/27', '4/27', '1/27']
    >>> bspline(3, arity=2).coefficient_strings()
    ['1/8', '1/2', '3/4', '1/2', '1/8']
    """
    degree = require_int(degree, "N", minimum=0)
    return Mask(box(arity) ** (degree + 1) * Fraction(1, arity**degree), arity)


def _explicit_b(degree: int, lower: Callable[[int], int]) -> Mask:
    n = require_int(degree, "N", minimum=0)
    coeffs = []
    for alpha in range(0, 2 * (n + 1) + 1):
        total = sum(
            math.comb(n + 1, beta) * math.comb(beta, alpha - beta) for beta in range(lower(alpha), alpha + 1)
        )
        coeffs.append(Fraction(total, 3**n))
    return Mask(Laurent(coeffs, 0), 3)


def bspline_explicit_as_printed(degree: int) -> Mask:
    """Pitolli (2.17) exactly as printed:
    ``b_(alpha,N) = 3^-N sum_(beta=ceil((alpha+1)/2))^alpha C(N+1,beta) C(beta,alpha-beta)``.

    As printed the lower limit drops the ``beta = alpha/2`` term for even ``alpha`` (e.g.
    ``b_(0,N)`` comes out 0); compare :func:`bspline` and :func:`bspline_explicit_corrected`.

    Examples
    --------
    >>> m = bspline_explicit_as_printed(1)     # true b_1 is 1/3 2/3 1 2/3 1/3 on [0, 4]
    >>> m.offset, m.coefficient_strings()
    (1, ['2/3', '1/3', '2/3'])
    """
    return _explicit_b(degree, lambda alpha: -(-(alpha + 1) // 2))


def bspline_explicit_corrected(degree: int) -> Mask:
    """(2.17) with lower limit ``ceil(alpha/2)``: the coefficient of ``z^alpha`` in
    ``(1 + z(1+z))^(N+1) / 3^N``, equal to :func:`bspline` for every ``N``.

    Examples
    --------
    >>> bspline_explicit_corrected(4) == bspline(4)
    True
    """
    return _explicit_b(degree, lambda alpha: -(-alpha // 2))


def pitolli_abc(gamma: RationalLike, zeta: RationalLike, eta: RationalLike) -> Mask:
    """``a(gamma, zeta, eta) = {gamma, zeta, eta, 1-gamma-eta, 1-2 zeta, 1-gamma-eta, eta, zeta, gamma}``
    (Pitolli Sect. 3); bell-shaped when ``0 < gamma < zeta < eta < 1-gamma-eta < 1-2 zeta``.

    Examples
    --------
    >>> pitolli_abc("1/27", "4/27", "10/27") == bspline(3)
    True
    """
    g, z, e = (parse_rational(v, what=name) for v, name in ((gamma, "gamma"), (zeta, "zeta"), (eta, "eta")))
    return Mask(Laurent([g, z, e, 1 - g - e, 1 - 2 * z, 1 - g - e, e, z, g], 0), 3)


def a_tilde() -> Mask:
    """``a~ = a(1/8, 3/16, 3/8)`` (Pitolli Sect. 3, Fig. 1, Table 1)."""
    return pitolli_abc(Fraction(1, 8), Fraction(3, 16), Fraction(3, 8))


def a_tilde_2() -> Mask:
    """Mask (5.1) as printed: the C^2 scheme of Siddiqi--Rehan [20], support ``[0, 8]``."""
    return Mask.from_coefficients("1/72 1/8 25/72 23/36 3/4 23/36 25/72 1/8 1/72")


def a_tilde_4() -> Mask:
    """Mask (5.2) as printed: the C^4 scheme of Siddiqi--Rehan [19], support ``[0, 14]``."""
    return Mask.from_coefficients(
        "1/31104 1/384 625/31104 599/7776 19/96 2879/7776 2761/5184 115/192 "
        "2761/5184 2879/7776 19/96 599/7776 625/31104 1/384 1/31104"
    )


def _gamma(gamma: RationalLike) -> Fraction:
    return parse_rational(gamma, what="gamma")


def a_gamma_n_coefficients(gamma: RationalLike, box_power: int) -> Mask:
    """``a_{gamma,N}`` by the coefficient formula (5.3):
    ``a_alpha = gamma/3 b_(alpha,N-1) + (3-2 gamma)/3 b_(alpha-1,N-1) + gamma/3 b_(alpha-2,N-1)``.

    Examples
    --------
    >>> a_gamma_n_coefficients(1, 3) == bspline(3)      # b_N = a_{1,N} (Pitolli Sect. 5)
    True
    """
    g = _gamma(gamma)
    n = require_int(box_power, "N", minimum=1)
    b = bspline(n - 1).symbol
    combo = Laurent([g / 3, (3 - 2 * g) / 3, g / 3], 0)
    coeffs = [
        sum((combo.coefficient(s) * b.coefficient(alpha - s) for s in range(3)), Fraction(0))
        for alpha in range(2 * (n + 1) + 1)
    ]
    return Mask(Laurent(coeffs, 0), 3)


def a_gamma_n_symbol(gamma: RationalLike, box_power: int) -> Mask:
    """``a_{gamma,N}(z) = (1+z+z^2)^N (gamma z^2 + (3-2 gamma) z + gamma) / 3^N`` (Pitolli (5.4)),
    ``N = box_power``."""
    return _gamma_symbol(gamma, box_power, 3)


@functools.lru_cache(maxsize=64)
def _box_power(arity: int, power: int) -> Laurent:
    """``(1 + z + ... + z^(m-1))^power``, once per arity and power (a curve builds its family's
    mask at hundreds of parameters; Laurent polynomials are immutable)."""
    return box(arity) ** power


def _gamma_symbol(gamma: RationalLike, box_power: int, arity: int) -> Mask:
    """``(1+...+z^(m-1))^N (gamma z^2 + (m - 2 gamma) z + gamma) / m^N``: (5.4) for ``m = 3``,
    its binary analogue for ``m = 2``."""
    g = _gamma(gamma)
    n = require_int(box_power, "N", minimum=1)
    return Mask(_box_power(arity, n) * Laurent([g, arity - 2 * g, g], 0) * Fraction(1, arity**n), arity)


def four_point_ternary(mu: RationalLike) -> Mask:
    """Ternary interpolatory 4-point scheme (5.5) of Hassan et al. [13], read off its rules.

    ``lam_(3a) = lam_a``; ``lam_(3a+1) = ((-1-3mu) lam_(a-1) + (13+9mu) lam_a + (7-9mu) lam_(a+1)
    + (-1+3mu) lam_(a+2)) / 18`` and the mirror rule for ``3a+2``.  Support ``[-5, 5]``.
    """
    u = parse_rational(mu, what="mu")
    w = [(-1 - 3 * u) / 18, (13 + 9 * u) / 18, (7 - 9 * u) / 18, (-1 + 3 * u) / 18]
    rules = {
        0: {0: Fraction(1)},
        1: {-1: w[0], 0: w[1], 1: w[2], 2: w[3]},
        2: {-1: w[3], 0: w[2], 1: w[1], 2: w[0]},
    }
    return mask_from_rules(rules, 3)


def binary_analogue_a_gamma(gamma: RationalLike, box_power: int = 3) -> Mask:
    """Binary analogue of (5.3) used for Pitolli Fig. 6: ``(1+z)^N/2^(N-1) * (gamma + (2-2gamma) z + gamma z^2)/2``.

    Pitolli calls it "a binary 3-point approximating scheme generating C^2 limit functions
    (cf. [10])".  Gori--Pitolli [10] is not available here, so we take the literal binary
    counterpart of (5.3): the same combination ``gamma, 3-2gamma, gamma`` of three shifted
    B-spline masks of degree ``N-1`` with 3 replaced by the binary arity 2.  For ``N = 3`` the
    mask has 6 entries, so each of the two binary rules is a 3-point rule, and it is C^2 for
    ``0 < gamma < 2`` (the contractivity test of :mod:`subdiv.smoothness` certifies this),
    which matches the description.  ``gamma = 1/2`` gives the binary quartic B-spline.

    Examples
    --------
    >>> binary_analogue_a_gamma("1/2") == bspline(4, arity=2)
    True
    """
    return _gamma_symbol(gamma, box_power, 2)


# -- Alshammari et al. (2025) --------------------------------------------------------
def _psi(psi0: RationalLike) -> Fraction:
    return parse_rational(psi0, what="psi0")


def alshammari_rules(psi0: RationalLike) -> Mask:
    """``R_A(psi_0)`` read off the three refinement rules (4), support ``[-5, 5]``
    (``[-4, 4]`` at ``psi_0 = 4/7``, where the end entries ``(7 psi_0 - 4)/81`` vanish).

    Examples
    --------
    >>> alshammari_rules(0).coefficient_strings()[:3]
    ['-4/81', '-5/81', '0']
    >>> alshammari_rules("4/7").support, alshammari_rules("4/7") == bspline(3).shifted(-4)
    ((-4, 4), True)
    """
    p = _psi(psi0)
    rules = {
        0: {-1: 21 * p / 81, 0: (81 - 42 * p) / 81, 1: 21 * p / 81},
        1: {-1: (-5 + 14 * p) / 81, 0: (60 - 21 * p) / 81, 1: Fraction(30, 81), 2: (-4 + 7 * p) / 81},
        2: {-1: (-4 + 7 * p) / 81, 0: Fraction(30, 81), 1: (60 - 21 * p) / 81, 2: (-5 + 14 * p) / 81},
    }
    # mask_from_rules strips zero end entries (Laurent does): at psi0 = 4/7 the end entries
    # (7 psi0 - 4)/81 vanish and the support is [-4, 4] (the mask is b_3 shifted by -4);
    # the indices of the other entries are those of the rules (and of Table 1) in every case
    return mask_from_rules(rules, 3)


def alshammari_symbol(psi0: RationalLike) -> Mask:
    """``R_A(psi_0)`` read off the symbol (8):
    ``L(a) = (1+a+a^2)^4/3^4 ((7psi-4) a^-3 + (11-14psi) a^-4 + (7psi-4) a^-5)``."""
    p = _psi(psi0)
    return Mask(_box_power(3, 4) * Laurent([7 * p - 4, 11 - 14 * p, 7 * p - 4], -5) * Fraction(1, 81), 3)


def alshammari_b_mask_sect5() -> Mask:
    """The ``B`` mask printed in Alshammari Sect. 5 (eq. (15)), called there the cubic B-spline,
    centred on 0 (11 entries, support ``[-5, 5]``)."""
    return Mask.from_coefficients("1/27 3/27 7/27 10/27 13/27 13/27 13/27 10/27 7/27 3/27 1/27", offset=-5)


def deslauriers_dubuc(points: int = 4, arity: int = 3) -> Mask:
    """``points``-point Deslauriers--Dubuc interpolatory scheme of arity ``m`` [Alshammari ref. 6].

    New value ``lam_(m alpha + r) = p(alpha + r/m)`` where ``p`` interpolates
    ``lam_(alpha - n + 1 .. alpha + n)`` (``points = 2n``), computed exactly from Lagrange
    weights -- independently of (4), so that ``R_A(0) = R_D`` is a real check.

    Examples
    --------
    >>> deslauriers_dubuc(4, 2).coefficient_strings()    # the binary 4-point DD scheme
    ['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16']
    """
    points = require_int(points, "points", minimum=2)
    if points % 2:
        raise SubdivError(f"points={points} is invalid: Deslauriers-Dubuc needs an even number")
    n = points // 2
    nodes = list(range(-n + 1, n + 1))
    rules: dict[int, dict[int, Fraction]] = {}
    for r in range(arity):
        t = Fraction(r, arity)
        rule: dict[int, Fraction] = {}
        for j in nodes:
            w = Fraction(1)
            for i in nodes:
                if i != j:
                    w *= (t - i) / Fraction(j - i)
            rule[j] = w
        rules[r] = rule
    return mask_from_rules(rules, arity)


# -- registry ------------------------------------------------------------------------
class Family:
    """A named mask family: ``build(**params) -> Mask`` and its parameter names/source."""

    def __init__(
        self,
        name: str,
        build: Callable[..., Mask],
        params: tuple[str, ...],
        source: str,
        integer_params: tuple[str, ...] = (),
        defaults: dict[str, RationalLike] | None = None,
    ) -> None:
        self.name = name
        self.defaults = dict(defaults or {})
        self.build = build
        self.params = params
        self.integer_params = integer_params
        self.source = source

    def __call__(self, **params: RationalLike) -> Mask:
        params = {**self.defaults, **params}
        missing = [p for p in self.params if p not in params]
        unknown = [p for p in params if p not in self.params]
        if missing or unknown:
            raise SubdivError(
                f"family {self.name!r} takes parameters {list(self.params)}; "
                f"missing {missing}, unknown {unknown}"
            )
        values: dict[str, int | Fraction] = {}
        for key, value in params.items():
            if key in self.integer_params:
                # N's lower end depends on the family (b_N: N >= 0, a_{gamma,N}: N >= 1): its builder checks it
                values[key] = require_int(
                    value,
                    f"family {self.name!r}: {key}",
                    minimum=None if key == "N" else MIN_FAMILY_INT.get(key, 0),
                    limit=MAX_FAMILY_INT.get(key, 40),
                )
            else:
                values[key] = parse_rational(value, what=f"{self.name} parameter {key}")
        return self.build(**values)


FAMILIES: dict[str, Family] = {
    f.name: f
    for f in [
        Family(
            "bspline",
            lambda N, arity=3: bspline(N, arity),
            ("N", "arity"),
            "Pitolli eq. (2.16)",
            ("N", "arity"),
            {"arity": 3},
        ),
        Family(
            "bspline_explicit_as_printed",
            lambda N: bspline_explicit_as_printed(N),
            ("N",),
            "Pitolli eq. (2.17) as printed",
            ("N",),
        ),
        Family("pitolli_abc", pitolli_abc, ("gamma", "zeta", "eta"), "Pitolli Sect. 3"),
        Family("a_tilde", lambda: a_tilde(), (), "Pitolli Sect. 3"),
        Family("a_tilde_2", lambda: a_tilde_2(), (), "Pitolli eq. (5.1)"),
        Family("a_tilde_4", lambda: a_tilde_4(), (), "Pitolli eq. (5.2)"),
        Family(
            "a_gamma_n",
            lambda gamma, N: a_gamma_n_symbol(gamma, N),
            ("gamma", "N"),
            "Pitolli eq. (5.4)",
            ("N",),
        ),
        Family(
            "a_gamma_n_coefficients",
            lambda gamma, N: a_gamma_n_coefficients(gamma, N),
            ("gamma", "N"),
            "Pitolli eq. (5.3)",
            ("N",),
        ),
        Family("four_point_ternary", four_point_ternary, ("mu",), "Pitolli eq. (5.5)"),
        Family(
            "binary_analogue_a_gamma",
            lambda gamma, N: binary_analogue_a_gamma(gamma, N),
            ("gamma", "N"),
            "Pitolli Fig. 6 (binary analogue of (5.3))",
            ("N",),
            {"N": 3},
        ),
        Family("alshammari", alshammari_rules, ("psi0",), "Alshammari eq. (4)"),
        Family("alshammari_symbol", alshammari_symbol, ("psi0",), "Alshammari eq. (8)"),
        Family(
            "alshammari_b_mask_sect5", lambda: alshammari_b_mask_sect5(), (), "Alshammari Sect. 5, eq. (15)"
        ),
        Family(
            "deslauriers_dubuc",
            lambda points, arity: deslauriers_dubuc(points, arity),
            ("points", "arity"),
            "Alshammari ref. [6]",
            ("points", "arity"),
            {"points": 4, "arity": 3},
        ),
    ]
}


def make_mask(family: str, **params: RationalLike) -> Mask:
    """Build a mask of the named family, e.g. ``make_mask("a_gamma_n", gamma="1/4", N=3)``.

    Examples
    --------
    >>> make_mask("alshammari", psi0="5/7") == bspline(4).shifted(-5)
    True
    """
    if family not in FAMILIES:
        raise SubdivError(f"unknown family {family!r}; known: {', '.join(sorted(FAMILIES))}")
    return FAMILIES[family](**params)
