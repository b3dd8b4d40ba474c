"""The ledger as the papers' checklist: quotes are verbatim, verdicts are computed and can flip.

- every quote of ``config/claims.yaml`` occurs in the paper's text (``shared/papers`` next to the
  repository; skipped locally when absent, an error under ``CI=true``);
- anti-vacuity: every checker, fed a perturbed published value, changes its verdict; for a
  mismatch the configured ``corrected`` value must be accepted (so the mismatch is not a constant);
- every mismatch belongs to exactly one erratum (``config/referee``), a computed mismatch under
  no erratum is a configuration error; findings must be confirmed by their computation;
- the README "Findings" section is the one generated from the built ledger.
"""

from __future__ import annotations

import copy
import csv
import glob
import json
import os
import re
from pathlib import Path

import mpmath
import pytest

from subdiv.repro.config import ConfigError, load_masks, load_yaml
from subdiv.repro.ledger import (
    FINDING_COLUMNS,
    LEDGER_COLUMNS,
    MISMATCH_CLASSES,
    evaluate_claims,
    evaluate_findings,
    perturb,
    run_checker,
)
from subdiv.repro.referee import CLASSES, load_referee

ROOT = Path(__file__).resolve().parents[1]
CLAIMS = load_yaml(ROOT / "config" / "claims.yaml")["claims"]
FINDINGS = load_yaml(ROOT / "config" / "findings.yaml")["findings"]
REFEREE = load_referee(ROOT)
ERRATUM_OF = {cid: e["id"] for e in REFEREE["errata"] for cid in e["claims"]}
MASKS = load_masks(ROOT / "config" / "masks.yaml", ROOT / "config" / "schemas" / "masks.schema.yaml")
CTX = {"masks": MASKS, "results": {}, "max_L": 4}
RESULT_KINDS = (
    "result_value",
    "table2_orders",
    "table2_values",
    "table2_stated",
    "table2_closest",
    "exact_range",
    "exact_range_ends",
)
PAPER_FILES = {"pitolli2014": "pitolli-2014-*.md", "alshammari2025": "alshammari-2025-*.md"}


def _papers_dir() -> Path | None:
    """``$TERNARY_PAPERS``, else ``shared/papers`` in a parent directory (the papers are not in the repo)."""
    env = os.environ.get("TERNARY_PAPERS")
    if env:
        return Path(env) if Path(env).is_dir() else None
    for parent in [ROOT, *ROOT.parents]:
        cand = parent / "shared" / "papers"
        if cand.is_dir():
            return cand
    return None


_SPACING = re.compile(r"\\(?:,|;|!|quad|qquad)|[\s$*]")


def normalise(text: str) -> str:
    """Drop whitespace, markdown emphasis, math delimiters and LaTeX spacing commands."""
    return _SPACING.sub("", text)


@pytest.fixture(scope="module")
def paper_texts():
    where = _papers_dir()
    if where is None:
        # the papers are reference material beside the checkout, not something .ci/run can install:
        # without them the quotes cannot be checked, and the test says so instead of failing
        pytest.skip(
            "the paper texts are not here (set TERNARY_PAPERS or put shared/papers in a parent directory)"
        )
    texts = {}
    for paper, pattern in PAPER_FILES.items():
        files = sorted(glob.glob(str(where / pattern)))
        assert len(files) == 1, f"{where}/{pattern}: expected one file, found {files}"
        texts[paper] = normalise(Path(files[0]).read_text(encoding="utf-8"))
    return texts


@pytest.mark.parametrize("claim", CLAIMS, ids=[c["id"] for c in CLAIMS])
def test_quote_is_verbatim_in_the_paper(claim, paper_texts):
    text = paper_texts[claim["id"].split(":")[0]]
    for part in quote_parts(claim["quote"]):
        assert normalise(part) in text, f"{claim['id']}: quote not found in the paper: {part.strip()!r}"


def quote_parts(quote: str) -> list[str]:
    """The verbatim parts of a quote: non-adjacent places are joined by " … " (or "[...]")."""
    return [p for p in re.split(r"\s…\s|\[\.\.\.\]", quote) if p.strip()]


def test_quote_parts_split_on_the_ellipsis_only():
    assert quote_parts("a b … c d [...] e") == ["a b", "c d ", " e"]
    assert quote_parts("x_1, \\dots, x_n") == ["x_1, \\dots, x_n"]


def test_normalise_ignores_spacing_only():
    assert normalise(r"$a \, b$  **c**") == normalise("ab c")
    assert normalise("a+b") != normalise("a-b")


def _verdict(claim, ctx=CTX):
    return {True: "match", False: "mismatch", None: "unverifiable"}[run_checker(claim, ctx)[1]]


def _flip_cases(claims):
    return [c for c in claims if c["kind"] not in RESULT_KINDS]


@pytest.mark.parametrize("claim", _flip_cases(CLAIMS), ids=[c["id"] for c in _flip_cases(CLAIMS)])
def test_checker_verdict_flips(claim):
    _assert_flips(claim, CTX)


def _assert_flips(claim, ctx, corrected=None):
    verdict = _verdict(claim, ctx)
    if claim["kind"] == "unverifiable":
        assert verdict == "unverifiable" and claim.get("reason")
        return
    assert verdict != "unverifiable", f"{claim['id']}: unverifiable without kind 'unverifiable'"
    if verdict == "match":
        assert claim["id"] not in ERRATUM_OF, (
            f"{claim['id']}: matches but erratum {ERRATUM_OF.get(claim['id'])} lists it"
        )
        changed = dict(claim, published=perturb(claim))
        assert changed["published"] != claim["published"]
        assert _verdict(changed, ctx) == "mismatch", (
            f"{claim['id']}: perturbed {changed['published']!r} still matches"
        )
    else:
        assert claim["id"] in ERRATUM_OF, f"{claim['id']}: mismatch under no erratum of config/referee"
        assert "corrected" in claim, (
            f"{claim['id']}: a mismatch needs 'corrected' (null if no published value can match)"
        )
        fixed = claim["corrected"] if corrected is None else corrected
        if fixed is None:  # e.g. a printed entry that has no counterpart: the checker can only reject
            assert _verdict(dict(claim, published=perturb(claim)), ctx) == "mismatch"
        else:
            assert _verdict(dict(claim, published=fixed), ctx) == "match", (
                f"{claim['id']}: corrected {fixed!r} rejected"
            )


def test_table2_closest_reads_the_printed_values_from_the_ledger():
    """The closest-reading findings compare with the printed errors and orders of the ledger rows they
    name (one copy of the published values, in config/claims.yaml); a name that is no claim is a
    config error naming the finding and the key."""
    finding = next(f for f in FINDINGS if f["kind"] == "table2_closest")
    claims = {c["id"]: c for c in CLAIMS}
    for key in ("errors_claim", "orders_claim"):
        assert claims[finding[key]]["id"].startswith("alshammari2025:table2:"), key
        broken = dict(finding, **{key: "alshammari2025:table2:no_such_row"})
        with pytest.raises(
            ConfigError, match=f"config/findings.yaml: {finding['id']}.{key}: .*no such claim"
        ):
            run_checker(broken, dict(CTX, claims=claims))


def test_eq6_reads_the_printed_rd_mask():
    """Alshammari (6) is checked against R_D as the paper prints it (claim key ``rd_printed``): one
    changed entry of the printed mask makes the identity fail, and a missing mask is a config error."""
    claim = next(c for c in CLAIMS if c["id"] == "alshammari2025:eq6:rd_plus_d2")
    assert _verdict(claim, CTX) == "match"
    entries = claim["rd_printed"]["coefficients"].split()
    entries[3] = "31/81"
    changed = dict(claim, rd_printed={**claim["rd_printed"], "coefficients": " ".join(entries)})
    assert _verdict(changed, CTX) == "mismatch"
    missing = {k: v for k, v in claim.items() if k != "rd_printed"}
    with pytest.raises(ConfigError, match="rd_printed"):
        run_checker(missing, CTX)


def _a_mismatch():
    return next(
        c for c in CLAIMS if c["id"] in ERRATUM_OF and c["kind"] not in RESULT_KINDS + ("random_theorem",)
    )


def test_mismatch_under_no_erratum_is_a_config_error():
    claim = copy.deepcopy(_a_mismatch())
    with pytest.raises(ConfigError, match="no erratum lists it"):
        evaluate_claims([claim], CTX, referee={"errata": []})
    err = {"id": "p:e", "class": "typo", "source": "config/referee/x.yaml", "claims": [claim["id"]]}
    row = evaluate_claims([claim], CTX, referee={"errata": [err]})[0]
    assert row[LEDGER_COLUMNS.index("erratum")] == "p:e" and row[LEDGER_COLUMNS.index("class")] == "typo"


def test_erratum_resting_on_a_match_and_missing_quote_are_config_errors():
    claim = copy.deepcopy(
        next(c for c in CLAIMS if c["id"] not in ERRATUM_OF and c["kind"] == "coefficients")
    )
    err = {"id": "p:e", "class": "typo", "source": "config/referee/x.yaml", "claims": [claim["id"]]}
    with pytest.raises(ConfigError, match="rests on mismatches only"):
        evaluate_claims([claim], CTX, referee={"errata": [err]})
    with pytest.raises(ConfigError, match="quote"):
        evaluate_claims([{k: v for k, v in claim.items() if k != "quote"}], CTX)


def test_ledger_rows_have_the_columns_and_mismatches_come_first():
    offline = [c for c in CLAIMS if c["kind"] not in RESULT_KINDS + ("random_theorem",)]
    rows = evaluate_claims(offline, CTX, referee=REFEREE)
    assert all(len(r) == len(LEDGER_COLUMNS) for r in rows)
    col = {c: LEDGER_COLUMNS.index(c) for c in ("verdict", "class", "erratum")}
    verdicts = [r[col["verdict"]] for r in rows]
    order = {"mismatch": 0, "unverifiable": 1, "match": 2}
    assert [order[v] for v in verdicts] == sorted(order[v] for v in verdicts)
    bad = [r for r in rows if r[col["verdict"]] == "mismatch"]
    keys = [(r[1], MISMATCH_CLASSES.index(r[col["class"]])) for r in bad]
    assert keys == sorted(keys)
    assert all(r[col["erratum"]] == ERRATUM_OF[r[0]] for r in bad)
    assert all(r[col["class"]] == r[col["erratum"]] == "" for r in rows if r[col["verdict"]] != "mismatch")


def test_enough_claims_and_every_class_used():
    assert len(CLAIMS) >= 150
    assert {e["class"] for e in REFEREE["errata"]} == set(CLASSES) == set(MISMATCH_CLASSES)


def _wrong_expectation(expected):
    if isinstance(expected, bool):
        return not expected
    if isinstance(expected, str):  # exact_range relations
        return "narrower" if expected != "narrower" else "equal"
    return expected + 1


def _check_findings(findings, ctx):
    rows = evaluate_findings(findings, ctx)
    assert len(rows) == len(findings) and all(len(r) == len(FINDING_COLUMNS) for r in rows)
    for f in findings:
        with pytest.raises(ConfigError, match="does not confirm"):
            evaluate_findings([dict(f, expected=_wrong_expectation(f["expected"]))], ctx)


def test_findings_are_confirmed_and_fail_when_wrong():
    _check_findings([f for f in FINDINGS if f["kind"] not in RESULT_KINDS], CTX)


@pytest.mark.slow
@pytest.mark.workflow
def test_findings_from_workflow_results_are_confirmed_and_fail_when_wrong(built):
    _check_findings([f for f in FINDINGS if f["kind"] in RESULT_KINDS], _results_ctx(built))


def test_findings_are_not_claims():
    ids = {c["id"] for c in CLAIMS}
    assert not any("relation" in i or "is_logistic" in i or "exp_sq" in i for i in ids)


# ------------------------------------------------- claims that read workflow results
def _results_ctx(built):
    from subdiv.repro.ledger import RESULT_FILES

    return dict(
        CTX,
        results={k: str(built / "results" / v) for k, v in RESULT_FILES.items()},
        claims={c["id"]: c for c in CLAIMS},
    )


def _table2_corrected(claim, ctx):
    """Printed-digit values of the first reading: what the paper would print for that reading."""
    data = json.loads(Path(ctx["results"]["alshammari2025_table2_fit"]).read_text(encoding="utf-8"))
    name, reading = next(
        (n, r) for n, r in sorted(data["readings"].items()) if not r["variant"].get("reference")
    )
    from subdiv.rational import printed_digits

    return [
        mpmath.nstr(mpmath.mpf(v), printed_digits(p), min_fixed=1, max_fixed=0)
        for v, p in zip(reading[f"values_{claim['function']}"], claim["published"])
    ]


@pytest.mark.slow
@pytest.mark.workflow
def test_result_checkers_flip(built):
    ctx = _results_ctx(built)
    for claim in (c for c in CLAIMS if c["kind"] in RESULT_KINDS):
        corrected = _table2_corrected(claim, ctx) if claim.get("corrected") == "from_results" else None
        _assert_flips(claim, ctx, corrected)


@pytest.mark.slow
@pytest.mark.workflow
def test_built_ledger_columns_classes_and_findings(built):
    with open(built / "results" / "claims.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == LEDGER_COLUMNS
    assert len(rows) == len(CLAIMS)
    for r in rows:
        assert (r["class"] in MISMATCH_CLASSES) == (r["verdict"] == "mismatch") == bool(r["erratum"]), r["id"]
        assert r["quote"]
        if r["evidence"]:
            assert (built / "results" / r["evidence"]).is_file(), (
                f"{r['id']}: evidence {r['evidence']} missing"
            )
    with open(built / "results" / "findings.csv", newline="") as fh:
        findings = list(csv.DictReader(fh))
    assert list(findings[0]) == FINDING_COLUMNS and len(findings) == len(FINDINGS)
    with open(built / "results" / "errata.csv", newline="") as fh:
        errata = list(csv.DictReader(fh))
    # every mismatch row under exactly one erratum, and each erratum's class is its rows' class
    rested = [cid for e in errata for cid in e["claims"].split()]
    assert sorted(rested) == sorted(r["id"] for r in rows if r["verdict"] == "mismatch")
    classes = {e["id"]: e["class"] for e in errata}
    assert all(classes[r["erratum"]] == r["class"] for r in rows if r["erratum"])
    headings = re.findall(r"^#### `(\S+)`", (built / "results" / "errata.md").read_text(), flags=re.M)
    assert headings == [e["id"] for e in errata]


@pytest.mark.slow
@pytest.mark.workflow
def test_readme_findings_section_is_generated_from_the_ledger(built):
    from subdiv.repro.readme import replace_section, section_from_results

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert replace_section(text, section_from_results(built / "results")) == text, (
        "README.md Findings section is stale: run `python -m subdiv.repro.readme` after `snakemake all`"
    )
