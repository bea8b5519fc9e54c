"""The machine itself: one posture of a 3-RPR with every symbol the book uses.

:func:`manipulator_figure` draws the base joints ``A, B, C``, the legs of
lengths ``s_a, s_b, s_c`` and the platform with its joints at ``O_a, O_b,
O_c`` (as :func:`rpr3.plot.postures.posture_axes` draws Figs. 3 and 4), and
marks the angles: each leg direction ``theta_k`` from the horizontal at its
base joint, and the platform orientation ``alpha``, the turn of the side
``O_a O_b`` from its direction ``b - a`` in the platform's own frame. A second
panel shows the unit circle with the points ``cis theta_k`` and ``cis alpha``
that the position equations use as unknowns.

Artist labels: ``'_theta:k'`` (the arc of ``theta_k``, ``k = 0, 1, 2``),
``'_alpha'`` (the arc of ``alpha``), ``'_leg-label:k'`` (the text ``s_k``),
``'_unit-circle'`` and ``'_cis:k'`` (``k = 0..3``, the last for ``alpha``) on
the second axes.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Sequence

from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Arc, Circle

from ..core.angles import degrees_of
from ..errors import InputError
from .postures import POSTURE_SCALE_IN, posture_axes
from .style import INK, LABEL_FONTSIZE, as_points, paper_styled

__all__ = ["manipulator_figure"]

_NAMES = ("a", "b", "c")
_ACCENT = "#1f5fa8"  # angles and their points on the circle
_ARC_RADIUS = 1.1  # world units
_CIRCLE_PANEL_IN = 1.6


def _angle_mark(ax: Axes, at: complex, start: float, stop: float, radius: float, text: str, label: str) -> None:
    """An arc from the direction ``start`` to ``stop`` (degrees, the short way) at ``at``, a dashed
    reference ray along ``start`` and ``text`` at the middle of the arc."""
    sweep = (stop - start + 180.0) % 360.0 - 180.0
    lo, hi = sorted((start, start + sweep))
    ax.add_patch(
        Arc(
            (at.real, at.imag), 2 * radius, 2 * radius, theta1=lo, theta2=hi, color=_ACCENT, lw=1.0, zorder=4,
            label=label,
        )
    )
    ray = at + 1.35 * radius * cmath.exp(1j * math.radians(start))
    ax.plot([at.real, ray.real], [at.imag, ray.imag], color=_ACCENT, lw=0.8, ls=(0, (3, 2)), zorder=4)
    mid = cmath.exp(1j * math.radians(start + sweep / 2))
    spot = at + (radius + 0.42) * mid
    ax.text(spot.real, spot.imag, text, ha="center", va="center", fontsize=LABEL_FONTSIZE, color=_ACCENT, zorder=6)


@paper_styled
def manipulator_figure(
    base: Sequence[complex],
    platform: Sequence[complex],
    joints: Sequence[complex],
    layout: str = "wide",
) -> Figure:
    """A 3-RPR in one posture, with its joints, legs, angles and the unit circle of ``cis``.

    Parameters
    ----------
    base : sequence of 3 complex
        Base joints ``A, B, C``.
    platform : sequence of 3 complex
        Platform joints ``a, b, c`` in the platform's own frame (only
        ``b - a`` is used: the orientation ``alpha`` is measured from it).
    joints : sequence of 3 complex
        Where the platform joints are, ``O_a, O_b, O_c``, in the base frame.
    layout : {"wide", "tall"}
        The unit circle beside the manipulator, or below it (a narrower
        figure, whose labels are larger on a phone's column).

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: the manipulator, and the unit circle with ``cis theta_a``,
        ``cis theta_b``, ``cis theta_c`` and ``cis alpha``.

    Raises
    ------
    InputError
        On wrong numbers of points, non-finite points, a leg of length zero or
        an unknown ``layout``.

    Examples
    --------
    >>> fig = manipulator_figure([0, 6, 8j], [0, 3, 4j],
    ...                          [0.97731 + 1.74496j, 3.81072 + 2.73076j, -0.33709 + 5.52283j])
    >>> len(fig.axes), [a.get_label() for a in fig.axes[0].patches if a.get_label().startswith("_theta")]
    (2, ['_theta:0', '_theta:1', '_theta:2'])
    >>> x, y = fig.axes[1].patches[1].center  # cis theta_a on the unit circle
    >>> round(math.degrees(math.atan2(y, x)), 2)
    60.75
    """
    if layout not in ("wide", "tall"):
        raise InputError(f"layout must be 'wide' or 'tall', got {layout!r}")
    base_pts = as_points(base, "base", 3)
    plat = as_points(platform, "platform", 3)
    joint_pts = as_points(joints, "joints", 3)
    fig = Figure()
    ax = fig.add_axes((0, 0, 1, 1))
    posture_axes(ax, base_pts, joint_pts)
    thetas = [degrees_of(j - k) for k, j in zip(base_pts, joint_pts)]
    alpha = degrees_of((joint_pts[1] - joint_pts[0]) / (plat[1] - plat[0]))
    side = degrees_of(plat[1] - plat[0])

    for k, (b, j) in enumerate(zip(base_pts, joint_pts)):
        _angle_mark(ax, b, 0.0, thetas[k], _ARC_RADIUS, rf"$\theta_{_NAMES[k]}$", f"_theta:{k}")
        # the leg's length beside it, on the side away from the arc of its angle
        u = (j - b) / abs(j - b)
        spot = b + 0.68 * (j - b) + 0.5 * (1j * u if thetas[k] > 0 else -1j * u)
        ax.text(spot.real, spot.imag, rf"$s_{_NAMES[k]}$", ha="center", va="center", fontsize=LABEL_FONTSIZE,
                zorder=6, label=f"_leg-label:{k}")
    _angle_mark(ax, joint_pts[0], side, side + alpha, 0.9 * _ARC_RADIUS, r"$\alpha$", "_alpha")

    # Room for the marks: widen the limits by what the arcs and labels need.
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    reach = [b + (_ARC_RADIUS + 1.0) * cmath.exp(1j * math.radians(t / 2)) for b, t in zip(base_pts, thetas)]
    reach += [b + 1.35 * _ARC_RADIUS for b in base_pts]
    x0, x1 = min([x0] + [p.real for p in reach]), max([x1] + [p.real for p in reach])
    y0, y1 = min([y0] + [p.imag for p in reach]), max([y1] + [p.imag for p in reach])
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)

    w, h = (x1 - x0) * POSTURE_SCALE_IN, (y1 - y0) * POSTURE_SCALE_IN
    gap, c = 0.25, _CIRCLE_PANEL_IN
    if layout == "wide":
        fw, fh = w + gap + c, max(h, c)
        drawing, circle = (0.0, (fh - h) / 2, w, h), (w + gap, (fh - c) / 2, c, c)
    else:
        fw, fh = max(w, c), h + gap + c
        drawing, circle = ((fw - w) / 2, c + gap, w, h), ((fw - c) / 2, 0.0, c, c)
    fig.set_size_inches(fw, fh)
    ax.set_position((drawing[0] / fw, drawing[1] / fh, drawing[2] / fw, drawing[3] / fh))

    circle_ax = fig.add_axes((circle[0] / fw, circle[1] / fh, circle[2] / fw, circle[3] / fh))
    circle_ax.set_aspect("equal")
    circle_ax.set_axis_off()
    circle_ax.set_xlim(-1.75, 1.75)
    circle_ax.set_ylim(-1.75, 1.75)
    circle_ax.add_patch(Circle((0, 0), 1.0, fill=False, edgecolor=INK, lw=0.8, label="_unit-circle"))
    circle_ax.plot([-1.3, 1.3], [0, 0], color="#bfbfbf", lw=0.6, zorder=0)
    circle_ax.plot([0, 0], [-1.3, 1.3], color="#bfbfbf", lw=0.6, zorder=0)
    names = [rf"$\mathrm{{cis}}\,\theta_{n}$" for n in _NAMES] + [r"$\mathrm{cis}\,\alpha$"]
    for k, (angle, name) in enumerate(zip(thetas + [alpha], names)):
        z = cmath.exp(1j * math.radians(angle))
        circle_ax.add_patch(
            Circle((z.real, z.imag), 0.07, facecolor=_ACCENT if k < 3 else "white", edgecolor=_ACCENT, lw=1.0,
                   zorder=5, label=f"_cis:{k}")
        )
        spot = 1.32 * z
        circle_ax.text(spot.real, spot.imag, name, ha="center", va="center", fontsize=LABEL_FONTSIZE - 1, zorder=6)
    circle_ax.text(-0.72, -0.72, r"$\mathbb{S}$", ha="center", va="center", fontsize=LABEL_FONTSIZE)
    return fig
