"""Figures of the singularities: the curve and its special points, a tracked path, a planned mode change.

* :func:`singular_map`: the assembly-mode map (``rpr3.plot.maps``) with the
  singular curve on top (certified points of :mod:`rpr3.singular.curve`; the
  colour boundaries must lie on it), the cusps (stars), the shared-orientation
  points (open diamonds), the nodes (yellow: discs for crunodes, squares for
  acnodes) and optionally a path of legs (white).
* :func:`track_figure`: the orientation of every carried posture along a
  tracked path (:mod:`rpr3.singular.track`), meetings marked, the posture that
  changes mode in red.
* :func:`connection_figure`: a planned non-singular mode change
  (:mod:`rpr3.singular.connect`): the path in the leg plane and the carried
  posture's orientation along it.

Labels are at least 10 pt on figures at most 6.4 in wide, so they stay legible
when a page shrinks a figure to a phone's width.  Save with
``rpr3.plot.style.save_svg``.
"""

from __future__ import annotations

from collections.abc import Sequence

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY
from ..singular.connect import Connection
from ..singular.curve import SingularCurve, singular_curve
from ..singular.cusps import Cusp, SharedOrientation
from ..singular.nodes import Node
from ..singular.paths import LegPath
from ..singular.track import Track
from .maps import assembly_mode_map
from .style import paper_styled

__all__ = ["singular_map", "track_figure", "connection_figure"]

_FONT = 12.0
_TICKS = 11.0
_CHANGED = "#c0392b"  # the posture that changes mode
_PALETTE = ("#1f4e79", "#2e7d32", "#6a1b9a", "#ef6c00", "#00838f", "#5d4037")


def _path_points(path: LegPath, per_piece: int = 200) -> tuple[list[float], list[float]]:
    n = len(path.pieces)
    pts = [path.point(n * k / (per_piece * n)) for k in range(per_piece * n + 1)]
    return [p[0] for p in pts], [p[1] for p in pts]


def _curve_points(
    curve: SingularCurve, sb_range: tuple[float, float], sc_range: tuple[float, float], n: int
) -> list[tuple[float, float]]:
    """Certified points of the curve on ``n`` vertical and ``n`` horizontal lines of the window (steep parts too)."""
    pts = []
    for k in range(n):
        sb = sb_range[0] + (sb_range[1] - sb_range[0]) * (k + 0.5) / n
        sc = sc_range[0] + (sc_range[1] - sc_range[0]) * (k + 0.5) / n
        if sb > 0:
            pts += [(sb, y) for y in curve.crossings(f"{sb:.9f}") if sc_range[0] <= y <= sc_range[1]]
        if sc > 0:
            pts += [(x, sc) for x in curve.crossings_at_sc(f"{sc:.9f}") if sb_range[0] <= x <= sb_range[1]]
    return pts


@paper_styled
def singular_map(
    sa: object,
    sb_range: tuple[float, float],
    sc_range: tuple[float, float],
    n: int,
    *,
    geometry: object = PAPER_GEOMETRY,
    cusps: Sequence[Cusp] = (),
    shared: Sequence[SharedOrientation] = (),
    nodes: Sequence[Node] = (),
    path: LegPath | None = None,
    curve_samples: int = 400,
    title: str | None = None,
    figsize: tuple[float, float] = (5.0, 4.0),
) -> Figure:
    """The mode map with the singular curve (black), cusps (stars), shared-orientation points and a path.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> fig = singular_map(2, (1.0, 8.0), (1.0, 8.0), 3, curve_samples=4, geometry=PAPER_GEOMETRY)
    >>> len(fig.axes[0].lines) >= 1
    True
    """
    geometry = as_geometry(geometry)
    fig = assembly_mode_map(float(sa), sb_range, sc_range, n, title=title, figsize=figsize, geometry=geometry)  # type: ignore[arg-type]
    ax = fig.axes[0]
    curve = singular_curve(sa, geometry=geometry)
    pts = _curve_points(curve, sb_range, sc_range, curve_samples)
    ax.plot(
        [p[0] for p in pts],
        [p[1] for p in pts],
        linestyle="none",
        marker=".",
        markersize=1.6,
        color="black",
        label="singular curve",
    )
    inside = [c for c in cusps if sb_range[0] <= c.sb <= sb_range[1] and sc_range[0] <= c.sc <= sc_range[1]]
    if inside:
        ax.plot(
            [c.sb for c in inside],
            [c.sc for c in inside],
            linestyle="none",
            marker="*",
            markersize=12,
            color="red",
            markeredgecolor="white",
            markeredgewidth=0.6,
            label="cusps",
        )
    near = [s for s in shared if sb_range[0] <= s.sb <= sb_range[1] and sc_range[0] <= s.sc <= sc_range[1]]
    if near:
        ax.plot(
            [s.sb for s in near],
            [s.sc for s in near],
            linestyle="none",
            marker="D",
            markersize=8,
            markerfacecolor="none",
            markeredgecolor="white",
            markeredgewidth=1.4,
            label="shared orientation",
        )
    for kind, marker in (("crunode", "o"), ("acnode", "s")):
        found = [v for v in nodes if v.kind == kind and sb_range[0] <= v.sb <= sb_range[1]]
        found = [v for v in found if sc_range[0] <= v.sc <= sc_range[1]]
        if found:
            ax.plot(
                [v.sb for v in found],
                [v.sc for v in found],
                linestyle="none",
                marker=marker,
                markersize=7,
                markerfacecolor="yellow",
                markeredgecolor="black",
                markeredgewidth=0.8,
                label=f"{kind}s",
            )
    if path is not None:
        b, c = _path_points(path)
        ax.plot(b, c, color="white", linewidth=1.4, label="path of legs")
    ax.set_xlim(*sb_range)
    ax.set_ylim(*sc_range)
    ax.tick_params(labelsize=_TICKS)
    ax.xaxis.label.set_fontsize(_FONT)
    ax.yaxis.label.set_fontsize(_FONT)
    if inside or near or nodes or path is not None:
        ax.legend(loc="upper left", fontsize=_TICKS, framealpha=0.85)
    return fig


def _orientation_panel(ax: Axes, track: Track, highlight: set[int], only: Sequence[int] | None = None) -> None:
    for c in track.carried:
        if only is not None and c.start not in only:
            continue
        xs: list[float] = []
        ys: list[float] = []
        for s, p in zip(track.sample_points, c.samples):
            if p is None:
                continue
            alpha = p[0]
            if ys:  # drawn continuously across +-180 degrees, not folded back
                alpha += 360.0 * round((ys[-1] - alpha) / 360.0)
            xs.append(s)
            ys.append(alpha)
        colour = _CHANGED if c.start in highlight else _PALETTE[c.start % len(_PALETTE)]
        ax.plot(
            xs,
            ys,
            color=colour,
            linewidth=1.8 if c.start in highlight else 1.1,
            marker="o",
            markersize=2.5,
            label=f"posture {c.start}",
        )
        if c.met is not None:
            ax.plot([c.met.s], [c.met.alpha], marker="x", markersize=9, color="black", linestyle="none")
    ax.set_xlabel("position along the path of legs", fontsize=_FONT)
    ax.set_ylabel(r"orientation $\alpha$ (degrees)", fontsize=_FONT)
    ax.tick_params(labelsize=_TICKS)


@paper_styled
def track_figure(track: Track, postures: Sequence[int] | None = None) -> Figure:
    """The orientation of each carried posture (or of ``postures`` only) along the path.

    A cross marks a meeting at a fold; red, the posture that changes mode.

    Examples
    --------
    >>> from rpr3.core.designs import GENERAL_GEOMETRY
    >>> from rpr3.singular.track import track_loop
    >>> fig = track_figure(track_loop(3, ("5", "3"), "1/10", geometry=GENERAL_GEOMETRY, samples=6))
    >>> len(fig.axes[0].lines)
    2
    """
    fig = Figure(figsize=(4.4, 3.1))
    ax = fig.add_subplot(1, 1, 1)
    moved = {c.start for c in track.carried if c.end is not None and c.end != c.start}
    _orientation_panel(ax, track, moved, postures)
    ax.legend(loc="best", fontsize=_TICKS, ncols=2, framealpha=0.85)
    fig.tight_layout()
    return fig


@paper_styled
def connection_figure(
    connection: Connection, *, margin: float = 0.5, curve_samples: int = 300, phone: bool = False
) -> Figure:
    """A planned mode change: the path in the leg plane with the singular curve and the cusps, and alpha along it.

    Side by side, or one above the other when ``phone`` (a narrow column).

    Examples
    --------
    >>> from rpr3.core.designs import GENERAL_GEOMETRY
    >>> from rpr3.singular.connect import connect
    >>> found = connect((3, "4347/625", "9847/1250"), start=1, end=3, geometry=GENERAL_GEOMETRY)
    >>> len(connection_figure(found).axes)
    2
    """
    fig = Figure(figsize=(4.0, 6.4) if phone else (6.4, 3.4))
    rows, cols = (2, 1) if phone else (1, 2)
    left, right = fig.add_subplot(rows, cols, 1), fig.add_subplot(rows, cols, 2)
    track = connection.track
    if track is None:
        left.text(0.5, 0.5, "no path found", ha="center", va="center", fontsize=_FONT, transform=left.transAxes)
        right.set_axis_off()
        return fig
    b, c = _path_points(track.path)
    lo_b, hi_b, lo_c, hi_c = min(b) - margin, max(b) + margin, min(c) - margin, max(c) + margin
    curve = singular_curve(connection.legs[0], geometry=connection.geometry)
    pts = _curve_points(curve, (lo_b, hi_b), (lo_c, hi_c), curve_samples)
    left.plot([p[0] for p in pts], [p[1] for p in pts], linestyle="none", marker=".", markersize=1.6, color="black")
    left.plot(b, c, color=_CHANGED, linewidth=1.4)
    left.plot([float(connection.legs[1])], [float(connection.legs[2])], marker="o", color=_CHANGED, markersize=5)
    from ..singular.cusps import cusps

    for cusp in cusps(connection.legs[0], geometry=connection.geometry):
        if lo_b <= cusp.sb <= hi_b and lo_c <= cusp.sc <= hi_c:
            left.plot([cusp.sb], [cusp.sc], marker="*", markersize=12, color="red", markeredgecolor="white")
    left.set_aspect("equal", adjustable="box")
    left.set_xlim(lo_b, hi_b)
    left.set_ylim(lo_c, hi_c)
    left.set_xlabel(r"$s_b$", fontsize=_FONT)
    left.set_ylabel(r"$s_c$", fontsize=_FONT)
    left.tick_params(labelsize=_TICKS)
    _orientation_panel(right, track, {connection.start})
    right.set_xlabel("along the path", fontsize=_FONT)
    fig.tight_layout()
    return fig
