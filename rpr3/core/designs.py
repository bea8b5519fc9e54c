"""Manipulators beyond the paper's: six assembly modes, a singular pose, a non-separating case.

Each entry is a :class:`~rpr3.core.geometry.Geometry` with a triple of legs; the
claims in the comments are checked exactly in ``tests/test_gallery.py``.

Examples
--------
>>> from rpr3.certify.counting import count_real_postures
>>> count_real_postures(SIX_MODE_LEGS, geometry=SIX_MODE_GEOMETRY).count
6
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from fractions import Fraction

from ..errors import InputError
from .geometry import GEOMETRIES, Geometry, geometry_from_dict, load_geometry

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
    "NAMED",
    "as_geometry",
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


#: Every design the package knows by name (the paper's, the literature's and the ones above).
NAMED: dict[str, Geometry] = {**GEOMETRIES, **{name: g for name, (g, _) in DESIGNS.items()}}


def as_geometry(value: object) -> Geometry:
    """The one resolver of a design: a :class:`~rpr3.core.geometry.Geometry`, a name of :data:`NAMED`, a file or a dict.

    A string is a name when it is one of :data:`NAMED`, else the path of a
    geometry JSON file (:func:`rpr3.core.geometry.load_geometry`).

    Raises
    ------
    InputError
        For an unknown name, an unreadable or malformed file, or anything else.

    Examples
    --------
    >>> as_geometry("six-mode") is SIX_MODE_GEOMETRY, as_geometry("paper").B
    (True, QI('6'))
    >>> as_geometry({"base": {"A": 0, "B": 6, "C": "8*I"}, "platform": {"a": 0, "b": 3, "c": "4*I"}}) == NAMED["paper"]
    True
    >>> as_geometry("no-such-design")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: unknown geometry 'no-such-design' (not a name, and no such file); known: paper, ...
    """
    if isinstance(value, Geometry):
        return value
    if isinstance(value, str):
        if value in NAMED:
            return NAMED[value]
        if os.path.isfile(value):
            return load_geometry(value)
        raise InputError(f"unknown geometry {value!r:.60} (not a name, and no such file); known: {', '.join(NAMED)}")
    if isinstance(value, Mapping):
        return geometry_from_dict(value)
    raise InputError(
        f"geometry must be a Geometry, a name ({', '.join(NAMED)}), a file or a dict, got {type(value).__name__}"
    )
