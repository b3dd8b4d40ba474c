"""Ledger checkers of limit values and examples: supports and reproduction degrees, exact limits
of polynomial data, derivative identities, the errors of Alshammari's Lemma 1 and Theorems 1, 5,
values read from the figure and table jobs (Pitolli (2.6)-(2.13); Alshammari Sect. 3, Example 1).

Every checker follows the contract of :mod:`subdiv.repro.ledger` (``(claim, ctx) -> (computed,
ok, note)``, a different published value changes the verdict).

Public names:

- :data:`CHECKS` -- kind name -> checker, registered in :data:`subdiv.repro.ledger.KINDS`.
- ``k_<kind>`` -- the checker of each kind:

  - ``support`` (:func:`k_support`) -- Check the printed support ``[lo, hi]`` of a mask's basic limit function.
  - ``reproduction_degree`` (:func:`k_reproduction_degree`) -- Check the printed polynomial reproduction degree of each of ``masks``.
  - ``result_value`` (:func:`k_result_value`) -- Compare values read from a results JSON written by a figure/table job in this run.
  - ``support_within`` (:func:`k_support_within`) -- Support of the basic limit function ``[low/(m-1), high/(m-1)]`` lies in the printed interval.
  - ``support_length`` (:func:`k_support_length`) -- Length of the support of the basic limit function of each mask.
  - ``derivative_identity`` (:func:`k_derivative_identity`) -- Pitolli (2.13): ``phi_a^(l) = S_(d^l)^inf delta``, compared at the integers with the exact values of ``phi_a^(l)`` (via (2.14) and differences) and of ``phi_(d^l)``; also reports ``nabla^l phi_(d^l)``.
  - ``eq10`` (:func:`k_eq10`) -- Alshammari (10): ``R_A^(i+1) q^0 = q^(i+1) + psi0/81 q^(2),i+1 sum_(n<=i) 3^(-2n)`` for cubic q, read with ``q^(2),i+1 = D_2(q^i)`` (the unscaled D_2 of (7) applied at level 0), tested exactly for i = 0..2.
  - ``theorem1_psi`` (:func:`k_theorem1_psi`) -- Alshammari Theorem 1: ``R_A^inf q^0 = q + C q''`` with printed ``C = psi0/81``; exact limit of x^2 samples for one psi0. ``published``: ``"psi0/81"`` (any ``[a]psi0/b``).
  - ``one_step_error`` (:func:`k_one_step_error`) -- Alshammari Lemma 1 / (14): ``||R_A g^i - g^(i+1)|| / 3^(-2(i+i0))`` at i = i0 for g = x^2 (exact), with psi0 = tau 3^-i0 (Lemma 1) or tau 3^-2i0 (eq. (5)); bounded iff it does not grow with i0.
  - ``limit_error`` (:func:`k_limit_error`) -- Alshammari Theorem 5: ``||R_A^inf g^0 - g|| <= c 3^(-4 i0)`` for g = x^2 sampled at 3^-i0 (exact: the limit is g + (7 psi0/24) h^2 g''), psi0 = tau 3^-i0 (as in Thm 5) or tau 3^-2i0 ((5)).
  - ``eq5_tau`` (:func:`k_eq5_tau`) -- Alshammari Example 1: "psi0 = 3^-i0 which correspond to tau = 1 in (5)"; (5) is psi0 = tau 3^-2i0.
  - ``basic_limit_positive`` (:func:`k_basic_limit_positive`) -- Pitolli Sect. 2: the basic limit function of a bell-shaped mask is positive: exact values at the points i/3^level inside the support.
"""

from __future__ import annotations

import json
import re
from fractions import Fraction
from pathlib import Path

from ..derivative import limit_derivative
from ..families import alshammari_rules
from ..limit import basic_limit_at_integers, support_of_basic_limit_function
from ..polynomials import limit_of_polynomial, poly_eval, reproduction_degree
from ..rational import format_rational, parse_rational
from ..refine import Sequence, refine
from .claim_args import _bool, _err, _masks_of, _named_mask, _q, _search_verdict, _sup, _values_for

__all__ = [
    "CHECKS",
    "k_support",
    "k_reproduction_degree",
    "k_result_value",
    "k_support_within",
    "k_support_length",
    "k_derivative_identity",
    "k_eq10",
    "k_theorem1_psi",
    "k_one_step_error",
    "k_limit_error",
    "k_eq5_tau",
    "k_basic_limit_positive",
]


def k_support(claim, ctx):
    """Check the printed support ``[lo, hi]`` of a mask's basic limit function.

    Pitolli Sect. 2 (after (2.17)); Alshammari Sect. 2.

    Returns ``(computed, ok, note)``: the exact support, whether it equals the printed end points,
    and ``""``.
    """
    lo, hi = support_of_basic_limit_function(_named_mask(ctx, claim["mask"], claim))
    printed = [parse_rational(v) for v in claim["published"]]
    return f"[{format_rational(lo)}, {format_rational(hi)}]", [lo, hi] == printed, ""


def k_reproduction_degree(claim, ctx):
    """Check the printed polynomial reproduction degree of each of ``masks``.

    Alshammari Sect. 3.2 (polynomial generation and reproduction).

    Returns ``(computed, ok, note)``: the degree per mask, whether all equal ``published``, and ``""``.
    """
    degs = [reproduction_degree(_named_mask(ctx, n, claim)) for n in claim["masks"]]
    ok = all(d == int(claim["published"]) for d in degs)
    return ", ".join(f"`{n}`: {d}" for n, d in zip(claim["masks"], degs)), ok, ""


def _dig(obj, path):
    for key in path:
        obj = obj[key]
    return obj


def k_result_value(claim, ctx):
    """Compare values read from a results JSON written by a figure/table job in this run.

    Values shown in the figures and tables of both papers (Pitolli Fig. 5, Alshammari Figs. 5-6, Table 2).
    """
    data = json.loads(Path(ctx["results"][claim["result"]]).read_text(encoding="utf-8"))
    if claim["compare"] == "less":
        a, b = _dig(data, claim["left"]), _dig(data, claim["right"])
        ok = a < b
        return f"${a} < {b}$: {str(ok).lower()}", ok == bool(claim["published"]), ""
    value = _dig(data, claim["path"])
    return json.dumps(value, sort_keys=True), value == claim["published"], ""


def k_support_within(claim, ctx):
    """Support of the basic limit function ``[low/(m-1), high/(m-1)]`` lies in the printed interval.

    Pitolli Sect. 2; Alshammari Sect. 2.
    """
    lo, hi = (_q(v, claim) for v in claim["published"])
    parts, ok = [], True
    for label, m in _masks_of(claim, ctx):
        a, b = support_of_basic_limit_function(m)
        parts.append(f"{label}: [{format_rational(a)}, {format_rational(b)}]")
        ok = ok and lo <= a and b <= hi and (not claim.get("equal") or (a, b) == (lo, hi))
    return "; ".join(parts), ok, ""


def k_support_length(claim, ctx):
    """Length of the support of the basic limit function of each mask.

    Pitolli Sects. 2 and 5.
    """
    lengths = []
    for label, m in _masks_of(claim, ctx):
        a, b = support_of_basic_limit_function(m)
        lengths.append((label, b - a))
    computed = "; ".join(f"{label}: {format_rational(v)}" for label, v in lengths)
    if isinstance(claim["published"], bool):  # "the same support length"
        return computed, (len({v for _, v in lengths}) == 1) == claim["published"], ""
    want = _q(claim["published"], claim)
    return computed, all(v == want for _, v in lengths), ""


def k_derivative_identity(claim, ctx):
    """Pitolli (2.13): ``phi_a^(l) = S_(d^l)^inf delta``, compared at the integers with the exact values of
    ``phi_a^(l)`` (via (2.14) and differences) and of ``phi_(d^l)``; also reports ``nabla^l phi_(d^l)``."""
    order = int(claim["order"])
    parts, literal, corrected = [], True, True
    for label, m in _masks_of(claim, ctx):
        deriv = limit_derivative(m, Sequence.from_values([Fraction(1)]), order, 0, boundary="full")
        dphi = basic_limit_at_integers(m.divided_difference_mask(order))
        dv = {deriv.start + i: v for i, v in enumerate(deriv.values)}
        pv = {dphi.start + i: v for i, v in enumerate(dphi.values)}
        nab = dict(pv)
        for _ in range(order):
            nab = {j: nab.get(j, 0) - nab.get(j - 1, 0) for j in range(min(nab), max(nab) + 2)}
        keys = sorted(set(dv) | set(pv) | set(nab))
        literal = literal and all(dv.get(j, 0) == pv.get(j, 0) for j in keys)
        corrected = corrected and all(dv.get(j, 0) == nab.get(j, 0) for j in keys)
        parts.append(
            f"{label}: $\\varphi^{{({order})}}$ at integers = "
            f"[{', '.join(format_rational(dv.get(j, Fraction(0))) for j in keys)}], "
            f"$\\varphi_{{d^{_sup(order)}}}$ = [{', '.join(format_rational(pv.get(j, Fraction(0))) for j in keys)}]"
        )
    computed = (
        "; ".join(parts) + f"; $\\varphi^{{(l)}} = \\nabla^l \\varphi_{{d^l}}$: {str(corrected).lower()}"
    )
    return computed, literal == _bool(claim), ""


def k_eq10(claim, ctx):
    """Alshammari (10): ``R_A^(i+1) q^0 = q^(i+1) + psi0/81 q^(2),i+1 sum_(n<=i) 3^(-2n)`` for cubic q, read with
    ``q^(2),i+1 = D_2(q^i)`` (the unscaled D_2 of (7) applied at level 0), tested exactly for i = 0..2."""
    rows = []
    holds = True
    for p in claim["psi0"]:
        psi = _q(p, claim, "psi0")
        ra = alshammari_rules(psi)
        for qc in claim["q"]:
            q = [Fraction(c) for c in qc]
            radius = 40
            data = Sequence.from_values(
                [poly_eval(q, Fraction(j)) for j in range(-radius, radius + 1)], -radius
            )
            cur = data
            for i in range(3):
                cur = refine(ra, cur, 1)
                h = Fraction(1, 3 ** (i + 1))
                # psi0/81 * 21 * q'' * sum 3^-2n : D_2(q^i)_m = 21 q''(m 3^-(i+1)) * 3^-2i * 3^2i (scaled D^2)
                total = sum((Fraction(1, 9**n) for n in range(i + 1)), Fraction(0))
                ok = True
                for j, v in zip(range(cur.start, cur.start + len(cur.values)), cur.values):
                    x = j * h
                    dd = sum((k * (k - 1) * c * x ** (k - 2) for k, c in enumerate(q) if k >= 2), Fraction(0))
                    if v != poly_eval(q, x) + psi / 81 * 21 * dd * total:
                        ok = False
                        break
                rows.append((p, i, ok))
                holds = holds and ok
    fails = [f"$\\psi_0 = {p}, i = {i}$" for p, i, ok in rows if not ok]
    computed = "holds for all tested $\\psi_0$, $q$, $i$" if holds else "fails at " + ", ".join(fails[:4])
    return (
        computed,
        holds == _bool(claim),
        "$q^{(2),i+1}$ read as $21 q''$ (the value of $D_2(q^i)$ for cubic $q$)",
    )


def k_theorem1_psi(claim, ctx):
    """Alshammari Theorem 1: ``R_A^inf q^0 = q + C q''`` with printed ``C = psi0/81``; exact limit of x^2
    samples for one psi0.  ``published``: ``"psi0/81"`` (any ``[a]psi0/b``)."""
    text = str(claim["published"]).replace(" ", "")
    m = re.fullmatch(r"(\d*)\*?psi0/(\d+)", text)
    if not m:
        raise _err(claim, "published", claim["published"], "expected the form 'psi0/81' or '7psi0/24'")
    coef = Fraction(int(m.group(1) or 1), int(m.group(2)))
    psi = _q(claim["psi0"], claim, "psi0")
    c = limit_of_polynomial(alshammari_rules(psi), [0, 0, 1])[0] / 2
    return (
        f"$C = {format_rational(c)}$ "
        + (f"($= {format_rational(c / psi)}\\,\\psi_0$)" if psi else "(at $\\psi_0 = 0$)"),
        c == coef * psi,
        "",
    )


def k_one_step_error(claim, ctx):
    """Alshammari Lemma 1 / (14): ``||R_A g^i - g^(i+1)|| / 3^(-2(i+i0))`` at i = i0 for g = x^2 (exact), with
    psi0 = tau 3^-i0 (Lemma 1) or tau 3^-2i0 (eq. (5)); bounded iff it does not grow with i0."""
    tau = _q(claim.get("tau", "1"), claim, "tau")
    rule = claim["psi_rule"]
    ratios = []
    for i0 in claim["i0"]:
        psi = tau * Fraction(1, 3**i0) if rule == "lemma1" else tau * Fraction(1, 9**i0)
        h = Fraction(1, 3**i0)
        data = [(n * h) ** 2 for n in range(-6, 7)]
        out = refine(alshammari_rules(psi), Sequence.from_values(data, -6), 1)
        err = max(abs(v - ((out.start + k) * h / 3) ** 2) for k, v in enumerate(out.values))
        ratios.append(err / Fraction(1, 3 ** (4 * i0)))
    bounded = all(b <= a for a, b in zip(ratios[:-1], ratios[1:]))
    computed = (
        "ratios " + ", ".join(format_rational(r) for r in ratios) + f" for {_values_for('i0', claim['i0'])}"
    )
    return computed, bounded == _bool(claim), "exact for $g = x^2$"


def k_limit_error(claim, ctx):
    """Alshammari Theorem 5: ``||R_A^inf g^0 - g|| <= c 3^(-4 i0)`` for g = x^2 sampled at 3^-i0 (exact:
    the limit is g + (7 psi0/24) h^2 g''), psi0 = tau 3^-i0 (as in Thm 5) or tau 3^-2i0 ((5))."""
    tau = _q(claim.get("tau", "1"), claim, "tau")
    ratios = []
    for i0 in claim["i0"]:
        h = Fraction(1, 3**i0)
        psi = tau * h if claim["psi_rule"] == "theorem5" else tau * h * h
        c = limit_of_polynomial(alshammari_rules(psi), [0, 0, 1])[0]  # limit of n^2 samples minus n^2
        err = c * h * h
        ratios.append(err / h**4)
    bounded = all(b <= a for a, b in zip(ratios[:-1], ratios[1:]))
    return (
        "$\\mathrm{error}/3^{-4i_0} = "
        + ", ".join(format_rational(r) for r in ratios)
        + f"$ for {_values_for('i0', claim['i0'])}",
        bounded == _bool(claim),
        "exact for $g = x^2$",
    )


def k_eq5_tau(claim, ctx):
    """Alshammari Example 1: "psi0 = 3^-i0 which correspond to tau = 1 in (5)"; (5) is psi0 = tau 3^-2i0."""
    taus = [Fraction(1, 3**i) * 9**i for i in claim["i0"]]
    text = str(claim["published"]).replace(" ", "")
    if text.endswith("^i0"):
        base = _q(text[:-3], claim)
        ok = all(t == base**i for t, i in zip(taus, claim["i0"]))
    else:
        want = _q(text, claim)
        ok = all(t == want for t in taus)
    computed = (
        "$\\tau = " + ", ".join(format_rational(t) for t in taus) + f"$ for {_values_for('i0', claim['i0'])}"
    )
    return computed, ok, ""


def k_basic_limit_positive(claim, ctx):
    """Pitolli Sect. 2: the basic limit function of a bell-shaped mask is positive: exact values at the
    points i/3^level inside the support."""
    level = int(claim.get("level", 2))
    bad = []
    for label, m in _masks_of(claim, ctx):
        from ..limit import basic_limit_function

        phi = basic_limit_function(m, level)
        inner = list(phi.values)
        if not all(v > 0 for v in inner[1:-1]):
            bad.append(label)
    return _search_verdict(
        claim,
        bad,
        f"positive at all level-{level} points inside the support",
        lambda b: f"not positive for {', '.join(b)}",
        f"sampled at $i/3^{_sup(level)}$ (exact values)",
    )


#: kind name -> checker (registered in subdiv.repro.ledger.KINDS)
CHECKS = {
    "support": k_support,
    "reproduction_degree": k_reproduction_degree,
    "result_value": k_result_value,
    "support_within": k_support_within,
    "support_length": k_support_length,
    "derivative_identity": k_derivative_identity,
    "eq10": k_eq10,
    "theorem1_psi": k_theorem1_psi,
    "one_step_error": k_one_step_error,
    "limit_error": k_limit_error,
    "eq5_tau": k_eq5_tau,
    "basic_limit_positive": k_basic_limit_positive,
}
