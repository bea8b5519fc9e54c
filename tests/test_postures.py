import cmath
import math

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from sympy import I, Rational, expand

from rpr3.certify.postures import is_real_point, pose_legs, solve
from rpr3.core.geometry import PAPER_EXAMPLES, Geometry
from rpr3.core.numbers import InputError, gaussian_to_complex
from rpr3.paper.transcription import max_residual, parse_printed_complex

#: Where the paper's sets S differ from the recomputation beyond its rounding
#: (example, posture index in the paper, angle index): printed, recomputed to 5 places.
S_SLIPS = {("example1", 1, 0): ("95.32", 95.33193), ("example1", 1, 2): ("-63.16", -63.16513)}


@pytest.fixture(scope="module")
def solutions():
    return {name: solve(legs) for name, legs in PAPER_EXAMPLES.items()}


def _match(printed_angles, postures):
    """The recomputed posture nearest to a printed one (by its angles)."""
    return min(postures, key=lambda p: sum(abs(a - float(b)) for a, b in zip(p.angles, printed_angles)))


@pytest.mark.parametrize("example, count", [("example1", 2), ("example2", 4)])
def test_real_postures_match_the_papers_sets(paper_values, solutions, example, count):
    sol = solutions[example]
    assert len(sol.postures) == count and sol.status == "finite"
    printed_sets = paper_values[example]["S"]
    matched = [_match(s, sol.postures) for s in printed_sets]
    assert len({id(p) for p in matched}) == count  # a one-to-one match
    for k, (printed, posture) in enumerate(zip(printed_sets, matched)):
        for j, (text, value) in enumerate(zip(printed, posture.angles)):
            if (example, k, j) in S_SLIPS:
                slip_text, recomputed = S_SLIPS[(example, k, j)]
                assert text == slip_text and abs(value - recomputed) < 5e-6
                assert round(value, 2) != float(text)  # the paper's value is not the rounding of the truth
            else:
                assert abs(value - float(text)) <= 0.005 + 1e-9, (example, k, j, text, value)


def test_the_slips_are_the_papers_and_not_ours(paper_values, solutions):
    """The recomputed posture solves f1..f8; the paper's own V(I) agrees with it, not with S."""
    sol = solutions["example1"]
    posture = _match(["95.32", "163.3", "-63.16", "-19.18"], sol.postures)
    point = next(p for p in sol.elimination.variety_mp if abs(complex(p[0]) - posture.point[0]) < 1e-12)
    assert max(max_residual(g, [point]) for g in sol.ideal.generators) < 1e-40
    printed_point = [parse_printed_complex(s) for s in paper_values["example1"]["V_I"][1]]
    theta_a_from_paper_V = math.degrees(cmath.phase(printed_point[0]))
    # V(I) is printed to 3 decimals: its angle is good to about 0.05 degrees, and says 95.33
    assert abs(theta_a_from_paper_V - posture.theta_a) < 0.05
    assert round(theta_a_from_paper_V, 2) == 95.33


def test_platform_joints_close_the_loops(solutions):
    for sol in solutions.values():
        for p in sol.postures:
            o_a, o_b, o_c = p.platform
            cis_alpha = cmath.exp(1j * math.radians(p.alpha))
            assert abs(o_b - o_a - 3 * cis_alpha) < 1e-12
            assert abs(o_c - o_a - 4j * cis_alpha) < 1e-12


def test_the_papers_V_I_of_example_1_to_its_rounding(paper_values, solutions):
    variety = solutions["example1"].variety
    for printed in paper_values["example1"]["V_I"]:
        values = [parse_printed_complex(s) for s in printed]
        nearest = min(variety, key=lambda p: sum(abs(a - b) for a, b in zip(p, values)))
        assert max(abs(a - b) for a, b in zip(nearest, values)) <= 0.0005 * math.sqrt(2) + 1e-12


def test_no_real_posture_is_said_plainly():
    sol = solve([1, 1, 1])
    assert sol.postures == [] and sol.status == "finite"
    assert "no real posture" in sol.describe()


def test_positive_dimensional_is_said_plainly():
    sol = solve([5, 5, 5], geometry=Geometry(0, 6, 8 * I, 0, 6, 8 * I))
    assert sol.status == "positive-dimensional" and "infinitely many" in sol.describe()


def test_singular_pose_is_flagged_once():
    # Leg lines through the origin: the legs cannot resist a rotation about it.
    g = Geometry(-3, -3 - 4 * I, -4 * I, 1, Rational(6, 5) + Rational(8, 5) * I, 2 * I)
    sol = solve([4, 7, 6], geometry=g)
    singular = [p for p in sol.postures if p.singular]
    assert len(singular) == 1 and len(sol.postures) == 3
    assert abs(singular[0].platform[0] - 1) < 1e-9 and singular[0].alpha == 0.0
    factors = sol.eliminant.sqf_list()[1]
    assert [m for f, m in factors if f.degree() == 1 and f.eval(1) == 0] == [2]
    assert "singular" in sol.describe()


def test_is_real_point():
    assert is_real_point([1j, -1, 1, 1, -1j, -1, 1, 1])
    assert not is_real_point([0.5, 1, 1, 1, 2, 1, 1, 1])
    assert not is_real_point([1j, 1, 1, 1, 1j, 1, 1, 1])


def rational_unit(t):
    return (1 - t**2 + 2 * t * I) / (1 + t**2)


small = st.fractions(min_value=-4, max_value=4, max_denominator=6).map(lambda f: Rational(f.numerator, f.denominator))
positive = st.fractions(min_value=Rational(1, 2), max_value=6, max_denominator=6).map(lambda f: Rational(f.numerator, f.denominator))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(st.tuples(small, small, small, small), st.tuples(small, small), small,
       st.tuples(positive, positive, positive), st.tuples(small, small, small))
def test_forward_of_inverse_contains_the_pose(platform, position, t_alpha, legs, t_legs):
    """Random rational geometry built around a rational pose, so that the legs are rational."""
    b, c = platform[0] + platform[1] * I, platform[2] + platform[3] * I
    assume(expand(b) != 0 and expand(c) != 0 and expand((b * (c.conjugate())).as_real_imag()[1]) != 0)
    o_a = position[0] + position[1] * I
    u = rational_unit(t_alpha)
    joints = [o_a, o_a + b * u, o_a + c * u]
    dirs = [rational_unit(t) for t in t_legs]
    base = [expand(j - s * d) for j, s, d in zip(joints, legs, dirs)]
    try:
        geometry = Geometry(*base, 0, b, c)
    except InputError:
        assume(False)
    sol = solve(legs, geometry=geometry)
    assume(sol.status == "finite")
    target = [gaussian_to_complex(expand(j)) for j in joints]
    assert any(max(abs(x - y) for x, y in zip(p.platform, target)) < 1e-8 for p in sol.postures)
    assert [round(v, 9) for v in pose_legs(target[0], gaussian_to_complex(expand(u)), geometry=geometry)] == \
        [round(float(s), 9) for s in legs]
