"""Ledger checkers of shape preservation: signs of differences kept under refinement, the
difference-mask orders, Conditions M and A and their lemmas, printed data sets
(Pitolli Sects. 3-6, Definitions 1-2; Alshammari Sects. 4-5, (19)-(25)).

Every checker follows the contract of :mod:`subdiv.repro.ledger` (``(claim, ctx) -> (computed,
ok, note)``, a different published value changes the verdict).

Public names:

- :data:`CHECKS` -- kind name -> checker, registered in :data:`subdiv.repro.ledger.KINDS`.
- ``k_<kind>`` -- the checker of each kind:

  - ``shape_kept`` (:func:`k_shape_kept`) -- Check whether ``steps`` refinements of the exact ``data`` keep the sign of its ``order``-th differences (:func:`~subdiv.shape.differences_keep_sign`).
  - ``condition_m`` (:func:`k_condition_m`) -- Condition-M (Alshammari (19)) at i0 = 0: Dg_n >= (1-psi)/c |D^3 g_n| for some c > 0.
  - ``condition_a`` (:func:`k_condition_a`) -- Condition-A (Alshammari (25)) at i0 = 0: D^2 g_n >= (1-psi)/c |nabla D^3 g_(n+1)|.
  - ``lemma5_zeros`` (:func:`k_lemma5_zeros`) -- Lemma 5 (24): after one step of R_A, nabla(D^3 g) vanishes at positions 3n+1 and 3n+2.
  - ``shape_order`` (:func:`k_shape_order`) -- Largest ``l`` with nonnegative difference masks ``a/(1+z+z^2)^j``, ``j <= l`` (Pitolli (3.2), (4.3)): the order of differences whose sign the scheme preserves for all data.
  - ``shape_order_at_least`` (:func:`k_shape_order_at_least`) -- The scheme preserves the sign of differences of order ``l`` for all data (difference mask test).
  - ``shape_unconditional`` (:func:`k_shape_unconditional`) -- A shape statement that needs no data condition: the difference mask of order l is nonnegative for every psi0 of the grid (then S preserves the sign of Delta^l for all data).
  - ``data_property`` (:func:`k_data_property`) -- A printed data set (Alshammari Tables 3, 5; Pitolli Fig. 1): strictly monotone, convex, ... exactly.
  - ``convexity_needs_d1_bell`` (:func:`k_convexity_needs_d1_bell`) -- Pitolli Sect. 4/6: "to preserve convexity the first order divided difference mask have to be bell-shaped": a bell-shaped mask with nonnegative second difference mask (so convexity preserving for all data) whose d^1 is not bell-shaped refutes the necessity.
  - ``vertex_deviation`` (:func:`k_vertex_deviation`) -- Alshammari Example 2: as psi0 increases toward 1 the curve deviates more from the control polygon; measured by 1 - xi(0), the gap between a lone control point and the basic limit function there.
  - ``optimal_shape_order`` (:func:`k_optimal_shape_order`) -- Pitolli Sect. 5: "optimal shape-preserving properties ... the highest -- w.r.t. the mask support -- possible order": the order reached against the largest possible one, (support length)/2, which the B-spline b_N with the same support attains ((1+z+z^2)^k needs 2k <= 2(N+1)).
  - ``parameter_exists_shape`` (:func:`k_parameter_exists_shape`) -- "For suitable values of the parameter the scheme preserves the sign of Delta^l for every starting sequence" (Pitolli Definitions 1-2 with (3.2), (4.3): iff the order-l difference mask ``a/(1+z+z^2)^l`` is nonnegative). The one-parameter ``family`` (parameter ``var``) must enter the mask affinely (checked exactly at three values); the exact set of parameter values with a nonnegative difference mask is then an interval, computed from the entries' linear inequalities. ``published``: true (some value exists) or false.
"""

from __future__ import annotations

import random
from fractions import Fraction

from ..families import alshammari_rules
from ..limit import basic_limit_at_integers
from ..mask import Mask
from ..rational import format_rational, parse_rational
from ..refine import Sequence, refine
from ..shape import differences_keep_sign, shape_preservation_order
from .claim_args import (
    _bool,
    _coef,
    _diff,
    _err,
    _family,
    _family_mask,
    _grid_points,
    _int,
    _masks_of,
    _named_mask,
    _q,
    _search_verdict,
    _tex_name,
    _values_for,
)

__all__ = [
    "CHECKS",
    "k_shape_kept",
    "k_condition_m",
    "k_condition_a",
    "k_lemma5_zeros",
    "k_shape_order",
    "k_shape_order_at_least",
    "k_shape_unconditional",
    "k_data_property",
    "k_convexity_needs_d1_bell",
    "k_vertex_deviation",
    "k_optimal_shape_order",
    "k_parameter_exists_shape",
]


def k_shape_kept(claim, ctx):
    """Check whether ``steps`` refinements of the exact ``data`` keep the sign of its ``order``-th
    differences (:func:`~subdiv.shape.differences_keep_sign`).

    Pitolli Definitions 1 and 2; Alshammari Sects. 4-5.

    Returns ``(computed, ok, note)``: kept or not with the first violation, whether "kept" equals
    ``published``, and ``""``.
    """
    mask = _named_mask(ctx, claim["mask"], claim)
    data = [parse_rational(v) for v in claim["data"]]
    res = differences_keep_sign(mask, data, int(claim["order"]), int(claim["steps"]))
    return (
        f"kept={str(res['kept']).lower()}; first violation {res['first_violation']}",
        res["kept"] == bool(claim["published"]),
        "",
    )


def _diffs(values, order):
    for _ in range(order):
        values = [b - a for a, b in zip(values[:-1], values[1:])]
    return values


def _smallest_c(pairs):
    """Smallest ``c`` with ``a >= b / c`` for all ``(n, a, b)``; indices where no ``c > 0`` works."""
    worst, impossible = Fraction(0), []
    for n, a, b in pairs:
        if b == 0:
            continue
        if a <= 0:
            impossible.append(n)
        else:
            worst = max(worst, b / a)
    return worst, impossible


def k_condition_m(claim, ctx):
    """Condition-M (Alshammari (19)) at i0 = 0: Dg_n >= (1-psi)/c |D^3 g_n| for some c > 0."""
    y = [parse_rational(v) for v in claim["y"]]
    psi = parse_rational(claim["psi0"])
    d1 = _diffs(y, 1)  # (Dg)_n = g_n - g_(n-1), n = 1..len-1
    d3 = _diffs(y, 3)  # backward third difference at n = 3..len-1
    worst, impossible = _smallest_c((n, d1[n - 1], abs(d3[n - 3]) * (1 - psi)) for n in range(3, len(y)))
    if impossible:
        return (
            (
                f"fails for every $c > 0$: $Dg_n = {format_rational(d1[impossible[0] - 1])}$ but $D^3 g_n \\ne 0$ at "
                f"{_values_for('n', impossible)}"
            ),
            bool(claim["published"]) is False,
            "",
        )
    return f"holds for $c \\ge {format_rational(worst)}$", bool(claim["published"]) is True, ""


def k_condition_a(claim, ctx):
    """Condition-A (Alshammari (25)) at i0 = 0: D^2 g_n >= (1-psi)/c |nabla D^3 g_(n+1)|."""
    y = [parse_rational(v) for v in claim["y"]]
    psi = parse_rational(claim["psi0"])
    h = parse_rational(claim.get("h", "1"))
    d2 = _diffs(y, 2)  # centred: index n-1..n+1  -> d2[n-1]
    d4 = _diffs(y, 4)  # nabla D^3 at n+1: differences g_(n-2..n+2) -> d4[n-2]
    worst, impossible = _smallest_c(
        (n, d2[n - 1] / h**2, abs(d4[n - 2]) / h**4 * (1 - psi)) for n in range(2, len(y) - 2)
    )
    if impossible:
        return (
            f"fails for every $c > 0$ at {_values_for('n', impossible)}",
            bool(claim["published"]) is False,
            "",
        )
    return (
        f"holds for $c \\ge {float(worst):.6g}$",
        bool(claim["published"]) is True,
        "on the interior points, $D^2$ scaled by $1/h^2$",
    )


def k_lemma5_zeros(claim, ctx):
    """Lemma 5 (24): after one step of R_A, nabla(D^3 g) vanishes at positions 3n+1 and 3n+2.

    Alshammari Lemma 5, (24), in the proof of convexity preservation under Condition-A (25).

    Scale-free check: exact fourth differences of one refinement step of random exact data,
    grouped by residue mod 3; reports which residues vanish identically."""

    mask = _named_mask(ctx, claim["mask"], claim)
    rng = random.Random(5)
    data = [Fraction(rng.randint(-9, 9), rng.randint(1, 5)) for _ in range(24)]
    ref = refine(mask, Sequence.from_values(data), 1)
    d4 = _diffs(list(ref.values), 4)
    start = ref.start + 4  # index of d4[0] (backward difference)
    zero = {r: all(v == 0 for i, v in enumerate(d4) if (start + i) % 3 == r) for r in range(3)}
    vanishing = [r for r in range(3) if zero[r]]
    ok = len(vanishing) == 2
    return (
        (f"residues mod 3 where the 4th difference vanishes identically: {vanishing or 'none'}"),
        ok == bool(claim["published"]),
        (
            "the 4th divided-difference scheme has one tap per residue: $(7\\psi_0-4, 11-14\\psi_0, 7\\psi_0-4)$, "
            "so no residue vanishes unless $\\psi_0 = 4/7$ or $\\psi_0 = 11/14$"
        ),
    )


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
        return (
            "; ".join(parts) + f"; smallest order $- (N-1) = {min(offsets)}$",
            min(offsets) == k,
            "published: the order guaranteed for every grid point, as an offset from $N-1$ (0: order $N-1$ as printed)",
        )
    orders = [(label, shape_preservation_order(m)) for label, m in _masks_of(claim, ctx)]
    computed = "; ".join(f"{label}: {o}" for label, o in orders)
    return computed, all(o == k for _, o in orders), ""


def k_shape_order_at_least(claim, ctx):
    """The scheme preserves the sign of differences of order ``l`` for all data (difference mask test).

    Pitolli (3.2)-(3.3), (4.3)-(4.4).
    """
    k = _int(claim)
    orders = [(label, shape_preservation_order(m)) for label, m in _masks_of(claim, ctx)]
    return "; ".join(f"{label}: order {o}" for label, o in orders), all(o >= k for _, o in orders), ""


def k_shape_unconditional(claim, ctx):
    """A shape statement that needs no data condition: the difference mask of order l is nonnegative
    for every psi0 of the grid (then S preserves the sign of Delta^l for all data).

    Pitolli (3.2)-(3.3), (4.3)-(4.4): the data-independent condition.
    """
    order = int(claim["order"])
    bad = [label for label, m in _masks_of(claim, ctx) if shape_preservation_order(m) < order]
    return _search_verdict(
        claim, bad, "nonnegative difference masks for all grid points", lambda b: f"fails at {', '.join(b)}"
    )


def k_data_property(claim, ctx):
    """A printed data set (Alshammari Tables 3, 5; Pitolli Fig. 1): strictly monotone, convex, ... exactly."""
    y = [_q(v, claim, "y") for v in claim["y"]]
    prop = claim["property"]
    d1, d2 = _diff(y, 1), _diff(y, 2)
    tests = {
        "strictly_increasing": all(v > 0 for v in d1),
        "nondecreasing": all(v >= 0 for v in d1),
        "strictly_convex": all(v > 0 for v in d2),
        "convex": all(v >= 0 for v in d2),
        "concave": all(v <= 0 for v in d2),
        "symmetric": y == y[::-1],
    }
    if prop not in tests:
        raise _err(claim, "property", prop, f"unknown; known: {', '.join(tests)}")
    return (
        (
            f"first differences {[format_rational(v) for v in d1]}"
            if "incr" in prop or "decr" in prop
            else f"second differences {[format_rational(v) for v in d2]}"
        ),
        tests[prop] == _bool(claim),
        "",
    )


def k_convexity_needs_d1_bell(claim, ctx):
    """Pitolli Sect. 4/6: "to preserve convexity the first order divided difference mask have to be
    bell-shaped": a bell-shaped mask with nonnegative second difference mask (so convexity preserving
    for all data) whose d^1 is not bell-shaped refutes the necessity."""
    counter = [
        label
        for label, m in _masks_of(claim, ctx)
        if m.is_bell_shaped()
        and shape_preservation_order(m) >= 2
        and not (m.factor_power() >= 1 and m.divided_difference_mask(1).is_bell_shaped())
    ]
    return _search_verdict(
        claim,
        counter,
        "no counterexample among the masks",
        lambda c: f"{', '.join(c)}: bell-shaped, convexity preserving ($c \\ge 0$), $d^1$ not bell-shaped",
    )


def k_vertex_deviation(claim, ctx):
    """Alshammari Example 2: as psi0 increases toward 1 the curve deviates more from the control polygon;
    measured by 1 - xi(0), the gap between a lone control point and the basic limit function there."""
    psis = [_q(p, claim, "psi0") for p in claim["psi0"]]
    gaps = []
    for psi in psis:
        phi = basic_limit_at_integers(alshammari_rules(psi))
        gaps.append(1 - phi.values[-phi.start])
    increasing = all(b > a for a, b in zip(gaps[:-1], gaps[1:]))
    return (
        "$1 - \\xi(0) = "
        + ", ".join(format_rational(g) for g in gaps)
        + f"$ for {_values_for('psi0', claim['psi0'])}",
        increasing == _bool(claim),
        "",
    )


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
    return _search_verdict(
        claim,
        short,
        "every mask reaches the largest order",
        lambda s: "below the largest order: " + ", ".join(s),
    )


def k_parameter_exists_shape(claim, ctx):
    """ "For suitable values of the parameter the scheme preserves the sign of Delta^l for every
    starting sequence" (Pitolli Definitions 1-2 with (3.2), (4.3): iff the order-l difference mask
    ``a/(1+z+z^2)^l`` is nonnegative).  The one-parameter ``family`` (parameter ``var``) must enter
    the mask affinely (checked exactly at three values); the exact set of parameter values with a
    nonnegative difference mask is then an interval, computed from the entries' linear
    inequalities.  ``published``: true (some value exists) or false.

    Returns ``(computed, ok, note)``: the exact interval (or "empty"), the verdict, and the entries
    that rule the interval out.
    """
    pub = claim["published"]
    if not isinstance(pub, bool):
        raise _err(claim, "published", pub, "true or false")
    var, order = claim["var"], int(claim["order"])
    fixed = dict(claim.get("fixed", {}))

    def diff_mask(t):
        m = _family(claim, dict(fixed, **{var: format_rational(Fraction(t))}))
        if m.factor_power() < order:
            raise _err(claim, "order", order, f"the symbol at {var} = {t} has no factor (1+z+z^2)^{order}")
        return Mask(m.quotient_by_box(order), m.arity)

    m0, m1, m2 = diff_mask(0), diff_mask(1), diff_mask(2)

    def vec(m, lo, hi):
        c = _coef(m)
        return [c.get(j, Fraction(0)) for j in range(lo, hi + 1)]

    lo = min(x.support[0] for x in (m0, m1, m2))
    hi = max(x.support[1] for x in (m0, m1, m2))
    v0, v1, v2 = (vec(x, lo, hi) for x in (m0, m1, m2))
    if any(c - 2 * b + a != 0 for a, b, c in zip(v0, v1, v2)):
        raise _err(claim, "family", claim["family"], f"the difference mask is not affine in {var}")
    low, high, empty_by = None, None, []
    for j, (p, q1) in enumerate(zip(v0, v1)):
        q = q1 - p  # entry = p + t q >= 0
        if q == 0:
            if p < 0:
                empty_by.append(f"entry {lo + j} $= {format_rational(p)} < 0$ for every ${_tex_name(var)}$")
            continue
        bound = -p / q
        if q > 0:
            low = bound if low is None else max(low, bound)
        else:
            high = bound if high is None else min(high, bound)
    empty = bool(empty_by) or (low is not None and high is not None and low > high)
    if empty:
        computed = "empty"
    else:
        left = "-\\infty" if low is None else format_rational(low)
        right = "\\infty" if high is None else format_rational(high)
        computed = f"$[{left}, {right}]$"
    tvar = _tex_name(var)
    note = "; ".join(empty_by) or (
        f"entries need ${tvar} \\ge {format_rational(low)}$ and ${tvar} \\le {format_rational(high)}$"
        if low is not None and high is not None
        else ""
    )
    return f"${tvar}$ with a nonnegative order-{order} difference mask: {computed}", (not empty) == pub, note


#: kind name -> checker (registered in subdiv.repro.ledger.KINDS)
CHECKS = {
    "shape_kept": k_shape_kept,
    "condition_m": k_condition_m,
    "condition_a": k_condition_a,
    "lemma5_zeros": k_lemma5_zeros,
    "shape_order": k_shape_order,
    "shape_order_at_least": k_shape_order_at_least,
    "shape_unconditional": k_shape_unconditional,
    "data_property": k_data_property,
    "convexity_needs_d1_bell": k_convexity_needs_d1_bell,
    "vertex_deviation": k_vertex_deviation,
    "optimal_shape_order": k_optimal_shape_order,
    "parameter_exists_shape": k_parameter_exists_shape,
}
