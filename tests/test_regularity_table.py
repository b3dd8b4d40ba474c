"""The closed-form regularity table (subdiv.repro.regularity_table) and the 4-point curve (Pitolli (5.5)).

Every exact end is recomputed independently: the JSR bounds of subdiv.regularity at rationals
1e-9 inside (C^k proven) and outside (excluded), and the closed form equal to k at the end in
exact arithmetic.  alpha(p) of the closed form is compared with the proven JSR bounds at three
rational points of every piece.  The exact ends are pinned to config/findings.yaml (the 4-point
scheme, whose range Pitolli does not print) and to the hand-derived ends of R_A.
"""

import json
import math
from fractions import Fraction as F
from pathlib import Path

import pytest
import yaml

from subdiv.families import FAMILIES
from subdiv.regularity import regularity_bounds, smoothness_decision
from subdiv.repro.checks_regularity import k_exact_range_ends
from subdiv.repro.regularity_curves import (
    COLUMNS,
    CURVES,
    add_points,
    aggregate,
    claimed_ranges,
    domain,
    exact_ranges,
    run_chunk,
    scan_interval,
    scan_start,
    smoothness_orders,
    special_points,
)
from subdiv.repro.regularity_table import charpoly_factors, closed_form, closed_form_csv, closed_form_md

ROOT = Path(__file__).resolve().parents[1]
FINDINGS = yaml.safe_load((ROOT / "config" / "findings.yaml").read_text(encoding="utf-8"))["findings"]
TABLES = yaml.safe_load((ROOT / "config" / "claims.yaml").read_text(encoding="utf-8"))["tables"]
# hand-derived: C^k of R_A iff max(|7 psi0 - 4|, |11 - 14 psi0|) < 3^(4-k) (Alshammari Theorem 4 family)
RA_RANGES = {0: "(-5, 46/7)", 1: "(-8/7, 19/7)", 2: "(1/7, 10/7)", 3: "(4/7, 1)"}
# the 4-point grid: tenths of the scan, with 1/12 and 1/10 inside the C^2 range
FOUR_POINT_GRID = [F(i, 10) for i in range(-10, 11)] + [F(1, 12)]


def _build(curve):
    spec = CURVES[curve]
    return lambda v: FAMILIES[spec["family"]](**{**spec["fixed"], spec["param"]: v})


def _table(curve, text):
    entries = exact_ranges(curve, text, claimed_ranges(curve, TABLES))
    return closed_form(curve, text, entries), entries


@pytest.fixture(scope="module")
def four_point():
    text = add_points("four_point", ",".join(COLUMNS) + "\n", FOUR_POINT_GRID)
    return _table("four_point", text)


@pytest.fixture(scope="module")
def alshammari():
    return _table("alshammari", aggregate([run_chunk("alshammari", c, 40, 80) for c in range(2)]))


@pytest.fixture(scope="module")
def a_gamma_n3():
    return _table("a_gamma_n_N3", aggregate([run_chunk("a_gamma_n_N3", 0, 16, 16)]))


def _decide(curve, value, k):
    mask = _build(curve)(value)
    return smoothness_decision(regularity_bounds(mask), k, mask.factor_power())


def _t_at(table, piece, value):
    """|t(value)| from the piece's formula text, in exact rationals."""
    return abs(_eval_fraction(piece["t"].replace("^", "**").replace(table["param"], f"({value})")))


def _alpha_closed_form(table, value):
    """max over the pieces' |t(value)|^(1/|w|) (every product here has length 1), exactly."""
    assert all(len(p["product"]) == 1 for p in table["pieces"])
    return max(_t_at(table, p, value) for p in table["pieces"])


def _eval_fraction(expr):
    # "(3 - 15*(p))/2": evaluate with Fractions (the text has only integers, + - * / and parentheses)
    import ast

    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant):
            return F(node.value)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            return -ev(node.operand)
        if isinstance(node, ast.BinOp):
            a, b = ev(node.left), ev(node.right)
            return {
                ast.Add: a + b,
                ast.Sub: a - b,
                ast.Mult: a * b,
                ast.Div: a / b if b else None,
                ast.Pow: a ** int(b) if b.denominator == 1 else None,
            }[type(node.op)]
        raise ValueError(expr)

    return ev(ast.parse(expr, mode="eval"))


def _rational_points(a, b, count=3):
    """count simple rationals strictly inside (a, b)."""
    out = []
    for j in range(1, count + 1):
        x = a + (b - a) * F(j, count + 1)
        out.append(x.limit_denominator(1000) if a < x.limit_denominator(1000) < b else x)
    return out


def _end_value(end):
    return F(end["exact"]) if end["form"] == "rational" else None


@pytest.mark.parametrize("which", ["four_point", "alshammari", "a_gamma_n3"])
def test_closed_form_alpha_matches_jsr_bounds_on_every_piece(which, request):
    table, _ = request.getfixturevalue(which)
    curve = table["curve"]
    K = table["K"]
    assert table["pieces"], curve
    for p in table["pieces"]:
        a = F(p["from"]["interval"][1])
        b = F(p["to"]["interval"][0])
        assert a < b, (curve, p["from"], p["to"])
        for value in _rational_points(a, b):
            reg = regularity_bounds(_build(curve)(value))
            assert len(p["product"]) == 1
            rho = _t_at(table, p, value)
            # the JSR bounds in exact arithmetic, on the closed form's K: lower <= |t| <= upper
            scale = F(3) ** (K - reg.k)
            assert reg.lower_q * scale - F(1, 10**12) <= rho <= reg.upper_q * scale + F(1, 10**12), (
                curve,
                value,
            )
            assert reg.alpha_lower - 1e-12 <= K - math.log(float(rho), 3) <= reg.alpha_upper + 1e-12


@pytest.mark.parametrize("which", ["four_point", "alshammari", "a_gamma_n3"])
def test_every_exact_end_is_proven_independently(which, request):
    table, entries = request.getfixturevalue(which)
    curve, K = table["curve"], table["K"]
    step = F(1, 10**9)
    for e in entries:
        if e["lower"] is None:
            continue
        for side, inward in (("lower", 1), ("upper", -1)):
            end = e[side]
            value = _end_value(end)
            assert value is not None, end  # every end of these curves is rational
            inside = value + inward * step
            if end["kind"] == "domain end" and end["closed"]:
                assert _decide(curve, value, e["k"]) is True
                continue
            assert _decide(curve, inside, e["k"]) is True, (curve, e["k"], side, inside)
            assert _decide(curve, value - inward * step, e["k"]) is False, (curve, e["k"], side)
            assert _decide(curve, value, e["k"]) is False
            # the closed form reaches alpha = k exactly at the end: max |t| = 3^(K-k)
            assert _alpha_closed_form(table, value) == F(3) ** (K - e["k"]), (curve, e["k"], side, value)


def test_four_point_exact_ranges_pinned_to_findings(four_point):
    table, entries = four_point
    expected = {
        f["k"]: f["expected"]
        for f in FINDINGS
        if f["kind"] == "exact_range_ends" and f["curve"] == "four_point"
    }
    assert sorted(expected) == smoothness_orders("four_point") == [0, 1, 2]
    assert {g["k"]: g["range"] for g in table["ranges"]} == expected
    for g in table["ranges"]:
        assert g["status"].startswith("exact, proven both sides") and g["paper"] == "none printed"
    assert (
        "suitable values of the parameter mu"
        in next(g for g in table["ranges"] if g["k"] == 2)["paper_source"]
    )


def test_ra_exact_ranges_pinned_and_beside_theorem4(alshammari):
    table, _ = alshammari
    assert {g["k"]: g["range"] for g in table["ranges"]} == RA_RANGES
    printed = {int(r["k"]): r["printed"] for r in TABLES["alshammari2025_theorem4"]["ranges"]}
    for g in table["ranges"]:
        a, b = printed[g["k"]]
        assert g["paper"] == f"({a}, {b})" and "closed form exact for every parameter" in g["status"]


def test_four_point_pieces_and_maximum(four_point):
    """Pitolli (5.5): alpha = 2 - log_3 max(|3 - 15 mu|/2, 9|mu|) on the scan [-1, 1], largest at mu = 1/11."""
    table, _ = four_point
    assert table["scan"] == ["-1", "1"] and table["K"] == 2
    assert [(p["from"]["exact"], p["to"]["exact"], p["t"]) for p in table["pieces"]] == [
        ("-1", "1/11", "(3 - 15*mu)/2"),
        ("1/11", "1", "9*mu"),
    ]
    assert table["checked"] == len(FOUR_POINT_GRID)


def test_scan_of_four_point_ends_where_c0_is_excluded():
    lo, hi = scan_interval("four_point")
    assert (lo, hi) == (F(-1), F(1))
    for value in (lo, hi, lo - F(1, 3), hi + F(1, 3)):
        assert _decide("four_point", value, 0) is False


@pytest.mark.parametrize("n", [2, 3, 6])
def test_a_gamma_n_domain_derived_from_the_factor_is_pitollis_shape_parameter_range(n):
    """Pitolli (5.3)/(5.4): the domain is computed from the mask (the factor gamma, 3 - 2 gamma, gamma
    of a(z) / (1+z+z^2)^N is >= 0), and compared with the printed '0 <= gamma <= 3/2' (claims.yaml)."""
    lo, hi = domain(f"a_gamma_n_N{n}")
    assert [lo, hi] == [F(v) for v in TABLES["pitolli2014_a_gamma_range"]["gamma"]]
    build = _build(f"a_gamma_n_N{n}")
    for inside in (lo, hi, (lo + hi) / 2):
        assert all(c >= 0 for c in build(inside).quotient_by_box(n).coeffs)
    for outside in (lo - F(1, 10**6), hi + F(1, 10**6)):
        assert any(c < 0 for c in build(outside).quotient_by_box(n).coeffs)


def test_four_point_scan_starts_where_an_outer_rule_weight_of_5_5_vanishes():
    """Pitolli (5.5): the first weight (-1 - 3 mu)/18 of the rule for 3a+1 vanishes at -1/3, the last
    (-1 + 3 mu)/18 at 1/3: the mask has two more zero entries there than at nearby mu (where only the
    interpolatory a_(+-3) = 0)."""
    lo, hi = scan_start("four_point")
    assert (-1 - 3 * lo, -1 + 3 * hi) == (0, 0)
    build = _build("four_point")

    def zeros(value):
        return [i for i in range(-5, 6) if build(value).symbol.coefficient(i) == 0]

    for value in (lo, hi):
        assert len(zeros(value)) == 4
        assert zeros(value + F(1, 1000)) == zeros(value - F(1, 1000)) == [-3, 3]
    assert domain("four_point") == (None, None) and scan_start("alshammari") == (F(-2), F(4))


@pytest.mark.parametrize(("curve", "special"), [("alshammari", F(5, 7)), ("a_gamma_n_N3", F(1))])
def test_no_c_k_beyond_the_generic_factor_power_even_where_the_mask_has_a_larger_one(curve, special):
    """The k examined stop below the generic factor power p: at the B-spline points (Alshammari
    psi0 = 5/7, Pitolli a_{1,N} = b_N) the factor power is p + 1 but alpha = p, so C^p fails there too."""
    p = len(smoothness_orders(curve))
    assert _build(curve)(special).factor_power() == p + 1
    assert _decide(curve, special, p) is False and _decide(curve, special, p - 1) is True
    assert _build(curve)(special + F(1, 100)).factor_power() == p


def test_exact_ends_on_a_coarse_grid_are_the_nearest_roots():
    """Five grid points only: between 1/12 and -1/2 both 1/15 ((3 - 15 mu)/2 = 1) and -1/9 ((1 - 9 mu)/2
    = 1) are candidate roots of the 4-point scheme (5.5); the end is the nearest one, proven exactly."""
    text = add_points("four_point", ",".join(COLUMNS) + "\n", [F(-1), F(-1, 2), F(1, 12), F(1, 2), F(1)])
    got = {
        e["k"]: (e["lower"]["exact"], e["lower"]["form"], e["upper"]["exact"], e["upper"]["form"])
        for e in exact_ranges("four_point", text)
    }
    assert got == {
        0: ("-1", "rational", "1", "rational"),
        1: ("-1/5", "rational", "1/3", "rational"),
        2: ("1/15", "rational", "1/9", "rational"),
    }


@pytest.mark.parametrize(
    ("curve", "points", "expected"),
    [
        # Alshammari (8): 1 x 1 taps 7 psi0 - 4, 11 - 14 psi0; |7p - 4| = |11 - 14p| at p = 5/7 and 1
        ("alshammari", 13, [F(5, 7), F(1)]),
        # Pitolli (5.4): taps gamma, 3 - 2 gamma; |g| = |3 - 2g| at g = 1 (and 3, outside the domain)
        ("a_gamma_n_N4", 7, [F(1)]),
    ],
)
def test_special_points_are_where_the_dominant_tap_changes(curve, points, expected):
    text = aggregate([run_chunk(curve, 0, points, points)])
    assert special_points(curve, text, []) == expected


def test_charpoly_factors_of_the_four_point_matrices():
    """T_0 is triangular with diagonal (3 mu - 1)/2, 9 mu; T_1 symmetric with eigenvalues (1 - 9 mu)/2, (3 - 15 mu)/2."""
    from subdiv.exact_ends import affine_matrices

    A, B = affine_matrices(_build("four_point"), 2, (F(1, 5), F(1, 7), F(2, 7)))
    assert sorted(str(f) for f in charpoly_factors(A, B, (0,), "mu")) == ["2*x - 3*mu + 1", "x - 9*mu"]
    assert sorted(str(f) for f in charpoly_factors(A, B, (1,), "mu")) == ["2*x + 15*mu - 3", "2*x + 9*mu - 1"]
    # a product: the factors of det(x I - T_0 T_1) multiply to the characteristic polynomial at mu = 1/5
    from flint import fmpq

    prod = (A[0] + B[0] * fmpq(1, 5)) * (A[1] + B[1] * fmpq(1, 5))
    full = None
    for f in charpoly_factors(A, B, (0, 1), "mu"):
        full = f if full is None else full * f
    coeffs = {e[0]: c for e, c in full.subs({"mu": fmpq(1, 5)}).terms()}
    assert [coeffs.get(j, 0) / coeffs[2] for j in (0, 1)] == prod.charpoly().coeffs()[:2]


def test_outputs_are_deterministic_and_typeset(four_point):
    table, _ = four_point
    again, _ = _table("four_point", add_points("four_point", ",".join(COLUMNS) + "\n", FOUR_POINT_GRID[::-1]))
    assert closed_form_csv([table]) == closed_form_csv([again])  # recomputed, grid given in another order
    md = closed_form_md([table])
    assert r"$\alpha(\mu) = 2 - \log_3 \left\|\frac{3 - 15\mu}{2}\right\|$" in md
    assert r"$(\frac{1}{15}, \frac{1}{9})$" in md
    from subdiv.repro.mathml import to_html

    for p in table["pieces"]:
        for text in (p["alpha_tex"], p["product_tex"], f"${p['from']['tex']}$"):
            html, failed = to_html(text, warn=False)
            assert not failed and "<math" in html


def test_exact_range_ends_checker(tmp_path):
    end = {"exact": "1/15", "kind": "proven end", "form": "rational", "closed": False}
    entry = {
        "curve": "four_point",
        "k": 2,
        "points": 5,
        "scan": ["-1", "1"],
        "all_closed": True,
        "lower": end,
        "upper": {**end, "exact": "1/9"},
    }
    path = tmp_path / "exact_ranges.json"
    path.write_text(json.dumps([entry]), encoding="utf-8")
    ctx = {"results": {"regularity_exact_ranges": str(path)}}
    claim = {"curve": "four_point", "k": 2, "published": "(1/15, 1/9)"}
    assert k_exact_range_ends(claim, ctx)[1] is True
    assert k_exact_range_ends({**claim, "published": "(1/15, 1/8)"}, ctx)[1] is False
    path.write_text(json.dumps([{**entry, "upper": {**entry["upper"], "form": "bracket"}}]), encoding="utf-8")
    assert k_exact_range_ends(claim, ctx)[1] is False


@pytest.mark.slow
@pytest.mark.workflow
def test_regularity_docs_page_is_generated_from_the_built_table(built):
    """docs/papers/regularity.rst is the page of the built closed_form.json (run docs/papers/generate.py)."""
    from .test_ci_scripts import load_script

    generator = load_script(ROOT / "docs" / "papers" / "generate.py", "docs_papers_generate")
    tables = json.loads((built / "results" / "regularity" / "closed_form.json").read_text(encoding="utf-8"))
    assert [t["curve"] for t in tables] == list(CURVES)
    page = (ROOT / "docs" / "papers" / "regularity.rst").read_text(encoding="utf-8")
    assert page == generator.regularity_page(tables), (
        "run 'python docs/papers/generate.py' after 'snakemake all'"
    )
    assert (built / "results" / "regularity" / "closed_form.csv").stat().st_size > 0


def test_a_gamma_n_ranges_pinned_to_the_hand_derived_ends(a_gamma_n3):
    """Pitolli (5.4): d_K = (gamma, 3 - 2 gamma, gamma)/3, so C^k iff max(gamma, |3 - 2 gamma|) < 3^(1+K-k):
    on 0 <= gamma <= 3/2 every k < K holds everywhere and C^K = C^(N-1) fails only at gamma = 0."""
    table, _ = a_gamma_n3
    assert {g["k"]: g["range"] for g in table["ranges"]} == {0: "[0, 3/2]", 1: "[0, 3/2]", 2: "(0, 3/2]"}
    assert next(g for g in table["ranges"] if g["k"] == 2)["paper"] == "[0, 3/2]"
    assert [p["t"] for p in table["pieces"]] == ["(3 - 2*gamma)/3", "gamma/3"]


def test_pieces_from_the_grid_when_a_factor_is_not_linear():
    """The fallback for factors of degree >= 2 in x: pieces from the grid's maximiser, switches bracketed
    by grid points, alpha typeset through the factor."""
    from subdiv.repro import regularity_table as rt

    grid = [F(i, 5) for i in range(-5, 6)]
    text = add_points("four_point", ",".join(COLUMNS) + "\n", grid)
    rows = list(__import__("csv").DictReader(__import__("io").StringIO(text)))
    build, K, A, B, support = rt._generic("four_point", rows)
    candidates = [
        dict(c, t_poly=None) for c in rt._candidates("four_point", rows, build, support, K, A, B, "mu")
    ]
    pieces, ends = rt._grid_pieces(candidates, rows, build, support, K, F(-1), F(1), "mu")
    assert [str(p["factor_obj"]) for p in pieces] == ["2*x + 15*mu - 3", "x - 9*mu"]
    assert ends[1]["kind"] == "switch (bracket)" and ends[1]["interval"] == ["0", "1/5"]  # 1/11 inside
    # with the linear factors kept, the grid path solves the switch exactly: |(3 - 15 mu)/2| = |9 mu| at 1/11
    exact = list(rt._candidates("four_point", rows, build, support, K, A, B, "mu"))
    _, exact_ends = rt._grid_pieces(exact, rows, build, support, K, F(-1), F(1), "mu")
    assert (exact_ends[1]["kind"], exact_ends[1]["exact"]) == ("switch", "1/11")
    _, tex = rt._alpha_texts(K, (1,), None, pieces[0]["factor_obj"], "mu")
    assert r"2x + 15\mu - 3" in tex
    for value in grid:  # the radii of the factors agree with |t(p)|
        assert abs(rt._spectral_radius(pieces[1]["factor_obj"], value) - float(abs(9 * value))) < 1e-12
