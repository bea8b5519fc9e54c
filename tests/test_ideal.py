import pytest
from sympy import QQ_I, I, Rational, conjugate, expand

from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
from rpr3.core.ideal import VARIABLE_NAMES, VARIABLES, as_poly, leading_variable, position_ideal
from rpr3.core.numbers import InputError

cis_a, cis_b, cis_c, cis_alpha, cisbar_a, cisbar_b, cisbar_c, cisbar_alpha = VARIABLES


def test_variable_order_is_the_papers():
    assert VARIABLE_NAMES == ("cis_a", "cis_b", "cis_c", "cis_alpha",
                              "cisbar_a", "cisbar_b", "cisbar_c", "cisbar_alpha")


def test_generators_are_the_papers_f1_to_f8():
    ideal = position_ideal([2, "7/2", "5/2"])
    s_a, s_b, s_c = 2, Rational(7, 2), Rational(5, 2)
    l_ab, l_ac, cis_beta, d_ab, d_ac = 3, 4, I, 6, 8 * I
    expected = [
        s_a * cis_a + l_ab * cis_alpha - s_b * cis_b - d_ab,
        s_a * cis_a + l_ac * cis_beta * cis_alpha - s_c * cis_c - d_ac,
        s_a * cisbar_a + l_ab * cisbar_alpha - s_b * cisbar_b - conjugate(d_ab),
        s_a * cisbar_a + l_ac * conjugate(cis_beta) * cisbar_alpha - s_c * cisbar_c - conjugate(d_ac),
        cis_a * cisbar_a - 1, cis_b * cisbar_b - 1, cis_c * cisbar_c - 1, cis_alpha * cisbar_alpha - 1,
    ]
    assert all(expand(f - e) == 0 for f, e in zip(ideal.exprs(), expected))
    assert all(g.domain == QQ_I and g.gens == VARIABLES for g in ideal.generators)


def test_general_geometry_uses_its_own_data():
    g = Geometry(1, 7 + I, 2 + 9 * I, I, 3 + 2 * I, Rational(1, 2) + 4 * I)
    f1 = position_ideal([1, 2, 3], geometry=g).exprs()[0]
    assert expand(f1 - (cis_a + (3 + I) * cis_alpha - 2 * cis_b - (6 + I))) == 0


def test_a_pose_satisfies_its_ideal():
    # O_a = 2 cis(60 deg) is not rational; use a rational pose instead: all cis rational points of S
    ideal = position_ideal([5, 5, 5], geometry=Geometry(0, 6, 8 * I, 0, 6, 8 * I))
    point = [Rational(3, 5) + Rational(4, 5) * I] * 3 + [1] + [Rational(3, 5) - Rational(4, 5) * I] * 3 + [1]
    assert all(abs(v) < 1e-25 for v in ideal.evaluate(point))


def test_bad_legs_are_refused():
    with pytest.raises(InputError):
        position_ideal([1, 2], geometry=PAPER_GEOMETRY)


def test_leading_variable_follows_the_lex_order():
    assert [leading_variable(v + cisbar_alpha**5 + 1) for v in VARIABLES] == list(VARIABLE_NAMES)
    assert leading_variable(as_poly(cis_alpha * cisbar_a)) == "cis_alpha"
    with pytest.raises(ValueError, match="constant"):
        leading_variable(as_poly(I))
