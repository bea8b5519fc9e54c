"""Checks of the independent reference solver against independently known facts.

Nothing here uses the ``rpr3`` solving code: the expectations come from the
paper's printed values, from the literature (six-mode designs), from exact
round trips (designs built around a known rational pose), and from the
leg-angle cross-check formulation in ``reference_solver``.
"""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from tests.reference_solver import (
    REFERENCE_CASES,
    DegenerateFormulation,
    ReferencePosture,
    crosscheck_postures,
    reference_count,
    reference_postures,
)

F = Fraction


def g(re, im=0):
    """Gaussian rational from exact decimal strings or ints."""
    return (F(re), F(im))


PAPER = ((g(0), g(6), g(0, 8)), (g(0), g(3), g(0, 4)))
SINGULAR = ((g(-3), g(-3, -4), g(0, -4)), (g(1), g(F(6, 5), F(8, 5)), g(0, 2)))
NONSEP = ((g(0), g(6), g(-4, 3)), (g(0), g(2), g(0, 3)))


def cis_deg(deg: float) -> complex:
    """Unit complex number at ``deg`` degrees."""
    return complex(math.cos(math.radians(deg)), math.sin(math.radians(deg)))


def assert_satisfies(base, platform, legs, postures: list[ReferencePosture]) -> None:
    """Each posture closes the loop: O_k from the legs is a rigid copy of the platform."""
    cplx = lambda p: complex(float(p[0]), float(p[1]))  # noqa: E731
    K = [cplx(p) for p in base]
    k = [cplx(p) for p in platform]
    scale = max(abs(z) for z in K + k) + max(float(s) for s in legs)
    for p in postures:
        thetas = (p.theta_a, p.theta_b, p.theta_c)
        joints = [K[j] + float(legs[j]) * cis_deg(thetas[j]) for j in range(3)]
        e = cis_deg(p.alpha)
        for j in (1, 2):
            assert abs(joints[j] - joints[0] - (k[j] - k[0]) * e) <= 1e-9 * scale


def assert_crosscheck_agrees(base, platform, legs) -> None:
    """The leg-angle formulation finds the same postures (when it is not degenerate)."""
    ref = reference_postures(base, platform, legs)
    try:
        cc = crosscheck_postures(base, platform, legs)
    except DegenerateFormulation:
        return
    assert ref is not None and len(cc) == len(ref)
    for r, c in zip(ref, cc):
        assert r.alpha == pytest.approx(c.alpha, abs=1e-9)
        assert r.theta_a == pytest.approx(c.theta_a, abs=1e-9)


def test_paper_example_two_postures():
    legs = (F(2), F(7, 2), F(5, 2))
    assert reference_count(*PAPER, legs) == 2
    ps = reference_postures(*PAPER, legs)
    got = [tuple(round(x, 2) for x in (p.theta_a, p.theta_b, p.theta_c, p.alpha)) for p in ps]
    assert got == [(95.33, 163.3, -63.17, -19.18), (60.75, 128.72, -97.75, 19.18)]
    assert all(p.multiplicity == 1 and not p.shared for p in ps)
    assert_satisfies(*PAPER, legs, ps)
    assert_crosscheck_agrees(*PAPER, legs)


def test_paper_example_four_postures():
    legs = (F(7, 2), F(6), F(15, 2))
    ps = reference_postures(*PAPER, legs)
    assert [round(p.alpha, 2) for p in ps] == [-107.36, -17.55, 17.55, 107.36]
    assert reference_count(*PAPER, legs) == 4
    assert_satisfies(*PAPER, legs, ps)
    assert_crosscheck_agrees(*PAPER, legs)


@pytest.mark.parametrize(
    "base, platform, legs",
    [
        ((g(0), g(16), g(0, 10)), (g(0), g(17), g(13, 16)), (F(15), F(16), F(17))),
        (
            (g(0), g("15.91"), g(0, 10)),
            (g(0), g("17.04"), g("13.236375", "16.096707")),
            (F("14.98"), F("15.38"), F(12)),
        ),
    ],
    ids=["six-modes", "gosselin-sefrioui-richard"],
)
def test_six_mode_designs(base, platform, legs):
    assert reference_count(base, platform, legs) == 6
    ps = reference_postures(base, platform, legs)
    assert len(ps) == 6 and all(p.multiplicity == 1 for p in ps)
    assert_satisfies(base, platform, legs, ps)
    assert_crosscheck_agrees(base, platform, legs)


def test_translation_family_is_infinite():
    base = (g(0), g(6), g(0, 8))
    legs = (F(5), F(5), F(5))
    assert reference_count(base, base, legs) is None
    assert reference_postures(base, base, legs) is None
    # A perturbation of one leg breaks the circle of translations.
    assert reference_count(base, base, (F(5), F(5), F("5.0000000000001"))) == 4


@pytest.mark.parametrize(
    "base, platform, legs, count",
    [
        ((g(0), g(6), g(0, 8)), (g(0), g(1), g(2)), (F(5), F(5), F(5)), 2),
        ((g(0), g(4), g(8)), (g(0), g(3), g(0, 4)), (F(5), F(5), F(5)), 4),
        # Both collinear with the same ratio: the Cramer determinant is identically 0.
        ((g(0), g(4), g(8)), (g(0), g(1), g(2)), (F(5), F(4), F(5)), 2),
        ((g(0), g(4), g(8)), (g(0), g(1), g(2)), (F(5), F(4), F("5.001")), 4),
        ((g(0), g(4), g(8)), (g(0), g(1), g(2)), (F(5), F(4), F("4.999")), 0),
    ],
    ids=["collinear-platform", "collinear-base", "collinear-both-tangent",
         "collinear-both-outer", "collinear-both-inner"],
)
def test_collinear_designs(base, platform, legs, count):
    assert reference_count(base, platform, legs) == count
    ps = reference_postures(base, platform, legs)
    assert len(ps) == count
    assert_satisfies(base, platform, legs, ps)
    assert_crosscheck_agrees(base, platform, legs)


def test_collinear_both_tangent_postures_are_at_alpha_zero():
    base, platform = (g(0), g(4), g(8)), (g(0), g(1), g(2))
    ps = reference_postures(base, platform, (F(5), F(4), F(5)))
    # The pose O_a = 3 + 4i, alpha = 0 built the legs, and its mirror image.
    assert [round(p.theta_a, 9) for p in ps] == [-53.130102354, 53.130102354]
    assert all(p.alpha == 0 and p.multiplicity is None for p in ps)


def test_singular_design_has_double_root_at_alpha_zero():
    legs = (F(4), F(7), F(6))
    assert reference_count(*SINGULAR, legs) == 3
    ps = reference_postures(*SINGULAR, legs)
    assert [p.multiplicity for p in ps] == [1, 2, 1]
    mid = ps[1]
    assert mid.alpha == 0 and mid.theta_a == 0 and mid.theta_c == 90
    assert mid.theta_b == pytest.approx(math.degrees(math.atan2(4, 3)), abs=1e-12)
    assert_satisfies(*SINGULAR, legs, ps)
    cc = crosscheck_postures(*SINGULAR, legs)
    assert [c.multiplicity for c in cc] == [1, 2, 1]


def test_singular_posture_at_alpha_180():
    """Turning the platform frame by 180 degrees moves the double root to w = infinity."""
    base, platform = SINGULAR
    turned = tuple((-x, -y) for x, y in platform)
    legs = (F(4), F(7), F(6))
    ref = reference_postures(*SINGULAR, legs)
    ps = reference_postures(base, turned, legs)
    assert len(ps) == 3
    at_180 = [p for p in ps if p.alpha == 180]
    assert len(at_180) == 1 and at_180[0].multiplicity == 2
    wrap = lambda x: (x + 180) % 360 - 180  # noqa: E731
    want = sorted((p.alpha, p.theta_a) for p in ref)
    got = sorted((wrap(p.alpha - 180), p.theta_a) for p in ps)
    for (a1, t1), (a2, t2) in zip(want, got):
        assert a1 == pytest.approx(a2, abs=1e-9) and t1 == pytest.approx(t2, abs=1e-9)


def test_shared_orientation_postures():
    """Non-separating design: two postures at alpha = 0, where D(0) = 0."""
    legs = (F(3), F(5), F(5))
    ps = reference_postures(*NONSEP, legs)
    assert len(ps) == 4
    shared = [p for p in ps if p.shared]
    assert [(p.alpha, p.theta_a) for p in shared] == [(0, -90), (0, 90)]
    # R has a double root there, yet the two postures are regular: the
    # leg-angle formulation sees two simple roots.
    assert all(p.multiplicity == 2 for p in shared)
    cc = crosscheck_postures(*NONSEP, legs)
    assert [c.multiplicity for c in cc] == [1, 1, 1, 1]
    assert_satisfies(*NONSEP, legs, ps)
    # The same configuration at alpha = 180: the degenerate line case in chart v.
    turned = tuple((-x, -y) for x, y in NONSEP[1])
    ps180 = reference_postures(NONSEP[0], turned, legs)
    assert sum(p.alpha == 180 and p.shared for p in ps180) == 2
    assert_satisfies(NONSEP[0], turned, legs, ps180)


@pytest.mark.parametrize("k", [F(10**6), F(1, 10**40)], ids=["1e6", "1e-40"])
@pytest.mark.parametrize(
    "design, legs",
    [(PAPER, (F(7, 2), F(6), F(15, 2))), (SINGULAR, (F(4), F(7), F(6))),
     (NONSEP, (F(3), F(5), F(5)))],
    ids=["paper-4", "singular", "non-separating"],
)
def test_scale_invariance(design, legs, k):
    base, platform = design
    sc = lambda pts: tuple((x * k, y * k) for x, y in pts)  # noqa: E731
    scaled = (sc(base), sc(platform), tuple(s * k for s in legs))
    assert reference_count(*scaled) == reference_count(base, platform, legs)
    assert reference_postures(*scaled) == reference_postures(base, platform, legs)


def test_rigid_motion_of_base_shifts_angles():
    """Rotating the base by phi (rational cis) and translating it adds phi to every angle."""
    phi = math.degrees(math.atan2(4, 3))
    r = (F(3, 5), F(4, 5))
    move = lambda p: (p[0] * r[0] - p[1] * r[1] + 7, p[0] * r[1] + p[1] * r[0] - 2)  # noqa: E731
    legs = (F(15), F(16), F(17))
    base, platform = (g(0), g(16), g(0, 10)), (g(0), g(17), g(13, 16))
    ref = reference_postures(base, platform, legs)
    moved = reference_postures(tuple(map(move, base)), platform, legs)
    wrap = lambda x: (x + 180) % 360 - 180  # noqa: E731
    for p, q in zip(sorted(ref, key=lambda p: wrap(p.alpha + phi)), moved):
        for x, y in zip((p.theta_a, p.theta_b, p.theta_c, p.alpha), q[:4]):
            assert wrap(x + phi - y) == pytest.approx(0, abs=1e-9)


def _pythagorean(t: Fraction) -> tuple[Fraction, Fraction]:
    """(cos, sin) of 2 atan(t): a rational point on the unit circle."""
    return ((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t))


small = st.fractions(min_value=-8, max_value=8, max_denominator=6)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(
    w=small, oa=st.tuples(small, small),
    platform=st.tuples(*(st.tuples(small, small) for _ in range(3))),
    dirs=st.tuples(small, small, small),
    legs=st.tuples(*(st.integers(1, 12).map(F) for _ in range(3))),
)
def test_round_trip_exact_pose_is_found(w, oa, platform, dirs, legs):
    """Build the base around a rational pose with rational leg directions.

    ``K = O_k - s_k cis(theta_k)`` is rational, so the design has the pose
    exactly and the solver must find it.
    """
    assume(len(set(platform)) == 3)
    c, s = _pythagorean(w)
    base = []
    for (kr, ki), t, sk in zip(platform, dirs, legs):
        dr, di = kr - platform[0][0], ki - platform[0][1]
        okr, oki = oa[0] + dr * c - di * s, oa[1] + dr * s + di * c
        ct, st_ = _pythagorean(t)
        base.append((okr - sk * ct, oki - sk * st_))
    base = tuple(base)
    assume(len(set(base)) == 3)
    ps = reference_postures(base, platform, legs)
    assume(ps is not None)
    assert 1 <= len(ps) == reference_count(base, platform, legs) <= 6
    alpha = math.degrees(2 * math.atan(w))
    want = [math.degrees(2 * math.atan(t)) for t in dirs] + [alpha]
    assert any(
        all(abs((x - y + 180) % 360 - 180) < 1e-9 for x, y in zip(p[:4], want)) for p in ps
    )
    assert_satisfies(base, platform, legs, ps)
    assert_crosscheck_agrees(base, platform, legs)


@pytest.mark.parametrize("case", REFERENCE_CASES, ids=[c.name for c in REFERENCE_CASES])
def test_reference_cases(case):
    assert reference_count(case.base, case.platform, case.legs) == case.count
    ps = reference_postures(case.base, case.platform, case.legs)
    if case.count is None:
        assert ps is None
    else:
        assert len(ps) == case.count
        assert_satisfies(case.base, case.platform, case.legs, ps)
        assert_crosscheck_agrees(case.base, case.platform, case.legs)


def test_invalid_designs_rejected():
    with pytest.raises(ValueError):
        reference_count((g(0), g(0), g(1)), PAPER[1], (F(1), F(1), F(1)))
    with pytest.raises(ValueError):
        reference_count(*PAPER, (F(1), F(0), F(1)))
