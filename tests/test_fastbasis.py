"""The closed-form shape basis equals sympy's reduced lex basis, or hands over to it."""
from __future__ import annotations

import pytest
import sympy
from geometry_strategies import geometry_and_legs
from hypothesis import given, settings
from sympy import QQ_I, groebner

from rpr3.algebra.gausspoly import GaussPoly
from rpr3.algebra.groebner import METHODS, eliminate, reduced_basis
from rpr3.algebra.shape import NotInShapePosition, ShapeBasis, shape_basis, split_spurious
from rpr3.certify.postures import solve
from rpr3.core.designs import (
    GENERAL_GEOMETRY,
    GENERAL_LEGS,
    NON_SEPARATING_GEOMETRY,
    NON_SEPARATING_LEGS,
    SINGULAR_GEOMETRY,
    SINGULAR_LEGS,
    SIX_MODE_GEOMETRY,
    SIX_MODE_LEGS,
    TEN_DIGIT_LEGS,
    TRANSLATION_GEOMETRY,
    TRANSLATION_LEGS,
)
from rpr3.core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY
from rpr3.core.ideal import VARIABLES, position_ideal

CASES = {
    "paper example 1": (PAPER_GEOMETRY, PAPER_EXAMPLES["example1"]),
    "paper example 2": (PAPER_GEOMETRY, PAPER_EXAMPLES["example2"]),
    "general": (GENERAL_GEOMETRY, GENERAL_LEGS),
    "ten-digit legs": (GENERAL_GEOMETRY, TEN_DIGIT_LEGS),
    "six modes": (SIX_MODE_GEOMETRY, SIX_MODE_LEGS),
    "singular (double root)": (SINGULAR_GEOMETRY, SINGULAR_LEGS),
}


def sympy_basis(geometry, legs) -> sympy.GroebnerBasis:
    return groebner(position_ideal(legs, geometry=geometry).exprs(), *VARIABLES, order="lex", domain=QQ_I)


@pytest.mark.parametrize("name", CASES)
def test_fast_basis_is_sympys(name: str) -> None:
    geometry, legs = CASES[name]
    fast = shape_basis(position_ideal(legs, geometry=geometry)).groebner()
    ref = sympy_basis(geometry, legs)
    assert fast == ref
    assert fast.exprs == ref.exprs and fast.polys == ref.polys
    assert fast.is_zero_dimensional


@settings(max_examples=25, deadline=None)
@given(geometry_and_legs())
def test_reduced_basis_agrees_on_random_geometries(case) -> None:
    geometry, legs = case
    assert reduced_basis(position_ideal(legs, geometry=geometry)) == sympy_basis(geometry, legs)


def test_paper_case_splits_off_the_spurious_quadratic() -> None:
    B = shape_basis(position_ideal(PAPER_EXAMPLES["example1"]))
    assert B.eliminant.degree() == 4 and B.spurious.degree() == 2


def test_a_double_root_stays_on_the_fast_route() -> None:
    e = eliminate(position_ideal(SINGULAR_LEGS, geometry=SINGULAR_GEOMETRY))
    assert e.method == "fast" and e.fallback_reason is None
    assert sympy.sqf_part(e.eliminant).degree() == e.eliminant.degree() - 1


def test_non_separating_falls_back_to_sympy() -> None:
    ideal = position_ideal(NON_SEPARATING_LEGS, geometry=NON_SEPARATING_GEOMETRY)
    with pytest.raises(NotInShapePosition, match="does not separate"):
        shape_basis(ideal)
    e = eliminate(ideal)
    assert e.method == "sympy" and "separate" in e.fallback_reason
    assert e.basis == sympy_basis(NON_SEPARATING_GEOMETRY, NON_SEPARATING_LEGS)
    assert e.eliminant.degree() == 5 and len(e.variety) == 6


def test_positive_dimensional_falls_back_to_sympy() -> None:
    e = eliminate(position_ideal(TRANSLATION_LEGS, geometry=TRANSLATION_GEOMETRY))
    assert e.method == "sympy" and e.fallback_reason is not None
    assert e.status == "positive-dimensional" and not e.basis.is_zero_dimensional


def test_inconsistent_shape_basis_is_the_unit_ideal() -> None:
    # All roots of S spurious would mean I = <1>; the representation must then be sympy's [1].
    parts = shape_basis(position_ideal(GENERAL_LEGS, geometry=GENERAL_GEOMETRY)).parts
    unit = ShapeBasis(eliminant=GaussPoly.const(1), coordinates=(), spurious=parts.sextic.monic(), parts=parts)
    assert unit.groebner() == groebner([1], *VARIABLES, order="lex", domain=QQ_I)


def test_split_spurious_collects_multiplicities() -> None:
    t = GaussPoly.gen()
    S1, S2 = split_spurious((t - 2) * (t - 2) * (t - 2) * (t + 1), (t - 2) * (t - 5))
    assert t + 1 == S1 and (t - 2) * (t - 2) * (t - 2) == S2


def test_methods_give_the_same_solution() -> None:
    assert METHODS == ("fast", "sympy")
    geometry, legs = CASES["paper example 2"]
    fast, slow = solve(legs, geometry=geometry), solve(legs, method="sympy", geometry=geometry)
    assert fast.shape.method == "closed form" and slow.shape.method.startswith("buchberger")
    flat = [a for p in fast.postures for a in p.angles]
    assert flat == pytest.approx([a for p in slow.postures for a in p.angles], abs=1e-9)
    with pytest.raises(ValueError):
        reduced_basis(position_ideal(PAPER_EXAMPLES["example1"]), method="buchberger")
