"""The TikZ code of the paper's Figs. 3 and 4, read back.

Each leg is drawn by 13 strokes (:data:`LEG_STROKES`) at one direction, the
value most of its strokes along the leg use (:func:`direction_of`); the
platform is placed from two rounded angles (:func:`drawn_platform`), so its
joints may be off by what rounding explains (:func:`vertex_tolerance`).
"""

from __future__ import annotations

import cmath
import math
import re
from collections.abc import Mapping, Sequence
from decimal import Decimal
from typing import Any

from ..core.convert import rational_to_fraction
from ..core.decimals import DEGREE_DIGITS
from ..core.geometry import PAPER_GEOMETRY, Geometry
from ..core.numbers import gaussian, gaussian_to_complex
from ..errors import InputError
from .examples import LEGS
from .matching import posture_distance

__all__ = [
    "LEG_STROKES",
    "vertex_tolerance",
    "drawn_platform",
    "polar",
    "mod360_degrees",
    "same_angle",
    "direction_of",
    "subfigure_posture",
]

#: The 13 angles of a leg drawing, in the transcription's order, with their
#: offset from the leg direction: cylinder line, two cylinder sides (start,
#: perpendicular step, side), piston rod (start, end), two piston-head ticks.
LEG_STROKES = (
    ("cylinder line", 0),
    ("cylinder side +90, start", 0),
    ("cylinder side +90, step", 90),
    ("cylinder side +90, side", 0),
    ("cylinder side -90, start", 0),
    ("cylinder side -90, step", -90),
    ("cylinder side -90, side", 0),
    ("piston rod, start", 0),
    ("piston rod, direction", 0),
    ("piston head +90, start", 0),
    ("piston head +90, tick", 90),
    ("piston head -90, start", 0),
    ("piston head -90, tick", -90),
)


def vertex_tolerance(
    legs: Sequence[Any], geometry: Geometry = PAPER_GEOMETRY, digits: int = DEGREE_DIGITS
) -> tuple[float, float, float]:
    """How far a drawn platform joint may be from the recomputed one.

    The paper draws ``O_a = s_a cis(theta_a)``, ``O_k = O_a + (k - a)
    cis(alpha)`` from angles rounded to ``digits`` decimals, i.e. wrong by at
    most ``e = 0.5 * 10**-digits`` degrees each.  A rotation by ``e`` moves a
    point at distance ``l`` by at most ``l * e * pi / 180``, so the drawn joint
    ``O_k`` is within ``(s_a + |k - a|) * e * pi / 180`` of the true one; the
    bound adds ``1e-6`` for the 8 significant digits the paper prints.

    Examples
    --------
    >>> [f"{t:.2e}" for t in vertex_tolerance([2, "7/2", "5/2"])]
    ['1.76e-04', '4.37e-04', '5.25e-04']
    """
    e = 0.5 * 10.0**-digits * math.pi / 180
    s_a = float(rational_to_fraction(gaussian(legs[0])))
    offsets = [abs(gaussian_to_complex(p - geometry.a)) for p in geometry.platform]
    return tuple((s_a + d) * e + 1e-6 for d in offsets)  # type: ignore[return-value]


def drawn_platform(
    theta_a: Any, alpha: Any, legs: Sequence[Any], geometry: Geometry = PAPER_GEOMETRY
) -> tuple[complex, complex, complex]:
    """The platform joints as the paper's TikZ places them, from two angles in degrees.

    ``O_a = A + s_a cis(theta_a)`` and ``O_k = O_a + (k - a) cis(alpha)``:
    the construction that reproduces the printed polygons of Figs. 3 and 4
    from the printed, rounded, angles.

    Examples
    --------
    >>> [f"{z.real:.7f},{z.imag:.7f}" for z in drawn_platform("60.75", "19.18", [2, "7/2", "5/2"])]
    ['0.9772425,1.7449920', '3.8107158,2.7306029', '-0.3369054,5.5229564']
    """
    s_a = float(rational_to_fraction(gaussian(legs[0])))
    o_a = gaussian_to_complex(geometry.A) + s_a * cmath.exp(1j * math.radians(float(theta_a)))
    turn = cmath.exp(1j * math.radians(float(alpha)))
    return tuple(o_a + gaussian_to_complex(p - geometry.a) * turn for p in geometry.platform)  # type: ignore[return-value]


def polar(text: str) -> tuple[str, str, str | None]:
    """``"(128.72:3.5) shifted (6,0)"`` -> ``("128.72", "3.5", "(6,0)")``.

    Raises
    ------
    InputError
        If ``text`` is not a TikZ polar point.

    Examples
    --------
    >>> polar("(128.72:3.5) shifted (6,0)"), polar("(60.75:2)")
    (('128.72', '3.5', '(6,0)'), ('60.75', '2', None))
    """
    m = re.match(r"^\((-?[\d.]+):([\d.]+)\)(?:\s+shifted\s+(\(-?[\d.]+,-?[\d.]+\)))?$", text.strip())
    if not m:
        raise InputError(f"not a TikZ polar point: {text!r}")
    return m.group(1), m.group(2), m.group(3)


def mod360_degrees(printed: str, true: float) -> float:
    """``true`` moved by a multiple of 360 to the branch of ``printed``.

    Examples
    --------
    >>> mod360_degrees("-187.75", 172.25)
    -187.75
    """
    return true + 360 * round((float(printed) - true) / 360)


def same_angle(a: str, b: Decimal) -> bool:
    """Whether the decimal ``a`` and ``b`` are the same angle, exactly, modulo 360.

    Examples
    --------
    >>> same_angle("-187.75", Decimal("172.25")), same_angle("90", Decimal("90.01"))
    (True, False)
    """
    return (Decimal(a) - b) % 360 == 0


def direction_of(drawn: Sequence[str]) -> str:
    """The direction a leg is drawn at: the most common of its strokes along the leg.

    Examples
    --------
    >>> direction_of(["10"] + ["10", "100", "10"] * 2 + ["10", "11"] + ["10", "100"] * 2)
    '10'
    """
    along = [d for d, (_, off) in zip(drawn, LEG_STROKES) if off == 0]
    return max(dict.fromkeys(along), key=lambda d: sum(Decimal(x) == Decimal(d) for x in along))


def subfigure_posture(fig: Mapping[str, Any], postures: Sequence[Any]) -> int:
    """The recomputed posture a TikZ subfigure draws, by its drawn leg and edge angles.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> subfigure_posture(values["example1"]["figure_tikz"][1], sols["example1"].postures)
    1
    """
    drawn = [fig["leg_angles"][k][0] for k in LEGS] + [fig["platform_edges"][0][0]]
    return min(range(len(postures)), key=lambda j: posture_distance(drawn, postures[j]))
