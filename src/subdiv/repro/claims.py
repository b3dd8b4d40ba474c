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

Kinds: :data:`KINDS` (the basic ones here, the rest in :mod:`subdiv.repro.checks`).
``python -m subdiv.repro.claims <id>`` recomputes single rows.

Public names:

- :func:`evaluate_claims`, :func:`evaluate_findings` -- the ledger and findings rows.
- :func:`check_claim_ids` -- the structural checks of ``config/claims.yaml``.
- :func:`run_checker` -- ``(computed, ok, note)`` of one claim.
- :func:`perturb` -- a published value the checker must reject.
- :func:`evidence_of`, :func:`sort_key` -- a claim's evidence file; the ledger order.
- :func:`main` -- the ``python -m subdiv.repro.claims`` entry point.
- ``k_*`` -- the checkers of the basic kinds, each ``(claim, ctx) -> (computed, ok, note)``.
- :data:`LEDGER_COLUMNS`, :data:`FINDING_COLUMNS`, :data:`MISMATCH_CLASSES`, :data:`KINDS`,
  :data:`PROPERTIES`, :data:`CANDIDATES`, :data:`RESULT_FILES` -- the tables behind them.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

from ..errors import SubdivError
from ..families import alshammari_rules, bspline, bspline_explicit_as_printed
from ..limit import support_of_basic_limit_function
from ..polynomials import reproduction_degree
from ..rational import format_rational, parse_rational, printed_digits
from ..shape import differences_keep_sign
from ..smoothness import certify_smoothness, contractivity_interval_l1, smoothness_upper_bound
from .config import ConfigError

__all__ = ["LEDGER_COLUMNS", "FINDING_COLUMNS", "MISMATCH_CLASSES", "KINDS", "evaluate_claims",
           "evaluate_findings", "check_claim_ids", "perturb", "run_checker"]

LEDGER_COLUMNS = ["id", "paper", "location", "quote", "quantity", "published", "computed", "verdict", "class",
                  "erratum", "evidence", "note"]
FINDING_COLUMNS = ["id", "topic", "statement", "computed", "evidence", "note"]
MISMATCH_CLASSES = ("typo", "false", "inconsistent", "understated")
VERDICT_ORDER = {"mismatch": 0, "unverifiable": 1, "match": 2}
CLASS_ORDER = {c: i for i, c in enumerate(MISMATCH_CLASSES)}


def _fmt_list(values) -> str:
    return "[" + ", ".join(format_rational(v) if isinstance(v, Fraction) else str(v) for v in values) + "]"


def _verdict(ok: bool | None) -> str:
    return "unverifiable" if ok is None else ("match" if ok else "mismatch")


def _mask(ctx, name, claim):
    if name not in ctx["masks"]:
        raise ConfigError(f"config/claims.yaml: {claim['id']}: mask {name!r} is not defined in config/masks.yaml")
    return ctx["masks"][name]


def k_coefficients(claim, ctx):
    """Check a printed mask (or its ``divided_difference``-th divided-difference mask) entry by entry.

    Returns ``(computed, ok, note)``: the computed coefficients as an exact list, whether they
    equal the printed ``published`` list, and the differing positions (``""`` when equal).
    """
    mask = _mask(ctx, claim["mask"], claim)
    if claim.get("divided_difference"):
        mask = mask.divided_difference_mask(claim["divided_difference"])
    computed = list(mask.coefficients)
    printed = [parse_rational(v, what=f"{claim['id']} published") for v in claim["published"]]
    diff = [i for i in range(max(len(printed), len(computed)))
            if i >= len(printed) or i >= len(computed) or printed[i] != computed[i]]
    note = "" if not diff else f"differs at positions {diff}"
    return _fmt_list(computed), printed == computed, note


PROPERTIES = {
    "satisfies_sum_rules": lambda m: m.satisfies_sum_rules(),
    "bell_shaped": lambda m: m.is_bell_shaped(),
    "symmetric": lambda m: m.is_symmetric(),
    "positive": lambda m: m.is_positive(),
    "interpolatory": lambda m: m.is_interpolatory(),
    "difference_mask_nonnegative": lambda m: m.factor_power() >= 1 and m.difference_mask(1).is_nonnegative(),
    "d1_bell_shaped": lambda m: m.factor_power() >= 1 and m.divided_difference_mask(1).is_bell_shaped(),
    "d1_satisfies_sum_rules": lambda m: m.factor_power() >= 1 and m.divided_difference_mask(1).satisfies_sum_rules(),
}


def k_property(claim, ctx):
    """Check a boolean mask property (one of :data:`PROPERTIES`) of one mask, or of all of ``masks``.

    Returns ``(computed, ok, note)``: ``"true"``/``"false"`` (all masks), whether it equals
    ``published``, and the value per mask when there are several.
    """
    prop = claim["property"]
    if prop not in PROPERTIES:
        raise ConfigError(f"config/claims.yaml: {claim['id']}: property {prop!r} unknown; known: {', '.join(PROPERTIES)}")
    values = [PROPERTIES[prop](_mask(ctx, name, claim)) for name in claim["masks"]]
    computed = all(values) if len(values) > 1 else values[0]
    return str(computed).lower(), computed == bool(claim["published"]), (
        "" if len(values) == 1 else "per mask: " + ", ".join(f"{n}={str(v).lower()}" for n, v in zip(claim["masks"], values)))


def k_masks_equal(claim, ctx):
    """Check whether masks ``a`` and ``b`` are equal (optionally ``up_to_shift``).

    Returns ``(computed, ok, note)``: ``"true"``/``"false"``, whether it equals ``published``, and
    both coefficient lists when they differ.
    """
    a, b = _mask(ctx, claim["a"], claim), _mask(ctx, claim["b"], claim)
    if claim.get("up_to_shift"):
        same = a.coefficients == b.coefficients and a.arity == b.arity
    else:
        same = a == b
    note = "" if same else f"{claim['a']} = {_fmt_list(a.coefficients)}; {claim['b']} = {_fmt_list(b.coefficients)}"
    return str(same).lower(), same == bool(claim["published"]), note


def k_smoothness(claim, ctx):
    """Check the claim that a mask's limit functions are ``C^k`` with ``k = published``.

    Returns ``(computed, ok, note)``: the certified order (with the product length ``L``) and the
    upper bound, True if certified ``>= k``, False if the upper bound is below ``k``, None
    (unverifiable) in between, and the reason of the upper bound.
    """
    mask = _mask(ctx, claim["mask"], claim)
    cert = certify_smoothness(mask, ctx["max_L"])
    upper = smoothness_upper_bound(mask)
    k = int(claim["published"])
    computed = f"certified C^{cert.certified_k} (L={cert.L}); not C^{upper['upper_k'] + 1}"
    if cert.certified_k >= k:
        ok = True
    elif upper["upper_k"] < k:
        ok = False
    else:
        ok = None
    return computed, ok, upper["reason"]


def k_interval_l1(claim, ctx):
    """Check a printed parameter interval of a family on which the ``k``-th difference scheme is
    contractive with ``L = 1`` (:func:`~subdiv.smoothness.contractivity_interval_l1`).

    Returns ``(computed, ok, note)``: the exact interval (or ``"empty"``), whether it equals the
    printed end points, and a fixed note.
    """
    family = {"alshammari": alshammari_rules}[claim["family"]]
    interval = contractivity_interval_l1(family, int(claim["k"]))
    printed = [parse_rational(v) for v in claim["published"]]
    computed = "empty" if interval is None else f"({format_rational(interval[0])}, {format_rational(interval[1])})"
    return computed, interval is not None and list(interval) == printed, "exact L = 1 contractivity interval"


def k_bell_difference_masks(claim, ctx):
    """Check that the divided-difference masks of the given ``orders`` are all bell-shaped.

    Returns ``(computed, ok, note)``: ``bell``/``not bell`` per order, whether "all bell" equals
    ``published``, and ``""``.
    """
    mask = _mask(ctx, claim["mask"], claim)
    orders = claim["orders"]
    flags = []
    for order in orders:
        flags.append(mask.factor_power() >= order and mask.divided_difference_mask(order).is_bell_shaped())
    computed = ", ".join(f"d^{o}: {'bell' if f else 'not bell'}" for o, f in zip(orders, flags))
    return computed, all(flags) == bool(claim["published"]), ""


def k_formulas_equal(claim, ctx):
    """Check whether the explicit B-spline formula (2.17) as printed equals the B-spline masks for
    ``N = 1 .. max_N``.

    Returns ``(computed, ok, note)``: the ``N`` where they differ (if any), whether "equal" matches
    ``published``, and the correction of (2.17) when they differ.
    """
    diffs = [n for n in range(1, int(claim["max_N"]) + 1) if bspline(n) != bspline_explicit_as_printed(n)]
    computed = "equal for all N" if not diffs else f"differ for N in {diffs}"
    return computed, (not diffs) == bool(claim["published"]), "(2.17) lower limit should be ceil(alpha/2)" if diffs else ""


def k_support(claim, ctx):
    """Check the printed support ``[lo, hi]`` of a mask's basic limit function.

    Returns ``(computed, ok, note)``: the exact support, whether it equals the printed end points,
    and ``""``.
    """
    lo, hi = support_of_basic_limit_function(_mask(ctx, claim["mask"], claim))
    printed = [parse_rational(v) for v in claim["published"]]
    return f"[{format_rational(lo)}, {format_rational(hi)}]", [lo, hi] == printed, ""


def k_reproduction_degree(claim, ctx):
    """Check the printed polynomial reproduction degree of each of ``masks``.

    Returns ``(computed, ok, note)``: the degree per mask, whether all equal ``published``, and ``""``.
    """
    degs = [reproduction_degree(_mask(ctx, n, claim)) for n in claim["masks"]]
    ok = all(d == int(claim["published"]) for d in degs)
    return ", ".join(f"{n}: {d}" for n, d in zip(claim["masks"], degs)), ok, ""


def _dig(obj, path):
    for key in path:
        obj = obj[key]
    return obj


def k_result_value(claim, ctx):
    """Compare values read from a results JSON written by a figure/table job in this run."""
    data = json.loads(Path(ctx["results"][claim["result"]]).read_text(encoding="utf-8"))
    if claim["compare"] == "less":
        a, b = _dig(data, claim["left"]), _dig(data, claim["right"])
        ok = a < b
        return f"{a} < {b}: {str(ok).lower()}", ok == bool(claim["published"]), ""
    value = _dig(data, claim["path"])
    return json.dumps(value, sort_keys=True), value == claim["published"], ""


def k_random_theorem(claim, ctx):
    """Test Pitolli's Theorem 1 or 2 (``theorem``) as literally stated, on random bell-shaped masks and
    data (:func:`subdiv.repro.theorems.test_theorem`, fixed ``seed``).

    Returns ``(computed, ok, note)``: the number of counterexamples among the cases, whether
    "holds" equals ``published``, and the first counterexample if any.
    """
    from .theorems import test_theorem

    res = test_theorem(int(claim["theorem"]), masks=int(claim.get("masks", 40)), seed=int(claim.get("seed", 2014)))
    holds = res["counterexamples"] == 0
    computed = f"{res['counterexamples']} counterexamples in {res['cases']} cases over {res['masks_tested']} masks"
    note = "" if holds else f"counterexample: mask {res['first']['mask']}, data {res['first']['data']}, violation at {res['first']['violation']}"
    return computed, holds == bool(claim["published"]), note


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
    note = ("readings reproducing the printed orders: " + ", ".join(matches)) if matches else "no reading reproduces the printed orders"
    return "; ".join(summary), bool(matches), note


def k_table2_values(claim, ctx):
    """Does any reading of the paper give the printed errors at their printed number of digits?"""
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
            same = all(mpmath.nstr(mpmath.mpf(g), printed_digits(p), min_fixed=1, max_fixed=0)
                       == mpmath.nstr(mpmath.mpf(p), printed_digits(p), min_fixed=1, max_fixed=0)
                       for g, p in zip(got, printed))
            if same and len(got) == len(printed):
                matches.append(name)
            r = [mpmath.mpf(g) / mpmath.mpf(p) for g, p in zip(got, printed)]
            ratios.append(f"{name}: computed/published {mpmath.nstr(min(r), 3)}..{mpmath.nstr(max(r), 3)}")
    fit = data["fit_published_to_C_81^-i0"][func]
    computed = ("readings matching at the printed digits: " + (", ".join(matches) if matches else "none") + "; "
                + "; ".join(ratios))
    note = f"the printed column is C 81^-i0 with C = {fit['C']} (max relative deviation {fit['max_ratio_deviation']})"
    return computed, bool(matches), note


def k_shape_kept(claim, ctx):
    """Check whether ``steps`` refinements of the exact ``data`` keep the sign of its ``order``-th
    differences (:func:`~subdiv.shape.differences_keep_sign`).

    Returns ``(computed, ok, note)``: kept or not with the first violation, whether "kept" equals
    ``published``, and ``""``.
    """
    mask = _mask(ctx, claim["mask"], claim)
    data = [parse_rational(v) for v in claim["data"]]
    res = differences_keep_sign(mask, data, int(claim["order"]), int(claim["steps"]))
    return f"kept={str(res['kept']).lower()}; first violation {res['first_violation']}", res["kept"] == bool(claim["published"]), ""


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
    """Do printed data equal samples of a candidate function to their printed digits?"""
    import mpmath

    f = CANDIDATES[claim["candidate"]]
    bad = []
    with mpmath.workdps(30):
        for x, y in zip(claim["x"], claim["y"]):
            xv = parse_rational(x)
            value = f(mpmath.mpf(xv.numerator) / xv.denominator)
            if abs(value - mpmath.mpf(str(y))) > mpmath.mpf(_decimal_half_unit(y).numerator) / _decimal_half_unit(y).denominator + mpmath.mpf(10) ** -20:
                bad.append(f"x={x}: printed {y}, {claim['candidate']} = {mpmath.nstr(value, 4)}")
    ok = not bad
    return ("all printed values agree to their digits" if ok else "; ".join(bad)), ok == bool(claim["published"]), ""


def _diffs(values, order):
    for _ in range(order):
        values = [b - a for a, b in zip(values[:-1], values[1:])]
    return values


def _smallest_c(pairs):
    """Smallest ``c`` with ``a >= b / c`` for all ``(n, a, b)``; indices where no ``c > 0`` works."""
    worst, impossible = Fraction(0), []
    for n, a, b in pairs:
        if b == 0:
            continue
        if a <= 0:
            impossible.append(n)
        else:
            worst = max(worst, b / a)
    return worst, impossible


def k_condition_m(claim, ctx):
    """Condition-M (Alshammari (19)) at i0 = 0: Dg_n >= (1-psi)/c |D^3 g_n| for some c > 0."""
    y = [parse_rational(v) for v in claim["y"]]
    psi = parse_rational(claim["psi0"])
    d1 = _diffs(y, 1)   # (Dg)_n = g_n - g_(n-1), n = 1..len-1
    d3 = _diffs(y, 3)   # backward third difference at n = 3..len-1
    worst, impossible = _smallest_c((n, d1[n - 1], abs(d3[n - 3]) * (1 - psi)) for n in range(3, len(y)))
    if impossible:
        return (f"fails for every c > 0: Dg_n = {format_rational(d1[impossible[0] - 1])} but D^3 g_n != 0 at "
                f"n = {impossible}"), bool(claim["published"]) is False, ""
    return f"holds for c >= {format_rational(worst)}", bool(claim["published"]) is True, ""


def k_condition_a(claim, ctx):
    """Condition-A (Alshammari (25)) at i0 = 0: D^2 g_n >= (1-psi)/c |nabla D^3 g_(n+1)|."""
    y = [parse_rational(v) for v in claim["y"]]
    psi = parse_rational(claim["psi0"])
    h = parse_rational(claim.get("h", "1"))
    d2 = _diffs(y, 2)  # centred: index n-1..n+1  -> d2[n-1]
    d4 = _diffs(y, 4)  # nabla D^3 at n+1: differences g_(n-2..n+2) -> d4[n-2]
    worst, impossible = _smallest_c((n, d2[n - 1] / h**2, abs(d4[n - 2]) / h**4 * (1 - psi))
                                    for n in range(2, len(y) - 2))
    if impossible:
        return f"fails for every c > 0 at n = {impossible}", bool(claim["published"]) is False, ""
    return f"holds for c >= {float(worst):.6g}", bool(claim["published"]) is True, "on the interior points, D^2 scaled by 1/h^2"


def k_lemma5_zeros(claim, ctx):
    """Lemma 5 (24): after one step of R_A, nabla(D^3 g) vanishes at positions 3n+1 and 3n+2.

    Scale-free check: exact fourth differences of one refinement step of random exact data,
    grouped by residue mod 3; reports which residues vanish identically."""
    import random

    from ..refine import Sequence, refine

    mask = _mask(ctx, claim["mask"], claim)
    rng = random.Random(5)
    data = [Fraction(rng.randint(-9, 9), rng.randint(1, 5)) for _ in range(24)]
    ref = refine(mask, Sequence.from_values(data), 1)
    d4 = _diffs(list(ref.values), 4)
    start = ref.start + 4  # index of d4[0] (backward difference)
    zero = {r: all(v == 0 for i, v in enumerate(d4) if (start + i) % 3 == r) for r in range(3)}
    vanishing = [r for r in range(3) if zero[r]]
    ok = len(vanishing) == 2
    return (f"residues mod 3 where the 4th difference vanishes identically: {vanishing or 'none'}"), ok == bool(claim["published"]), (
        "the 4th divided-difference scheme has one tap per residue: (7psi0-4, 11-14psi0, 7psi0-4), so no residue vanishes unless psi0 = 4/7 or 11/14")


KINDS = {
    "coefficients": k_coefficients,
    "property": k_property,
    "masks_equal": k_masks_equal,
    "smoothness": k_smoothness,
    "interval_l1": k_interval_l1,
    "bell_difference_masks": k_bell_difference_masks,
    "formulas_equal": k_formulas_equal,
    "support": k_support,
    "reproduction_degree": k_reproduction_degree,
    "result_value": k_result_value,
    "random_theorem": k_random_theorem,
    "table2_orders": k_table2_orders,
    "table2_values": k_table2_values,
    "shape_kept": k_shape_kept,
    "samples_function": k_samples_function,
    "condition_m": k_condition_m,
    "condition_a": k_condition_a,
    "lemma5_zeros": k_lemma5_zeros,
}

from .checks import CHECKS  # noqa: E402
from .checks_accuracy import CHECKS as ACCURACY_CHECKS  # noqa: E402
from .checks_proofs import CHECKS as PROOF_CHECKS  # noqa: E402
from .checks_regularity import CHECKS as REGULARITY_CHECKS  # noqa: E402
from .checks_text import CHECKS as TEXT_CHECKS  # noqa: E402

KINDS.update(CHECKS)
KINDS.update(ACCURACY_CHECKS)
KINDS.update(PROOF_CHECKS)
KINDS.update(REGULARITY_CHECKS)
KINDS.update(TEXT_CHECKS)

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
        if not isinstance(cid, str) or cid.count(":") != 2 or cid.split(":")[0] not in ("pitolli2014", "alshammari2025"):
            raise ConfigError(f"{source}: claims[{i}].id: {cid!r}: must be '<paper>:<location>:<item>' with paper pitolli2014 or alshammari2025")
        if cid in seen:
            raise ConfigError(f"{source}: claims[{i}].id: {cid!r}: duplicate claim id")
        seen.add(cid)
        if claim.get("kind") not in KINDS:
            raise ConfigError(f"{source}: claims[{i}].kind: {claim.get('kind')!r}: unknown; known: {', '.join(sorted(KINDS))}")
        if not isinstance(claim.get("quote"), str) or not claim["quote"].strip():
            raise ConfigError(f"{source}: claims[{i}] ({cid}).quote: {claim.get('quote')!r}: every claim needs the paper's own words")


def run_checker(claim: dict, ctx: dict) -> tuple[str, bool | None, str]:
    """Run the checker of one claim's kind.

    Parameters
    ----------
    claim : dict
        The claim (its ``kind`` selects the checker of :data:`KINDS`).
    ctx : dict
        ``masks`` (name -> Mask), ``results`` (name -> path of a results file) and ``max_L``.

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
        rows.append(dict(zip(LEDGER_COLUMNS, [
            claim["id"], claim["id"].split(":")[0], claim["location"], claim["quote"], claim["quantity"],
            _format_published(claim["published"]), computed, _verdict(ok), "", "", evidence_of(claim), note])))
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
            raise ConfigError(f"{source}: findings[{i}] ({f['id']}): the computation does not confirm it: {computed}")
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
    if claim["kind"] == "printed_difference":   # two units of the last printed digit
        text = str(pub)
        places = len(text.split(".")[1]) if "." in text else 0
        return f"{float(parse_rational(text) + Fraction(2, 10 ** places)):.{places}f}" if places else str(parse_rational(text) + 2)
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
    raise ConfigError(f"config/claims.yaml: {claim['id']}: published: {pub!r}: no generic perturbation; give 'perturbed'")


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
        referee = {**referee, "errata": [{**e, "claims": [c for c in e["claims"] if c in ids]} for e in referee["errata"]]}
    for row in evaluate_claims(claims, {"masks": masks, "results": results, "max_L": cfg["max_L"]}, referee=referee):
        for col, value in zip(LEDGER_COLUMNS, row):
            print(f"{col:9s} {value}")
        print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
