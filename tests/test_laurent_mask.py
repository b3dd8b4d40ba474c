"""Laurent symbols and mask algebra (Pitolli Sect. 2): inverse operations and properties."""

from fractions import Fraction as F

import pytest
from hypothesis import given
from hypothesis import strategies as st

from subdiv import Mask, box, parse_mask, parse_rational
from subdiv.errors import MaskSyntaxError, NotDivisibleError, SubdivError, SumRuleError
from subdiv.families import bspline

from .conftest import laurent_polys, sum_rule_masks


@given(laurent_polys(), laurent_polys(max_len=4))
def test_divide_then_multiply_back(p, d):
    q, r = p.divmod_exact(d)
    assert q * d + r == p
    assert r.is_zero or len(r) < len(d)


@given(laurent_polys(), st.integers(2, 4), st.integers(0, 3))
def test_multiply_by_box_power_then_divide_exactly(p, m, k):
    mask = Mask(p * box(m) ** k, m)
    assert mask.factor_power() >= k
    assert mask.quotient_by_box(k) * box(m) ** k == mask.symbol


@given(sum_rule_masks())
def test_random_sum_rule_masks_pass_sum_rules(mask):
    assert mask.satisfies_sum_rules()
    assert mask.factor_power() >= 1
    assert sum(mask.coefficients) == 3


@given(sum_rule_masks(), st.integers(1, 3))
def test_difference_identity_2_11(mask, order):
    """Delta^l S_a lam = S_(a/sigma^l) Delta^l lam exactly (Pitolli (2.11), (4.3))."""
    from subdiv.limit import differences
    from subdiv.refine import Sequence, refine

    if mask.factor_power() < order:
        return
    lam = Sequence.from_values([F(v * v - 3 * v, 7) + (v % 3) for v in range(12)], start=-2)
    lhs = differences(refine(mask, lam, 1), order)
    rhs = refine(mask.difference_mask(order), differences(lam, order), 1)
    # compare on the common index range
    lo, hi = max(lhs.start, rhs.start), min(lhs.stop, rhs.stop)
    assert hi > lo
    assert list(lhs.values[lo - lhs.start : hi - lhs.start]) == list(
        rhs.values[lo - rhs.start : hi - rhs.start]
    )


def test_parse_rational_exact_decimal_and_errors():
    assert parse_rational("0.1") == F(1, 10)
    assert parse_rational(" -4/81 ") == F(-4, 81)
    for bad in ["1/0", "abc", "nan", "inf", "", "1//2", 0.5, None, True]:
        with pytest.raises(MaskSyntaxError):
            parse_rational(bad)


def test_empty_and_zero_masks_are_refused():
    with pytest.raises(MaskSyntaxError):
        parse_mask("")
    with pytest.raises(MaskSyntaxError):
        parse_mask("0 0 0")


def test_arity_below_two_is_refused():
    with pytest.raises(SubdivError, match="arity"):
        parse_mask("1 1", arity=1)


def test_sum_rule_error_names_the_residue_sums():
    mask = parse_mask("1 2 3")
    assert mask.residue_sums() == [1, 2, 3]
    with pytest.raises(SumRuleError, match=r"\[1, 2, 3\]"):
        mask.require_sum_rules()


def test_bell_shape_is_independent_of_support_start():
    b3 = bspline(3)
    for shift in (-7, -4, 0, 5):
        assert b3.shifted(shift).is_bell_shaped()


def test_bell_shape_rejects_plateau_even_length_and_negative():
    assert not parse_mask("1 1 1").is_bell_shaped()  # b_0, Pitolli Sect. 2
    assert not parse_mask("1 2 2 1").is_bell_shaped()
    assert not parse_mask("1 2 2 2 1").is_bell_shaped()
    assert not parse_mask("-1 2 5 2 -1").is_bell_shaped()
    assert parse_mask("1 2 5 2 1").is_bell_shaped()


def test_divided_difference_mask_not_divisible():
    with pytest.raises(NotDivisibleError):
        bspline(1).divided_difference_mask(3)


def test_divided_difference_of_bspline_is_lower_bspline_times_m():
    """3^l b_N / sigma^l = 3^l sigma^(N+1-l)/3^N = b_(N-l) (Pitolli (2.14), (2.16))."""
    for n in range(1, 6):
        for order in range(1, n + 1):
            assert bspline(n).divided_difference_mask(order) == bspline(n - order)


def test_interpolatory():
    assert parse_mask("-1/16 0 9/16 1 9/16 0 -1/16", arity=2, offset=-3).is_interpolatory()
    assert not bspline(3).is_interpolatory()
