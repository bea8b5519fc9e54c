"""Figs. 1 and 2: the unit circle, with a point and its inverse, or with roots.

- :func:`power_of_a_point_figure`: Fig. 1, inversion of ``Z`` in the unit circle;
- :func:`unit_circle_roots_figure`: Fig. 2, roots of the eliminants against the
  unit circle.

Artists that tests or callers may want to find carry labels starting with
``'_'`` (hidden from legends), e.g. ``"_point:Z'"``; each builder's docstring
lists them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from ..algebra.inversion import invert_unit
from ..errors import InputError
from .labels import point_label
from .style import INK, LABEL_FONTSIZE, as_points, paper_styled

__all__ = ["ROOT_STYLES", "CIRCLE_SCALE_IN", "power_of_a_point_figure", "unit_circle_roots_figure"]

#: Marker styles of successive root sets; black circles, then gray squares
#: (Fig. 2), then further shapes for more sets.  The squares are hollow and a
#: little larger, and earlier sets are drawn on top, so that roots of two sets
#: that nearly coincide (example 1's 0.944 +- 0.329i, example 2's
#: 0.953 +- 0.302i) both stay visible.
ROOT_STYLES: tuple[dict[str, Any], ...] = (
    {"marker": "o", "color": "black", "markeredgecolor": "black"},
    {
        "marker": "s",
        "color": "gray",
        "markerfacecolor": "none",
        "markeredgecolor": "gray",
        "markersize": 7.0,
        "markeredgewidth": 1.2,
    },
    {"marker": "^", "color": "white", "markeredgecolor": "black"},
    {"marker": "D", "color": "#666666", "markeredgecolor": "#666666"},
    {"marker": "v", "color": "white", "markeredgecolor": "gray"},
    {"marker": "P", "color": "black", "markeredgecolor": "black"},
)
ROOT_MARKERSIZE = 5.0

#: Inches per world unit; the paper draws Figs. 1-2 at 2 cm per unit.
CIRCLE_SCALE_IN = 0.75


def _show_window(fig: Figure, ax: Axes, xs: tuple[float, float], ys: tuple[float, float]) -> None:
    """Show exactly ``xs`` by ``ys``, equal aspect, no axes, at :data:`CIRCLE_SCALE_IN` inches per unit."""
    ax.set_xlim(*xs)
    ax.set_ylim(*ys)
    ax.set_aspect("equal")
    ax.set_axis_off()
    fig.set_size_inches((xs[1] - xs[0]) * CIRCLE_SCALE_IN, (ys[1] - ys[0]) * CIRCLE_SCALE_IN)


# --- Fig. 1 ----------------------------------------------------------------------


@paper_styled
def power_of_a_point_figure(z: float = 0.5) -> Figure:
    """Fig. 1: a point ``Z`` on the real axis and its inverse ``Z'`` in the unit circle.

    Draws the real axis (from -1.2 to 2.2, longer if ``Z`` or ``Z'`` lies
    outside), the unit circle ``omega`` centred at ``C = 0``, and the points
    ``C``, ``Z = z``, ``Z' = invert_unit(z) = 1/z``, ``X = -1``, ``Y = 1``,
    each labelled below left as in the paper.

    Parameters
    ----------
    z : float
        Real, finite and non-zero (the centre has no inverse).

    Returns
    -------
    matplotlib.figure.Figure
        At ``CIRCLE_SCALE_IN`` inches per unit.  The dots are
        :class:`~matplotlib.lines.Line2D` labelled ``'_point:C'``,
        ``'_point:Z'``, ``"_point:Z'"``, ``'_point:X'`` and ``'_point:Y'``.

    Raises
    ------
    InputError
        If ``z`` is zero, not finite or not real.

    Examples
    --------
    >>> fig = power_of_a_point_figure(0.25)
    >>> [float(ln.get_xdata()[0]) for ln in fig.axes[0].lines if ln.get_label() == "_point:Z'"]
    [4.0]
    """
    zc = complex(z)
    if zc.imag != 0 or not math.isfinite(zc.real):
        raise InputError(f"z must be a finite real number (the figure shows the real axis), got {z!r}")
    if zc == 0:
        raise InputError("z must be non-zero: the centre C of the circle has no inverse")
    z_inv = complex(invert_unit(zc))
    points = {"C": 0j, "Z": zc, "Z'": z_inv, "X": -1 + 0j, "Y": 1 + 0j}

    x_lo = min(-1.2, zc.real - 0.2, z_inv.real - 0.2)
    x_hi = max(2.2, zc.real + 0.2, z_inv.real + 0.2)
    fig = Figure()
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.plot([x_lo, x_hi], [0, 0], color=INK, label="_real axis")
    ax.add_patch(Circle((0, 0), 1.0, fill=False, edgecolor=INK, label="_omega"))
    below_left = complex(-1, -1) / abs(complex(-1, -1))
    for name, p in points.items():
        ax.plot(
            [p.real],
            [p.imag],
            linestyle="none",
            marker="o",
            markersize=3.0,
            color=INK,
            label=f"_point:{name}",
            zorder=3,
        )
        point_label(ax, f"${name}$", p, below_left)
    # omega sits just outside the circle at its upper left, as "above left=40pt".
    upper_left = complex(-1, 1) / abs(complex(-1, 1))
    point_label(ax, r"$\omega$", upper_left, upper_left)

    _show_window(fig, ax, (x_lo - 0.25, x_hi + 0.05), (-1.08, 1.25))
    return fig


# --- Fig. 2 ----------------------------------------------------------------------


@paper_styled
def unit_circle_roots_figure(root_sets: Mapping[str, Sequence[complex]]) -> Figure:
    """Fig. 2: roots of the eliminants plotted against the unit circle ``S``.

    Draws the axes ``Re`` and ``Im`` as arrows, the unit circle labelled
    ``S`` (blackboard bold), ticks at ``-1``, ``1``, ``-i`` and ``i``, each
    root set with its own marker (black circles, gray squares, then
    ``ROOT_STYLES``), and a boxed legend of the set names.  The limits
    grow to hold every root; the legend sits right of the circle, above the
    real axis, raised above any root that would fall under it.

    Parameters
    ----------
    root_sets : mapping of str to sequence of complex
        Legend label (e.g. ``"Example 1"``) to roots, in drawing order.

    Returns
    -------
    matplotlib.figure.Figure
        At ``CIRCLE_SCALE_IN`` inches per unit.  Each set is one
        :class:`~matplotlib.lines.Line2D` (no line, one marker per root)
        labelled with its key.

    Raises
    ------
    InputError
        If there are more sets than marker styles or a root is not finite.

    Examples
    --------
    >>> fig = unit_circle_roots_figure({"Example 1": [0.549, 1.822, 0.944 - 0.329j, 0.944 + 0.329j]})
    >>> [(ln.get_label(), len(ln.get_xdata())) for ln in fig.axes[0].lines if ln.get_label()[0] != "_"]
    [('Example 1', 4)]
    """
    if len(root_sets) > len(ROOT_STYLES):
        raise InputError(f"at most {len(ROOT_STYLES)} root sets can be told apart, got {len(root_sets)}")
    sets = {str(k): np.asarray(as_points(v, f"roots of {k!r}"), dtype=complex) for k, v in root_sets.items()}
    every = np.concatenate([np.zeros(1, complex), *sets.values()])

    # The paper's arrows run from -1.2 to 2.1 and from -1.2 to 1.4.
    re0 = min(-1.2, every.real.min() - 0.25)
    re1 = max(2.1, every.real.max() + 0.3)
    im0 = min(-1.2, every.imag.min() - 0.25)
    im1 = max(1.4, every.imag.max() + 0.3)

    fig = Figure()
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    arrow = {"arrowstyle": "->", "color": INK, "linewidth": 0.8, "shrinkA": 0, "shrinkB": 0}
    ax.annotate("", xy=(re1, 0), xytext=(re0, 0), arrowprops=arrow)
    ax.annotate("", xy=(0, im1), xytext=(0, im0), arrowprops=arrow)
    point_label(ax, r"$\mathrm{Re}$", complex(re1, 0), 1 + 0j)
    point_label(ax, r"$\mathrm{Im}$", complex(0, im1), 1j)
    ax.add_patch(Circle((0, 0), 1.0, fill=False, edgecolor=INK, label="_S"))
    upper_left = complex(-1, 1) / abs(complex(-1, 1))
    point_label(ax, r"$\mathbb{S}$", upper_left, upper_left)

    # Ticks 4 pt long in total, like TikZ's (x,2pt) -- (x,-2pt).
    ax.plot([-1, 1], [0, 0], linestyle="none", marker="|", markersize=4, color=INK, label="_ticks:Re")
    ax.plot([0, 0], [-1, 1], linestyle="none", marker="_", markersize=4, color=INK, label="_ticks:Im")
    for x, text in ((-1, "\u22121"), (1, "1")):
        ax.annotate(
            text, xy=(x, 0), xytext=(1, -2), textcoords="offset points", ha="left", va="top", fontsize=LABEL_FONTSIZE
        )
    for y, text in ((-1, r"$-\mathrm{i}$"), (1, r"$\mathrm{i}$")):
        ax.annotate(
            text, xy=(0, y), xytext=(-2, -1), textcoords="offset points", ha="right", va="top", fontsize=LABEL_FONTSIZE
        )

    handles = []
    for k, (style, (name, roots)) in enumerate(zip(ROOT_STYLES, sets.items())):
        (line,) = ax.plot(
            roots.real,
            roots.imag,
            linestyle="none",
            label=name,
            zorder=4 + len(sets) - k,
            **{"markersize": ROOT_MARKERSIZE, **style},
        )
        handles.append(line)

    x_hi, y_hi = re1 + 0.4, im1 + 0.25  # room for the Re and Im labels
    if handles:
        legend = ax.legend(
            handles=handles,
            loc="lower left",
            bbox_transform=ax.transData,
            bbox_to_anchor=(0, 0),
            frameon=True,
            fancybox=False,
            framealpha=1.0,
            edgecolor=INK,
            borderaxespad=0.0,
            handletextpad=0.4,
            borderpad=0.6,
            handlelength=1.0,
            numpoints=1,
            fontsize=LABEL_FONTSIZE,
        )
        legend.get_frame().set_linewidth(1.2)  # TikZ "thick"
        fig.draw_without_rendering()
        box = legend.get_window_extent()
        w = box.width / fig.dpi / CIRCLE_SCALE_IN
        h = box.height / fig.dpi / CIRCLE_SCALE_IN
        # The paper's box spans (1.4, 1) to (2.8, 1.7): right of the circle and
        # its "1", above the real axis.  Raise it over roots that would be under it.
        lx, pad = 1.4, 0.15
        under = every[(every.real > lx - pad) & (every.real < lx + w + pad)]
        ly = max([1.0] + [float(v) + pad for v in under.imag])
        legend.set_bbox_to_anchor((lx, ly), transform=ax.transData)
        x_hi, y_hi = max(x_hi, lx + w + 0.1), max(y_hi, ly + h + 0.1)

    _show_window(fig, ax, (re0 - 0.1, x_hi), (im0 - 0.1, y_hi))
    return fig
