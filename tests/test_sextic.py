"""The closed-form sextic: an element of the ideal, self-inversive, with the stated coefficients."""
from __future__ import annotations

from fractions import Fraction

import numpy as np
import sympy
from geometry_strategies import geometry_and_legs
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from sympy import QQ_I, Poly

from rpr3.algebra.gausspoly import GaussPoly, gaussian_parts
from rpr3.algebra.groebner import reduced_basis
from rpr3.algebra.selfinversive import self_inversive_factor
from rpr3.algebra.sextic import (
    LEG_MONOMIALS,
    congruence_rotation,
    leading_coefficient,
    sextic_parts,
    sextic_tensor,
    unimodular_factor,
)
from rpr3.core.designs import GENERAL_GEOMETRY, GENERAL_LEGS
from rpr3.core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY, Geometry
from rpr3.core.ideal import VARIABLES, position_ideal
from rpr3.core.numbers import QI, qi_to_sympy

T = VARIABLES[-1]


def _cramer_sextic(t, p, d, cp, cd, ua, ub, uc):
    """``S = N_x N_y - u_a t D**2`` by Cramer's rule as in the module docstring, in sympy (a reference)."""
    P = [cp[k] * t - cd[k] for k in range(2)]
    q = [p[k] - d[k] * t for k in range(2)]
    c = [(ua - u) * t + q[k] * P[k] for k, u in enumerate((ub, uc))]
    D = P[0] * q[1] - P[1] * q[0]
    Nx = c[0] * q[1] - c[1] * q[0]
    Ny = P[0] * c[1] - P[1] * c[0]
    return Nx * Ny - ua * t * D * D


def as_poly(f) -> Poly:
    return Poly(f.as_expr(T), T, domain=QQ_I)


@settings(max_examples=15, deadline=None)
@given(geometry_and_legs())
def test_sextic_is_in_the_ideal_and_self_inversive(case) -> None:
    geometry, legs = case
    S = sextic_parts(legs, geometry).sextic
    basis = reduced_basis(position_ideal(legs, geometry=geometry), method="sympy")
    assert basis.reduce(S.as_expr(T))[1] == 0
    assert S.degree() == 6 and S.conjugate_reciprocal() == S
    assert sympy.expand(as_poly(S).LC() - leading_coefficient(geometry)) == 0
    assert self_inversive_factor(as_poly(S).monic()) == unimodular_factor(geometry)


def test_paper_case_is_real_and_general_case_is_not() -> None:
    assert unimodular_factor(PAPER_GEOMETRY) == 1
    S = as_poly(sextic_parts(PAPER_EXAMPLES["example1"], PAPER_GEOMETRY).sextic)
    assert all(sympy.im(c) == 0 for c in S.all_coeffs())
    assert unimodular_factor(GENERAL_GEOMETRY) != 1
    assert abs(complex(unimodular_factor(GENERAL_GEOMETRY))) == 1


def test_tensor_gives_the_numeric_coefficients() -> None:
    T6 = sextic_tensor(GENERAL_GEOMETRY)
    u = np.array([float(s) ** 2 for s in GENERAL_LEGS])
    mono = np.array([np.prod(u ** np.array(e)) for e in LEG_MONOMIALS])
    exact = [complex(float(a), float(b)) for a, b in sextic_parts(GENERAL_LEGS, GENERAL_GEOMETRY).sextic.coeffs()]
    assert np.allclose(mono @ T6, exact, rtol=1e-12)


@settings(max_examples=10, deadline=None)
@given(st.lists(st.fractions(min_value=-20, max_value=20, max_denominator=7), min_size=4, max_size=4))
def test_tensor_entries_are_the_exact_coefficients_correctly_rounded(xs) -> None:
    """Each entry is the coefficient of ``t**k u**m`` of S expanded symbolically (sympy), rounded once."""
    geometry = Geometry(0, 16, QI(0, 10), 0, QI(xs[0] + 17, xs[1]), QI(xs[2] + 13, abs(xs[3]) + 16))
    t, ua, ub, uc = sympy.symbols("t u_a u_b u_c")
    p = tuple(qi_to_sympy(z) for z in (geometry.p_ab, geometry.p_ac))
    d = tuple(qi_to_sympy(z) for z in (geometry.d_ab, geometry.d_ac))
    conj = sympy.conjugate
    S = _cramer_sextic(t, p, d, tuple(conj(z) for z in p), tuple(conj(z) for z in d), ua, ub, uc)
    T = sextic_tensor(geometry)
    row = {e: m for m, e in enumerate(LEG_MONOMIALS)}
    seen = 0
    for (k, *legs), c in Poly(sympy.expand(S), t, ua, ub, uc).terms():
        re, im = (Fraction(int(x.p), int(x.q)) for x in c.as_real_imag())
        assert T[row[tuple(legs)], k] == complex(float(re), float(im))
        seen += 1
    assert seen == np.count_nonzero(T)


@settings(max_examples=12, deadline=None)
@given(st.tuples(*(st.integers(-9, 9) for _ in range(4))), st.tuples(st.integers(-4, 4), st.integers(-4, 4)),
       st.tuples(st.integers(-3, 3), st.integers(1, 3)), st.tuples(*(st.integers(1, 9) for _ in range(3))))
def test_congruent_designs_have_the_double_root_t0(base, shift, turn, legs) -> None:
    """Base ``A, B, C``, platform = base turned by ``w0`` (a rational point of the circle) and shifted.

    ``(t - t0)**2`` divides ``S`` exactly for any legs (``t0 = conj(w0)``), and the reduced tensor gives
    the coefficients of ``t0 S / (t - t0)**2``.
    """
    A, B, C = QI(0), QI(base[0], base[1]), QI(base[2], base[3])
    assume(B != 0 and C != 0 and B != C)
    p, q = turn
    w0 = QI(p * p - q * q, 2 * p * q) / (p * p + q * q)
    offset = QI(*shift)
    geometry = Geometry(A, B, C, *(k * w0.conjugate() + offset for k in (A, B, C)))
    t0 = congruence_rotation(geometry)
    assert t0 == w0.conjugate()
    S = sextic_parts(legs, geometry).sextic
    factor = (GaussPoly.gen() - GaussPoly.const(t0)) * (GaussPoly.gen() - GaussPoly.const(t0))
    quotient, remainder = S.divrem(factor)
    assert remainder.is_zero()
    u = np.array([float(s) ** 2 for s in legs])
    mono = np.array([np.prod(u ** np.array(e)) for e in LEG_MONOMIALS])
    expected = [complex(float(a), float(b)) for a, b in quotient.scale(*gaussian_parts(t0)).coeffs()]
    assert np.allclose(mono @ sextic_tensor(geometry, reduced=True), expected, rtol=1e-12, atol=1e-9)
    # A platform similar but not congruent to the base has no such root on the circle.
    scaled = Geometry(A, B, C, *(2 * k * w0.conjugate() + offset for k in (A, B, C)))
    assert congruence_rotation(scaled) is None
