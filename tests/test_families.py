"""Named masks of both papers, computed exactly and cross-checked against independent constructions."""

from fractions import Fraction as F

import pytest

from subdiv.errors import SubdivError
from subdiv.families import (
    FAMILIES,
    a_gamma_n_coefficients,
    a_gamma_n_symbol,
    a_tilde,
    a_tilde_2,
    a_tilde_4,
    alshammari_b_mask_sect5,
    alshammari_rules,
    alshammari_symbol,
    binary_analogue_a_gamma,
    bspline,
    bspline_explicit_as_printed,
    bspline_explicit_corrected,
    deslauriers_dubuc,
    four_point_ternary,
    make_mask,
    pitolli_abc,
)

PSI_VALUES = [F(0), F(1), F(5, 7), F(2, 7), F(-1, 5), F(3, 2), F(-7, 3)]


def test_bspline_2_16_against_corrected_2_17_for_n_1_to_8():
    for n in range(1, 9):
        assert bspline(n) == bspline_explicit_corrected(n)


def test_2_17_as_printed_differs_from_2_16_for_every_n():
    """Pitolli (2.17) as printed has lower limit ceil((alpha+1)/2): it drops a term for even alpha."""
    for n in range(1, 9):
        printed = bspline_explicit_as_printed(n)
        assert printed != bspline(n)
        # b_(0,N) as printed is 0 instead of 3^-N
        assert printed.symbol.coefficient(0) == 0 and bspline(n).symbol.coefficient(0) == F(1, 3**n)


def test_b0_is_unique_sum_rule_mask_on_0_2():
    b0 = bspline(0)
    assert b0.coefficients == (1, 1, 1) and b0.satisfies_sum_rules() and not b0.is_bell_shaped()


@pytest.mark.parametrize("n", range(1, 8))
def test_bspline_bell_shaped_with_sum_rules(n):
    assert bspline(n).is_bell_shaped() and bspline(n).satisfies_sum_rules()


def test_pitolli_abc_members():
    assert pitolli_abc("1/27", "4/27", "10/27") == bspline(3)
    assert a_tilde().coefficient_strings() == [
        "1/8",
        "3/16",
        "3/8",
        "1/2",
        "5/8",
        "1/2",
        "3/8",
        "3/16",
        "1/8",
    ]


def test_pitolli_abc_sum_rules_symbolically_on_a_grid():
    for g in range(1, 6):
        for z in range(1, 6):
            for e in range(1, 6):
                assert pitolli_abc(F(g, 37), F(z, 23), F(e, 19)).satisfies_sum_rules()


def test_a_gamma_n_5_3_equals_5_4():
    for n in range(1, 8):
        for g in [F(0), F(1, 4), F(1, 2), F(3, 4), F(1), F(3, 2), F(3, 8), F(3, 128)]:
            assert a_gamma_n_coefficients(g, n) == a_gamma_n_symbol(g, n)


def test_b_n_is_a_1_n():
    for n in range(1, 8):
        assert a_gamma_n_symbol(1, n) == bspline(n)


def test_5_1_is_a_gamma_3_at_3_over_8():
    assert a_tilde_2() == a_gamma_n_symbol(F(3, 8), 3)


def test_5_2_is_not_exactly_a_gamma_6():
    a6 = a_gamma_n_symbol(F(3, 128), 6)
    assert a6 != a_tilde_4() and len(a6) == len(a_tilde_4())


def test_alshammari_rules_4_equal_symbol_8():
    for psi in PSI_VALUES:
        assert alshammari_rules(psi) == alshammari_symbol(psi)


def test_alshammari_psi0_zero_is_deslauriers_dubuc():
    assert alshammari_rules(0) == deslauriers_dubuc(4, 3)


def test_alshammari_is_pitolli_a_gamma_4_with_gamma_7psi_minus_4():
    for psi in PSI_VALUES:
        assert alshammari_rules(psi) == a_gamma_n_symbol(7 * psi - 4, 4).shifted(-5)


def test_alshammari_psi_one_is_not_the_cubic_bspline():
    ra1 = alshammari_rules(1)
    assert ra1 == alshammari_b_mask_sect5()
    assert ra1.centered() != bspline(3).centered()
    assert len(ra1) == 11 and len(bspline(3)) == 9


def test_deslauriers_dubuc_binary_four_point():
    assert deslauriers_dubuc(4, 2).coefficient_strings() == ["-1/16", "0", "9/16", "1", "9/16", "0", "-1/16"]


def test_four_point_5_5_interpolatory_symmetric():
    for mu in [F(0), F(7, 81), F(1, 11)]:
        m = four_point_ternary(mu)
        assert m.is_interpolatory() and m.is_symmetric() and m.satisfies_sum_rules()


def test_binary_analogue():
    m = binary_analogue_a_gamma(F(1, 4))
    assert m.arity == 2 and len(m) == 6 and m.satisfies_sum_rules()


# one admissible value of every family parameter (also the CLI tests of every named family; the
# hostile-input cases of test_cli_hostility are calibrated to their 10 CPU-s budget with these)
FAMILY_SAMPLES = {
    "gamma": "1/4",
    "zeta": "3/16",
    "eta": "3/8",
    "mu": "7/81",
    "psi0": "5/7",
    "N": 3,
    "arity": 3,
    "points": 4,
}


def test_registry_builds_every_family():
    for name, fam in FAMILIES.items():
        mask = fam(**{p: FAMILY_SAMPLES[p] for p in fam.params})
        assert len(mask) >= 1, name


def test_unknown_family_and_bad_params():
    with pytest.raises(SubdivError, match="unknown family"):
        make_mask("nope")
    with pytest.raises(SubdivError, match="missing"):
        make_mask("a_gamma_n", gamma="1/4")
    with pytest.raises(SubdivError):
        make_mask("bspline", N=-1)
