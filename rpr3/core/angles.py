"""Angles in degrees, in one convention: ``(-180, 180]``.

Examples
--------
>>> degrees_of(-1 + 0j), degrees_of(1j), degrees_of(-1 - 1e-300j)
(180.0, 90.0, 180.0)
"""

from __future__ import annotations

import cmath
import math
from typing import TYPE_CHECKING, SupportsFloat

from flint import arb

if TYPE_CHECKING:  # pragma: no cover
    from flint import acb

__all__ = ["degrees_of", "normalize_degrees", "angle_gap", "circle_alpha", "degrees_ball", "ball_degrees"]


def normalize_degrees(angle: float) -> float:
    """``angle`` (degrees) moved into ``(-180, 180]``; ``-0.0`` becomes ``0.0``."""
    a = math.fmod(angle, 360.0)
    if a <= -180.0:
        a += 360.0
    elif a > 180.0:
        a -= 360.0
    return a + 0.0


def degrees_of(z: complex) -> float:
    """``arg z`` in degrees, in ``(-180, 180]``."""
    return normalize_degrees(math.degrees(cmath.phase(z)))


def angle_gap(a: SupportsFloat | str, b: SupportsFloat | str) -> float:
    """``a - b`` (degrees: numbers such as floats or Decimals, or decimal strings) reduced to ``(-180, 180]``.

    Examples
    --------
    >>> angle_gap("-379.18", -19.18), angle_gap(170, -170), angle_gap(-170, 10)
    (0.0, -20.0, 180.0)
    """
    return normalize_degrees(float(a) - float(b))


def circle_alpha(t: acb) -> float:
    """The orientation ``alpha = -arg(t)`` of a root ball ``t = cisbar(alpha)``, in degrees in ``(-180, 180]``.

    Examples
    --------
    >>> from flint import acb
    >>> circle_alpha(acb(0, -1))
    90.0
    """
    return normalize_degrees(-math.degrees(float(t.arg().mid())))


def degrees_ball(angle: arb) -> arb:
    """An angle ball (radians) in degrees, moved into ``(-180, 180]`` by a whole number of turns (exactly).

    Examples
    --------
    >>> degrees_ball(7 * arb.pi() / 2).contains(-90)
    True
    """
    deg = angle * 180 / arb.pi()
    turns = math.floor((float(deg.mid()) + 180.0) / 360.0)
    deg = deg - 360 * turns
    if deg.upper() <= -180:  # the midpoint sat at the seam: move into the half-open range
        deg += 360
    return deg


def ball_degrees(angle: arb) -> float:
    """The midpoint of :func:`degrees_ball` as a float in the convention of :func:`normalize_degrees`.

    For display and for reports whose error bound is given separately.

    Examples
    --------
    >>> round(ball_degrees(-arb.pi() / 2), 9), ball_degrees(arb(0))
    (-90.0, 0.0)
    """
    return normalize_degrees(float(degrees_ball(angle).mid()))
