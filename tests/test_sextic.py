"""The closed-form sextic: an element of the ideal, self-inversive, with the stated coefficients."""
from __future__ import annotations

import numpy as np
import sympy
from hypothesis import given, settings
from sympy import QQ_I, Poly

from geometry_strategies import geometry_and_legs
from rpr3.exact.groebner import reduced_basis
from rpr3.core.designs import GENERAL_GEOMETRY, GENERAL_LEGS
from rpr3.core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY
from rpr3.core.ideal import VARIABLES, position_ideal
from rpr3.exact.selfinversive import self_inversive_factor
from rpr3.exact.sextic import LEG_MONOMIALS, leading_coefficient, sextic_parts, sextic_tensor, unimodular_factor

T = VARIABLES[-1]


def as_poly(f) -> Poly:
    return Poly(f.as_expr(T), T, domain=QQ_I)


@settings(max_examples=15, deadline=None)
@given(geometry_and_legs())
def test_sextic_is_in_the_ideal_and_self_inversive(case) -> None:
    geometry, legs = case
    S = sextic_parts(legs, geometry).sextic
    basis = reduced_basis(position_ideal(legs, geometry), method="sympy")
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
