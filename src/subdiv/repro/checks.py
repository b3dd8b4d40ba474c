"""Checker kinds of the claims ledger: mask algebra and identities, families, shape preservation, printed data.

Each checker takes ``(claim, ctx)`` and returns ``(computed, ok, note)``; ``ok`` is ``True``
(match), ``False`` (mismatch) or ``None`` (unverifiable).  Every checker compares the
*published* value of the claim with a computation, so a different published value changes the
verdict (``tests/test_ledger.py`` feeds each claim a perturbed value).  The docstrings name the
equation each checker tests.  ``grid`` arguments are cartesian products of exact parameters.

Public names:

- :data:`CHECKS` -- kind name -> checker; merged into :data:`subdiv.repro.claims.KINDS`.
- ``k_*`` -- the checkers themselves, one per kind (``k_eq18`` checks kind ``eq18``).
- :data:`PROPS`, :data:`RANDOM_PROPS` -- the mask properties the family and random kinds can test.
"""

from __future__ import annotations

import itertools
import random
import re
from fractions import Fraction

from ..errors import SubdivError
from ..families import FAMILIES, alshammari_rules, bspline, make_mask, mask_from_rules
from ..laurent import Laurent, box
from ..derivative import limit_derivative
from ..limit import basic_limit_at_integers, support_of_basic_limit_function
from ..mask import Mask
from ..polynomials import generation_degree, limit_of_polynomial, poly_eval
from ..rational import format_rational, parse_rational
from ..refine import Sequence, refine
from ..shape import shape_preservation_order
from ..smoothness import certify_smoothness, smoothness_upper_bound
from .config import ConfigError
from .theorems import random_bell_masks

__all__ = ["CHECKS"]



def _err(claim, key, value, what):
    return ConfigError(f"config/claims.yaml: {claim['id']}.{key}: {value!r}: {what}")


def _q(text, claim, key="published") -> Fraction:
    try:
        return parse_rational(text, what=f"{claim['id']} {key}")
    except SubdivError as err:
        raise _err(claim, key, text, str(err)) from None


def _bool(claim) -> bool:
    pub = claim["published"]
    if not isinstance(pub, bool):
        raise _err(claim, "published", pub, "must be true or false for this kind")
    return pub


def _search_verdict(claim, bad, holds_text: str, fails_text, note: str = "") -> tuple[str, bool, str]:
    """Verdict of a "for all" claim checked by a search: ``bad`` is the first counterexample found
    (``None``: none) or the list of failures (empty: none); ``fails_text(bad)`` describes them."""
    holds = bad is None or (isinstance(bad, list) and not bad)
    return (holds_text if holds else fails_text(bad)), holds == _bool(claim), note


def _int(claim) -> int:
    pub = claim["published"]
    if isinstance(pub, bool) or not isinstance(pub, int):
        raise _err(claim, "published", pub, "must be an integer for this kind")
    return pub


def _mask(ctx, claim, name):
    if name not in ctx["masks"]:
        raise _err(claim, "mask", name, "no such mask in config/masks.yaml")
    return ctx["masks"][name]


def _grid_points(claim):
    """``[(label, params)]`` of the cartesian product ``claim['grid']`` plus ``claim['fixed']``."""
    grid = claim.get("grid", {})
    fixed = claim.get("fixed", {})
    keys = sorted(grid)
    out = []
    for combo in itertools.product(*(grid[k] for k in keys)):
        params = dict(fixed, **dict(zip(keys, combo)))
        label = ",".join(f"{k}={v}" for k, v in zip(keys, combo))
        out.append((label, params))
    return out or [("", dict(fixed))]


def _family_mask(claim, family, params):
    if family not in FAMILIES:
        raise _err(claim, "family", family, f"unknown; known: {', '.join(sorted(FAMILIES))}")
    fam = FAMILIES[family]
    return make_mask(family, **{k: v for k, v in params.items() if k in fam.params})


def _masks_of(claim, ctx):
    """``[(label, mask)]`` from ``masks: [names]`` or ``family`` + ``grid``."""
    if "masks" in claim:
        return [(n, _mask(ctx, claim, n)) for n in claim["masks"]]
    if "mask" in claim:
        return [(claim["mask"], _mask(ctx, claim, claim["mask"]))]
    return [(label, _family_mask(claim, claim["family"], p)) for label, p in _grid_points(claim)]


def _fmt(v):
    return format_rational(v) if isinstance(v, Fraction) else str(v)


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


def _smooth(mask, max_L):
    cert = certify_smoothness(mask, max_L)
    upper = smoothness_upper_bound(mask)["upper_k"]
    return cert.certified_k, upper


def k_smoothness_grid(claim, ctx):
    """``C^k`` claimed for every mask (or grid point): certified (exact contractivity, Pitolli (2.13),
    Alshammari Thms 2-3) and excluded (spectral bound) values; ``mode: exact`` also claims "not C^(k+1)".

    match: every mask certified ``>= k`` (and, for ``exact``, excluded above ``k``);
    mismatch: some mask is excluded at ``k`` (or, for ``exact``, certified above ``k``);
    otherwise unverifiable.
    """
    k = _int(claim)
    exact = claim.get("mode", "at_least") == "exact"
    parts, ok = [], True
    for label, mask in _masks_of(claim, ctx):
        cert, upper = _smooth(mask, ctx["max_L"])
        parts.append(f"{label}: certified C^{cert}, not C^{upper + 1}")
        if upper < k or (exact and cert > k):
            ok = False
        elif ok is not False and (cert < k or (exact and upper > k)):
            ok = None
    return "; ".join(parts), ok, "certified = proven by the exact norm test; 'not C^j' = excluded by the spectral bound"


PROPS = {
    "bell_shaped": lambda m, p: m.is_bell_shaped(),
    "sum_rules": lambda m, p: m.satisfies_sum_rules(),
    "positive": lambda m, p: m.is_positive(),
    "d_bell_1_to_N_minus_1": lambda m, p: all(
        m.factor_power() >= l and m.divided_difference_mask(l).is_bell_shaped() for l in range(1, int(p["N"]))),
    "converges": None,  # handled below (needs max_L)
}


def k_family_property(claim, ctx):
    """A property at every grid point of a family (bell shape (2.15), sum rules (2.8), ...)."""
    prop = claim["property"]
    if prop not in PROPS:
        raise _err(claim, "property", prop, f"unknown; known: {', '.join(PROPS)}")
    def holds(params):
        m = _family_mask(claim, claim["family"], params)
        return certify_smoothness(m, ctx["max_L"]).certified_k >= 0 if prop == "converges" else PROPS[prop](m, params)

    return _at_every_grid_point(claim, holds, "holds at all", "fails at")


def k_shape_order(claim, ctx):
    """Largest ``l`` with nonnegative difference masks ``a/(1+z+z^2)^j``, ``j <= l`` (Pitolli (3.2), (4.3)):
    the order of differences whose sign the scheme preserves for all data."""
    k = _int(claim)
    if claim.get("per_point_N_minus_1"):
        parts, offsets = [], []
        for label, params in _grid_points(claim):
            order = shape_preservation_order(_family_mask(claim, claim["family"], params))
            offsets.append(order - (int(params["N"]) - 1))
            parts.append(f"{label}: {order}")
        return ("; ".join(parts) + f"; smallest order - (N-1) = {min(offsets)}", min(offsets) == k,
                "published: the order guaranteed for every grid point, as an offset from N-1 (0: order N-1 as printed)")
    orders = [(label, shape_preservation_order(m)) for label, m in _masks_of(claim, ctx)]
    computed = "; ".join(f"{label}: {o}" for label, o in orders)
    return computed, all(o == k for _, o in orders), ""


def k_shape_order_at_least(claim, ctx):
    """The scheme preserves the sign of differences of order ``l`` for all data (difference mask test)."""
    k = _int(claim)
    orders = [(label, shape_preservation_order(m)) for label, m in _masks_of(claim, ctx)]
    return "; ".join(f"{label}: order {o}" for label, o in orders), all(o >= k for _, o in orders), ""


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
    return "; ".join(f"{label}: delta={p}, degree={d}" for label, p, d in rows), ok, "published: degree - delta"


def k_support_within(claim, ctx):
    """Support of the basic limit function ``[low/(m-1), high/(m-1)]`` lies in the printed interval."""
    lo, hi = (_q(v, claim) for v in claim["published"])
    parts, ok = [], True
    for label, m in _masks_of(claim, ctx):
        a, b = support_of_basic_limit_function(m)
        parts.append(f"{label}: [{format_rational(a)}, {format_rational(b)}]")
        ok = ok and lo <= a and b <= hi and (not claim.get("equal") or (a, b) == (lo, hi))
    return "; ".join(parts), ok, ""


def k_support_length(claim, ctx):
    """Length of the support of the basic limit function of each mask."""
    lengths = []
    for label, m in _masks_of(claim, ctx):
        a, b = support_of_basic_limit_function(m)
        lengths.append((label, b - a))
    computed = "; ".join(f"{label}: {format_rational(v)}" for label, v in lengths)
    if isinstance(claim["published"], bool):   # "the same support length"
        return computed, (len({v for _, v in lengths}) == 1) == claim["published"], ""
    want = _q(claim["published"], claim)
    return computed, all(v == want for _, v in lengths), ""


def k_b0_unique(claim, ctx):
    """Pitolli Sect. 2: b0 = {1,1,1} is the only mask on [0, 2] with the sum rules (2.8), and it is
    not bell-shaped, so no bell-shaped mask with support [0, 2] satisfies (2.8).

    A mask on [0, 2] has one entry per residue class mod 3, so (2.8) fixes each entry to 1."""
    classes = {r: [a for a in range(3) if a % 3 == r] for r in range(3)}
    unique = all(len(v) == 1 for v in classes.values())
    mask = Mask(Laurent([Fraction(1)] * 3, 0), 3)
    none_bell = unique and not mask.is_bell_shaped()
    computed = (f"solutions of (2.8) on [0, 2]: {'unique, {1, 1, 1}' if unique else 'not unique'}; "
                f"bell-shaped: {str(mask.is_bell_shaped()).lower()}")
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
    return (f"max|diff|/max = {float(rel) * 100:.2f}% (rounds to {pct}%)", pct == round(float(want) * 100),
            f"entrywise relative difference up to {float(entry) * 100:.0f}%")


# ------------------------------------------------------------ random exact instances
def _d_mask(m, order=1):
    return Mask(m.quotient_by_box(order), 3)


def _prefix_identity(a, d):
    """(3.5)/(4.7): ``d_(3 alpha + r) = sum_(beta<=alpha) Delta a_(3 beta + r)`` on supports from 0."""
    a0 = {p: c for p, c in a.symbol.items()}
    lo = a.offset
    ok = True
    for j in range(d.offset, d.support[1] + 1):
        r = (j - lo) % 3
        total = sum((a0.get(lo + 3 * b + r, 0) - a0.get(lo + 3 * b + r - 1, 0) for b in range((j - lo) // 3 + 1)), Fraction(0))
        ok = ok and total == d.symbol.coefficient(j)
    return ok


RANDOM_PROPS = {
    # Theorem 1 proof (Pitolli Sect. 3), masks with a factor (1+z+z^2)
    "d_support_0_2N": lambda a: _d_mask(a).support == (a.offset, a.support[1] - 2),
    "d_symmetric": lambda a: _d_mask(a).is_symmetric(),
    "d_positive": lambda a: _d_mask(a).is_positive(),
    "eq3_4": lambda a: all(a.symbol.coefficient(j) == sum((_d_mask(a).symbol.coefficient(j - s) for s in range(3)), Fraction(0))
                           for j in range(a.offset, a.support[1] + 1)),
    "eq3_5": lambda a: _prefix_identity(a, _d_mask(a)),
    # Sect. 4, masks with a factor (1+z+z^2)^2
    "d1_bell": lambda a: a.divided_difference_mask(1).is_bell_shaped(),
    "d1_sum_rules": lambda a: a.divided_difference_mask(1).satisfies_sum_rules(),
    "c_degree_2N_minus_2": lambda a: (lambda c: c.support[1] - c.offset == (a.support[1] - a.offset) - 4)(_d_mask(a, 2)),
    "eq4_7": lambda a: _prefix_identity(a.divided_difference_mask(1), Mask(a.divided_difference_mask(1).quotient_by_box(1), 3)),
    "d_at_1_is_1": lambda a: sum(_d_mask(a).coefficients, Fraction(0)) == 1,
    "eq4_6": lambda a: (Mask(a.divided_difference_mask(1).quotient_by_box(1), 3).symbol * box(3)
                        - a.divided_difference_mask(1).symbol).is_zero,
    "c_positive_if_d1_bell": lambda a: (not a.divided_difference_mask(1).is_bell_shaped()) or _d_mask(a, 2).is_positive(),
}


def k_random_bell(claim, ctx):
    """A statement about every bell-shaped mask (2.15) with the sum rules and a factor (1+z+z^2)^f,
    tested on seeded random exact masks (subdiv.repro.theorems.random_bell_masks); the first
    counterexample is named.  ``property: c2`` tests "the limit curve is at least C^2"."""
    prop = claim["property"]
    pool = random_bell_masks(int(claim.get("factor", 1)), int(claim.get("count", 30)), int(claim.get("seed", 11)))
    bad = None
    for m in pool:
        if prop == "c2":
            value = smoothness_upper_bound(m)["upper_k"] >= 2
        elif prop in RANDOM_PROPS:
            value = RANDOM_PROPS[prop](m)
        else:
            raise _err(claim, "property", prop, f"unknown; known: c2, {', '.join(RANDOM_PROPS)}")
        if not value:
            bad = m
            break
    return _search_verdict(claim, bad, f"holds for all {len(pool)} random bell-shaped masks",
                           lambda m: f"fails for the mask {{{', '.join(m.coefficient_strings())}}} "
                                     f"(factor power {m.factor_power()})")


def k_random_family(claim, ctx):
    """Pitolli Sect. 3: a(gamma, zeta, eta) with the sum rules (2.8) for all parameters, and bell-shaped
    when 0 < gamma < zeta < eta < 1-gamma-eta < 1-2 zeta (seeded random exact parameters)."""
    rng = random.Random(int(claim.get("seed", 3)))
    prop = claim["property"]
    tested, bad = 0, None
    while tested < int(claim.get("count", 60)):
        g, z, e = (Fraction(rng.randint(1, 60), 120) for _ in range(3))
        inside = 0 < g < z < e < 1 - g - e < 1 - 2 * z
        if prop == "bell_if_inequalities" and not inside:
            continue
        m = make_mask("pitolli_abc", gamma=g, zeta=z, eta=e)
        value = m.satisfies_sum_rules() if prop == "sum_rules" else (m.is_bell_shaped() and m.satisfies_sum_rules())
        tested += 1
        if not value:
            bad = (g, z, e)
            break
    return _search_verdict(claim, bad, f"holds for {tested} random parameter triples",
                           lambda b: f"fails at (gamma, zeta, eta) = {tuple(map(_fmt, b))}")


def _random_exact(rng, n, lo=-6, hi=6):
    return [Fraction(rng.randint(lo, hi), rng.randint(1, 4)) for _ in range(n)]


def _diff(values, order=1):
    for _ in range(order):
        values = [b - a for a, b in zip(values[:-1], values[1:])]
    return values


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
        if claim.get("divided"):   # divided differences: D^l lam^(k+1) = 3^l Delta^l lam^(k+1) relative to level k
            lhs_d = [v * 3 ** order for v in lhs_d]
        lhs_start = lhs.start + order
        reference = Fraction(3) ** order if claim.get("divided") else Fraction(1)
        for test_kappa in (kappa, reference):
            c = Mask(m.quotient_by_box(order) * test_kappa, 3)
            rhs = refine(c, Sequence.from_values(_diff(lam, order), order), 1)
            common = [i for i in range(len(rhs.values)) if 0 <= rhs.start + i - lhs_start < len(lhs_d)]
            results[(label, test_kappa)] = bool(common) and all(
                rhs.values[i] == lhs_d[rhs.start + i - lhs_start] for i in common)
    reference = Fraction(3) ** order if claim.get("divided") else Fraction(1)
    holds = all(v for (label, k), v in results.items() if k == kappa)
    ref_ok = all(v for (label, k), v in results.items() if k == reference)
    computed = (f"factor {format_rational(kappa)}: {'holds' if holds else 'fails'}; "
                f"factor {format_rational(reference)}: {'holds' if ref_ok else 'fails'}")
    return computed, holds, ""


def k_derivative_identity(claim, ctx):
    """Pitolli (2.13): ``phi_a^(l) = S_(d^l)^inf delta``, compared at the integers with the exact values of
    ``phi_a^(l)`` (via (2.14) and differences) and of ``phi_(d^l)``; also reports ``nabla^l phi_(d^l)``."""
    order = int(claim["order"])
    parts, literal, corrected = [], True, True
    for label, m in _masks_of(claim, ctx):
        deriv = limit_derivative(m, Sequence.from_values([Fraction(1)]), order, 0, boundary="full")
        dphi = basic_limit_at_integers(m.divided_difference_mask(order))
        dv = {deriv.start + i: v for i, v in enumerate(deriv.values)}
        pv = {dphi.start + i: v for i, v in enumerate(dphi.values)}
        nab = dict(pv)
        for _ in range(order):
            nab = {j: nab.get(j, 0) - nab.get(j - 1, 0) for j in range(min(nab), max(nab) + 2)}
        keys = sorted(set(dv) | set(pv) | set(nab))
        literal = literal and all(dv.get(j, 0) == pv.get(j, 0) for j in keys)
        corrected = corrected and all(dv.get(j, 0) == nab.get(j, 0) for j in keys)
        parts.append(f"{label}: phi^({order}) at integers = [{', '.join(format_rational(dv.get(j, Fraction(0))) for j in keys)}], "
                     f"phi_(d^{order}) = [{', '.join(format_rational(pv.get(j, Fraction(0))) for j in keys)}]")
    computed = "; ".join(parts) + f"; phi^(l) = nabla^l phi_(d^l): {str(corrected).lower()}"
    return computed, literal == _bool(claim), ""


# ------------------------------------------------------------------ Alshammari (2025)
def _d2_operator() -> Mask:
    """The operator D_2 of Alshammari (7) at level 0 as a mask (D^2 g_n = g_(n-1) - 2 g_n + g_(n+1))."""
    second = {-1: Fraction(1), 0: Fraction(-2), 1: Fraction(1)}
    rules = {0: {}, 1: {}, 2: {}}
    for r, weights in ((0, {0: 21}), (1, {0: 14, 1: 7}), (2, {0: 7, 1: 14})):
        for shift, w in weights.items():
            for j, c in second.items():
                rules[r][shift + j] = rules[r].get(shift + j, Fraction(0)) + w * c
    return mask_from_rules(rules, 3)


def _masks_sum(a: Mask, b: Mask, s: Fraction) -> Mask:
    return Mask(a.symbol + b.symbol * s, 3)


def k_alshammari_identity(claim, ctx):
    """Alshammari (6), (9), (15) with D_2 of (7): the mask of R_A(psi0) equals R_D + psi0/81 D_2 (6),
    R_B - (1-psi0)/81 D_2 (9), (15) (with R_B = mask B of Sect. 5); on a grid of exact psi0.

    (7): the psi0-part of the rules (4) equals D_2/81."""
    which = claim["equation"]
    d2 = _d2_operator()
    rd = Mask.from_coefficients("-4/81 -5/81 0 30/81 60/81 1 60/81 30/81 0 -5/81 -4/81", offset=-5)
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
    return _search_verdict(claim, bad, f"holds for psi0 in {claim['grid']['psi0']}",
                           lambda b: f"fails for psi0 = {', '.join(map(str, b))}",
                           "D_2 assembled from (7) with D^2 of (2); R_D as printed before (6)")


def k_eq10(claim, ctx):
    """Alshammari (10): ``R_A^(i+1) q^0 = q^(i+1) + psi0/81 q^(2),i+1 sum_(n<=i) 3^(-2n)`` for cubic q, read with
    ``q^(2),i+1 = D_2(q^i)`` (the unscaled D_2 of (7) applied at level 0), tested exactly for i = 0..2."""
    d2 = _d2_operator()
    rows = []
    holds = True
    for p in claim["psi0"]:
        psi = _q(p, claim, "psi0")
        ra = alshammari_rules(psi)
        for qc in claim["q"]:
            q = [Fraction(c) for c in qc]
            radius = 40
            data = Sequence.from_values([poly_eval(q, Fraction(j)) for j in range(-radius, radius + 1)], -radius)
            cur = data
            for i in range(3):
                cur = refine(ra, cur, 1)
                h = Fraction(1, 3 ** (i + 1))
                # psi0/81 * 21 * q'' * sum 3^-2n : D_2(q^i)_m = 21 q''(m 3^-(i+1)) * 3^-2i * 3^2i (scaled D^2)
                total = sum((Fraction(1, 9 ** n) for n in range(i + 1)), Fraction(0))
                ok = True
                for j, v in zip(range(cur.start, cur.start + len(cur.values)), cur.values):
                    x = j * h
                    dd = sum((k * (k - 1) * c * x ** (k - 2) for k, c in enumerate(q) if k >= 2), Fraction(0))
                    if v != poly_eval(q, x) + psi / 81 * 21 * dd * total:
                        ok = False
                        break
                rows.append((p, i, ok))
                holds = holds and ok
    fails = [f"psi0={p}, i={i}" for p, i, ok in rows if not ok]
    computed = "holds for all tested psi0, q, i" if holds else "fails at " + ", ".join(fails[:4])
    return computed, holds == _bool(claim), "q^(2),i+1 read as 21 q'' (the value of D_2(q^i) for cubic q)"


def k_theorem1_psi(claim, ctx):
    """Alshammari Theorem 1: ``R_A^inf q^0 = q + C q''`` with printed ``C = psi0/81``; exact limit of x^2
    samples for one psi0.  ``published``: ``"psi0/81"`` (any ``[a]psi0/b``)."""
    text = str(claim["published"]).replace(" ", "")
    m = re.fullmatch(r"(\d*)\*?psi0/(\d+)", text)
    if not m:
        raise _err(claim, "published", claim["published"], "expected the form 'psi0/81' or '7psi0/24'")
    coef = Fraction(int(m.group(1) or 1), int(m.group(2)))
    psi = _q(claim["psi0"], claim, "psi0")
    c = limit_of_polynomial(alshammari_rules(psi), [0, 0, 1])[0] / 2
    return f"C = {format_rational(c)} (= {format_rational(c / psi) if psi else '-'} psi0)", c == coef * psi, ""


def k_divided_symbol(claim, ctx):
    """Alshammari Theorem 4 proof: printed symbol ``L_beta = (1+a+a^2)^p / 3^e (...)`` with the (8) bracket,
    against the divided-difference mask ``m^[beta] = 3^beta L / (1+a+a^2)^beta`` (up to a shift)."""
    beta = int(claim["beta"])
    p, e = (int(v) for v in claim["published"])
    mask = _mask(ctx, claim, claim["mask"])
    bracket = mask.quotient_by_box(4) * Fraction(3) ** 4
    printed = box(3) ** p * bracket * Fraction(1, 3 ** e)
    true = mask.divided_difference_mask(beta)
    same = tuple(printed.coeffs) == true.coefficients
    return (f"m^[{beta}] = (1+a+a^2)^{4 - beta}/3^{4 - beta} (...), i.e. [{4 - beta}, {4 - beta}]", same,
            "the (...) bracket is that of (8)")


def k_one_step_error(claim, ctx):
    """Alshammari Lemma 1 / (14): ``||R_A g^i - g^(i+1)|| / 3^(-2(i+i0))`` at i = i0 for g = x^2 (exact), with
    psi0 = tau 3^-i0 (Lemma 1) or tau 3^-2i0 (eq. (5)); bounded iff it does not grow with i0."""
    tau = _q(claim.get("tau", "1"), claim, "tau")
    rule = claim["psi_rule"]
    ratios = []
    for i0 in claim["i0"]:
        psi = tau * Fraction(1, 3 ** i0) if rule == "lemma1" else tau * Fraction(1, 9 ** i0)
        h = Fraction(1, 3 ** i0)
        data = [(n * h) ** 2 for n in range(-6, 7)]
        out = refine(alshammari_rules(psi), Sequence.from_values(data, -6), 1)
        err = max(abs(v - ((out.start + k) * h / 3) ** 2) for k, v in enumerate(out.values))
        ratios.append(err / Fraction(1, 3 ** (4 * i0)))
    bounded = all(b <= a for a, b in zip(ratios[:-1], ratios[1:]))
    computed = "ratios " + ", ".join(format_rational(r) for r in ratios) + f" for i0 = {claim['i0']}"
    return computed, bounded == _bool(claim), "exact for g = x^2"


def k_limit_error(claim, ctx):
    """Alshammari Theorem 5: ``||R_A^inf g^0 - g|| <= c 3^(-4 i0)`` for g = x^2 sampled at 3^-i0 (exact:
    the limit is g + (7 psi0/24) h^2 g''), psi0 = tau 3^-i0 (as in Thm 5) or tau 3^-2i0 ((5))."""
    tau = _q(claim.get("tau", "1"), claim, "tau")
    ratios = []
    for i0 in claim["i0"]:
        h = Fraction(1, 3 ** i0)
        psi = tau * h if claim["psi_rule"] == "theorem5" else tau * h * h
        c = limit_of_polynomial(alshammari_rules(psi), [0, 0, 1])[0]   # limit of n^2 samples minus n^2
        err = c * h * h
        ratios.append(err / h ** 4)
    bounded = all(b <= a for a, b in zip(ratios[:-1], ratios[1:]))
    return ("error / 3^-4i0 = " + ", ".join(format_rational(r) for r in ratios) + f" for i0 = {claim['i0']}",
            bounded == _bool(claim), "exact for g = x^2")


def k_eq5_tau(claim, ctx):
    """Alshammari Example 1: "psi0 = 3^-i0 which correspond to tau = 1 in (5)"; (5) is psi0 = tau 3^-2i0."""
    taus = [Fraction(1, 3 ** i) * 9 ** i for i in claim["i0"]]
    text = str(claim["published"]).replace(" ", "")
    if text.endswith("^i0"):
        base = _q(text[:-3], claim)
        ok = all(t == base ** i for t, i in zip(taus, claim["i0"]))
    else:
        want = _q(text, claim)
        ok = all(t == want for t in taus)
    return "tau = " + ", ".join(format_rational(t) for t in taus) + f" for i0 = {claim['i0']}", ok, ""


def k_printed_pair(claim, ctx):
    """Two places of a paper that state one value (e.g. the psi0 of Fig. 3): equal as exact numbers? The
    note gives the effect on the curve (max difference of the refined Example 3 data, 3 steps)."""
    pub = claim["published"]
    if isinstance(pub["first"], list):
        a, b = ([_q(v, claim, f"published.{k}") for v in pub[k]] for k in ("first", "second"))
        diff = [i for i in range(max(len(a), len(b))) if i >= len(a) or i >= len(b) or a[i] != b[i]]
        return ("equal" if not diff else f"differ at positions {diff}"), not diff, ""
    a, b = (_q(pub[k], claim, f"published.{k}") for k in ("first", "second"))
    note = ""
    if claim.get("data"):
        data = [_q(v, claim, "data") for v in claim["data"]]
        ra = refine(alshammari_rules(a), Sequence.from_values(data), 3)
        rb = refine(alshammari_rules(b), Sequence.from_values(data), 3)
        note = f"curves for the two values differ by up to {float(max(abs(x - y) for x, y in zip(ra.values, rb.values))):.4f} after 3 steps"
    return f"{format_rational(a)} {'=' if a == b else '!='} {format_rational(b)}", a == b, note


def k_eq18(claim, ctx):
    """Alshammari (18): the D^3 term of the first divided differences of R_A g, at level i = 0 on random
    data, with D^3 g_n = D(D^2 g)_n = g_(n+1) - 3 g_n + 3 g_(n-1) - g_(n-2) (the paper's D, D^2 of (2)).

    Per rule 3n, 3n+1, 3n+2: the factor multiplying (1-psi0)/81 * 21 (D^3 g)_(n+s) and the index shift s."""
    psi = _q(claim["psi0"], claim, "psi0")
    pub = claim["published"]
    want_factor, want_shift = _q(pub["factor"], claim), [int(s) for s in pub["shift"]]
    rng = random.Random(18)
    g = _random_exact(rng, 16)
    ra = refine(alshammari_rules(psi), Sequence.from_values(g), 1)
    rb = refine(alshammari_rules(1), Sequence.from_values(g), 1)
    val = {ra.start + k: v for k, v in enumerate(ra.values)}
    valb = {rb.start + k: v for k, v in enumerate(rb.values)}
    d3 = {n: g[n + 1] - 3 * g[n] + 3 * g[n - 1] - g[n - 2] for n in range(2, len(g) - 1)}
    found = []
    for r in range(3):
        result = None
        for s in (0, 1):
            factors = set()
            for n in range(4, len(g) - 4):
                j = 3 * n + r
                if j in val and j - 1 in val and j in valb and j - 1 in valb and n + s in d3:
                    resid = 3 * ((val[j] - val[j - 1]) - (valb[j] - valb[j - 1]))   # D at level 1 minus D R_B
                    base = -(1 - psi) / 81 * 21 * d3[n + s]
                    if base != 0:
                        factors.add(resid / base)
            if len(factors) == 1:
                result = (factors.pop(), s)
                break
        found.append(result)
    ok = all(f is not None and f[0] == want_factor and f[1] == s for f, s in zip(found, want_shift))
    computed = "; ".join(f"rule 3n+{r}: " + ("no consistent factor" if f is None else f"factor {format_rational(f[0])}, (D^3 g)_(n+{f[1]})")
                         for r, f in enumerate(found))
    return computed, ok, "published factor 1 means the printed 3^-2i (1-psi0)/81 [21 D^3 g]"


def _condition_c(values, psi):
    """Smallest c > 0 with lhs >= (1-psi)/c |rhs| (None if none exists)."""
    worst = Fraction(0)
    for lhs, rhs in zip(values[0], values[1]):
        if rhs == 0 or psi == 1:
            continue
        if lhs <= 0:
            return None
        worst = max(worst, (1 - psi) * abs(rhs) / lhs)
    return worst if worst > 0 else Fraction(1)


def _d3(g):
    return {n: g[n + 1] - 3 * g[n] + 3 * g[n - 1] - g[n - 2] for n in range(2, len(g) - 1)}


def k_random_alshammari(claim, ctx):
    """Alshammari Theorem 6 (monotone under Condition-M (19)), Lemma 2 ((20) at every level) and
    Theorem 7 (convex under Condition-A (25)), as stated, on seeded random exact data at i0 = 0 with
    psi0 drawn from the theorem's range and c the smallest constant for which the condition holds."""
    which = claim["statement"]
    lo, hi = (_q(v, claim, "psi_range") for v in claim["psi_range"])
    rng = random.Random(int(claim.get("seed", 6)))
    steps = int(claim.get("steps", 3))
    cases, bad = 0, None
    for _ in range(int(claim.get("count", 40))):
        psi = lo + (hi - lo) * Fraction(rng.randint(1, 99), 100)
        incr = [Fraction(rng.randint(1, 12), rng.randint(1, 3)) for _ in range(14)]
        if which in ("theorem7", "eq26"):
            incr = list(itertools.accumulate(incr))   # increasing first differences: strictly convex
        g = list(itertools.accumulate(incr))
        seq = Sequence.from_values(g)
        if which not in ("theorem6", "lemma2", "theorem7", "eq26"):
            raise _err(claim, "statement", which, "use theorem6, lemma2, theorem7 or eq26")
        if which in ("theorem6", "lemma2"):
            d1 = {n: g[n] - g[n - 1] for n in range(1, len(g))}
            d3 = _d3(g)
            keys = sorted(set(d1) & set(d3))
            c = _condition_c(([d1[n] for n in keys], [d3[n] for n in keys]), psi)
        else:
            d2 = {n: g[n - 1] - 2 * g[n] + g[n + 1] for n in range(1, len(g) - 1)}
            d4 = {n: g[n + 2] - 4 * g[n + 1] + 6 * g[n] - 4 * g[n - 1] + g[n - 2] for n in range(2, len(g) - 2)}
            keys = sorted(set(d2) & set(d4))
            c = _condition_c(([d2[n] for n in keys], [d4[n] for n in keys]), psi)
        if c is None:
            continue
        cases += 1
        cur = seq
        for level in range(1, steps + 1):
            cur = refine(alshammari_rules(psi), cur, 1)
            v = list(cur.values)
            if which == "theorem6":
                fail = any(b < a for a, b in zip(v[:-1], v[1:]))
            elif which == "eq26":   # 3^2i Delta^2 g >= (1-psi)/c 3^-i 3^3i |Delta^4 g|
                d2 = _diff(v, 2)
                d4 = _diff(v, 4)
                fail = any(d2[n + 1] < (1 - psi) / c * abs(d4[n]) for n in range(len(d4)))
            elif which == "theorem7":
                fail = any(x < 0 for x in _diff(v, 2))
            else:  # (20): 3^i Delta g >= 3^-2i (1-psi)/c 3^3i |nabla Delta^2 g|
                d1 = {n: v[n] - v[n - 1] for n in range(1, len(v))}
                d3 = _d3(v)
                fail = any(3 ** level * d1[n] < Fraction(1, 9 ** level) * (1 - psi) / c * 27 ** level * abs(d3[n])
                           for n in set(d1) & set(d3))
            if fail:
                bad = (psi, g, level)
                break
        if bad:
            break
    return _search_verdict(claim, bad, f"no counterexample in {cases} random cases",
                           lambda b: f"counterexample: psi0 = {format_rational(b[0])}, data "
                                     f"{[format_rational(x) for x in b[1]]}, fails at level {b[2]}",
                           "i0 = 0; c = the smallest constant for which the condition holds")


def k_shape_unconditional(claim, ctx):
    """A shape statement that needs no data condition: the difference mask of order l is nonnegative
    for every psi0 of the grid (then S preserves the sign of Delta^l for all data)."""
    order = int(claim["order"])
    bad = [label for label, m in _masks_of(claim, ctx) if shape_preservation_order(m) < order]
    return _search_verdict(claim, bad, "nonnegative difference masks for all grid points",
                           lambda b: f"fails at {', '.join(b)}")


def k_data_property(claim, ctx):
    """A printed data set (Alshammari Tables 3, 5; Pitolli Fig. 1): strictly monotone, convex, ... exactly."""
    y = [_q(v, claim, "y") for v in claim["y"]]
    prop = claim["property"]
    d1, d2 = _diff(y, 1), _diff(y, 2)
    tests = {"strictly_increasing": all(v > 0 for v in d1), "nondecreasing": all(v >= 0 for v in d1),
             "strictly_convex": all(v > 0 for v in d2), "convex": all(v >= 0 for v in d2),
             "concave": all(v <= 0 for v in d2), "symmetric": y == y[::-1]}
    if prop not in tests:
        raise _err(claim, "property", prop, f"unknown; known: {', '.join(tests)}")
    return (f"first differences {[format_rational(v) for v in d1]}" if "incr" in prop or "decr" in prop
            else f"second differences {[format_rational(v) for v in d2]}"), tests[prop] == _bool(claim), ""


def k_printed_difference(claim, ctx):
    """One printed difference of Examples 5/6 (Alshammari) against the difference of the printed data,
    to the printed number of digits; ``order`` 1: g_(n+1) - g_n, 2: g_(n-1) - 2 g_n + g_(n+1)."""
    y = [_q(v, claim, "y") for v in claim["y"]]
    d = _diff(y, int(claim["order"]))
    i = int(claim["index"])
    text = str(claim["published"])
    half = Fraction(1, 2 * 10 ** len(text.split(".")[1])) if "." in text else Fraction(1, 2)
    if i >= len(d):
        return f"(no such difference: {len(y)} data give {len(d)} differences)", False, ""
    return format_rational(d[i]), abs(d[i] - _q(text, claim)) <= half, f"difference {i + 1} of {len(d)}"


def k_random_shape(claim, ctx):
    """Random strictly convex (order 2) or increasing (order 1) exact data: does S keep the sign of
    Delta^order for ``steps`` steps?  Evidence only (not a proof)."""
    order = int(claim["order"])
    rng = random.Random(int(claim.get("seed", 5)))
    parts, holds = [], True
    for label, m in _masks_of(claim, ctx):
        bad = 0
        for _ in range(int(claim.get("count", 30))):
            v = [Fraction(rng.randint(1, 9), rng.randint(1, 3)) for _ in range(12)]
            for _ in range(order):
                v = list(itertools.accumulate(v))
            cur = refine(m, Sequence.from_values(v), int(claim.get("steps", 3)))
            if any(x < 0 for x in _diff(list(cur.values), order)):
                bad += 1
        parts.append(f"{label}: {bad} of {claim.get('count', 30)} random data sets lose the sign")
        holds = holds and bad == 0
    return "; ".join(parts), holds == _bool(claim), "randomised evidence, not a proof"


def k_eq11(claim, ctx):
    """Alshammari (11) as printed, ``L_beta(a) = sum_n m_n^[beta]`` (no ``a^n``): a number, not the symbol."""
    beta = int(claim["beta"])
    m = _mask(ctx, claim, claim["mask"]).divided_difference_mask(beta)
    total = sum(m.coefficients, Fraction(0))
    equal = len(m.coefficients) == 1 and m.coefficients[0] == total
    return (f"sum_n m_n^[{beta}] = {format_rational(total)}; L_{beta} has {len(m.coefficients)} coefficients",
            equal == _bool(claim), "with a^n the definition is the symbol of m^[beta]")


def k_convexity_needs_d1_bell(claim, ctx):
    """Pitolli Sect. 4/6: "to preserve convexity the first order divided difference mask have to be
    bell-shaped": a bell-shaped mask with nonnegative second difference mask (so convexity preserving
    for all data) whose d^1 is not bell-shaped refutes the necessity."""
    counter = [label for label, m in _masks_of(claim, ctx)
               if m.is_bell_shaped() and shape_preservation_order(m) >= 2
               and not (m.factor_power() >= 1 and m.divided_difference_mask(1).is_bell_shaped())]
    return _search_verdict(claim, counter, "no counterexample among the masks",
                           lambda c: f"{', '.join(c)}: bell-shaped, convexity preserving (c >= 0), d^1 not bell-shaped")


def k_same_smoothness_as_bspline(claim, ctx):
    """Pitolli Sect. 6: S_{a_gamma,N} "have the same smoothness as the B-spline schemes" (b_N is C^(N-1))."""
    bad = []
    for label, params in _grid_points(claim):
        cert, upper = _smooth(_family_mask(claim, claim["family"], params), ctx["max_L"])
        bc, bu = _smooth(bspline(int(params["N"])), ctx["max_L"])
        if cert != bc or upper != bu:
            bad.append(f"{label} (C^{cert}, B-spline C^{bc})")
    return _search_verdict(claim, bad, "same certified and excluded orders at every grid point",
                           lambda b: "differs at " + ", ".join(b))


def k_vertex_deviation(claim, ctx):
    """Alshammari Example 2: as psi0 increases toward 1 the curve deviates more from the control polygon;
    measured by 1 - xi(0), the gap between a lone control point and the basic limit function there."""
    psis = [_q(p, claim, "psi0") for p in claim["psi0"]]
    gaps = []
    for psi in psis:
        phi = basic_limit_at_integers(alshammari_rules(psi))
        gaps.append(1 - phi.values[-phi.start])
    increasing = all(b > a for a, b in zip(gaps[:-1], gaps[1:]))
    return ("1 - xi(0) = " + ", ".join(format_rational(g) for g in gaps) + f" for psi0 = {claim['psi0']}",
            increasing == _bool(claim), "")


def k_optimal_shape_order(claim, ctx):
    """Pitolli Sect. 5: "optimal shape-preserving properties ... the highest -- w.r.t. the mask support --
    possible order": the order reached against the largest possible one, (support length)/2, which
    the B-spline b_N with the same support attains ((1+z+z^2)^k needs 2k <= 2(N+1))."""
    short = []
    for label, m in _masks_of(claim, ctx):
        lo, hi = m.support
        best = (hi - lo) // 2
        order = shape_preservation_order(m)
        if order < best:
            short.append(f"{label} (order {order} of {best})")
    return _search_verdict(claim, short, "every mask reaches the largest order",
                           lambda s: "below the largest order: " + ", ".join(s))


def k_basic_limit_positive(claim, ctx):
    """Pitolli Sect. 2: the basic limit function of a bell-shaped mask is positive: exact values at the
    points i/3^level inside the support."""
    level = int(claim.get("level", 2))
    bad = []
    for label, m in _masks_of(claim, ctx):
        from ..limit import basic_limit_function

        phi = basic_limit_function(m, level)
        inner = list(phi.values)
        if not all(v > 0 for v in inner[1:-1]):
            bad.append(label)
    return _search_verdict(claim, bad, f"positive at all level-{level} points inside the support",
                           lambda b: f"not positive for {', '.join(b)}", "sampled at i/3^level (exact values)")


def k_unverifiable(claim, ctx):
    """A statement that cannot be checked from the paper (the reason is the note)."""
    return "not computable from the paper", None, claim["reason"]


def _exact_end_status(value: Fraction, paper_closed: bool, end: dict, side: str) -> str:
    """``same`` / ``short`` / ``beyond`` / ``unknown`` of a paper's end against a proven end of
    ``exact_ranges.json`` (its exact value, or its bracket when ``form`` is ``bracket``)."""
    inward = 1 if side == "lower" else -1        # the direction into the range
    if end["form"] == "bracket":
        inside = Fraction(end["inside"])
        outside = None if end["outside"] is None else Fraction(end["outside"])
        if (value - inside) * inward > 0:
            return "short"
        if outside is None:
            return "same" if value == inside else "unknown"
        return "beyond" if (value - outside) * inward < 0 else "same"
    lo, hi = (Fraction(v) for v in end["interval"])
    if end["form"] == "rational":
        if value == lo:
            if paper_closed == end["closed"]:
                return "same"
            return "beyond" if paper_closed else "short"
        return "short" if (value - lo) * inward > 0 else "beyond"
    if lo <= value <= hi:                        # an irrational end cannot equal the printed rational
        return "unknown"
    return "short" if (value - (lo if inward > 0 else hi)) * inward > 0 else "beyond"


def k_exact_range(claim, ctx):
    """How the paper's C^k range compares with the proven one (results/regularity/exact_ranges.json).

    The JSR curves (:mod:`subdiv.repro.regularity_curves`) give each end of
    ``{param : alpha > k}`` exactly (a rational or an isolated algebraic number, proven on both
    sides; a ``bracket`` when no closed form is found) and whether it belongs to the range.  Per
    end the paper's value is ``same`` (equal, and open/closed alike), ``short`` (strictly inside
    the proven range, or open where the proven end is closed: the range reaches further) or
    ``beyond`` (outside the proven range, or closed at an end where ``C^k`` is excluded: the paper
    claims too much).  Published: ``wider`` (the proven range strictly contains the paper's),
    ``equal`` (both ends the same) or ``narrower``.
    """
    import json
    from pathlib import Path

    data = json.loads(Path(ctx["results"]["regularity_exact_ranges"]).read_text(encoding="utf-8"))
    entry = next((e for e in data if e["curve"] == claim["curve"] and int(e["k"]) == int(claim["k"])), None)
    if entry is None or not (entry.get("paper") or {}).get("range"):
        raise SubdivError(f"no exact range of curve {claim['curve']!r} for k = {claim['k']} with a paper range")
    if entry["lower"] is None or entry["upper"] is None:
        raise SubdivError(f"curve {claim['curve']!r}: C^{claim['k']} is proven nowhere on the scan")
    lo_pub, hi_pub = (Fraction(v) for v in entry["paper"]["range"])
    closed = bool(entry["paper"]["closed"])
    ends = (_exact_end_status(lo_pub, closed, entry["lower"], "lower"),
            _exact_end_status(hi_pub, closed, entry["upper"], "upper"))
    if "beyond" in ends:
        relation = "narrower"
    elif "unknown" in ends:
        relation = "unknown"
    elif "short" in ends:
        relation = "wider"
    else:
        relation = "equal"
    shown = []
    for side in ("lower", "upper"):
        b = entry[side]
        shown.append(f"{side} end {b['exact']} ({b['kind']}, {'closed' if b['closed'] else 'open'})")
    brackets = "[]" if closed else "()"
    computed = (f"paper {brackets[0]}{entry['paper']['range'][0]}, {entry['paper']['range'][1]}{brackets[1]}: "
                f"{ends[0]}/{ends[1]}; proven: " + "; ".join(shown) + f" -> {relation}")
    if relation == "unknown":
        return computed, None, "a printed end lies inside the isolating interval of an irrational end"
    return computed, relation == claim["published"], f"{entry['points']} parameters, polytopes closed: {entry['all_closed']}"


CHECKS = {
    "exact_range": k_exact_range,
    "coefficient_at": k_coefficient_at,
    "families_equal": k_families_equal,
    "smoothness_grid": k_smoothness_grid,
    "family_property": k_family_property,
    "shape_order": k_shape_order,
    "shape_order_at_least": k_shape_order_at_least,
    "factor_power": k_factor_power,
    "generation_degree": k_generation_degree,
    "generation_from_factor": k_generation_from_factor,
    "support_within": k_support_within,
    "support_length": k_support_length,
    "b0_unique": k_b0_unique,
    "relative_difference": k_relative_difference,
    "random_bell": k_random_bell,
    "random_family": k_random_family,
    "difference_factor": k_difference_factor,
    "derivative_identity": k_derivative_identity,
    "alshammari_identity": k_alshammari_identity,
    "eq10": k_eq10,
    "theorem1_psi": k_theorem1_psi,
    "divided_symbol": k_divided_symbol,
    "one_step_error": k_one_step_error,
    "limit_error": k_limit_error,
    "eq5_tau": k_eq5_tau,
    "printed_pair": k_printed_pair,
    "eq18": k_eq18,
    "random_alshammari": k_random_alshammari,
    "shape_unconditional": k_shape_unconditional,
    "data_property": k_data_property,
    "printed_difference": k_printed_difference,
    "random_shape": k_random_shape,
    "eq11": k_eq11,
    "convexity_needs_d1_bell": k_convexity_needs_d1_bell,
    "same_smoothness_as_bspline": k_same_smoothness_as_bspline,
    "vertex_deviation": k_vertex_deviation,
    "optimal_shape_order": k_optimal_shape_order,
    "basic_limit_positive": k_basic_limit_positive,
    "unverifiable": k_unverifiable,
}
