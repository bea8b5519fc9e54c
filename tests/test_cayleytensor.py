"""The Cayley tensor: ``P`` straight from the legs, and its counts against the independent reference solver."""
from __future__ import annotations

from fractions import Fraction

import pytest
from flint import fmpq
from geometry_strategies import geometry_and_legs
from hypothesis import given, settings
from hypothesis import strategies as st
from reference_solver import REFERENCE_CASES, reference_count

from rpr3.algebra.sextic import legs_to_fmpq, sextic_parts
from rpr3.certify.cayleytensor import cayley_sextic, separated_circle_count
from rpr3.certify.counting import exact_count
from rpr3.core.designs import SIX_MODE_GEOMETRY, TRANSLATION_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
from rpr3.core.numbers import QI


def _fmpq_legs(legs) -> tuple[fmpq, fmpq, fmpq]:
    return legs_to_fmpq([Fraction(str(s)) for s in legs])


def _ref_joints(geometry: Geometry) -> tuple[tuple, tuple]:
    def pair(z: QI) -> tuple[Fraction, Fraction]:
        return (z.re, z.im)

    return tuple(pair(k) for k in geometry.base), tuple(pair(k) for k in geometry.platform)


@settings(max_examples=25, deadline=None)
@given(geometry_and_legs(), st.fractions(min_value=-20, max_value=20, max_denominator=50))
def test_cayley_sextic_is_the_cayley_transform_of_s(case, tau) -> None:
    """``P(tau) = 2 (tau + i)**6 S((tau - i)/(tau + i))``, evaluated in Q(i) from the coefficients of ``S``."""
    geometry, legs = case
    S = sextic_parts(legs, geometry).sextic
    P = cayley_sextic(_fmpq_legs(legs), geometry)
    z = QI(tau)
    t = (z - QI(0, 1)) / (z + QI(0, 1))
    value, power = QI(0), QI(1)
    for a, b in S.coeffs():
        value, power = value + power * QI(Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))), power * t
    expected = QI(2) * (z + QI(0, 1)) ** 6 * value
    got = P(fmpq(tau.numerator, tau.denominator))
    assert expected == QI(Fraction(int(got.p), int(got.q)))


@settings(max_examples=20, deadline=None)
@given(geometry_and_legs())
def test_count_matches_the_reference_solver_on_random_designs(case) -> None:
    geometry, legs = case
    count = separated_circle_count(_fmpq_legs(legs), geometry)
    if count is not None:
        assert count == reference_count(*_ref_joints(geometry), tuple(Fraction(str(s)) for s in legs))


@pytest.mark.parametrize("case", REFERENCE_CASES, ids=[c.name for c in REFERENCE_CASES])
def test_hard_designs(case) -> None:
    """Near-singular, congruent, non-separating, collinear, scaled: a count only where it is the exact one."""
    geometry = Geometry(*(QI(re, im) for re, im in case.base + case.platform))
    count = separated_circle_count(legs_to_fmpq(case.legs), geometry)
    assert count is None or count == case.count
    assert exact_count(case.legs, geometry=geometry) == case.count


def test_the_root_t_1_is_counted() -> None:
    """Legs of a posture at ``alpha = 0`` (``O_a = -3``): ``S(1) = 0`` and ``deg P`` drops."""
    legs = _fmpq_legs((3, 6, 5))
    assert cayley_sextic(legs, PAPER_GEOMETRY).degree() < 6
    assert separated_circle_count(legs, PAPER_GEOMETRY) == reference_count(
        *_ref_joints(PAPER_GEOMETRY), (Fraction(3), Fraction(6), Fraction(5))
    )


@pytest.mark.parametrize(
    ("geometry", "legs"),
    [
        # Rows the batch kernel flagged on the six-mode design: two roots 3e-6 apart, and extrema of
        # F within 1e-16 .. 3e-15 of zero (unit amplitude), the last two with no root.
        (SIX_MODE_GEOMETRY, (20.96346754217225, 27.234570628460162, 25.33010054997726)),
        (SIX_MODE_GEOMETRY, (12.322794244832924, 2.518809509657271, 2.097877559167755)),
        (SIX_MODE_GEOMETRY, (5.57016535114592, 19.996179051820828, 16.64727449713097)),
        (SIX_MODE_GEOMETRY, (3.2472819848360523, 10.859919615625081, 7.780739258135054)),
        # About 1e-9 past the paper's 2 -> 4 boundary: two roots 5e-5 rad apart.
        (PAPER_GEOMETRY, (3.32299634508912, 5.70499390848186, 6.90998781696373)),
    ],
)
def test_near_singular_rows(geometry, legs) -> None:
    count = separated_circle_count(_fmpq_legs(legs), geometry)
    assert count is not None
    assert count == reference_count(*_ref_joints(geometry), tuple(Fraction(repr(s)) for s in legs))


@pytest.mark.parametrize("geometry", [TRANSLATION_GEOMETRY, Geometry(0, 6, "2+3*I", "1+I", "1+7*I", "-2+3*I")])
def test_congruent_designs_hand_over(geometry) -> None:
    """``S`` and ``D`` share the double root ``t0`` on the circle whatever the legs (``t0 = 1``, then turned)."""
    assert separated_circle_count(_fmpq_legs((3, 4, 6)), geometry) is None
    assert exact_count((3, 4, 6), geometry=geometry) == reference_count(*_ref_joints(geometry), (3, 4, 6))
