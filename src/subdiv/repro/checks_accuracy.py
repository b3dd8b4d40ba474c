"""Ledger checker kinds of the Alshammari et al. (2025) accuracy referee (Sects. 1-4, Example 1, Table 2).

Each checker takes ``(claim, ctx)`` and returns ``(computed, ok, note)`` like the kinds of
:mod:`subdiv.repro.checks_algebra`; a different ``published`` value changes the verdict.  Exact rational
arithmetic throughout, except the Table 2 kinds, which read the proven values of the Table 2 jobs
(``results/alshammari2025/table2_fit.json``).

Public names:

- :data:`CHECKS` -- kind name -> checker; registered in :data:`subdiv.repro.ledger.KINDS`.
- :func:`k_d2_cubic_factor` -- Theorem 1 proof, last display: ``q^(2),i+1_(3n+v) = C q''(n 3^-i) + O(3^-i)``.
- :func:`k_lemma1_scaling` -- Lemma 1 proof: the level factor of (13) and the order of ``D_2(g^i)``.
- :func:`k_table2_stated` -- Table 2 under the setup Example 1 states (not the reading that fits).
- :func:`k_table2_closest` -- the reading of Table 2 closest to the printed errors (a finding).
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

from ..families import alshammari_rules
from ..polynomials import poly_eval
from ..rational import format_rational, parse_rational, printed_digits
from ..refine import Sequence, refine
from .config import ConfigError

__all__ = ["CHECKS"]

_TABLE2_FIT = "alshammari2025/table2_fit.json"


def _err(claim, key, value, what):
    return ConfigError(f"config/claims.yaml: {claim['id']}.{key}: {value!r}: {what}")


def _int(claim) -> int:
    pub = claim["published"]
    if isinstance(pub, bool) or not isinstance(pub, int):
        raise _err(claim, "published", pub, "must be an integer for this kind")
    return pub


def _second_divided(values: dict[int, Fraction], n: int, level: int) -> Fraction:
    """``(D^2 g^i)_n = 3^(2i) (g_(n-1) - 2 g_n + g_(n+1))`` of Alshammari (2)."""
    return Fraction(9) ** level * (values[n - 1] - 2 * values[n] + values[n + 1])


def _d2(values: dict[int, Fraction], n: int, r: int, level: int) -> Fraction:
    """``D_2(g^i)_(3n+r)`` of Alshammari (7) with the scaled ``D^2`` of (2)."""
    weights = {0: ((0, 21),), 1: ((0, 14), (1, 7)), 2: ((0, 7), (1, 14))}[r]
    return sum((w * _second_divided(values, n + s, level) for s, w in weights), Fraction(0))


def k_d2_cubic_factor(claim, ctx):
    """Alshammari Theorem 1 proof, last display: ``q^(2),i+1_(3n+v) = q''(n 3^-i) + O(3^-i)``, v = 0, 1, 2.

    ``q^(2),i+1 := D_2(q^i)`` (Sect. 3.2; printed ``D_2(q^2)``) with ``D_2`` of (7) and the scaled
    ``D^2`` of (2).  ``published`` is the printed factor ``C`` in front of ``q''`` (``"1"``): the
    claim holds iff ``max_(n, v) |D_2(q^i)_(3n+v) - C q''(n 3^-i)| 3^i`` stays bounded over the levels
    ``i = 0..3`` (it is constant ``7 |q'''|`` for the right factor).  ``q``: coefficients of a cubic.
    """
    c = parse_rational(str(claim["published"]), what=f"{claim['id']} published")
    q = [Fraction(v) for v in claim["q"]]
    dq = [k * a for k, a in enumerate(q)][1:]
    ddq = [k * a for k, a in enumerate(dq)][1:]
    scaled = []
    factors = set()
    for level in range(4):
        h = Fraction(1, 3**level)
        values = {n: poly_eval(q, n * h) for n in range(-8, 10)}
        worst = Fraction(0)
        for n in range(-6, 7):
            for r in range(3):
                d = _d2(values, n, r, level)
                worst = max(worst, abs(d - c * poly_eval(ddq, n * h)))
                if r == 0 and poly_eval(ddq, n * h) != 0:
                    factors.add(d / poly_eval(ddq, n * h))
        scaled.append(worst * 3**level)
    bounded = all(b <= a for a, b in zip(scaled[:-1], scaled[1:]))
    fac = ", ".join(sorted(format_rational(f) for f in factors))
    return (
        f"$D_2(q^i)_{{3n}} / q''(n 3^{{-i}}) = {fac}$; $\\max |D_2(q^i) - {format_rational(c)}\\, q''|\\, 3^i = "
        + ", ".join(format_rational(s) for s in scaled)
        + "$ for $i = 0, \\dots, 3$",
        bounded,
        "$q^{(2),i+1} := D_2(q^i)$, $D_2$ of (7) with $D^2$ of (2)",
    )


def k_lemma1_scaling(claim, ctx):
    """Alshammari Lemma 1 proof, for ``g = x^2`` sampled at ``3^-i`` (exact), ``psi0 = tau 3^(-2 i0)`` of (5).

    ``variant: eq13`` -- (13): ``(R_A g^i)_(3n+1) = (R_D g^i)_(3n+1) + tau/81 3^(-2 i0) 3^(-p i) D_2(g^i)_(3n+1)``;
    ``published`` is the power ``p`` of the level factor as printed (``0``; (6) has ``3^(-2i)``).
    The claim holds iff the ratio of the two sides' psi0-terms is ``3^(-p i)`` for ``i = 0..3``.

    ``variant: d2_order`` -- "``D_2(g^i)_(3n+1) = O(3^(-2i))``": ``published`` is the printed power
    (``2``); computed is the largest ``p <= 4`` with ``max_n |D_2(g^i)_(3n+1)| 3^(p i)`` nonincreasing
    over ``i = 0..3`` (``D_2`` of (7) with the scaled ``D^2`` of (2), so ``D_2 -> 21 g''``).
    """
    p_pub = _int(claim)
    i0 = int(claim.get("i0", [1])[0])
    tau = parse_rational(str(claim.get("tau", "1")), what=f"{claim['id']} tau")
    psi = tau / 9**i0
    variant = claim["variant"]
    ra, rd = alshammari_rules(psi), alshammari_rules(0)
    if variant == "eq13":
        ratios = []
        for level in range(4):
            h = Fraction(1, 3**level)
            data = [(n * h) ** 2 for n in range(-6, 7)]
            values = dict(zip(range(-6, 7), data))
            a = refine(ra, Sequence.from_values(data, -6), 1)
            b = refine(rd, Sequence.from_values(data, -6), 1)
            av = {a.start + k: v for k, v in enumerate(a.values)}
            bv = {b.start + k: v for k, v in enumerate(b.values)}
            n = 0
            printed_term = tau / 81 / 9**i0 * _d2(values, n, 1, level)
            ratios.append((av[3 * n + 1] - bv[3 * n + 1]) / printed_term)
        ok = all(r == Fraction(1, 3 ** (p_pub * i)) for i, r in enumerate(ratios))
        return (
            (
                "$(R_A - R_D)_{3n+1} / (\\tau/81\\, 3^{-2i_0} D_2(g^i)_{3n+1}) = "
                + ", ".join(format_rational(r) for r in ratios)
                + "$ for $i = 0, \\dots, 3$ (i.e. $3^{-2i}$, the factor of (6))"
            ),
            ok,
            f"$g = x^2$, $i_0 = {i0}$, $\\psi_0 = \\tau\\, 3^{{-2i_0}}$ of (5)",
        )
    if variant == "d2_order":
        sizes = []
        for level in range(4):
            h = Fraction(1, 3**level)
            values = {n: (n * h) ** 2 for n in range(-8, 10)}
            sizes.append(max(abs(_d2(values, n, 1, level)) for n in range(-6, 7)))
        order = max(
            p
            for p in range(5)
            if all(
                b * 3 ** (p * (i + 1)) <= a * 3 ** (p * i)
                for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:]))
            )
        )
        return (
            f"$\\max_n |D_2(g^i)_{{3n+1}}| = {', '.join(format_rational(s) for s in sizes)}$ for $i = 0, \\dots, 3$: "
            f"$O(3^{{-{order}i}})$",
            order == p_pub,
            "$g = x^2$; $D_2$ of (7) with the scaled $D^2$ of (2)",
        )
    raise _err(claim, "variant", variant, "use eq13 or d2_order")


def _table2_fit(ctx) -> dict:
    path = ctx.get("results", {}).get("alshammari2025_table2_fit")
    if not path or not Path(path).is_file():
        raise ConfigError(
            f"table2 kinds: results/{_TABLE2_FIT} of this run is missing (run the alshammari2025 table2 jobs first)"
        )
    return json.loads(Path(path).read_text(encoding="utf-8"))


def _at_digits(value, digits: int) -> str:
    import mpmath

    with mpmath.workdps(30):
        return mpmath.nstr(mpmath.mpf(value), digits, min_fixed=1, max_fixed=0)


def _table2_entries(reading: dict, func: str, measure: str, printed: list[str]) -> list[str]:
    if measure == "orders":
        got = reading[f"orders_{func}"][1:]
        return [f"{float(v):.1f}" if v not in ("inf", "nan") else v for v in got]
    return [_at_digits(v, printed_digits(p)) for v, p in zip(reading[f"values_{func}"], printed)]


def _printed_norm(printed: list[str], measure: str) -> list[str]:
    return [str(p) if measure == "orders" else _at_digits(p, printed_digits(str(p))) for p in printed]


def k_table2_stated(claim, ctx):
    """Alshammari Table 2 under the setup Example 1 *states*, not under the reading that fits.

    Example 1: ``g1 = x^4``, ``g2 = x^4 cos x`` sampled "over the interval [0, 1/10] with density
    3^-i0", "psi0 = 3^-i0 which correspond to tau = 1 in (5)" -- a self-contradictory sentence,
    since (5) is ``psi0 = tau 3^(-2 i0)``.  ``readings`` names the readings of the Table 2 jobs
    that are this setup (``example1_absolute``: psi0 = 3^-i0, ``eq5_absolute``: tau = 1 in (5),
    both with spacing ``h = 3^-i0``).  The printed column (``measure: orders``, to one decimal, or
    ``values``, to the printed digits) holds iff at least one of them reproduces it (the authors
    may pick either half of the sentence).  The note gives every other reading, for the finding.
    """
    data = _table2_fit(ctx)
    func, measure = claim["function"], claim["measure"]
    printed = [str(v) for v in claim["published"]]
    want = _printed_norm(printed, measure)
    names = claim["readings"]
    parts, hits = [], []
    for name in names:
        if name not in data["readings"]:
            raise _err(claim, "readings", name, f"no such reading in {_TABLE2_FIT}")
        got = _table2_entries(data["readings"][name], func, measure, printed)
        parts.append(f"{name}: {' '.join(got)}")
        if got == want:
            hits.append(name)
    others = []
    for name, reading in sorted(data["readings"].items()):
        if name in names or reading["variant"].get("reference", False):
            continue
        got = _table2_entries(reading, func, measure, printed)
        others.append(f"{name}{' (reproduces the printed column)' if got == want else ''}: {' '.join(got)}")
    note = (
        "stated setup reproduced by " + ", ".join(hits)
        if hits
        else "no stated reading reproduces the printed column"
    )
    return (
        "; ".join(parts),
        bool(hits),
        note + "; other readings (not the stated setup): " + "; ".join(others),
    )


def _ledger_row(finding, ctx, key):
    """The claim of config/claims.yaml that ``finding[key]`` names."""
    row = ctx.get("claims", {}).get(finding[key])
    if row is None:
        raise ConfigError(f"config/findings.yaml: {finding['id']}.{key}: {finding[key]!r}: no such claim")
    return row


def k_table2_closest(claim, ctx):
    """The reading of Alshammari Table 2 closest to the printed errors of ``function`` (a finding).

    The printed errors and orders are the ``published`` values of the ledger rows ``errors_claim`` and
    ``orders_claim`` (``ctx["claims"]``: id -> claim of config/claims.yaml).  Over the non-reference
    readings of the Table 2 jobs: the largest ``|log10(computed/printed)|`` over ``i0 = 1..7``
    (smaller is closer).  ``published`` is the name of the closest reading; the computed text gives
    its ratio range ``printed/computed`` and whether its orders (one decimal, ``i0 = 2..7``) are the
    printed ones.
    """
    import mpmath

    printed, printed_orders = (
        [str(v) for v in _ledger_row(claim, ctx, key)["published"]]
        for key in ("errors_claim", "orders_claim")
    )
    data = _table2_fit(ctx)
    func = claim["function"]
    same = f"all {printed_orders[0]}" if len(set(printed_orders)) == 1 else "as printed"
    scores = []
    with mpmath.workdps(30):
        for name, reading in sorted(data["readings"].items()):
            if reading["variant"].get("reference", False):
                continue
            ratios = [mpmath.mpf(p) / mpmath.mpf(v) for v, p in zip(reading[f"values_{func}"], printed)]
            worst = max(abs(mpmath.log10(r)) for r in ratios)
            orders = [f"{float(v):.1f}" for v in reading[f"orders_{func}"][1:]]
            scores.append((worst, name, min(ratios), max(ratios), orders == printed_orders))
        scores.sort()
        worst, name, lo, hi, fourth = scores[0]
        computed = (
            f"closest: {name} (printed/computed {mpmath.nstr(lo, 3)}..{mpmath.nstr(hi, 3)}, orders "
            f"{same if fourth else 'not ' + same}); next: "
            + "; ".join(f"{n} (max |log10 ratio| {mpmath.nstr(w, 3)})" for w, n, *_ in scores[1:])
        )
    return computed, name == str(claim["published"]), "readings of results/alshammari2025/table2_fit.json"


CHECKS = {
    "d2_cubic_factor": k_d2_cubic_factor,
    "lemma1_scaling": k_lemma1_scaling,
    "table2_stated": k_table2_stated,
    "table2_closest": k_table2_closest,
}
