"""rpr3.solve against the independent tan-half-angle solver of tests/reference_solver.py.

The reference eliminates in ``w = tan(alpha/2)`` over Q and counts real roots
exactly with sympy; rpr3 works in ``cisbar_alpha`` over Q(i) with ball
arithmetic.  The hard designs (near-singular legs, congruent, non-separating,
collinear, scaled by 1e-40 and 1e6) must give the same count, and the same
angles, and every count rpr3 reports is the exact count by construction.
"""
from __future__ import annotations

import pytest
from reference_solver import REFERENCE_CASES, reference_count, reference_postures

from rpr3.certify.postures import solve
from rpr3.core.geometry import Geometry
from rpr3.core.numbers import QI


def _geometry(case) -> Geometry:
    return Geometry(*(QI(re, im) for re, im in case.base + case.platform))


@pytest.mark.parametrize("case", REFERENCE_CASES, ids=[c.name for c in REFERENCE_CASES])
def test_count_and_angles_agree_with_the_reference(case) -> None:
    solution = solve(case.legs, geometry=_geometry(case))
    if case.count is None:
        assert solution.status == "positive-dimensional" and not solution.postures
        return
    assert solution.certified and len(solution.postures) == case.count
    reference = reference_postures(case.base, case.platform, case.legs)
    ours = sorted(p.angles for p in solution.postures)
    theirs = sorted((p.theta_a, p.theta_b, p.theta_c, p.alpha) for p in reference)
    for a, b in zip(ours, theirs):
        # the two solvers agree to their printed accuracy; wrap-around at +-180 compared on the circle
        assert all(min(abs(x - y), 360 - abs(x - y)) < 1e-9 for x, y in zip(a, b))


@pytest.mark.parametrize("legs", [(1, 2, 3), (5, 4, 5), (5, 4, "5.001"), (5, 4, "4.999")])
def test_both_collinear_with_one_ratio(legs) -> None:
    """Base 0, 2, 4 and platform 0, 1, 2: no lex basis is in shape form, the radical route answers."""
    from fractions import Fraction

    base = ((Fraction(0), Fraction(0)), (Fraction(2), Fraction(0)), (Fraction(4), Fraction(0)))
    platform = ((Fraction(0), Fraction(0)), (Fraction(1), Fraction(0)), (Fraction(2), Fraction(0)))
    parsed = tuple(Fraction(str(s)) for s in legs)
    solution = solve(legs, geometry=Geometry(0, 2, 4, 0, 1, 2))
    count = reference_count(base, platform, parsed)
    assert solution.certified and len(solution.postures) == count
    reference = reference_postures(base, platform, parsed)
    for a, b in zip(sorted(p.angles for p in solution.postures),
                    sorted((p.theta_a, p.theta_b, p.theta_c, p.alpha) for p in reference)):
        assert all(min(abs(x - y), 360 - abs(x - y)) < 1e-9 for x, y in zip(a, b))
