"""Ledger checker kinds of the exact smoothness ranges (``results/regularity/exact_ranges.json``).

Each checker takes ``(claim, ctx)`` and returns ``(computed, ok, note)`` like the kinds of
the other ``subdiv.repro.checks_*`` modules; a different ``published`` value changes the verdict.

Public names:

- :data:`CHECKS` -- kind name -> checker; merged into :data:`subdiv.repro.ledger.KINDS`.
- :func:`range_text` -- the text of a proven ``C^k`` range, ``(a, b)`` / ``[a, b]``.
- :func:`k_exact_range_ends` -- the proven ``C^k`` range of a regularity curve, both ends exact
  (a range the paper does not print: the 4-point scheme (5.5) of Pitolli, its ``C^2`` "for suitable
  values of the parameter mu [4]").
"""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import SubdivError
from .claim_args import _ck

__all__ = ["CHECKS", "range_text", "k_exact_range_ends"]


def range_text(entry: dict) -> str:
    """``(a, b)``, ``[a, b)``, ...: an entry of ``exact_ranges.json``, a bracket where the end belongs to the range.

    Examples
    --------
    >>> range_text({"lower": {"exact": "1/15", "closed": False}, "upper": {"exact": "1/9", "closed": False}})
    '(1/15, 1/9)'
    >>> range_text({"lower": {"exact": "0", "closed": True}, "upper": {"exact": "3/2", "closed": True}})
    '[0, 3/2]'
    """
    lo, hi = entry["lower"], entry["upper"]
    return f"{'[' if lo['closed'] else '('}{lo['exact']}, {hi['exact']}{']' if hi['closed'] else ')'}"


def k_exact_range_ends(claim, ctx):
    """The proven ``C^k`` range of ``claim["curve"]`` (one run on the scan, both ends exact -- rational or
    algebraic -- and proven on both sides) against ``published``, its text ``(a, b)``.

    A bracket end (no closed form found) or several runs never confirm a published exact range.
    """
    data = json.loads(Path(ctx["results"]["regularity_exact_ranges"]).read_text(encoding="utf-8"))
    entries = [e for e in data if e["curve"] == claim["curve"] and int(e["k"]) == int(claim["k"])]
    if not entries:
        raise SubdivError(f"no exact range of curve {claim['curve']!r} for k = {claim['k']}")
    if entries[0]["lower"] is None:
        return f"{_ck(claim['k'])} proven nowhere on the scan {entries[0]['scan']}", False, ""
    texts = [range_text(e) for e in entries]
    forms = [end["form"] for e in entries for end in (e["lower"], e["upper"])]
    computed = (
        f"{_ck(claim['k'])} on {' and '.join(texts)} (ends "
        + "; ".join(
            f"{end['exact']}: {end['kind']}, {end['form']}"
            for e in entries
            for end in (e["lower"], e["upper"])
        )
        + ")"
    )
    ok = len(entries) == 1 and "bracket" not in forms and texts[0] == str(claim["published"])
    return (
        computed,
        ok,
        f"{entries[0]['points']} parameters on {entries[0]['scan']}, polytopes closed: {entries[0]['all_closed']}",
    )


CHECKS = {
    "exact_range_ends": k_exact_range_ends,
}
