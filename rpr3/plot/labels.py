"""Label placement: where a text goes so that it touches no line of the drawing.

Points are complex numbers in world coordinates; a box is ``(x0, y0, x1, y1)``.

Examples
--------
>>> anchor(-1 - 1j)
{'ha': 'right', 'va': 'top'}
>>> boxes_overlap((0, 0, 1, 1), (0.5, 0.5, 2, 2)), segment_hits_box(0j, 2 + 2j, (3, 3, 4, 4))
(True, False)
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import Any, TypedDict

from matplotlib.axes import Axes

from .style import LABEL_FONTSIZE

__all__ = [
    "LABEL_CLASH",
    "LABEL_GAP",
    "Anchor",
    "Box",
    "anchor",
    "point_label",
    "widest_gap_direction",
    "text_size",
    "text_box",
    "boxes_overlap",
    "segment_hits_box",
    "inside_triangle",
    "LabelPlacer",
]

Box = tuple[float, float, float, float]  # x0, y0, x1, y1


class Anchor(TypedDict):
    """Horizontal and vertical text alignment, as keyword arguments of ``Axes.annotate``."""

    ha: str
    va: str


def anchor(direction: complex) -> Anchor:
    """Text alignment putting a label on the side ``direction`` points to.

    Like TikZ's ``above left`` etc.: the text's corner or edge facing the point.
    """
    c = 0.38  # cos 67.5 deg: 8 sectors of 45 deg
    ha = "left" if direction.real > c else "right" if direction.real < -c else "center"
    va = "bottom" if direction.imag > c else "top" if direction.imag < -c else "center"
    return {"ha": ha, "va": va}


def widest_gap_direction(center: complex, others: Sequence[complex]) -> complex:
    """Unit vector bisecting the widest angle between segments from ``center``.

    A label placed there touches none of the lines meeting at ``center``.
    Examples
    --------
    >>> d = widest_gap_direction(0j, [1 + 0j, 1j])
    >>> round(d.real, 6), round(d.imag, 6)
    (-0.707107, -0.707107)
    """
    angles = sorted(
        math.atan2((p - center).imag, (p - center).real) % (2 * math.pi) for p in others if abs(p - center) > 1e-12
    )
    if not angles:
        return complex(math.cos(math.pi / 4), math.sin(math.pi / 4))
    n = len(angles)
    gaps = [((angles[(i + 1) % n] - angles[i]) % (2 * math.pi)) or 2 * math.pi for i in range(n)]
    i = max(range(n), key=lambda k: gaps[k])  # first widest: deterministic on ties
    mid = angles[i] + gaps[i] / 2
    return complex(math.cos(mid), math.sin(mid))


def text_size(text: str, fontsize: float, scale_in: float) -> tuple[float, float]:
    """Rough width and height of a short label, in world units at ``scale_in``.

    Used to place labels and size the axes limits; mathtext markup is not
    counted.
    """
    visible = re.sub(r"\\[a-zA-Z]+|[${}_^]", "", text) or " "
    pt_per_unit = 72.0 * scale_in
    return 0.6 * fontsize * len(visible) / pt_per_unit, 1.1 * fontsize / pt_per_unit


def point_label(
    ax: Axes,
    text: str,
    at: complex,
    direction: complex,
    *,
    offset_pt: float = 3.5,
    fontsize: float = LABEL_FONTSIZE,
    **kwargs: Any,
) -> None:
    """Write ``text`` next to the point ``at``, on the side ``direction`` points to.

    The gap is ``offset_pt`` points, like TikZ's inner sep, so it does not scale with the data.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()
    >>> point_label(ax, "$Z$", 0.5 + 0j, -1j)
    >>> ax.texts[0].get_text(), ax.texts[0].get_va()
    ('$Z$', 'top')
    """
    ax.annotate(
        text,
        xy=(at.real, at.imag),
        xytext=(offset_pt * direction.real, offset_pt * direction.imag),
        textcoords="offset points",
        fontsize=fontsize,
        zorder=5,
        **anchor(direction),
        **kwargs,
    )


def text_box(at: complex, ha: str, va: str, size: tuple[float, float]) -> Box:
    """The box ``(x0, y0, x1, y1)`` of a text of ``size`` anchored at ``at`` with alignment ``ha``, ``va``.

    Examples
    --------
    >>> text_box(1 + 1j, "right", "top", (2.0, 0.5))
    (-1.0, 0.5, 1.0, 1.0)
    """
    w, h = size
    x0 = {"left": at.real, "right": at.real - w, "center": at.real - w / 2}[ha]
    y0 = {"bottom": at.imag, "top": at.imag - h, "center": at.imag - h / 2}[va]
    return (x0, y0, x0 + w, y0 + h)


def boxes_overlap(a: Box, b: Box) -> bool:
    """Whether two boxes ``(x0, y0, x1, y1)`` share interior points.

    Examples
    --------
    >>> boxes_overlap((0, 0, 1, 1), (1, 0, 2, 1))
    False
    """
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def segment_hits_box(p: complex, q: complex, box: Box) -> bool:
    """Liang-Barsky: whether the segment ``pq`` meets the box.

    Examples
    --------
    >>> segment_hits_box(0j, 2 + 2j, (0.5, 0.5, 1, 1)), segment_hits_box(0j, 2 + 0j, (0.5, 0.5, 1, 1))
    (True, False)
    """
    t0, t1 = 0.0, 1.0
    d = q - p
    for delta, lo, hi, start in ((d.real, box[0], box[2], p.real), (d.imag, box[1], box[3], p.imag)):
        if delta == 0:
            if not lo <= start <= hi:
                return False
            continue
        ta, tb = sorted(((lo - start) / delta, (hi - start) / delta))
        t0, t1 = max(t0, ta), min(t1, tb)
        if t0 > t1:
            return False
    return True


def inside_triangle(p: complex, tri: Sequence[complex]) -> bool:
    """Whether ``p`` lies strictly inside the triangle ``tri`` (either orientation).

    Examples
    --------
    >>> inside_triangle(0.2 + 0.2j, [0j, 1 + 0j, 1j]), inside_triangle(1 + 1j, [0j, 1 + 0j, 1j])
    (True, False)
    """
    signs = [((tri[(i + 1) % 3] - tri[i]).conjugate() * (p - tri[i])).imag for i in range(3)]
    return all(v > 0 for v in signs) or all(v < 0 for v in signs)


#: Hits that coming within :data:`LABEL_GAP` of an already placed label counts for.
LABEL_CLASH = 3
#: Least distance between two labels (world units), so that stacked labels
#: such as ``O_c`` just above ``A`` do not read as one.
LABEL_GAP = 0.3


class LabelPlacer:
    """Puts each label at the first-preferred candidate that hits the least.

    Obstacles are segments (legs, platform sides) and boxes (joint circles,
    ground blocks); a box whose centre falls inside the platform counts as a
    hit too.  Coming within :data:`LABEL_GAP` of a label already placed
    counts as :data:`LABEL_CLASH` hits: two labels on top of each other read
    worse than a label crossing a line.  Sizes are estimated at
    ``rpr3.plot.postures.POSTURE_SCALE_IN``, so the choice does not depend on the renderer.
    Examples
    --------
    >>> placer = LabelPlacer([0j, 4 + 0j, 4j])
    >>> placer.place([(2 + 1j, "center", "center", 0.0), (10 + 10j, "left", "bottom", 0.5)], (0.5, 0.5))[:3]
    ((10+10j), 'left', 'bottom')
    """

    def __init__(self, platform: Sequence[complex]) -> None:
        self.segments: list[tuple[complex, complex]] = []
        self.boxes: list[Box] = []
        self.labels: list[Box] = []
        self.platform = list(platform)

    def hits(self, box: Box) -> int:
        pad = 0.08
        grown = (box[0] - pad, box[1] - pad, box[2] + pad, box[3] + pad)
        n = sum(segment_hits_box(p, q, grown) for p, q in self.segments)
        n += sum(boxes_overlap(grown, b) for b in self.boxes)
        apart = (box[0] - LABEL_GAP, box[1] - LABEL_GAP, box[2] + LABEL_GAP, box[3] + LABEL_GAP)
        n += LABEL_CLASH * sum(boxes_overlap(apart, b) for b in self.labels)
        centre = complex((box[0] + box[2]) / 2, (box[1] + box[3]) / 2)
        return n + inside_triangle(centre, self.platform)

    def place(
        self, candidates: Sequence[tuple[complex, str, str, float]], size: tuple[float, float]
    ) -> tuple[complex, str, str, Box]:
        """Best of ``(position, ha, va, preference)``: fewest hits, then lowest
        preference, then first listed."""
        scored = []
        for i, (at, ha, va, pref) in enumerate(candidates):
            box = text_box(at, ha, va, size)
            scored.append((self.hits(box), pref, i, at, ha, va, box))
        _, _, _, at, ha, va, box = min(scored)
        self.labels.append(box)
        return at, ha, va, box
