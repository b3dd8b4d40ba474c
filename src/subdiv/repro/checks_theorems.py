"""Ledger checkers of theorems on random instances: seeded random exact bell-shaped masks, family
members and data, on which a theorem or a displayed line of its proof is tested as literally
stated (Pitolli Theorems 1-2, Sect. 3; Alshammari Theorem 6, Lemmas 2-5, (18)).

Every checker follows the contract of :mod:`subdiv.repro.ledger` (``(claim, ctx) -> (computed,
ok, note)``, a different published value changes the verdict).

Public names:

- :data:`CHECKS` -- kind name -> checker, registered in :data:`subdiv.repro.ledger.KINDS`.
- ``k_<kind>`` -- the checker of each kind:

  - ``random_theorem`` (:func:`k_random_theorem`) -- Test Pitolli's Theorem 1 or 2 (``theorem``) as literally stated, on random bell-shaped masks and data (:func:`subdiv.repro.theorems.test_theorem`, fixed ``seed``).
  - ``random_bell`` (:func:`k_random_bell`) -- A statement about every bell-shaped mask (2.15) with the sum rules and a factor (1+z+z^2)^f, tested on seeded random exact masks (subdiv.repro.theorems.random_bell_masks); the first counterexample is named. ``property: c2`` tests "the limit curve is at least C^2".
  - ``random_family`` (:func:`k_random_family`) -- Pitolli Sect. 3: a(gamma, zeta, eta) with the sum rules (2.8) for all parameters, and bell-shaped when 0 < gamma < zeta < eta < 1-gamma-eta < 1-2 zeta (seeded random exact parameters).
  - ``eq18`` (:func:`k_eq18`) -- Alshammari (18): the D^3 term of the first divided differences of R_A g, at level i = 0 on random data, with D^3 g_n = D(D^2 g)_n = g_(n+1) - 3 g_n + 3 g_(n-1) - g_(n-2) (the paper's D, D^2 of (2)).
  - ``random_alshammari`` (:func:`k_random_alshammari`) -- Alshammari Theorem 6 (monotone under Condition-M (19)), Lemma 2 ((20) at every level) and Theorem 7 (convex under Condition-A (25)), as stated, on seeded random exact data at i0 = 0 with psi0 drawn from the theorem's range and c the smallest constant for which the condition holds.
  - ``random_shape`` (:func:`k_random_shape`) -- Random strictly convex (order 2) or increasing (order 1) exact data: does S keep the sign of Delta^order for ``steps`` steps? Evidence only (not a proof).
  - ``random_bell_step`` (:func:`k_random_bell_step`) -- A displayed line of the proof of Pitolli Theorem 1 (``step`` in :data:`STEPS`: Delta a > 0 on [0, N], d > 0 on [0, N], the symmetry display ``a_alpha = d_(2N-alpha+2) + d_(2N-alpha+1) + d_(2N-alpha)``, the recursion ``d_(2N-alpha) = a_alpha - d_(2N-alpha+2) - d_(2N-alpha+1)`` with ``d_(2N-alpha) = d_alpha``) or of its Sect. 4 analogue (``c`` symmetric, supp d^1 = [0, 2N]) on seeded random exact bell-shaped masks with the sum rules and the factor ``(1+z+z^2)^factor`` (supports start at 0, as in (2.15)).
"""

from __future__ import annotations

import itertools
import random
from fractions import Fraction

from ..families import alshammari_rules, make_mask
from ..laurent import Laurent, box
from ..mask import Mask
from ..rational import format_rational
from ..refine import Sequence, refine
from ..smoothness import smoothness_upper_bound
from .claim_args import _bool, _coef, _diff, _err, _masks_of, _q, _random_exact, _search_verdict
from .theorems import random_bell_masks

__all__ = [
    "CHECKS",
    "k_random_theorem",
    "k_random_bell",
    "k_random_family",
    "k_eq18",
    "k_random_alshammari",
    "k_random_shape",
    "k_random_bell_step",
]


def k_random_theorem(claim, ctx):
    """Test Pitolli's Theorem 1 or 2 (``theorem``) as literally stated, on random bell-shaped masks and
    data (:func:`subdiv.repro.theorems.test_theorem`, fixed ``seed``).

    Returns ``(computed, ok, note)``: the number of counterexamples among the cases, whether
    "holds" equals ``published``, and the first counterexample if any.
    """
    from .theorems import test_theorem

    res = test_theorem(
        int(claim["theorem"]), masks=int(claim.get("masks", 40)), seed=int(claim.get("seed", 2014))
    )
    holds = res["counterexamples"] == 0
    computed = (
        f"{res['counterexamples']} counterexamples in {res['cases']} cases over {res['masks_tested']} masks"
    )
    note = (
        ""
        if holds
        else f"counterexample: mask {res['first']['mask']}, data {res['first']['data']}, violation at {res['first']['violation']}"
    )
    return computed, holds == bool(claim["published"]), note


def _fmt(v):
    return format_rational(v) if isinstance(v, Fraction) else str(v)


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
        total = sum(
            (a0.get(lo + 3 * b + r, 0) - a0.get(lo + 3 * b + r - 1, 0) for b in range((j - lo) // 3 + 1)),
            Fraction(0),
        )
        ok = ok and total == d.symbol.coefficient(j)
    return ok


# -- the statements k_random_bell tests on each random mask a (Pitolli Sects. 3-4) -------------
def _d_support_0_2n(a):
    """Theorem 1 proof (Pitolli Sect. 3): ``d = a/(1+z+z^2)`` is supported on ``[0, 2N]``."""
    return _d_mask(a).support == (a.offset, a.support[1] - 2)


def _d_symmetric(a):
    """Theorem 1 proof (Pitolli Sect. 3): the difference mask ``d`` is symmetric."""
    return _d_mask(a).is_symmetric()


def _d_positive(a):
    """Theorem 1 proof (Pitolli Sect. 3): the difference mask ``d`` is positive."""
    return _d_mask(a).is_positive()


def _eq3_4(a):
    """Pitolli (3.4): ``a_j = d_j + d_(j-1) + d_(j-2)`` for every ``j`` of the support."""
    return all(
        a.symbol.coefficient(j) == sum((_d_mask(a).symbol.coefficient(j - s) for s in range(3)), Fraction(0))
        for j in range(a.offset, a.support[1] + 1)
    )


def _eq3_5(a):
    """Pitolli (3.5): ``d_(3 alpha + r) = sum_(beta <= alpha) Delta a_(3 beta + r)``."""
    return _prefix_identity(a, _d_mask(a))


def _d1_bell(a):
    """Pitolli Sect. 4: the first divided-difference mask ``d^1 = 3 a/(1+z+z^2)`` is bell-shaped (2.15)."""
    return a.divided_difference_mask(1).is_bell_shaped()


def _d1_sum_rules(a):
    """Pitolli Sect. 4: ``d^1`` satisfies the sum rules (2.8)."""
    return a.divided_difference_mask(1).satisfies_sum_rules()


def _c_degree_2n_minus_2(a):
    """Pitolli Sect. 4: ``c = a/(1+z+z^2)^2`` has degree ``2N - 2`` (support length of ``a`` minus 4)."""
    c = _d_mask(a, 2)
    return c.support[1] - c.offset == (a.support[1] - a.offset) - 4


def _eq4_7(a):
    """Pitolli (4.7): (3.5) for ``d^1`` and ``c = d^1/(1+z+z^2)``."""
    return _prefix_identity(
        a.divided_difference_mask(1), Mask(a.divided_difference_mask(1).quotient_by_box(1), 3)
    )


def _d_at_1_is_1(a):
    """Pitolli Sect. 4: ``d(1) = 1`` (the entries of ``a/(1+z+z^2)`` sum to 1)."""
    return sum(_d_mask(a).coefficients, Fraction(0)) == 1


def _eq4_6(a):
    """Pitolli (4.6): ``d^1(z) = (1+z+z^2) c(z)`` with ``c = d^1/(1+z+z^2)``."""
    return (
        Mask(a.divided_difference_mask(1).quotient_by_box(1), 3).symbol * box(3)
        - a.divided_difference_mask(1).symbol
    ).is_zero


def _c_positive_if_d1_bell(a):
    """Pitolli Sect. 4: if ``d^1`` is bell-shaped, ``c = a/(1+z+z^2)^2`` is positive."""
    return (not a.divided_difference_mask(1).is_bell_shaped()) or _d_mask(a, 2).is_positive()


#: statement name (the ``property`` of a random_bell claim) -> its test on one mask
RANDOM_PROPS = {
    # Theorem 1 proof (Pitolli Sect. 3), masks with a factor (1+z+z^2)
    "d_support_0_2N": _d_support_0_2n,
    "d_symmetric": _d_symmetric,
    "d_positive": _d_positive,
    "eq3_4": _eq3_4,
    "eq3_5": _eq3_5,
    # Sect. 4, masks with a factor (1+z+z^2)^2
    "d1_bell": _d1_bell,
    "d1_sum_rules": _d1_sum_rules,
    "c_degree_2N_minus_2": _c_degree_2n_minus_2,
    "eq4_7": _eq4_7,
    "d_at_1_is_1": _d_at_1_is_1,
    "eq4_6": _eq4_6,
    "c_positive_if_d1_bell": _c_positive_if_d1_bell,
}


def k_random_bell(claim, ctx):
    """A statement about every bell-shaped mask (2.15) with the sum rules and a factor (1+z+z^2)^f,
    tested on seeded random exact masks (subdiv.repro.theorems.random_bell_masks); the first
    counterexample is named.  ``property: c2`` tests "the limit curve is at least C^2".

    Pitolli Theorem 1 (Sect. 3) and its Sect. 4 analogue, and the displays (3.4)-(3.5), (4.6)-(4.7) of their proofs.
    """
    prop = claim["property"]
    pool = random_bell_masks(
        int(claim.get("factor", 1)), int(claim.get("count", 30)), int(claim.get("seed", 11))
    )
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
    return _search_verdict(
        claim,
        bad,
        f"holds for all {len(pool)} random bell-shaped masks",
        lambda m: (
            f"fails for the mask {{{', '.join(m.coefficient_strings())}}} (factor power {m.factor_power()})"
        ),
    )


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
        value = (
            m.satisfies_sum_rules()
            if prop == "sum_rules"
            else (m.is_bell_shaped() and m.satisfies_sum_rules())
        )
        tested += 1
        if not value:
            bad = (g, z, e)
            break
    return _search_verdict(
        claim,
        bad,
        f"holds for {tested} random parameter triples",
        lambda b: f"fails at $(\\gamma, \\zeta, \\eta) = ({', '.join(map(_fmt, b))})$",
    )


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
                    resid = 3 * ((val[j] - val[j - 1]) - (valb[j] - valb[j - 1]))  # D at level 1 minus D R_B
                    base = -(1 - psi) / 81 * 21 * d3[n + s]
                    if base != 0:
                        factors.add(resid / base)
            if len(factors) == 1:
                result = (factors.pop(), s)
                break
        found.append(result)
    ok = all(f is not None and f[0] == want_factor and f[1] == s for f, s in zip(found, want_shift))
    computed = "; ".join(
        f"rule $3n+{r}$: "
        + ("no consistent factor" if f is None else f"factor {format_rational(f[0])}, $(D^3 g)_{{n+{f[1]}}}$")
        for r, f in enumerate(found)
    )
    return computed, ok, "published factor 1 means the printed $3^{-2i} (1-\\psi_0)/81\\, [21 D^3 g]$"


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
            incr = list(itertools.accumulate(incr))  # increasing first differences: strictly convex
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
            d4 = {
                n: g[n + 2] - 4 * g[n + 1] + 6 * g[n] - 4 * g[n - 1] + g[n - 2] for n in range(2, len(g) - 2)
            }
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
            elif which == "eq26":  # 3^2i Delta^2 g >= (1-psi)/c 3^-i 3^3i |Delta^4 g|
                d2 = _diff(v, 2)
                d4 = _diff(v, 4)
                fail = any(d2[n + 1] < (1 - psi) / c * abs(d4[n]) for n in range(len(d4)))
            elif which == "theorem7":
                fail = any(x < 0 for x in _diff(v, 2))
            else:  # (20): 3^i Delta g >= 3^-2i (1-psi)/c 3^3i |nabla Delta^2 g|
                d1 = {n: v[n] - v[n - 1] for n in range(1, len(v))}
                d3 = _d3(v)
                fail = any(
                    3**level * d1[n] < Fraction(1, 9**level) * (1 - psi) / c * 27**level * abs(d3[n])
                    for n in set(d1) & set(d3)
                )
            if fail:
                bad = (psi, g, level)
                break
        if bad:
            break
    return _search_verdict(
        claim,
        bad,
        f"no counterexample in {cases} random cases",
        lambda b: (
            f"counterexample: $\\psi_0 = {format_rational(b[0])}$, data "
            f"{[format_rational(x) for x in b[1]]}, fails at level {b[2]}"
        ),
        "$i_0 = 0$; $c$ = the smallest constant for which the condition holds",
    )


def k_random_shape(claim, ctx):
    """Random strictly convex (order 2) or increasing (order 1) exact data: does S keep the sign of
    Delta^order for ``steps`` steps?  Evidence only (not a proof).

    Pitolli Theorems 1-2; Alshammari Sect. 4.
    """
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


def _d(a: Mask) -> dict:
    q = Mask(a.quotient_by_box(1), a.arity)
    return {q.offset + i: c for i, c in enumerate(q.coefficients)}


def _n_of(a: Mask) -> int:
    return (a.support[1] - a.support[0]) // 2 - 1


def _step_delta_a(a):
    r"""Theorem 1 proof: $(\Delta a)_\alpha = a_\alpha - a_{\alpha-1} > 0$ for $0 \le \alpha \le N$."""
    c, n = _coef(a), _n_of(a)
    return all(c.get(al, 0) - c.get(al - 1, 0) > 0 for al in range(0, n + 1))


def _step_d_positive_0_n(a):
    r"""Theorem 1 proof: $d_\alpha > 0$ for $0 \le \alpha \le N$."""
    d, n = _d(a), _n_of(a)
    return all(d.get(al, 0) > 0 for al in range(0, n + 1))


def _step_symmetry(a):
    r"""Theorem 1 proof: $a_\alpha = a_{2(N+1)-\alpha} = d_{2N-\alpha+2} + d_{2N-\alpha+1} + d_{2N-\alpha}$,
    $0 \le \alpha \le 2(N+1)$."""
    c, d, n = _coef(a), _d(a), _n_of(a)
    return all(
        c.get(al, 0)
        == c.get(2 * (n + 1) - al, 0)
        == sum((d.get(2 * n - al + s, 0) for s in (0, 1, 2)), Fraction(0))
        for al in range(0, 2 * (n + 1) + 1)
    )


def _step_recursion(a):
    r"""Theorem 1 proof: $d_{2N-\alpha} = a_\alpha - d_{2N-\alpha+2} - d_{2N-\alpha+1}$, $0 \le \alpha \le 2N$,
    and, applied for $\alpha = 0, \dots, N$, $d_{2N-\alpha} = d_\alpha$."""
    c, d, n = _coef(a), _d(a), _n_of(a)
    rec = all(
        d.get(2 * n - al, 0) == c.get(al, 0) - d.get(2 * n - al + 2, 0) - d.get(2 * n - al + 1, 0)
        for al in range(0, 2 * n + 1)
    )
    return rec and all(d.get(2 * n - al, 0) == d.get(al, 0) for al in range(0, n + 1))


def _step_c_symmetric(a):
    """Sect. 4, after (4.7): the mask $c = d^1/(1+z+z^2)$ ((4.5)) is symmetric."""
    return Mask(a.divided_difference_mask(1).quotient_by_box(1), a.arity).is_symmetric()


def _step_d1_degree(a):
    r"""Sect. 4: $d^1$ has support $[0, 2N]$ ((4.6) with $0 \le \alpha \le 2N$)."""
    d1 = a.divided_difference_mask(1)
    return d1.support == (a.support[0], a.support[1] - 2)


STEPS = {
    "delta_a_positive_0_N": _step_delta_a,
    "d_positive_0_N": _step_d_positive_0_n,
    "symmetry_display": _step_symmetry,
    "recursion_display": _step_recursion,
    "c_symmetric": _step_c_symmetric,
    "d1_support_0_2N": _step_d1_degree,
}


def k_random_bell_step(claim, ctx):
    """A displayed line of the proof of Pitolli Theorem 1 (``step`` in :data:`STEPS`: Delta a > 0 on
    [0, N], d > 0 on [0, N], the symmetry display ``a_alpha = d_(2N-alpha+2) + d_(2N-alpha+1) + d_(2N-alpha)``,
    the recursion ``d_(2N-alpha) = a_alpha - d_(2N-alpha+2) - d_(2N-alpha+1)`` with ``d_(2N-alpha) = d_alpha``)
    or of its Sect. 4 analogue (``c`` symmetric, supp d^1 = [0, 2N]) on seeded random exact bell-shaped
    masks with the sum rules and the factor ``(1+z+z^2)^factor`` (supports start at 0, as in (2.15)).

    Returns ``(computed, ok, note)``: holds for all masks or the first counterexample, whether
    "holds" equals ``published``, and the step's docstring.
    """
    step = claim["step"]
    if step not in STEPS:
        raise _err(claim, "step", step, f"unknown; known: {', '.join(STEPS)}")
    pub = claim["published"]
    if not isinstance(pub, bool):
        raise _err(claim, "published", pub, "true or false")
    pool = random_bell_masks(
        int(claim.get("factor", 1)), int(claim.get("count", 30)), int(claim.get("seed", 11))
    )
    pool = [m if m.offset == 0 else Mask(Laurent(list(m.coefficients), 0), m.arity) for m in pool]
    bad = next((m for m in pool if not STEPS[step](m)), None)
    computed = (
        f"holds for all {len(pool)} random bell-shaped masks"
        if bad is None
        else f"fails for the mask {{{', '.join(bad.coefficient_strings())}}}"
    )
    return computed, (bad is None) == pub, " ".join(STEPS[step].__doc__.split())


#: kind name -> checker (registered in subdiv.repro.ledger.KINDS)
CHECKS = {
    "random_theorem": k_random_theorem,
    "random_bell": k_random_bell,
    "random_family": k_random_family,
    "eq18": k_eq18,
    "random_alshammari": k_random_alshammari,
    "random_shape": k_random_shape,
    "random_bell_step": k_random_bell_step,
}
