"""Point counts on the quotient algebra (the fallback of the exact count)."""
from __future__ import annotations

import sympy

from rpr3.algebra.groebner import reduced_basis
from rpr3.certify.quotient import point_count, real_point_count, standard_monomials
from rpr3.core.designs import NON_SEPARATING_GEOMETRY, NON_SEPARATING_LEGS, SINGULAR_GEOMETRY, SINGULAR_LEGS
from rpr3.core.geometry import PAPER_EXAMPLES
from rpr3.core.ideal import position_ideal


def test_standard_monomials_and_point_count_of_a_non_radical_ideal() -> None:
    x, y = sympy.symbols("x y")
    G = sympy.groebner([x**2, y - x], x, y, order="lex")
    assert standard_monomials(G) == [(0, 0), (0, 1)]
    assert point_count(G) == 1


def test_real_point_counts() -> None:
    assert real_point_count(reduced_basis(position_ideal(PAPER_EXAMPLES["example2"]))) == 4
    ideal = position_ideal(NON_SEPARATING_LEGS, geometry=NON_SEPARATING_GEOMETRY)
    assert point_count(reduced_basis(ideal)) == 6
    assert real_point_count(reduced_basis(ideal)) == 4
    assert real_point_count(reduced_basis(position_ideal(SINGULAR_LEGS, geometry=SINGULAR_GEOMETRY))) == 3
