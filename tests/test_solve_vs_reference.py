"""rpr3.solve against the independent tan-half-angle solver of tests/reference_solver.py.

The reference eliminates in ``w = tan(alpha/2)`` over Q and counts real roots
exactly with sympy; rpr3 works in ``cisbar_alpha`` over Q(i) with ball
arithmetic.  The hard designs (near-singular legs, congruent, non-separating,
collinear, scaled by 1e-40 and 1e6) must give the same count and the same
angles.  What rpr3's certificate claims is checked, not its ``certified`` flag:
the root balls are disjoint and each can hold a root of the eliminant of its
multiplicity, the circle roots are as many as an exact Sturm count finds, and
every angle is within its ``enclosure_radius`` of the reference's (evaluated
with 60 digits, so correctly rounded), a radius no wider than an ulp of the
numbers it bounds (each is printed correctly rounded).
"""
from __future__ import annotations

import math

import pytest
from flint import ctx
from reference_solver import REFERENCE_CASES, reference_count, reference_postures

from rpr3.certify.postures import Solution, solve
from rpr3.certify.roots import circle_root_count, to_acb_poly
from rpr3.core.geometry import Geometry
from rpr3.core.numbers import QI


def _geometry(case) -> Geometry:
    return Geometry(*(QI(re, im) for re, im in case.base + case.platform))


def _angle_gap(x: float, y: float) -> float:
    """Distance on the circle, in degrees (the cut at +-180 is no gap)."""
    d = abs(x - y)
    return min(d, 360 - d)


def assert_certificate_holds(solution: Solution, reference: list) -> None:
    """What the certificate of ``solution`` claims, checked against ball arithmetic and the reference postures."""
    e = solution.shape.eliminant
    assert e is not None
    balls = [r.ball for r in solution.roots_certified]
    assert not any(z.overlaps(w) for i, z in enumerate(balls) for w in balls[i + 1:])
    assert sum(r.multiplicity for r in solution.roots_certified) == e.degree()
    saved = ctx.prec
    try:
        ctx.prec = 256
        for r in solution.roots_certified:   # E and its first m - 1 derivatives can vanish in the ball
            f = to_acb_poly(e)
            for _ in range(r.multiplicity):
                assert f(r.ball).contains(0), r
                f = f.derivative()
    finally:
        ctx.prec = saved
    on_circle = [r for r in solution.roots_certified if r.on_circle]
    assert len(on_circle) == circle_root_count(e) == len(solution.postures) == len(reference)
    assert sorted(r.multiplicity for r in on_circle) == sorted(p.multiplicity for p in solution.postures)
    ours = sorted(solution.postures, key=lambda p: p.angles)
    theirs = sorted(reference, key=lambda p: (p.theta_a, p.theta_b, p.theta_c, p.alpha))
    for p, q in zip(ours, theirs):
        numbers = [*p.angles, *(part for z in p.platform for part in (z.real, z.imag))]
        assert p.enclosure_radius <= max(math.ulp(x) for x in numbers), p
        if not q.shared and q.multiplicity is not None:   # w = tan(alpha/2) separates: its multiplicity is the posture's
            assert p.multiplicity == q.multiplicity, (p, q)
        for x, y in zip(p.angles, (q.theta_a, q.theta_b, q.theta_c, q.alpha)):
            assert _angle_gap(x, y) <= p.enclosure_radius + math.ulp(y), (p, q)


@pytest.mark.parametrize("case", REFERENCE_CASES, ids=[c.name for c in REFERENCE_CASES])
def test_count_and_angles_agree_with_the_reference(case) -> None:
    solution = solve(case.legs, geometry=_geometry(case))
    if case.count is None:
        assert solution.status == "positive-dimensional" and not solution.postures
        return
    assert solution.status == "finite" and len(solution.postures) == case.count
    assert_certificate_holds(solution, reference_postures(case.base, case.platform, case.legs))


@pytest.mark.parametrize("legs", [(1, 2, 3), (5, 4, 5), (5, 4, "5.001"), (5, 4, "4.999")])
def test_both_collinear_with_one_ratio(legs) -> None:
    """Base 0, 2, 4 and platform 0, 1, 2: no lex basis is in shape form, the radical route answers."""
    from fractions import Fraction

    base = ((Fraction(0), Fraction(0)), (Fraction(2), Fraction(0)), (Fraction(4), Fraction(0)))
    platform = ((Fraction(0), Fraction(0)), (Fraction(1), Fraction(0)), (Fraction(2), Fraction(0)))
    parsed = tuple(Fraction(str(s)) for s in legs)
    solution = solve(legs, geometry=Geometry(0, 2, 4, 0, 1, 2))
    count = reference_count(base, platform, parsed)
    assert solution.status == "finite" and len(solution.postures) == count
    assert_certificate_holds(solution, reference_postures(base, platform, parsed))
