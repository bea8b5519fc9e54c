"""Figures of sweeps (:mod:`rpr3.numeric.sweep`): a feature over the plane of a two-parameter family."""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from itertools import pairwise

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure

from ..numeric.features import FEATURES
from ..numeric.table import SweepTable

__all__ = ["table_figure"]


def _edges(values: np.ndarray) -> tuple[float, float]:
    """The outer edges of cells centred on equally spaced ``values``."""
    half = (values[-1] - values[0]) / (2 * (len(values) - 1)) if len(values) > 1 else 0.5
    return float(values[0] - half), float(values[-1] + half)


def _plane_figure(
    values: np.ndarray,
    xs: np.ndarray,
    ys: np.ndarray,
    *,
    label: str,
    xlabel: str,
    ylabel: str,
    discrete: bool = False,
    mark: tuple[float, float] | None = None,
    size: tuple[float, float] = (4.8, 3.8),
    fontsize: float | None = None,
) -> Figure:
    fig = Figure(figsize=size)
    ax = fig.add_subplot(1, 1, 1)
    kw: dict = {"cmap": "viridis"}
    ticks = None
    if discrete:
        # integer counts: one flat colour per value that occurs, the colour bar labelled by the values
        levels = sorted({int(v) for v in values[np.isfinite(values)]}) or [0]
        lo, hi = levels[0], levels[-1]
        cmap = ListedColormap([_viridis((k - lo) / max(1, hi - lo)) for k in levels]).with_extremes(bad="white")
        edges = [lo - 0.5, *((a + b) / 2 for a, b in pairwise(levels)), hi + 0.5]
        kw = {"cmap": cmap, "norm": BoundaryNorm(edges, cmap.N)}
        ticks = levels if len(levels) <= 12 else None
    image = ax.imshow(
        values,
        origin="lower",
        aspect="auto",
        interpolation="nearest",
        extent=(*_edges(xs), *_edges(ys)),
        **kw,
    )
    bar = fig.colorbar(image, ax=ax, ticks=ticks)
    bar.set_label(label, fontsize=fontsize)
    if mark is not None:
        ax.plot(*mark, marker="*", markersize=14, color="white", markeredgecolor="black", linestyle="none")
    ax.set_xlabel(xlabel, fontsize=fontsize)
    ax.set_ylabel(ylabel, fontsize=fontsize)
    if fontsize is not None:
        # a phone shows a figure at about a third of its size: text no smaller than the page's
        bar.ax.tick_params(labelsize=fontsize)
        ax.tick_params(labelsize=fontsize)
    fig.tight_layout()
    return fig


def _viridis(x: float) -> tuple[float, float, float, float]:
    from matplotlib import colormaps

    return colormaps["viridis"](x)


def table_figure(
    table: SweepTable,
    column: str | None = None,
    *,
    label: str | None = None,
    axis_labels: Sequence[str] | None = None,
    mark: tuple[object, object] | None = None,
    size: tuple[float, float] = (4.8, 3.8),
    fontsize: float = 12,
) -> Figure:
    """``column`` of a two-parameter sweep over its parameter plane (first parameter across).

    ``column`` defaults to ``share_6`` if present, else the first numeric
    feature column; integer columns get one colour per value, nulls (an
    undecided proof) are left white.  ``mark`` puts a star at a parameter
    point (the base design, say).

    Examples
    --------
    >>> from rpr3.numeric.family import platform_c_family
    >>> from rpr3.numeric.sweep import LegGrid, SweepSpec, sweep
    >>> spec = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 2), LegGrid(15, (14, 18), (15, 19), 3))
    >>> fig = table_figure(sweep(spec), "max_modes")
    >>> fig.axes[0].images[0].get_array().shape
    (2, 2)
    """
    types = {name: kind for f in table.description["features"] for name, kind in FEATURES[f].columns.items()}
    if column is None:
        column = "share_6" if "share_6" in types else next(n for n, k in types.items() if k in ("int", "float"))
    names = list(table.description["family"]["parameters"])
    xs, ys = (table.axis(n) for n in names)
    point = None if mark is None else (float(Fraction(str(mark[0]))), float(Fraction(str(mark[1]))))
    return _plane_figure(
        table.grid(column),
        xs,
        ys,
        label=label or column.replace("_", " "),
        xlabel=(axis_labels or names)[0],
        ylabel=(axis_labels or names)[1],
        discrete=types.get(column) == "int",
        mark=point,
        size=size,
        fontsize=fontsize,
    )
