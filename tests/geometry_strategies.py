"""Hypothesis strategies for random rational 3-RPR geometries and legs (shared by the tests)."""
from __future__ import annotations

import cmath
import math

from hypothesis import strategies as st
from sympy import Rational

from rpr3.core.geometry import Geometry


def _gaussian(bound: int) -> st.SearchStrategy:
    return st.tuples(st.integers(-bound, bound), st.integers(-bound, bound)).map(lambda p: complex(*p))


def _triangle(p: complex, q: complex, r: complex) -> bool:
    return abs(((q - p).conjugate() * (r - p)).imag) >= 1


#: Gaussian-integer joints, ``A = 0``, base in [-8, 8]^2, platform in [-4, 4]^2, neither collinear.
geometries = st.tuples(_gaussian(8), _gaussian(8), _gaussian(4), _gaussian(4), _gaussian(4)).filter(
    lambda j: _triangle(0j, j[0], j[1]) and _triangle(*j[2:])).map(lambda j: Geometry(0, *j))


@st.composite
def geometry_and_legs(draw: st.DrawFn) -> tuple[Geometry, tuple[Rational, Rational, Rational]]:
    """A geometry and the legs of a random pose, rounded to two decimals (so real postures are likely)."""
    g = draw(geometries)
    pos = complex(draw(st.integers(-60, 60)), draw(st.integers(-60, 60))) / 10
    w = cmath.exp(1j * math.radians(draw(st.integers(-180, 180))))
    base = [complex(k) for k in g.base]
    plat = [complex(k) for k in g.platform]
    legs = [max(round(abs(pos + (p - plat[0]) * w - b), 2), 0.25) for p, b in zip(plat, base)]
    return g, tuple(Rational(str(s)) for s in legs)
