"""Ledger checkers of mask algebra and identities: printed masks and their entries, mask
properties, equal constructions, factor powers, symbols and the identities between them
(Pitolli Sects. 2-5, Alshammari (6)-(11), Sect. 3.2).

Every checker follows the contract of :mod:`subdiv.repro.ledger` (``(claim, ctx) -> (computed,
ok, note)``, a different published value changes the verdict).

Public names:

- :data:`CHECKS` -- kind name -> checker, registered in :data:`subdiv.repro.ledger.KINDS`.
- ``k_<kind>`` -- the checker of each kind:

  - ``coefficients`` (:func:`k_coefficients`) -- Check a printed mask (or its ``divided_difference``-th divided-difference mask) entry by entry.
  - ``property`` (:func:`k_property`) -- Check a boolean mask property (one of :data:`PROPERTIES`) of one mask, or of all of ``masks``.
  - ``masks_equal`` (:func:`k_masks_equal`) -- Check whether masks ``a`` and ``b`` are equal (optionally ``up_to_shift``).
  - ``bell_difference_masks`` (:func:`k_bell_difference_masks`) -- Check that the divided-difference masks of the given ``orders`` are all bell-shaped.
  - ``formulas_equal`` (:func:`k_formulas_equal`) -- Check whether the explicit B-spline formula (2.17) as printed equals the B-spline masks for ``N = 1 .. max_N``.
  - ``coefficient_at`` (:func:`k_coefficient_at`) -- One printed entry (a table cell) of a mask or of its order-l divided-difference mask (Pitolli (2.14)).
  - ``families_equal`` (:func:`k_families_equal`) -- Two constructions agree on every grid point, e.g. Pitolli (5.3) = (5.4), b_N = a_{1,N}.
  - ``family_property`` (:func:`k_family_property`) -- A property at every grid point of a family (bell shape (2.15), sum rules (2.8), ...).
  - ``factor_power`` (:func:`k_factor_power`) -- Power of ``(1+z+z^2)`` in the symbol (Alshammari (8), Sect. 3.2).
  - ``generation_degree`` (:func:`k_generation_degree`) -- Degree of generated polynomials, ``factor power - 1`` (Alshammari Def. 3, Sect. 3.2).
  - ``generation_from_factor`` (:func:`k_generation_from_factor`) -- Alshammari Sect. 3.2: "(1+a+a^2)^delta ... generating all polynomials of degree at most delta".
  - ``b0_unique`` (:func:`k_b0_unique`) -- Pitolli Sect. 2: b0 = {1,1,1} is the only mask on [0, 2] with the sum rules (2.8), and it is not bell-shaped, so no bell-shaped mask with support [0, 2] satisfies (2.8).
  - ``relative_difference`` (:func:`k_relative_difference`) -- Pitolli Sect. 5: (5.2) vs a_{3/2^7,6} "difference in the order of 3%": max |a-b| / max a, rounded to a whole percent, against the printed percentage.
  - ``difference_factor`` (:func:`k_difference_factor`) -- Pitolli (2.11), (3.2), (4.3)-(4.5), (2.14): ``Delta^l (S_a lam) = S_c (Delta^l lam)`` with ``c = kappa a(z)/(1+z+z^2)^l``; tests the printed factor ``kappa`` on random exact data. ``divided: true``: the same for divided differences (``3^l Delta^l`` at the finer level).
  - ``alshammari_identity`` (:func:`k_alshammari_identity`) -- Alshammari (6), (9), (15) with D_2 of (7): the mask of R_A(psi0) equals R_D + psi0/81 D_2 (6), R_B - (1-psi0)/81 D_2 (9), (15) (with R_B = mask B of Sect. 5); on a grid of exact psi0.
  - ``divided_symbol`` (:func:`k_divided_symbol`) -- Alshammari Theorem 4 proof: printed symbol ``L_beta = (1+a+a^2)^p / 3^e (...)`` with the (8) bracket, against the divided-difference mask ``m^[beta] = 3^beta L / (1+a+a^2)^beta`` (up to a shift).
  - ``eq11`` (:func:`k_eq11`) -- Alshammari (11) as printed, ``L_beta(a) = sum_n m_n^[beta]`` (no ``a^n``): a number, not the symbol.
  - ``quotient_factor`` (:func:`k_quotient_factor`) -- The constant ``kappa`` with ``(1+z+z^2)^-j d^l(z) = kappa a(z)/(1+z+z^2)^(l+j)``, where ``d^l = 3^l a/(1+z+z^2)^l`` is the divided-difference symbol of Pitolli (2.14) (``order`` = l, ``box_power`` = j), against the printed factor ``published`` of the other equation, e.g. Pitolli (4.5) ``c = (1+z+z^2)^-1 d^1`` against the ``3`` of (4.4) ``c = (1+z+z^2)^-2 3 a``.
  - ``bell_shaped_literal`` (:func:`k_bell_shaped_literal`) -- Pitolli (2.15) read literally on a family grid (``family`` + ``grid``/``fixed`` with ``N``): ``supp(a) = [0, 2(N+1)]`` with the family's own indexing ``{a_alpha}_{0 <= alpha <= 2(N+1)}`` ((5.3)), ``a_alpha > 0`` there, symmetric, ``a_alpha < a_(alpha+1)`` for ``0 <= alpha <= N``. ``order`` (optional, l >= 1): the same for the divided-difference mask ``d^l`` of (2.14), whose index range is ``[0, 2(N-l+1)]``. Unlike ``Mask.is_bell_shaped`` a support that starts at 1 (a zero first coefficient, e.g. ``a_{0,N}`` of (5.4)) is not bell-shaped.
"""

from __future__ import annotations

import itertools
import random
from fractions import Fraction

from ..families import alshammari_rules, bspline, bspline_explicit_as_printed, make_mask
from ..laurent import Laurent, box
from ..mask import Mask
from ..polynomials import generation_degree
from ..rational import format_rational, parse_rational
from ..refine import Sequence, refine
from ..smoothness import certify_smoothness
from .claim_args import (
    _bool,
    _d2_operator,
    _diff,
    _err,
    _family,
    _family_mask,
    _fmt_list,
    _grid_points,
    _int,
    _mask,
    _masks_of,
    _named_mask,
    _point,
    _q,
    _random_exact,
    _search_verdict,
    _sup,
    _values_for,
)
from .config import ConfigError

__all__ = [
    "CHECKS",
    "k_coefficients",
    "k_property",
    "k_masks_equal",
    "k_bell_difference_masks",
    "k_formulas_equal",
    "k_coefficient_at",
    "k_families_equal",
    "k_family_property",
    "k_factor_power",
    "k_generation_degree",
    "k_generation_from_factor",
    "k_b0_unique",
    "k_relative_difference",
    "k_difference_factor",
    "k_alshammari_identity",
    "k_divided_symbol",
    "k_eq11",
    "k_quotient_factor",
    "k_bell_shaped_literal",
]


def k_coefficients(claim, ctx):
    """Check a printed mask (or its ``divided_difference``-th divided-difference mask) entry by entry.

    The masks as printed in either paper (e.g. Pitolli (5.2)-(5.5)) and their divided-difference masks (Pitolli (2.14)).

    Returns ``(computed, ok, note)``: the computed coefficients as an exact list, whether they
    equal the printed ``published`` list, and the differing positions (``""`` when equal).
    """
    mask = _named_mask(ctx, claim["mask"], claim)
    if claim.get("divided_difference"):
        mask = mask.divided_difference_mask(claim["divided_difference"])
    computed = list(mask.coefficients)
    printed = [parse_rational(v, what=f"{claim['id']} published") for v in claim["published"]]
    diff = [
        i
        for i in range(max(len(printed), len(computed)))
        if i >= len(printed) or i >= len(computed) or printed[i] != computed[i]
    ]
    note = "" if not diff else f"differs at positions {diff}"
    return _fmt_list(computed), printed == computed, note


# -- the mask properties of k_property (Pitolli Sect. 2) ------------------------------------------
def _sum_rules(m):
    """The basic sum rules, Pitolli (2.8)."""
    return m.satisfies_sum_rules()


def _bell_shaped(m):
    """The bell shape, Pitolli (2.15)."""
    return m.is_bell_shaped()


def _symmetric(m):
    """Symmetric entries (Pitolli Sect. 2)."""
    return m.is_symmetric()


def _positive(m):
    """Positive entries on the support (Pitolli Sect. 2)."""
    return m.is_positive()


def _interpolatory(m):
    """Old points kept (Pitolli (5.5), Alshammari ``R_A`` at ``psi0 = 0``)."""
    return m.is_interpolatory()


def _difference_mask_nonnegative(m):
    """The first difference mask ``a/(1+z+z^2)`` exists and is nonnegative (Pitolli (3.2)-(3.3))."""
    return m.factor_power() >= 1 and m.difference_mask(1).is_nonnegative()


def _d1_bell_shaped(m):
    """The divided-difference mask ``d^1`` of Pitolli (2.14) exists and is bell-shaped (2.15)."""
    return m.factor_power() >= 1 and m.divided_difference_mask(1).is_bell_shaped()


def _d1_satisfies_sum_rules(m):
    """The divided-difference mask ``d^1`` of Pitolli (2.14) exists and satisfies the sum rules (2.8)."""
    return m.factor_power() >= 1 and m.divided_difference_mask(1).satisfies_sum_rules()


#: property name (the ``property`` of a property claim) -> its test on one mask
PROPERTIES = {
    "satisfies_sum_rules": _sum_rules,
    "bell_shaped": _bell_shaped,
    "symmetric": _symmetric,
    "positive": _positive,
    "interpolatory": _interpolatory,
    "difference_mask_nonnegative": _difference_mask_nonnegative,
    "d1_bell_shaped": _d1_bell_shaped,
    "d1_satisfies_sum_rules": _d1_satisfies_sum_rules,
}


def k_property(claim, ctx):
    """Check a boolean mask property (one of :data:`PROPERTIES`) of one mask, or of all of ``masks``.

    The properties of Pitolli Sect. 2: sum rules (2.8), bell shape (2.15), symmetry, positivity, interpolation; the difference masks (3.2)-(3.3), (2.14).

    Returns ``(computed, ok, note)``: ``"true"``/``"false"`` (all masks), whether it equals
    ``published``, and the value per mask when there are several.
    """
    prop = claim["property"]
    if prop not in PROPERTIES:
        raise ConfigError(
            f"config/claims.yaml: {claim['id']}: property {prop!r} unknown; known: {', '.join(PROPERTIES)}"
        )
    values = [PROPERTIES[prop](_named_mask(ctx, name, claim)) for name in claim["masks"]]
    computed = all(values) if len(values) > 1 else values[0]
    return (
        str(computed).lower(),
        computed == bool(claim["published"]),
        (
            ""
            if len(values) == 1
            else "per mask: " + ", ".join(f"`{n}`: {str(v).lower()}" for n, v in zip(claim["masks"], values))
        ),
    )


def k_masks_equal(claim, ctx):
    """Check whether masks ``a`` and ``b`` are equal (optionally ``up_to_shift``).

    E.g. two masks of Pitolli Sect. 5 printed in two ways.

    Returns ``(computed, ok, note)``: ``"true"``/``"false"``, whether it equals ``published``, and
    both coefficient lists when they differ.
    """
    a, b = _named_mask(ctx, claim["a"], claim), _named_mask(ctx, claim["b"], claim)
    if claim.get("up_to_shift"):
        same = a.coefficients == b.coefficients and a.arity == b.arity
    else:
        same = a == b
    note = (
        ""
        if same
        else f"`{claim['a']}` = {_fmt_list(a.coefficients)}; `{claim['b']}` = {_fmt_list(b.coefficients)}"
    )
    return str(same).lower(), same == bool(claim["published"]), note


def k_bell_difference_masks(claim, ctx):
    """Check that the divided-difference masks of the given ``orders`` are all bell-shaped.

    Pitolli Sect. 4: bell-shaped divided-difference masks (2.14), (2.15) give convexity preservation.

    Returns ``(computed, ok, note)``: ``bell``/``not bell`` per order, whether "all bell" equals
    ``published``, and ``""``.
    """
    mask = _named_mask(ctx, claim["mask"], claim)
    orders = claim["orders"]
    flags = []
    for order in orders:
        flags.append(mask.factor_power() >= order and mask.divided_difference_mask(order).is_bell_shaped())
    computed = ", ".join(f"$d^{_sup(o)}$: {'bell' if f else 'not bell'}" for o, f in zip(orders, flags))
    return computed, all(flags) == bool(claim["published"]), ""


def k_formulas_equal(claim, ctx):
    """Check whether the explicit B-spline formula (2.17) as printed equals the B-spline masks for
    ``N = 1 .. max_N``.

    Pitolli (2.17), Sect. 2.

    Returns ``(computed, ok, note)``: the ``N`` where they differ (if any), whether "equal" matches
    ``published``, and the correction of (2.17) when they differ.
    """
    diffs = [n for n in range(1, int(claim["max_N"]) + 1) if bspline(n) != bspline_explicit_as_printed(n)]
    computed = "equal for all N" if not diffs else f"differ for N in {diffs}"
    return (
        computed,
        (not diffs) == bool(claim["published"]),
        "(2.17) lower limit should be $\\lceil \\alpha/2 \\rceil$" if diffs else "",
    )


# ------------------------------------------------------------------ masks and tables
def k_coefficient_at(claim, ctx):
    """One printed entry (a table cell) of a mask or of its order-l divided-difference mask (Pitolli (2.14))."""
    mask = _mask(ctx, claim, claim["mask"])
    if claim.get("divided_difference"):
        mask = mask.divided_difference_mask(int(claim["divided_difference"]))
    coeffs = list(mask.coefficients)
    i = int(claim["index"])
    value = coeffs[i] if 0 <= i < len(coeffs) else None
    computed = "(no entry)" if value is None else format_rational(value)
    return computed, value == _q(claim["published"], claim), f"entry {i} of {len(coeffs)}"


def k_families_equal(claim, ctx):
    """Two constructions agree on every grid point, e.g. Pitolli (5.3) = (5.4), b_N = a_{1,N}."""

    def same(params):
        a = _family_mask(claim, claim["a"]["family"], dict(params, **claim["a"].get("fixed", {})))
        b = _family_mask(claim, claim["b"]["family"], dict(params, **claim["b"].get("fixed", {})))
        return (a.coefficients == b.coefficients) if claim.get("up_to_shift") else (a == b)

    return _at_every_grid_point(claim, same, "equal at all", "differ at")


def _at_every_grid_point(claim, test, all_text: str, some_text: str):
    """``(computed, ok, note)`` of a statement that ``test(params)`` holds at every grid point."""
    points = _grid_points(claim)
    failed = [label for label, params in points if not test(params)]
    computed = f"{all_text} {len(points)} grid points" if not failed else f"{some_text} {', '.join(failed)}"
    return computed, (not failed) == _bool(claim), ""


def _d_bell_1_to_n_minus_1(m, params):
    """Pitolli Sect. 5: the divided-difference masks ``d^l`` (2.14), ``l = 1..N-1``, are all bell-shaped."""
    return all(
        m.factor_power() >= order and m.divided_difference_mask(order).is_bell_shaped()
        for order in range(1, int(params["N"]))
    )


#: property name (the ``property`` of a family_property claim) -> its test at one grid point
PROPS = {
    "bell_shaped": lambda m, params: _bell_shaped(m),
    "sum_rules": lambda m, params: _sum_rules(m),
    "positive": lambda m, params: _positive(m),
    "d_bell_1_to_N_minus_1": _d_bell_1_to_n_minus_1,
    "converges": None,  # handled below (needs max_L)
}


def k_family_property(claim, ctx):
    """A property at every grid point of a family (bell shape (2.15), sum rules (2.8), ...).

    Pitolli Sects. 3 and 5: the families a(gamma, zeta, eta) and a_{gamma,N}.
    """
    prop = claim["property"]
    if prop not in PROPS:
        raise _err(claim, "property", prop, f"unknown; known: {', '.join(PROPS)}")

    def holds(params):
        m = _family_mask(claim, claim["family"], params)
        return (
            certify_smoothness(m, ctx["max_L"]).certified_k >= 0
            if prop == "converges"
            else PROPS[prop](m, params)
        )

    return _at_every_grid_point(claim, holds, "holds at all", "fails at")


def k_factor_power(claim, ctx):
    """Power of ``(1+z+z^2)`` in the symbol (Alshammari (8), Sect. 3.2)."""
    pows = [(label, m.factor_power()) for label, m in _masks_of(claim, ctx)]
    ok = all((p >= _int(claim)) if claim.get("at_least") else (p == _int(claim)) for _, p in pows)
    return "; ".join(f"{label}: {p}" for label, p in pows), ok, ""


def k_generation_degree(claim, ctx):
    """Degree of generated polynomials, ``factor power - 1`` (Alshammari Def. 3, Sect. 3.2)."""
    degs = [(label, generation_degree(m)) for label, m in _masks_of(claim, ctx)]
    return "; ".join(f"{label}: {d}" for label, d in degs), all(d == _int(claim) for _, d in degs), ""


def k_generation_from_factor(claim, ctx):
    """Alshammari Sect. 3.2: "(1+a+a^2)^delta ... generating all polynomials of degree at most delta"."""
    rows = [(label, m.factor_power(), generation_degree(m)) for label, m in _masks_of(claim, ctx)]
    offset = _int(claim)  # printed: degree = delta + offset
    ok = all(d == p + offset for _, p, d in rows)
    return (
        "; ".join(f"{label}: $\\delta = {p}$, degree {d}" for label, p, d in rows),
        ok,
        "published: degree minus $\\delta$",
    )


def k_b0_unique(claim, ctx):
    """Pitolli Sect. 2: b0 = {1,1,1} is the only mask on [0, 2] with the sum rules (2.8), and it is
    not bell-shaped, so no bell-shaped mask with support [0, 2] satisfies (2.8).

    A mask on [0, 2] has one entry per residue class mod 3, so (2.8) fixes each entry to 1."""
    classes = {r: [a for a in range(3) if a % 3 == r] for r in range(3)}
    unique = all(len(v) == 1 for v in classes.values())
    mask = Mask(Laurent([Fraction(1)] * 3, 0), 3)
    none_bell = unique and not mask.is_bell_shaped()
    computed = (
        f"solutions of (2.8) on [0, 2]: {'unique, {1, 1, 1}' if unique else 'not unique'}; "
        f"bell-shaped: {str(mask.is_bell_shaped()).lower()}"
    )
    return computed, none_bell == _bool(claim), ""


def k_relative_difference(claim, ctx):
    """Pitolli Sect. 5: (5.2) vs a_{3/2^7,6} "difference in the order of 3%": max |a-b| / max a, rounded
    to a whole percent, against the printed percentage."""
    a, b = _mask(ctx, claim, claim["a"]), _mask(ctx, claim, claim["b"])
    diff = max(abs(x - y) for x, y in zip(a.coefficients, b.coefficients))
    rel = diff / max(a.coefficients)
    pct = round(float(rel) * 100)
    want = _q(claim["published"], claim)
    entry = max(abs(x - y) / x for x, y in zip(a.coefficients, b.coefficients))
    return (
        f"max|diff|/max = {float(rel) * 100:.2f}% (rounds to {pct}%)",
        pct == round(float(want) * 100),
        f"entrywise relative difference up to {float(entry) * 100:.0f}%",
    )


def k_difference_factor(claim, ctx):
    """Pitolli (2.11), (3.2), (4.3)-(4.5), (2.14): ``Delta^l (S_a lam) = S_c (Delta^l lam)`` with
    ``c = kappa a(z)/(1+z+z^2)^l``; tests the printed factor ``kappa`` on random exact data.
    ``divided: true``: the same for divided differences (``3^l Delta^l`` at the finer level)."""
    order = int(claim["order"])
    kappa = _q(claim["published"], claim)
    rng = random.Random(7)
    results = {}
    for label, m in _masks_of(claim, ctx):
        lam = _random_exact(rng, 14)
        lhs = refine(m, Sequence.from_values(lam), 1)
        lhs_d = _diff(list(lhs.values), order)
        if claim.get(
            "divided"
        ):  # divided differences: D^l lam^(k+1) = 3^l Delta^l lam^(k+1) relative to level k
            lhs_d = [v * 3**order for v in lhs_d]
        lhs_start = lhs.start + order
        reference = Fraction(3) ** order if claim.get("divided") else Fraction(1)
        for test_kappa in (kappa, reference):
            c = Mask(m.quotient_by_box(order) * test_kappa, 3)
            rhs = refine(c, Sequence.from_values(_diff(lam, order), order), 1)
            common = [i for i in range(len(rhs.values)) if 0 <= rhs.start + i - lhs_start < len(lhs_d)]
            results[(label, test_kappa)] = bool(common) and all(
                rhs.values[i] == lhs_d[rhs.start + i - lhs_start] for i in common
            )
    reference = Fraction(3) ** order if claim.get("divided") else Fraction(1)
    holds = all(v for (label, k), v in results.items() if k == kappa)
    ref_ok = all(v for (label, k), v in results.items() if k == reference)
    computed = (
        f"factor {format_rational(kappa)}: {'holds' if holds else 'fails'}; "
        f"factor {format_rational(reference)}: {'holds' if ref_ok else 'fails'}"
    )
    return computed, holds, ""


def _masks_sum(a: Mask, b: Mask, s: Fraction) -> Mask:
    return Mask(a.symbol + b.symbol * s, 3)


def k_alshammari_identity(claim, ctx):
    """Alshammari (6), (9), (15) with D_2 of (7): the mask of R_A(psi0) equals R_D + psi0/81 D_2 (6),
    R_B - (1-psi0)/81 D_2 (9), (15) (with R_B = mask B of Sect. 5); on a grid of exact psi0.

    (7): the psi0-part of the rules (4) equals D_2/81."""
    which = claim["equation"]
    d2 = _d2_operator()
    if which == "eq6":
        printed = claim.get("rd_printed")
        if not isinstance(printed, dict) or set(printed) != {"coefficients", "offset"}:
            raise _err(claim, "rd_printed", printed, "give {coefficients: '...', offset: n}, R_D as printed")
        rd = Mask.from_coefficients(printed["coefficients"], offset=int(printed["offset"]))
    rb = make_mask("alshammari_b_mask_sect5")
    bad = []
    for p in claim["grid"]["psi0"]:
        psi = _q(p, claim, "grid.psi0")
        ra = alshammari_rules(psi)
        if which == "eq6":
            other = _masks_sum(rd, d2, psi / 81)
        elif which in ("eq9", "eq15"):
            other = _masks_sum(rb, d2, -(1 - psi) / 81)
        elif which == "eq7":
            other = _masks_sum(alshammari_rules(0), d2, psi / 81)
        else:
            raise _err(claim, "equation", which, "use eq6, eq7, eq9 or eq15")
        if not (ra.symbol - other.symbol).is_zero:
            bad.append(p)
    return _search_verdict(
        claim,
        bad,
        f"holds for {_values_for('psi0', claim['grid']['psi0'])}",
        lambda b: f"fails for {_values_for('psi0', b)}",
        "$D_2$ assembled from (7) with $D^2$ of (2); $R_D$ as printed before (6)",
    )


def k_divided_symbol(claim, ctx):
    """Alshammari Theorem 4 proof: printed symbol ``L_beta = (1+a+a^2)^p / 3^e (...)`` with the (8) bracket,
    against the divided-difference mask ``m^[beta] = 3^beta L / (1+a+a^2)^beta`` (up to a shift)."""
    beta = int(claim["beta"])
    p, e = (int(v) for v in claim["published"])
    mask = _mask(ctx, claim, claim["mask"])
    bracket = mask.quotient_by_box(4) * Fraction(3) ** 4
    printed = box(3) ** p * bracket * Fraction(1, 3**e)
    true = mask.divided_difference_mask(beta)
    same = tuple(printed.coeffs) == true.coefficients
    return (
        f"$m^{{[{beta}]}} = (1+a+a^2)^{_sup(4 - beta)}/3^{_sup(4 - beta)}\\,(\\dots)$, i.e. [{4 - beta}, {4 - beta}]",
        same,
        "the bracket $(\\dots)$ is that of (8)",
    )


def k_eq11(claim, ctx):
    """Alshammari (11) as printed, ``L_beta(a) = sum_n m_n^[beta]`` (no ``a^n``): a number, not the symbol."""
    beta = int(claim["beta"])
    m = _mask(ctx, claim, claim["mask"]).divided_difference_mask(beta)
    total = sum(m.coefficients, Fraction(0))
    equal = len(m.coefficients) == 1 and m.coefficients[0] == total
    return (
        f"$\\sum_n m^{{[{beta}]}}_n = {format_rational(total)}$; $L_{_sup(beta)}$ has {len(m.coefficients)} coefficients",
        equal == _bool(claim),
        "with $a^n$ the definition is the symbol of $m^{[\\beta]}$",
    )


def _masks(claim, ctx):
    out = []
    for name in claim["masks"]:
        if name not in ctx["masks"]:
            raise _err(claim, "masks", name, "no such mask in config/masks.yaml")
        out.append((name, ctx["masks"][name]))
    return out


def k_quotient_factor(claim, ctx):
    """The constant ``kappa`` with ``(1+z+z^2)^-j d^l(z) = kappa a(z)/(1+z+z^2)^(l+j)``, where
    ``d^l = 3^l a/(1+z+z^2)^l`` is the divided-difference symbol of Pitolli (2.14) (``order`` = l,
    ``box_power`` = j), against the printed factor ``published`` of the other equation, e.g.
    Pitolli (4.5) ``c = (1+z+z^2)^-1 d^1`` against the ``3`` of (4.4) ``c = (1+z+z^2)^-2 3 a``.

    Returns ``(computed, ok, note)``: the ratio per mask (exact; "not constant" if the two symbols
    are not proportional), whether every ratio equals ``published``, and ``""``.
    """
    order, extra = int(claim["order"]), int(claim["box_power"])
    want = parse_rational(claim["published"], what=f"{claim['id']} published")
    parts, ok = [], True
    for name, m in _masks(claim, ctx):
        lhs = Mask(m.divided_difference_mask(order).quotient_by_box(extra), m.arity).coefficients
        rhs = Mask(m.quotient_by_box(order + extra), m.arity).coefficients
        ratios = {x / y for x, y in zip(lhs, rhs) if y != 0}
        if len(lhs) != len(rhs) or len(ratios) != 1 or any(y == 0 and x != 0 for x, y in zip(lhs, rhs)):
            parts.append(f"`{name}`: not constant")
            ok = False
            continue
        r = ratios.pop()
        parts.append(f"`{name}`: {format_rational(r)}")
        ok = ok and r == want
    return (
        "; ".join(parts),
        ok,
        f"$d^{_sup(order)}$ of (2.14) divided by $(1+z+z^2)^{_sup(extra)}$ over $a/(1+z+z^2)^{_sup(order + extra)}$",
    )


def _grid(claim):

    grid, fixed = claim.get("grid", {}), claim.get("fixed", {})
    keys = sorted(grid)
    pts = []
    for combo in itertools.product(*(grid[k] for k in keys)):
        pts.append((_point(dict(zip(keys, combo))), dict(fixed, **dict(zip(keys, combo)))))
    return pts or [("", dict(fixed))]


def _bell_literal(m: Mask, n: int) -> bool:
    """(2.15) with supp = [0, 2(n+1)] in the paper's indexing: a_alpha > 0 for 0 <= alpha <= 2(n+1)."""
    if m.offset != 0 or m.support != (0, 2 * (n + 1)):
        return False
    a = list(m.coefficients)
    return all(x > 0 for x in a) and a == a[::-1] and all(a[i] < a[i + 1] for i in range(n + 1))


def k_bell_shaped_literal(claim, ctx):
    """Pitolli (2.15) read literally on a family grid (``family`` + ``grid``/``fixed`` with ``N``):
    ``supp(a) = [0, 2(N+1)]`` with the family's own indexing ``{a_alpha}_{0 <= alpha <= 2(N+1)}``
    ((5.3)), ``a_alpha > 0`` there, symmetric, ``a_alpha < a_(alpha+1)`` for ``0 <= alpha <= N``.
    ``order`` (optional, l >= 1): the same for the divided-difference mask ``d^l`` of (2.14), whose
    index range is ``[0, 2(N-l+1)]``.  Unlike ``Mask.is_bell_shaped`` a support that starts at 1
    (a zero first coefficient, e.g. ``a_{0,N}`` of (5.4)) is not bell-shaped.

    Returns ``(computed, ok, note)``: the grid points where (2.15) fails, whether "holds at every
    point" equals ``published`` (true/false), and ``""``.
    """
    pub = claim["published"]
    if not isinstance(pub, bool):
        raise _err(claim, "published", pub, "true or false")
    order = int(claim.get("order", 0))
    failed = []
    pts = _grid(claim)
    for label, params in pts:
        m = _family(claim, params)
        n = int(params["N"])
        if order:
            if m.factor_power() < order:
                failed.append(label)
                continue
            q = Mask(m.quotient_by_box(order), m.arity)
            # the quotient keeps the offset of the first nonzero coefficient of a
            d = Mask(Laurent([c * Fraction(m.arity) ** order for c in q.coefficients], q.offset), m.arity)
            if not _bell_literal(d, n - order):
                failed.append(label)
        elif not _bell_literal(m, n):
            failed.append(label)
    computed = f"holds at all {len(pts)} grid points" if not failed else "fails at " + ", ".join(failed)
    return computed, (not failed) == pub, "(2.15) with the support $[0, 2(N+1)]$ of the paper's indexing"


#: kind name -> checker (registered in subdiv.repro.ledger.KINDS)
CHECKS = {
    "coefficients": k_coefficients,
    "property": k_property,
    "masks_equal": k_masks_equal,
    "bell_difference_masks": k_bell_difference_masks,
    "formulas_equal": k_formulas_equal,
    "coefficient_at": k_coefficient_at,
    "families_equal": k_families_equal,
    "family_property": k_family_property,
    "factor_power": k_factor_power,
    "generation_degree": k_generation_degree,
    "generation_from_factor": k_generation_from_factor,
    "b0_unique": k_b0_unique,
    "relative_difference": k_relative_difference,
    "difference_factor": k_difference_factor,
    "alshammari_identity": k_alshammari_identity,
    "divided_symbol": k_divided_symbol,
    "eq11": k_eq11,
    "quotient_factor": k_quotient_factor,
    "bell_shaped_literal": k_bell_shaped_literal,
}
