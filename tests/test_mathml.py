"""The papers' TeX as HTML with MathML (subdiv.repro.mathml): structure of what converts, the
failure path (escaped source, a warning, a returned failure), escaping of the prose, and every
quote of config/claims.yaml and statement of config/referee/*.yaml; the referee's own prose (errata,
notes, coverage) writes its mathematics as TeX."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

pytest.importorskip(
    "latex2mathml", reason="latex2mathml is a core dependency (pyproject.toml); not installed here"
)

from subdiv.repro import mathml
from subdiv.repro.mathml import (
    TexConversionError,
    TexConversionWarning,
    formula_to_mathml,
    split_math,
    to_html,
)

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = [ROOT / "config" / "claims.yaml", *sorted((ROOT / "config" / "referee").glob("*.yaml"))]
M = "{http://www.w3.org/1998/Math/MathML}"


def _math(html: str) -> list[ET.Element]:
    """The <math> elements of an HTML string, parsed as XML (so each must be well formed)."""
    return [ET.fromstring(m) for m in re.findall(r"<math\b.*?</math>", html, re.DOTALL)]


def _text(el: ET.Element) -> str:
    return "".join(el.itertext())


def test_inline_formula_structure():
    html, failures = to_html(r"the mask $S_{a_{\gamma,2}}$ is $C^1$")
    assert failures == []
    first, second = _math(html)
    assert first.get("display") == "inline"
    sub = first.find(f".//{M}msub")
    assert sub is not None and sub[0].text == "S"
    assert sub.find(f".//{M}msub/{M}mi").text == "a" and "γ" in _text(sub)
    assert second.find(f".//{M}msup/{M}mi").text == "C" and second.find(f".//{M}msup/{M}mn").text == "1"
    assert html.startswith("the mask <math") and " is <math" in html


@pytest.mark.parametrize(
    "tex, tag, needle",
    [
        (r"S_{\mathbf{d}} \Delta \lambda = \Delta (S_{\mathbf{a}} \lambda), \tag{2.11}", "2.11", "Δ"),
        (
            r"b_{\alpha,N} = \frac{1}{3^N} \sum_{\beta=\lceil(\alpha+1)/2\rceil}^{\alpha} \binom{N+1}{\beta} \tag{2.17}",
            "2.17",
            "⌈",
        ),
    ],
)
def test_display_formula_with_tag(tex, tag, needle):
    html, failures = to_html(f"$${tex}$$")
    assert failures == []
    assert html.startswith('<span class="math-display"><math') and html.endswith(
        f'<span class="math-tag">({tag})</span></span>'
    )
    (el,) = _math(html)
    assert el.get("display") == "block" and needle in _text(el)
    assert "tag" not in _text(el) and f"({tag})" not in _text(el)  # the label is outside the formula


@pytest.mark.parametrize(
    "tex, needle",
    [
        (r"\mathbb{Z}", "ℤ"),
        (r"\mathcal{C}^2", "𝒞"),
        (r"\left\{ \frac{1}{27}, \dots \right\}", "…"),
        (r"\lceil x \rceil", "⌈"),
        (r"\text{for } n \in \mathbb{Z}", "for"),
        (r"\tilde{\mathbf{a}}", "~"),
        (r"\begin{cases} 1 & n = 0 \\ 0 & \text{otherwise} \end{cases}", "otherwise"),
        (r"\begin{aligned} a &= b \\ c &= d \end{aligned}", "="),
        (r"\|R_A^\infty g^0 - g\|_\infty", "∞"),
        (r"\varphi_{\mathbf{a}}^{(\ell)} \label{x} \nonumber", "ℓ"),
    ],
)
def test_constructs_of_the_papers_convert(tex, needle):
    out = formula_to_mathml(tex)
    (el,) = _math(out)  # well-formed XML: no bare '&' (alignment) left
    assert needle in _text(el) and "\\" not in _text(el)


def test_cases_are_a_table():
    (el,) = _math(formula_to_mathml(r"\begin{cases} a & x < 0 \\ b & x \geq 0 \end{cases}"))
    assert len(el.findall(f".//{M}mtr")) == 2


@pytest.mark.parametrize(
    "tex, reason",
    [
        (r"\frac{1}{2", "unbalanced braces"),
        (r"x^", "MissingSuperScriptOrSubscriptError"),
        (r"\frobnicate{x}", r"unknown command \frobnicate"),
        (r"\left( a", "ExtraLeftOrMissingRightError"),
        ("  ", "empty"),
    ],
)
def test_failures_raise(tex, reason):
    with pytest.raises(TexConversionError, match=re.escape(reason)):
        formula_to_mathml(tex)


def test_failure_is_shown_as_source_warned_and_returned():
    text = r"ok $a$, bad $\frobnicate{x} < 1$ & $$x^$$"
    with pytest.warns(TexConversionWarning) as record:
        html, failures = to_html(text)
    assert len(record) == 2 and "frobnicate" in str(record[0].message)
    assert [(f.tex, f.display) for f in failures] == [(r"\frobnicate{x} < 1", False), ("x^", True)]
    assert "unknown command" in failures[0].reason
    assert (
        r'<code class="tex-failed" title="unknown command \frobnicate">$\frobnicate{x} &lt; 1$</code>' in html
    )
    assert '<code class="tex-failed" title="MissingSuperScriptOrSubscriptError">$$x^$$</code>' in html
    assert " &amp; " in html and len(_math(html)) == 1


def test_failures_can_be_collected_without_warnings():
    html, failures = to_html(r"$x^$", warn=False)  # filterwarnings=error: no warning escapes
    assert len(failures) == 1 and "tex-failed" in html


def test_prose_is_escaped():
    html, failures = to_html('a < b & "c" $x < y \\& z$ <script>')
    assert failures == []
    prose = re.sub(r"<math\b.*?</math>", "", html, flags=re.DOTALL)
    assert prose == "a &lt; b &amp; &quot;c&quot;  &lt;script&gt;"
    (el,) = _math(html)
    assert "<" in _text(el) and "&" in _text(el)
    assert to_html(r"costs \$5")[0] == "costs $5"


def test_prose_renderer_is_pluggable():
    html, _ = to_html("*a* $x$ *b*", text_html=lambda s: s.replace("*", "!"))
    assert html.startswith("!a! <math") and html.endswith("</math> !b!")


@pytest.mark.parametrize(
    "text, expect",
    [
        # a quote that ends inside a display formula (with a \left whose \right was cut)
        (r"$$L_1(a) = \frac{(1+a+a^2)^4}{3^4} \left(\frac{1}{a^3}(7\psi_0 - 4)", [(True, True, True)]),
        # a quote that starts inside one
        (
            r"\frac{1}{3} \right\} \equiv \mathbf{b}_3$$ is the mask",
            [(True, True, True), (False, False, False)],
        ),
        # a part of a display formula without delimiters
        (r"\nabla(D^3 g^{i+1})_{3n+1} = 0, \\ \nabla(D^3 g^{i+1})_{3n+2} = 0.", [(True, False, True)]),
        # joined parts: prose, then a cut formula
        (
            r"parameter $\psi_0$ [...] \frac{\tau}{81} 3^{-2i_0}",
            [
                (False, False, False),
                (True, False, False),
                (False, False, False),
                (False, False, False),
                (False, False, False),
                (True, False, True),
            ],
        ),
        # prose with a stray command and a markdown table row stay prose
        (r"similarly done for odd rules. \square", [(False, False, False)]),
        ("| 3^{-2} | 1.17×10^{-6} | 4.0 |", [(False, False, False)]),
    ],
)
def test_fragments(text, expect):
    segments = split_math(text)
    assert [(s.math, s.display, s.fragment) for s in segments] == expect
    html, failures = to_html(text)
    assert failures == [] and "$" not in re.sub(r"<[^>]+>", "", html)


def test_segments_give_back_the_text():
    text = r"a $x$ b $$y$$ c … $z$ [...] \frac{1}{2}"
    rebuilt = "".join(
        ("$$" if s.display else "$") * (s.math and not s.fragment)
        + s.text
        + ("$$" if s.display else "$") * (s.math and not s.fragment)
        for s in split_math(text)
    )
    assert rebuilt == text


def _config_texts():
    return mathml._texts(CONFIGS)


def test_every_quote_and_statement_converts():
    """All formulas of the claims' quotes and the referee statements convert, and no '$' is left."""
    texts = _config_texts()
    assert len(texts) > 250
    n_math = 0
    for where, text in texts:
        html, failures = to_html(text, warn=False)
        assert failures == [], f"{where}: {[str(f) for f in failures]}"
        n_math += len(_math(html))  # each one well formed
        assert "$" not in re.sub(r"<[^>]+>", "", html), f"{where}: a '$' is left: {html[:200]}"
    assert n_math > 300


def test_survey_command(capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    assert mathml.main([]) == 0
    assert re.search(r"\d+ texts, \d+ formulas, 0 shown as source", capsys.readouterr().out)


# ---- figures: matplotlib mathtext (subdiv.plotting.tex_label, the titles of subdiv.repro) ----


def _mathtext_renders(text: str) -> None:
    """Parse every ``$...$`` of a figure text with matplotlib's mathtext (raises on bad TeX)."""
    from matplotlib.mathtext import MathTextParser

    assert text.count("$") % 2 == 0, text
    parser = MathTextParser("agg")
    for formula in re.findall(r"\$[^$]+\$", text):
        parser.parse(formula, dpi=72)


def _config_figure_labels() -> set[str]:
    import yaml

    labels: set[str] = set()

    def walk(node):
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ("title", "label") and isinstance(value, str):
                    labels.add(value)
                elif (
                    key == "curves"
                    and isinstance(value, dict)
                    and all(isinstance(v, str) for v in value.values())
                ):
                    labels.update(value)
                else:
                    walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    for name in ("config.yaml", "sweeps.yaml"):
        walk(yaml.safe_load((ROOT / "config" / name).read_text(encoding="utf-8")))
    return labels


def test_every_config_figure_label_is_mathtext_that_renders():
    from subdiv.plotting import tex_label

    labels = _config_figure_labels()
    assert len(labels) > 20
    for label in sorted(labels):
        tex = tex_label(label)
        _mathtext_renders(tex)
        # only the drawing changes: the plain text stays recognisable (numbers kept as printed)
        assert re.findall(r"\d+(?:[./]\d+)?", tex.replace("_0", "").replace("_1", "")) == re.findall(
            r"\d+(?:[./]\d+)?", label.replace("psi0", "psi")
        ), (label, tex)
    assert tex_label("gamma = 0.75") == r"$\gamma = 0.75$" and tex_label("psi0") == r"$\psi_0$"


def test_code_figure_texts_render():
    from subdiv.families import bspline
    from subdiv.plotting import mask_tex
    from subdiv.repro.common import FAMILY_TEX
    from subdiv.repro.pitolli import SCHEME_TEX

    for text in [
        *FAMILY_TEX.values(),
        *SCHEME_TEX.values(),
        mask_tex(bspline(3)),
        r"$\lambda^{4}$",
        r"basic limit functions $\xi = R_A^\infty \delta$ of $R_A$",
        r"$i_0$ (density $3^{-i_0}$)",
        r"$g_2(x) = x^4 \cos x$: $\sup_{[0, 1/10]} |R_A^\infty g^0 - g|$",
        r"$\alpha = K - \log_3 \rho(T(d_K))$ ($\rho$: joint spectral radius)",
        r"proven $C^k$ range: $\alpha > k$",
    ]:
        _mathtext_renders(text)


def test_a_figure_with_mathtext_draws(tmp_path):
    from subdiv.families import bspline
    from subdiv.plotting import plot_refinement

    out = plot_refinement(bspline(2), [0, 1, 0, 2, 0], 2, tmp_path / "r.png")
    assert out.stat().st_size > 1000


#: mathematics written as ASCII in the referee's prose (outside ``$...$`` and backtick code spans)
ASCII_MATH = {
    "caret": re.compile(r"[A-Za-z0-9)\]}]\^[-+\w({\[]"),
    "subscript": re.compile(r"(?<![A-Za-z0-9_])[A-Za-z]_[A-Za-z0-9{(]"),
    "relation": re.compile(r"<=|>=|!=|=>|->"),
    "greek": re.compile(
        r"\b(?:alpha|beta|gamma|delta|Delta|epsilon|zeta|eta|theta|lambda|mu|nabla|rho|sigma|tau|psi|phi|Pi"
        r"|omega|infty)(?:_?\d+)?\b"
    ),
}
REFEREE_PROSE = ("title", "locations", "correction", "evidence")


def ascii_math(text: str) -> list[str]:
    """The ASCII formulas of a text's prose: ``psi0 = 5/7``, ``C^1``, ``R_B``, ``<=`` outside ``$...$``."""
    prose = " ".join(s.text for s in split_math(text) if not s.math)
    prose = mathml.CODE_SPAN.sub(" ", prose)
    return [m.group() for pattern in ASCII_MATH.values() for m in pattern.finditer(prose)]


@pytest.mark.parametrize(
    "text, found",
    [
        ("at psi0 = 5/7 the scheme is C^1 and R_B <= 1", ["C^1", "R_B", "<=", "psi0"]),
        (r"at $\psi_0 = 5/7$ the scheme is $C^1$ and $R_B \le 1$", []),
        ("the row `lemma2:proof_last_line` of `a_gamma_n`", []),
        ("Delta^2 and mu", ["a^2", "Delta", "mu"]),
        ("m^[1] on Pi_3", ["m^[", "Pi_3"]),
    ],
)
def test_ascii_math_is_found_outside_formulas_and_code(text, found):
    assert sorted(ascii_math(text)) == sorted(found)


def _referee_prose(path: Path):
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    for err in data["errata"]:
        for key in REFEREE_PROSE:
            values = err[key] if isinstance(err.get(key), list) else [err.get(key) or ""]
            for value in values:
                yield f"{err['id']}.{key}", str(value)
    for claim, note in data.get("notes", {}).items():
        yield f"notes.{claim}", str(note)
    for i, entry in enumerate(data.get("coverage", [])):
        for key, value in entry.items():
            if key != "claims":
                yield f"coverage[{i}].{key}", str(value)


def _ledger_prose():
    for claim in yaml.safe_load((ROOT / "config" / "claims.yaml").read_text(encoding="utf-8"))["claims"]:
        for key in ("quantity", "explain", "note", "location", "reason"):
            if key in claim:
                yield f"claims.{claim['id']}.{key}", str(claim[key])
    for finding in yaml.safe_load((ROOT / "config" / "findings.yaml").read_text(encoding="utf-8"))[
        "findings"
    ]:
        for key in ("statement", "topic"):
            yield f"findings.{finding['id']}.{key}", str(finding[key])


def test_ledger_prose_typesets_its_mathematics():
    """The claims' and findings' own prose (not the papers' quotes, not the values the checkers
    parse) writes its formulas as TeX, and every formula converts."""
    texts = list(_ledger_prose())
    assert len(texts) > 600
    bad = [(where, hits) for where, text in texts if (hits := ascii_math(text))]
    assert bad == [], f"{len(bad)} texts with ASCII mathematics, e.g. {bad[:3]}"
    for where, text in texts:
        assert to_html(text, warn=False)[1] == [], where


@pytest.mark.parametrize("path", sorted((ROOT / "config" / "referee").glob("*.yaml")), ids=lambda p: p.name)
def test_referee_prose_typesets_its_mathematics(path):
    """The errata, notes and coverage write their formulas as TeX (the report typesets them), and
    every formula converts."""
    bad = [(where, hits) for where, text in _referee_prose(path) if (hits := ascii_math(text))]
    assert bad == [], f"{len(bad)} texts with ASCII mathematics, e.g. {bad[:3]}"
    for where, text in _referee_prose(path):
        assert to_html(text, warn=False)[1] == [], where
