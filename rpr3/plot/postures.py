"""Figs. 3 and 4: postures of a 3-RPR, drawn as the paper's TikZ draws them.

- :func:`posture_axes`: one posture (grid, ground blocks, legs with their
  prismatic marks, platform, labels) on an axes;
- :func:`postures_figure`: one panel per posture, with sub-captions below.

Artists that tests or callers may want to find carry labels starting with
``'_'``, e.g. ``'_platform'`` or ``'_leg:0:rod'``; each builder's docstring
lists them.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import TypedDict

import matplotlib as mpl
import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Circle, PathPatch, Polygon
from matplotlib.path import Path
from matplotlib.transforms import Affine2D

from rpr3.errors import InputError

from .labels import LabelPlacer, anchor, text_size, widest_gap_direction
from .style import INK, LABEL_FONTSIZE, as_points, paper_styled

__all__ = ["POSTURE_SCALE_IN", "posture_axes", "postures_figure"]

GRID_COLOR = "#bfbfbf"  # TikZ gray!50
PLATFORM_COLOR = "#cccccc"  # TikZ black!20
GRID_LINEWIDTH = 0.4
CAPTION_FONTSIZE = 9.0

# Scales in inches per world unit.  Fixed, so that the figure size follows the
# data and every panel of a posture figure has the same scale.  The paper draws
# Figs. 3-4 at 0.62-0.7 cm per unit.
POSTURE_SCALE_IN = 0.27
CAPTION_HEIGHT_IN = 0.5  # room under a posture panel for two caption lines
PANEL_GAP_IN = 0.2

# Posture drawing, in world units, taken from the TikZ of Figs. 3-4.
JOINT_RADIUS = 0.2
BLOCK_HALF_WIDTH = 0.4  # block: rectangle 0.8 x 0.4 under an arch of radius 0.4
HATCH_STEP = 0.2
HATCH_SLANT = 0.1  # each hatch stroke runs 0.1 left and 0.1 down
SLEEVE = (1.0, 1.5, 0.2)  # cylinder from 1 to 1.5 along the leg, half-width 0.2
PISTON = (1.2, 0.1)  # piston bar at 1.2 along the leg, half-width 0.1
#: Legs shorter than this get their prismatic marks shrunk proportionally, so
#: the cylinder never passes the platform joint.
MIN_FULL_LEG = 2.0
#: Platform points may stick out of the grid by this fraction of its step, as
#: in the paper (its grids leave out e.g. O_c at x = -0.34 with step 2).
GRID_OVERHANG = 0.25


def _xy(points: Sequence[complex] | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    z = np.asarray(points, dtype=complex)
    return z.real, z.imag


class _Bounds:
    """Running bounding box of what a drawing puts on an axes."""

    def __init__(self) -> None:
        self.x0 = self.y0 = math.inf
        self.x1 = self.y1 = -math.inf

    def add(self, *points: complex) -> None:
        for p in points:
            self.x0, self.x1 = min(self.x0, p.real), max(self.x1, p.real)
            self.y0, self.y1 = min(self.y0, p.imag), max(self.y1, p.imag)

    def apply(self, ax: Axes, margin: float) -> None:
        ax.set_xlim(self.x0 - margin, self.x1 + margin)
        ax.set_ylim(self.y0 - margin, self.y1 + margin)


# --- Figs. 3 and 4 -----------------------------------------------------------------


def _grid_range(lo: float, hi: float, step: float) -> tuple[float, float]:
    tol = GRID_OVERHANG * step
    g0 = math.floor((lo + tol) / step) * step
    g1 = math.ceil((hi - tol) / step) * step
    return g0, max(g1, g0 + step)


def _ground_block(ax: Axes, at: complex, angle_deg: float, bounds: _Bounds) -> None:
    """Ground block of a base joint as in the TikZ: arched block and hatching.

    In its own frame the block is the 0.8 x 0.4 rectangle under the joint,
    topped by a half circle of radius 0.4 around it; short strokes slant down
    to the left under its bottom edge.  ``angle_deg`` turns it about the joint.
    """
    r = BLOCK_HALF_WIDTH
    arch = Path.arc(0, 180)
    # the stubs type Path.vertices/codes as ArrayLike; they are ndarrays (asarray returns them as they are)
    arch_verts, arch_codes = np.asarray(arch.vertices), np.asarray(arch.codes)
    verts = np.concatenate([[[r, -r], [r, 0]], arch_verts[1:] * r, [[-r, -r], [r, -r]]])
    codes = np.concatenate([[Path.MOVETO, Path.LINETO], arch_codes[1:], [Path.LINETO, Path.LINETO]])
    place = Affine2D().rotate_deg(angle_deg).translate(at.real, at.imag)
    outline = Path(place.transform(verts), codes)
    ax.add_patch(PathPatch(outline, fill=False, edgecolor=INK, zorder=2, label="_block"))
    xs = np.arange(-r, r + 1e-9, HATCH_STEP)
    strokes = [place.transform([[x, -r], [x - HATCH_SLANT, -r - HATCH_SLANT]]) for x in xs]
    ax.add_collection(
        LineCollection(strokes, colors=INK, linewidths=mpl.rcParams["lines.linewidth"], zorder=2, label="_hatching"),
        autolim=False,
    )
    bounds.add(*(complex(*p) for p in np.asarray(outline.vertices)), *(complex(*s[1]) for s in strokes))


def _leg(ax: Axes, k: int, base: complex, joint: complex) -> None:
    """Leg ``k`` with the paper's prismatic-joint marks.

    From the base joint: a rod to the cylinder, the cylinder (a bar across the
    leg and two strokes parallel to it, open towards the platform), the piston
    bar inside it and the piston rod up to the platform joint.
    """
    length = abs(joint - base)
    u = (joint - base) / length
    n = 1j * u
    shrink = min(1.0, length / MIN_FULL_LEG)
    s0, s1, sw = SLEEVE[0] * shrink, SLEEVE[1] * shrink, SLEEVE[2]
    p0, pw = PISTON[0] * shrink, PISTON[1]
    parts = {
        "base": [base, base + s0 * u],
        "sleeve": [base + s1 * u + sw * n, base + s0 * u + sw * n, base + s0 * u - sw * n, base + s1 * u - sw * n],
        "piston": [base + p0 * u + pw * n, base + p0 * u - pw * n],
        "rod": [base + p0 * u, joint],
    }
    for part, pts in parts.items():
        ax.plot(*_xy(pts), color=INK, zorder=2, label=f"_leg:{k}:{part}")


def _block_angle(at: complex, centroid: complex) -> float:
    # The arch faces the base triangle: up for A and B, turned by 180 deg for C.
    return 0.0 if at.imag <= centroid.imag else 180.0


def _base_label_candidates(at: complex, angle: float) -> list[tuple[complex, str, str, float]]:
    """Around a ground block, the paper's place first: left of the block by
    its ground side; then right of it, by the arch, beyond the ground."""
    g = -1.0 if angle == 0.0 else 1.0  # side of the ground
    x = BLOCK_HALF_WIDTH + 0.12
    far = "top" if g < 0 else "bottom"
    near = "bottom" if g < 0 else "top"
    spots = [
        (complex(-x, 0.35 * g), "right", "center"),
        (complex(x, 0.35 * g), "left", "center"),
        (complex(-x, -0.3 * g), "right", "center"),
        (complex(x, -0.3 * g), "left", "center"),
        (complex(0, 0.62 * g), "center", far),
        (complex(0, -0.5 * g), "center", near),
    ]
    return [(at + d, ha, va, 0.1 * i) for i, (d, ha, va) in enumerate(spots)]


def _joint_label_candidates(at: complex, neighbours: Sequence[complex]) -> list[tuple[complex, str, str, float]]:
    """16 directions around a platform joint, preferring the bisector of the
    widest angle between the lines that meet there."""
    best = widest_gap_direction(at, neighbours)
    out = []
    for i in range(16):
        d = complex(math.cos(i * math.pi / 8), math.sin(i * math.pi / 8))
        off = abs(math.atan2((d * best.conjugate()).imag, (d * best.conjugate()).real)) / math.pi
        align = anchor(d)
        out.append((at + (JOINT_RADIUS + 0.08) * d, align["ha"], align["va"], off))
    return out


class _FontStyle(TypedDict, total=False):
    fontstyle: str


def _italic_unless_math(text: str) -> _FontStyle:
    # Point names are italic in the paper; mathtext sets its own style.
    return {} if "$" in text else {"fontstyle": "italic"}


@paper_styled
def posture_axes(
    ax: Axes,
    base: Sequence[complex],
    joints: Sequence[complex],
    *,
    grid_step: float = 2.0,
    labels: Sequence[str] = ("A", "B", "C"),
    joint_labels: Sequence[str] = (r"$O_a$", r"$O_b$", r"$O_c$"),
) -> None:
    """Draw one posture of the 3-RPR, like each panel of Figs. 3 and 4.

    Draws, as the paper's TikZ does: a light grey grid of step ``grid_step``
    over the base and platform (grid lines at multiples of the step; points
    may overhang it by ``GRID_OVERHANG`` of a step, as in the paper); each
    base joint as a white revolute circle in a ground block with hatching,
    the block's arch turned towards the base triangle (so ``C``, at the top,
    is turned by 180 deg); each leg with its prismatic marks (cylinder and
    piston); the platform triangle shaded ``black!20`` with the two bars from
    ``O_a`` to ``O_b`` and ``O_c`` in black; white revolute circles at the
    platform joints; labels.  Equal aspect ratio, no frame or ticks.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Drawn into; its limits are set to fit the drawing.
    base : sequence of 3 complex
        Base joints ``A, B, C``.
    joints : sequence of 3 complex
        Platform joints ``O_a, O_b, O_c``; leg ``k`` runs from ``base[k]`` to
        ``joints[k]``.
    grid_step : float
        Spacing of the grid, in world units.
    labels, joint_labels : sequence of 3 str
        Texts for the base and platform joints; plain texts are set in italics,
        texts with ``$`` as mathtext.

    Raises
    ------
    InputError
        On wrong numbers of points, non-finite points, a leg of length zero or
        a non-positive ``grid_step``.

    Notes
    -----
    Labels are placed by a deterministic rule rather than by hand as in the
    TikZ: a base label goes left of its block by the ground (the paper's
    place) unless a leg, joint, block or other label is there, then to the
    next free place around the block; a platform label goes towards the widest
    angle between the lines meeting at its joint, or the nearest free
    direction to it.  Sizes are estimated at ``POSTURE_SCALE_IN``.

    Artist labels: ``'_grid'``; ``'_platform'`` (the shaded
    :class:`~matplotlib.patches.Polygon`, vertices ``joints``);
    ``'_edge:1'`` and ``'_edge:2'`` (the black bars ``O_a O_b`` and
    ``O_a O_c``); ``'_leg:k:base'``, ``'_leg:k:sleeve'``, ``'_leg:k:piston'``,
    ``'_leg:k:rod'`` (``k = 0, 1, 2``; the first starts at ``base[k]``, the
    last ends at ``joints[k]``); ``'_joint:base:k'``, ``'_joint:platform:k'``
    (the circles); ``'_block'``, ``'_hatching'``.

    Examples
    --------
    >>> fig = Figure(figsize=(2.5, 3))
    >>> ax = fig.add_subplot()
    >>> oa = 0.97724248 + 1.744992j
    >>> posture_axes(ax, [0, 6, 8j], [oa, 3.8107158 + 2.7306029j, -0.33690543 + 5.5229564j])
    >>> ax.get_aspect(), ax.axison
    (1.0, False)
    """
    base_pts = as_points(base, "base", 3)
    joint_pts = as_points(joints, "joints", 3)
    if not (math.isfinite(grid_step) and grid_step > 0):
        raise InputError(f"grid_step must be positive, got {grid_step!r}")
    if len(labels) != 3 or len(joint_labels) != 3:
        raise InputError("labels and joint_labels must hold 3 texts each")
    for k, (b, j) in enumerate(zip(base_pts, joint_pts)):
        if abs(j - b) == 0:
            raise InputError(f"leg {k} has length zero: base joint and platform joint coincide at {b}")

    bounds = _Bounds()
    everything = base_pts + joint_pts
    gx0, gx1 = _grid_range(min(p.real for p in everything), max(p.real for p in everything), grid_step)
    gy0, gy1 = _grid_range(min(p.imag for p in everything), max(p.imag for p in everything), grid_step)
    xs = np.arange(gx0, gx1 + grid_step / 2, grid_step)
    ys = np.arange(gy0, gy1 + grid_step / 2, grid_step)
    grid = [[(x, gy0), (x, gy1)] for x in xs] + [[(gx0, y), (gx1, y)] for y in ys]
    ax.add_collection(
        LineCollection(grid, colors=GRID_COLOR, linewidths=GRID_LINEWIDTH, zorder=0.5, label="_grid"), autolim=False
    )
    bounds.add(complex(gx0, gy0), complex(gx1, gy1), *everything)

    oa, ob, oc = joint_pts
    ax.add_patch(
        Polygon(
            _np_xy(joint_pts),
            closed=True,
            facecolor=PLATFORM_COLOR,
            edgecolor=PLATFORM_COLOR,
            zorder=1,
            label="_platform",
        )
    )
    for k, other in ((1, ob), (2, oc)):
        ax.plot(*_xy([oa, other]), color=INK, zorder=2, label=f"_edge:{k}")

    centroid = sum(base_pts) / 3
    placer = LabelPlacer(joint_pts)
    placer.segments += [(oa, ob), (ob, oc), (oc, oa)] + list(zip(base_pts, joint_pts))
    angles = [_block_angle(b, centroid) for b in base_pts]
    for k, (b, j) in enumerate(zip(base_pts, joint_pts)):
        _leg(ax, k, b, j)
        ax.add_patch(
            Circle((b.real, b.imag), JOINT_RADIUS, facecolor="white", edgecolor=INK, zorder=3, label=f"_joint:base:{k}")
        )
        ax.add_patch(
            Circle(
                (j.real, j.imag), JOINT_RADIUS, facecolor="white", edgecolor=INK, zorder=3, label=f"_joint:platform:{k}"
            )
        )
        _ground_block(ax, b, angles[k], bounds)
        r = BLOCK_HALF_WIDTH + 0.05
        placer.boxes.append((b.real - r, b.imag - r - 0.1, b.real + r, b.imag + r + 0.1))
        r = JOINT_RADIUS
        placer.boxes.append((j.real - r, j.imag - r, j.real + r, j.imag + r))
        bounds.add(j + r * (1 + 1j), j - r * (1 + 1j))

    def size(text: str) -> tuple[float, float]:
        return text_size(text, LABEL_FONTSIZE, POSTURE_SCALE_IN)

    # Base labels first: they have the paper's fixed place to keep if free.
    texts = [(labels[k], _base_label_candidates(b, angles[k])) for k, b in enumerate(base_pts)]
    texts += [
        (joint_labels[k], _joint_label_candidates(j, [base_pts[k]] + [p for p in joint_pts if p != j]))
        for k, j in enumerate(joint_pts)
    ]
    for text, candidates in texts:
        at, ha, va, box = placer.place(candidates, size(text))
        ax.annotate(
            text, xy=(at.real, at.imag), ha=ha, va=va, fontsize=LABEL_FONTSIZE, zorder=5, **_italic_unless_math(text)
        )
        bounds.add(complex(box[0], box[1]), complex(box[2], box[3]))

    bounds.apply(ax, margin=0.1)
    ax.set_aspect("equal")
    ax.set_axis_off()


def _np_xy(points: Sequence[complex]) -> np.ndarray:
    return np.column_stack(_xy(points))


_CAPTION_LETTER = re.compile(r"^\([a-z]\)\s")


def _wrap(text: str, width: int) -> str:
    """Greedy wrap at spaces outside ``$...$``, so mathtext is never split."""
    words, current, in_math = [], "", False
    for ch in text:
        if ch == "$":
            in_math = not in_math
        if ch == " " and not in_math:
            words.append(current)
            current = ""
        else:
            current += ch
    words.append(current)

    def visible(s: str) -> int:
        return len(re.sub(r"\\[a-zA-Z]+|[${}_^]", "", s))

    lines: list[str] = []
    for word in filter(None, words):
        if lines and visible(lines[-1]) + 1 + visible(word) <= width:
            lines[-1] += " " + word
        else:
            lines.append(word)
    return "\n".join(lines)


@paper_styled
def postures_figure(
    base: Sequence[complex],
    postures: Sequence[Sequence[complex]],
    captions: Sequence[str] | None = None,
    ncols: int | None = None,
    unit: float = 1.0,
) -> Figure:
    """Figs. 3 and 4: one panel per posture, with sub-captions below.

    Every panel is drawn by :func:`posture_axes` at the same scale,
    ``POSTURE_SCALE_IN`` inches per world unit, in a box as large as the
    largest drawing (smaller ones centred), so lengths compare across panels.

    Parameters
    ----------
    base : sequence of 3 complex
        Base joints ``A, B, C``.
    postures : sequence of sequences of 3 complex
        Platform joints ``O_a, O_b, O_c`` of each posture.
    captions : sequence of str, optional
        One per posture, e.g. ``"$\\theta_a = 60.75°$, ..."``; the caller
        formats the angles.  Each is prefixed by ``(a)``, ``(b)``, ... unless it
        already starts with such a letter, and wrapped to the panel width.
    ncols : int, optional
        Panels per row; defaults to 2 (as in the paper) or fewer.
    unit : float, optional
        Design lengths per drawing unit (default 1, the paper's scale).  A
        design several times the paper's size is drawn with ``unit > 1`` so
        that joints, blocks and labels keep their size relative to it and
        the figure stays legible at page width; the grid step is then
        ``2 * unit`` design units.

    Returns
    -------
    matplotlib.figure.Figure
        One axes per posture, in order; the captions are the axes' texts.

    Raises
    ------
    InputError
        If there is no posture, the captions do not match the postures, or
        ``ncols`` or ``unit`` is not positive.

    Examples
    --------
    >>> oa = 0.97724248 + 1.744992j
    >>> fig = postures_figure([0, 6, 8j], [[oa, 3.8107158 + 2.7306029j, -0.33690543 + 5.5229564j]],
    ...                       captions=["posture 1"])
    >>> len(fig.axes), fig.axes[0].texts[-1].get_text()
    (1, '(a) posture 1')
    """
    if len(postures) == 0:
        raise InputError("postures_figure needs at least one posture")
    if captions is not None and len(captions) != len(postures):
        raise InputError(f"got {len(captions)} captions for {len(postures)} postures")
    if ncols is None:
        ncols = min(2, len(postures))
    if ncols < 1:
        raise InputError(f"ncols must be positive, got {ncols}")
    if not (math.isfinite(unit) and unit > 0):
        raise InputError(f"unit must be positive, got {unit!r}")
    base = [complex(b) / unit for b in as_points(base, "base", 3)]
    postures = [[complex(j) / unit for j in as_points(p, "joints", 3)] for p in postures]
    nrows = math.ceil(len(postures) / ncols)

    fig = Figure()
    axes = []
    for joints in postures:
        ax = fig.add_axes((0, 0, 1, 1))
        posture_axes(ax, base, joints)
        axes.append(ax)
    # One scale for all panels: a column is as wide as its widest drawing, a
    # row as high as its highest; each drawing is centred in its cell.
    widths = [float(np.ptp(ax.get_xlim())) for ax in axes]
    heights = [float(np.ptp(ax.get_ylim())) for ax in axes]
    col_w = [max(widths[i::ncols]) for i in range(ncols)]
    row_h = [max(heights[r * ncols : (r + 1) * ncols]) for r in range(nrows)]
    cap_h = CAPTION_HEIGHT_IN if captions is not None else 0.0
    gap, pad, s = PANEL_GAP_IN, 0.05, POSTURE_SCALE_IN
    fw = s * sum(col_w) + (ncols - 1) * gap + 2 * pad
    fh = s * sum(row_h) + nrows * cap_h + (nrows - 1) * gap + 2 * pad
    fig.set_size_inches(fw, fh)

    for i, ax in enumerate(axes):
        row, col = divmod(i, ncols)
        w, h = col_w[col], row_h[row]
        left = pad + s * sum(col_w[:col]) + col * gap
        top = fh - pad - s * sum(row_h[:row]) - row * (cap_h + gap)
        ax.set_position((left / fw, (top - s * h) / fh, s * w / fw, s * h / fh))
        for lim, size, setter in ((ax.get_xlim(), w, ax.set_xlim), (ax.get_ylim(), h, ax.set_ylim)):
            mid = (lim[0] + lim[1]) / 2
            setter(mid - size / 2, mid + size / 2)
        if captions is not None:
            text = captions[i]
            if not _CAPTION_LETTER.match(text):
                text = f"({chr(ord('a') + i)}) {text}"
            chars = max(12, int(s * w * 72 / (0.5 * CAPTION_FONTSIZE)))
            ax.annotate(
                _wrap(text, chars),
                xy=(0.5, 0.0),
                xycoords="axes fraction",
                xytext=(0, -6),
                textcoords="offset points",
                ha="center",
                va="top",
                fontsize=CAPTION_FONTSIZE,
                annotation_clip=False,
                label="_caption",
            )
    return fig
