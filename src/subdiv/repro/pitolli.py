"""Every figure and table of Pitolli (2014), computed with :mod:`subdiv`.

Figures (each writes PDF + PNG and a JSON of the numbers it shows):

- :func:`fig1` -- ``lam^4`` of ``S_b3`` and ``S_a~`` from ``{0,5,8,9,8,5,0}`` (Fig. 1).
- :func:`fig_gamma_curves` -- limit curves of ``S_{a_{gamma,2}}`` and ``S_{a_{gamma,3}}`` with the
  B-spline curves (Figs. 2, 3, and, with a zoom window, Fig. 4).
- :func:`fig5` -- ``a_{0.25,3}``, ``a_{0.25,2}`` and the 4-point scheme (5.5), with a detail.
- :func:`fig6` -- ``lam^2`` of the ternary ``a_{0.25,3}`` beside the binary analogue.

Tables (CSV + MD + TEX):

- :func:`table1` -- first divided-difference masks of ``b3`` and ``a~`` beside the printed rows.
- :func:`table_fig1_signs` -- sign pattern of ``Delta^2 lam^k``, ``k = 0..4``.
- :func:`table_bspline_formulas` -- ``b_N`` by (2.16) and by (2.17) as printed, ``N = 1..8``.
- :func:`table_a_tilde_4_vs_a_gamma_6` -- (5.2) against ``a_{3/2^7,6}`` in several norms.
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING

import numpy as np

from ..families import bspline, bspline_explicit_as_printed
from ..plotting import new_figure, tex_label
from ..rational import format_rational
from ..refine import Sequence, refine
from ..shape import differences_keep_sign
from .common import (
    GAMMA_STYLES,
    apply_zoom,
    distance_to_polygon,
    fractions_of,
    limit_curve,
    plot_polygon,
    polygon_of,
    polygon_spec,
)
from .io import write_table

if TYPE_CHECKING:
    from .artifacts import Job

__all__ = [
    "fig1",
    "fig_gamma_curves",
    "fig5",
    "fig6",
    "table1",
    "table_fig1_signs",
    "table_bspline_formulas",
    "table_a_tilde_4_vs_a_gamma_6",
]


#: the schemes of Figs. 1 and 6 in the paper's notation (figure titles); other names are shown as they are
SCHEME_TEX = {
    "b3": r"$S_{b_3}$",
    "a_tilde": r"$S_{\tilde{a}}$",
    "a_g025_n3": r"$S_{a_{1/4,3}}$",
    "binary_analogue_g025": r"binary $S_{a_{1/4,3}}$",
}


def fig1(job: Job) -> None:
    """Pitolli Fig. 1: ``lam^k`` after ``steps`` iterations of ``S_b3`` (left) and ``S_a~`` (right)."""
    data = fractions_of(job.spec["data"], "fig1.data")
    steps = job.spec["steps"]
    fig, axes = new_figure(2, 1, width=8, height=3.2)
    summary = {"data": [format_rational(v) for v in data], "steps": steps, "schemes": {}}
    for ax, name in zip(axes[0], job.spec["masks"]):
        mask = job.masks[name]
        seq = refine(mask, Sequence.from_values(data), steps, max_points=job.max_points)
        tau = mask.moment_centre()  # lam^k_alpha sits at alpha/3^k - tau (centre of phi)
        xs = [float(p - tau) for p in seq.points(steps)]
        ys = [float(v) for v in seq.values]
        ax.plot(xs, ys, ".", color="black", markersize=2)
        ax.plot(
            range(len(data)),
            [float(v) for v in data],
            "o-",
            color="red",
            linewidth=0.6,
            markersize=3.5,
            markerfacecolor="none",
        )
        keep = differences_keep_sign(mask, data, 2, steps)
        ax.set_title(
            f"{SCHEME_TEX.get(name, name)}: $\\lambda^{{{steps}}}$ "
            f"({'convexity kept' if keep['kept'] else 'convexity NOT kept'})"
        )
        summary["schemes"][name] = {
            "convexity_kept": keep["kept"],
            "first_violation": keep["first_violation"],
            "points": len(ys),
        }
    job.write_figure(fig, summary)


def table_fig1_signs(job: Job) -> None:
    """Sign pattern of ``Delta^2 lam^k`` for ``k = 0..steps`` (determined points only)."""
    data = fractions_of(job.spec["data"], "fig1.data")
    rows = []
    for name in job.spec["masks"]:
        res = differences_keep_sign(job.masks[name], data, 2, job.spec["steps"])
        for k, pattern in enumerate(res["patterns"]):
            neg, zero, pos = pattern.count("-"), pattern.count("0"), pattern.count("+")
            rows.append(
                [
                    name,
                    k,
                    len(pattern),
                    neg,
                    zero,
                    pos,
                    "yes" if "+" not in pattern else "no",
                    pattern if len(pattern) <= 80 else pattern[:77] + "...",
                ]
            )
    write_table(
        job.stem,
        [
            "scheme",
            "$k$",
            "$n$",
            "negative",
            "zero",
            "positive",
            r"$\Delta^2 \le 0$ (concave kept)",
            "pattern",
        ],
        rows,
        r"Sign pattern of $\Delta^2 \lambda^k$ (Pitolli Fig. 1 data; determined points only)",
    )


def fig_gamma_curves(job: Job) -> None:
    """Pitolli Figs. 2-4: ``S_{a_{gamma,2}}`` (left), ``S_{a_{gamma,3}}`` (right), B-splines, polygon."""
    polygon, closed = polygon_spec(job.spec)
    level = job.spec["level"]
    fig, axes = new_figure(2, 1, width=9, height=4)
    summary = {"panels": {}, "polygon_is_a_choice": True}
    for ax, panel in zip(axes[0], job.spec["panels"]):
        plot_polygon(ax, polygon, closed)
        out = {}
        for curve in panel["curves"]:
            pts = limit_curve(job.masks[curve["mask"]], polygon, level, closed, max_points=job.max_points)
            style = GAMMA_STYLES.get(curve.get("gamma", ""), {"color": "black", "linewidth": 0.6})
            ax.plot(pts[:, 0], pts[:, 1], label=tex_label(curve["label"]), **style)
            dmax, dmean = distance_to_polygon(pts, polygon, closed)
            out[curve["label"]] = {"max_distance": round(dmax, 12), "mean_distance": round(dmean, 12)}
        if "zoom" in job.spec:
            apply_zoom(ax, job.spec["zoom"])
        ax.set_title(tex_label(panel["title"]))
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=6, loc="best")
        summary["panels"][panel["title"]] = out
    job.write_figure(fig, summary)


def fig5(job: Job) -> None:
    """Pitolli Fig. 5: ``a_{0.25,3}``, ``a_{0.25,2}`` and (5.5) with ``mu = 7/81``; detail on the right."""
    polygon, closed = polygon_spec(job.spec)
    fig, axes = new_figure(2, 1, width=9, height=4)
    summary = {"distances": {}, "polygon_is_a_choice": True}
    for idx, ax in enumerate(axes[0]):
        plot_polygon(ax, polygon, closed)
        for curve in job.spec["curves"]:
            pts = limit_curve(
                job.masks[curve["mask"]], polygon, job.spec["level"], closed, max_points=job.max_points
            )
            ax.plot(
                pts[:, 0],
                pts[:, 1],
                label=tex_label(curve["label"]),
                color=curve["color"],
                linestyle=curve["linestyle"],
            )
            if idx == 0:
                dmax, dmean = distance_to_polygon(pts, polygon, closed)
                summary["distances"][curve["mask"]] = {
                    "max_distance": round(dmax, 12),
                    "mean_distance": round(dmean, 12),
                }
        if idx == 1:
            apply_zoom(ax, job.spec["zoom"])
            ax.set_title("detail")
        else:
            ax.set_title("limit curves")
            ax.legend(fontsize=6)
    job.write_figure(fig, summary)


def fig6(job: Job) -> None:
    """Pitolli Fig. 6: ``lam^2`` of ternary ``a_{0.25,3}`` (left) and of the binary analogue (right)."""
    polygon = polygon_of(job.spec["polygon"], "polygon")
    steps = job.spec["steps"]
    fig, axes = new_figure(2, 1, width=9, height=4)
    summary = {"points": {}, "polygon_is_a_choice": True}
    for ax, name in zip(axes[0], job.spec["masks"]):
        seq = refine(job.masks[name], Sequence(polygon, 0), steps, max_points=job.max_points)
        pts = np.array([[float(v) for v in row] for row in seq.values])
        plot_polygon(ax, polygon)
        ax.plot(pts[:, 0], pts[:, 1], ".", color="black", markersize=3)
        ax.set_title(
            f"{SCHEME_TEX.get(name, name)} (arity {job.masks[name].arity})\n"
            f"$\\lambda^{{{steps}}}$: {len(pts)} points"
        )
        ax.set_aspect("equal", adjustable="datalim")
        summary["points"][name] = len(pts)
    job.write_figure(fig, summary)


def table1(job: Job) -> None:
    """Pitolli Table 1: first divided-difference masks of ``b3`` and ``a~``, computed vs printed."""
    rows = []
    for row_spec in job.published["rows"]:
        computed = job.masks[row_spec["mask"]].divided_difference_mask(1).coefficient_strings()
        printed = [str(v) for v in row_spec["printed"]]
        for alpha in range(max(len(computed), len(printed))):
            c = computed[alpha] if alpha < len(computed) else ""
            p = printed[alpha] if alpha < len(printed) else ""
            same = Fraction(c) == Fraction(p) if c and p else False
            rows.append([row_spec["mask"], alpha, p, c, "match" if same else "MISMATCH"])
    write_table(
        job.stem,
        ["mask", r"$\alpha$", "published", "computed", "verdict"],
        rows,
        "Pitolli Table 1: $d^1 = 3 a / (1+z+z^2)$, published vs computed",
    )


def table_bspline_formulas(job: Job) -> None:
    """``b_N`` by (2.16) and by (2.17) as printed, ``N = 1..max``, with the first differing index."""
    rows = []
    for n in range(1, job.spec["max_N"] + 1):
        by_symbol = bspline(n)
        printed = bspline_explicit_as_printed(n)
        diff = [
            a
            for a in range(0, 2 * (n + 1) + 1)
            if by_symbol.symbol.coefficient(a) != printed.symbol.coefficient(a)
        ]
        rows.append(
            [
                n,
                " ".join(format_rational(by_symbol.symbol.coefficient(a)) for a in range(2 * n + 3)),
                " ".join(format_rational(printed.symbol.coefficient(a)) for a in range(2 * n + 3)),
                "yes" if not diff else "no",
                " ".join(map(str, diff)),
            ]
        )
    write_table(
        job.stem,
        ["$N$", "$b_N$ by (2.16)", "$b_N$ by (2.17) as printed", "equal", r"differing $\alpha$"],
        rows,
        r"Pitolli (2.16) vs (2.17): the printed lower limit $\lceil(\alpha+1)/2\rceil$ drops the "
        r"$\beta = \alpha/2$ term",
    )


def table_a_tilde_4_vs_a_gamma_6(job: Job) -> None:
    """(5.2) against ``a_{3/2^7,6}``: entrywise and in several norms (which reading gives 3%?)."""
    a4, a6 = job.masks[job.spec["a_tilde_4"]], job.masks[job.spec["a_gamma_6"]]
    rows = []
    diffs, rels = [], []
    for alpha in range(len(a4)):
        x, y = a4.symbol.coefficient(alpha), a6.symbol.coefficient(alpha)
        rel = (y - x) / x
        diffs.append(y - x)
        rels.append(rel)
        rows.append(
            [
                alpha,
                format_rational(x),
                format_rational(y),
                format_rational(y - x),
                f"{float(rel) * 100:.3f}%",
            ]
        )
    max_abs = max(abs(d) for d in diffs)
    l2 = (float(sum(d * d for d in diffs)) / float(sum(c * c for c in a4.coefficients))) ** 0.5
    norms = {
        r"$\max |a_6 - a_4| / \max |a_4|$": float(max_abs / max(a4.coefficients)),
        r"$\sum |a_6 - a_4| / \sum |a_4|$": float(sum(abs(d) for d in diffs) / sum(a4.coefficients)),
        r"$\max_\alpha |a_6 - a_4| / a_4$ (entrywise relative)": float(max(abs(r) for r in rels)),
        r"$\ell^2$ relative": l2,
    }
    for name, value in norms.items():
        rows.append([name, "", "", "", f"{value * 100:.3f}%"])
    write_table(
        job.stem,
        [r"$\alpha$ / norm", r"$\tilde{a}_4$ (5.2)", "$a_{3/128,6}$", "difference", "relative"],
        rows,
        r"Pitolli Sect. 5: mask (5.2) vs $a_{\gamma,6}$ at $\gamma = 3/2^7$",
    )
