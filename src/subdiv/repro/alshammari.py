"""Every figure and table of Alshammari et al. (2025), computed with :mod:`subdiv`.

Figures (PDF + PNG + JSON of the numbers shown):

- :func:`fig1` -- basic limit functions of ``R_A(psi0)``.
- :func:`fig2` -- ``R_A`` against ``R_B`` (``psi0 = 1``) and against ``R_D`` (``psi0 = 0``).
- :func:`fig3` -- the discontinuous data of Example 3, for the text's and the caption's ``psi0``.
- :func:`fig4` -- curves for ``psi0 = -1/5, 0, 1, 5/7`` and a zoomed area.
- :func:`fig_shape` -- Figs. 5 and 6: limit curves of Table 3 / Table 5 data with their first /
  second derivatives and a monotonicity / convexity verdict from exact limit values.

Tables (CSV + MD + TEX):

- :func:`table1` -- the masks: affine coefficient vectors from rules (4) and symbol (8) vs printed.
- :func:`table2` -- assemble the high-precision readings of :mod:`subdiv.repro.table2`.
- :func:`table_theorem4` -- smoothness ranges: printed, exact ``L = 1``, larger ``L``, upper bound.
- :func:`table_examples` -- Examples 5 and 6: printed differences vs recomputed, sampled functions,
  Condition-M / Condition-A.
"""

from __future__ import annotations

import json
from fractions import Fraction
from typing import TYPE_CHECKING

import mpmath

from ..derivative import limit_derivative
from ..families import alshammari_rules, alshammari_symbol
from ..limit import basic_limit_function, limit_values, support_of_basic_limit_function
from ..plotting import new_figure, tex_label
from ..rational import format_rational, parse_rational
from ..refine import Sequence
from ..smoothness import certified_interval, contractivity_interval_l1, smoothness_upper_bound
from .claim_args import _ck
from .common import apply_zoom, fractions_of, limit_curve, plot_polygon, polygon_spec, save_all
from .io import write_json, write_table
from .table2 import orders

if TYPE_CHECKING:
    from .artifacts import Job

__all__ = [
    "fig1",
    "fig2",
    "fig3",
    "fig4",
    "fig_shape",
    "table1",
    "table2",
    "table_theorem4",
    "table_examples",
    "affine_vectors",
]

COLORS = ["tab:blue", "tab:red", "tab:green", "tab:gray", "tab:purple", "tab:orange"]


def fig1(job: Job) -> None:
    """Alshammari Fig. 1: ``xi = R_A^inf delta`` for several ``psi0``, exact at level ``level``."""
    fig, axes = new_figure(1, 1, width=6.4, height=3.8)
    ax = axes[0][0]
    summary = {"curves": {}}
    for color, (label, name) in zip(COLORS, job.spec["curves"].items()):
        phi = basic_limit_function(job.masks[name], job.spec["level"], max_points=job.max_points)
        xs = [float(x) for x in phi.points(job.spec["level"])]
        ys = [float(v) for v in phi.values]
        ax.plot(xs, ys, color=color, label=f"$\\psi_0 = {label}$")
        summary["curves"][label] = {
            "max": format_rational(max(phi.values)),
            "min": format_rational(min(phi.values)),
            "support_points": [
                format_rational(Fraction(phi.start, 3 ** job.spec["level"])),
                format_rational(Fraction(phi.stop - 1, 3 ** job.spec["level"])),
            ],
        }
    lows, highs = zip(*(support_of_basic_limit_function(job.masks[n]) for n in job.spec["curves"].values()))
    ax.set_xlim(float(min(lows)), float(max(highs)))
    ax.legend(fontsize=7)
    ax.set_title(r"basic limit functions $\xi = R_A^\infty \delta$ of $R_A$")
    job.write_figure(fig, summary)


def _curves_panel(ax, polygon, closed, curves, job):
    plot_polygon(ax, polygon, closed)
    for color, (label, name) in zip(COLORS, curves.items()):
        pts = limit_curve(job.masks[name], polygon, job.spec["level"], closed, max_points=job.max_points)
        ax.plot(pts[:, 0], pts[:, 1], color=color, label=tex_label(label))
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=6)


def fig2(job: Job) -> None:
    """Alshammari Fig. 2: (a) ``R_A`` vs ``R_B``, (b) ``R_A`` vs ``R_D`` on one polygon."""
    polygon, closed = polygon_spec(job.spec)
    fig, axes = new_figure(2, 1, width=9, height=4)
    for ax, panel in zip(axes[0], job.spec["panels"]):
        _curves_panel(ax, polygon, closed, panel["curves"], job)
        ax.set_title(tex_label(panel["title"]))
    job.write_figure(fig, {"level": job.spec["level"], "polygon_is_a_choice": True})


def _plot_data(ax, xs, ys) -> None:
    """The tabulated data of Examples 3-6: open squares joined by a dotted line."""
    ax.plot(
        [float(x) for x in xs],
        [float(y) for y in ys],
        "s:",
        color="black",
        markersize=4,
        markerfacecolor="none",
        label="data",
    )


def fig3(job: Job) -> None:
    """Alshammari Fig. 3: Example 3 step data, nine samples on ``[0, 2]``, for both ``psi0``."""
    xs = [Fraction(2 * i, job.spec["samples"] - 1) for i in range(job.spec["samples"])]
    ys = [x if x < 1 else x + 1 for x in xs]
    h = xs[1] - xs[0]
    fig, axes = new_figure(1, 1)
    ax = axes[0][0]
    _plot_data(ax, xs, ys)
    summary = {"data": [format_rational(y) for y in ys], "curves": {}}
    for color, (label, name) in zip(COLORS, job.spec["curves"].items()):
        f = limit_values(
            job.masks[name], Sequence.from_values(ys), job.spec["level"], max_points=job.max_points
        )
        px = [float(p * h) for p in f.points(job.spec["level"])]
        py = [float(v) for v in f.values]
        ax.plot(px, py, color=color, label=tex_label(label))
        diffs = [b - a for a, b in zip(f.values[:-1], f.values[1:])]
        summary["curves"][label] = {
            "monotone": all(d >= 0 for d in diffs),
            "overshoot_above_max": format_rational(max(f.values) - max(ys)),
        }
    ax.legend(fontsize=7)
    ax.set_title("Example 3: discontinuous data")
    job.write_figure(fig, summary)


def fig4(job: Job) -> None:
    """Alshammari Fig. 4: one panel per ``psi0`` (labelled C^0..C^3), comparison, zoomed area."""
    polygon, closed = polygon_spec(job.spec)
    fig, axes = new_figure(3, 2, width=10, height=6.4)
    flat = [ax for row in axes for ax in row]
    items = list(job.spec["curves"].items())
    for ax, (_color, (label, name)) in zip(flat, zip(COLORS, items)):
        _curves_panel(ax, polygon, closed, {label: name}, job)
        ax.set_title(tex_label(label))
    _curves_panel(flat[4], polygon, closed, dict(items), job)
    flat[4].set_title("(e) comparison")
    _curves_panel(flat[5], polygon, closed, dict(items), job)
    apply_zoom(flat[5], job.spec["zoom"])
    flat[5].set_title("(f) zoom")
    job.write_figure(fig, {"polygon_is_a_choice": True, "labels": [k for k, _ in items]})


def fig_shape(job: Job) -> None:
    """Figs. 5/6: limit curves and their ``order``-th derivative for tabulated data, with verdicts."""
    xs = fractions_of(job.spec["x"], "x")
    ys = fractions_of(job.spec["y"], "y")
    order = job.spec["derivative"]
    h = xs[1] - xs[0]
    fig, axes = new_figure(2, 1, width=9, height=3.8)
    _plot_data(axes[0][0], xs, ys)
    summary = {
        "verdicts": {},
        "derivative": order,
        "note": "limit values on the determined part of the data only",
    }
    for color, (label, name) in zip(COLORS, job.spec["curves"].items()):
        seq = Sequence.from_values(ys, 0)
        f = limit_values(job.masks[name], seq, job.spec["level"], max_points=job.max_points)
        d = limit_derivative(job.masks[name], seq, order, job.spec["level"], max_points=job.max_points)
        scale = h**order
        fx = [float(xs[0] + p * h) for p in f.points(job.spec["level"])]
        dx = [float(xs[0] + p * h) for p in d.points(job.spec["level"])]
        axes[0][0].plot(fx, [float(v) for v in f.values], color=color, label=tex_label(label))
        axes[0][1].plot(dx, [float(v / scale) for v in d.values], color=color, label=tex_label(label))
        if order == 1:
            kept = all(b >= a for a, b in zip(f.values[:-1], f.values[1:])) and all(v >= 0 for v in d.values)
        else:
            kept = all(v >= 0 for v in d.values)
        summary["verdicts"][label] = {"kept": kept, "min_derivative": format_rational(min(d.values) / scale)}
    axes[0][0].legend(fontsize=6)
    axes[0][0].set_title("limit curves")
    axes[0][1].set_title(
        f"derivative of order {order}: $f^{{({order})}}$"
        if order > 2
        else "derivative of order 1: $f'$"
        if order == 1
        else "derivative of order 2: $f''$"
    )
    job.write_figure(fig, summary)


def affine_vectors(build):
    """``(constant, psi-coefficient)`` vectors of a mask affine in ``psi0`` (indices -5..5)."""
    m0, m1 = build(Fraction(0)), build(Fraction(1))
    const = [m0.symbol.coefficient(i) for i in range(-5, 6)]
    slope = [m1.symbol.coefficient(i) - c for i, c in zip(range(-5, 6), const)]
    return const, slope


def table1(job: Job) -> None:
    """Table 1: entries of ``R_A(psi0)`` as ``(c + s psi0)``, from rules (4) and symbol (8), vs printed."""
    rc, rs = affine_vectors(alshammari_rules)
    sc, ss = affine_vectors(alshammari_symbol)
    pc = fractions_of(job.published["general_constant"], "table1.general_constant")
    ps = fractions_of(job.published["general_psi"], "table1.general_psi")
    rows = []
    for i in range(11):
        same = rc[i] == sc[i] == pc[i] and rs[i] == ss[i] == ps[i]
        rows.append(
            [
                i - 5,
                format_rational(pc[i]),
                format_rational(ps[i]),
                format_rational(rc[i]),
                format_rational(rs[i]),
                format_rational(sc[i]),
                format_rational(ss[i]),
                "match" if same else "MISMATCH",
            ]
        )
    for key, psi in (("psi0", "0"), ("psi1", "1")):
        printed = fractions_of(job.published[key], f"table1.{key}")
        computed = list(alshammari_rules(psi).coefficients)
        ok = printed == computed
        note = "" if ok else f" ({len(printed)} entries printed, {len(computed)} computed)"
        rows.append(
            [
                f"$\\psi_0 = {psi}$",
                " ".join(format_rational(v) for v in printed),
                "",
                " ".join(format_rational(v) for v in computed),
                "",
                "",
                "",
                ("match" if ok else "MISMATCH") + note,
            ]
        )
    write_table(
        job.stem,
        [
            "index",
            "printed const",
            r"printed $\psi_0$-coef",
            "rules (4) const",
            r"rules (4) $\psi_0$-coef",
            "symbol (8) const",
            r"symbol (8) $\psi_0$-coef",
            "verdict",
        ],
        rows,
        r"Alshammari Table 1: mask entries $c + s \psi_0$ (index -5..5)",
    )


def table2(job: Job) -> None:
    """Table 2: every reading beside the published columns; orders; fit of the published column.

    ``job.figures`` (PDF/PNG paths): the errors against ``i0`` on a log scale, every reading's proven
    bracket beside the published column, for ``g1`` and ``g2``.
    """
    variants = [json.loads(open(p, encoding="utf-8").read()) for p in job.inputs]
    pub_g1, pub_g2 = job.published["g1"], job.published["g2"]
    pub_o1, pub_o2 = orders(pub_g1), orders(pub_g2)
    rows = []
    fits = {}
    with mpmath.workdps(30):
        for func, pub in (("g1", pub_g1), ("g2", pub_g2)):
            logs = [mpmath.log10(mpmath.mpf(v) * mpmath.mpf(81) ** (i + 1)) for i, v in enumerate(pub)]
            c = mpmath.mpf(10) ** (sum(logs) / len(logs))
            fits[func] = {
                "C": mpmath.nstr(c, 4),
                "max_ratio_deviation": mpmath.nstr(
                    max(abs(mpmath.mpf(v) / (c * mpmath.mpf(81) ** -(i + 1)) - 1) for i, v in enumerate(pub)),
                    3,
                ),
            }
        for var in variants:
            o1 = orders([r["g1"] for r in var["rows"]])
            o2 = orders([r["g2"] for r in var["rows"]])
            for idx, r in enumerate(var["rows"]):
                row = [var["name"], r["i0"], r["h"], r["psi0"]]
                for func, pub, pub_o, comp_o in (("g1", pub_g1, pub_o1, o1), ("g2", pub_g2, pub_o2, o2)):
                    pos = int(r["i0"]) - 1  # published rows are i0 = 1..7
                    ratio = mpmath.nstr(mpmath.mpf(r[func]) / mpmath.mpf(pub[pos]), 4)
                    x_max = mpmath.nstr(
                        mpmath.mpf(Fraction(r[f"{func}_argmax"]).numerator)
                        / Fraction(r[f"{func}_argmax"]).denominator,
                        6,
                    )
                    row += [
                        pub[pos],
                        r[func],
                        r[f"{func}_lower"],
                        r[f"{func}_upper"] or "none",
                        r[f"{func}_describe"],
                        x_max,
                        ratio,
                        pub_o[pos],
                        comp_o[idx],
                    ]
                rows.append(row)
    columns = ["reading", "$i_0$", "$h$", r"$\psi_0$"]
    for func in ("g1", "g2"):
        g = f"${func[0]}_{func[1]}$"  # g1 -> $g_1$
        columns += [
            f"published {g}",
            f"computed {g}",
            f"lower {g} (proven)",
            f"upper {g} (proven)",
            f"status {g}",
            f"argmax $x$ {g}",
            f"ratio {g}",
            f"published order {g}",
            f"computed order {g}",
        ]
    write_table(
        job.stem,
        columns,
        rows,
        r"Alshammari Table 2: $\sup_{[0, 1/10]} |R_A^\infty g^0 - g|$ (adaptive search, proven lower end; "
        "proven upper end where the cells close, else converged over the levels shown), every reading "
        "vs published",
    )
    if job.figures:
        _table2_figure(variants, pub_g1, pub_g2, job.figures)
    write_json(
        job.outputs["fit"],
        {
            "fit_published_to_C_81^-i0": fits,
            "readings": {
                v["name"]: {
                    "orders_g1": orders([r["g1"] for r in v["rows"]]),
                    "orders_g2": orders([r["g2"] for r in v["rows"]]),
                    "values_g1": [r["g1"] for r in v["rows"]],
                    "values_g2": [r["g2"] for r in v["rows"]],
                    "status_g1": [r["g1_describe"] for r in v["rows"]],
                    "status_g2": [r["g2_describe"] for r in v["rows"]],
                    "variant": v["variant"],
                }
                for v in variants
            },
        },
    )


def _table2_figure(variants, pub_g1, pub_g2, figures):
    fig, grid = new_figure(2, 1, width=9, height=3.8)
    axes = grid[0]
    styles = ["o-", "s-", "^-", "v-", "d--", "x--"]
    for ax, func, pub in ((axes[0], "g1", pub_g1), (axes[1], "g2", pub_g2)):
        for style, var in zip(styles, variants):
            i0 = [r["i0"] for r in var["rows"]]
            lower = [float(r[f"{func}_lower"]) for r in var["rows"]]
            upper = [float(r[f"{func}_upper"]) if r[f"{func}_upper"] else float("nan") for r in var["rows"]]
            label = var["name"] + (" (reference)" if var["variant"].get("reference") else "")
            line = ax.semilogy(i0, lower, style, markersize=4, linewidth=1, label=label)[0]
            ax.fill_between(i0, lower, upper, color=line.get_color(), alpha=0.25, linewidth=0)
        ax.semilogy(
            range(1, len(pub) + 1), [float(v) for v in pub], "k*", markersize=9, label="published (Table 2)"
        )
        ax.set_xlabel(r"$i_0$ (density $3^{-i_0}$)")
        formula = r"x^4" if func == "g1" else r"x^4 \cos x"
        ax.set_title(
            f"${func[0]}_{func[1]}(x) = {formula}$: " + r"$\sup_{[0, 1/10]} |R_A^\infty g^0 - g|$", fontsize=9
        )
        ax.grid(True, which="major", linewidth=0.3)
    axes[0].set_ylabel("maximum error")
    axes[1].legend(fontsize=6, loc="lower left")
    save_all(fig, figures)


def table_theorem4(job: Job) -> None:
    """Theorem 4 ranges: printed, exact ``L = 1``, ``L <= max_L`` (bisected), and the upper-bound side."""
    rows = []
    summary = {}
    lo_scan, hi_scan = (parse_rational(v) for v in job.spec["scan"])
    grid = job.spec["grid"]
    pts = [lo_scan + (hi_scan - lo_scan) * i / grid for i in range(grid + 1)]
    uppers = [smoothness_upper_bound(alshammari_rules(t), job.spec["product_length"])["upper_k"] for t in pts]
    for item in job.published["ranges"]:
        k = item["k"]
        printed = [parse_rational(v) for v in item["printed"]]
        l1 = contractivity_interval_l1(alshammari_rules, k)
        wide = certified_interval(
            alshammari_rules,
            k,
            lo_scan,
            hi_scan,
            max_L=job.spec["max_L"],
            grid=grid,
            tol=parse_rational(job.spec["tol"]),
        )
        allowed_idx = [i for i, u in enumerate(uppers) if u >= k]
        outer = None
        if allowed_idx:
            i_lo, i_hi = allowed_idx[0], allowed_idx[-1]
            outer = (pts[i_lo - 1] if i_lo > 0 else None, pts[i_hi + 1] if i_hi < grid else None)
        rows.append(
            [
                _ck(k),
                f"({format_rational(printed[0])}, {format_rational(printed[1])})",
                f"({format_rational(l1[0])}, {format_rational(l1[1])})" if l1 else "empty",
                "match" if l1 and list(l1) == printed else "MISMATCH",
                f"[{float(wide[0]):.4f}, {float(wide[1]):.4f}]" if wide else "none",
                _open_bracket(outer),
            ]
        )
        summary[str(k)] = {
            "l1": [format_rational(v) for v in l1] if l1 else None,
            "larger_L_inner": [format_rational(wide[0]), format_rational(wide[1])] if wide else None,
            "not_excluded_within": [None if v is None else format_rational(v) for v in outer]
            if outer
            else None,
        }
    write_table(
        job.stem,
        [
            "smoothness",
            "printed range",
            "exact $L = 1$ range",
            "verdict",
            f"certified with $L \\le {job.spec['max_L']}$ (grid+bisection)",
            "true range lies (spectral bound, grid)",
        ],
        rows,
        r"Alshammari Theorem 4: ranges of $\psi_0$ for $C^k$",
    )
    write_json(job.summary, summary)


def _open_bracket(outer) -> str:
    if outer is None:
        return "excluded everywhere on the grid"
    lo = "-inf" if outer[0] is None else f"{float(outer[0]):.4f}"
    hi = "+inf" if outer[1] is None else f"{float(outer[1]):.4f}"
    return f"within ({lo}, {hi}): excluded at both ends"


def table_examples(job: Job) -> None:
    """Examples 5 and 6: printed vs recomputed differences; what the data sample; Conditions M / A."""
    rows = []
    summary = {}
    for ex in job.published["examples"]:
        ys = fractions_of(ex["y"], f"{ex['name']}.y")
        xs = fractions_of(ex["x"], f"{ex['name']}.x")
        order = ex["order"]
        diff = ys
        for _ in range(order):
            diff = [b - a for a, b in zip(diff[:-1], diff[1:])]
        printed = [str(v) for v in ex["printed_differences"]]
        n = max(len(printed), len(diff))
        for i in range(n):
            p = printed[i] if i < len(printed) else "(none)"
            c = f"{float(diff[i]):.4g}" if i < len(diff) else "(none)"
            ok = (
                i < len(diff)
                and i < len(printed)
                and abs(float(diff[i]) - float(Fraction(p)))
                <= 0.5 * 10 ** (-len(p.split(".")[1]) if "." in p else 0) + 1e-12
            )
            rows.append([ex["name"], i, p, c, "match" if ok else "MISMATCH"])
        with mpmath.workdps(30):
            f = {
                "logistic": lambda x: 1 / (1 + mpmath.exp(-x)),
                "exp_sq": lambda x: mpmath.exp((x - 2) ** 2),
            }[ex["candidate"]]
            dev = [abs(float(y) - float(f(mpmath.mpf(x.numerator) / x.denominator))) for x, y in zip(xs, ys)]
        summary[ex["name"]] = {
            "candidate": ex["candidate"],
            "max_abs_deviation": round(max(dev), 6),
            "deviations": [round(d, 4) for d in dev],
            "printed_count": len(printed),
            "recomputed_count": len(diff),
        }
    write_table(
        job.stem,
        ["example", "index", "printed difference", "recomputed from printed data", "verdict"],
        rows,
        "Alshammari Examples 5 and 6: differences of the printed data",
    )
    write_json(job.summary, summary)
