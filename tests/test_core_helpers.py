"""The core helpers that exist once: integer checks, common denominators, the
high-precision check, the difference operator, explicit memory budgets, one mask-properties
function shared by the CLI, the properties tables and the sweeps."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest

from subdiv import _arith, _exact
from subdiv.analysis import analyse, mask_properties
from subdiv.errors import ResourceError, SubdivError
from subdiv.families import FAMILIES, a_tilde, alshammari_rules, bspline, four_point_ternary
from subdiv.limit import basic_limit_function, differences, limit_values
from subdiv.limits import require_int
from subdiv.mask import Mask
from subdiv.rational import over_common_denominator
from subdiv.refine import (
    DEFAULT_MAX_POINTS,
    Sequence,
    is_high_precision,
    refine,
    refine_polygon,
    set_memory_budget,
)
from subdiv.smoothness import certify_smoothness, smoothness_upper_bound, upper_k


@pytest.mark.parametrize("value", [True, 1.0, "3", None, Fraction(3)])
def test_require_int_refuses_non_integers(value):
    with pytest.raises(SubdivError, match="is invalid: it must be an integer"):
        require_int(value, "steps", minimum=0)


def test_require_int_domain_and_limit():
    assert require_int(np.int64(4), "steps", minimum=0) == 4 and type(require_int(np.int64(4), "n")) is int
    with pytest.raises(SubdivError, match=r"max_L=0 is invalid: it must be an integer in 1\.\.16"):
        require_int(0, "max_L", minimum=1, maximum=16)
    with pytest.raises(ResourceError, match="N=100,000 is over the limit of 40"):
        require_int(100_000, "N", minimum=0, limit=40)
    with pytest.raises(SubdivError, match="arity 1 is invalid"):
        Mask.from_coefficients("1 1", arity=1)
    with pytest.raises(SubdivError, match="steps=-1"):
        refine(bspline(1), [1, 2, 3], steps=-1)


def test_one_common_denominator():
    mask = Mask.from_coefficients("1/6 2/3 1/6 0 -1/4")
    ints, den = over_common_denominator(mask.coefficients)
    assert (ints, den) == mask.integer_form == ([2, 8, 2, 0, -3], 12)
    assert mask.integer_form is mask.integer_form  # computed once
    assert [Fraction(v, den) for v in ints] == list(mask.coefficients)


def test_factor_power_and_exact_invariants_cached_on_the_mask():
    mask = bspline(4)
    assert mask.factor_power() == 5
    assert "chain" in mask._exact_cache and mask == bspline(4)  # the cache is not part of equality
    assert hash(mask) == hash(bspline(4))


def test_is_high_precision():
    assert is_high_precision(mpmath.mpf(1)) and is_high_precision(mpmath.mpc(1, 2))
    assert not any(is_high_precision(v) for v in (1, 1.0, Fraction(1, 3), np.float64(1), "1"))
    with mpmath.workdps(40):
        out = refine(bspline(1), Sequence(np.array([mpmath.mpf(1), mpmath.mpf(2)], dtype=object)), 1)
        assert all(is_high_precision(v) for v in out.values)


def test_backward_differences_one_operator():
    values = [Fraction(v) for v in (0, 1, 4, 9, 16)]
    assert _exact.backward_differences(values, 2) == [2, 2, 2]
    assert _exact.backward_differences(np.array([0, 1, 4, 9, 16]), 2).tolist() == [2, 2, 2]
    d = differences(Sequence.from_values(values, start=-2), 2)
    assert d.start == 0 and list(d.values) == [2, 2, 2]
    with pytest.raises(SubdivError, match="too few values"):
        _exact.backward_differences([1, 2], 2)


def test_nonzero_span():
    assert _arith.nonzero_span([0, 0, 3, 0, 1, 0]) == (2, 5)
    assert _arith.nonzero_span([]) == (0, 0) == _arith.nonzero_span([0, 0, 0])


def test_max_points_is_explicit_and_set_memory_budget_is_a_deprecated_no_op():
    mask = bspline(2)
    with pytest.raises(ResourceError, match="over the budget of 100"):
        refine(mask, [0, 1, 2, 3], steps=3, max_points=100)
    with pytest.raises(ResourceError, match="max_points"):
        refine_polygon(mask, [[0, 0], [1, 0], [1, 1], [0, 1]], 3, closed=True, max_points=100)
    with pytest.raises(ResourceError):
        limit_values(mask, [0, 1, 2, 3, 4], level=4, max_points=100)
    with pytest.raises(ResourceError):
        basic_limit_function(mask, 5, max_points=100)
    with pytest.warns(DeprecationWarning, match="no effect"):
        set_memory_budget(10)
    assert len(refine(mask, [0, 1, 2, 3], steps=3)) > 10  # no process-wide budget left behind
    assert DEFAULT_MAX_POINTS == 200_000_000
    with pytest.raises(SubdivError, match="max_points=0 is invalid"):
        set_memory_budget(0)


def test_alshammari_support_at_4_7():
    assert alshammari_rules("4/7").support == (-4, 4)
    assert alshammari_rules("4/7") == bspline(3).shifted(-4)
    assert all(alshammari_rules(p).support == (-5, 5) for p in ("0", "1/2", "5/7", "1"))


MASKS = [
    bspline(0),
    bspline(3),
    a_tilde(),
    four_point_ternary(Fraction(7, 81)),
    alshammari_rules(0),
    Mask.from_coefficients("1/27 3/27 7/27 10/27 13/27 13/27 13/27 10/27 7/27 3/27", offset=-5),
]


@pytest.mark.parametrize("mask", MASKS, ids=lambda m: str(len(m)))
def test_mask_properties_is_what_the_three_callers_compute(mask):
    props = mask_properties(mask, max_L=6, spectral_length=4)
    report = analyse(mask, max_L=6)
    assert report["factor_power"] == props.factor_power == mask.factor_power()
    assert report["satisfies_sum_rules"] == props.sum_rules == mask.satisfies_sum_rules()
    assert report["smoothness"] == props.certificate.as_dict() == certify_smoothness(mask, 6).as_dict()
    assert report["polynomial_reproduction_degree"] == props.reproduction_degree
    assert report["shape_preservation_order"] == props.shape_order
    if mask.satisfies_sum_rules():
        assert props.upper_bound == smoothness_upper_bound(mask, 4)
        assert report["smoothness_upper_bound"]["upper_k"] == props.upper_k
    else:
        assert props.upper_bound is None and props.upper_k == -1 and props.reproduction_degree == -1
    # the sweeps' product length 3: the decision alone, as smoothness.upper_k
    assert mask_properties(mask, spectral_length=3).upper_k == upper_k(mask, 3)


def test_properties_table_and_sweep_rows_come_from_mask_properties():
    from subdiv.repro.common import PROPERTY_COLUMNS, properties_rows
    from subdiv.repro.sweeps import analyse_point

    masks = {"b3": bspline(3), "broken": MASKS[-1]}
    rows = {r[0]: dict(zip(PROPERTY_COLUMNS, r)) for r in properties_rows(list(masks), masks, {}, 6)}
    assert rows["broken"]["not $C^{k+1}$ proof"] == "sum rules fail" and rows["broken"]["upper $k$"] == -1
    assert rows["b3"]["upper $k$"] == mask_properties(bspline(3), spectral_length=4).upper_k == 2
    # the core's plain-text reason (the CLI's) as TeX, the same number
    reason = mask_properties(bspline(3), spectral_length=4).upper_bound["reason"]
    assert reason == "spectral radius bound 1 >= 1 for m^3 a/(1+z+...)^4"
    assert rows["b3"]["not $C^{k+1}$ proof"] == r"spectral radius bound $1 \ge 1$ for $m^3 a/(1+z+\dots)^4$"
    row = analyse_point(
        "bspline",
        {"N": 3},
        ["sum_rules", "factor_power", "smoothness", "upper_bound", "shape_order", "reproduction_degree"],
        {},
        4,
    )
    props = mask_properties(FAMILIES["bspline"](N=3), max_L=4, spectral_length=3)
    assert row == {
        "sum_rules": True,
        "factor_power": props.factor_power,
        "upper_k": props.upper_k,
        "shape_order": props.shape_order,
        "reproduction_degree": props.reproduction_degree,
        "certified_k": props.certificate.certified_k,
        "L": props.certificate.L,
    }
