"""The exact count of real assembly modes, and the symmetry behind self-inversive eliminants."""
from __future__ import annotations

import json

import pytest
import sympy
from geometry_strategies import geometry_and_legs
from hypothesis import given, settings

from rpr3.algebra.groebner import reduced_basis
from rpr3.certify.counting import conjugation_symmetry, count_real_postures, is_shape_basis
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
    TRANSLATION_GEOMETRY,
    TRANSLATION_LEGS,
)
from rpr3.core.geometry import PAPER_EXAMPLES
from rpr3.core.ideal import position_ideal


@settings(max_examples=20, deadline=None)
@given(geometry_and_legs())
def test_count_equals_the_real_postures_of_solve(case) -> None:
    geometry, legs = case
    count = count_real_postures(legs, geometry=geometry)
    solution = solve(legs, geometry=geometry)
    assert count.status == solution.status
    if count.count is None:
        assert solution.status == "positive-dimensional" and not solution.postures
        return
    assert count.count == len(solution.postures)
    if count.separating:
        assert count.count == len(count.circle_roots)
        assert count.singular == sum(p.singular for p in solution.postures)
    assert conjugation_symmetry(position_ideal(legs, geometry=geometry)) == (2, 3, 0, 1, 4, 5, 6, 7)


def test_singular_geometry_has_a_double_root_at_alpha_zero() -> None:
    count = count_real_postures(SINGULAR_LEGS, geometry=SINGULAR_GEOMETRY)
    assert (count.count, count.multiplicities, count.singular) == (3, [1, 2, 1], 1)
    assert count.alphas[1] == 0.0 and count.circle_roots[1].interval is None   # t = 1: the Cayley pole
    solution = solve(SINGULAR_LEGS, geometry=SINGULAR_GEOMETRY)
    assert len(solution.postures) == 3 and sum(p.singular for p in solution.postures) == 1


def test_non_separating_case_is_detected_and_counted_on_the_quotient() -> None:
    count = count_real_postures(NON_SEPARATING_LEGS, geometry=NON_SEPARATING_GEOMETRY)
    assert not count.separating and count.method == "quotient algebra"
    assert count.count == 4 == len(solve(NON_SEPARATING_LEGS, geometry=NON_SEPARATING_GEOMETRY).postures)
    assert len(count.circle_roots) == 3 and "do not count them" in count.describe()
    assert not is_shape_basis(reduced_basis(position_ideal(NON_SEPARATING_LEGS, geometry=NON_SEPARATING_GEOMETRY)))


def test_positive_dimensional_has_no_count() -> None:
    count = count_real_postures(TRANSLATION_LEGS, geometry=TRANSLATION_GEOMETRY)
    assert count.status == "positive-dimensional" and count.count is None


def test_unimodular_factor_one_only_in_the_paper_case() -> None:
    paper = count_real_postures(PAPER_EXAMPLES["example2"])
    assert paper.self_inversive_factor == 1 and paper.count == 4
    assert all(sympy.im(c) == 0 for c in paper.eliminant.all_coeffs())
    general = count_real_postures(GENERAL_LEGS, geometry=GENERAL_GEOMETRY)
    assert general.self_inversive_factor != 1
    assert sympy.simplify(abs(general.self_inversive_factor) - 1) == 0


def test_six_modes() -> None:
    count = count_real_postures(SIX_MODE_LEGS, geometry=SIX_MODE_GEOMETRY)
    assert count.count == 6 and count.multiplicities == [1] * 6 and count.singular == 0


def test_json_form() -> None:
    data = json.loads(json.dumps(count_real_postures(SINGULAR_LEGS, geometry=SINGULAR_GEOMETRY).to_dict()))
    assert data["count"] == 3 and [r["multiplicity"] for r in data["circle_roots"]] == [1, 2, 1] and data["separating"]
    assert data["circle_roots_equal_postures"] and data["singular_count"] == 1
    assert [r["alpha"] for r in data["circle_roots"]] == sorted(r["alpha"] for r in data["circle_roots"])


def test_symmetry_is_refused_when_absent() -> None:
    ideal = position_ideal(PAPER_EXAMPLES["example1"])
    broken = type(ideal)(ideal.geometry, ideal.legs, ideal.generators[:2] + ideal.generators[3:])
    with pytest.raises(ValueError):
        conjugation_symmetry(broken)
