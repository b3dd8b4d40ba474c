"""Parameter sweeps over named mask families, chunked for Snakemake (local or Slurm).

- :func:`sweep_points` -- the exact grid of one sweep (ranges with a step, explicit lists,
  an optional exact region filter), in a fixed order, each point with an integer id.
- :func:`n_chunks` -- how many chunk jobs a sweep fans out into.
- :func:`analyse_point` -- the per-point quantities asked for (sum rules, bell shape, factor
  power, certified C^k with L, the spectral upper bound, shape-preservation order,
  polynomial reproduction degree, shape kept on named test data).
- :func:`run_chunk`, :func:`aggregate` -- one chunk's rows; all chunks in point-id order.
- :func:`plot_sweep` -- certified smoothness (and the upper bound) against the parameter,
  with the paper's claimed ranges drawn on top.

Paths use sweep names and chunk numbers only, never parameter text.
"""

from __future__ import annotations

import csv
import io
import itertools
from fractions import Fraction

from ..errors import SubdivError
from ..families import FAMILIES
from ..polynomials import reproduction_degree
from ..rational import format_rational, parse_rational
from ..shape import differences_keep_sign, shape_preservation_order
from ..smoothness import certify_smoothness, smoothness_upper_bound

__all__ = ["sweep_points", "n_chunks", "analyse_point", "run_chunk", "aggregate", "plot_sweep", "COMPUTE_KEYS"]

COMPUTE_KEYS = ("sum_rules", "bell_shaped", "factor_power", "smoothness", "upper_bound", "shape_order",
                "reproduction_degree", "keeps")


def _axis(name: str, spec, scale: int, where: str) -> list:
    if isinstance(spec, dict) and "values" in spec:
        return [v if isinstance(v, int) else parse_rational(v, what=f"{where}.{name}") for v in spec["values"]]
    if isinstance(spec, dict) and {"from", "to", "step"} <= set(spec):
        lo, hi, step = (parse_rational(spec[k], what=f"{where}.{name}.{k}") for k in ("from", "to", "step"))
        if step <= 0 or hi < lo:
            raise SubdivError(f"{where}.{name}: {spec!r}: need step > 0 and to >= from")
        step = step / scale
        count = int((hi - lo) / step)
        if count > 1_000_000:
            raise SubdivError(f"{where}.{name}: {count + 1} points is too many for one axis")
        return [lo + i * step for i in range(count + 1)]
    raise SubdivError(f"{where}.{name}: {spec!r}: give either values: [...] or from/to/step")


def sweep_points(name: str, spec: dict, scale: int = 1) -> list[dict]:
    """Grid points of a sweep (cartesian product in the order the axes are listed)."""
    where = f"config/sweeps.yaml: sweeps.{name}"
    family = spec.get("family")
    if family not in FAMILIES:
        raise SubdivError(f"{where}.family: {family!r}: unknown family; known: {', '.join(sorted(FAMILIES))}")
    axes = spec.get("grid") or {}
    names = list(axes)
    values = [_axis(n, axes[n], scale if axes[n].get("scale", True) else 1, f"{where}.grid") for n in names]
    for n, vals in zip(names, values):
        if len(set(vals)) != len(vals):
            dup = next(v for v in vals if vals.count(v) > 1)
            raise SubdivError(f"{where}.grid.{n}: {_text(dup)!r}: duplicate value, so two sweep points would share it")
    fixed = spec.get("fixed", {})
    points = []
    for combo in itertools.product(*values):
        params = {**fixed, **dict(zip(names, combo))}
        if spec.get("region") == "bell_shaped":
            try:
                if not FAMILIES[family](**params).is_bell_shaped():
                    continue
            except SubdivError:
                continue
        points.append({"id": len(points), "params": params})
    if not points:
        raise SubdivError(f"{where}: the grid has no point (check ranges and region)")
    return points


def _text(v) -> str:
    return format_rational(v) if isinstance(v, Fraction) else str(v)


def n_chunks(points: list, chunk_size: int) -> int:
    """Number of chunk jobs."""
    return -(-len(points) // chunk_size)


def analyse_point(family: str, params: dict, compute: list, test_data: dict, max_L: int) -> dict:
    """The requested quantities at one parameter point (exact)."""
    mask = FAMILIES[family](**params)
    row = {}
    sum_rules = mask.satisfies_sum_rules()
    if "sum_rules" in compute:
        row["sum_rules"] = sum_rules
    if "bell_shaped" in compute:
        row["bell_shaped"] = mask.is_bell_shaped()
    if "factor_power" in compute:
        row["factor_power"] = mask.factor_power()
    if "smoothness" in compute:
        cert = certify_smoothness(mask, max_L)
        row["certified_k"], row["L"] = cert.certified_k, cert.L if cert.L is not None else ""
    if "upper_bound" in compute:
        row["upper_k"] = smoothness_upper_bound(mask, 3)["upper_k"] if sum_rules else -1
    if "shape_order" in compute:
        row["shape_order"] = shape_preservation_order(mask)
    if "reproduction_degree" in compute:
        row["reproduction_degree"] = reproduction_degree(mask) if sum_rules else -1
    for data_name in compute_keeps(compute):
        data = test_data[data_name]
        values = [parse_rational(v, what=f"test_data.{data_name}") for v in data["values"]]
        row[f"keeps_{data_name}"] = differences_keep_sign(mask, values, data["order"], data.get("steps", 3))["kept"]
    return row


def compute_keeps(compute: list) -> list[str]:
    """Names of the test data sets in a ``keeps: [...]`` entry of ``compute``."""
    out = []
    for item in compute:
        if isinstance(item, dict) and "keeps" in item:
            out += list(item["keeps"])
    return out


def _columns(spec: dict) -> list[str]:
    compute = spec.get("compute", [])
    cols = ["point", *spec["grid"].keys()]
    cols += [c for c in ("sum_rules", "bell_shaped", "factor_power") if c in compute]
    if "smoothness" in compute:
        cols += ["certified_k", "L"]
    cols += [c for c in ("upper_k", "shape_order", "reproduction_degree")
             if (c == "upper_k" and "upper_bound" in compute) or (c != "upper_k" and c in compute)]
    cols += [f"keeps_{n}" for n in compute_keeps(compute)]
    return cols


def _cell(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, Fraction):
        return format_rational(v)
    return str(v)


def run_chunk(name: str, spec: dict, chunk: int, chunk_size: int, scale: int, test_data: dict, progress=None) -> str:
    """CSV text (with header) of one chunk's points."""
    points = sweep_points(name, spec, scale)
    todo = points[chunk * chunk_size : (chunk + 1) * chunk_size]
    if not todo:
        raise SubdivError(f"sweep {name}: chunk {chunk} is empty ({len(points)} points, chunk size {chunk_size})")
    cols = _columns(spec)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(cols)
    for i, point in enumerate(todo):
        row = analyse_point(spec["family"], point["params"], spec.get("compute", []), test_data, spec.get("max_L", 4))
        row["point"] = point["id"]
        row.update({k: point["params"][k] for k in spec["grid"]})
        writer.writerow([_cell(row[c]) for c in cols])
        if progress and (i + 1) % 10 == 0:
            progress(f"{name} chunk {chunk}: {i + 1}/{len(todo)} points")
    return buf.getvalue()


def aggregate(chunk_texts: list[str]) -> str:
    """Concatenate chunk CSVs (one header) sorted by point id."""
    header, rows = None, []
    for text in chunk_texts:
        lines = list(csv.reader(io.StringIO(text)))
        if not lines:
            continue
        header = header or lines[0]
        if lines[0] != header:
            raise SubdivError("sweep chunks have different columns; rerun the sweep from scratch")
        rows += lines[1:]
    rows.sort(key=lambda r: int(r[0]))
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buf.getvalue()


def plot_sweep(name: str, spec: dict, csv_text: str, figures: list) -> None:
    """Certified smoothness against the swept parameter (one line per group), claims on top."""
    from ..plotting import new_figure
    from .common import save_all

    rows = list(csv.DictReader(io.StringIO(csv_text)))
    plot = spec.get("plot", {})
    x = plot.get("x", list(spec["grid"])[0])
    group = plot.get("group")
    fig, axes = new_figure(1, 1, width=7, height=4)
    ax = axes[0][0]
    if plot.get("kind") == "scatter2d":
        y = plot["y"]
        xs = [float(Fraction(r[x])) for r in rows]
        ys = [float(Fraction(r[y])) for r in rows]
        sc = ax.scatter(xs, ys, c=[int(r["certified_k"]) for r in rows], cmap="viridis", s=14)
        fig.colorbar(sc, ax=ax, label="certified C^k")
        ax.set_xlabel(x)
        ax.set_ylabel(y)
    else:
        groups = sorted({r[group] for r in rows}, key=lambda g: Fraction(g)) if group else [None]
        for g in groups:
            sel = [r for r in rows if group is None or r[group] == g]
            xs = [float(Fraction(r[x])) for r in sel]
            suffix = f" ({group} = {g})" if group else ""
            ax.step(xs, [int(r["certified_k"]) for r in sel], where="mid", label=f"certified C^k{suffix}")
            if "upper_k" in sel[0]:
                ax.step(xs, [int(r["upper_k"]) + 0.08 for r in sel], where="mid", linestyle=":",
                        label=f"not excluded up to C^k{suffix}")
        for claim in spec.get("claims", []):
            lo, hi = (float(parse_rational(v)) for v in claim["range"])
            ax.hlines(claim["k"] - 0.15, lo, hi, colors="red", linewidth=3, alpha=0.6)
            ax.text(lo, claim["k"] - 0.4, claim["label"], color="red", fontsize=6)
        ax.set_xlabel(x)
        ax.set_ylabel("k")
        ax.legend(fontsize=6)
    ax.set_title(f"sweep {name}: {spec['family']}")
    save_all(fig, figures)
