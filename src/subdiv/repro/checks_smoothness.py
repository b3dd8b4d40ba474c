"""Ledger checkers of smoothness: certified ``C^k`` of masks and family grids, parameter
intervals of contractivity, and the paper's ``C^k`` ranges against the proven exact ends
(Pitolli (2.13), Sects. 3-6; Alshammari Sect. 3).

Every checker follows the contract of :mod:`subdiv.repro.ledger` (``(claim, ctx) -> (computed,
ok, note)``, a different published value changes the verdict).

Public names:

- :data:`CHECKS` -- kind name -> checker, registered in :data:`subdiv.repro.ledger.KINDS`.
- ``k_<kind>`` -- the checker of each kind:

  - ``smoothness`` (:func:`k_smoothness`) -- Check the claim that a mask's limit functions are ``C^k`` with ``k = published``.
  - ``interval_l1`` (:func:`k_interval_l1`) -- Check a printed parameter interval of a family on which the ``k``-th difference scheme is contractive with ``L = 1`` (:func:`~subdiv.smoothness.contractivity_interval_l1`).
  - ``smoothness_grid`` (:func:`k_smoothness_grid`) -- ``C^k`` claimed for every mask (or grid point): certified (exact contractivity, Pitolli (2.13), Alshammari Thms 2-3) and excluded (spectral bound) values; ``mode: exact`` also claims "not C^(k+1)".
  - ``same_smoothness_as_bspline`` (:func:`k_same_smoothness_as_bspline`) -- Pitolli Sect. 6: S_{a_gamma,N} "have the same smoothness as the B-spline schemes" (b_N is C^(N-1)).
  - ``exact_range`` (:func:`k_exact_range`) -- How the paper's C^k range compares with the proven one (results/regularity/exact_ranges.json).
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

from ..errors import SubdivError
from ..families import alshammari_rules, bspline
from ..rational import format_rational, parse_rational
from ..smoothness import certify_smoothness, contractivity_interval_l1, smoothness_upper_bound
from .claim_args import _ck, _family_mask, _grid_points, _int, _masks_of, _named_mask, _search_verdict, _sup

__all__ = [
    "CHECKS",
    "k_smoothness",
    "k_interval_l1",
    "k_smoothness_grid",
    "k_same_smoothness_as_bspline",
    "k_exact_range",
]


def k_smoothness(claim, ctx):
    """Check the claim that a mask's limit functions are ``C^k`` with ``k = published``.

    Pitolli (2.13) and Sects. 3-6; Alshammari Theorems 2-3.

    Returns ``(computed, ok, note)``: the certified order (with the product length ``L``) and the
    upper bound, True if certified ``>= k``, False if the upper bound is below ``k``, None
    (unverifiable) in between, and the reason of the upper bound.
    """
    mask = _named_mask(ctx, claim["mask"], claim)
    cert = certify_smoothness(mask, ctx["max_L"])
    upper = smoothness_upper_bound(mask)
    k = int(claim["published"])
    computed = f"certified {_ck(cert.certified_k)} ($L = {cert.L}$); not {_ck(upper['upper_k'] + 1)}"
    if cert.certified_k >= k:
        ok = True
    elif upper["upper_k"] < k:
        ok = False
    else:
        ok = None
    return computed, ok, _upper_reason(upper, mask.arity)


def _upper_reason(upper: dict, arity: int) -> str:
    r"""The reason of :func:`~subdiv.smoothness.smoothness_upper_bound` with its formulas as TeX.

    >>> _upper_reason({"excluded_k": 4, "spectral_bound": 1.0, "reason": ""}, 3)
    'spectral radius bound $1 \\ge 1$ for $m^4 a/(1+z+\\dots)^5$'
    >>> _upper_reason({"excluded_k": 3, "spectral_bound": None, "reason": ""}, 3)
    'symbol has only 3 factors $(1+z+\\dots+z^2)$'
    """
    k, rho = upper["excluded_k"], upper["spectral_bound"]
    if upper.get("upper_k") == -1:
        return upper["reason"]  # sum rules (2.8) fail
    if rho is not None:
        return f"spectral radius bound ${rho:.6g} \\ge 1$ for $m^{_sup(k)} a/(1+z+\\dots)^{_sup(k + 1)}$"
    return f"symbol has only {k} factors $(1+z+\\dots+z^{_sup(arity - 1)})$"


def k_interval_l1(claim, ctx):
    """Check a printed parameter interval of a family on which the ``k``-th difference scheme is
    contractive with ``L = 1`` (:func:`~subdiv.smoothness.contractivity_interval_l1`).

    Pitolli Sect. 3: the parameter ranges of a(gamma, zeta, eta), by contractivity (2.13).

    Returns ``(computed, ok, note)``: the exact interval (or ``"empty"``), whether it equals the
    printed end points, and a fixed note.
    """
    family = {"alshammari": alshammari_rules}[claim["family"]]
    interval = contractivity_interval_l1(family, int(claim["k"]))
    printed = [parse_rational(v) for v in claim["published"]]
    computed = (
        "empty" if interval is None else f"({format_rational(interval[0])}, {format_rational(interval[1])})"
    )
    return computed, interval is not None and list(interval) == printed, "exact L = 1 contractivity interval"


def _smooth(mask, max_L):
    cert = certify_smoothness(mask, max_L)
    upper = smoothness_upper_bound(mask)["upper_k"]
    return cert.certified_k, upper


def k_smoothness_grid(claim, ctx):
    """``C^k`` claimed for every mask (or grid point): certified (exact contractivity, Pitolli (2.13),
    Alshammari Thms 2-3) and excluded (spectral bound) values; ``mode: exact`` also claims "not C^(k+1)".

    match: every mask certified ``>= k`` (and, for ``exact``, excluded above ``k``);
    mismatch: some mask is excluded at ``k`` (or, for ``exact``, certified above ``k``);
    otherwise unverifiable.
    """
    k = _int(claim)
    exact = claim.get("mode", "at_least") == "exact"
    parts, ok = [], True
    for label, mask in _masks_of(claim, ctx):
        cert, upper = _smooth(mask, ctx["max_L"])
        parts.append(f"{label}: certified {_ck(cert)}, not {_ck(upper + 1)}")
        if upper < k or (exact and cert > k):
            ok = False
        elif ok is not False and (cert < k or (exact and upper > k)):
            ok = None
    return (
        "; ".join(parts),
        ok,
        "certified = proven by the exact norm test; 'not $C^j$' = excluded by the spectral bound",
    )


def k_same_smoothness_as_bspline(claim, ctx):
    """Pitolli Sect. 6: S_{a_gamma,N} "have the same smoothness as the B-spline schemes" (b_N is C^(N-1))."""
    bad = []
    for label, params in _grid_points(claim):
        cert, upper = _smooth(_family_mask(claim, claim["family"], params), ctx["max_L"])
        bc, bu = _smooth(bspline(int(params["N"])), ctx["max_L"])
        if cert != bc or upper != bu:
            bad.append(f"{label} ({_ck(cert)}, B-spline {_ck(bc)})")
    return _search_verdict(
        claim,
        bad,
        "same certified and excluded orders at every grid point",
        lambda b: "differs at " + ", ".join(b),
    )


def _exact_end_status(value: Fraction, paper_closed: bool, end: dict, side: str) -> str:
    """``same`` / ``short`` / ``beyond`` / ``unknown`` of a paper's end against a proven end of
    ``exact_ranges.json`` (its exact value, or its bracket when ``form`` is ``bracket``)."""
    inward = 1 if side == "lower" else -1  # the direction into the range
    if end["form"] == "bracket":
        inside = Fraction(end["inside"])
        outside = None if end["outside"] is None else Fraction(end["outside"])
        if (value - inside) * inward > 0:
            return "short"
        if outside is None:
            return "same" if value == inside else "unknown"
        return "beyond" if (value - outside) * inward < 0 else "same"
    lo, hi = (Fraction(v) for v in end["interval"])
    if end["form"] == "rational":
        if value == lo:
            if paper_closed == end["closed"]:
                return "same"
            return "beyond" if paper_closed else "short"
        return "short" if (value - lo) * inward > 0 else "beyond"
    if lo <= value <= hi:  # an irrational end cannot equal the printed rational
        return "unknown"
    return "short" if (value - (lo if inward > 0 else hi)) * inward > 0 else "beyond"


def k_exact_range(claim, ctx):
    """How the paper's C^k range compares with the proven one (results/regularity/exact_ranges.json).

    The C^k ranges claimed by either paper for its one-parameter family.

    The JSR curves (:mod:`subdiv.repro.regularity_curves`) give each end of
    ``{param : alpha > k}`` exactly (a rational or an isolated algebraic number, proven on both
    sides; a ``bracket`` when no closed form is found) and whether it belongs to the range.  Per
    end the paper's value is ``same`` (equal, and open/closed alike), ``short`` (strictly inside
    the proven range, or open where the proven end is closed: the range reaches further) or
    ``beyond`` (outside the proven range, or closed at an end where ``C^k`` is excluded: the paper
    claims too much).  Published: ``wider`` (the proven range strictly contains the paper's),
    ``equal`` (both ends the same) or ``narrower``.
    """

    data = json.loads(Path(ctx["results"]["regularity_exact_ranges"]).read_text(encoding="utf-8"))
    entry = next((e for e in data if e["curve"] == claim["curve"] and int(e["k"]) == int(claim["k"])), None)
    if entry is None or not (entry.get("paper") or {}).get("range"):
        raise SubdivError(
            f"no exact range of curve {claim['curve']!r} for k = {claim['k']} with a paper range"
        )
    if entry["lower"] is None or entry["upper"] is None:
        raise SubdivError(f"curve {claim['curve']!r}: C^{claim['k']} is proven nowhere on the scan")
    lo_pub, hi_pub = (Fraction(v) for v in entry["paper"]["range"])
    closed = bool(entry["paper"]["closed"])
    ends = (
        _exact_end_status(lo_pub, closed, entry["lower"], "lower"),
        _exact_end_status(hi_pub, closed, entry["upper"], "upper"),
    )
    if "beyond" in ends:
        relation = "narrower"
    elif "unknown" in ends:
        relation = "unknown"
    elif "short" in ends:
        relation = "wider"
    else:
        relation = "equal"
    shown = []
    for side in ("lower", "upper"):
        b = entry[side]
        shown.append(f"{side} end {b['exact']} ({b['kind']}, {'closed' if b['closed'] else 'open'})")
    brackets = "[]" if closed else "()"
    computed = (
        f"paper {brackets[0]}{entry['paper']['range'][0]}, {entry['paper']['range'][1]}{brackets[1]}: "
        f"{ends[0]}/{ends[1]}; proven: " + "; ".join(shown) + f" $\\to$ {relation}"
    )
    if relation == "unknown":
        return computed, None, "a printed end lies inside the isolating interval of an irrational end"
    return (
        computed,
        relation == claim["published"],
        f"{entry['points']} parameters, polytopes closed: {entry['all_closed']}",
    )


#: kind name -> checker (registered in subdiv.repro.ledger.KINDS)
CHECKS = {
    "smoothness": k_smoothness,
    "interval_l1": k_interval_l1,
    "smoothness_grid": k_smoothness_grid,
    "same_smoothness_as_bspline": k_same_smoothness_as_bspline,
    "exact_range": k_exact_range,
}
