"""The reviewer's report: one self-contained HTML file.

- :func:`build_report` -- ``results/report.html`` from the jinja2 template
  ``subdiv/repro/templates/report.html.j2``: the errata counted first (``results/errata.csv``:
  by paper, severity and class), a table of contents, each erratum with where it shows, the
  correction, the evidence and its ledger rows, the whole ledger with a filter, every figure
  (PNG embedded) and table with the paper's caption, what was computed and links back to the
  claims it supports, the sweeps, the findings and the provenance.
- :func:`markdown_html` -- the small Markdown subset of ``errata.md``, as HTML.
- :func:`value_tex` -- a ledger value with bare TeX source (``\\mathcal{S}``) as a formula.
- :func:`anchor` -- the stable HTML ``id`` of a claim, figure, table, sweep, erratum or finding.
- :func:`evidence_anchor` -- the anchor of what shows a claim.
- :func:`read_csv` -- columns and rows of a results CSV (missing file: empty).
- :func:`table_view` -- the cells of a results table with their highlight classes.
- :data:`PAPER_NAMES`, :data:`VERDICTS`, :data:`CLASSES`, :data:`LOCATION_ARTIFACT`,
  :data:`PROPERTY_COLUMNS` -- the fixed texts and maps the report uses.

Every result file is read by column *name*: optional ledger columns (``quote``, ``class``,
``evidence``) and ``results/findings.csv`` may be missing.  Every claim, figure, table, sweep,
erratum and finding gets a stable ``id`` (:func:`anchor`), e.g.
``claim-alshammari2025-table2-values_g1``.  The output is deterministic: the same results give
byte-identical HTML.
"""

from __future__ import annotations

import base64
import csv
import html
import json
import re
from fractions import Fraction
from importlib import resources
from pathlib import Path

from .artifacts import REGISTRY, artifacts_of
from .errata import CLASS_TEXT, SEVERITY_TEXT, errata_headline
from .mathml import PARAMETER_TEX
from .referee import CLASSES as ERRATA_CLASSES
from .referee import SEVERITIES

__all__ = ["build_report", "markdown_html", "value_tex", "anchor", "read_csv", "evidence_anchor"]


PAPER_NAMES = {
    "pitolli2014": "Pitolli, Ternary shape-preserving subdivision schemes (2014)",
    "alshammari2025": "Alshammari et al., A ternary shape-preserving refinement algorithm "
    "with fourth order accuracy (2025)",
}
VERDICTS = ("mismatch", "unverifiable", "match")
CLASSES = ("typo", "false", "inconsistent", "understated")

# location segment of a claim id (``<paper>:<location>:<item>``) -> the table that shows it,
# where the segment is not itself an artifact name (figures and tables map to themselves)
LOCATION_ARTIFACT = {
    ("alshammari2025", "thm4"): "table_theorem4",
    ("alshammari2025", "ex5"): "table_examples",
    ("alshammari2025", "ex6"): "table_examples",
    ("alshammari2025", "eq8"): "table1",
    ("pitolli2014", "eq2.17"): "table_bspline_formulas",
    ("pitolli2014", "eq5.2"): "table_a_tilde_4_vs_a_gamma_6",
}


def shorten_tex(text: str, n: int) -> str:
    """``text`` cut after about ``n`` characters, never inside a ``$...$`` formula, with "..." if cut.

    Examples
    --------
    >>> shorten_tex("Fig. 1. The sequence $x^k$ after 4 iterations", 22)
    'Fig. 1. The sequence $x^k$...'
    >>> shorten_tex("short", 80)
    'short'
    """
    if len(text) <= n:
        return text
    cut, inside = 0, False
    for i, ch in enumerate(text):
        if ch == "$" and text[i - 1 : i] != "\\":
            inside = not inside
            if not inside and i + 1 >= n:
                cut = i + 1
                break
        elif not inside and i >= n and ch == " ":
            cut = i
            break
    else:
        return text
    return text[:cut].rstrip() + "..."


_TEX_COMMAND = re.compile(r"\\[A-Za-z]+")
_SCRIPT = re.compile(r"[A-Za-z0-9)}\]][_^]")
_WORD = re.compile(r"[A-Za-z]{3,}")


def value_tex(text: str) -> str:
    r"""A ledger value as text for :func:`subdiv.repro.mathml.to_html`: bare TeX source becomes a formula.

    A value with ``$...$`` is left as it is; one with a TeX command but no ``$`` (a printed label
    such as ``a_{\alpha,N,\gamma}``), or with a sub- or superscript and no word or code span
    (``i > i_0``, ``D^2R_B g^{i+1}``), is one formula; any other value is prose.

    Examples
    --------
    >>> value_tex(r"a_{\alpha,N,\gamma}"), value_tex("i > i_0")
    ('$a_{\\alpha,N,\\gamma}$', '$i > i_0$')
    >>> value_tex("3/7"), value_tex(r"C^2 at $\mu = 1$"), value_tex("a_gamma_n")
    ('3/7', 'C^2 at $\\mu = 1$', 'a_gamma_n')
    """
    if "$" in text or "`" in text:
        return text
    if _TEX_COMMAND.search(text) or (_SCRIPT.search(text) and not _WORD.search(text)):
        return f"${text}$"
    return text


def _rational_tex(value: str) -> str:
    """A rational written ``p/q`` as TeX (``\\frac``); other text unchanged."""
    num, slash, den = value.partition("/")
    if not slash:
        return value
    sign = "-" if num.startswith("-") else ""
    return f"{sign}\\frac{{{num.lstrip('-')}}}{{{den}}}"


def anchor(kind: str, *parts: str) -> str:
    """A stable HTML id from a kind and name parts.

    Parameters
    ----------
    kind : str
        ``claim``, ``fig``, ``table``, ``sweep``, ``erratum``, ``finding``, ...
    *parts : str
        The names (a claim id, paper and artifact, ...).

    Returns
    -------
    str
        Lower case, every run of characters other than ``[a-z0-9_]`` replaced by ``-``:
        ``anchor("claim", "alshammari2025:table2:values_g1")`` is
        ``claim-alshammari2025-table2-values_g1``.

    Examples
    --------
    >>> anchor("fig", "pitolli2014", "fig1")
    'fig-pitolli2014-fig1'
    >>> anchor("erratum", "pitolli2014:eq5.1:c2")
    'erratum-pitolli2014-eq5-1-c2'
    """
    text = "-".join(str(p) for p in (kind,) + parts)
    return re.sub(r"[^a-z0-9_]+", "-", text.lower()).strip("-")


def read_csv(path: str | Path) -> tuple[list[str], list[dict]]:
    """Columns and rows of a CSV file with a header.

    Parameters
    ----------
    path : str or Path
        The CSV file (with a header row).

    Returns
    -------
    tuple of (list of str, list of dict)
        The column names and the rows as dicts (missing cells ``""``); ``([], [])`` if the file
        does not exist.
    """
    path = Path(path)
    if not path.is_file():
        return [], []
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        rows = [{k: (v if v is not None else "") for k, v in row.items() if k is not None} for row in reader]
        return list(reader.fieldnames or []), rows


_INLINE = [
    (re.compile(r"`([^`]+)`"), r"<code>\1</code>"),
    (re.compile(r"\*\*([^*]+)\*\*"), r"<strong>\1</strong>"),
    (re.compile(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])"), r"<em>\1</em>"),
    (re.compile(r"\[([^\]]+)\]\((#[A-Za-z0-9_\-]+)\)"), r'<a href="\2">\1</a>'),
]


def _inline(text: str) -> str:
    out = []
    # code spans first, so that * and _ inside them stay literal
    for i, piece in enumerate(re.split(r"(`[^`]+`)", text)):
        if i % 2:
            out.append("<code>" + html.escape(piece[1:-1]) + "</code>")
        else:
            s = html.escape(piece, quote=False)
            for pattern, repl in _INLINE[1:]:
                s = pattern.sub(repl, s)
            out.append(s)
    return "".join(out)


def markdown_html(text: str, heading_id=None, shift: int = 0) -> str:
    """The Markdown subset of ``errata.md`` as HTML.

    Handles ``#`` headings, ``-``/``*`` lists, paragraphs, ```` `code` ````, ``**bold**``,
    ``*em*`` and ``[text](#anchor)`` links; all text is escaped.

    Parameters
    ----------
    text : str
        The Markdown.
    heading_id : callable, optional
        ``heading_id(text)`` gives each heading its ``id`` attribute; no ids if None.
    shift : int, optional
        How many levels to lower every heading (``#`` becomes ``<h{1+shift}>``, at most ``<h6>``).

    Returns
    -------
    str
        The HTML, blocks separated by newlines.

    Examples
    --------
    >>> markdown_html("## a:b:c\\n\\n- **Where**: `x<1`", heading_id=lambda t: "e-" + t[:1])
    '<h2 id="e-a">a:b:c</h2>\\n<ul>\\n<li><strong>Where</strong>: <code>x&lt;1</code></li>\\n</ul>'
    """
    out, para, items = [], [], []

    def flush():
        if para:
            out.append("<p>" + _inline(" ".join(para)) + "</p>")
            para.clear()
        if items:
            out.append("<ul>\n" + "\n".join(f"<li>{_inline(i)}</li>" for i in items) + "\n</ul>")
            items.clear()

    for line in text.splitlines():
        stripped = line.strip()
        m = re.match(r"(#{1,6})\s+(.*)", stripped)
        if m:
            flush()
            level = min(6, len(m.group(1)) + shift)
            title = m.group(2).strip()
            hid = heading_id(title) if heading_id else None
            attr = f' id="{html.escape(hid)}"' if hid else ""
            out.append(f"<h{level}{attr}>{_inline(title)}</h{level}>")
        elif re.match(r"[-*]\s+", stripped):
            if para:
                flush()
            items.append(re.sub(r"^[-*]\s+", "", stripped))
        elif not stripped:
            flush()
        elif items and line.startswith((" ", "\t")):
            items[-1] += " " + stripped
        else:
            if items:
                flush()
            para.append(stripped)
    flush()
    return "\n".join(out)


def _number(text: str):
    """A printed number as a Fraction (decimals exactly), or None."""
    s = text.strip().replace("\u2212", "-")
    if not s or s in ("-", "+"):
        return None
    try:
        if "/" in s:
            return Fraction(s)
        return Fraction(s)  # Fraction parses decimals and exponents exactly
    except (ValueError, ZeroDivisionError):
        return None


def _significant(text: str) -> int:
    mantissa = re.split(r"[eE]", text.strip().lstrip("+-"))[0].replace(".", "").lstrip("0")
    return max(1, len(mantissa))


def _agrees(published: str, computed: str):
    """True/False when both are comparable, None otherwise.  A printed decimal agrees with a
    computed number that rounds to it at the printed number of significant digits."""
    if published.strip() == computed.strip():
        return True
    p, c = _number(published), _number(computed)
    if p is None or c is None:
        return None
    if p == c:
        return True
    if "/" in published or p == 0:
        return False
    digits = _significant(published)
    return float(f"{float(c):.{digits - 1}e}") == float(f"{float(p):.{digits - 1}e}")


def _ratio(published: str, computed: str) -> str:
    p, c = _number(published), _number(computed)
    if p is None or c is None or p == 0:
        return ""
    return f"{float(c / p):.4g}"


def _pairs(columns: list[str]) -> dict[str, str]:
    """computed column -> the published column it is printed beside (``published X``/``computed X``,
    ``printed X``/``computed X``, or ``published``/``computed``)."""
    pairs = {}
    for col in columns:
        m = re.match(r"(published|printed)(.*)$", col.strip(), re.I)
        if not m:
            continue
        suffix = m.group(2)
        for other in columns:
            o = re.match(r"(computed|recomputed)(.*)$", other.strip(), re.I)
            if o and o.group(2).strip() == suffix.strip():
                pairs[other] = col
    return pairs


def table_view(columns: list[str], rows: list[dict]) -> dict:
    """The cells of a results table with the classes that highlight them in the report.

    A cell of a computed column that disagrees with the published column printed beside it gets
    ``bad`` (and a note with the printed value and the ratio computed/published); every
    ``ratio*`` column gets ``ratio``, and ``bad`` when the ratio is not within 2 % of 1; a row
    whose verdict is a mismatch gets ``bad``, an unverifiable one ``unk``.

    Parameters
    ----------
    columns : list of str
        The table's columns.
    rows : list of dict
        Its rows (as from :func:`read_csv`).

    Returns
    -------
    dict
        ``columns``, ``rows`` (each ``{"cells": [{"value", "cls", "note"}], "cls"}``) and
        ``n_bad`` (the number of disagreeing cells).

    Examples
    --------
    >>> view = table_view(["published x", "computed x"], [{"published x": "1", "computed x": "2"}])
    >>> view["n_bad"], view["rows"][0]["cells"][1]
    (1, {'value': '2', 'cls': 'bad', 'note': 'printed 1; ratio 2'})
    """
    pairs = _pairs(columns)
    out_rows = []
    n_bad = 0
    for row in rows:
        cells = []
        values = [row.get(c, "") for c in columns]
        row_bad = any(v == "mismatch" or v.startswith("MISMATCH") for v in values)
        row_unk = "unverifiable" in values
        for col in columns:
            value = row.get(col, "")
            cls, note = [], ""
            if col in pairs:
                ok = _agrees(row.get(pairs[col], ""), value)
                if ok is False:
                    cls.append("bad")
                    ratio = _ratio(row.get(pairs[col], ""), value)
                    note = f"printed {row.get(pairs[col], '')}" + (f"; ratio {ratio}" if ratio else "")
                    n_bad += 1
            if re.match(r"ratio", col.strip(), re.I):
                cls.append("ratio")
                r = _number(value)
                if r is not None and abs(r - 1) > Fraction(1, 50):
                    cls.append("bad")
            cells.append({"value": value, "cls": " ".join(cls), "note": note})
        out_rows.append({"cells": cells, "cls": "bad" if row_bad else ("unk" if row_unk else "")})
    return {"columns": columns, "rows": out_rows, "n_bad": n_bad}


def _b64(path: Path) -> str:
    return base64.b64encode(path.read_bytes()).decode("ascii")


def evidence_anchor(claim: dict, artifacts: dict[str, str]) -> tuple[str, str]:
    """The anchor and label of the figure, table or JSON file that shows a claim.

    Parameters
    ----------
    claim : dict
        A ledger row (``id`` and optional ``evidence``).
    artifacts : dict of str to str
        Result paths (relative to ``results/``, with or without suffix) and artifact keys
        (``<paper>/<name>``) -> their anchors.

    Returns
    -------
    tuple of (str, str)
        ``(anchor, label)``: from the ``evidence`` file if given (anchor ``""`` if nothing shows
        it), else from the claim id's location (:data:`LOCATION_ARTIFACT`); ``("", "")`` if none.

    Examples
    --------
    >>> evidence_anchor({"id": "pitolli2014:fig1:x"}, {"pitolli2014/fig1": "fig-pitolli2014-fig1"})
    ('fig-pitolli2014-fig1', 'pitolli2014/fig1')
    """
    evidence = (claim.get("evidence") or "").strip()
    if evidence:
        key = evidence.split("#")[0]
        if key in artifacts:
            return artifacts[key], evidence
        stem = re.sub(r"\.[A-Za-z0-9]+$", "", key)
        for candidate in (stem, stem.rsplit("/", 1)[0]):
            if candidate in artifacts:
                return artifacts[candidate], evidence
        return "", evidence
    parts = claim.get("id", "").split(":")
    if len(parts) >= 2:
        paper, loc = parts[0], parts[1]
        name = LOCATION_ARTIFACT.get((paper, loc), loc)
        key = f"{paper}/{name}"
        if key in artifacts:
            return artifacts[key], key
    return "", ""


# claim kinds (config/claims.yaml) whose computed value is a column of the paper's table_properties
PROPERTY_COLUMNS = {
    ("property", "bell_shaped"): "bell-shaped",
    ("property", "satisfies_sum_rules"): "sum rules",
    ("smoothness", None): "certified $C^k$",
    ("support", None): "support",
    ("reproduction_degree", None): "reproduction degree",
}


def _properties_anchor(spec: dict, paper: str, properties: dict) -> str:
    """Anchor of ``table_properties`` if it shows the claim's property for every mask it names."""
    column = PROPERTY_COLUMNS.get((spec.get("kind"), spec.get("property")))
    table = properties.get(paper)
    masks = [m for m in [spec.get("mask")] + list(spec.get("masks") or []) if m]
    if not column or not table or not masks:
        return ""
    columns, names, aid = table
    return aid if column in columns and all(m in names for m in masks) else ""


def _flatten(obj, prefix=""):
    if isinstance(obj, dict):
        for k in sorted(obj):
            yield from _flatten(obj[k], f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(obj, list) and all(not isinstance(v, (dict, list)) for v in obj):
        yield prefix, ", ".join(str(v) for v in obj)
    else:
        yield prefix, obj if not isinstance(obj, (dict, list)) else json.dumps(obj, sort_keys=True)


def _cap(caps: dict, name: str) -> dict:
    entry = caps.get(name) or {}
    return {k: str(entry.get(k, "") or "") for k in ("caption", "computed", "choice")}


def _sweep_caption(spec: dict) -> str:
    grid = spec.get("grid", {})
    axes = []
    for name, g in grid.items() if isinstance(grid, dict) else []:
        if isinstance(g, dict) and "from" in g:
            axes.append(f"{name} from {g['from']} to {g['to']} step {g['step']}")
        elif isinstance(g, dict) and "values" in g:
            axes.append(f"{name} in {{{', '.join(str(v) for v in g['values'])}}}")
    compute = [
        c if isinstance(c, str) else "keeps " + ", ".join(c.get("keeps", [])) for c in spec.get("compute", [])
    ]
    text = f"Family {spec.get('family', '?')}; " + "; ".join(axes)
    if compute:
        text += f". Computed per point: {', '.join(compute)}."
    return text


# ---------------------------------------------------------------------------------------- report


def _evidence_file(row: dict, results: Path, evidence_files: dict[str, str]) -> str:
    """Anchor of the row's ``evidence`` file shown in the report's appendix (JSON/CSV/MD below
    ``results/``), recorded in ``evidence_files``; ``""`` if there is none."""
    ev = (row.get("evidence") or "").strip()
    if not (ev and (results / ev).is_file() and ev.endswith((".json", ".csv", ".md"))):
        return ""
    evidence_files[ev] = anchor("file", ev)
    return evidence_files[ev]


def _link(artifacts: dict[str, str], aid: str, stem: str, exts=("", ".csv", ".png", ".pdf")) -> str:
    """Point ``stem`` and its files (``results/`` paths) at the anchor ``aid``; returns ``aid``."""
    for ext in exts:
        artifacts[f"{stem}{ext}"] = aid
    return aid


def build_report(
    results_dir: str | Path, config: dict, tables: dict | None = None, tex_failures: list | None = None
) -> str:
    """The HTML text of the reviewer's report (deterministic: sorted inputs, no timestamps).

    Parameters
    ----------
    results_dir : str or Path
        The ``results/`` tree the workflow wrote (ledger, findings, figures, tables, sweeps,
        errata, provenance; optional files may be missing).
    config : dict
        The workflow config; ``config["_captions"]`` the contents of ``config/captions.yaml``,
        ``config["_sweeps"]`` the enabled sweeps of ``config/sweeps.yaml`` and
        ``config["_claims"]`` maps claim ids to their entries of ``config/claims.yaml`` (``kind``,
        ``property``, ``mask``/``masks``, ``result``), used to link a claim without an
        ``evidence`` column to what shows it (all optional).
    tables : dict, optional
        The published tables of ``config/claims.yaml``; accepted for compatibility and not
        needed: every table CSV carries its published columns.
    tex_failures : list, optional
        Receives every formula that could not be typeset (:class:`subdiv.repro.mathml.TexFailure`;
        it is shown as its TeX source): the caller reports them as build warnings.

    Returns
    -------
    str
        The self-contained HTML (figures embedded as PNG data).
    """
    import jinja2
    import markupsafe

    from .mathml import to_html

    results = Path(results_dir)
    captions = config.get("_captions", {}) or {}
    sweep_specs = config.get("_sweeps", {}) or {}
    claim_specs = config.get("_claims", {}) or {}
    properties: dict[str, tuple] = {}
    papers = [p for p in config.get("papers", []) if any(paper == p for paper, _ in REGISTRY)]

    # ----- artifacts (figures, tables, sweeps, extra JSON) and their anchors
    artifacts: dict[str, str] = {}
    paper_sections = []
    for paper in papers:
        caps = captions.get(paper, {}) or {}
        figs, tabs = [], []
        for fig in (a.name for a in artifacts_of(paper, "figure")):
            png = results / paper / f"{fig}.png"
            js = results / paper / f"{fig}.json"
            aid = anchor("fig", paper, fig)
            for key in (f"{paper}/{fig}", f"{paper}/{fig}.png", f"{paper}/{fig}.pdf", f"{paper}/{fig}.json"):
                artifacts[key] = aid
            figs.append(
                {
                    "id": aid,
                    "key": f"{paper}/{fig}",
                    "name": fig,
                    "paper": paper,
                    "cap": _cap(caps, fig),
                    "png": _b64(png) if png.is_file() else "",
                    "png_name": f"{paper}/{fig}.png",
                    "json": json.dumps(json.loads(js.read_text(encoding="utf-8")), indent=1, sort_keys=True)
                    if js.is_file()
                    else "",
                }
            )
        tables = artifacts_of(paper, "table", "table_with_summary", "table2")  # Table 2 first: registry order
        for artifact in tables:
            table = artifact.name
            path = results / paper / f"{table}.csv"
            if not path.is_file():
                continue
            aid = anchor("table", paper, table)
            for out in [f"results/{artifact.key}", *artifact.outputs(), f"results/{artifact.key}.json"]:
                artifacts[out[len("results/") :]] = aid
            columns, rows = read_csv(path)
            if table == "table_properties":
                properties[paper] = (columns, {r.get("mask", "") for r in rows}, aid)
            extras = [results / paper / f"{table}{suffix}.json" for suffix in ("", "_fit")]
            extras = [p for p in extras if p.is_file()]
            fit, jsons = [], []
            for extra in extras:
                data = json.loads(extra.read_text(encoding="utf-8"))
                artifacts[f"{paper}/{extra.name}"] = aid
                jsons.append(
                    {"name": f"{paper}/{extra.name}", "text": json.dumps(data, indent=1, sort_keys=True)}
                )
                cfit = data.get("fit_published_to_C_81^-i0") if isinstance(data, dict) else None
                for k, v in sorted((cfit or {}).items()):
                    if isinstance(v, dict):
                        fit.append(
                            f"{k}: C = {v.get('C')} (max relative deviation {v.get('max_ratio_deviation')})"
                        )
            plot = results / paper / f"{table}.png"
            tabs.append(
                {
                    "id": aid,
                    "key": f"{paper}/{table}",
                    "name": table,
                    "paper": paper,
                    "cap": _cap(caps, table),
                    "view": table_view(columns, rows),
                    "fit": fit,
                    "csv_name": f"{paper}/{table}.csv",
                    "jsons": jsons,
                    "png": _b64(plot) if plot.is_file() else "",
                    "png_name": f"{paper}/{table}.png",
                }
            )
        paper_sections.append(
            {
                "paper": paper,
                "id": anchor("paper", paper),
                "title": PAPER_NAMES.get(paper, paper),
                "figures": figs,
                "tables": tabs,
            }
        )
    sweeps = []
    for csv_path in sorted((results / "sweeps").glob("*.csv")):  # nothing if the folder is absent
        name = csv_path.stem
        aid = _link(artifacts, anchor("sweep", name), f"sweeps/{name}")
        png = csv_path.with_suffix(".png")
        columns, rows = read_csv(csv_path)
        spec = sweep_specs.get(name, {}) or {}
        sweeps.append(
            {
                "id": aid,
                "key": f"sweeps/{name}",
                "name": name,
                "png": _b64(png) if png.is_file() else "",
                "png_name": f"sweeps/{name}.png",
                "caption": _sweep_caption(spec) if spec else "",
                "claims": [c.get("label", "") for c in spec.get("claims", [])],
                "view": table_view(columns, rows),
            }
        )

    reg_dir = results / "regularity"
    regularity = [
        {
            "id": _link(artifacts, anchor("regularity", png.stem), f"regularity/{png.stem}"),
            "name": png.stem,
            "png": _b64(png),
            "png_name": f"regularity/{png.name}",
        }
        for png in sorted(reg_dir.glob("*.png"))
    ]
    regularity_ranges = None
    if (reg_dir / "exact_ranges.csv").is_file():
        columns, rows = read_csv(reg_dir / "exact_ranges.csv")
        regularity_ranges = {"id": anchor("regularity", "exact_ranges"), "view": table_view(columns, rows)}
        for ext in (".csv", ".json"):
            artifacts[f"regularity/exact_ranges{ext}"] = regularity_ranges["id"]
    regularity_closed_form = None
    if (reg_dir / "closed_form.json").is_file():
        regularity_closed_form = {
            "id": anchor("regularity", "closed_form"),
            "tables": [
                dict(
                    t,
                    param_tex=PARAMETER_TEX.get(t["param"], t["param"]),
                    scan_tex=[_rational_tex(v) for v in t["scan"]],
                )
                for t in json.loads((reg_dir / "closed_form.json").read_text(encoding="utf-8"))
            ],
        }
        for ext in (".csv", ".json", ".md"):
            artifacts[f"regularity/closed_form{ext}"] = regularity_closed_form["id"]

    # ----- ledger, findings, errata
    ledger_cols, ledger = read_csv(results / "claims.csv")
    has_class = "class" in ledger_cols
    has_quote = "quote" in ledger_cols
    errata = []
    if (results / "errata.csv").is_file():
        _, errata_rows = read_csv(results / "errata.csv")
        for e in errata_rows:
            errata.append(
                {
                    **e,
                    "anchor": anchor("erratum", e["id"]),
                    "rows": e["claims"].split(),
                    "paper_title": PAPER_NAMES.get(e["paper"], e["paper"]),
                    "locations_list": [x for x in e["locations"].split("; ") if x],
                }
            )
    erratum_anchor = {e["id"]: e["anchor"] for e in errata}
    evidence_files = {}
    supports: dict[str, list[dict]] = {}
    claims = []
    for row in sorted(ledger, key=lambda r: r.get("id", "")):
        paper = row.get("paper") or row.get("id", "").split(":")[0]
        verdict = row.get("verdict", "")
        cls = (row.get("class") or "").strip()
        target, label = evidence_anchor(row, artifacts)
        spec = claim_specs.get(row.get("id", ""), {}) or {}
        result = spec.get("result")
        if not target and not (row.get("evidence") or "").strip():
            target = _properties_anchor(spec, paper, properties)
            label = f"{paper}/table_properties" if target else label
        if not (row.get("evidence") or "").strip() and result and "_" in result:
            paper_r, name_r = result.split("_", 1)
            for key in (f"{paper_r}/{name_r}", f"{paper_r}/{name_r}.json"):
                if key in artifacts:
                    target, label = artifacts[key], key
                    break
        target = target or _evidence_file(row, results, evidence_files)
        claim = {
            **{k: row.get(k, "") for k in ("id", "location", "quantity", "published", "computed", "note")},
            "paper": paper,
            "verdict": verdict,
            "class": cls,
            "quote": row.get("quote", "") if has_quote else "",
            "anchor": anchor("claim", row.get("id", "")),
            "evidence": target,
            "evidence_label": label,
            "erratum_id": row.get("erratum", ""),
            "erratum": erratum_anchor.get(row.get("erratum", ""), ""),
        }
        claims.append(claim)
        if target:
            supports.setdefault(target, []).append(claim)
    findings_cols, findings_rows = read_csv(results / "findings.csv")
    findings = []
    for row in sorted(findings_rows, key=lambda r: r.get("id", "")):
        target, label = evidence_anchor(row, artifacts) if row.get("evidence") else ("", "")
        ev = (row.get("evidence") or "").strip()
        target = target or _evidence_file(row, results, evidence_files)
        findings.append(
            {
                **{k: row.get(k, "") for k in ("id", "topic", "statement", "computed", "note")},
                "anchor": anchor("finding", row.get("id", "")),
                "evidence": target,
                "evidence_label": label or ev,
            }
        )
    files = [
        {"name": ev, "id": aid, "text": (results / ev).read_text(encoding="utf-8")}
        for ev, aid in sorted(evidence_files.items())
    ]

    # ----- counts and grouping
    count_rows = []
    for paper in papers + sorted({c["paper"] for c in claims} - set(papers)):
        mine = [c for c in claims if c["paper"] == paper]
        count_rows.append(
            {
                "paper": paper,
                "title": PAPER_NAMES.get(paper, paper),
                "counts": {v: sum(c["verdict"] == v for c in mine) for v in VERDICTS},
                "classes": {
                    k: sum(c["class"] == k for c in mine if c["verdict"] == "mismatch") for k in CLASSES
                },
                "total": len(mine),
            }
        )
    totals = {v: sum(c["verdict"] == v for c in claims) for v in VERDICTS}
    # the ledger in groups: mismatches first (by paper, then class), then unverifiable, then matches
    all_papers = [r["paper"] for r in count_rows]
    ledger_groups = []
    for paper in all_papers:
        mis = [c for c in claims if c["paper"] == paper and c["verdict"] == "mismatch"]
        order = list(CLASSES) + sorted({c["class"] for c in mis} - set(CLASSES) - {""}) + [""]
        for k in order:
            group = [c for c in mis if c["class"] == k]
            if group:
                title = (
                    f"mismatch ({k})" if k else ("mismatch" if not has_class else "mismatch (unclassified)")
                )
                ledger_groups.append({"paper": paper, "verdict": "mismatch", "title": title, "claims": group})
    for verdict in ("unverifiable", "match"):
        for paper in all_papers:
            group = [c for c in claims if c["paper"] == paper and c["verdict"] == verdict]
            if group:
                ledger_groups.append({"paper": paper, "verdict": verdict, "title": verdict, "claims": group})
    rest = [c for c in claims if c["verdict"] not in VERDICTS]
    if rest:
        ledger_groups.append({"paper": "", "verdict": "other", "title": "other verdicts", "claims": rest})

    by_claim = {c["id"]: c for c in claims}
    for e in errata:
        e["ledger"] = [by_claim[cid] for cid in e["rows"] if cid in by_claim]
    errata_counts = []
    for paper in all_papers:
        mine = [e for e in errata if e["paper"] == paper]
        errata_counts.append(
            {
                "paper": paper,
                "title": PAPER_NAMES.get(paper, paper),
                "total": len(mine),
                "rows": sum(len(e["rows"]) for e in mine),
                "classes": {k: sum(e["class"] == k for e in mine) for k in ERRATA_CLASSES},
                "severities": {k: sum(e["severity"] == k for e in mine) for k in SEVERITIES},
            }
        )
    errata_groups = [
        {
            "paper": paper,
            "title": PAPER_NAMES.get(paper, paper),
            "severity": sev,
            "severity_text": SEVERITY_TEXT[sev],
            "errata": [e for e in errata if e["paper"] == paper and e["severity"] == sev],
        }
        for paper in all_papers
        for sev in SEVERITIES
    ]
    errata_groups = [g for g in errata_groups if g["errata"]]
    prov_path = results / "provenance.json"
    provenance = (
        list(_flatten(json.loads(prov_path.read_text(encoding="utf-8")))) if prov_path.is_file() else []
    )

    tpl_dir = resources.files("subdiv.repro") / "templates"
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(tpl_dir)),
        autoescape=True,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
    )
    env.filters["anchor"] = lambda s, kind: anchor(kind, s)
    failures = tex_failures if tex_failures is not None else []

    def tex(text):
        """The papers' TeX as MathML; a formula that does not convert stays as readable source."""
        out, failed = to_html(str(text or ""), warn=False)
        failures.extend(failed)
        return markupsafe.Markup(out)

    env.filters["tex"] = tex
    env.filters["tex_value"] = lambda text: tex(value_tex(str(text or "")))
    env.filters["short_tex"] = lambda text, n: tex(shorten_tex(str(text or ""), n))
    return env.get_template("report.html.j2").render(
        style=(tpl_dir / "report.css").read_text(encoding="utf-8"),
        papers=paper_sections,
        sweeps=sweeps,
        regularity=regularity,
        regularity_ranges=regularity_ranges,
        regularity_closed_form=regularity_closed_form,
        table2_anchor=next(
            (t["id"] for sec in paper_sections for t in sec["tables"] if t["name"] == "table2"), ""
        ),
        ledger_groups=ledger_groups,
        count_rows=count_rows,
        totals=totals,
        has_class=has_class,
        has_quote=has_quote,
        classes=CLASSES,
        findings=findings,
        provenance=provenance,
        files=files,
        supports=supports,
        paper_ids=[r["paper"] for r in count_rows],
        paper_names=PAPER_NAMES,
        errata=errata,
        errata_counts=errata_counts,
        errata_groups=errata_groups,
        errata_classes=ERRATA_CLASSES,
        severities=SEVERITIES,
        class_text=CLASS_TEXT,
        errata_headline=errata_headline(errata, claims),
    )
