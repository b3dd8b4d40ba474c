"""Alshammari et al. (2025) Table 2: the maximum error on ``[0, 1/10]``, found adaptively.

- :func:`table2_errors` -- for one reading (variant) of the paper and ``i0 = 1..7``:
  ``sup_(x in [0, 1/10]) |R_A^inf g^0 - g|`` for ``g1 = x^4`` and ``g2 = x^4 cos x`` sampled at
  spacing ``h``, by :func:`subdiv.supremum.max_limit_error` (local refinement around every
  candidate maximum, exact limit values, ``arb`` balls for ``cos``).  Each value has a proven
  lower end, a proven upper end, the point where the maximum is attained, and a status:
  ``proven`` (both ends share the reported digits) or ``converged over levels K..K+j`` (the lower
  end kept its digits over those levels of refinement; the upper end did not close).
- :func:`error_g1`, :func:`error_g2` -- the *fixed-grid baseline*: the maximum over the level
  ``i0 + k`` points only (the method before the adaptive search; kept for the benchmark and as
  an independent cross-check: it can never exceed the proven upper end).
- :func:`certified_digits`, :func:`orders`, :func:`variant_psi`, :func:`variant_h`.

Readings (``variant``), part of each reading's name:

``psi_rule``  ``"example1"``: ``psi0 = tau 3^-i0`` (Example 1 text); ``"eq5"``: ``psi0 = tau 3^(-2 i0)``
              (eq. (5)); ``"fixed"``: ``psi0 = value``.
``grid``      ``"absolute"``: ``h = 3^-i0``; ``"relative"``: ``h = 3^-i0 / 10`` (the interval
              ``[0, 1/10]`` cut into ``3^i0`` pieces).  Errors are absolute errors.
"""

from __future__ import annotations

import functools
import math
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np

from ..errors import SubdivError
from ..families import alshammari_rules
from ..limit import basic_limit_at_integers
from ..rational import format_rational, over_common_denominator, parse_rational
from ..refine import Sequence, convolve, refine_integer
from ..supremum import agreeing_digits, max_limit_error, power_function, significant_digits, x4_cos

__all__ = [
    "variant_psi",
    "variant_h",
    "table2_errors",
    "error_g1",
    "error_g2",
    "certified_digits",
    "orders",
    "SEARCH_DEFAULTS",
]

SEARCH_DEFAULTS = {"digits": 4, "margin": "1/4", "stable_levels": 3, "max_levels": 30, "max_cells": 8000}
FUNCTIONS = {"g1": power_function(4), "g2": x4_cos()}

#: integer samples beyond each end of the interval fed to the refinement (an algorithm constant:
#: :func:`_limit_ints` refuses a window the mask's support does not determine)
MARGIN = 5
#: the experiment's interval, a definition (Alshammari, text before Table 2: "sampling these
#: functions over the interval [0, 1/10]"), not a result; the printed errors are in claims.yaml
INTERVAL = Fraction(1, 10)


def variant_psi(variant: dict, i0: int) -> Fraction:
    """``psi0`` of a reading at density ``3^-i0``."""
    rule = variant["psi_rule"]
    tau = parse_rational(variant.get("tau", "1"), what="tau")
    if rule == "example1":
        return tau / 3**i0
    if rule == "eq5":
        return tau / 9**i0
    if rule == "fixed":
        return parse_rational(variant["value"], what="value")
    raise SubdivError(
        f"table2 variant {variant.get('name')!r}: psi_rule {rule!r} is not example1, eq5 or fixed"
    )


def variant_h(variant: dict, i0: int) -> Fraction:
    """Grid spacing of a reading."""
    grid = variant["grid"]
    if grid == "absolute":
        return Fraction(1, 3**i0)
    if grid == "relative":
        return Fraction(1, 10 * 3**i0)
    raise SubdivError(f"table2 variant {variant.get('name')!r}: grid {grid!r} is not absolute or relative")


@functools.lru_cache(maxsize=32)
def _phi_integers(mask):  # once per mask: error_g1 and both precisions of error_g2 use it
    phi = basic_limit_at_integers(mask)
    ints, den = over_common_denominator(phi.values)
    return Sequence(np.array(ints, dtype=object), phi.start), den


def _window(h: Fraction, k: int):
    n_hi = math.ceil(INTERVAL / h)
    j_hi = math.floor(INTERVAL * 3**k / h)
    return -MARGIN, n_hi + MARGIN, 0, j_hi


def _limit_ints(mask, ints: list[int], n_lo: int, k: int, j_lo: int, j_hi: int):
    refined, den = refine_integer(mask, Sequence(np.array(ints, dtype=object), n_lo), k)
    phi, phi_den = _phi_integers(mask)
    f = convolve(refined, phi, mode="valid")
    if f.start > j_lo or f.stop - 1 < j_hi:
        raise SubdivError("table2: evaluation window leaves the determined region (increase MARGIN)")
    vals = f.values[j_lo - f.start : j_hi - f.start + 1]
    return vals, den**k * phi_den


def error_g1(mask, h: Fraction, k: int) -> Fraction:
    """Fixed-grid baseline: exact ``max_j |f(x_j) - x_j^4|`` over the level-``k`` points of ``[0, 1/10]``."""
    n_lo, n_hi, j_lo, j_hi = _window(h, k)
    vals, scale = _limit_ints(mask, [n**4 for n in range(n_lo, n_hi + 1)], n_lo, k, j_lo, j_hi)
    p = 3 ** (4 * k)
    worst = max(abs(int(F) * p - j**4 * scale) for j, F in zip(range(j_lo, j_hi + 1), vals))
    return Fraction(worst, scale * p) * h**4


def _cos_table(step, count: int, bits: int) -> list[int]:
    """``round(cos(j step) 2^bits)`` for ``j = 0..count`` by exact-rounded complex rotation in
    big-integer fixed point (error grows by at most one unit per step; 40 guard bits)."""
    guard = bits + 40
    one = 1 << guard
    c = int(mpmath.nint(mpmath.cos(step) * one))
    s = int(mpmath.nint(mpmath.sin(step) * one))
    re, im = one, 0
    out = []
    for _ in range(count + 1):
        out.append(re >> 40)
        re, im = (re * c - im * s) >> guard, (re * s + im * c) >> guard
    return out


def error_g2(mask, h: Fraction, k: int, dps: int):
    """Fixed-grid baseline: ``max_j |f(x_j) - x_j^4 cos x_j|`` at ``dps`` digits, in big-integer fixed point.

    Data ``g(n h)`` come from mpmath, rounded once to ``bits`` fractional bits; refinement and
    the convolution with ``phi`` are exact integer arithmetic; ``cos x_j`` on the fine grid comes
    from :func:`_cos_table`.  Returns an ``mpf``.
    """
    n_lo, n_hi, j_lo, j_hi = _window(h, k)
    bits = int(dps * 3.33) + 40
    with mpmath.workdps(dps + 30):
        hm = mpmath.mpf(h.numerator) / h.denominator
        two = mpmath.mpf(2) ** bits
        ints = [int(mpmath.nint((n * hm) ** 4 * mpmath.cos(n * hm) * two)) for n in range(n_lo, n_hi + 1)]
        vals, scale = _limit_ints(mask, ints, n_lo, k, j_lo, j_hi)
        step = h / 3**k  # rational: x_j = j * step
        cos_j = _cos_table(hm / 3**k, j_hi, bits)
        # |F_j / (2^bits scale) - j^4 step^4 cos_j / 2^bits| * 2^bits * scale * den4
        num4, den4 = step.numerator**4, step.denominator**4
        worst = 0
        for j, F in zip(range(j_lo, j_hi + 1), vals):
            err = abs(int(F) * den4 - j**4 * num4 * cos_j[j - j_lo] * scale)
            if err > worst:
                worst = err
        return mpmath.mpf(worst) / (two * scale * den4)


def certified_digits(a: Any, b: Any, max_digits: int) -> int:
    """Number of leading significant digits on which ``a`` and ``b`` agree (``<= max_digits``).

    Examples
    --------
    >>> certified_digits(mpmath.mpf("1.23456"), mpmath.mpf("1.23457"), 10)
    5
    """
    return agreeing_digits(a, b, max_digits)


def table2_errors(variant: dict, *, i0_values, dps: int, report_digits: int, search: dict | None = None):
    """Rows of one reading: ``{i0, h, psi0}`` and, per function ``g1``/``g2``, the adaptive supremum.

    For ``f`` in ``g1, g2`` the row has ``f`` (the value, digit string of the proven lower end to
    the digits that are proven or converged), ``f_lower`` / ``f_upper`` (proven ends, 12 digits),
    ``f_status`` (``proven`` / ``converged``), ``f_describe``, ``f_digits``, ``f_argmax`` (the ``x``
    of the maximum, exact), ``f_levels`` and ``f_cells``.  ``search`` overrides
    :data:`SEARCH_DEFAULTS`; the ball precision is ``dps`` decimal digits.
    """
    opts = {**SEARCH_DEFAULTS, **(search or {})}
    prec = int(dps * 3.33) + 64
    rows = []
    for i0 in i0_values:
        h = variant_h(variant, i0)
        psi = variant_psi(variant, i0)
        mask = alshammari_rules(psi)
        row = {"i0": i0, "h": str(h), "psi0": str(psi)}
        for name, func in FUNCTIONS.items():
            res = max_limit_error(
                mask,
                func,
                h,
                (Fraction(0), INTERVAL),
                digits=int(opts["digits"]),
                prec=prec,
                margin=parse_rational(opts["margin"], what="table2.search.margin"),
                stable_levels=int(opts["stable_levels"]),
                max_levels=int(opts["max_levels"]),
                max_cells=int(opts["max_cells"]),
            )
            shown = max(1, min(report_digits, res.digits))
            row.update(
                {
                    name: significant_digits(res.lower, shown),
                    f"{name}_lower": significant_digits(res.lower, 12),
                    f"{name}_upper": None if res.upper is None else significant_digits(res.upper, 12),
                    f"{name}_status": res.status,
                    f"{name}_describe": res.describe(),
                    f"{name}_digits": res.digits,
                    f"{name}_argmax": format_rational(res.argmax),
                    f"{name}_levels": res.levels,
                    f"{name}_cells": res.cells,
                    f"{name}_history": [
                        [
                            lvl,
                            significant_digits(lo, 12),
                            None if up is None else significant_digits(up, 12),
                            n,
                        ]
                        for lvl, lo, up, n in res.history
                    ],
                }
            )
        rows.append(row)
    return rows


def orders(values: list[str]) -> list[str]:
    """``log_3(e_i / e_(i+1))`` of consecutive digit strings (``"-"`` for the first)."""
    out = ["-"]
    with mpmath.workdps(30):
        for a, b in zip(values[:-1], values[1:]):
            ea, eb = mpmath.mpf(a), mpmath.mpf(b)
            out.append(
                "inf"
                if eb == 0
                else mpmath.nstr(mpmath.log(ea / eb, 3), 4, min_fixed=-1, max_fixed=3)
                if ea > 0
                else "nan"
            )
    return out
