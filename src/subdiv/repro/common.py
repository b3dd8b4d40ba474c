"""Helpers shared by the two reproductions.

- :func:`fractions_of` -- config numbers (text, ints) to exact Fractions, with key names in errors.
- :func:`polygon_of` -- an ``(n, 2)`` object array of Fractions from config.
- :func:`polygon_spec` -- ``(polygon, closed)`` of a figure config.
- :func:`limit_curve` -- exact limit points of an open or closed polygon at a level, as floats.
- :func:`distance_to_polygon` -- max and mean Euclidean distance from curve points to a polygon.
- :func:`plot_polygon` -- control polygon (red thin line) and control points (red circles).
- :func:`apply_zoom` -- the zoom window of a figure config.
- :func:`save_all` -- save one figure to every requested output (PDF and PNG).
- :data:`GAMMA_STYLES` -- the line styles of Pitolli's captions.
- :data:`FAMILY_TEX` -- the mask families of sweeps and regularity curves in mathtext (figure titles).
- :func:`properties_rows`, :func:`table_properties`, :data:`PROPERTY_COLUMNS` -- the properties
  table of every mask a paper uses (``table_properties`` of both papers), from
  :func:`subdiv.analysis.mask_properties`.
"""

from __future__ import annotations

from fractions import Fraction
from typing import TYPE_CHECKING

import numpy as np

from ..errors import SubdivError
from ..limit import limit_values
from ..plotting import save_figure
from ..rational import parse_rational
from ..refine import Sequence

if TYPE_CHECKING:
    from .artifacts import Job

__all__ = [
    "fractions_of",
    "polygon_of",
    "polygon_spec",
    "limit_curve",
    "distance_to_polygon",
    "plot_polygon",
    "save_all",
    "apply_zoom",
    "GAMMA_STYLES",
    "PROPERTY_COLUMNS",
    "properties_rows",
    "table_properties",
]

GAMMA_STYLES = {
    "3/4": {"color": "tab:blue", "linestyle": "--"},
    "1/2": {"color": "c", "linestyle": "-."},
    "1/4": {"color": "black", "linestyle": "-"},
}


def fractions_of(values: list, what: str) -> list[Fraction]:
    """Exact rationals from a config list, with the key path in errors.

    Parameters
    ----------
    values : list
        Exact numbers as text (``"1/3"``) or ints.
    what : str
        The config key, named in errors (``what[i]`` for an entry).

    Returns
    -------
    list of Fraction
        The values, in order.

    Raises
    ------
    SubdivError
        If ``values`` is not a non-empty list or an entry is not an exact number.

    Examples
    --------
    >>> fractions_of(["1/3", 2], "gammas")
    [Fraction(1, 3), Fraction(2, 1)]
    """
    if not isinstance(values, list) or not values:
        raise SubdivError(f"{what}: {values!r}: must be a non-empty list of exact numbers")
    return [
        parse_rational(v if not isinstance(v, float) else v, what=f"{what}[{i}]")
        for i, v in enumerate(values)
    ]


def polygon_of(points: list, what: str) -> np.ndarray:
    """A control polygon from config: a list of ``[x, y]`` exact points.

    Parameters
    ----------
    points : list of list
        At least two ``[x, y]`` points, coordinates as exact text or ints.
    what : str
        The config key, named in errors.

    Returns
    -------
    numpy.ndarray
        ``(n, 2)`` object array of Fractions.

    Raises
    ------
    SubdivError
        If there are fewer than two points, a point is not a pair, or a coordinate is not exact.

    Examples
    --------
    >>> polygon_of([[0, 0], ["1/2", 1]], "polygon")[1].tolist()
    [Fraction(1, 2), Fraction(1, 1)]
    """
    if not isinstance(points, list) or len(points) < 2:
        raise SubdivError(f"{what}: {points!r}: needs a list of at least 2 [x, y] points")
    arr = np.empty((len(points), 2), dtype=object)
    for i, pt in enumerate(points):
        if not isinstance(pt, list) or len(pt) != 2:
            raise SubdivError(f"{what}[{i}]: {pt!r}: each point must be [x, y]")
        arr[i, 0], arr[i, 1] = (parse_rational(v, what=f"{what}[{i}]") for v in pt)
    return arr


def polygon_spec(spec: dict) -> tuple[np.ndarray, bool]:
    """The control polygon of a figure config and whether it is closed.

    Parameters
    ----------
    spec : dict
        A figure's config section: ``polygon`` (exact points, see :func:`polygon_of`) and
        optional ``closed`` (default False).

    Returns
    -------
    tuple of (numpy.ndarray, bool)
        ``(polygon, closed)``.
    """
    return polygon_of(spec["polygon"], "polygon"), bool(spec.get("closed", False))


def limit_curve(
    mask, polygon: np.ndarray, level: int, closed: bool = False, *, max_points: int | None = None
) -> np.ndarray:
    """Exact limit points of an open or closed control polygon, returned as floats.

    Parameters
    ----------
    mask : Mask
        The subdivision mask.
    polygon : numpy.ndarray
        ``(n, 2)`` object array of exact control points.
    level : int
        The limit is evaluated at the level-``level`` parameters (:func:`subdiv.limit.limit_values`).
    closed : bool, optional
        Periodic boundary (and the first point repeated at the end) if True; else only the
        points the open polygon determines.
    max_points : int, optional
        Refuse (:class:`~subdiv.errors.ResourceError`) a refinement producing more values
        (``config.yaml: memory.max_points``; default :data:`subdiv.refine.DEFAULT_MAX_POINTS`).

    Returns
    -------
    numpy.ndarray
        ``(k, 2)`` float64 array of curve points.
    """
    seq = Sequence(polygon, 0)
    out = limit_values(
        mask, seq, level, boundary="periodic" if closed else "determined", max_points=max_points
    )
    pts = np.array([[float(v) for v in row] for row in out.values])
    if closed:
        pts = np.vstack([pts, pts[:1]])
    return pts


def distance_to_polygon(curve: np.ndarray, polygon: np.ndarray, closed: bool = False) -> tuple[float, float]:
    """Maximum and mean, over curve points, of the Euclidean distance to a polygon's edges.

    Parameters
    ----------
    curve : numpy.ndarray
        ``(k, 2)`` float array of points.
    polygon : numpy.ndarray
        ``(n, 2)`` array of vertices (any numbers ``float`` accepts).
    closed : bool, optional
        Include the edge from the last vertex back to the first.

    Returns
    -------
    tuple of (float, float)
        ``(max, mean)`` distance.

    Examples
    --------
    >>> distance_to_polygon(np.array([[0.5, 1.0], [0.0, 0.0]]), np.array([[0, 0], [1, 0]]))
    (1.0, 0.5)
    """
    poly = np.asarray(polygon, dtype=float)
    if closed:
        poly = np.vstack([poly, poly[:1]])
    a, b = poly[:-1], poly[1:]
    ab = b - a
    t = ((curve[:, None, :] - a[None]) * ab[None]).sum(-1) / np.maximum((ab**2).sum(-1), 1e-300)[None]
    t = np.clip(t, 0, 1)
    nearest = a[None] + t[..., None] * ab[None]
    d = np.sqrt(((curve[:, None, :] - nearest) ** 2).sum(-1)).min(axis=1)
    return float(d.max()), float(d.mean())


#: the mask families of the sweeps and regularity curves in the papers' notation (figure titles)
FAMILY_TEX = {
    "a_gamma_n": r"$a_{\gamma,N}$",
    "alshammari": r"$R_A$ ($\psi_0$)",
    "four_point_ternary": r"the ternary 4-point scheme ($\mu$)",
    "pitolli_abc": r"$a(\gamma, \zeta, \eta)$",
}


def plot_polygon(ax, polygon, closed: bool = False, label: str = "control polygon") -> None:
    """Draw a control polygon as the papers do: a thin red line and red open circles.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw on.
    polygon : array_like
        ``(n, 2)`` vertices.
    closed : bool, optional
        Draw the closing edge too.
    label : str, optional
        Legend label of the line; default ``"control polygon"``.
    """
    poly = np.asarray(polygon, dtype=float)
    line = np.vstack([poly, poly[:1]]) if closed else poly
    ax.plot(line[:, 0], line[:, 1], color="red", linewidth=0.6, label=label)
    ax.plot(poly[:, 0], poly[:, 1], "o", color="red", markersize=3.5, markerfacecolor="none")


def apply_zoom(ax, zoom: dict) -> None:
    """Limit an axes to the zoom window of a figure config.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    zoom : dict
        ``{"x": [lo, hi], "y": [lo, hi]}``, bounds as exact text or numbers.
    """
    (x0, x1), (y0, y1) = zoom["x"], zoom["y"]
    ax.set_xlim(float(Fraction(str(x0))), float(Fraction(str(x1))))
    ax.set_ylim(float(Fraction(str(y0))), float(Fraction(str(y1))))


def save_all(fig, outputs) -> None:
    """Save one figure to every requested output, closing it after the last.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    outputs : iterable of str or Path
        The files (PDF, PNG, ...; the format follows the suffix, see :func:`subdiv.plotting.save_figure`).
    """
    outputs = list(outputs)
    for i, path in enumerate(outputs):
        save_figure(fig, path, close=i == len(outputs) - 1)


PROPERTY_COLUMNS = [
    "mask",
    "source",
    "arity",
    "support",
    "sum rules",
    "symmetric",
    "bell-shaped",
    "interpolatory",
    "factor power",
    "certified $C^k$",
    "$L$",
    "not $C^{k+1}$ proof",
    "upper $k$",
    "shape-preservation order",
    "generation degree",
    "reproduction degree",
]


def properties_rows(names: list[str], masks: dict, sources: dict, max_L: int) -> list[list]:
    """One row of :data:`PROPERTY_COLUMNS` per mask (from :func:`subdiv.analysis.mask_properties`,
    spectral products of length <= 4); the source as ``config/masks.yaml`` writes it (TeX) and the upper
    bound's reason (the checker's :func:`~subdiv.repro.checks_smoothness._upper_reason`, rebuilt
    from the structured bound: the core's reason stays plain text for the CLI) as TeX."""
    from ..analysis import mask_properties
    from .checks_smoothness import _upper_reason

    rows = []
    for name in names:
        mask = masks[name]
        props = mask_properties(mask, max_L=max_L, spectral_length=4)
        cert, bound = props.certificate, props.upper_bound
        rows.append(
            [
                name,
                sources.get(name, ""),
                mask.arity,
                f"[{mask.support[0]}, {mask.support[1]}]",
                props.sum_rules,
                props.symmetric,
                props.bell_shaped,
                props.interpolatory,
                props.factor_power,
                cert.certified_k,
                cert.L if cert.L is not None else "",
                _upper_reason(bound, mask.arity) if bound is not None else "sum rules fail",
                props.upper_k,
                props.shape_order,
                props.generation_degree,
                props.reproduction_degree,
            ]
        )
    return rows


def table_properties(job: Job) -> None:
    """The properties table of every mask a paper uses (both papers: ``table_properties``)."""
    from .io import write_table

    write_table(
        job.stem,
        PROPERTY_COLUMNS,
        properties_rows(job.spec["masks"], job.masks, job.sources, job.max_L),
        "Properties of every mask (computed exactly; 'upper k' from necessary conditions)",
    )
