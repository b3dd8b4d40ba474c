"""Smoothness certification and bounds (Alshammari Thms 2-4; Pitolli (2.13)), polynomials, shape."""

from fractions import Fraction as F

import pytest

from subdiv.errors import SubdivError
from subdiv.families import (
    a_gamma_n_symbol,
    a_tilde,
    a_tilde_2,
    a_tilde_4,
    alshammari_rules,
    bspline,
    deslauriers_dubuc,
    four_point_ternary,
)
from subdiv.mask import Mask
from subdiv.polynomials import generation_degree, limit_of_polynomial, reproduction_degree
from subdiv.shape import differences_keep_sign, shape_preservation_order
from subdiv.smoothness import (
    certified_interval,
    certify_smoothness,
    contractivity_interval_l1,
    iterated_symbol,
    power_norm,
    smoothness_upper_bound,
)


def test_iterated_symbol_is_composition_of_refinements():
    from subdiv.refine import refine

    mask = alshammari_rules(F(2, 7))
    twice = iterated_symbol(mask, 2)
    delta = [F(1)]
    assert list(refine(mask, delta, 2, boundary="full").values) == list(twice.coefficients)


@pytest.mark.parametrize("n", range(1, 7))
def test_bspline_smoothness_is_bracketed_exactly(n):
    cert = certify_smoothness(bspline(n))
    upper = smoothness_upper_bound(bspline(n))
    assert cert.certified_k == n - 1 == upper["upper_k"]


def test_pitolli_smoothness_claims():
    assert certify_smoothness(a_tilde_2()).certified_k == 2  # (5.1) C^2
    assert certify_smoothness(a_tilde_4()).certified_k == 4  # (5.2) C^4
    assert certify_smoothness(a_gamma_n_symbol(F(3, 128), 6)).certified_k == 5  # a_{gamma,6} C^5
    assert certify_smoothness(four_point_ternary(F(7, 81))).certified_k == 2  # (5.5) C^2


def test_deslauriers_dubuc_ternary_is_c1_not_c2():
    dd = deslauriers_dubuc(4, 3)
    assert certify_smoothness(dd).certified_k == 1
    assert smoothness_upper_bound(dd)["upper_k"] == 1


def test_l1_interval_matches_pointwise_test():
    lo, hi = contractivity_interval_l1(alshammari_rules, 2)
    for t in [lo - F(1, 100), lo + F(1, 100), (lo + hi) / 2, hi - F(1, 100), hi + F(1, 100)]:
        cert = certify_smoothness(alshammari_rules(t), max_L=1)
        assert (cert.certified_k >= 2) == (lo < t < hi)


def test_larger_l_extends_the_c1_range():
    """psi0 = -1/5 (Alshammari Fig. 4 'C^0') is outside the L=1 C^1 range but C^1 with L = 2."""
    cert = certify_smoothness(alshammari_rules(F(-1, 5)))
    assert cert.certified_k == 1 and cert.L == 2
    r = certified_interval(alshammari_rules, 1, -1, 0, max_L=3, grid=10, tol=F(1, 50))
    assert r[0] < F(-1, 14)


def test_power_norm_of_contractive_mask():
    c = Mask.from_coefficients("1/2 1/2", arity=2)
    assert power_norm(c, 3) == F(1, 8)


def test_certify_rejects_bad_max_L():
    with pytest.raises(SubdivError, match="max_L"):
        certify_smoothness(bspline(2), max_L=0)


def test_polynomial_degrees():
    assert generation_degree(bspline(3)) == 3 and reproduction_degree(bspline(3)) == 1
    assert reproduction_degree(deslauriers_dubuc(4, 3)) == 3
    assert reproduction_degree(alshammari_rules(F(3, 4))) == 1


def test_alshammari_theorem_1_constant_is_7psi_over_24_not_psi_over_81():
    """R_A^inf q^0 = q + C q'' for cubic q; exact C = 7 psi0/24 (the paper prints psi0/81)."""
    for psi in [F(1, 3), F(5, 7), F(1), F(-2, 9)]:
        mask = alshammari_rules(psi)
        f2 = limit_of_polynomial(mask, [0, 0, 1])
        f3 = limit_of_polynomial(mask, [0, 0, 0, 1])
        c = f2[0] / 2
        assert c == 7 * psi / 24 != psi / 81
        assert f3 == [0, 6 * c, 0, 1]


def test_shape_preservation_orders():
    assert shape_preservation_order(bspline(3)) == 4
    assert shape_preservation_order(a_tilde()) == 1
    assert shape_preservation_order(alshammari_rules(0)) == 0


def test_fig1_convexity_kept_by_b3_not_by_a_tilde():
    lam = [0, 5, 8, 9, 8, 5, 0]
    b3 = differences_keep_sign(bspline(3), lam, 2, 4)
    at = differences_keep_sign(a_tilde(), lam, 2, 4)
    assert b3["initial_sign"] == -1 and b3["kept"]
    assert at["initial_sign"] == -1 and not at["kept"] and at["first_violation"][0] == 1
