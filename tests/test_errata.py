"""The referee files (``config/referee``): distinct errata, referee notes and the coverage of each paper.

- every erratum rests on rows of its own paper, no row under two errata (checked at parse time:
  the errors name the file, the erratum and the row);
- every row an erratum rests on, and every unverifiable row, has a referee note with the
  paper's definition, the hypothesis, the rebuttal and the outcome;
- the coverage of each paper names every ledger row of that paper at least once;
- the class decision procedure is documented, and the generated pages list the errata.
"""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from subdiv.repro.config import ConfigError, load_yaml
from subdiv.repro.referee import ERRATA_COLUMNS, SEVERITIES, check_referee, errata_rows, load_referee

ROOT = Path(__file__).resolve().parents[1]
CLAIMS = load_yaml(ROOT / "config" / "claims.yaml")["claims"]
REFEREE = load_referee(ROOT)
PAPERS = ("pitolli2014", "alshammari2025")


def test_referee_files_check_against_the_claims():
    check_referee(REFEREE, CLAIMS)
    assert {e["paper"] for e in REFEREE["errata"]} == set(PAPERS)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda r: r["errata"][1]["claims"].append(r["errata"][0]["claims"][0]), "already under erratum"),
        (lambda r: r["errata"][0]["claims"].append("pitolli2014:no:such"), "no such row"),
        (lambda r: r["notes"].update({"pitolli2014:no:such": {}}), "no such row"),
    ],
)
def test_referee_mistakes_are_one_line_config_errors(change, message):
    broken = copy.deepcopy(REFEREE)
    change(broken)
    with pytest.raises(ConfigError, match=message) as err:
        check_referee(broken, CLAIMS)
    assert "\n" not in str(err.value) and "config/referee" in str(err.value)


def test_an_erratum_rests_on_rows_of_its_own_paper():
    broken = copy.deepcopy(REFEREE)
    other = next(c["id"] for c in CLAIMS if c["id"].split(":")[0] != broken["errata"][0]["paper"])
    broken["errata"][0]["claims"].append(other)
    with pytest.raises(ConfigError, match="another paper"):
        check_referee(broken, CLAIMS)


def test_every_erratum_row_and_every_unverifiable_row_has_a_referee_note():
    needing = {cid for e in REFEREE["errata"] for cid in e["claims"]}
    needing |= {c["id"] for c in CLAIMS if c["kind"] == "unverifiable"}
    missing = sorted(needing - set(REFEREE["notes"]))
    assert not missing, f"rows without a referee note: {missing}"
    for cid, note in REFEREE["notes"].items():
        assert all(len(note[k].split()) >= 3 for k in ("definition", "hypothesis", "rebuttal", "outcome")), (
            cid
        )


@pytest.mark.parametrize("paper", PAPERS)
def test_the_coverage_names_every_ledger_row_of_the_paper(paper):
    covered = {cid for c in REFEREE["coverage"] if c["paper"] == paper for cid in c.get("claims", [])}
    rows = {c["id"] for c in CLAIMS if c["id"].startswith(paper + ":")}
    assert rows - covered == set(), (
        f"{paper}: ledger rows missing from the coverage table: {sorted(rows - covered)}"
    )
    reasons = [c for c in REFEREE["coverage"] if c["paper"] == paper and "reason" in c]
    assert reasons, f"{paper}: the coverage gives no statement a reason: has every statement really a row?"


def test_errata_rows_are_ordered_by_paper_then_severity_and_drop_absent_papers():
    ledger = [{"id": c["id"]} for c in CLAIMS]
    rows = errata_rows(REFEREE, ledger)
    assert all(len(r) == len(ERRATA_COLUMNS) for r in rows)
    keys = [(PAPERS.index(r[1]), SEVERITIES.index(r[3])) for r in rows]
    assert keys == sorted(keys)
    only = errata_rows(REFEREE, [row for row in ledger if row["id"].startswith("pitolli2014:")])
    assert only and {r[1] for r in only} == {"pitolli2014"}


def test_one_defect_is_one_erratum():
    """No two errata of a paper share a title or a printed statement (the sign of a defect counted twice)."""
    for paper in PAPERS:
        mine = [e for e in REFEREE["errata"] if e["paper"] == paper]
        for key in ("title", "statement"):
            values = [" ".join(e[key].split()).lower() for e in mine]
            dupes = sorted({v for v in values if values.count(v) > 1})
            assert not dupes, f"{paper}: errata with the same {key}: {dupes}"


def test_the_class_decision_procedure_is_documented():
    text = (ROOT / "docs" / "errata.rst").read_text(encoding="utf-8")
    for word in ("understated", "inconsistent", "typo", "false", "sufficient condition", *SEVERITIES):
        assert word in text
