"""Manipulators beyond the paper's: six assembly modes, a singular pose, a non-separating case.

Each entry is a :class:`~rpr3.core.geometry.Geometry` with a triple of legs; the
claims in the comments are checked exactly in ``tests/test_gallery.py``.

Examples
--------
>>> from rpr3.certify.counting import count_real_postures
>>> count_real_postures(SIX_MODE_LEGS, SIX_MODE_GEOMETRY).count
6
"""

from __future__ import annotations

from fractions import Fraction

from ..errors import InputError
from .geometry import GEOMETRIES, Geometry

__all__ = [
    "SIX_MODE_GEOMETRY",
    "SIX_MODE_LEGS",
    "SINGULAR_GEOMETRY",
    "SINGULAR_LEGS",
    "NON_SEPARATING_GEOMETRY",
    "NON_SEPARATING_LEGS",
    "GENERAL_GEOMETRY",
    "GENERAL_LEGS",
    "TEN_DIGIT_LEGS",
    "TRANSLATION_GEOMETRY",
    "TRANSLATION_LEGS",
    "DESIGNS",
    "geometry_named",
]

#: Six real assembly modes, all simple.  Found by scanning integer legs with
#: :func:`rpr3.numeric.batch.count_batch` near the classical six-solution example of
#: Gosselin, Sefrioui and Richard (1992), rounded to integers, then checked exactly.
SIX_MODE_GEOMETRY = Geometry(A=0, B=16, C="10*I", a=0, b=17, c="13+16*I")
SIX_MODE_LEGS = (15, 16, 17)

#: Three real postures, one of them singular (a double root of the eliminant at cisbar_alpha = 1).
SINGULAR_GEOMETRY = Geometry(A=-3, B="-3-4*I", C="-4*I", a=1, b="6/5+8/5*I", c="2*I")
SINGULAR_LEGS = (4, 7, 6)

#: Two postures share the orientation cisbar_alpha = 1, so the eliminant has degree
#: five for six solutions, and the reduced basis is not in shape form.
NON_SEPARATING_GEOMETRY = Geometry(A=0, B=6, C="-4+3*I", a=0, b=2, c="3*I")
NON_SEPARATING_LEGS = (3, 5, 5)

#: A general geometry, without symmetry, with six complex solutions and two real ones.
GENERAL_GEOMETRY = Geometry(A=0, B=7, C="2+5*I", a="1/3", b="3-I", c="1+2*I")
GENERAL_LEGS = (Fraction(5, 2), 3, Fraction(7, 2))
#: Legs with ten significant digits, for the benchmark of exact arithmetic.
TEN_DIGIT_LEGS = (Fraction(1234567891, 10**9), Fraction(2718281828, 10**9), Fraction(3141592653, 10**9))

#: With the platform congruent to the base and equal legs the platform can translate
#: on a circle (a positive-dimensional ideal).
TRANSLATION_GEOMETRY = Geometry(A=0, B=6, C="8*I", a=0, b=6, c="8*I")
TRANSLATION_LEGS = (5, 5, 5)

#: The designs by the name the command line knows them (``--geometry six-mode``),
#: each with the legs that show its feature.
DESIGNS: dict[str, tuple[Geometry, tuple[int | Fraction, ...]]] = {
    "six-mode": (SIX_MODE_GEOMETRY, SIX_MODE_LEGS),
    "singular": (SINGULAR_GEOMETRY, SINGULAR_LEGS),
    "non-separating": (NON_SEPARATING_GEOMETRY, NON_SEPARATING_LEGS),
    "general": (GENERAL_GEOMETRY, GENERAL_LEGS),
}


def geometry_named(name: str) -> Geometry:
    """A geometry by name: one of :data:`rpr3.core.geometry.GEOMETRIES` or of :data:`DESIGNS`.

    Examples
    --------
    >>> geometry_named("six-mode") is SIX_MODE_GEOMETRY, geometry_named("paper").B
    (True, QI('6'))
    """
    if name in GEOMETRIES:
        return GEOMETRIES[name]
    if name in DESIGNS:
        return DESIGNS[name][0]
    raise InputError(f"unknown geometry {name!r:.60}; known: {', '.join([*GEOMETRIES, *DESIGNS])}")
