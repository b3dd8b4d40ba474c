"""``results/errata.md`` and the README "Findings" section, generated from the errata and the ledger.

- :func:`errata_headline` -- "N errata (k false, ...), from M mismatch rows", per paper too.
- :func:`errata_markdown` -- every erratum grouped by paper and severity (where it shows, as
  printed, the correction, the evidence and the ledger rows it rests on, each with its referee
  note and the command that recomputes it), the unverifiable rows, then our findings.
- :func:`readme_findings` -- the README section between :data:`README_START` and :data:`README_END`.
- :data:`PAPER_NAMES`, :data:`CLASS_TEXT`, :data:`SEVERITY_TEXT` -- the short paper names and
  what each class and severity means.

Kept apart from :mod:`subdiv.repro.report` so that editing the HTML report does not rerun the ledger.
"""

from __future__ import annotations

__all__ = [
    "errata_markdown",
    "errata_headline",
    "readme_findings",
    "README_START",
    "README_END",
    "PAPER_NAMES",
    "CLASS_TEXT",
    "SEVERITY_TEXT",
]

PAPER_NAMES = {"pitolli2014": "Pitolli (2014)", "alshammari2025": "Alshammari et al. (2025)"}
CLASS_TEXT = {
    "false": "does not hold under the paper's own definitions",
    "inconsistent": "two places of the paper disagree",
    "typo": "a printed symbol or number is off; the paper's own method gives the correction",
    "understated": "true, and more holds",
}
SEVERITY_TEXT = {
    "statement": "a theorem, lemma or stated property",
    "proof": "a step of a proof",
    "value": "a printed value, table entry, example datum or caption",
    "notation": "a misprinted symbol, name, cross-reference or count",
}


def _dicts(rows, columns):
    return [dict(zip(columns, r)) for r in rows]


def _count_text(errata: list[dict]) -> str:
    from .referee import CLASSES

    counts = [(c, sum(e["class"] == c for e in errata)) for c in CLASSES]
    return ", ".join(f"{n} {c}" for c, n in counts if n)


def errata_headline(errata: list[dict], ledger: list[dict]) -> str:
    """One line: the errata by class, and the ledger rows they rest on.

    Parameters
    ----------
    errata : list of dict
        Rows of ``results/errata.csv`` (:data:`subdiv.repro.referee.ERRATA_COLUMNS` keys).
    ledger : list of dict
        Rows of ``results/claims.csv`` (:data:`subdiv.repro.ledger.LEDGER_COLUMNS` keys).

    Returns
    -------
    str

    Examples
    --------
    >>> errata_headline([{"class": "typo"}, {"class": "false"}],
    ...                 [{"verdict": "mismatch"}] * 3 + [{"verdict": "match"}])
    '2 errata (1 false, 1 typo), from 3 mismatch rows of 4 ledger rows.'
    """
    mism = sum(r["verdict"] == "mismatch" for r in ledger)
    word = "erratum" if len(errata) == 1 else "errata"
    inner = f" ({_count_text(errata)})" if errata else ""
    return f"{len(errata)} {word}{inner}, from {mism} mismatch rows of {len(ledger)} ledger rows."


def _paper_order(papers):
    return sorted(papers, key=lambda p: list(PAPER_NAMES).index(p) if p in PAPER_NAMES else 9)


def _md_value(text: str) -> str:
    """A published or computed value in Markdown: a code span, unless it carries ``$...$`` TeX or
    code spans of its own.

    Examples
    --------
    >>> _md_value("22/5"), _md_value(r"$22/5 \\ne 5$")
    ('`22/5`', '$22/5 \\\\ne 5$')
    """
    return text if "$" in str(text) or "`" in str(text) else f"`{text}`"


def errata_markdown(
    rows: list[list],
    findings: list[list] | None = None,
    errata: list[list] | None = None,
    notes: dict | None = None,
) -> str:
    """Markdown of every erratum, grouped by paper and severity, then the unverifiable rows and our findings.

    Parameters
    ----------
    rows : list of list
        Ledger rows in :data:`subdiv.repro.ledger.LEDGER_COLUMNS` order.
    findings : list of list, optional
        Findings rows in :data:`subdiv.repro.ledger.FINDING_COLUMNS` order.
    errata : list of list, optional
        Errata rows in :data:`subdiv.repro.referee.ERRATA_COLUMNS` order.
    notes : dict, optional
        Referee notes by claim id (:func:`subdiv.repro.referee.load_referee`).

    Returns
    -------
    str
        The text of ``results/errata.md`` (ends with one newline).

    Examples
    --------
    >>> errata_markdown([]).splitlines()[-1]
    'No erratum.'
    """
    from .ledger import FINDING_COLUMNS, LEDGER_COLUMNS
    from .referee import ERRATA_COLUMNS, SEVERITIES

    ledger = _dicts(rows, LEDGER_COLUMNS)
    by_id = {r["id"]: r for r in ledger}
    errs = _dicts(errata or [], ERRATA_COLUMNS)
    notes = notes or {}
    lines = [
        "# Errata found by ternary-repro",
        "",
        "One entry per distinct defect of a paper, most serious first (a false theorem before a misprinted "
        "digit). Each rests on ledger rows (`results/claims.csv`) that recompute it exactly or with a proof; "
        "`python -m subdiv.repro.claims <id>` recomputes one row. Classes: "
        + "; ".join(f"*{c}*: {t}" for c, t in CLASS_TEXT.items())
        + ".",
        "",
        errata_headline(errs, ledger),
        "",
    ]
    for paper in _paper_order({e["paper"] for e in errs}):
        mine = [e for e in errs if e["paper"] == paper]
        lines += [f"## {PAPER_NAMES.get(paper, paper)}: {len(mine)} errata ({_count_text(mine)})", ""]
        for sev in SEVERITIES:
            group = [e for e in mine if e["severity"] == sev]
            if not group:
                continue
            lines += [f"### {sev.capitalize()} ({SEVERITY_TEXT[sev]}): {len(group)}", ""]
            for e in group:
                lines += [
                    f"#### `{e['id']}` ({e['class']}): {e['title']}",
                    "",
                    f"- **Where**: {e['locations']}",
                    f"- **As printed**: {e['statement']}",
                    f"- **Correction**: {e['correction']}",
                    f"- **Evidence**: {e['evidence']}",
                    "- **Ledger rows**:",
                ]
                for cid in e["claims"].split():
                    r = by_id[cid]
                    where = f"; output `results/{r['evidence']}`" if r["evidence"] else ""
                    lines.append(
                        f"  - `{cid}` ({r['location']}): published {_md_value(r['published'])}, computed "
                        f"{_md_value(r['computed'])}{where}; `python -m subdiv.repro.claims {cid}`"
                    )
                    note = notes.get(cid)
                    if note:
                        lines.append(f"    - *Referee*: rebuttal: {note['rebuttal']} -- {note['outcome']}")
                lines.append("")
    if not errs:
        lines += ["No erratum.", ""]
    unv = [r for r in ledger if r["verdict"] == "unverifiable"]
    if unv:
        lines += ["## Unverifiable rows (what the paper leaves out)", ""]
        lines += [f"- `{r['id']}` ({r['location']}): {r['note'] or r['computed']}" for r in unv] + [""]
    if findings:
        lines += ["## Findings (our own discoveries, not claims of the papers)", ""]
        for f in _dicts(findings, FINDING_COLUMNS):
            lines += [
                f"- **{f['id']}** ({f['topic']}): {f['statement']}. Computed: {_md_value(f['computed'])}"
                + (f"; output `results/{f['evidence']}`" if f["evidence"] else "")
                + "."
            ]
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


README_START = "<!-- findings:start (generated by python -m subdiv.repro.readme; do not edit) -->"
README_END = "<!-- findings:end -->"


def _short(text: str, n: int = 160) -> str:
    return text if len(text) <= n else text[: n - 3].rstrip() + "..."


def readme_findings(rows: list[list], findings: list[list], errata: list[list]) -> str:
    """The README "Errata and findings" section: the errata counted by paper, the false statements named.

    Parameters
    ----------
    rows, findings, errata
        As for :func:`errata_markdown` (here all are required).

    Returns
    -------
    str
        The section from :data:`README_START` to :data:`README_END` (inclusive, with a final newline).
    """
    from .ledger import LEDGER_COLUMNS
    from .referee import ERRATA_COLUMNS, SEVERITIES

    ledger = _dicts(rows, LEDGER_COLUMNS)
    errs = _dicts(errata, ERRATA_COLUMNS)
    counts = {v: sum(r["verdict"] == v for r in ledger) for v in ("match", "mismatch", "unverifiable")}
    out = [
        README_START,
        "",
        errata_headline(errs, ledger)
        + f" The ledger has {counts['match']} matches and {counts['unverifiable']} "
        f"unverifiable rows besides, and we report {len(findings)} findings of our own (`results/findings.csv`). "
        "`results/errata.md` and the report give each erratum with its evidence.",
        "",
    ]
    for paper in _paper_order({e["paper"] for e in errs}):
        mine = [e for e in errs if e["paper"] == paper]
        by_sev = ", ".join(
            f"{sum(e['severity'] == s for e in mine)} {s}"
            for s in SEVERITIES
            if any(e["severity"] == s for e in mine)
        )
        out += [
            f"- **{PAPER_NAMES.get(paper, paper)}**: {len(mine)} errata ({_count_text(mine)}; {by_sev}). "
            "False statements: "
            + "; ".join(
                f"{e['title']} (`{e['id'].split(':', 1)[1]}`)"
                for e in mine
                if e["severity"] == "statement" and e["class"] == "false"
            )
            + "."
        ]
    out += ["", README_END]
    return "\n".join(out) + "\n"
