"""Parameter sweeps over named mask families, chunked for Snakemake (local or Slurm).

- :class:`Grid` -- the exact grid of one sweep (ranges with a step, explicit lists), addressed
  by index (index -> point is arithmetic, nothing is listed), and its optional exact region filter.
- :func:`grid_size`, :func:`n_chunks` -- how many chunk jobs a sweep fans out into: chunks
  partition the *unfiltered* index space, so this costs the same at any grid size.
- :func:`chunk_plan` -- the chunk size in effect: one chunk per grid at the default scale
  (one job does the work), ``chunk_size`` at ``sweep_scale: large`` or when set explicitly.
- :func:`sweep_points` -- the filtered points with sequential ids (lists the grid; tests, benchmarks).
- :func:`analyse_point` -- the per-point quantities asked for (sum rules, bell shape, factor
  power, certified C^k with L, the spectral upper bound, shape-preservation order,
  polynomial reproduction degree, shape kept on named test data).
- :func:`compute_keeps` -- the test data sets named by ``keeps`` in a sweep's ``compute`` list.
- :func:`run_chunk`, :func:`aggregate` -- one chunk's rows (its own grid indices only, the region
  filter applied there); all chunks in grid order, points numbered after the filter.
- :func:`plot_sweep` -- certified smoothness (and the upper bound) against the parameter,
  with the paper's claimed ranges drawn on top.
- :data:`COMPUTE_KEYS` -- the quantities a sweep's ``compute`` list may name.

Paths use sweep names and chunk numbers only, never parameter text.
"""

from __future__ import annotations

import csv
import functools
import io
from fractions import Fraction

from ..errors import SubdivError
from ..families import FAMILIES
from ..rational import format_rational, parse_rational
from .io import format_cell, merge_csv_chunks

__all__ = [
    "Grid",
    "grid_size",
    "sweep_points",
    "n_chunks",
    "chunk_plan",
    "analyse_point",
    "run_chunk",
    "aggregate",
    "plot_sweep",
    "COMPUTE_KEYS",
]

COMPUTE_KEYS = (
    "sum_rules",
    "bell_shaped",
    "factor_power",
    "smoothness",
    "upper_bound",
    "shape_order",
    "reproduction_degree",
    "keeps",
)


class _Range:
    """``lo, lo + step, ..., lo + (count-1) step`` without listing it (index -> value is arithmetic)."""

    def __init__(self, lo, step, count):
        self.lo, self.step, self.count = lo, step, count

    def __len__(self):
        return self.count

    def __getitem__(self, i):
        return self.lo + i * self.step


def _axis(name: str, spec, scale: int, where: str):
    if isinstance(spec, dict) and "values" in spec:
        return [
            v if isinstance(v, int) else parse_rational(v, what=f"{where}.{name}") for v in spec["values"]
        ]
    if isinstance(spec, dict) and {"from", "to", "step"} <= set(spec):
        lo, hi, step = (parse_rational(spec[k], what=f"{where}.{name}.{k}") for k in ("from", "to", "step"))
        if step <= 0 or hi < lo:
            raise SubdivError(f"{where}.{name}: {spec!r}: need step > 0 and to >= from")
        step = step / scale
        count = int((hi - lo) / step)
        if count > 1_000_000:
            points = f"{count + 1:,}" if count < 10**12 else f"about 10^{len(str(count)) - 1}"
            raise SubdivError(
                f"{where}.{name}: {spec!r}: {points} points, over the limit of 1,000,001 for one axis"
            )
        return _Range(lo, step, count + 1)
    raise SubdivError(f"{where}.{name}: {spec!r}: give either values: [...] or from/to/step")


class Grid:
    """The unfiltered grid of one sweep, addressed by index without being listed.

    The grid is the cartesian product of the sweep's axes (the last axis varies fastest, as in
    :func:`itertools.product`).  Building it costs the same whatever the number of points (parse
    time of the workflow); the region filter is not applied here but per point, in the chunk
    that owns the index.

    Parameters
    ----------
    name : str
        The sweep's name in ``config/sweeps.yaml`` (for messages).
    spec : dict
        Its entry: ``family``, ``grid`` (axis -> ``{values: [...]}`` or ``{from, to, step}``,
        optional ``scale: false``), optional ``fixed`` parameters and ``region``.
    scale : int, optional
        Every range step is divided by ``scale`` (``large_factor`` at ``sweep_scale: large``),
        except on axes with ``scale: false``.

    Attributes
    ----------
    size : int
        The number of grid points.
    names : list of str
        The axis names, in config order.

    Raises
    ------
    SubdivError
        For an unknown family, a malformed axis, a step <= 0, ``to < from``, more than a million
        points on one axis, or a duplicate value.

    Examples
    --------
    >>> grid = Grid("demo", {"family": "alshammari", "grid": {"psi0": {"from": "0", "to": "1", "step": "1/4"}}})
    >>> grid.size, grid.params(1), list(grid.chunk_indices(1, 2))
    (5, {'psi0': Fraction(1, 4)}, [2, 3])
    """

    def __init__(self, name: str, spec: dict, scale: int = 1):
        where = f"config/sweeps.yaml: sweeps.{name}"
        family = spec.get("family")
        if family not in FAMILIES:
            raise SubdivError(
                f"{where}.family: {family!r}: unknown family; known: {', '.join(sorted(FAMILIES))}"
            )
        axes = spec.get("grid") or {}
        self.name, self.spec, self.family, self.where = name, spec, family, where
        self.names = list(axes)
        self.axes = [
            _axis(n, axes[n], scale if axes[n].get("scale", True) else 1, f"{where}.grid") for n in self.names
        ]
        for n, vals in zip(self.names, self.axes):
            if isinstance(vals, list) and len(set(vals)) != len(vals):
                dup = next(v for v in vals if vals.count(v) > 1)
                raise SubdivError(
                    f"{where}.grid.{n}: {_text(dup)!r}: duplicate value, so two sweep points would share it"
                )
        self.fixed = spec.get("fixed", {})
        self.region = spec.get("region")
        size = 1
        for vals in self.axes:
            size *= len(vals)
        self.size = size  # product of no axes: one point, as itertools.product()

    def params(self, index: int) -> dict:
        """The parameters of one grid point (mixed radix, last axis fastest), with the ``fixed`` ones.

        Parameters
        ----------
        index : int
            The grid index, ``0 <= index < size``.

        Returns
        -------
        dict
            Parameter name -> exact value.
        """
        combo = []
        for vals in reversed(self.axes):
            index, r = divmod(index, len(vals))
            combo.append(vals[r])
        return {**self.fixed, **dict(zip(self.names, reversed(combo)))}

    def in_region(self, params: dict) -> bool:
        """Whether a point passes the sweep's exact region filter.

        Parameters
        ----------
        params : dict
            The point's parameters (from :meth:`params`).

        Returns
        -------
        bool
            With ``region: bell_shaped``: the family's mask at ``params`` is bell-shaped (False if
            it cannot be built); without a region: True.
        """
        if self.region == "bell_shaped":
            try:
                return FAMILIES[self.family](**params).is_bell_shaped()
            except SubdivError:
                return False
        return True

    def chunk_indices(self, chunk: int, chunk_size: int) -> range:
        """The grid indices of one chunk (chunks partition the unfiltered index space).

        Parameters
        ----------
        chunk : int
            The chunk number, from 0.
        chunk_size : int
            Grid indices per chunk.

        Returns
        -------
        range
            The chunk's indices (empty past the end of the grid).
        """
        return range(chunk * chunk_size, min((chunk + 1) * chunk_size, self.size))


def grid_size(name: str, spec: dict, scale: int = 1) -> int:
    """The number of points of the unfiltered grid (computed from the axis sizes, never listed).

    Parameters
    ----------
    name, spec, scale
        The arguments of :class:`Grid`.

    Returns
    -------
    int
        The grid's size.

    Examples
    --------
    >>> grid_size("demo", {"family": "alshammari", "grid": {"psi0": {"from": "0", "to": "1", "step": "1/4"}}}, 2)
    9
    """
    return Grid(name, spec, scale).size


def sweep_points(name: str, spec: dict, scale: int = 1) -> list[dict]:
    """The grid points of a sweep that pass its region filter, each with its sequential id.

    Lists the whole grid (cartesian product in the order the axes are listed): for tests and
    benchmarks; the workflow uses :class:`Grid` chunk by chunk.

    Parameters
    ----------
    name, spec, scale
        The sweep, as for :class:`Grid`.

    Returns
    -------
    list of dict
        ``{"id": i, "params": {...}}`` for each point, ids 0, 1, ... after the filter.

    Raises
    ------
    SubdivError
        If the grid is malformed or no point passes the filter.

    Examples
    --------
    >>> sweep_points("demo", {"family": "alshammari", "grid": {"psi0": {"values": ["0", "1/2"]}}})
    [{'id': 0, 'params': {'psi0': Fraction(0, 1)}}, {'id': 1, 'params': {'psi0': Fraction(1, 2)}}]
    """
    grid = Grid(name, spec, scale)
    points = []
    for index in range(grid.size):
        params = grid.params(index)
        if grid.in_region(params):
            points.append({"id": len(points), "params": params})
    if not points:
        raise SubdivError(f"{grid.where}: the grid has no point (check ranges and region)")
    return points


def _text(v) -> str:
    return format_rational(v) if isinstance(v, Fraction) else str(v)


def n_chunks(points: int | list, chunk_size: int) -> int:
    """The number of chunk jobs for a grid.

    Parameters
    ----------
    points : int or list
        The number of grid points, or a list of them.
    chunk_size : int
        Points per chunk.

    Returns
    -------
    int
        ``ceil(points / chunk_size)``.

    Examples
    --------
    >>> n_chunks(5, 2), n_chunks([{}, {}], 2)
    (3, 1)
    """
    size = points if isinstance(points, int) else len(points)
    return -(-size // chunk_size)


def chunk_plan(points: int, chunk_size: int | None) -> tuple[int, int]:
    """The chunk size in effect and the number of chunk jobs of one grid.

    At the default scale a sweep or a curve is one job (each job is a new process that pays
    about a second of start-up before it computes anything, more than a chunk's work); at
    ``sweep_scale: large`` (the cluster) or with an explicit ``--config sweep_chunk_size`` the
    configured ``chunk_size`` fans the grid out.

    Parameters
    ----------
    points : int
        The number of grid points (unfiltered) or curve values.
    chunk_size : int or None
        The configured chunk size, or None for one chunk of the whole grid.

    Returns
    -------
    tuple of int
        ``(chunk size, number of chunks)``; the chunks partition ``range(points)``.

    Examples
    --------
    >>> chunk_plan(500, None), chunk_plan(500, 250), chunk_plan(37, 40)
    ((500, 1), (250, 2), (40, 1))
    """
    size = chunk_size if chunk_size is not None else max(points, 1)
    return size, n_chunks(points, size)


def analyse_point(family: str, params: dict, compute: list, test_data: dict, max_L: int) -> dict:
    """The requested quantities at one parameter point (exact; from
    :func:`subdiv.analysis.mask_properties`, spectral products of length <= 3)."""
    from ..analysis import mask_properties
    from ..shape import keeps_sign

    mask = FAMILIES[family](**params)
    props = mask_properties(mask, max_L=max_L, spectral_length=3)
    row = {}
    for key, attribute in (
        ("sum_rules", "sum_rules"),
        ("bell_shaped", "bell_shaped"),
        ("factor_power", "factor_power"),
        ("upper_bound", "upper_k"),
        ("shape_order", "shape_order"),
        ("reproduction_degree", "reproduction_degree"),
    ):
        if key in compute:
            row["upper_k" if key == "upper_bound" else key] = getattr(props, attribute)
    if "smoothness" in compute:
        cert = props.certificate
        row["certified_k"], row["L"] = cert.certified_k, cert.L if cert.L is not None else ""
    for data_name in compute_keeps(compute):
        data = test_data[data_name]
        values = _test_values(data_name, tuple(data["values"]))
        row[f"keeps_{data_name}"] = keeps_sign(mask, values, data["order"], data.get("steps", 3))
    return row


@functools.lru_cache(maxsize=64)
def _test_values(name: str, values: tuple) -> list:
    return [parse_rational(v, what=f"test_data.{name}") for v in values]


def compute_keeps(compute: list) -> list[str]:
    """The names of the test data sets in the ``keeps: [...]`` entries of a ``compute`` list.

    Parameters
    ----------
    compute : list
        A sweep's ``compute`` list (names of :data:`COMPUTE_KEYS` and ``{keeps: [...]}`` entries).

    Returns
    -------
    list of str
        The test data names, in order.

    Examples
    --------
    >>> compute_keeps(["sum_rules", {"keeps": ["monotone", "convex"]}])
    ['monotone', 'convex']
    """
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
    cols += [
        c
        for c in ("upper_k", "shape_order", "reproduction_degree")
        if (c == "upper_k" and "upper_bound" in compute) or (c != "upper_k" and c in compute)
    ]
    cols += [f"keeps_{n}" for n in compute_keeps(compute)]
    return cols


def run_chunk(
    name: str, spec: dict, chunk: int, chunk_size: int, scale: int, test_data: dict, progress=None
) -> str:
    """The CSV text of one chunk of a sweep.

    The chunk's slice of the unfiltered grid is analysed point by point
    (:func:`analyse_point`) where the region filter passes; each row carries its grid index
    (column ``grid_index``), and :func:`aggregate` numbers the points.

    Parameters
    ----------
    name : str
        The sweep's name.
    spec : dict
        Its entry of ``config/sweeps.yaml`` (``compute``, ``max_L`` default 4, see also :class:`Grid`).
    chunk : int
        The chunk number.
    chunk_size : int
        Grid indices per chunk.
    scale : int
        The step divisor (see :class:`Grid`).
    test_data : dict
        The ``test_data`` of ``config/sweeps.yaml`` (name -> ``values``, ``order``, ``steps``).
    progress : callable, optional
        Called with a message every 100 grid points.

    Returns
    -------
    str
        CSV with header ``grid_index``, the axes, then the computed columns; booleans as
        ``true``/``false``.

    Raises
    ------
    SubdivError
        If the chunk is empty (past the end of the grid) or the grid is malformed.

    Examples
    --------
    >>> spec = {"family": "alshammari", "grid": {"psi0": {"values": ["0", "1/2"]}}, "compute": ["factor_power"]}
    >>> print(run_chunk("demo", spec, 0, 40, 1, {}), end="")
    grid_index,psi0,factor_power
    0,0,4
    1,1/2,4
    """
    grid = Grid(name, spec, scale)
    todo = grid.chunk_indices(chunk, chunk_size)
    if not todo:
        raise SubdivError(
            f"sweep {name}: chunk {chunk} is empty ({grid.size} grid points, chunk size {chunk_size})"
        )
    cols = _columns(spec)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["grid_index", *cols[1:]])
    compute, max_L = spec.get("compute", []), spec.get("max_L", 4)
    for i, index in enumerate(todo):
        params = grid.params(index)
        if grid.in_region(params):
            row = analyse_point(spec["family"], params, compute, test_data, max_L)
            row.update({k: params[k] for k in spec["grid"]})
            writer.writerow([index] + [format_cell(row[c], ("true", "false")) for c in cols[1:]])
        if progress and (i + 1) % 100 == 0:
            progress(f"{name} chunk {chunk}: {i + 1}/{len(todo)} grid points")
    return buf.getvalue()


def aggregate(chunk_texts: list[str], name: str = "") -> str:
    """Concatenate the chunk CSVs of a sweep in grid order, numbering the points 0, 1, ...

    Parameters
    ----------
    chunk_texts : list of str
        The outputs of :func:`run_chunk`, in any order.
    name : str, optional
        The sweep's name, for the error message.

    Returns
    -------
    str
        One CSV whose first column ``point`` is the id among the points that passed the region
        filter (replacing ``grid_index``).

    Raises
    ------
    SubdivError
        If the chunks' columns differ or no chunk has a point.

    Examples
    --------
    >>> print(aggregate(["grid_index,k\\n7,b\\n", "grid_index,k\\n3,a\\n"]), end="")
    point,k
    0,a
    1,b
    """
    merged = merge_csv_chunks(chunk_texts, "sweep chunks", first="grid_index")
    if merged.empty:
        where = f"config/sweeps.yaml: sweeps.{name}" if name else "sweep"
        raise SubdivError(f"{where}: the grid has no point (check ranges and region)")
    merged = merged.rename(columns={"grid_index": "point"})
    merged["point"] = [str(i) for i in range(len(merged))]
    return merged.to_csv(index=False, lineterminator="\n")


def plot_sweep(name: str, spec: dict, csv_text: str, figures: list) -> None:
    """Plot certified smoothness against the swept parameter, with the claimed ranges on top.

    One step line per ``plot.group`` value (and the spectral upper bound, dotted, when it was
    computed), or with ``plot.kind: scatter2d`` the points of two parameters coloured by the
    certified order; each of the sweep's ``claims`` is drawn as a red bar at its ``k``.

    Parameters
    ----------
    name : str
        The sweep's name (in the title).
    spec : dict
        Its entry of ``config/sweeps.yaml`` (``family``, ``grid``, ``plot``, ``claims``).
    csv_text : str
        The aggregated CSV (:func:`aggregate`).
    figures : list of str or Path
        The files to write (see :func:`subdiv.repro.common.save_all`).
    """
    from ..plotting import new_figure, tex_label
    from .common import FAMILY_TEX, save_all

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
        fig.colorbar(sc, ax=ax, label="certified $k$ of $C^k$")
        ax.set_xlabel(tex_label(x))
        ax.set_ylabel(tex_label(y))
    else:
        groups = sorted({r[group] for r in rows}, key=lambda g: Fraction(g)) if group else [None]
        for g in groups:
            sel = [r for r in rows if group is None or r[group] == g]
            xs = [float(Fraction(r[x])) for r in sel]
            suffix = f" ({tex_label(f'{group} = {g}')})" if group else ""
            ax.step(xs, [int(r["certified_k"]) for r in sel], where="mid", label=f"certified $C^k${suffix}")
            if "upper_k" in sel[0]:
                ax.step(
                    xs,
                    [int(r["upper_k"]) + 0.08 for r in sel],
                    where="mid",
                    linestyle=":",
                    label=f"not excluded up to $C^k${suffix}",
                )
        for claim in spec.get("claims", []):
            lo, hi = (float(parse_rational(v)) for v in claim["range"])
            ax.hlines(claim["k"] - 0.15, lo, hi, colors="red", linewidth=3, alpha=0.6)
            ax.text(lo, claim["k"] - 0.4, tex_label(claim["label"]), color="red", fontsize=6)
        ax.set_xlabel(tex_label(x))
        ax.set_ylabel("$k$")
        ax.legend(fontsize=6)
    ax.set_title(f"sweep {name}: {FAMILY_TEX.get(spec['family'], spec['family'])}")
    save_all(fig, figures)
