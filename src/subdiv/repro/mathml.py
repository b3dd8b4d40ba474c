"""The papers' LaTeX as HTML with MathML, converted offline at build time (``latex2mathml``).

The quotes of ``config/claims.yaml`` and the statements of ``config/referee/*.yaml`` are the
papers' markdown, verbatim: prose with inline ``$...$`` and display ``$$...$$`` formulas (display
ones often numbered with ``\\tag{..}`` or ``\\quad (13)``).  A quote is sometimes a *fragment*: it
starts or ends inside a display formula, or joins non-adjacent parts with `` … `` or ``[...]``.
:func:`to_html` turns such text into HTML: prose escaped, every formula as a ``<math>`` element,
and a formula that cannot be converted shown as its escaped source in
``<code class="tex-failed">``, never dropped; the failures are returned (and, by default, also
emitted as :class:`TexConversionWarning`) so that a caller can count or list them.

Contents
--------
TexConversionError
    Raised by :func:`formula_to_mathml` for a formula it cannot convert.
TexConversionWarning
    The warning :func:`to_html` emits for each formula shown as source.
TexFailure
    One formula that was shown as source: its TeX, display or inline, and why.
Segment
    One piece of a text as :func:`split_math` cuts it: prose or formula.
CODE_SPAN
    A span in single backticks of the prose (an identifier), shown as code.
PARAMETER_TEX
    The papers' parameter names as TeX (``psi0`` -> ``\\psi_0``).
formula_to_mathml
    One formula (without delimiters) as a ``<math>`` element.
split_math
    A text cut into prose and formulas, fragments included.
to_html
    A text as HTML with MathML: ``(html, failures)``.
main
    ``python -m subdiv.repro.mathml [FILE.yaml ...]``: count the formulas of the quotes and
    statements that convert and list those that do not.

Examples
--------
>>> html, failures = to_html(r"the mask $\\mathbf{b}_3$ & more")
>>> html.startswith("the mask <math") and "&amp; more" in html, failures
(True, [])
"""

from __future__ import annotations

import argparse
import html as _html
import re
import sys
import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

#: the papers' parameter names (grid keys, family parameters) as TeX
PARAMETER_TEX = {
    "psi0": r"\psi_0",
    "gamma": r"\gamma",
    "mu": r"\mu",
    "tau": r"\tau",
    "delta": r"\delta",
    "kappa": r"\kappa",
    "zeta": r"\zeta",
    "eta": r"\eta",
    "alpha": r"\alpha",
    "beta": r"\beta",
    "i0": "i_0",
}

__all__ = [
    "Segment",
    "TexConversionError",
    "TexConversionWarning",
    "TexFailure",
    "formula_to_mathml",
    "main",
    "split_math",
    "to_html",
]


class TexConversionError(ValueError):
    """A formula that :func:`formula_to_mathml` cannot convert (the message says why)."""


class TexConversionWarning(UserWarning):
    """Emitted by :func:`to_html` for every formula it shows as source instead of MathML."""


@dataclass(frozen=True)
class TexFailure:
    """A formula shown as source.

    Attributes
    ----------
    tex : str
        The formula as written, without its ``$`` delimiters.
    display : bool
        Whether it is a display formula (``$$...$$``).
    reason : str
        Why it could not be converted.
    """

    tex: str
    display: bool
    reason: str

    def __str__(self) -> str:
        delim = "$$" if self.display else "$"
        return f"{delim}{self.tex}{delim}: {self.reason}"


@dataclass(frozen=True)
class Segment:
    """One piece of a text: prose, or a formula (``display`` or inline).

    Attributes
    ----------
    text : str
        The prose, or the formula's TeX without delimiters.
    math : bool
        Whether the piece is a formula.
    display : bool
        Whether the formula is a display one (always ``False`` for prose).
    fragment : bool
        Whether the formula is cut by the quote: an unclosed ``$$``, a part that starts inside a
        formula, or a part without delimiters that is TeX.
    """

    text: str
    math: bool = False
    display: bool = False
    fragment: bool = False


# ---------------------------------------------------------------------------------------------
# one formula

_TAG = re.compile(r"\\tag\*?\s*\{([^{}]*)\}")
_DROP = re.compile(r"\\label\s*\{[^{}]*\}|\\(?:nonumber|notag)(?![A-Za-z])")
_ALIGN = re.compile(r"\\begin\{(aligned|align\*?|eqnarray\*?|split|gathered)\}(.*?)\\end\{\1\}", re.DOTALL)
_LEFT_RIGHT = re.compile(r"\\(?:left|right)(?![A-Za-z])\s*(\.|\\[{}|]|\\[A-Za-z]+|.)?", re.DOTALL)
# a command that latex2mathml does not know comes out as text: <mi>\foo</mi>
_LEAKED = re.compile(r">\s*(\\[A-Za-z]+)")
_BARE_AMP = re.compile(r"&(?!#?[A-Za-z0-9]+;)")


def _aligned_as_array(match: re.Match[str]) -> str:
    """``\\begin{aligned} a &= b \\\\ ... \\end{aligned}`` as an ``array`` of right/left columns."""
    body = match.group(2)
    columns = 1 + max((row.count("&") for row in body.split(r"\\")), default=0)
    spec = "".join("rl"[i % 2] for i in range(columns))
    return rf"\begin{{array}}{{{spec}}}{body}\end{{array}}"


def _braces_balanced(tex: str) -> bool:
    depth = 0
    for token in re.findall(r"\\.|[{}]", tex, re.DOTALL):
        if token == "{":
            depth += 1
        elif token == "}":
            depth -= 1
            if depth < 0:
                return False
    return depth == 0


def _strip_left_right(tex: str) -> str:
    r"""``\left(`` ... ``\right)`` as plain ``(`` ... ``)`` (``\left.`` dropped): for cut formulas."""

    def plain(m: re.Match[str]) -> str:
        delim = m.group(1) or ""
        return "" if delim == "." else delim + (" " if delim[1:].isalpha() else "")

    return _LEFT_RIGHT.sub(plain, tex)


def _prepare(tex: str) -> tuple[str, str | None]:
    """The formula latex2mathml gets and its ``\\tag`` label (``None`` without one)."""
    tags = _TAG.findall(tex)
    tex = _DROP.sub("", _TAG.sub("", tex))
    tex = _ALIGN.sub(_aligned_as_array, tex)
    return tex.strip(), (tags[-1].strip() if tags else None)


def formula_to_mathml(tex: str, *, display: bool = False, fragment: bool = False) -> str:
    r"""One formula as a ``<math>`` element.

    ``\tag{..}`` becomes a ``<span class="math-tag">`` after the formula (browsers do not lay out
    MathML equation labels), and ``\label``, ``\nonumber``, ``\notag`` are dropped; ``aligned``
    and ``align`` become an ``array`` of right and left columns.

    Parameters
    ----------
    tex : str
        The formula without ``$`` delimiters.
    display : bool
        ``True``: ``<math display="block">`` inside ``<span class="math-display">``.
    fragment : bool
        The formula is cut by a quote: a ``\left`` or ``\right`` without its partner is taken as a
        plain delimiter instead of failing.

    Returns
    -------
    str
        The HTML: ``<math ...>...</math>`` (display: wrapped in ``<span class="math-display">``,
        with the tag, if any).

    Raises
    ------
    TexConversionError
        latex2mathml fails, the braces do not balance, or a command is unknown (it would show as
        text).

    Examples
    --------
    >>> out = formula_to_mathml(r"\frac{1}{27}")
    >>> out.startswith('<math xmlns="http://www.w3.org/1998/Math/MathML" display="inline">')
    True
    >>> "<mfrac><mrow><mn>1</mn></mrow><mrow><mn>27</mn></mrow></mfrac>" in out
    True
    >>> out = formula_to_mathml(r"S_{\mathbf{d}} \Delta \lambda, \tag{2.11}", display=True)
    >>> out.startswith('<span class="math-display"><math') and out.endswith('<span class="math-tag">(2.11)</span></span>')
    True
    >>> formula_to_mathml(r"\frobnicate{x}")
    Traceback (most recent call last):
    ...
    subdiv.repro.mathml.TexConversionError: unknown command \frobnicate
    """
    from latex2mathml.converter import convert

    source, tag = _prepare(tex)
    if not source:
        raise TexConversionError("empty formula")
    if not _braces_balanced(source):
        raise TexConversionError("unbalanced braces")
    try:
        try:
            out = convert(source, display="block" if display else "inline")
        except Exception:
            if not fragment or r"\left" not in source and r"\right" not in source:
                raise
            out = convert(_strip_left_right(source), display="block" if display else "inline")
    except Exception as exc:  # latex2mathml raises its own exception classes (and IndexError, ...)
        detail = str(exc).strip()
        raise TexConversionError(type(exc).__name__ + (f": {detail}" if detail else "")) from exc
    leaked = _LEAKED.search(out)
    if leaked:
        raise TexConversionError(f"unknown command {leaked.group(1)}")
    out = _BARE_AMP.sub("&amp;", out)  # an '&' that latex2mathml leaves bare (alignment outside a table)
    if display:
        label = f'<span class="math-tag">({_html.escape(tag)})</span>' if tag else ""
        return f'<span class="math-display">{out}{label}</span>'
    if tag:
        out += f' <span class="math-tag">({_html.escape(tag)})</span>'
    return out


# ---------------------------------------------------------------------------------------------
# a text

# the ellipses that join non-adjacent verbatim parts of a quote (tests/test_ledger.py: quote_parts)
_JOIN = re.compile(r"(\s…\s|\[\.\.\.\])")
_DELIM = re.compile(r"\\\$|\$\$|\$")
_COMMAND = re.compile(r"\\(?:[A-Za-z]+|[{}|\\])")
# prose: two words of three and two letters (outside commands), as TeX hardly has
_PROSE = re.compile(r"(?<![\\A-Za-z])[A-Za-z]{3,}\s+[A-Za-z]{2,}(?![A-Za-z])")


def _looks_like_tex(text: str) -> bool:
    """Whether undelimited text is TeX: a command (``^{..}`` alone is not: a table row), no prose words."""
    bare = re.sub(r"\\(?:text|mathrm|operatorname|mbox)\s*\{[^{}]*\}|\\[A-Za-z]+", " ", text)
    return bool(_COMMAND.search(text)) and not _PROSE.search(bare)


def _split_part(part: str) -> list[Segment]:
    """One verbatim part (no ellipsis) as segments; a formula it cuts is a fragment."""
    tokens = [(m.start(), m.end(), m.group()) for m in _DELIM.finditer(part) if m.group() != r"\$"]
    if not tokens:
        if _looks_like_tex(part):
            lead, core, trail = re.match(r"(\s*)(.*?)(\s*)$", part, re.DOTALL).groups()  # type: ignore[union-attr]
            return [s for s in (Segment(lead), Segment(core, True, False, True), Segment(trail)) if s.text]
        return [Segment(part)]
    segments: list[Segment] = []
    pos = 0
    # a part that starts inside a display formula: text before an odd first '$$' that is TeX
    n_display = sum(1 for t in tokens if t[2] == "$$")
    if tokens[0][2] == "$$" and n_display % 2 and _looks_like_tex(part[: tokens[0][0]]):
        segments.append(Segment(part[: tokens[0][0]], True, True, True))
        pos = tokens[0][1]
        tokens = tokens[1:]
    open_at: tuple[int, str] | None = None  # (index after the opening delimiter, the delimiter)
    for start, end, delim in tokens:
        if open_at is None:
            if start > pos:
                segments.append(Segment(part[pos:start]))
            open_at, pos = (end, delim), end
        elif delim == open_at[1]:
            segments.append(Segment(part[open_at[0] : start], True, delim == "$$"))
            open_at, pos = None, end
        # a '$' inside '$$...$$' (or '$$' inside '$...$') is left to the formula
    if open_at is not None:  # the part ends inside a formula
        segments.append(Segment(part[open_at[0] :], True, open_at[1] == "$$", True))
    elif pos < len(part):
        segments.append(Segment(part[pos:]))
    return segments


def split_math(text: str) -> list[Segment]:
    r"""A text cut into prose and formulas.

    ``$$...$$`` is a display formula and ``$...$`` an inline one (``\$`` is a dollar sign).  The
    text is first cut at the ellipses `` … `` and ``[...]`` that join non-adjacent parts of a
    quote; in each part, a formula left open runs to the end of the part, a part that starts with
    TeX before an unpaired ``$$`` starts inside a display formula, and a part without delimiters
    that is TeX (a command, no prose words) is one formula: all three are fragments.

    Parameters
    ----------
    text : str
        Markdown-like text with TeX formulas.

    Returns
    -------
    list of Segment
        The pieces in order; joined, their texts (with the delimiters) give back ``text``.

    Examples
    --------
    >>> [(s.text, s.math, s.display) for s in split_math("let $x$ be $$y \\tag{1}$$")]
    [('let ', False, False), ('x', True, False), (' be ', False, False), ('y \\tag{1}', True, True)]
    >>> [(s.text, s.fragment) for s in split_math("$$L(a) = \\left(\\frac{1}{a}")]
    [('L(a) = \\left(\\frac{1}{a}', True)]
    >>> [(s.text, s.math) for s in split_math("a \\$5 fee")]
    [('a \\$5 fee', False)]
    """
    segments: list[Segment] = []
    for i, part in enumerate(_JOIN.split(text)):
        if i % 2:
            segments.append(Segment(part))
        elif part:
            segments.extend(_split_part(part))
    return segments


#: a code span of the referee's prose (an identifier such as a claim id or a file); never the TeX
#: quotes ````like this'' `` of the papers, whose backticks come in pairs with no closing one
CODE_SPAN = re.compile(r"(?<!`)`([^`\s][^`]*?)`(?!`)")


def _escape(text: str) -> str:
    """Prose as HTML: escaped, ``\\$`` as ``$``, a span in single backticks as ``<code>``.

    Examples
    --------
    >>> _escape("row `lemma2:proof_last_line` & ``quoted''")
    'row <code>lemma2:proof_last_line</code> &amp; ``quoted&#x27;&#x27;'
    """
    out, pos = [], 0
    for m in CODE_SPAN.finditer(text):
        out.append(_html.escape(text[pos : m.start()].replace(r"\$", "$")))
        out.append(f"<code>{_html.escape(m.group(1))}</code>")
        pos = m.end()
    out.append(_html.escape(text[pos:].replace(r"\$", "$")))
    return "".join(out)


def to_html(
    text: str, *, text_html: Callable[[str], str] | None = None, warn: bool = True
) -> tuple[str, list[TexFailure]]:
    r"""A text with TeX formulas as HTML with MathML.

    Prose goes through ``text_html`` (default: HTML-escaped, ``\$`` as ``$``, a backtick span
    as ``<code>``); each formula of
    :func:`split_math` through :func:`formula_to_mathml`.  A formula that fails is shown as its
    escaped source, with its delimiters, in ``<code class="tex-failed" title="reason">`` and is
    returned in ``failures``.

    Parameters
    ----------
    text : str
        The text (a quote, a statement, a caption).
    text_html : callable, optional
        Turns a prose piece into HTML (it must escape); e.g. a Markdown-subset renderer.
    warn : bool
        Also emit a :class:`TexConversionWarning` for every failure (``False``: only return them).

    Returns
    -------
    html : str
        The HTML: prose and ``<math>`` elements (display formulas in ``<span class="math-display">``).
    failures : list of TexFailure
        The formulas shown as source, in order (empty when all convert).

    Examples
    --------
    >>> out, failures = to_html(r"if $a < b$ then $$\sum_{\beta=0}^{N} b_\beta = 1 \tag{2.5}$$")
    >>> out.startswith("if <math") and '<mo>&#x0003C;</mo>' in out and "(2.5)</span>" in out, failures
    (True, [])
    >>> out, failures = to_html(r"bad: $\frac{1}{2$ <ok>", warn=False)
    >>> out
    'bad: <code class="tex-failed" title="unbalanced braces">$\\frac{1}{2$</code> &lt;ok&gt;'
    >>> [str(f) for f in failures]
    ['$\\frac{1}{2$: unbalanced braces']
    """
    prose = text_html or _escape
    out: list[str] = []
    failures: list[TexFailure] = []
    for seg in split_math(text):
        if not seg.math:
            out.append(prose(seg.text))
            continue
        try:
            out.append(formula_to_mathml(seg.text, display=seg.display, fragment=seg.fragment))
        except TexConversionError as exc:
            failure = TexFailure(seg.text, seg.display, str(exc))
            failures.append(failure)
            delim = "" if seg.fragment else "$$" if seg.display else "$"  # a cut formula: as quoted
            out.append(
                f'<code class="tex-failed" title="{_html.escape(failure.reason)}">'
                f"{_html.escape(delim + seg.text + delim)}</code>"
            )
            if warn:
                warnings.warn(f"formula shown as source: {failure}", TexConversionWarning, stacklevel=2)
    return "".join(out), failures


# ---------------------------------------------------------------------------------------------
# the survey of the configs


def _texts(paths: Iterable[Path]) -> list[tuple[str, str]]:
    """``(where, text)`` of every ``quote``, ``statement``, ``correction`` and ``evidence`` string in the YAML files."""
    import yaml

    found: list[tuple[str, str]] = []

    def walk(node: object, where: str) -> None:
        if isinstance(node, dict):
            name = node.get("id", where) if isinstance(node.get("id"), str) else where
            for key, value in node.items():
                if key in ("quote", "statement", "correction", "evidence") and isinstance(value, str):
                    found.append((f"{name}.{key}", value))
                else:
                    walk(value, name)
        elif isinstance(node, list):
            for item in node:
                walk(item, where)

    for path in paths:
        walk(yaml.safe_load(Path(path).read_text(encoding="utf-8")), str(path))
    return found


def main(argv: list[str] | None = None) -> int:
    """Count the formulas of the quotes and statements that convert; list those that do not.

    Parameters
    ----------
    argv : list of str, optional
        YAML files (default: ``config/claims.yaml`` and ``config/referee/*.yaml``).

    Returns
    -------
    int
        0 if every formula converts, else 1.
    """
    parser = argparse.ArgumentParser(prog="python -m subdiv.repro.mathml", description=main.__doc__)
    parser.add_argument("files", nargs="*", type=Path)
    args = parser.parse_args(argv)
    files = args.files or [Path("config/claims.yaml"), *sorted(Path("config/referee").glob("*.yaml"))]
    texts = _texts(files)
    n_formulas = n_failed = 0
    for where, text in texts:
        n_formulas += sum(1 for s in split_math(text) if s.math)
        _, failures = to_html(text, warn=False)
        n_failed += len(failures)
        for failure in failures:
            print(f"{where}: {failure}")
    print(f"{len(texts)} texts, {n_formulas} formulas, {n_failed} shown as source")
    return 1 if n_failed else 0


if __name__ == "__main__":
    sys.exit(main())
