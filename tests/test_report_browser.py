"""The HTML report, built from a small results fixture, checked in a real headless browser.

Skips (one line saying why) when no Chromium/Chrome is found, but fails when ``CI=true``:
``.ci/run`` installs Debian's ``chromium`` when it runs as root.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import struct
import zlib
from pathlib import Path

import pytest

from subdiv.repro.artifacts import REGISTRY, artifacts_of
from subdiv.repro.browser import check_report, find_browser, screenshot
from subdiv.repro.ledger import LEDGER_COLUMNS
from subdiv.repro.report import build_report, markdown_html

OLD_COLUMNS = ["id", "paper", "location", "quantity", "published", "computed", "verdict", "note"]
NEW_COLUMNS = LEDGER_COLUMNS
ERRATA = [
    {
        "id": "alshammari2025:thm1-constant",
        "paper": "alshammari2025",
        "class": "typo",
        "severity": "statement",
        "title": "Theorem 1 constant",
        "locations": "Theorem 1; proof of Theorem 1",
        "statement": "2/27",
        "correction": "1/27",
        "evidence": "exact limit",
        "claims": "alshammari2025:thm1:constant",
    },
    {
        "id": "alshammari2025:table2-values",
        "paper": "alshammari2025",
        "class": "false",
        "severity": "value",
        "title": "Table 2 errors",
        "locations": "Table 2",
        "statement": "9.5e-5",
        "correction": "1.758e-3",
        "evidence": "proven maximum",
        "claims": "alshammari2025:table2:values_g1",
    },
    {
        "id": "pitolli2014:table1-a-tilde",
        "paper": "pitolli2014",
        "class": "typo",
        "severity": "value",
        "title": "Table 1 row 2",
        "locations": "Table 1",
        "statement": "1/81",
        "correction": "3/8",
        "evidence": "exact d^1",
        "claims": "pitolli2014:table1:d1_a_tilde",
    },
]


def _png(width=24, height=16, rgb=(40, 90, 200)) -> bytes:
    raw = b"".join(b"\0" + bytes(rgb) * width for _ in range(height))

    def chunk(tag, data):
        return (
            struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
        )

    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
        + chunk(b"IDAT", zlib.compress(raw))
        + chunk(b"IEND", b"")
    )


def _csv(path: Path, columns, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows([[r.get(c, "") for c in columns] for r in rows])
    path.write_text(buf.getvalue(), encoding="utf-8")


CLAIMS = [
    {
        "id": "alshammari2025:table2:values_g1",
        "location": "Table 2",
        "quantity": "max error g1",
        "published": "9.5e-5",
        "computed": "1.758e-3",
        "verdict": "mismatch",
        "class": "false",
        "erratum": "alshammari2025:table2-values",
        "note": "not the printed values",
    },
    {
        "id": "alshammari2025:fig5:monotone_psi_3o7",
        "location": "Fig. 5",
        "quantity": "monotone",
        "published": "true",
        "computed": "true",
        "verdict": "match",
        "evidence": "alshammari2025/fig5.json",
    },
    {
        "id": "alshammari2025:thm4:c1_range",
        "location": "Theorem 4",
        "quantity": "C^1 range",
        "published": "(-1/14, 13/7)",
        "computed": "(-1/14, 13/7)",
        "verdict": "match",
    },
    {
        "id": "alshammari2025:thm1:constant",
        "location": "Theorem 1",
        "quantity": "constant",
        "published": "2/27",
        "computed": "1/27",
        "verdict": "mismatch",
        "class": "typo",
        "erratum": "alshammari2025:thm1-constant",
        "quote": r"the constant is $\frac{2}{27}$ … $$R_A^\infty q^0 = q + \frac{\psi_0}{81} q''. \tag{10}$$",
    },
    {
        "id": "pitolli2014:table1:d1_a_tilde",
        "location": "Table 1",
        "quantity": "d1 of a~",
        "published": "[1/81, 3/16]",
        "computed": "[3/8, 3/16]",
        "verdict": "mismatch",
        "class": "typo",
        "erratum": "pitolli2014:table1-a-tilde",
    },
    {
        "id": "pitolli2014:fig1:b3_convexity",
        "location": "Fig. 1",
        "quantity": "convexity",
        "published": "true",
        "computed": "true",
        "verdict": "match",
    },
    {
        "id": "pitolli2014:thm2:random",
        "location": "Theorem 2",
        "quantity": "random test",
        "published": "true",
        "computed": "not computable: x",
        "verdict": "unverifiable",
    },
]


def make_results(root: Path, columns, findings=True) -> Path:
    """A small but complete results/ tree: every figure, every table, two sweeps, ledger, errata."""
    results = root / "results"
    for paper in sorted({p for p, _ in REGISTRY}):
        for fig in (a.name for a in artifacts_of(paper, "figure")):
            (results / paper).mkdir(parents=True, exist_ok=True)
            (results / paper / f"{fig}.png").write_bytes(_png())
            (results / paper / f"{fig}.json").write_text(
                json.dumps({"figure": fig, "values": [1, 2]}), encoding="utf-8"
            )
        for table in (a.name for a in artifacts_of(paper, "table", "table_with_summary")):
            _csv(
                results / paper / f"{table}.csv",
                ["mask", "published", "computed", "verdict"],
                [
                    {"mask": "b3", "published": "1/9", "computed": "1/9", "verdict": "match"},
                    {"mask": "a_tilde", "published": "1/81", "computed": "3/8", "verdict": "mismatch"},
                ],
            )
    _csv(
        results / "alshammari2025" / "table2.csv",
        [
            "reading",
            "i0",
            "published g1",
            "computed g1",
            "ratio g1",
            "published order g1",
            "computed order g1",
        ],
        [
            {
                "reading": "eq5_relative",
                "i0": "1",
                "published g1": "9.5e-5",
                "computed g1": "9.52e-5",
                "ratio g1": "1.002",
                "published order g1": "-",
                "computed order g1": "-",
            },
            {
                "reading": "example1_absolute",
                "i0": "2",
                "published g1": "1.17e-6",
                "computed g1": "4.835e-5",
                "ratio g1": "41.32",
                "published order g1": "4.002",
                "computed order g1": "3.271",
            },
        ],
    )
    (results / "alshammari2025" / "table2_fit.json").write_text(
        json.dumps({"fit_published_to_C_81^-i0": {"g1": {"C": "0.0077", "max_ratio_deviation": "0.03"}}}),
        encoding="utf-8",
    )
    for name in ("alshammari_psi", "four_point_mu"):
        _csv(
            results / "sweeps" / f"{name}.csv",
            ["point", "mu", "certified_k"],
            [{"point": "0", "mu": "0", "certified_k": "1"}],
        )
        (results / "sweeps" / f"{name}.png").write_bytes(_png(rgb=(200, 50, 50)))
    _csv(results / "claims.csv", columns, [{**c, "paper": c["id"].split(":")[0]} for c in CLAIMS])
    errata = ["# Errata found by ternary-repro", "", "3 mismatches.", ""]
    for c in CLAIMS:
        if c["verdict"] == "mismatch":
            errata += [
                f"## {c['id']}",
                "",
                f"- **Published**: `{c['published']}`",
                f"- **Computed**: `{c['computed']}`",
                "- **How found**: recomputed *exactly* (see [the ledger](#ledger))",
                "",
            ]
    (results / "errata.md").write_text("\n".join(errata), encoding="utf-8")
    if "erratum" in columns:
        _csv(results / "errata.csv", list(ERRATA[0]), ERRATA)
    (results / "provenance.json").write_text(
        json.dumps({"git_commit": "abc", "packages": {"numpy": "2"}}), encoding="utf-8"
    )
    if findings:
        _csv(
            results / "findings.csv",
            ["id", "topic", "statement", "computed", "evidence", "note"],
            [
                {
                    "id": "F1",
                    "topic": "Table 2",
                    "statement": "orders",
                    "computed": "3",
                    "evidence": "alshammari2025/table2.csv",
                }
            ],
        )
    return results


CONFIG = {
    "papers": ["pitolli2014", "alshammari2025"],
    "_captions": {"pitolli2014": {"fig1": {"caption": "Fig. 1. <b>x</b>", "computed": "iterates"}}},
    "_sweeps": {
        "alshammari_psi": {
            "family": "alshammari",
            "grid": {"psi0": {"from": "-2", "to": "4", "step": "1/8"}},
            "claims": [{"label": "Thm 4: C^0"}],
        }
    },
}


@pytest.fixture(scope="module")
def report_file(tmp_path_factory):
    root = tmp_path_factory.mktemp("report")
    results = make_results(root, NEW_COLUMNS)
    path = results / "report.html"
    path.write_text(build_report(results, CONFIG), encoding="utf-8")
    return path


def test_report_structure_without_browser(report_file):
    text = report_file.read_text(encoding="utf-8")
    assert 'id="claim-alshammari2025-table2-values_g1"' in text
    assert 'id="fig-pitolli2014-fig1"' in text and 'id="table-alshammari2025-table2"' in text
    assert 'id="sweep-alshammari_psi"' in text and 'id="erratum-pitolli2014-table1-a-tilde"' in text
    # the headline counts errata (distinct defects), then the rows they rest on
    assert (
        "3 errata (1 false, 2 typo), from 3 mismatch rows of 7 ledger rows."
        in text.split('id="errata-headline"')[1][:300]
    )
    # each erratum lists its rows, and each mismatch row links back to its erratum
    card = text.split('id="erratum-alshammari2025-thm1-constant"')[1].split("</article>")[0]
    assert 'href="#claim-alshammari2025-thm1-constant"' in card and "Theorem 1; proof of Theorem 1" in card
    assert re.search(r'href="#erratum-pitolli2014-table1-a-tilde">\(pitolli2014:table1-a-tilde\)', text)
    # statement-severity errata come before value ones
    assert text.index('id="erratum-alshammari2025-thm1-constant"') < text.index(
        'id="erratum-alshammari2025-table2-values"'
    )
    assert 'id="finding-f1"' in text and 'id="provenance"' in text and 'id="toc"' in text
    assert "&lt;b&gt;x&lt;/b&gt;" in text  # captions are escaped
    assert "&gt;" not in text.split("</style>")[0] and "nav.toc > ul" in text  # the CSS is not
    assert (
        "<pre>" not in text.split('id="errata"')[1].split("</section>")[0]
    )  # errata are HTML, not raw Markdown
    assert not re.search(r"""(src|href)=["']?(https?:)?//""", text)  # nothing external
    # mismatches first: the first claim row of the ledger is a mismatch
    first = re.search(r'<tr class="claim ([^"]+)"', text).group(1)
    assert "v-mismatch" in first
    # the Table 2 cell that disagrees with print is highlighted with the ratio; the agreeing one is not
    table2 = text.split('id="table-alshammari2025-table2"')[1].split("</section>")[0]
    assert re.search(
        r'<td class="bad"[^>]*>4.835e-5<span class="cellnote">printed 1.17e-6; ratio 41.32', table2
    )
    assert re.search(r"<td>9.52e-5</td>", table2)
    assert '<td class="ratio bad">41.32' in table2 and '<td class="ratio">1.002' in table2
    # evidence: explicit column, derived from the id, and back-links
    assert 'href="#fig-alshammari2025-fig5"' in text and 'href="#table-alshammari2025-table2"' in text
    assert 'href="#table-alshammari2025-table_theorem4"' in text
    fig5 = text.split('id="fig-alshammari2025-fig5"')[1].split("</section>")[0]
    assert 'href="#claim-alshammari2025-fig5-monotone_psi_3o7"' in fig5


def test_report_reads_todays_ledger_and_no_findings(tmp_path):
    results = make_results(tmp_path, OLD_COLUMNS, findings=False)
    text = build_report(results, CONFIG)
    assert 'id="claim-pitolli2014-table1-d1_a_tilde"' in text and "<th>class</th>" not in text
    assert 'id="findings"' not in text
    assert build_report(results, CONFIG) == text  # deterministic


def test_markdown_subset():
    out = markdown_html("# T\n\ntext *em* and **b** `a*b<c`\ncontinued\n\n- one\n  more\n- [two](#x)\n")
    assert out == (
        "<h1>T</h1>\n<p>text <em>em</em> and <strong>b</strong> <code>a*b&lt;c</code> continued</p>\n"
        '<ul>\n<li>one more</li>\n<li><a href="#x">two</a></li>\n</ul>'
    )


@pytest.fixture(scope="module")
def browser():
    path = find_browser()
    if path is None:
        if os.environ.get("CI", "").lower() == "true":
            pytest.fail(
                "CI=true but no Chromium/Chrome found (install Debian's chromium; .ci/run does as root)"
            )
        pytest.skip("no Chromium/Chrome executable found (apt-get install chromium, or set $CHROMIUM)")
    return path


def test_report_in_a_real_browser(report_file, browser, tmp_path):
    res = check_report(report_file, browser)
    assert res["links"] > 20 and res["broken_links"] == [], res["broken_links"]
    assert res["images"] == 14 and res["broken_images"] == []
    assert res["duplicate_ids"] == [] and res["external"] == 0
    assert res["errors"] == [] and res["console"] == [], (res["errors"], res["console"])
    assert res["math"] >= 2 and res["raw_tex"] == [], res["raw_tex"]
    assert res["mismatch_without_evidence"] == [] and res["print_cut_tables"] == [], res
    f = res["filter"]
    assert f["all"]["claims"] == len(CLAIMS) and f["all"]["mismatch"] == 3
    assert f["mismatch"]["claims"] == 3 and f["mismatch"]["nonmismatch"] == 0
    assert f["pitolli2014"]["paper:alshammari2025"] == 0 and f["pitolli2014"]["paper:pitolli2014"] > 0
    assert f["pitolli2014"]["claims"] == 3 and f["pitolli2014"]["figures"] == 6
    assert f["all_again"] == f["all"]
    # by verdict and by class of the erratum: only those rows (and cards) stay
    assert (
        f["unverifiable"]["claims"] == f["unverifiable"]["unverifiable"] == 1
        and f["unverifiable"]["errata"] == 0
    )
    assert f["class-typo"]["claims"] == 2 and f["class-typo"]["errata"] == 2
    assert f["class-false"]["claims"] == 1 and f["class-false"]["errata"] == 1 and f["all"]["errata"] == 3
    png = screenshot(report_file, tmp_path / "report.png", browser)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_the_browser_check_detects_broken_pages(browser, tmp_path):
    """The checks are not vacuous: a dangling link, an undecodable image and script errors are reported."""
    page = tmp_path / "bad.html"
    page.write_text(
        '<!DOCTYPE html><html><head><meta charset="utf-8"><title>x</title></head><body>'
        '<a href="#nowhere">x</a><img alt="broken" src="data:image/png;base64,AAAA">'
        '<p id="d">one</p><p id="d">two</p><table id="ledger-table"><tr class="claim v-mismatch" id="c1">'
        '<td class="quote">as printed $\\frac{1}{2}$</td><td>' + "x" * 400 + "</td></tr></table>"
        '<h5 id="e1">a title with \\psi_0 as source</h5><pre id="f1">a file: $x$ \\psi_0</pre>'
        '<script>console.error("boom"); undefinedFunction();</script></body></html>',
        encoding="utf-8",
    )
    res = check_report(page, browser)
    assert res["broken_links"] == ["#nowhere"] and res["broken_images"] == ["broken"]
    assert (
        res["duplicate_ids"] == ["d"]
        and res["raw_tex"] == ["c1", "e1"]
        and res["mismatch_without_evidence"] == ["c1"]
    )
    assert res["print_cut_tables"] == ["ledger-table"] and res["math"] == 0
    assert any("boom" in e for e in res["errors"]) and any("undefinedFunction" in e for e in res["errors"])


def test_claim_without_evidence_links_to_the_properties_table(tmp_path):
    results = make_results(tmp_path, OLD_COLUMNS, findings=False)
    _csv(
        results / "pitolli2014" / "table_properties.csv",
        ["mask", "bell-shaped", "certified $C^k$"],
        [{"mask": "b3", "bell-shaped": "yes", "certified $C^k$": "2"}],
    )
    claims = {"pitolli2014:thm2:random": {"kind": "smoothness", "mask": "b3"}}
    text = build_report(results, {**CONFIG, "_claims": claims})
    table = text.split('id="table-pitolli2014-table_properties-data"')[1].split("</table>")[0]
    header = table.split("<thead>")[1].split("</thead>")[0]
    assert header.startswith("<tr><th>mask</th><th>bell-shaped</th><th>certified <math")
    assert "$" not in table and "<td>b3</td><td>yes</td><td>2</td>" in table
    row = text.split('id="claim-pitolli2014-thm2-random"')[1].split("</tr>")[0]
    assert 'href="#table-pitolli2014-table_properties"' in row
    text = build_report(
        results, {**CONFIG, "_claims": {"pitolli2014:thm2:random": {"kind": "smoothness", "mask": "zz"}}}
    )
    assert "computed column" in text.split('id="claim-pitolli2014-thm2-random"')[1].split("</tr>")[0]


def test_quotes_are_typeset_as_mathml_and_a_broken_formula_stays_readable(tmp_path, report_file):
    text = report_file.read_text(encoding="utf-8")
    row = text.split('id="claim-alshammari2025-thm1-constant"')[1].split("</tr>")[0]
    quote = row.split('<td class="quote">')[1].split("</td>")[0]
    assert quote.count("<math") == 2 and "$" not in quote and "(10)</span>" in quote
    results = make_results(tmp_path, NEW_COLUMNS)
    failures = []
    broken = build_report(
        results,
        {**CONFIG, "_captions": {"pitolli2014": {"fig1": {"caption": r"bad $\frac{1}{2$"}}}},
        tex_failures=failures,
    )
    assert failures and all(r"\frac{1}{2" in f.tex for f in failures)  # the caption shows in the contents too
    assert '<code class="tex-failed"' in broken.split('id="fig-pitolli2014-fig1"')[1].split("</section>")[0]


def test_titles_places_and_bare_tex_values_are_typeset(tmp_path):
    """An erratum title and place with ``$...$``, a ledger value that is bare TeX source (a printed
    label, Pitolli (5.3) ``a_{\\alpha,N,\\gamma}``) and a note with a formula show as MathML, no ``$``."""
    results = make_results(tmp_path, NEW_COLUMNS)
    errata = [dict(ERRATA[0], title="the constant $c_g$ of Theorem 1", locations="Theorem 1 ('$3^{-4i_0}$')")]
    _csv(results / "errata.csv", list(ERRATA[0]), errata + ERRATA[1:])
    label = dict(CLAIMS[0], published=r"a_{\alpha,N,\gamma}", note=r"defined labels: $a_{\alpha,\gamma,N}$")
    _csv(
        results / "claims.csv",
        NEW_COLUMNS,
        [{**c, "paper": c["id"].split(":")[0]} for c in [label] + CLAIMS[1:]],
    )
    text = build_report(results, CONFIG)
    card = text.split('id="erratum-alshammari2025-thm1-constant"')[1].split("</article>")[0]
    title, where = card.split("</h5>")[0], card.split("<dt>Where</dt>")[1].split("</dd>")[0]
    row = text.split('id="claim-alshammari2025-table2-values_g1"')[1].split("</tr>")[0]
    cells = re.findall(
        r"<td[^>]*>(.*?)</td>", row, flags=re.S
    )  # id, location, quantity, quote, published, ...
    published, note = cells[4], cells[-1]
    for html_text in (title, where, published, note):
        assert "<math" in html_text and "$" not in html_text and "\\" not in html_text, html_text


def test_a_mismatch_without_an_evidence_file_links_to_its_erratum(report_file):
    text = report_file.read_text(encoding="utf-8")
    row = text.split('id="claim-alshammari2025-thm1-constant"')[1].split("</tr>")[0]
    assert '<a class="evidence" href="#erratum-alshammari2025-thm1-constant">erratum evidence</a>' in row
    assert "(ledger only)" not in text


@pytest.mark.slow
@pytest.mark.workflow
def test_the_built_report_reads_in_a_real_browser(built, browser):
    """The report of a full run: formulas typeset, every mismatch with evidence, printable, no duplicate id."""
    res = check_report(built / "results" / "report.html", browser, timeout=120)
    assert res["broken_links"] == [] and res["duplicate_ids"] == [] and res["external"] == 0
    assert res["math"] > 100 and res["raw_tex"] == [], res["raw_tex"][:10]
    assert res["mismatch_without_evidence"] == [] and res["print_cut_tables"] == [], res
    assert res["errors"] == [] and res["console"] == []
