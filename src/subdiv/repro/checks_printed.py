r"""Ledger checkers of printed data, tables and text: Table 2 of Alshammari against every reading,
printed samples and differences, two places that state one value, printed labels, and the
statements that cannot be checked.

Every checker follows the contract of :mod:`subdiv.repro.ledger` (``(claim, ctx) -> (computed,
ok, note)``, a different published value changes the verdict).

Public names:

- :data:`CHECKS` -- kind name -> checker, registered in :data:`subdiv.repro.ledger.KINDS`.
- ``k_<kind>`` -- the checker of each kind:

  - ``table2_orders`` (:func:`k_table2_orders`) -- Check Alshammari's printed Table 2 convergence orders of ``function`` against every reading of the paper in the Table 2 fit (``results/alshammari2025/table2_fit.json``).
  - ``table2_values`` (:func:`k_table2_values`) -- Does any reading of the paper give the printed errors at their printed number of digits?
  - ``samples_function`` (:func:`k_samples_function`) -- Do printed data equal samples of a candidate function to their printed digits?
  - ``printed_pair`` (:func:`k_printed_pair`) -- Two places of a paper that state one value (e.g. the psi0 of Fig. 3): equal as exact numbers? The note gives the effect on the curve (max difference of the refined Example 3 data, 3 steps).
  - ``printed_difference`` (:func:`k_printed_difference`) -- One printed difference of Examples 5/6 (Alshammari) against the difference of the printed data, to the printed number of digits; ``order`` 1: g_(n+1) - g_n, 2: g_(n-1) - 2 g_n + g_(n+1).
  - ``unverifiable`` (:func:`k_unverifiable`) -- A statement that cannot be checked from the paper (the reason is the note).
  - ``printed_label`` (:func:`k_printed_label`) -- A printed label against the labels the paper itself defines (``labels``, transcribed with their location in ``quantity``): a parameter name (Pitolli Sect. 3 ``\beta = 4/27`` for the family ``a(\gamma, \zeta, \eta)``), an index order (``a_{\alpha,N,\gamma}`` against ``a_{\alpha,\gamma,N}`` of (5.3)), a scheme symbol, a reference or a theorem number.
"""

from __future__ import annotations

import json
import re
from fractions import Fraction
from pathlib import Path

from ..families import alshammari_rules
from ..rational import format_rational, parse_rational, printed_digits
from ..refine import Sequence, refine
from .claim_args import _diff, _err, _ne, _q, _tex

__all__ = [
    "CHECKS",
    "k_table2_orders",
    "k_table2_values",
    "k_samples_function",
    "k_printed_pair",
    "k_printed_difference",
    "k_unverifiable",
    "k_printed_label",
]


def k_table2_orders(claim, ctx):
    """Check Alshammari's printed Table 2 convergence orders of ``function`` against every reading
    of the paper in the Table 2 fit (``results/alshammari2025/table2_fit.json``).

    Returns ``(computed, ok, note)``: the orders of each reading (to one decimal), True if any
    reading that is not a reference reproduces the printed orders, and which readings do.
    """
    data = json.loads(Path(ctx["results"]["alshammari2025_table2_fit"]).read_text(encoding="utf-8"))
    func = claim["function"]
    printed = [str(v) for v in claim["published"]]
    matches = []
    summary = []
    for name, reading in sorted(data["readings"].items()):
        got = reading[f"orders_{func}"][1:]
        rounded = [f"{float(v):.1f}" if v not in ("inf", "nan") else v for v in got]
        reference = reading["variant"].get("reference", False)
        summary.append(f"{name}{' (reference, not a reading)' if reference else ''}: {' '.join(rounded)}")
        if rounded == printed and not reference:
            matches.append(name)
    note = (
        ("readings reproducing the printed orders: " + ", ".join(matches))
        if matches
        else "no reading reproduces the printed orders"
    )
    return "; ".join(summary), bool(matches), note


def k_table2_values(claim, ctx):
    """Does any reading of the paper give the printed errors at their printed number of digits?

    Alshammari Table 2 and Example 1.
    """
    import mpmath

    data = json.loads(Path(ctx["results"]["alshammari2025_table2_fit"]).read_text(encoding="utf-8"))
    func = claim["function"]
    printed = [str(v) for v in claim["published"]]
    matches, ratios = [], []
    with mpmath.workdps(30):
        for name, reading in sorted(data["readings"].items()):
            if reading["variant"].get("reference", False):
                continue
            got = reading[f"values_{func}"]
            same = all(
                mpmath.nstr(mpmath.mpf(g), printed_digits(p), min_fixed=1, max_fixed=0)
                == mpmath.nstr(mpmath.mpf(p), printed_digits(p), min_fixed=1, max_fixed=0)
                for g, p in zip(got, printed)
            )
            if same and len(got) == len(printed):
                matches.append(name)
            r = [mpmath.mpf(g) / mpmath.mpf(p) for g, p in zip(got, printed)]
            ratios.append(f"{name}: computed/published {mpmath.nstr(min(r), 3)}..{mpmath.nstr(max(r), 3)}")
    fit = data["fit_published_to_C_81^-i0"][func]
    computed = (
        "readings matching at the printed digits: "
        + (", ".join(matches) if matches else "none")
        + "; "
        + "; ".join(ratios)
    )
    note = f"the printed column is C 81^-i0 with C = {fit['C']} (max relative deviation {fit['max_ratio_deviation']})"
    return computed, bool(matches), note


def _decimal_half_unit(text: str) -> Fraction:
    text = str(text)
    return Fraction(1, 2 * 10 ** len(text.split(".")[1])) if "." in text else Fraction(1, 2)


def _logistic(x):
    import mpmath

    return 1 / (1 + mpmath.exp(-x))


def _logistic_derivative(x):
    import mpmath

    e = mpmath.exp(-x)
    return e / (1 + e) ** 2


def _exp_sq(x):
    import mpmath

    return mpmath.exp((x - 2) ** 2)


#: functions the printed data of Alshammari Examples 5 and 6 may sample (mpmath, imported on use)
CANDIDATES = {"logistic": _logistic, "logistic_derivative": _logistic_derivative, "exp_sq": _exp_sq}


def k_samples_function(claim, ctx):
    """Do printed data equal samples of a candidate function to their printed digits?

    Alshammari Tables 3 and 5 (the data of Examples 5-6).
    """
    import mpmath

    f = CANDIDATES[claim["candidate"]]
    bad = []
    with mpmath.workdps(30):
        for x, y in zip(claim["x"], claim["y"]):
            xv = parse_rational(x)
            value = f(mpmath.mpf(xv.numerator) / xv.denominator)
            if (
                abs(value - mpmath.mpf(str(y)))
                > mpmath.mpf(_decimal_half_unit(y).numerator) / _decimal_half_unit(y).denominator
                + mpmath.mpf(10) ** -20
            ):
                bad.append(f"x={x}: printed {y}, {claim['candidate']} = {mpmath.nstr(value, 4)}")
    ok = not bad
    return (
        ("all printed values agree to their digits" if ok else "; ".join(bad)),
        ok == bool(claim["published"]),
        "",
    )


def k_printed_pair(claim, ctx):
    """Two places of a paper that state one value (e.g. the psi0 of Fig. 3): equal as exact numbers? The
    note gives the effect on the curve (max difference of the refined Example 3 data, 3 steps).

    Either paper; the claim's ``location`` names both places.
    """
    pub = claim["published"]
    if isinstance(pub["first"], list):
        a, b = ([_q(v, claim, f"published.{k}") for v in pub[k]] for k in ("first", "second"))
        diff = [i for i in range(max(len(a), len(b))) if i >= len(a) or i >= len(b) or a[i] != b[i]]
        return ("equal" if not diff else f"differ at positions {diff}"), not diff, ""
    a, b = (_q(pub[k], claim, f"published.{k}") for k in ("first", "second"))
    note = ""
    if claim.get("data"):
        data = [_q(v, claim, "data") for v in claim["data"]]
        ra = refine(alshammari_rules(a), Sequence.from_values(data), 3)
        rb = refine(alshammari_rules(b), Sequence.from_values(data), 3)
        note = f"curves for the two values differ by up to {float(max(abs(x - y) for x, y in zip(ra.values, rb.values))):.4f} after 3 steps"
    relation = (
        _tex(f"{format_rational(a)} = {format_rational(b)}")
        if a == b
        else _ne(format_rational(a), format_rational(b))
    )
    return relation, a == b, note


def k_printed_difference(claim, ctx):
    """One printed difference of Examples 5/6 (Alshammari) against the difference of the printed data,
    to the printed number of digits; ``order`` 1: g_(n+1) - g_n, 2: g_(n-1) - 2 g_n + g_(n+1)."""
    y = [_q(v, claim, "y") for v in claim["y"]]
    d = _diff(y, int(claim["order"]))
    i = int(claim["index"])
    text = str(claim["published"])
    half = Fraction(1, 2 * 10 ** len(text.split(".")[1])) if "." in text else Fraction(1, 2)
    if i >= len(d):
        return f"(no such difference: {len(y)} data give {len(d)} differences)", False, ""
    return format_rational(d[i]), abs(d[i] - _q(text, claim)) <= half, f"difference {i + 1} of {len(d)}"


def k_unverifiable(claim, ctx):
    """A statement that cannot be checked from the paper (the reason is the note).

    Statements of either paper that no computation can decide (cited in each claim's location).
    """
    return "not computable from the paper", None, claim["reason"]


_FONT = re.compile(r"\\(?:mathcal|mathbf|mathrm|boldsymbol|mathit)\{([^{}]*)\}")


_SPACE = re.compile(r"\\(?:,|;|!|quad|qquad)|[\s$*]")


def _label(text) -> str:
    """A label without spacing, math delimiters and font commands (``\\mathcal{S}`` is ``S``)."""
    text = str(text)
    prev = None
    while prev != text:
        prev, text = text, _FONT.sub(r"\1", text)
    return _SPACE.sub("", text)


def k_printed_label(claim, ctx):
    """A printed label against the labels the paper itself defines (``labels``, transcribed with
    their location in ``quantity``): a parameter name (Pitolli Sect. 3 ``\\beta = 4/27`` for the
    family ``a(\\gamma, \\zeta, \\eta)``), an index order (``a_{\\alpha,N,\\gamma}`` against
    ``a_{\\alpha,\\gamma,N}`` of (5.3)), a scheme symbol, a reference or a theorem number.

    ``published`` is the label as printed; match iff it equals one of ``labels`` after dropping
    spacing, ``$`` and font commands (``\\mathcal``, ``\\mathbf``).  Returns
    ``(computed, ok, note)``: the label found among the defined ones (or that none is), the
    verdict, and the defined labels.
    """
    labels = claim["labels"]
    if not isinstance(labels, list) or not labels:
        raise _err(claim, "labels", labels, "a non-empty list of the labels the paper defines")
    printed = _label(claim["published"])
    hit = next((lab for lab in labels if _label(lab) == printed), None)
    computed = f"defined: {_as_formula(hit)}" if hit is not None else "not among the defined labels"
    return computed, hit is not None, "defined labels: " + ", ".join(_as_formula(x) for x in labels)


def _as_formula(label) -> str:
    """A transcribed label as the reader should see it: TeX source inside ``$...$``, a plain name as it is."""
    text = str(label)
    return f"${text}$" if "$" not in text and re.search(r"[\\_^{]", text) else text


#: kind name -> checker (registered in subdiv.repro.ledger.KINDS)
CHECKS = {
    "table2_orders": k_table2_orders,
    "table2_values": k_table2_values,
    "samples_function": k_samples_function,
    "printed_pair": k_printed_pair,
    "printed_difference": k_printed_difference,
    "unverifiable": k_unverifiable,
    "printed_label": k_printed_label,
}
