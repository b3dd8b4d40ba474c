"""Published values of both papers (kept in config/claims.yaml) against exact recomputation.

Where a paper is right the test asserts agreement; where it is wrong the test pins the
correct value *and* the discrepancy, so that neither can silently change.
"""

from __future__ import annotations

from fractions import Fraction as F
from pathlib import Path

import mpmath
import pytest

from subdiv.families import (
    a_gamma_n_symbol,
    a_tilde,
    a_tilde_4,
    alshammari_rules,
    bspline,
    bspline_explicit_as_printed,
)
from subdiv.repro.config import load_masks, load_yaml
from subdiv.repro.ledger import LEDGER_COLUMNS, evaluate_claims
from subdiv.repro.table2 import certified_digits, error_g1, error_g2, orders, table2_errors
from subdiv.repro.theorems import test_theorem as run_theorem_test
from subdiv.smoothness import contractivity_interval_l1

from .test_ledger import RESULT_KINDS

ROOT = Path(__file__).resolve().parents[1]
CLAIMS = load_yaml(ROOT / "config" / "claims.yaml")
TABLES = CLAIMS["tables"]
BY_ID = {c["id"]: c for c in CLAIMS["claims"]}
MASKS = load_masks(ROOT / "config" / "masks.yaml", ROOT / "config" / "schemas" / "masks.schema.yaml")


def published(cid):
    return BY_ID[cid]["published"]


def fr(values):
    return [F(v) for v in values]


# ---------------------------------------------------------------- Pitolli (2014)
def test_pitolli_table1_b3_row_matches():
    assert list(bspline(3).divided_difference_mask(1).coefficients) == fr(
        TABLES["pitolli2014_table1"]["rows"][0]["printed"]
    )


def test_pitolli_table1_a_tilde_row_has_a_typo_in_the_first_entry():
    printed = fr(TABLES["pitolli2014_table1"]["rows"][1]["printed"])
    computed = list(a_tilde().divided_difference_mask(1).coefficients)
    assert computed[0] == F(3, 8) and printed[0] == F(1, 81)  # corrected value, printed typo
    assert computed[1:] == printed[1:]


def test_pitolli_2_17_as_printed_is_wrong_for_every_n():
    assert published("pitolli2014:eq2.17:equals_eq2.16") is True
    for n in range(1, 9):
        assert bspline_explicit_as_printed(n) != bspline(n)


def test_pitolli_5_2_differs_from_a_gamma_6_by_about_3_percent_in_sup_norm_only():
    a4, a6 = a_tilde_4(), a_gamma_n_symbol(F(3, 128), 6)
    diff = [y - x for x, y in zip(a4.coefficients, a6.coefficients)]
    sup_rel = max(abs(d) for d in diff) / max(a4.coefficients)
    entry_rel = max(abs(d) / x for d, x in zip(diff, a4.coefficients))
    assert F(3, 100) < sup_rel < F(34, 1000)  # "in the order of 3%": the sup-norm reading
    assert entry_rel > F(6, 10)  # entrywise it is 63% (alpha = 1, 13)


def test_pitolli_theorem1_survives_and_theorem2_fails_random_exact_tests():
    assert run_theorem_test(1, masks=20)["counterexamples"] == 0
    res = run_theorem_test(2, masks=20)
    assert res["counterexamples"] > 0
    first = res["first"]
    assert not first["d1_bell_shaped"] and not first["difference_mask_nonnegative"]


# ----------------------------------------------------------- Alshammari (2025)
def test_alshammari_table1_general_entries_match():
    t = TABLES["alshammari2025_table1"]
    for i, (c, s) in enumerate(zip(fr(t["general_constant"]), fr(t["general_psi"]))):
        for psi in (F(0), F(1), F(3, 7)):
            assert alshammari_rules(psi).symbol.coefficient(i - 5) == c + s * psi


def test_alshammari_table1_psi_one_row_drops_an_entry():
    printed = fr(TABLES["alshammari2025_table1"]["psi1"])
    computed = list(alshammari_rules(1).coefficients)
    assert len(printed) == 10 and len(computed) == 11
    assert sum(printed) == F(68, 27) and sum(computed) == 3  # printed row breaks the sum rules


@pytest.mark.parametrize("item", TABLES["alshammari2025_theorem4"]["ranges"])
def test_alshammari_theorem4_l1_ranges_match(item):
    assert list(contractivity_interval_l1(alshammari_rules, item["k"])) == fr(item["printed"])


def test_alshammari_theorem1_constant_is_7psi_over_24_not_the_printed_psi_over_81():
    from subdiv.polynomials import limit_of_polynomial

    rows = [c for c in CLAIMS["claims"] if c["kind"] == "theorem1_psi"]
    assert rows and all(c["published"] == "psi0/81" for c in rows)
    for psi in fr([c["psi0"] for c in rows]):
        constant = limit_of_polynomial(alshammari_rules(psi), [0, 0, 1])[0] / 2  # (x^2)'' = 2
        assert constant == 7 * psi / 24  # corrected value
        assert constant != psi / 81  # the printed value is wrong


def test_table2_orders_eq5_relative_reading_gives_four(mp_precision):
    mp_precision(50)
    variant = {"name": "eq5_relative", "psi_rule": "eq5", "tau": "1", "grid": "relative"}
    rows = table2_errors(variant, i0_values=[2, 3, 4], dps=40, report_digits=8, search={"digits": 4})
    o1 = orders([r["g1"] for r in rows])
    assert [round(float(v), 1) for v in o1[1:]] == [4.0, 4.0]


def test_table2_example1_reading_gives_order_three_not_four():
    e = [error_g1(alshammari_rules(F(1, 3**i)), F(1, 10 * 3**i), 1) for i in (3, 4, 5)]
    ratios = [
        float(
            mpmath.log(mpmath.mpf(a.numerator) / a.denominator / (mpmath.mpf(b.numerator) / b.denominator), 3)
        )
        for a, b in zip(e[:-1], e[1:])
    ]
    assert all(abs(r - 3) < 0.05 for r in ratios)


def test_table2_published_values_are_not_reproduced_by_any_reading():
    pub = [F(v) for v in TABLES["alshammari2025_table2"]["g1"]]
    for grid in ("absolute", "relative"):
        for rule in ("example1", "eq5"):
            i0 = 3
            h = F(1, 3**i0) if grid == "absolute" else F(1, 10 * 3**i0)
            psi = F(1, 3**i0) if rule == "example1" else F(1, 9**i0)
            e = error_g1(alshammari_rules(psi), h, 2)
            assert not (F(9, 10) < e / pub[i0 - 1] < F(11, 10))


def test_table2_g2_digits_certified_as_strings(mp_precision):
    mp_precision(30)
    mask, h = alshammari_rules(F(1, 81)), F(1, 90)
    lo, hi = error_g2(mask, h, 1, 40), error_g2(mask, h, 1, 60)
    digits = certified_digits(lo, hi, 40)
    assert digits >= 30
    assert mpmath.nstr(lo, 12) == mpmath.nstr(hi, 12)


def test_claims_ledger_on_config_without_results():
    """Every claim that needs no results file is computed and has a verdict."""
    ctx = {"masks": MASKS, "results": {}, "max_L": 4}
    offline = [c for c in CLAIMS["claims"] if c["kind"] not in (*RESULT_KINDS, "random_theorem")]
    rows = evaluate_claims(offline, ctx)
    verdicts = {r[0]: r[LEDGER_COLUMNS.index("verdict")] for r in rows}
    assert verdicts["pitolli2014:table1:d1_a_tilde"] == "mismatch"
    assert verdicts["pitolli2014:table1:d1_b3"] == "match"
    assert verdicts["alshammari2025:thm1:constant_psi_3o7"] == "mismatch"
    assert verdicts["alshammari2025:table1:psi1_is_cubic_bspline"] == "mismatch"
    assert verdicts["alshammari2025:remark1:rb_mask_sum_rules"] == "mismatch"
    assert verdicts["alshammari2025:thm4:c3_range"] == "match"
    assert verdicts["pitolli2014:eq5.2:c4"] == "match"
