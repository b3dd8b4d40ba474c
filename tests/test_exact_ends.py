"""Exact ends of the C^k ranges (subdiv.exact_ends, subdiv.repro.regularity_curves.exact_ranges).

Every end is recomputed independently: the closed form (the three-tap difference mask
d_K = (c_0, c_1, c_2) of R_A (Alshammari Theorem 4) and a_{gamma,N} (Pitolli Sect. 5) gives
JSR = max |c_i|) against the exact JSR bounds at rational points on both sides; a planted wrong
end must fail.
"""

from fractions import Fraction as F

import pytest
from flint import fmpq_poly

from subdiv.exact_ends import AlgebraicNumber, decide, real_roots, solve_end
from subdiv.families import a_gamma_n_symbol, alshammari_rules
from subdiv.repro.regularity_curves import (
    CURVES,
    add_points,
    aggregate,
    exact_ranges,
    run_chunk,
    scan_interval,
    special_points,
)

# C^k of R_A iff max(|7 psi0 - 4|, |11 - 14 psi0|) < 3^(4-k): hand-derived ends (Alshammari Theorem 4 family)
RA_ENDS = {0: (F(-5), F(46, 7)), 1: (F(-8, 7), F(19, 7)), 2: (F(1, 7), F(10, 7)), 3: (F(4, 7), F(1))}


def _ra_alpha_gt(psi, k):
    return max(abs(7 * psi - 4), abs(11 - 14 * psi)) < 3 ** (4 - k)


@pytest.fixture(scope="module")
def ra_entries():
    text = aggregate([run_chunk("alshammari", c, 60, 120) for c in range(2)])
    return exact_ranges("alshammari", text)


def _both_sides(build, k, end, inward, step=F(1, 10**9)):
    return decide(build, end + inward * step, k)[0], decide(build, end - inward * step, k)[0]


def test_ra_ends_are_exact_and_proven(ra_entries):
    for e in ra_entries:
        lo, hi = RA_ENDS[e["k"]]
        assert (F(e["lower"]["exact"]), F(e["upper"]["exact"])) == (lo, hi)
        for end, inward in ((lo, 1), (hi, -1)):
            assert _ra_alpha_gt(end + inward * F(1, 10**9), e["k"]) and not _ra_alpha_gt(end, e["k"])
            assert _both_sides(alshammari_rules, e["k"], end, inward) == (True, False)
            assert decide(alshammari_rules, end, e["k"])[0] is False  # open: alpha = k at the end
        for side in ("lower", "upper"):
            end = e[side]
            assert end["kind"] == "proven end" and end["form"] == "rational" and not end["closed"]
            assert decide(alshammari_rules, F(end["inside"]), e["k"])[0] is True
            assert decide(alshammari_rules, F(end["outside"]), e["k"])[0] is False


def test_c0_range_of_ra_is_not_the_scan(ra_entries):
    c0 = next(e for e in ra_entries if e["k"] == 0)
    scan = [F(v) for v in c0["scan"]]
    assert scan != [F(-2), F(4)] and scan_interval("alshammari") == (F(-5), F(7))
    assert (F(c0["lower"]["exact"]), F(c0["upper"]["exact"])) != tuple(scan)
    assert scan[0] <= F(-5) and F(46, 7) < scan[1]


def test_planted_wrong_end_fails():
    """1 + 10^-6 as the C^3 end of R_A: excluded just inside it, so the side proofs reject it."""
    wrong = F(1) + F(1, 10**6)
    assert _both_sides(alshammari_rules, 3, wrong, -1, F(1, 10**8)) != (True, False)
    assert _both_sides(alshammari_rules, 3, F(1), -1) == (True, False)


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
def test_a_gamma_n_domain_ends(n):
    """Pitolli Sect. 5: C^(N-1) on (0, 3/2] -- 0 is a domain end where alpha = N - 1 (open)."""
    build = lambda g: a_gamma_n_symbol(g, n)  # noqa: E731
    text = aggregate([run_chunk(f"a_gamma_n_N{n}", 0, 25, 25)])
    entries = exact_ranges(f"a_gamma_n_N{n}", text)
    assert all(e[s]["kind"] == "domain end" for e in entries for s in ("lower", "upper"))
    top = next(e for e in entries if e["k"] == n - 1)
    assert top["lower"]["exact"] == "0" and not top["lower"]["closed"] and top["upper"]["closed"]
    assert decide(build, F(0), n - 1)[0] is False and decide(build, F(1, 10**12), n - 1)[0] is True
    assert all(e["lower"]["closed"] for e in entries if e["k"] < n - 1)


def test_special_points_on_grid():
    """gamma = 1 (B-spline, Pitolli Sect. 5) and psi0 = 5/7 (alpha = 4) become grid points."""
    text = aggregate([run_chunk("alshammari", 0, 40, 40)])
    entries = exact_ranges("alshammari", text)
    sp = special_points("alshammari", text, entries)
    assert {F(5, 7), F(1), F(4, 7)} <= set(sp)
    merged = add_points("alshammari", text, sp)
    row = next(r for r in merged.splitlines()[1:] if r.split(",")[1] == "5/7")
    assert "4 - log_3(1)" in row
    text = aggregate([run_chunk("a_gamma_n_N3", 0, 7, 7)])
    assert F(1) in special_points("a_gamma_n_N3", text, exact_ranges("a_gamma_n_N3", text))


def test_algebraic_root_isolation():
    r = real_roots(fmpq_poly([-2, 0, 1]), F(0), F(2))
    assert len(r) == 1 and r[0].rational is None and r[0].decimal() == "1.41421356237310"
    n = r[0].narrowed(F(1, 10**20))
    assert n.lo**2 < 2 < n.hi**2 and n.hi - n.lo <= F(1, 10**20)
    assert AlgebraicNumber(fmpq_poly([-5, 7]), F(5, 7), F(5, 7)).decimal() == "0.714285714285714"


def test_four_point_end_from_a_product():
    """The 4-point scheme (5.5) (2 x 2 matrices): its C^2 end 1/15 solves det(T_1(mu) - I) = 0."""
    from subdiv.families import four_point_ternary

    e = solve_end(four_point_ternary, 2, F(1, 10), F(1, 20))
    assert e["end"].rational == F(1, 15) and e["closed_form"] == "sides" and e["word"] == (1,)


def test_deterministic():
    text = aggregate([run_chunk("alshammari", 0, 30, 30)])
    assert exact_ranges("alshammari", text) == exact_ranges("alshammari", text)
    assert set(CURVES) >= {"alshammari", "a_gamma_n_N6"}
