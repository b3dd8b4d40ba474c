"""Deterministic matplotlib output.

- :func:`new_figure` -- a figure with the project style (Agg backend, fixed fonts and size).
- :func:`save_figure` -- write PDF/PNG with fixed metadata (no dates, no version strings), so
  that the same data gives byte-identical files.
- :func:`plot_basic_limit_function` -- ``phi_a`` (or a derivative) of one mask, from exact
  limit values.
"""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["new_figure", "save_figure", "plot_basic_limit_function", "STYLE"]

STYLE = {
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "lines.linewidth": 1.2,
    "svg.hashsalt": "ternary-repro",
    "pdf.fonttype": 42,
    "path.simplify": False,
}


def new_figure(ncols: int = 1, nrows: int = 1, *, width: float = 6.4, height: float = 3.6, **kwargs):
    """``plt.subplots`` under the project style; returns ``(fig, axes)``."""
    with plt.rc_context(STYLE):
        return plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False, **kwargs)


def save_figure(fig, path, *, close: bool = True) -> Path:
    """Save ``fig`` to ``path`` (format from the suffix) with deterministic metadata.

    Written to a temporary name and renamed, so an interrupted run leaves no half file.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    metadata = {"pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
                "png": {"Software": None}, "svg": {"Date": None, "Creator": None}}.get(suffix[1:], None)
    if metadata is None:
        raise ValueError(f"unsupported figure format {suffix!r}: use .png, .pdf or .svg")
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}{suffix}")
    path.parent.mkdir(parents=True, exist_ok=True)
    with plt.rc_context(STYLE):
        fig.savefig(tmp, metadata=metadata)
    os.replace(tmp, path)
    if close:
        plt.close(fig)
    return path


def plot_basic_limit_function(mask, output, *, level: int = 5, derivative: int = 0) -> Path:
    """Plot ``phi_a`` (``derivative=0``) or ``phi_a^(l)`` at the level-``level`` points."""
    from .limit import basic_limit_function, limit_derivative
    from .refine import Sequence

    if derivative:
        seq = limit_derivative(mask, Sequence.from_values([1]), derivative, level, boundary="full")
    else:
        seq = basic_limit_function(mask, level)
    xs = [float(x) for x in seq.points(level, mask.arity)]
    ys = [float(v) for v in seq.values]
    fig, axes = new_figure()
    ax = axes[0][0]
    ax.plot(xs, ys, color="black")
    label = "phi" if not derivative else f"phi^({derivative})"
    ax.set_title(f"{label} of mask ({', '.join(mask.coefficient_strings()[:6])}{', ...' if len(mask) > 6 else ''})")
    ax.set_xlabel("x")
    return save_figure(fig, output)
