"""The optimised closed form (Gaussian-integer division by D, no linear solve) is sympy's basis.

``shape_basis_of`` is called directly, so that a :class:`NotInShapePosition`
cannot hide a disagreement behind the Buchberger fallback; the geometries
have rational, not only integer, joints, and the legs up to thirty digits.
"""
from __future__ import annotations

from fractions import Fraction

import pytest
from flint import fmpq
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from sympy import QQ_I, groebner

from rpr3.algebra.gausspoly import GaussPoly
from rpr3.algebra.shape import NotInShapePosition, _over_d, shape_basis_of
from rpr3.core.geometry import Geometry
from rpr3.core.ideal import VARIABLES, position_ideal
from rpr3.core.numbers import QI
from rpr3.errors import InputError

_coord = st.fractions(min_value=-8, max_value=8, max_denominator=12)
_leg = st.fractions(min_value=Fraction(1, 4), max_value=12, max_denominator=10**30)


@st.composite
def rational_cases(draw: st.DrawFn) -> tuple[Geometry, tuple[Fraction, ...]]:
    joints = [QI(draw(_coord), draw(_coord)) for _ in range(5)]
    try:
        geometry = Geometry(0, *joints)
    except InputError:
        assume(False)
    return geometry, tuple(draw(_leg) for _ in range(3))


def _same_as_sympy(geometry: Geometry, legs: tuple) -> None:
    try:
        fast = shape_basis_of(legs, geometry)
    except NotInShapePosition:
        assume(False)
        return
    ref = groebner(position_ideal(legs, geometry=geometry).exprs(), *VARIABLES, order="lex", domain=QQ_I)
    assert fast.groebner() == ref


@settings(max_examples=20, deadline=None)
@given(rational_cases())
def test_shape_basis_of_is_sympys_on_random_rational_geometries(case) -> None:
    _same_as_sympy(*case)


def test_degenerate_d_takes_the_linear_solve() -> None:
    # conj(p_b) d_c = conj(p_c) d_b: the t**2 coefficient of D vanishes.
    geometry = Geometry(0, 3, "-3*I", 0, 2, "2*I")
    legs = (Fraction(2), Fraction(5, 2), Fraction(3))
    assert shape_basis_of(legs, geometry).parts.d.degree() < 2
    _same_as_sympy(geometry, legs)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.integers(-9, 9), st.integers(-9, 9)), min_size=3, max_size=3),
       st.lists(st.tuples(st.integers(-99, 99), st.integers(-99, 99)), min_size=4, max_size=7),
       st.lists(st.tuples(st.integers(-99, 99), st.integers(-99, 99)), min_size=1, max_size=4))
def test_over_d_divides_modulo_e(d, e, g) -> None:
    D, E, G = (GaussPoly.from_coeffs([(fmpq(a), fmpq(b)) for a, b in c]) for c in (d, e, g))
    assume(D.degree() == 2 and E.degree() >= 3)
    quotients = _over_d([G], D, E)
    if quotients is None:
        assert D.gcd(E).degree() > 0
    else:
        (w,) = quotients
        assert w.degree() < E.degree() and (w * D - G).rem(E).is_zero()


@pytest.mark.parametrize("m", [[(1, 0), (0, 0), (1, 0)], [(2, 1), (-1, 3), (0, 1), (1, 0)]])
def test_divrem_and_invmod(m) -> None:
    t = GaussPoly.gen()
    M = GaussPoly.from_coeffs([(fmpq(a), fmpq(b)) for a, b in m])
    f = (t + GaussPoly.const((3, -2))) * t * t * t + GaussPoly.const((1, 5))
    q, r = f.divrem(M.monic())
    assert q * M.monic() + r == f and r.degree() < M.degree()
    inverse = f.invmod(M.monic())
    assert inverse is None or (inverse * f).rem(M.monic()) == GaussPoly.const(1)
