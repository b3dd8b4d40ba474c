"""The adaptive supremum of |limit - g| (subdiv.supremum; Alshammari Table 2 as the application).

Known answers: a cubic reproduced exactly (error 0), B-spline limits (piecewise polynomials, whose
error is found independently by calculus on each knot interval), and a maximum strictly between
grid points; plus the properties the Table 2 issue asks for: the lower end never decreases, the
reported digits survive a further level, and a fixed-grid maximum never exceeds the upper end.
"""

from fractions import Fraction as F

import mpmath
import pytest

from subdiv.errors import SubdivError
from subdiv.families import alshammari_rules, bspline
from subdiv.polynomials import limit_of_polynomial
from subdiv.repro.table2 import error_g1, error_g2, table2_errors
from subdiv.supremum import lebesgue_bound, max_limit_error, power_function, shared_digits, x4_cos


def test_cubic_reproduced_by_the_four_point_scheme_has_zero_error():
    # R_A(0) is the interpolatory 4-point scheme R_D, which reproduces cubics (Alshammari Sect. 3)
    res = max_limit_error(alshammari_rules(0), power_function(3), F(1, 3), (F(0), F(1, 3)), max_levels=8)
    assert res.lower == 0  # every exactly computed value is exact
    assert res.status == "proven" and res.upper < F(1, 10**50)
    assert res.describe().startswith("proven to be at most")


def test_cubic_bspline_error_of_a_quadratic_is_the_constant_from_exact_polynomial_limits():
    # f = S^inf(x^2 samples) is exactly x^2 + c; c from subdiv.polynomials (an independent exact path)
    mask = bspline(3)
    coeffs = limit_of_polynomial(mask, [0, 0, 1])  # f(x) for data n^2, coefficients low to high
    tau = mask.moment_centre()  # data n^2 sit at x = n - tau: f - g = f(tau)
    constant = sum(c * tau**k for k, c in enumerate(coeffs))
    res = max_limit_error(mask, power_function(2), F(1), (F(0), F(4)))
    assert res.status == "proven"
    assert res.lower <= abs(constant) <= res.upper
    assert res.upper - res.lower < F(1, 10**20) * abs(constant)


def _quadratic_bspline_cubic_error_by_calculus(x_hi: int) -> mpmath.mpf:
    """sup_[0, x_hi] |sum_n n^3 B(t - n) - (t - 3/2)^3|, B the cardinal quadratic B-spline, t = x + 3/2."""

    def piece(u, k):  # B on [k, k+1], u in [0, 1]
        return [u**2 / 2, (-2 * (u + 1) ** 2 + 6 * (u + 1) - 3) / 2, (1 - u) ** 2 / 2][k]

    best = mpmath.mpf(0)
    t_lo, t_hi = mpmath.mpf(3) / 2, mpmath.mpf(3) / 2 + x_hi
    for k in range(0, x_hi + 3):
        # on t in [k, k+1]: f(t) = sum_(n=k-2..k) n^3 B(t - n), with t - n in [k - n, k - n + 1]
        def err(t, k=k):
            u = t - k
            return (
                sum(mpmath.mpf(n) ** 3 * piece(u, k - n) for n in range(k - 2, k + 1))
                - (t - mpmath.mpf(3) / 2) ** 3
            )

        a, b = max(mpmath.mpf(k), t_lo), min(mpmath.mpf(k + 1), t_hi)
        if a >= b:
            continue
        # err is a cubic on the piece: its extrema are at the ends or at roots of err'
        cands = [a, b]
        xs = [a + (b - a) * s / 4 for s in (0, 2, 4)]
        d = [mpmath.diff(err, x) for x in xs]
        # err' is a quadratic: fit it through three points, take its real roots in [a, b]
        qa, qb, qc = mpmath.lu_solve(mpmath.matrix([[x**2, x, 1] for x in xs]), mpmath.matrix(d))
        disc = qb**2 - 4 * qa * qc
        if qa != 0 and disc >= 0:
            for r in ((-qb + mpmath.sqrt(disc)) / (2 * qa), (-qb - mpmath.sqrt(disc)) / (2 * qa)):
                if a <= r <= b:
                    cands.append(r)
        best = max(best, max(abs(err(c)) for c in cands))
    return best


def test_quadratic_bspline_of_cubic_data_matches_calculus_on_each_knot_interval(mp_precision):
    mp_precision(40)
    expected = _quadratic_bspline_cubic_error_by_calculus(3)
    res = max_limit_error(bspline(2), power_function(3), F(1), (F(0), F(3)), digits=6)
    lo, hi = (mpmath.mpf(v.numerator) / v.denominator for v in (res.lower, res.upper))
    assert res.status == "proven"
    assert lo <= expected <= hi * (1 + mpmath.mpf(10) ** -30)
    assert hi - lo <= mpmath.mpf(10) ** -5 * expected


def test_maximum_strictly_between_grid_points_is_approached_from_below():
    # piecewise-linear interpolation (hat function, b_1) of x^2 on [0, 1]: max 1/4 at x = 1/2,
    # which is no ternary point; b_1 is only C^0, so no upper end: the result is "converged"
    res = max_limit_error(bspline(1), power_function(2), F(1), (F(0), F(1)), digits=3, max_levels=14)
    assert res.upper is None and res.status == "converged"
    assert F(1, 4) - F(1, 10**4) < res.lower < F(1, 4)
    assert res.argmax != F(1, 2) and abs(res.argmax - F(1, 2)) < F(1, 100)


def test_lower_end_never_decreases_and_digits_survive_one_more_level():
    mask, h = alshammari_rules(F(1, 81)), F(1, 30)
    res = max_limit_error(mask, x4_cos(), h, (F(0), F(1, 10)))
    lowers = [entry[1] for entry in res.history]
    assert lowers == sorted(lowers)
    more = max_limit_error(
        mask, x4_cos(), h, (F(0), F(1, 10)), max_levels=res.levels + 1, digits=res.digits + 1
    )
    assert more.lower >= res.lower
    assert shared_digits(res.lower, more.lower) >= res.digits
    if more.upper is not None and res.upper is not None:
        assert more.upper <= res.upper or more.upper - res.upper < F(1, 10**20)


@pytest.mark.parametrize("grid_h", [F(1, 9), F(1, 90)])
def test_fixed_grid_maximum_lies_between_the_proven_ends(grid_h, mp_precision):
    mp_precision(40)
    mask = alshammari_rules(F(1, 9**2))
    res1 = max_limit_error(mask, power_function(4), grid_h, (F(0), F(1, 10)))
    grid = error_g1(mask, grid_h, 3)
    assert grid <= res1.upper
    res2 = max_limit_error(mask, x4_cos(), grid_h, (F(0), F(1, 10)))
    grid2 = error_g2(mask, grid_h, 3, 40)
    assert mpmath.mpf(res2.upper.numerator) / res2.upper.denominator >= grid2 * (1 - mpmath.mpf(10) ** -30)


def test_lebesgue_bound_is_at_least_the_sum_at_the_nodes():
    from subdiv.smoothness import power_norm

    for psi in (F(0), F(1, 9), F(5, 7)):
        mask = alshammari_rules(psi)
        bound = lebesgue_bound(mask)
        assert bound >= power_norm(mask, 4)  # the sum of |phi(. - n)| at level-4 nodes is <= Lambda
    with pytest.raises(SubdivError, match="not contractive"):
        lebesgue_bound(alshammari_rules(F(-10)))


def test_bad_arguments_are_refused_in_one_line():
    with pytest.raises(SubdivError, match="h = 0"):
        max_limit_error(bspline(3), power_function(2), F(0), (F(0), F(1)))
    with pytest.raises(SubdivError, match="empty"):
        max_limit_error(bspline(3), power_function(2), F(1), (F(1), F(0)))
    with pytest.raises(SubdivError, match="digits"):
        max_limit_error(bspline(3), power_function(2), F(1), (F(0), F(1)), digits=0)


def test_table2_rows_carry_bounds_status_and_argmax():
    variant = {"name": "eq5_absolute", "psi_rule": "eq5", "tau": "1", "grid": "absolute"}
    (row,) = table2_errors(variant, i0_values=[2], dps=40, report_digits=4)
    for g in ("g1", "g2"):
        lo, up = mpmath.mpf(row[f"{g}_lower"]), mpmath.mpf(row[f"{g}_upper"])
        assert lo <= up and row[f"{g}_status"] in ("proven", "converged")
        assert 0 <= F(row[f"{g}_argmax"]) <= F(1, 10)
        assert mpmath.nstr(lo, 3) == mpmath.nstr(mpmath.mpf(row[g]), 3)


@pytest.mark.parametrize("func", [power_function(4), x4_cos()], ids=["x^4", "x^4 cos x"])
@pytest.mark.parametrize("psi, h", [(F(1, 9), F(1, 3)), (F(1, 9**3), F(1, 270)), (F(0), F(1, 90))])
def test_shortcut_enclosures_hold_for_every_cell(monkeypatch, func, psi, h):
    # the search decides most cells from enclosures of their bound (cheap >= bound >= floor, and
    # close, between the bound and cheap, much closer to the bound: it also orders the cells of the
    # running maximum); check them against the full bound on every cell of a run
    from flint import fmpq

    import subdiv.supremum as sup

    checked = []
    evaluate = sup._Search.evaluate

    def checking(self, level, cells):
        leaves = evaluate(self, level, cells)
        for leaf in leaves:
            b = leaf.bound
            exact = sup._Search.full_bound(self, b) - self.data_err_q
            assert b.floor().lower() <= exact <= b.cheap
            assert exact <= b.close() <= b.cheap * (1 + fmpq(1, 10**6))
            checked.append(exact)
        return leaves

    monkeypatch.setattr(sup._Search, "evaluate", checking)
    res = max_limit_error(
        alshammari_rules(psi), func, h, (F(0), F(1, 10)), digits=4, prec=230, margin=F(1, 4)
    )
    assert res.status == "proven" and len(checked) == res.cells and all(isinstance(v, fmpq) for v in checked)
