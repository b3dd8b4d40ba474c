"""Refinement (float, exact, mpmath) and exact limit values (Pitolli (2.2), (2.6), (2.7), (2.13))."""

from fractions import Fraction as F

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from subdiv import Mask
from subdiv.derivative import limit_derivative
from subdiv.errors import ResourceError, SubdivError, SumRuleError
from subdiv.families import alshammari_rules, bspline, deslauriers_dubuc, four_point_ternary
from subdiv.limit import (
    basic_limit_at_integers,
    basic_limit_function,
    differences,
    limit_values,
    support_of_basic_limit_function,
)
from subdiv.refine import Sequence, as_mpf, refine, refine_polygon

from .conftest import sum_rule_masks


def naive_refine(mask, values, start):
    """Direct evaluation of (2.2) on the full convolution, point by point (independent)."""
    m, o = mask.arity, mask.offset
    out = {}
    for beta, lam in enumerate(values, start=start):
        for k, a in enumerate(mask.coefficients):
            alpha = m * beta + o + k
            out[alpha] = out.get(alpha, 0) + a * lam
    lo = min(out)
    return [out.get(i, 0) for i in range(lo, max(out) + 1)], lo


@given(
    sum_rule_masks(),
    st.lists(st.fractions(-5, 5, max_denominator=9), min_size=1, max_size=9),
    st.integers(-3, 3),
)
def test_full_refinement_matches_naive_definition(mask, values, start):
    ref = refine(mask, Sequence.from_values(values, start), 1, boundary="full")
    naive, lo = naive_refine(mask, values, start)
    assert ref.start == lo and list(ref.values) == naive


@given(sum_rule_masks(), st.integers(4, 12))
def test_determined_points_do_not_depend_on_the_extension(mask, n):
    values = [F(i * i % 7, 3) for i in range(n)]
    try:
        det = refine(mask, Sequence.from_values(values), 1)
    except SubdivError:
        return
    for pad in ([F(100)], [F(-3), F(8)]):
        wider = Sequence.from_values(pad + values + pad, -len(pad))
        full = refine(mask, wider, 1, boundary="full")
        got = full.values[det.start - full.start : det.stop - full.start]
        assert list(got) == list(det.values)


@given(sum_rule_masks(), st.integers(0, 3))
def test_float_path_matches_exact_path(mask, steps):
    """Float64 refinement agrees with exact refinement to a relative 1e-12 of the data scale."""
    values = [F((7 * i) % 11 - 5, 3) for i in range(10)]
    try:
        exact = refine(mask, Sequence.from_values(values), steps, boundary="full")
    except SubdivError:
        return
    flt = refine(mask, Sequence.from_values([float(v) for v in values]), steps, boundary="full")
    assert flt.start == exact.start and flt.values.dtype == np.float64
    growth = float(mask.scheme_norm()) ** steps * 5
    assert np.allclose(flt.values, [float(v) for v in exact.values], rtol=0, atol=1e-12 * max(growth, 1))


def test_mpmath_path_matches_exact_path(mp_precision):
    mp_precision(60)
    mask = alshammari_rules(F(3, 7))
    data = [F(i**3, 5) for i in range(8)]
    exact = refine(mask, data, 2)
    high = refine(mask, Sequence(as_mpf(data), 0), 2)
    assert exact.start == high.start
    for e, h in zip(exact.values, high.values):
        assert abs(mpmath.mpf(e.numerator) / e.denominator - h) < mpmath.mpf(10) ** -55


def test_polygon_open_and_closed():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    closed = refine_polygon(bspline(3), square, 3, closed=True)
    assert closed.values.shape == (4 * 27, 2)
    # closed refinement is the periodic one: compare with refining 3 copies and taking the middle
    tiled = refine(bspline(3), Sequence(np.concatenate([square] * 5), -8), 3, boundary="full")
    mid = tiled.values[0 - tiled.start : 108 - tiled.start]
    assert np.allclose(mid, closed.values)
    opened = refine_polygon(bspline(3), square, 1)
    assert opened.values.shape[1] == 2


def test_periodic_refinement_preserves_centroid_for_sum_rule_mask():
    pts = np.array([[np.cos(t), np.sin(t)] for t in np.linspace(0, 2 * np.pi, 7, endpoint=False)])
    out = refine_polygon(alshammari_rules(F(5, 7)), pts, 2, closed=True)
    assert np.allclose(out.values.mean(axis=0), pts.mean(axis=0))


def test_refine_rejects_bad_steps_and_budget():
    with pytest.raises(SubdivError, match="steps"):
        refine(bspline(2), [1.0, 2.0, 3.0], -1)
    with pytest.raises(ResourceError, match="would produce"):
        refine(bspline(2), np.zeros(1000), 30)
    with pytest.raises(SubdivError, match="too few"):
        refine(alshammari_rules(0), [1.0], 1)


def test_basic_limit_at_integers_is_fixed_point_and_sums_to_one():
    for mask in [
        bspline(2),
        bspline(5),
        alshammari_rules(F(4, 7)),
        four_point_ternary(F(1, 11)),
        a := deslauriers_dubuc(4, 2),
    ]:
        phi = basic_limit_at_integers(mask)
        assert sum(phi.values) == 1
        values = dict(zip(phi.indices().tolist(), phi.values))
        # refinement equation (2.6) at the integers: phi(i) = sum_j a_(m i - j) phi(j)
        for i in range(phi.start - 3, phi.stop + 3):
            rhs = sum((mask.symbol.coefficient(mask.arity * i - j) * v for j, v in values.items()), F(0))
            assert rhs == values.get(i, 0)
    assert a.is_interpolatory()


def test_interpolatory_schemes_have_delta_at_integers():
    for mask in [alshammari_rules(0), four_point_ternary(F(7, 81)), deslauriers_dubuc(4, 2)]:
        phi = basic_limit_at_integers(mask)
        assert list(phi.values) == [1] and phi.start == 0


def test_basic_limit_function_support_of_alshammari():
    lo, hi = support_of_basic_limit_function(alshammari_rules(F(3, 7)))
    assert (lo, hi) == (F(-5, 2), F(5, 2))
    phi = basic_limit_function(alshammari_rules(F(3, 7)), 3)
    pts = phi.points(3)
    assert pts[0] > lo and pts[-1] < hi


def test_limit_of_quadratic_bspline_is_exact_spline_value():
    """phi_(b_2)(x) at 1/3-points: the quadratic B-spline on [0, 3], phi(1/3) = 1/18."""
    phi = basic_limit_function(bspline(2), 1)
    assert phi.start == 1 and phi.values[0] == F(1, 18)
    assert phi.values[list(phi.indices()).index(3)] == F(1, 2)


def test_derivative_of_bspline_limit_matches_exact_polynomial():
    data = [F(j) ** 2 for j in range(-6, 7)]
    d1 = limit_derivative(bspline(3), Sequence.from_values(data, -6), 1, level=1)
    # limit of j^2 samples under b_3 is (x-2)^2 + 1/3; derivative 2(x-2)
    for x, v in zip(d1.points(1), d1.values):
        assert v == 2 * (x - 2)


def test_derivative_requires_smoothness():
    with pytest.raises(SumRuleError):
        limit_derivative(bspline(1), [F(1), F(2), F(3), F(4)], 2)
    with pytest.raises(SubdivError, match="not certified"):
        limit_derivative(bspline(1), [F(1), F(2), F(3), F(4)], 1)  # hat function: not C^1


def test_differences():
    d = differences(Sequence.from_values([F(1), F(4), F(9), F(16)]), 1)
    assert list(d.values) == [3, 5, 7] and d.start == 1


def test_periodic_limit_equals_long_open_limit():
    pts = [F(v) for v in [0, 3, 1, 4, 1, 5, 9]]
    mask = alshammari_rules(F(5, 7))
    closed = limit_values(mask, Sequence.from_values(pts), 2, boundary="periodic")
    wide = limit_values(mask, Sequence.from_values(pts * 5, -14), 2)
    got = [wide.values[i - wide.start] for i in range(0, 63)]
    assert closed.start == 0 and list(closed.values) == got


@given(sum_rule_masks(), st.integers(0, 2**32 - 1))
def test_compiled_kernel_matches_numpy_path_on_large_data(mask, seed):
    """The single-pass kernel (numba, when installed) agrees with the numpy polyphase path."""
    from subdiv import _kernels
    from subdiv.refine import _full_step, _full_step_numpy

    x = np.random.default_rng(seed).standard_normal(_kernels.MIN_POINTS + 17)
    coeffs = [float(c) for c in mask.coefficients]
    fast, ref = _full_step(x, coeffs, 3), _full_step_numpy(x, coeffs, 3)
    assert fast.shape == ref.shape
    scale = sum(abs(c) for c in coeffs) * np.max(np.abs(x))
    assert np.max(np.abs(fast - ref)) <= 1e-14 * scale


def test_large_float_refinement_matches_exact():
    mask = alshammari_rules(F(5, 7))
    ints = [(7 * i * i) % 13 - 6 for i in range(5000)]
    exact = refine(mask, Sequence.from_values([F(v) for v in ints]), 1)
    flt = refine(mask, Sequence.from_values(np.array(ints, dtype=np.float64)), 1)
    assert flt.start == exact.start
    assert np.max(np.abs(flt.values - np.array([float(v) for v in exact.values]))) < 1e-12


@pytest.mark.parametrize("n", [1, 2, 5, 3000])
@pytest.mark.parametrize("width", [None, 2, 3])
def test_kernel_threads_and_polygons_give_identical_values(n, width):
    """Any thread count gives the same bits; an (n, d) polygon in one pass equals its columns."""
    from subdiv import _kernels

    if _kernels.full_step_float is None:
        pytest.skip("numba not installed")
    rng = np.random.default_rng(n)
    x = rng.standard_normal(n if width is None else (n, width))
    for mask in (
        alshammari_rules(F(5, 7)),
        bspline(3),
        bspline(1),
        Mask.from_coefficients("1/2 1 1/2", arity=2),
    ):
        coeffs = [float(c) for c in mask.coefficients]
        one = _kernels.full_step_float(x, coeffs, mask.arity, threads=1)
        assert np.array_equal(one, _kernels.full_step_float(x, coeffs, mask.arity, threads=3))
        if width is not None:
            cols = np.stack(
                [
                    _kernels.full_step_float(np.ascontiguousarray(x[:, k]), coeffs, mask.arity, threads=1)
                    for k in range(width)
                ],
                axis=1,
            )
            assert np.array_equal(one, cols)
        from subdiv.refine import _full_step_numpy

        ref = _full_step_numpy(x, coeffs, mask.arity)
        assert one.shape == ref.shape
        assert np.max(np.abs(one - ref)) <= 1e-14 * sum(abs(c) for c in coeffs) * np.max(np.abs(x))


def test_exact_refinement_does_not_import_numba():
    import subprocess
    import sys

    code = (
        "import sys; from subdiv.families import bspline; from subdiv.refine import refine; "
        "from subdiv.limit import limit_values; refine(bspline(3), [0, 1, 4, 9, 16], 2); "
        "limit_values(bspline(3), [0, 1, 4, 9, 16, 25], 1); print('numba' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
