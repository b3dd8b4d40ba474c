"""Reading the arguments of a ledger claim for the checkers, with one-line errors, and small
formatting helpers shared by the checker modules (``subdiv.repro.checks_*``) and the engine
(:mod:`subdiv.repro.ledger`).  No checker is defined here.

- ``_fmt_list``
- ``_named_mask``
- ``_err``
- ``_q``
- ``_bool``
- ``_search_verdict`` -- Verdict of a "for all" claim checked by a search: ``bad`` is the first counterexample found (``None``: none) or the list of failures (empty: none); ``fails_text(bad)`` describes them.
- ``_int``
- ``_mask``
- ``_grid_points`` -- ``[(label, params)]`` of the cartesian product ``claim['grid']`` plus ``claim['fixed']``.
- ``_family_mask``
- ``_masks_of`` -- ``[(label, mask)]`` from ``masks: [names]`` or ``family`` + ``grid``.
- ``_random_exact``
- ``_diff``
- ``_d2_operator`` -- The operator D_2 of Alshammari (7) at level 0 as a mask (D^2 g_n = g_(n-1) - 2 g_n + g_(n+1)).
- ``_family``
- ``_coef``
- ``_tex`` -- A formula as inline TeX, ``$...$`` (the report typesets it).
- ``_tex_name`` -- A parameter name as TeX: ``psi0`` -> ``\\psi_0``, ``gamma`` -> ``\\gamma``, ``i0`` -> ``i_0``.
- ``_sup`` -- A superscript (or subscript) braced when longer than one character.
- ``_ck`` -- The smoothness class ``$C^k$``.
- ``_ne`` -- ``$a \\ne b$``.
- ``_code`` -- An identifier (mask, family, file name) as a code span.
- ``_point`` -- One parameter point as TeX, ``$N = 2, \\gamma = 1/4$``.
- ``_values_for`` -- ``"<values> for $\\psi_0$ = ..."`` style lists: ``$\\psi_0 \\in \\{0, 2/7\\}$``.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

from ..errors import SubdivError
from ..families import FAMILIES, make_mask, mask_from_rules
from ..mask import Mask
from ..rational import format_rational, parse_rational
from .config import ConfigError
from .mathml import PARAMETER_TEX

__all__ = [
    "_fmt_list",
    "_named_mask",
    "_err",
    "_q",
    "_bool",
    "_search_verdict",
    "_int",
    "_mask",
    "_grid_points",
    "_family_mask",
    "_masks_of",
    "_random_exact",
    "_diff",
    "_d2_operator",
    "_family",
    "_coef",
    "_tex",
    "_tex_name",
    "_sup",
    "_ck",
    "_ne",
    "_code",
    "_point",
    "_values_for",
]


def _tex(formula) -> str:
    """A formula as inline TeX (``$...$``), which the report typesets.

    >>> _tex("x^2")
    '$x^2$'
    """
    return f"${formula}$"


def _tex_name(name) -> str:
    r"""A parameter name as TeX (unknown names as they are).

    >>> _tex_name("psi0"), _tex_name("N"), _tex_name("i0")
    ('\\psi_0', 'N', 'i_0')
    """
    return PARAMETER_TEX.get(str(name), str(name))


def _sup(value) -> str:
    """A super- or subscript, braced when longer than one character.

    >>> _sup(2), _sup(-1), _sup("-2i_0")
    ('2', '{-1}', '{-2i_0}')
    """
    text = str(value)
    return text if len(text) == 1 else "{" + text + "}"


def _ck(k) -> str:
    """The smoothness class ``C^k`` as TeX.

    >>> _ck(1), _ck(-1)
    ('$C^1$', '$C^{-1}$')
    """
    return _tex(f"C^{_sup(k)}")


def _ne(a, b) -> str:
    r"""``a != b`` as TeX.

    >>> _ne("22/5", 5)
    '$22/5 \\ne 5$'
    """
    return _tex(f"{a} \\ne {b}")


def _code(name) -> str:
    """An identifier (a mask, family or file name) as a code span.

    >>> _code("a_g3o2_n3")
    '`a_g3o2_n3`'
    """
    return f"`{name}`"


def _point(params) -> str:
    r"""One parameter point ``{name: value}`` (in the given order) as TeX, ``""`` if empty.

    >>> _point({"N": 2, "gamma": "1/4"})
    '$N = 2, \\gamma = 1/4$'
    """
    if not params:
        return ""
    return _tex(", ".join(f"{_tex_name(k)} = {v}" for k, v in params.items()))


def _values_for(name, values) -> str:
    r"""A list of parameter values as TeX, ``$\psi_0 \in \{0, 2/7\}$``.

    >>> _values_for("psi0", ["0", "2/7"])
    '$\\psi_0 \\in \\{0, 2/7\\}$'
    """
    return _tex(f"{_tex_name(name)} \\in \\{{{', '.join(map(str, values))}\\}}")


def _fmt_list(values) -> str:
    return "[" + ", ".join(format_rational(v) if isinstance(v, Fraction) else str(v) for v in values) + "]"


def _named_mask(ctx, name, claim):
    if name not in ctx["masks"]:
        raise ConfigError(
            f"config/claims.yaml: {claim['id']}: mask {name!r} is not defined in config/masks.yaml"
        )
    return ctx["masks"][name]


def _err(claim, key, value, what):
    return ConfigError(f"config/claims.yaml: {claim['id']}.{key}: {value!r}: {what}")


def _q(text, claim, key="published") -> Fraction:
    try:
        return parse_rational(text, what=f"{claim['id']} {key}")
    except SubdivError as err:
        raise _err(claim, key, text, str(err)) from None


def _bool(claim) -> bool:
    pub = claim["published"]
    if not isinstance(pub, bool):
        raise _err(claim, "published", pub, "must be true or false for this kind")
    return pub


def _search_verdict(claim, bad, holds_text: str, fails_text, note: str = "") -> tuple[str, bool, str]:
    """Verdict of a "for all" claim checked by a search: ``bad`` is the first counterexample found
    (``None``: none) or the list of failures (empty: none); ``fails_text(bad)`` describes them."""
    holds = bad is None or (isinstance(bad, list) and not bad)
    return (holds_text if holds else fails_text(bad)), holds == _bool(claim), note


def _int(claim) -> int:
    pub = claim["published"]
    if isinstance(pub, bool) or not isinstance(pub, int):
        raise _err(claim, "published", pub, "must be an integer for this kind")
    return pub


def _mask(ctx, claim, name):
    if name not in ctx["masks"]:
        raise _err(claim, "mask", name, "no such mask in config/masks.yaml")
    return ctx["masks"][name]


def _grid_points(claim):
    """``[(label, params)]`` of the cartesian product ``claim['grid']`` plus ``claim['fixed']``; the
    label is the point as TeX (:func:`_point`)."""
    grid = claim.get("grid", {})
    fixed = claim.get("fixed", {})
    keys = sorted(grid)
    out = []
    for combo in itertools.product(*(grid[k] for k in keys)):
        params = dict(fixed, **dict(zip(keys, combo)))
        label = _point(dict(zip(keys, combo)))
        out.append((label, params))
    return out or [("", dict(fixed))]


def _family_mask(claim, family, params):
    if family not in FAMILIES:
        raise _err(claim, "family", family, f"unknown; known: {', '.join(sorted(FAMILIES))}")
    fam = FAMILIES[family]
    return make_mask(family, **{k: v for k, v in params.items() if k in fam.params})


def _masks_of(claim, ctx):
    """``[(label, mask)]`` from ``masks: [names]`` (labels: the names as code) or ``family`` +
    ``grid`` (labels: the points as TeX)."""
    if "masks" in claim:
        return [(_code(n), _mask(ctx, claim, n)) for n in claim["masks"]]
    if "mask" in claim:
        return [(_code(claim["mask"]), _mask(ctx, claim, claim["mask"]))]
    return [(label, _family_mask(claim, claim["family"], p)) for label, p in _grid_points(claim)]


def _random_exact(rng, n, lo=-6, hi=6):
    return [Fraction(rng.randint(lo, hi), rng.randint(1, 4)) for _ in range(n)]


def _diff(values, order=1):
    for _ in range(order):
        values = [b - a for a, b in zip(values[:-1], values[1:])]
    return values


# ------------------------------------------------------------------ Alshammari (2025)
def _d2_operator() -> Mask:
    """The operator D_2 of Alshammari (7) at level 0 as a mask (D^2 g_n = g_(n-1) - 2 g_n + g_(n+1))."""
    second = {-1: Fraction(1), 0: Fraction(-2), 1: Fraction(1)}
    rules = {0: {}, 1: {}, 2: {}}
    for r, weights in ((0, {0: 21}), (1, {0: 14, 1: 7}), (2, {0: 7, 1: 14})):
        for shift, w in weights.items():
            for j, c in second.items():
                rules[r][shift + j] = rules[r].get(shift + j, Fraction(0)) + w * c
    return mask_from_rules(rules, 3)


def _family(claim, params):
    fam = claim["family"]
    if fam not in FAMILIES:
        raise _err(claim, "family", fam, f"unknown; known: {', '.join(sorted(FAMILIES))}")
    return make_mask(fam, **{k: v for k, v in params.items() if k in FAMILIES[fam].params})


def _coef(a: Mask) -> dict:
    return {a.offset + i: c for i, c in enumerate(a.coefficients)}
