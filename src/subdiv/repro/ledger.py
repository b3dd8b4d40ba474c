"""The claims ledger: every checkable published number or statement of both papers, recomputed.

Each entry of ``config/claims.yaml`` has ``id`` (``<paper>:<location>:<item>``), ``location``,
``quote`` (the paper's own words, verbatim; ``tests/test_ledger.py`` finds it in the paper),
``quantity``, ``published`` (what the quote states, as printed), ``kind`` (how to compute, with
its arguments) and, for a claim that the computation contradicts, ``corrected`` (a published
value the checker accepts).

:func:`evaluate_claims` returns rows with columns :data:`LEDGER_COLUMNS`.  The verdict is
computed (``match``, ``mismatch``, ``unverifiable``); every mismatch belongs to exactly one
erratum of the referee files (:mod:`subdiv.repro.referee`), which gives its class, and a computed
mismatch under no erratum is a :class:`ConfigError`.  ``evidence`` is the
results file (relative to ``results/``) that shows the computation.  :func:`evaluate_findings`
computes our own discoveries (``config/findings.yaml``) with the same checkers.
:func:`perturb` gives a different published value, which every checker must reject.

Kinds: :data:`KINDS`, the registry of checker kinds, merged from the ``CHECKS`` of every module
of :data:`CHECKER_MODULES` (``subdiv.repro.checks_*``, grouped by what they check); a kind
defined twice is an error.  A new group of checkers is one module with a ``CHECKS`` dict, one
import and one entry of :data:`CHECKER_MODULES` here.  This module holds no checker.

The checker contract: a checker takes ``(claim, ctx)`` and returns ``(computed, ok, note)``;
``ok`` is ``True`` (match), ``False`` (mismatch) or ``None`` (unverifiable).  Every checker
compares the *published* value of the claim with a computation, so a different published value
changes the verdict (``tests/test_ledger.py`` feeds each claim the value of :func:`perturb`).
``python -m subdiv.repro.ledger <id>`` (or ``python -m subdiv.repro.claims <id>``) recomputes
single rows.

Public names:

- :func:`evaluate_claims`, :func:`evaluate_findings` -- the ledger and findings rows.
- :func:`check_claim_ids` -- the structural checks of ``config/claims.yaml``.
- :func:`run_checker` -- ``(computed, ok, note)`` of one claim.
- :func:`perturb` -- a published value the checker must reject.
- :func:`evidence_of`, :func:`sort_key` -- a claim's evidence file; the ledger order.
- :func:`main` -- the ``python -m subdiv.repro.ledger`` entry point.
- :func:`kinds_of` -- the registry of checker kinds from checker modules.
- :data:`LEDGER_COLUMNS`, :data:`FINDING_COLUMNS`, :data:`MISMATCH_CLASSES`, :data:`KINDS`,
  :data:`CHECKER_MODULES`, :data:`RESULT_FILES` -- the tables behind them.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

from ..errors import SubdivError
from ..rational import format_rational, parse_rational
from . import (
    checks_accuracy,
    checks_algebra,
    checks_limits,
    checks_printed,
    checks_proofs,
    checks_regularity,
    checks_shape,
    checks_smoothness,
    checks_theorems,
)
from .claim_args import _fmt_list
from .config import ConfigError

__all__ = [
    "LEDGER_COLUMNS",
    "FINDING_COLUMNS",
    "MISMATCH_CLASSES",
    "KINDS",
    "CHECKER_MODULES",
    "RESULT_FILES",
    "kinds_of",
    "evaluate_claims",
    "evaluate_findings",
    "check_claim_ids",
    "perturb",
    "run_checker",
    "evidence_of",
    "sort_key",
    "main",
]

LEDGER_COLUMNS = [
    "id",
    "paper",
    "location",
    "quote",
    "quantity",
    "published",
    "computed",
    "verdict",
    "class",
    "erratum",
    "evidence",
    "note",
]
FINDING_COLUMNS = ["id", "topic", "statement", "computed", "evidence", "note"]
MISMATCH_CLASSES = ("typo", "false", "inconsistent", "understated")
VERDICT_ORDER = {"mismatch": 0, "unverifiable": 1, "match": 2}
CLASS_ORDER = {c: i for i, c in enumerate(MISMATCH_CLASSES)}


def _verdict(ok: bool | None) -> str:
    return "unverifiable" if ok is None else ("match" if ok else "mismatch")


#: the checker modules, each with a ``CHECKS`` dict (kind name -> checker); one entry per group
CHECKER_MODULES = (
    checks_algebra,
    checks_smoothness,
    checks_shape,
    checks_limits,
    checks_printed,
    checks_theorems,
    checks_proofs,
    checks_accuracy,
    checks_regularity,
)


def kinds_of(modules) -> dict:
    """The registry of checker kinds: the ``CHECKS`` of ``modules`` merged into one dict.

    Parameters
    ----------
    modules : iterable of module
        Checker modules, each with a ``CHECKS`` dict (kind name -> checker).

    Returns
    -------
    dict
        Kind name -> checker ``(claim, ctx) -> (computed, ok, note)``.

    Raises
    ------
    ValueError
        If two modules define the same kind.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> kinds_of([SimpleNamespace(CHECKS={"a": len}), SimpleNamespace(CHECKS={"b": abs})])
    {'a': <built-in function len>, 'b': <built-in function abs>}
    """
    kinds: dict = {}
    for module in modules:
        for kind, checker in module.CHECKS.items():
            if kind in kinds:
                raise ValueError(
                    f"claim kind {kind!r} is defined twice (in {getattr(module, '__name__', module)})"
                )
            kinds[kind] = checker
    return kinds


#: kind name -> checker, from every module of CHECKER_MODULES
KINDS = kinds_of(CHECKER_MODULES)

# results files (relative to results/) that the kinds reading workflow output take as evidence
RESULT_FILES = {
    "pitolli2014_fig5": "pitolli2014/fig5.json",
    "alshammari2025_fig5": "alshammari2025/fig5.json",
    "alshammari2025_fig6": "alshammari2025/fig6.json",
    "alshammari2025_table2_fit": "alshammari2025/table2_fit.json",
    "regularity_exact_ranges": "regularity/exact_ranges.json",
}


def evidence_of(claim: dict) -> str:
    """The results file that shows a claim's computation.

    Parameters
    ----------
    claim : dict
        One entry of ``config/claims.yaml`` (or a finding).

    Returns
    -------
    str
        Its ``evidence``, else the results file its kind reads (:data:`RESULT_FILES`), else ``""``;
        relative to ``results/``.

    Examples
    --------
    >>> evidence_of({"kind": "result_value", "result": "pitolli2014_fig5"})
    'pitolli2014/fig5.json'
    >>> evidence_of({"kind": "support"})
    ''
    """
    if "evidence" in claim:
        return claim["evidence"]
    if claim["kind"] == "result_value":
        return RESULT_FILES[claim["result"]]
    if claim["kind"] in ("table2_orders", "table2_values", "table2_stated", "table2_closest"):
        return RESULT_FILES["alshammari2025_table2_fit"]
    return ""


def check_claim_ids(claims: list[dict], source: str = "config/claims.yaml") -> None:
    """Check the structure of the claims list before anything is computed.

    Parameters
    ----------
    claims : list of dict
        The entries of ``config/claims.yaml``.
    source : str, optional
        The file, named in errors.

    Raises
    ------
    ConfigError
        On a malformed or duplicate id, an unknown kind or a missing quote.
    """
    seen = set()
    for i, claim in enumerate(claims):
        cid = claim.get("id")
        if (
            not isinstance(cid, str)
            or cid.count(":") != 2
            or cid.split(":")[0] not in ("pitolli2014", "alshammari2025")
        ):
            raise ConfigError(
                f"{source}: claims[{i}].id: {cid!r}: must be '<paper>:<location>:<item>' with paper pitolli2014 or alshammari2025"
            )
        if cid in seen:
            raise ConfigError(f"{source}: claims[{i}].id: {cid!r}: duplicate claim id")
        seen.add(cid)
        if claim.get("kind") not in KINDS:
            raise ConfigError(
                f"{source}: claims[{i}].kind: {claim.get('kind')!r}: unknown; known: {', '.join(sorted(KINDS))}"
            )
        if not isinstance(claim.get("quote"), str) or not claim["quote"].strip():
            raise ConfigError(
                f"{source}: claims[{i}] ({cid}).quote: {claim.get('quote')!r}: every claim needs the paper's own words"
            )


def run_checker(claim: dict, ctx: dict) -> tuple[str, bool | None, str]:
    """Run the checker of one claim's kind.

    Parameters
    ----------
    claim : dict
        The claim (its ``kind`` selects the checker of :data:`KINDS`).
    ctx : dict
        ``masks`` (name -> Mask), ``results`` (name -> path of a results file), ``max_L`` and,
        for findings that compare with printed values, ``claims`` (id -> claim of config/claims.yaml).

    Returns
    -------
    tuple of (str, bool or None, str)
        ``(computed, ok, note)``; ``ok`` is None (unverifiable) when subdiv cannot decide, and a
        :class:`~subdiv.errors.SubdivError` of the computation becomes
        ``("not computable: ...", None, "")``.

    Raises
    ------
    ConfigError
        If the claim refers to something the configuration does not define.
    """
    try:
        return KINDS[claim["kind"]](claim, ctx)
    except ConfigError:
        raise
    except SubdivError as err:
        return f"not computable: {err}", None, ""


def _format_published(published) -> str:
    if isinstance(published, list):
        return _fmt_list(published)
    if isinstance(published, bool):
        return str(published).lower()
    if isinstance(published, dict):
        return "; ".join(f"{k}: {_format_published(v)}" for k, v in published.items())
    return str(published)


def sort_key(row: list) -> tuple:
    """The ledger order of a row: mismatches first (by paper, then class), then unverifiable, then matches.

    Parameters
    ----------
    row : list
        A ledger row in :data:`LEDGER_COLUMNS` order.

    Returns
    -------
    tuple
        The sort key (ties broken by the claim id).
    """
    verdict, cls = row[LEDGER_COLUMNS.index("verdict")], row[LEDGER_COLUMNS.index("class")]
    return (VERDICT_ORDER[verdict], row[1] if verdict == "mismatch" else "", CLASS_ORDER.get(cls, 9), row[0])


def evaluate_claims(claims: list[dict], ctx: dict, progress=None, referee: dict | None = None) -> list[list]:
    """Compute every claim of the ledger.

    The verdict is computed; with ``referee`` every mismatch is put under its erratum, which
    gives its class (:func:`subdiv.repro.referee.assign_errata`).

    Parameters
    ----------
    claims : list of dict
        The entries of ``config/claims.yaml`` (first checked by :func:`check_claim_ids`).
    ctx : dict
        As for :func:`run_checker`.
    progress : callable, optional
        Called as ``progress(i, n, claim_id)`` before each claim.
    referee : dict, optional
        From :func:`subdiv.repro.referee.load_referee`; without it ``class`` and ``erratum`` stay empty.

    Returns
    -------
    list of list
        Rows in :data:`LEDGER_COLUMNS` order, sorted by :func:`sort_key`.

    Raises
    ------
    ConfigError
        From :func:`check_claim_ids`, or (with ``referee``) for a computed mismatch under no
        erratum or an erratum listing a row that is not a mismatch.
    """
    check_claim_ids(claims)
    rows = []
    for i, claim in enumerate(claims):
        if progress:
            progress(i, len(claims), claim["id"])
        computed, ok, note = run_checker(claim, ctx)
        note = "; ".join(x for x in (note, claim.get("note", "")) if x)
        if ok is False and claim.get("explain"):
            note = f"{claim['explain']} ({note})" if note else claim["explain"]
        rows.append(
            dict(
                zip(
                    LEDGER_COLUMNS,
                    [
                        claim["id"],
                        claim["id"].split(":")[0],
                        claim["location"],
                        claim["quote"],
                        claim["quantity"],
                        _format_published(claim["published"]),
                        computed,
                        _verdict(ok),
                        "",
                        "",
                        evidence_of(claim),
                        note,
                    ],
                )
            )
        )
    if referee is not None:
        from .referee import assign_errata

        assign_errata(rows, referee)
    return sorted(([r[c] for c in LEDGER_COLUMNS] for r in rows), key=sort_key)


def evaluate_findings(findings: list[dict], ctx: dict, source: str = "config/findings.yaml") -> list[list]:
    """Our own discoveries (not claims of the papers), computed with the same checkers.

    Each finding states ``expected`` (what we found); the checker must confirm it, otherwise the
    finding is wrong and the build stops.

    Parameters
    ----------
    findings : list of dict
        The entries of ``config/findings.yaml``.
    ctx : dict
        As for :func:`run_checker`.
    source : str, optional
        The file, named in errors.

    Returns
    -------
    list of list
        Rows in :data:`FINDING_COLUMNS` order, sorted by id.

    Raises
    ------
    ConfigError
        On a missing key, a duplicate id, an unknown kind, or a finding the computation does not confirm.
    """
    rows, seen = [], set()
    for i, f in enumerate(findings):
        for key in ("id", "topic", "statement", "kind", "expected"):
            if key not in f:
                raise ConfigError(f"{source}: findings[{i}].{key}: missing")
        if f["id"] in seen:
            raise ConfigError(f"{source}: findings[{i}].id: {f['id']!r}: duplicate finding id")
        seen.add(f["id"])
        if f["kind"] not in KINDS:
            raise ConfigError(f"{source}: findings[{i}].kind: {f['kind']!r}: unknown")
        claim = dict(f, published=f["expected"], location="finding", quantity=f["statement"])
        computed, ok, note = run_checker(claim, ctx)
        if ok is not True:
            raise ConfigError(
                f"{source}: findings[{i}] ({f['id']}): the computation does not confirm it: {computed}"
            )
        note = "; ".join(x for x in (note, f.get("note", "")) if x)
        rows.append([f["id"], f["topic"], f["statement"], computed, f.get("evidence", ""), note])
    return sorted(rows, key=lambda r: r[0])


def perturb(claim: dict) -> object:
    """A published value that differs from the printed one: the checker must change its verdict.

    Generic: a boolean is negated, an integer shifted by one, a rational changed by 1/7 (the
    first entry of a list, or the upper end of a range); kinds override through ``perturbed``
    in the config.  For a mismatch the config gives ``corrected`` instead (the value the
    checker must accept), so the flip is tested from both sides.

    Parameters
    ----------
    claim : dict
        The claim.

    Returns
    -------
    object
        The perturbed ``published`` value (same type as the printed one).

    Raises
    ------
    ConfigError
        If the value has no generic perturbation and the claim gives no ``perturbed``.

    Examples
    --------
    >>> perturb({"kind": "support", "published": ["-3/2", "3/2"]})
    ['-3/2', '23/14']
    >>> perturb({"kind": "property", "published": True})
    False
    """
    if "perturbed" in claim:
        return claim["perturbed"]
    pub = claim["published"]
    if claim["kind"] == "printed_difference":  # two units of the last printed digit
        text = str(pub)
        places = len(text.split(".")[1]) if "." in text else 0
        return (
            f"{float(parse_rational(text) + Fraction(2, 10**places)):.{places}f}"
            if places
            else str(parse_rational(text) + 2)
        )
    if isinstance(pub, bool):
        return not pub
    if isinstance(pub, int):
        return pub + 1
    if isinstance(pub, list) and pub:
        i = len(pub) - 1 if claim["kind"] in ("interval_l1", "support") else 0
        out = list(pub)
        out[i] = _shift_text(pub[i])
        return out
    if isinstance(pub, str):
        return _shift_text(pub)
    raise ConfigError(
        f"config/claims.yaml: {claim['id']}: published: {pub!r}: no generic perturbation; give 'perturbed'"
    )


def _shift_text(text):
    text = str(text)
    try:
        value = parse_rational(text)
    except SubdivError:
        return text + " (perturbed)"
    if "e" in text.lower() or "." in text:
        return f"{float(value) * 1.5:.3g}"
    return format_rational(value + Fraction(1, 7))


def main(argv: list[str] | None = None) -> int:
    """Recompute claims by id: ``python -m subdiv.repro.claims <id> [...]``.

    Reads ``config/`` and the results files under ``results/`` of the current directory and
    prints each ledger row, one column a line.

    Parameters
    ----------
    argv : list of str, optional
        The claim ids (all claims if empty); default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status: 0, or 2 for an unknown id.
    """
    import sys

    from .config import load_masks, load_yaml
    from .referee import load_referee

    ids = list(sys.argv[1:] if argv is None else argv)
    root = Path.cwd()
    masks = load_masks(root / "config" / "masks.yaml", root / "config" / "schemas" / "masks.schema.yaml")
    cfg = load_yaml(root / "config" / "config.yaml")
    results = {k: str(root / "results" / v) for k, v in RESULT_FILES.items()}
    claims = [c for c in load_yaml(root / "config" / "claims.yaml")["claims"] if not ids or c["id"] in ids]
    if ids and len(claims) != len(set(ids)):
        print(f"unknown claim id among {ids}", file=sys.stderr)
        return 2
    referee = load_referee(root)
    if ids:
        referee = {
            **referee,
            "errata": [{**e, "claims": [c for c in e["claims"] if c in ids]} for e in referee["errata"]],
        }
    for row in evaluate_claims(
        claims, {"masks": masks, "results": results, "max_L": cfg["max_L"]}, referee=referee
    ):
        for col, value in zip(LEDGER_COLUMNS, row):
            print(f"{col:9s} {value}")
        print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
