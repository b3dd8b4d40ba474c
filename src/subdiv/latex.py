r"""LaTeX of one scheme: its mask, its factored symbol and its refinement rules (``subdiv analyse --latex``).

- :func:`rational_latex` -- ``\frac{p}{q}`` (or the integer), sign in front.
- :func:`polynomial_latex` -- a Laurent polynomial, low to high powers (``4 - 11z + 4z^{2}``).
- :func:`mask_latex` -- ``\{a_\alpha\}_{\alpha=l}^{h} = \{...\}``, the exact entries.
- :func:`symbol_latex` -- ``a(z) = c\, z^{s} (1 + z + z^{2})^{p} \prod f_i(z)^{e_i}``
  (:func:`subdiv.analysis.symbol_factorisation`).
- :func:`rules_latex` -- the rules in a ``cases`` environment (:func:`subdiv.rules.format_rules`
  with ``tex=True``; :func:`subdiv.rules.parse_rules` reads it back).
- :func:`scheme_latex` -- all three, one display formula each.

Only plain LaTeX (``amsmath`` for ``cases``); the output is deterministic.
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING

from .laurent import Laurent, box

if TYPE_CHECKING:  # pragma: no cover
    from .mask import Mask

__all__ = ["rational_latex", "polynomial_latex", "mask_latex", "symbol_latex", "rules_latex", "scheme_latex"]


def rational_latex(value: Fraction | int) -> str:
    r"""An exact rational in LaTeX.

    Examples
    --------
    >>> rational_latex(Fraction(-4, 81)), rational_latex(3)
    ('-\\frac{4}{81}', '3')
    """
    q = Fraction(value)
    if q.denominator == 1:
        return str(q.numerator)
    return ("-" if q < 0 else "") + rf"\frac{{{abs(q.numerator)}}}{{{q.denominator}}}"


def _monomial(power: int, variable: str) -> str:
    return "" if power == 0 else variable if power == 1 else f"{variable}^{{{power}}}"


def polynomial_latex(poly: Laurent, variable: str = "z") -> str:
    r"""``poly`` in LaTeX, low to high powers, exact coefficients.

    Examples
    --------
    >>> polynomial_latex(Laurent([4, -11, 4], 0))
    '4 - 11z + 4z^{2}'
    >>> polynomial_latex(Laurent([Fraction(1, 2), 0, -1], -1))
    '\\frac{1}{2}z^{-1} - z'
    """
    terms: list[str] = []
    for power, c in poly.items():
        if c == 0:
            continue
        monomial = _monomial(power, variable)
        size = rational_latex(abs(c))
        body = monomial if size == "1" and monomial else size + monomial
        if not terms:
            terms.append(("-" if c < 0 else "") + body)
        else:
            terms.append((" - " if c < 0 else " + ") + body)
    return "".join(terms) or "0"


def mask_latex(mask: Mask, name: str = "a") -> str:
    r"""The mask as ``\{a_\alpha\}_{\alpha=l}^{h} = \{a_l, \dots, a_h\}``.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> mask_latex(bspline(1))
    '\\{a_\\alpha\\}_{\\alpha=0}^{4} = \\left\\{\\frac{1}{3}, \\frac{2}{3}, 1, \\frac{2}{3}, \\frac{1}{3}\\right\\}'
    """
    low, high = mask.support
    entries = ", ".join(rational_latex(c) for c in mask.coefficients)
    return rf"\{{{name}_\alpha\}}_{{\alpha={low}}}^{{{high}}} = \left\{{{entries}\right\}}"


def symbol_latex(mask: Mask, name: str = "a") -> str:
    r"""The symbol, factored over the rationals (:func:`subdiv.analysis.symbol_factorisation`).

    Examples
    --------
    >>> from subdiv.families import alshammari_rules
    >>> symbol_latex(alshammari_rules(0))
    'a(z) = -\\frac{1}{81} z^{-5} \\left(1 + z + z^{2}\\right)^{4} \\left(4 - 11z + 4z^{2}\\right)'
    """
    from .analysis import symbol_factorisation

    f = symbol_factorisation(mask)
    parts = [] if f.scalar == 1 else ["-" if f.scalar == -1 else rational_latex(f.scalar)]
    if f.shift:
        parts.append(_monomial(f.shift, "z"))
    if f.box_power:
        parts.append(
            rf"\left({polynomial_latex(box(f.arity))}\right)"
            + (f"^{{{f.box_power}}}" if f.box_power > 1 else "")
        )
    for coeffs, power in f.factors:
        parts.append(
            rf"\left({polynomial_latex(Laurent(list(coeffs), 0))}\right)"
            + (f"^{{{power}}}" if power > 1 else "")
        )
    body = " ".join(parts)
    if body in ("", "-"):
        body += "1"
    return f"{name}(z) = {body}"


def rules_latex(mask: Mask, sequence: str = "g", index: str = "n") -> str:
    r"""The refinement rules in a ``cases`` environment, one rule a line.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> print(rules_latex(bspline(0)))
    \begin{cases}
    g_{3n} = g_{n}, \\
    g_{3n+1} = g_{n}, \\
    g_{3n+2} = g_{n}
    \end{cases}
    """
    from .rules import format_rules

    lines = format_rules(mask, sequence=sequence, index=index, tex=True)
    return "\\begin{cases}\n" + ", \\\\\n".join(lines) + "\n\\end{cases}"


def scheme_latex(mask: Mask) -> str:
    r"""Mask, factored symbol and rules of ``mask``, each a display formula ``\[ ... \]``.

    Examples
    --------
    >>> from subdiv.families import bspline
    >>> print(scheme_latex(bspline(0)).splitlines()[0])
    \[ \{a_\alpha\}_{\alpha=0}^{2} = \left\{1, 1, 1\right\} \]
    """
    return "\n".join(
        [rf"\[ {mask_latex(mask)} \]", rf"\[ {symbol_latex(mask)} \]", rf"\[ {rules_latex(mask)} \]"]
    )
