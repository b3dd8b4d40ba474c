r"""Refinement rules as text, the way papers print a scheme: read them and write them back.

A stationary scheme of arity :math:`m` is printed as :math:`m` rules
:math:`g_{mn+r} = \sum_j w_{r,j}\, g_{n+j}`, :math:`r = 0, \dots, m-1` (Alshammari (4),
Pitolli (5.5)); its mask is :math:`a_{r-mj} = w_{r,j}` (:func:`subdiv.families.mask_from_rules`).

- :func:`parse_rules` -- ``"g_{3n} = ...; g_{3n+1} = ...; g_{3n+2} = ..."`` (or TeX as printed:
  ``\frac{1}{81}((21\psi_0) g_{n-1}^i + ...)``, ``\begin{cases} ... \\ ... \end{cases}``) to
  ``(rules, arity)``; exact rationals, symbols such as ``\psi_0`` from ``values``.
- :func:`mask_from_rule_text` -- the same, straight to a :class:`~subdiv.mask.Mask`.
- :func:`format_rules` -- the rules of a mask as lines of plain text (which
  :func:`parse_rules` reads back) or of TeX.

Rules are separated by ``;``, newlines or TeX's ``\\``.  The sequence may have any name (``g``,
``\lambda``, ...) and superscripts (``g^{i+1}_{3n}``, ``\lambda^k_{\alpha}``) are ignored; the
left-hand index must read ``m n + r`` with integers ``m >= 2`` and ``r``, the right-hand indices
``n + j``.  Coefficients are any linear expression of numbers (``1/27``, ``0.25``, ``\frac{1}{27}``,
parentheses, ``*``, ``\cdot``, juxtaposition).  Anything else is one-line
:class:`~subdiv.errors.SubdivError` naming the rule.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction
from typing import TYPE_CHECKING

from .errors import SubdivError
from .limits import MAX_ARITY, MAX_MASK_LENGTH
from .rational import format_rational, parse_rational

if TYPE_CHECKING:  # pragma: no cover
    from ._typing import RationalLike
    from .mask import Mask

__all__ = ["parse_rules", "mask_from_rule_text", "format_rules", "MAX_RULES_CHARS"]

#: longest rules text accepted (the whole of it, all rules together)
MAX_RULES_CHARS = 20_000
#: longest number in a rule (as for masks, :mod:`subdiv.limits`)
MAX_NUMBER_CHARS = 400
#: deepest nesting of parentheses, braces and fractions in a rule
MAX_NESTING = 50

_IGNORED = re.compile(
    r"\\begin\{(cases|array|aligned)\}(\{[a-z]*\})?|\\end\{(cases|array|aligned)\}"
    r"|\\left\\\{|\\left\.|\\right\\\}|\\right\.|\\left|\\right|\\tag\{[^}]*\}"
    r"|\\q?quad\s*\(\s*\d+(\.\d+)*\s*\)|\\q?quad|\\[,;:! ]|\$|&"
)
_SEPARATORS = re.compile(r";|\n")
_TOKEN = re.compile(
    r"\s*(?:(?P<number>\d+(?:\.\d*)?|\.\d+)|(?P<frac>\\[dt]?frac)|(?P<name>\\?[A-Za-z]+)"
    r"|(?P<op>\\cdot|\\times|[-+*/^_(){}\[\]]))"
)


@dataclass(frozen=True)
class _Token:
    kind: str
    text: str


class _RuleError(Exception):
    """A problem of one rule (the caller adds which rule)."""


def _tokens(text: str) -> list[_Token]:
    tokens, pos = [], 0
    text = text.rstrip()
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None or match.end() == pos:
            raise _RuleError(f"cannot read {text[pos:].strip()[:20]!r}")
        kind = match.lastgroup
        assert kind is not None
        if kind == "number" and len(match.group(kind)) > MAX_NUMBER_CHARS:
            raise _RuleError(
                f"a number of {len(match.group(kind))} digits, over the limit of {MAX_NUMBER_CHARS}"
            )
        tokens.append(_Token(kind, match.group(kind)))
        pos = match.end()
    return tokens


#: a linear form: shift j -> weight of g_(n+j); key None: the constant part
_Linear = dict["int | None", Fraction]


def _const(value: Fraction) -> _Linear:
    return {None: value} if value else {}


def _add(a: _Linear, b: _Linear, sign: int = 1) -> _Linear:
    out = dict(a)
    for key, value in b.items():
        out[key] = out.get(key, Fraction(0)) + sign * value
        if not out[key]:
            del out[key]
    return out


def _constant_of(a: _Linear) -> Fraction | None:
    """The value of ``a`` if it is a constant, else ``None``."""
    if any(key is not None for key in a):
        return None
    return a.get(None, Fraction(0))


def _mul(a: _Linear, b: _Linear) -> _Linear:
    ca, cb = _constant_of(a), _constant_of(b)
    if ca is None and cb is None:
        raise _RuleError("a product of two sequence values is not linear")
    scale, form = (ca, b) if ca is not None else (cb, a)
    assert scale is not None
    return {key: scale * value for key, value in form.items()} if scale else {}


class _Parser:
    """Recursive descent over the tokens of one right-hand side."""

    def __init__(
        self, tokens: list[_Token], sequence: str, index: str, values: Mapping[str, Fraction]
    ) -> None:
        self.tokens, self.pos, self.depth = tokens, 0, 0
        self.sequence, self.index, self.values = sequence, index, values

    def peek(self) -> _Token | None:
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def peek_text(self) -> str:
        token = self.peek()
        return "" if token is None else token.text

    def take(self, text: str | None = None) -> _Token:
        token = self.peek()
        if token is None:
            raise _RuleError("ends too early" if text is None else f"expected {text!r} at the end")
        if text is not None and token.text != text:
            raise _RuleError(f"expected {text!r}, found {token.text!r}")
        self.pos += 1
        return token

    def parse(self) -> _Linear:
        value = self.expression()
        if self.peek() is not None:
            raise _RuleError(f"unexpected {self.peek_text()!r}")
        return value

    def expression(self) -> _Linear:
        sign = 1
        while self.peek_text() in ("+", "-"):
            sign = -sign if self.take().text == "-" else sign
        value = _mul(_const(Fraction(sign)), self.term())
        while (token := self.peek()) is not None and token.text in ("+", "-"):
            self.take()
            sign = 1
            while self.peek_text() in ("+", "-"):
                sign = -sign if self.take().text == "-" else sign
            value = _add(value, self.term(), sign if token.text == "+" else -sign)
        return value

    def _starts_factor(self, token: _Token | None) -> bool:
        return token is not None and (
            token.kind in ("number", "frac", "name") or token.text in ("(", "[", "{")
        )

    def term(self) -> _Linear:
        value = self.power()
        while True:
            token = self.peek()
            if token is not None and token.text in ("*", r"\cdot", r"\times"):
                self.take()
                value = _mul(value, self.power())
            elif token is not None and token.text == "/":
                self.take()
                divisor = _constant_of(self.power())
                if divisor is None:
                    raise _RuleError("division by a sequence value is not linear")
                if divisor == 0:
                    raise _RuleError("division by zero")
                value = {key: v / divisor for key, v in value.items()}
            elif self._starts_factor(token):
                value = _mul(value, self.power())
            else:
                return value

    def power(self) -> _Linear:
        base = self.atom()
        if self.peek_text() == "^":
            self.take()
            exponent = _constant_of(self.atom())
            if exponent is None or exponent.denominator != 1 or abs(exponent) > 64:
                raise _RuleError("an exponent must be an integer between -64 and 64")
            value = _constant_of(base)
            if value is None:
                raise _RuleError("a power of a sequence value is not linear")
            if value == 0 and exponent < 0:
                raise _RuleError("division by zero")
            result = value ** int(exponent)
            if result.numerator.bit_length() + result.denominator.bit_length() > 20_000:
                raise _RuleError("a power with more than 20,000 bits")
            return _const(result)
        return base

    def group(self, opening: str) -> _Linear:
        closing = {"(": ")", "[": "]", "{": "}"}[opening]
        self.take(opening)
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise _RuleError(f"nested deeper than {MAX_NESTING} levels")
        value = self.expression()
        self.take(closing)
        self.depth -= 1
        return value

    def atom(self) -> _Linear:
        token = self.peek()
        if token is None:
            raise _RuleError("ends too early")
        if token.kind == "number":
            self.take()
            return _const(Fraction(token.text))
        if token.text in ("(", "[", "{"):
            return self.group(token.text)
        if token.kind == "frac":
            self.take()
            numerator = self.group("{")
            denominator = _constant_of(self.group("{"))
            if denominator is None:
                raise _RuleError("a denominator must be a number")
            if denominator == 0:
                raise _RuleError("division by zero")
            return {key: v / denominator for key, v in numerator.items()}
        if token.kind == "name":
            self.take()
            subscript = self.script("_")
            superscript = self.script("^") if token.text == self.sequence else None
            if subscript is None and token.text == self.sequence:
                subscript = self.script("_")
            del superscript  # the level (g^i, lambda^k) is not part of the rule
            if token.text == self.sequence:
                if subscript is None:
                    raise _RuleError(f"{token.text} needs an index {self.index}+j")
                return {_shift(subscript, self.index): Fraction(1)}
            return _const(self.symbol(token.text, subscript))
        raise _RuleError(f"unexpected {token.text!r}")

    def script(self, mark: str) -> str | None:
        """The text of a ``_...``/``^...`` script after a name (one token or a braced group)."""
        token = self.peek()
        if token is None or token.text != mark:
            return None
        self.take()
        first = self.take()
        if first.text != "{":
            return first.text
        depth, parts = 1, list[str]()
        while True:
            token = self.take("}") if self.peek() is None else self.take()
            if token.text == "{":
                depth += 1
            elif token.text == "}":
                depth -= 1
                if depth == 0:
                    return "".join(parts)
            parts.append(token.text)

    def symbol(self, name: str, subscript: str | None) -> Fraction:
        key = _symbol_key(name + (subscript or ""))
        if key not in self.values:
            shown = name + (f"_{{{subscript}}}" if subscript else "")
            given = ", ".join(sorted(self.values)) or "none"
            raise _RuleError(
                f"unknown symbol {shown!r} (not the sequence {self.sequence!r}; "
                f"give its value with --param {key}=VALUE; values given: {given})"
            )
        return self.values[key]


def _symbol_key(text: str) -> str:
    r"""``\psi_0``, ``psi_{0}`` and ``psi0`` are the same parameter ``psi0``."""
    return re.sub(r"[\\_{}\s]", "", text)


def _shift(subscript: str, index: str) -> int:
    """``j`` of the right-hand index ``n + j``."""
    match = re.fullmatch(rf"\s*{re.escape(index)}\s*(?:([-+])\s*(\d{{1,6}}))?\s*", subscript)
    if match is None:
        raise _RuleError(f"right-hand index {subscript!r} must read {index}+j with an integer j")
    return 0 if match.group(1) is None else int(match.group(1) + match.group(2))


_LEFT = re.compile(
    r"\s*(?P<name>\\?[A-Za-z]+)\s*(?:\^\s*(?:\{[^{}]*\}|\S))?\s*_\s*\{\s*(?P<m>\d{1,6})\s*(?:\\cdot\s*)?"
    r"(?P<index>\\?[A-Za-z]+)\s*(?:(?P<sign>[-+])\s*(?P<r>\d{1,6}))?\s*\}\s*(?:\^\s*(?:\{[^{}]*\}|\S))?\s*"
)


def _split_rules(text: str) -> list[str]:
    cleaned = _IGNORED.sub(" ", text.replace("\\\\", "\n"))
    pieces = [piece.strip().rstrip(",.").strip() for piece in _SEPARATORS.split(cleaned)]
    return [piece for piece in pieces if piece]


def parse_rules(
    text: str, *, values: Mapping[str, RationalLike] | None = None, arity: int | None = None
) -> tuple[dict[int, dict[int, Fraction]], int]:
    r"""Read refinement rules ``g_{mn+r} = sum_j w_j g_{n+j}`` into ``({r: {j: w_j}}, m)``.

    Parameters
    ----------
    text : str
        The rules (module docstring): one per residue ``r = 0..m-1``, in any order.
    values : mapping, optional
        Values of symbols in the coefficients, e.g. ``{"psi0": "5/7"}`` for ``\psi_0`` (the
        key is the symbol without backslash, underscore and braces).
    arity : int, optional
        The expected ``m``; by default it is read off the left-hand sides.

    Raises
    ------
    SubdivError
        One line naming the offending rule (``rule 2 'g_{3n+1} = ...': ...``).

    Examples
    --------
    >>> rules, m = parse_rules("g_{2n} = g_n; g_{2n+1} = 1/2 g_n + \\frac{1}{2} g_{n+1}")
    >>> m, {r: {j: str(w) for j, w in rule.items()} for r, rule in rules.items()}
    (2, {0: {0: '1'}, 1: {0: '1/2', 1: '1/2'}})
    >>> parse_rules("g_{2n} = g_n; g_{2n+1} = g_n g_{n+1}")
    Traceback (most recent call last):
    ...
    subdiv.errors.SubdivError: rule 2 'g_{2n+1} = g_n g_{n+1}': a product of two sequence values is not linear
    """
    if not isinstance(text, str):
        raise SubdivError(f"rules must be text, not {type(text).__name__}")
    if len(text) > MAX_RULES_CHARS:
        raise SubdivError(f"rules text has {len(text):,} characters, over the limit of {MAX_RULES_CHARS:,}")
    known = {
        _symbol_key(key): parse_rational(value, what=f"value of {key}")
        for key, value in (values or {}).items()
    }
    pieces = _split_rules(text)
    if not pieces:
        raise SubdivError("rules text is empty: give one rule g_{mn+r} = ... per residue r, separated by ';'")
    rules: dict[int, dict[int, Fraction]] = {}
    found_arity, sequence, index = arity, None, None
    span: tuple[int, ...] = ()  # the lowest and highest mask index so far
    for number, piece in enumerate(pieces, start=1):
        label = f"rule {number} {piece if len(piece) <= 70 else piece[:67] + '...'!r}"
        try:
            if piece.count("=") != 1:
                raise _RuleError("needs exactly one '=' (rules are separated by ';')")
            left, right = piece.split("=")
            match = _LEFT.fullmatch(left)
            if match is None:
                raise _RuleError(
                    f"left side {left.strip()!r} must read g_{{mn+r}} with integers m >= 2 and r"
                )
            m = int(match["m"])
            r = 0 if match["r"] is None else int((match["sign"] or "+") + match["r"])
            if not 2 <= m <= MAX_ARITY:
                raise _RuleError(f"left side {left.strip()[:30]!r}: the arity m = {m} must be 2..{MAX_ARITY}")
            if found_arity is not None and m != found_arity:
                raise _RuleError(f"arity {m} differs from the arity {found_arity} of the other rules")
            if sequence is not None and (match["name"], match["index"]) != (sequence, index):
                raise _RuleError(
                    f"left side names {match['name']}_{{..{match['index']}..}}, the other rules "
                    f"{sequence}_{{..{index}..}}"
                )
            found_arity, sequence, index = m, match["name"], match["index"]
            form = _Parser(_tokens(right), sequence, index, known).parse()
            constant = form.pop(None, Fraction(0))
            if constant:
                raise _RuleError(
                    f"has a constant term {format_rational(constant)} (every term must be w {sequence}_{{{index}+j}})"
                )
            # g_(m n + r) with r = m q + r0 is g_(m n' + r0) for n' = n + q: shifts j become j - q
            q, r0 = divmod(r, m)
            if r0 in rules:
                raise _RuleError(f"a second rule for {sequence}_{{{_left_index(m, r0, index)}}}")
            rules[r0] = {j - q: w for j, w in sorted((j, w) for j, w in form.items() if j is not None)}
            indices = [r0 - m * j for j in rules[r0]] + list(span)
            if indices and max(indices) - min(indices) + 1 > MAX_MASK_LENGTH:
                raise _RuleError(
                    f"the rules span more than {MAX_MASK_LENGTH} mask entries (the limit of a mask)"
                )
            span = (min(indices), max(indices)) if indices else span
        except _RuleError as err:
            raise SubdivError(f"{label}: {err}") from None
    assert found_arity is not None and index is not None
    missing = [r for r in range(found_arity) if r not in rules]
    if missing:
        names = ", ".join(f"{sequence}_{{{_left_index(found_arity, r, index)}}}" for r in missing)
        raise SubdivError(f"rules: no rule for {names} (need one rule per residue r = 0..{found_arity - 1})")
    return dict(sorted(rules.items())), found_arity


def mask_from_rule_text(
    text: str, *, values: Mapping[str, RationalLike] | None = None, arity: int | None = None
) -> Mask:
    r"""The mask of the rules ``text`` (:func:`parse_rules`, then
    :func:`~subdiv.families.mask_from_rules`).

    Examples
    --------
    >>> mask_from_rule_text("g_{2n} = g_n; g_{2n+1} = (g_n + g_{n+1})/2").coefficient_strings()
    ['1/2', '1', '1/2']
    """
    from .families import mask_from_rules

    rules, m = parse_rules(text, values=values, arity=arity)
    return mask_from_rules(rules, m)


def _left_index(m: int, r: int, index: str) -> str:
    return f"{m}{index}" + (f"+{r}" if r else "")


def _right_index(j: int, index: str) -> str:
    return index + (f"+{j}" if j > 0 else f"-{-j}" if j < 0 else "")


def _coefficient(weight: Fraction, tex: bool) -> str:
    """``|weight|`` as the factor in front of a term (empty for 1)."""
    size = abs(weight)
    if size == 1:
        return ""
    if tex and size.denominator != 1:
        return rf"\frac{{{size.numerator}}}{{{size.denominator}}} "
    return format_rational(size) + " "


def format_rules(mask: Mask, *, sequence: str = "g", index: str = "n", tex: bool = False) -> list[str]:
    r"""The ``m`` refinement rules of ``mask``, one line each, ``r = 0..m-1``.

    Plain text (``tex=False``) reads back with :func:`parse_rules`; ``tex=True`` gives the same
    rules in TeX (``\frac{1}{27}``), which :func:`parse_rules` reads too.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> format_rules(bspline(1))                  # linear B-spline, 1/3 (1 2 3 2 1)
    ['g_{3n} = 2/3 g_{n-1} + 1/3 g_{n}', 'g_{3n+1} = 1/3 g_{n-1} + 2/3 g_{n}', 'g_{3n+2} = g_{n}']
    >>> format_rules(bspline(1), tex=True, sequence=r"\lambda", index=r"\alpha")[1]
    '\\lambda_{3\\alpha+1} = \\frac{1}{3} \\lambda_{\\alpha-1} + \\frac{2}{3} \\lambda_{\\alpha}'
    """
    from .families import rules_from_mask

    lines = []
    m = mask.arity
    for r, rule in rules_from_mask(mask).items():
        terms = []
        for j, weight in rule.items():
            sign = "-" if weight < 0 else "+"
            terms.append((sign, f"{_coefficient(weight, tex)}{sequence}_{{{_right_index(j, index)}}}"))
        if not terms:
            body = "0"
        else:
            first_sign, first = terms[0]
            body = ("-" if first_sign == "-" else "") + first
            body += "".join(f" {sign} {text}" for sign, text in terms[1:])
        lines.append(f"{sequence}_{{{_left_index(m, r, index)}}} = {body}")
    return lines
