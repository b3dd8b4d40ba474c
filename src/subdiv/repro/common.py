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
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..errors import SubdivError
from ..limit import limit_values
from ..plotting import save_figure
from ..rational import parse_rational
from ..refine import Sequence

__all__ = ["fractions_of", "polygon_of", "polygon_spec", "limit_curve", "distance_to_polygon", "plot_polygon", "save_all", "apply_zoom",
           "GAMMA_STYLES"]

GAMMA_STYLES = {
    "3/4": {"color": "tab:blue", "linestyle": "--"},
    "1/2": {"color": "c", "linestyle": "-."},
    "1/4": {"color": "black", "linestyle": "-"},
}


def fractions_of(values, what: str) -> list[Fraction]:
    """Exact rationals from a config list."""
    if not isinstance(values, list) or not values:
        raise SubdivError(f"{what}: {values!r}: must be a non-empty list of exact numbers")
    return [parse_rational(v if not isinstance(v, float) else v, what=f"{what}[{i}]") for i, v in enumerate(values)]


def polygon_of(points, what: str) -> np.ndarray:
    """``(n, 2)`` object array of Fractions."""
    if not isinstance(points, list) or len(points) < 2:
        raise SubdivError(f"{what}: {points!r}: needs a list of at least 2 [x, y] points")
    arr = np.empty((len(points), 2), dtype=object)
    for i, pt in enumerate(points):
        if not isinstance(pt, list) or len(pt) != 2:
            raise SubdivError(f"{what}[{i}]: {pt!r}: each point must be [x, y]")
        arr[i, 0], arr[i, 1] = (parse_rational(v, what=f"{what}[{i}]") for v in pt)
    return arr


def polygon_spec(spec: dict) -> tuple[np.ndarray, bool]:
    """``(polygon, closed)`` of a figure config (``polygon``: exact points; ``closed``: bool)."""
    return polygon_of(spec["polygon"], "polygon"), bool(spec.get("closed", False))


def limit_curve(mask, polygon: np.ndarray, level: int, closed: bool = False) -> np.ndarray:
    """Exact limit points of the polygon at the level-``level`` parameters, returned as float64."""
    seq = Sequence(polygon, 0)
    out = limit_values(mask, seq, level, boundary="periodic" if closed else "determined")
    pts = np.array([[float(v) for v in row] for row in out.values])
    if closed:
        pts = np.vstack([pts, pts[:1]])
    return pts


def distance_to_polygon(curve: np.ndarray, polygon: np.ndarray, closed: bool = False) -> tuple[float, float]:
    """``(max, mean)`` over curve points of the distance to the polygon's edges."""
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


def plot_polygon(ax, polygon, closed: bool = False, label: str = "control polygon") -> None:
    """Red thin polygon and red circles (the papers' convention)."""
    poly = np.asarray(polygon, dtype=float)
    line = np.vstack([poly, poly[:1]]) if closed else poly
    ax.plot(line[:, 0], line[:, 1], color="red", linewidth=0.6, label=label)
    ax.plot(poly[:, 0], poly[:, 1], "o", color="red", markersize=3.5, markerfacecolor="none")


def apply_zoom(ax, zoom: dict) -> None:
    """Limit an axis to ``zoom = {"x": [lo, hi], "y": [lo, hi]}`` (exact text or numbers)."""
    (x0, x1), (y0, y1) = zoom["x"], zoom["y"]
    ax.set_xlim(float(Fraction(str(x0))), float(Fraction(str(x1))))
    ax.set_ylim(float(Fraction(str(y0))), float(Fraction(str(y1))))


def save_all(fig, outputs) -> None:
    """Save ``fig`` to every path (PDF, PNG); closes it after the last."""
    outputs = list(outputs)
    for i, path in enumerate(outputs):
        save_figure(fig, path, close=i == len(outputs) - 1)
