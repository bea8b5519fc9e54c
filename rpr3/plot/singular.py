"""Figures of the singular curve, its cusps and a loop of legs around one.

:func:`singular_map` draws the assembly-mode map of ``rpr3.plot.maps``
with the singular curve of :mod:`rpr3.singular.curve` on top (the colour
boundaries must lie on it), the cusps of :mod:`rpr3.singular.cusps` and,
optionally, a loop of :mod:`rpr3.singular.track`.  :func:`loop_roots_figure`
draws the orientations of the real postures along the loop, the carried ones
joined.  Save them with ``rpr3.plot.style.save_svg``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ..core.geometry import Geometry
from ..singular.curve import singular_curve
from ..singular.cusps import Cusp
from ..singular.track import Track
from .maps import assembly_mode_map

__all__ = ["singular_map", "loop_roots_figure"]


def singular_map(
    geometry: Geometry,
    sa: float,
    sb_range: tuple[float, float],
    sc_range: tuple[float, float],
    n: int,
    found: Sequence[Cusp] = (),
    loop: Track | None = None,
    curve_samples: int = 400,
) -> Figure:
    """The mode map with the singular curve (black dots), the cusps (red stars) and a loop (white line).

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> fig = singular_map(PAPER_GEOMETRY, 2, (1.0, 8.0), (1.0, 8.0), 3, curve_samples=4)
    >>> len(fig.axes[0].lines) >= 1
    True
    """
    fig = assembly_mode_map(geometry, float(sa), sb_range, sc_range, n)
    ax = fig.axes[0]
    curve = singular_curve(sa, geometry)
    lo, hi = sb_range
    xs = [f"{lo + (hi - lo) * (k + 0.5) / curve_samples:.6f}" for k in range(curve_samples)]
    pts = [(b, c) for b, c in curve.samples(xs) if sc_range[0] <= c <= sc_range[1]]
    ax.plot(
        [p[0] for p in pts],
        [p[1] for p in pts],
        linestyle="none",
        marker=".",
        markersize=1.2,
        color="black",
        label="singular curve",
    )
    if found:
        ax.plot(
            [c.sb for c in found],
            [c.sc for c in found],
            linestyle="none",
            marker="*",
            markersize=9,
            color="red",
            markeredgecolor="white",
            markeredgewidth=0.5,
            label="cusps",
        )
    if loop is not None:
        b = [float(p[0]) for p in loop.legs] + [float(loop.legs[0][0])]
        c = [float(p[1]) for p in loop.legs] + [float(loop.legs[0][1])]
        ax.plot(b, c, color="white", linewidth=1.2, label="loop")
    ax.set_xlim(*sb_range)
    ax.set_ylim(*sc_range)
    return fig


def loop_roots_figure(loop: Track) -> Figure:
    """The real roots ``t = cisbar(alpha)`` on the unit circle at each sample of the loop.

    Left: ``alpha`` against the sample index, every real posture a dot and
    each carried posture's path a line (the one changing mode in red).  Right:
    the same roots on the unit circle, coloured by sample.

    Examples
    --------
    >>> from rpr3.singular.track import Track
    >>> fig = loop_roots_figure(Track(3.0, [(1, 1), (1, 2)], [[10.0], [12.0]], [[0, 0, 0]]))
    >>> len(fig.axes)
    2
    """
    fig = Figure(figsize=(7.2, 3.2))
    left, right = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    n = len(loop.legs)
    for k, alphas in enumerate(loop.alphas):
        left.plot([k] * len(alphas), alphas, linestyle="none", marker=".", color="0.6", markersize=3)
    for path in loop.paths:
        if path is None:
            continue
        ys = [loop.alphas[k % n][i] for k, i in enumerate(path)]
        changed = path[0] != path[-1]
        left.plot(range(len(path)), ys, color="red" if changed else "black", linewidth=1.0)
    left.set_xlabel("sample along the loop")
    left.set_ylabel(r"$\alpha$ (degrees)")
    theta = np.linspace(0.0, 2 * math.pi, 361)
    right.plot(np.cos(theta), np.sin(theta), color="0.7", linewidth=0.8)
    colours = [(k / max(n - 1, 1), 0.2, 1 - k / max(n - 1, 1)) for k in range(n)]
    for k, alphas in enumerate(loop.alphas):
        right.plot(
            [math.cos(-math.radians(a)) for a in alphas],
            [math.sin(-math.radians(a)) for a in alphas],
            linestyle="none",
            marker="o",
            markersize=2.5,
            color=colours[k],
        )
    right.set_aspect("equal")
    right.set_xlim(-1.15, 1.15)
    right.set_ylim(-1.15, 1.15)
    right.set_title(r"roots $t = \overline{\mathrm{cis}}\,\alpha$ (blue: start, red: end)", fontsize=8)
    right.set_xticks([])
    right.set_yticks([])
    fig.tight_layout()
    return fig
