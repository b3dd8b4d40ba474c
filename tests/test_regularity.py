"""Hölder regularity from the joint spectral radius (subdiv.regularity).

Expected values come from closed forms derived independently of the code, from published
results (source given in each test) or from the older sufficient test of subdiv.smoothness.
"""

from __future__ import annotations

import json
import math
from fractions import Fraction as F
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings

from subdiv import regularity
from subdiv.cli import main
from subdiv.errors import SubdivError
from subdiv.families import a_gamma_n_symbol, alshammari_rules, bspline, four_point_ternary
from subdiv.mask import Mask
from subdiv.regularity import (
    difference_matrices,
    jsr_bounds,
    lyndon_words,
    regularity_bounds,
    smoothness_decision,
    verify_invariant_polytope,
)
from subdiv.smoothness import certify_smoothness, contractivity_interval_l1

from .conftest import sum_rule_masks

DLG_1_16 = Mask.from_coefficients("-1/16 0 9/16 1 9/16 0 -1/16", offset=-3, arity=2)


@pytest.mark.parametrize("arity", [2, 3])
@pytest.mark.parametrize("degree", [0, 1, 2, 3, 5])
def test_bspline_alpha_is_its_degree(degree, arity):
    """The degree-N B-spline is C^(N-1) with Lipschitz (N-1)-th derivative: Hölder exponent N
    (piecewise polynomial of degree N with knots where the N-th derivative jumps)."""
    reg = regularity_bounds(bspline(degree, arity))
    assert reg.exact == f"{degree} - log_{arity}(1)"
    assert reg.alpha_lower == reg.alpha_upper == degree
    fp = degree + 1
    assert [smoothness_decision(reg, k, fp) for k in range(fp)] == [True] * degree + [False]


@pytest.mark.parametrize("gamma", ["1/4", "1/2", "3/4", "1", "5/4", "3/2", "0"])
@pytest.mark.parametrize("n", [2, 3])
def test_a_gamma_n_closed_form(gamma, n):
    """Pitolli (5.4): a = sigma^N q/3^N, q = (gamma, 3-2gamma, gamma), so d_(N-1) = q/3 has three
    taps and every new difference is one old difference times q_eps/3: the JSR is
    max|q_eps|/3 and alpha = N - log_3 max(|gamma|, |3 - 2 gamma|) (1x1 matrices)."""
    g = F(gamma)
    reg = regularity_bounds(a_gamma_n_symbol(g, n))
    expected = n - math.log(max(abs(g), abs(3 - 2 * g))) / math.log(3)
    assert reg.exact is not None and reg.lower_q == reg.upper_q
    assert math.isclose(reg.alpha_exact, expected, abs_tol=1e-12)
    # Pitolli Sect. 5 claims C^(N-1) on [0, 3/2]; gamma = 0 gives the degree-(N-1) B-spline (C^(N-2))
    assert smoothness_decision(reg, n - 1, a_gamma_n_symbol(g, n).factor_power()) is (g != 0)


def test_dlg_four_point_at_one_sixteenth():
    """Binary 4-point scheme of Dyn, Levin & Gregory (CAGD 4, 1987) at w = 1/16 (the
    Deslauriers-Dubuc scheme).  Published: Hölder exponent 2 -- C^1, not C^2, with
    phi' Lipschitz only up to a log factor (Daubechies & Lagarias, "Two-scale difference
    equations II", SIAM J. Math. Anal. 23 (1992); recalled from the literature: the search tool's
    corpus did not return the paper's text).  Here d_3 = (-1/2, 2, -1/2) and the polytope closes at
    rho(T_0) = 2, so alpha = 3 - log_2 2 = 2 is proven exactly."""
    reg = regularity_bounds(DLG_1_16)
    assert reg.exact == "3 - log_2(2)" and reg.closed and reg.method == "polytope"
    assert reg.alpha_lower == reg.alpha_upper == 2.0
    assert [smoothness_decision(reg, k, 4) for k in range(3)] == [True, True, False]


def test_hassan_ternary_four_point_c2_range():
    """Ternary 4-point scheme (Pitolli (5.5)) of Hassan, Ivrissimtzis, Dodgson & Sabin, CAGD 19
    (2002) 1-18: "C^2 for 1/15 < mu < 1/9" (their abstract; cited as ref. [13] by both papers).
    The JSR gives exactly that open interval.  (The brief's "alpha about 2.83 at mu = 1/11" could
    not be confirmed by search; the proven value is 2 - log_3(9/11) = 2.18.)"""
    inside = [F(1, 15) + F(1, 10**6), F(1, 11), F(1, 10), F(1, 9) - F(1, 10**6)]
    outside = [F(1, 15), F(1, 9), F(1, 15) - F(1, 10**6), F(1, 9) + F(1, 10**6), F(0), F(1, 5)]
    for mu in inside + outside:
        mask = four_point_ternary(mu)
        reg = regularity_bounds(mask)
        assert reg.closed and reg.exact is not None
        assert smoothness_decision(reg, 2, mask.factor_power()) is (mu in inside), mu
    reg = regularity_bounds(four_point_ternary(F(1, 11)))
    assert reg.exact == "2 - log_3(9/11)"


def test_alshammari_c3_range_matches_l1_contractivity():
    """For R_A(psi0) the difference scheme d_3 has three taps (1x1 matrices), so the L = 1
    contractivity interval of subdiv.smoothness (computed independently, exactly) must be the exact
    C^3 range: Alshammari Theorem 4, 4/7 < psi0 < 1."""
    lo, hi = contractivity_interval_l1(alshammari_rules, 3)
    for psi in (lo, hi, lo - F(1, 10**7), hi + F(1, 10**7)):
        mask = alshammari_rules(psi)
        assert smoothness_decision(regularity_bounds(mask), 3, mask.factor_power()) is False
    for psi in (lo + F(1, 10**7), (lo + hi) / 2, hi - F(1, 10**7)):
        mask = alshammari_rules(psi)
        assert smoothness_decision(regularity_bounds(mask), 3, mask.factor_power()) is True
    assert regularity_bounds(alshammari_rules("5/7")).exact == "4 - log_3(1)"  # the quartic B-spline


def test_polytope_closes_with_irrational_rho():
    """a_tilde (Pitolli Sect. 3): leading eigenvalue irrational, polytope closes, the proven upper
    bound is within 1e-12 of the candidate, but 'exact' is not claimed (slack needed)."""
    from subdiv.families import a_tilde

    reg = regularity_bounds(a_tilde())
    assert reg.closed and reg.method == "polytope" and reg.exact is None
    assert reg.lower_q <= reg.upper_q and reg.upper - reg.lower < 1e-12


def test_polytope_not_closed_within_budget_gives_valid_bounds():
    """T_0 = [[1,1],[0,1]], T_1 = [[1,0],[1,1]]: JSR = rho(T_0 T_1)^(1/2) = golden ratio
    (classical; Jungers, "The joint spectral radius", 2009, Sect. 1).  With products of length 1
    only the candidate T_0 (rho = 1) is wrong, the polytope cannot close, and the bounds stay valid."""
    t0 = [[F(1), F(1)], [F(0), F(1)]]
    t1 = [[F(1), F(0)], [F(1), F(1)]]
    golden = (1 + math.sqrt(5)) / 2
    bad = jsr_bounds([t0, t1], max_length=1, max_vertices=12)
    assert not bad.closed and bad.lower <= golden <= bad.upper and bad.lower_q <= bad.upper_q
    good = jsr_bounds([t0, t1], max_length=4)
    assert (
        good.closed and good.product == (0, 1) and abs(good.upper - golden) < 1e-12 and good.lower <= golden
    )


def test_exact_check_rejects_wrong_polytopes():
    """verify_invariant_polytope must not accept a polytope that is not invariant."""
    mats, _ = difference_matrices(four_point_ternary(F(1, 11)))
    reg = jsr_bounds(mats)
    rho = reg.exact
    assert rho == F(9, 11)
    # a square that is invariant for rho but not for a smaller radius, and not spanning if cut
    box_vertices = [[F(1), F(0)], [F(0), F(1)], [F(1), F(1)], [F(1), F(-1)]]
    strong = verify_invariant_polytope([[[F(2), F(0)], [F(0), F(1)]]], box_vertices[:2], F(1))
    assert not strong.invariant and strong.factor == 2 and strong.bound == 2
    assert not verify_invariant_polytope(mats, [[F(1), F(0)]], rho).invariant  # does not span
    honest = verify_invariant_polytope(mats, box_vertices, F(1, 2))
    assert not honest.invariant and honest.bound >= rho


def test_lyndon_words_count():
    """Number of Lyndon words of length n over k letters: (1/n) sum_(d|n) mu(d) k^(n/d)."""

    def count(k, n):
        mob = {1: 1, 2: -1, 3: -1, 4: 0, 5: -1, 6: 1}
        return sum(mob[d] * k ** (n // d) for d in range(1, n + 1) if n % d == 0) // n

    words = list(lyndon_words(3, 6))
    for n in range(1, 7):
        assert sum(len(w) == n for w in words) == count(3, n)


def test_product_plan_forms_every_lyndon_word_from_its_prefix():
    """Level by level the plan forms the prefixes of the longer Lyndon words, prefix times letter,
    and reads each Lyndon word (in lyndon_words order) off the right product."""
    words = list(lyndon_words(3, 6))
    plan = regularity._product_plan(3, 6)
    formed: list[tuple[int, ...]] = [(e,) for e in range(3)]
    for length in range(1, 7):
        step = plan[length]
        if length > 1:
            formed = [formed[j] + (e,) for j, e in zip(step.prefix_positions, step.letters)]
        assert formed == sorted({w[:length] for w in words if len(w) >= length})
        assert step.words == [w for w in words if len(w) == length]
        assert [formed[j] for j in step.word_positions] == step.words
    assert regularity._product_plan(3, 6) is plan  # cached
    assert regularity._product_plan(1, 3)[2].words == [] and not len(
        regularity._product_plan(1, 3)[2].letters
    )


@pytest.mark.parametrize("arity", [2, 3, 4])
def test_last_letter_products_are_the_full_products_bit_for_bit(arity):
    """The spectral search multiplies out only the products it reads: the very floats of the full
    product table it replaced (else the regularity curves change in the last bits)."""
    rng = np.random.default_rng(arity)
    for width in range(1, 9):
        stack = rng.standard_normal((arity, width, width)) / width
        level = stack
        for _ in range(2, 6):  # lengths 2..5
            prefixes = level
            level = np.einsum("aij,bjk->abik", prefixes, stack).reshape(-1, width, width)
            index = np.sort(rng.choice(len(level), size=max(1, len(level) // 3), replace=False))
            got = regularity._last_letter_products(prefixes, stack, index // arity, index % arity)
            assert got.tobytes() == level[index].tobytes()


def _full_spectral_search(mats_float, max_length, ties=6):
    """The spectral search as it was before products were left out by their norms: every Lyndon
    word's eigenvalues, products from the full einsum (the reference of the test below)."""
    stack = np.stack([np.asarray(t, dtype=float) for t in mats_float])
    plan = regularity._product_plan(len(stack), max_length)
    best, arg, found, level = -1.0, (0,), [], stack
    for length in range(1, max_length + 1):
        step = plan[length]
        if not step.words and not len(step.letters):
            break
        if length > 1:
            level = np.einsum("aij,ajk->aik", level[step.prefix_positions], stack[step.letters])
        if not step.words:
            continue
        rhos = np.max(np.abs(np.linalg.eigvals(level[step.word_positions])), axis=1) ** (1.0 / length)
        found += list(zip(rhos.tolist(), step.words))
        top = int(np.argmax(rhos))
        if rhos[top] > best * (1 + 1e-12) + 1e-300:
            best, arg = float(rhos[top]), step.words[top]
    return best, arg, [w for r, w in found if r >= best * (1 - 1e-10) and w != arg][:ties]


def _search_families(seed=11):
    """Matrix families for the spectral search: the 4-point scheme's (5.5) d_2 on its scan, 2 x 2
    ones far from normal (the diagonally scaled bound), random ones, dyadic ones (ties, exact
    zeros), a matrix with its transpose (equal spectral radii)."""
    for mu in ["-1", "-5/7", "-2/5", "-1/9", "0", "1/15", "1/11", "1/9", "1/3", "7/9", "1"]:
        yield regularity._floats(difference_matrices(four_point_ternary(F(mu)))[0])
    yield [np.array([[1.0, 1000.0], [0.0, 0.5]]), np.array([[0.5, 0.0], [0.001, 1.0]])]  # far from normal
    rng = np.random.default_rng(seed)
    for trial in range(20):  # 2 x 2, off-diagonal entries of very different sizes
        mats = [rng.standard_normal((2, 2)) * np.array([[1.0, 10.0**e], [10.0**-e, 1.0]]) for e in (3, -2, 4)]
        yield mats[: 2 + trial % 2]
    for trial in range(60):
        m, width = int(rng.integers(2, 4)), int(rng.integers(2, 6))
        mats = [rng.standard_normal((width, width)) for _ in range(m)]
        if trial % 3 == 0:
            mats = [np.round(t * 4) / 4 for t in mats]
        if trial % 4 == 0:
            mats[1] = mats[0].T.copy()
        yield mats


def test_spectral_search_leaves_out_only_what_cannot_matter():
    """Products whose norm keeps them below the best value so far get no eigenvalues: the word, the
    value and the ties are still those of the full search, bit for bit."""
    for mats in _search_families():
        for length in (3, 8):
            assert regularity._spectral_search(mats, length) == _full_spectral_search(mats, length)


def _rigorous_rho_by_balls(mats_fmpq, word):
    """_rigorous_rho as it was: the largest modulus from the roots' balls (the reference below)."""
    from flint import arb

    prod = mats_fmpq[word[0]]
    for e in word[1:]:
        prod = prod * mats_fmpq[e]
    n, poly = len(word), prod.charpoly()
    best = max((abs(r) for r, _ in poly.complex_roots()), key=lambda x: float(x.mid()))
    exact = lead = None
    for fac, _ in poly.factor()[1]:
        if fac.degree() == 1:
            root = -fac[0] / fac[1]
            lam = abs(regularity._to_fraction(root))
            if lam > 0 and abs(float(lam) - float(best.mid())) <= 1e-9 * max(1.0, float(lam)):
                lead = regularity._to_fraction(root)
                num, den = regularity._int_root(lam.numerator, n), regularity._int_root(lam.denominator, n)
                if num is not None and den is not None:
                    exact = F(num, den)
    if exact is not None:
        return exact, exact, lead
    lo = best.lower()
    if lo <= 0:
        return F(0), None, lead
    return regularity._arb_floor(lo ** (arb(1) / n)), None, lead


def test_rigorous_rho_with_rational_roots_needs_no_balls():
    """Characteristic polynomials with rational roots only (the 4-point scheme's products, integer
    triangular ones with roots of equal modulus, zero) give the values of the ball computation."""
    families = [
        regularity._fmpq_mats(difference_matrices(four_point_ternary(F(mu)))[0])
        for mu in ["-1", "-1/3", "0", "1/15", "1/11", "1/9", "1/3", "1"]
    ]
    rng = np.random.default_rng(8)
    for _ in range(40):
        diag = [int(x) for x in rng.integers(-4, 5, 3)]
        upper = [
            [F(diag[i]) if i == j else F(int(rng.integers(-3, 4))) if j > i else F(0) for j in range(3)]
            for i in range(3)
        ]
        families.append(regularity._fmpq_mats([upper, [[F(v) for v in row] for row in np.array(upper).T]]))
    for mats in families:
        for word in [(0,), (1,), (0, 1), (0, 0, 1), (1, 1, 0, 1)]:
            assert regularity._rigorous_rho(mats, word) == _rigorous_rho_by_balls(mats, word), word


def _plane_problems(count=3000, seed=5):
    """Gauge LPs in the plane as the polytope growth poses them: images on an edge, on a vertex, a
    hair inside or outside the threshold, vertices parallel, repeated or on one line."""
    rng = np.random.default_rng(seed)
    for trial in range(count):
        n = int(rng.integers(1, 9))
        vertices = rng.standard_normal((2, n))
        if trial % 4 == 0:
            vertices = np.round(vertices * 8) / 8
        if trial % 9 == 0:
            vertices = np.outer(rng.standard_normal(2), rng.standard_normal(n))  # one line
        if trial % 11 == 0 and n > 1:
            vertices[:, -1] = -vertices[:, 0]
        j, k = rng.integers(0, n, size=2)
        t = float(rng.integers(0, 9)) / 8
        kind = trial % 6
        if kind == 0:
            w = vertices @ rng.standard_normal(n)
        elif kind == 1:
            w = t * vertices[:, j] - (1 - t) * vertices[:, k]
        elif kind == 2:
            w = vertices[:, j] * (1 + float(rng.choice([-2e-10, 5e-11, 1e-10, 2e-10, 1e-9])))
        elif kind == 3:
            w = vertices[:, j] * float(rng.choice([-1.0, 1.0, 0.5, 2.0]))
        elif kind == 4:
            w = rng.standard_normal(2)
        else:
            w = np.zeros(2)
        yield vertices, w


def test_gauge_plane_decides_as_the_lp():
    """Where _gauge_plane answers, its decision is the LP's (HiGHS), and its coefficients write w
    within the threshold; it answers nearly everywhere, also on edges and vertices."""
    threshold = 1 + 1e-10
    problems = list(_plane_problems())
    answered = 0
    for vertices, w in problems:
        got = regularity._gauge_plane(list(vertices.T), w, threshold)
        if got is None:
            continue
        answered += 1
        value, _ = regularity._gauge_lp(vertices, w)
        assert got[0] == (value <= threshold), (vertices, w, value)
        if got[0]:
            assert np.allclose(vertices @ got[1], w, rtol=0, atol=1e-9) and np.sum(np.abs(got[1])) < threshold
    assert answered >= 0.8 * len(problems)  # the hairs around the threshold are left to the LP
    assert regularity._gauge_plane([np.ones(2)] * 25, np.ones(2), threshold) is None  # left to the LP
    assert regularity._gauge_plane([np.array([1.0, math.nan])], np.ones(2), threshold) is None


def test_polytope_growth_without_lps_is_the_same_polytope(monkeypatch):
    """The 4-point scheme's (5.5) 2 x 2 polytopes: grown with _gauge_plane's decisions they have the
    very vertices of the LP growth, and jsr_bounds gives the same bounds either way."""
    for mu in ["-1", "-2/3", "-1/3", "-1/9", "1/15", "1/11", "1/9", "1/3", "1"]:
        mats = difference_matrices(four_point_ternary(F(mu)))[0]
        fl = regularity._floats(mats)
        _, word, near = regularity._spectral_search(fl, 8)
        mq = regularity._fmpq_mats(mats)
        _, exact_rho, lead = regularity._rigorous_rho(mq, word)
        extra = [(w, regularity._rigorous_rho(mq, w)[2] if exact_rho is not None else None) for w in near]
        polys = [
            regularity.invariant_polytope(
                mats, word, exact_rho=exact_rho, exact_lead=lead, extra_words=extra, predict=predict
            )
            for predict in (True, False)
        ]
        assert polys[0].closed == polys[1].closed
        assert [v.tobytes() for v in polys[0].vertices] == [v.tobytes() for v in polys[1].vertices]
        assert polys[0].exact == polys[1].exact
        replayed = regularity._lp_records(polys[0])  # the LP growth's records, LPs solved afterwards
        assert replayed is not None and replayed.keys() == polys[1].records.keys()
        for key, lam in polys[1].records.items():
            assert (lam.tobytes() if isinstance(lam, np.ndarray) else lam) == (
                replayed[key].tobytes() if isinstance(replayed[key], np.ndarray) else replayed[key]
            )
    # -1 and 1 - 10^-12: rho rational, the polytope closes but is not exactly invariant (records replayed)
    ends = ["-1", "1/11", "1/3", "999999999999/1000000000000"]
    fast = [jsr_bounds(difference_matrices(four_point_ternary(F(mu)))[0]) for mu in ends]
    monkeypatch.setattr(regularity, "_gauge_plane", lambda *args: None)
    slow = [jsr_bounds(difference_matrices(four_point_ternary(F(mu)))[0]) for mu in ends]
    for a, b in zip(fast, slow):
        assert {**a.__dict__, "seconds": 0} == {**b.__dict__, "seconds": 0}


def test_exact_coefficients_in_the_plane_are_the_rref_ones():
    """Cramer's rule for one or two columns in the plane: the rationals of the rref, or no solution."""
    from flint import fmpq, fmpq_mat

    def rref_way(columns, w):
        q = len(columns)
        aug = fmpq_mat(2, q + 1, [x for i in range(2) for x in [col[i] for col in columns] + [w[i]]])
        rref, rank = aug.rref()
        mu, row = [fmpq(0)] * q, 0
        for col in range(q + 1):
            if row < rank and rref[row, col] != 0:
                if col == q:
                    return None
                mu[col], row = rref[row, q], row + 1
        return mu

    rng = np.random.default_rng(3)
    values = [fmpq(int(p), int(q)) for p, q in zip(rng.integers(-3, 4, 4000), rng.integers(1, 4, 4000))]
    for trial in range(400):
        a, b, w = (values[8 * trial + 2 * i : 8 * trial + 2 * i + 2] for i in range(3))
        if trial % 5 == 0:
            b = [2 * a[0], 2 * a[1]]  # parallel columns: the rref path
        if trial % 7 == 0:
            w = [3 * a[0], 3 * a[1]]
        for columns in ([a], [a, b]):
            assert regularity._exact_coefficients(columns, w) == rref_way(columns, w)


def _gauge_problems(count=400, seed=26):
    """Seeded gauge LPs like the polytope's: some exact zeros, some rank deficient or infeasible."""
    rng = np.random.default_rng(seed)
    for trial in range(count):
        width, n = int(rng.integers(2, 7)), int(rng.integers(1, 12))
        vertices = rng.standard_normal((width, n))
        if trial % 3 == 0:
            vertices[rng.random((width, n)) < 0.3] = 0.0
        if trial % 5 == 0:
            vertices[-1] = vertices[0]
        w = vertices @ rng.standard_normal(n)
        if trial % 7 == 0:
            w = w + rng.standard_normal(width)
        yield vertices, w


def _linprog_gauge(vertices, w):
    from scipy.optimize import linprog

    n = vertices.shape[1]
    res = linprog(
        np.ones(2 * n),
        A_eq=np.hstack([vertices, -vertices]),
        b_eq=w,
        bounds=(0, None),
        method="highs",
        options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10},
    )
    return (float(res.fun), res.x[:n] - res.x[n:]) if res.status == 0 else (math.inf, None)


def _same_gauge(got, want):
    return got[0] == want[0] and (
        (got[1] is None and want[1] is None)
        or (got[1] is not None and want[1] is not None and got[1].tobytes() == want[1].tobytes())
    )


def test_gauge_lp_is_linprog_bit_for_bit():
    """The direct HiGHS call gives linprog's optimum and solution exactly, also where linprog fails."""
    if regularity._highs_core() is None:
        pytest.skip("this SciPy has no private HiGHS bindings: _gauge_lp is linprog itself")
    problems = list(_gauge_problems())
    results = [(regularity._gauge_lp(v, w), _linprog_gauge(v, w)) for v, w in problems]
    assert all(_same_gauge(got, want) for got, want in results)
    assert sum(want[1] is None for _, want in results) >= 10  # infeasible ones were compared too


def test_gauge_lp_without_direct_highs_uses_linprog(monkeypatch):
    monkeypatch.setattr(regularity, "_highs_core", lambda: None)
    for v, w in list(_gauge_problems(60)):
        assert _same_gauge(regularity._gauge_lp(v, w), _linprog_gauge(v, w))
    with pytest.raises(ValueError):  # linprog's own input check, not hidden by the direct path
        regularity._gauge_lp(np.array([[1.0, math.nan]]), np.array([1.0]))


def test_gauge_lp_leaves_non_finite_input_to_linprog():
    with pytest.raises(ValueError):
        regularity._gauge_lp(np.array([[1.0, math.inf]]), np.array([1.0]))


@settings(max_examples=25, deadline=None)
@given(sum_rule_masks(arity=3, max_extra=4))
def test_random_masks_lower_never_above_upper(mask):
    """On random exact masks: proven lower <= proven upper, and consistency with the sufficient
    norm test of subdiv.smoothness (certified C^k means alpha > k cannot be excluded)."""
    reg = regularity_bounds(mask, max_length=5, max_vertices=40)
    assert reg.lower_q <= reg.upper_q and reg.alpha_lower <= reg.alpha_upper
    cert = certify_smoothness(mask, 4)
    for k in range(cert.certified_k + 1):
        assert smoothness_decision(reg, k, mask.factor_power()) is not False


def test_bad_input_one_line_errors(capsys):
    with pytest.raises(SubdivError, match=r"residue sums are \[1/3, 1/3, 1/2\]"):
        regularity_bounds(Mask.from_coefficients("1/3 1/3 1/2"))
    with pytest.raises(SubdivError, match="k=5 is invalid"):
        difference_matrices(bspline(2), 5)
    with pytest.raises(SubdivError, match="max_length=0 is invalid"):
        regularity_bounds(bspline(2), max_length=0)
    assert main(["regularity", "--mask", "1/3 1/3 1/2"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "residue sums" in err


def test_cli_regularity(capsys):
    assert main(["regularity", "--family", "alshammari", "--param", "psi0=5/7"]) == 0
    out = capsys.readouterr().out
    assert "exact: 4 - log_3(1) = 4.0" in out and "JSR upper" in out
    assert (
        main(
            [
                "regularity",
                "--mask",
                "-1/16 0 9/16 1 9/16 0 -1/16",
                "--offset",
                "-3",
                "--arity",
                "2",
                "--json",
            ]
        )
        == 0
    )
    data = json.loads(capsys.readouterr().out)
    assert data["exact"] == "3 - log_2(2)" and data["product"] == [0] and data["closed"] is True


def test_exact_ranges_small_curve():
    """Curve machinery on 49 points: the C^3 ends of R_A are exactly 4/7 and 1, open, proven on both sides."""
    import yaml

    from subdiv.repro.regularity_curves import aggregate, claimed_ranges, exact_ranges, ranges_csv, run_chunk

    tables = yaml.safe_load((Path(__file__).resolve().parents[1] / "config" / "claims.yaml").read_text())[
        "tables"
    ]
    text = aggregate([run_chunk("alshammari", c, 25, 49) for c in range(2)])
    entries = exact_ranges("alshammari", text, claimed_ranges("alshammari", tables))
    c3 = [e for e in entries if e["k"] == 3]
    assert len(c3) == 1 and c3[0]["paper"]["range"] == ["4/7", "1"]
    lo, hi = c3[0]["lower"], c3[0]["upper"]
    assert (lo["exact"], hi["exact"]) == ("4/7", "1") and lo["kind"] == hi["kind"] == "proven end"
    assert not lo["closed"] and not hi["closed"] and lo["closed_form"] == "identity"
    assert F(lo["outside"]) == F(4, 7) < F(lo["inside"]) and F(hi["inside"]) < 1 == F(hi["outside"])
    assert ranges_csv(entries).count("\n") == len(entries) + 1
