import pytest
from sympy import I, Rational

from rpr3.algebra.groebner import eliminate, elimination_basis
from rpr3.core.geometry import PAPER_EXAMPLES, Geometry
from rpr3.core.ideal import VARIABLE_NAMES, VARIABLES, position_ideal
from rpr3.paper.transcription import compare_basis, max_residual

#: Coefficients where the paper's appendices differ from the recomputed basis.
#: Each is checked below: the printed polynomial does not vanish on V(I).
MISPRINTS = {
    ("example1", "cis_a"): [("1", "1529727/1613600 + 13606769*I/6454400", "1529727/1613600 + 13600769*I/6454400")],
    ("example1", "cisbar_c"): [("cisbar_alpha", "-254163/8063 + 1188649*I/161360", "-254163/8068 + 1188649*I/161360")],
}

GENERAL = Geometry(0, 5 + Rational(1, 3), Rational(3, 2) + 7 * I, 0, 2 + I / 2, Rational(1, 5) + 3 * I)


@pytest.fixture(scope="module")
def paper_eliminations():
    return {name: eliminate(position_ideal(legs)) for name, legs in PAPER_EXAMPLES.items()}


@pytest.mark.parametrize("example", ["example1", "example2"])
def test_basis_equals_the_appendix_except_misprints(paper_values, paper_eliminations, example):
    comparison = compare_basis(paper_values[example]["basis"], paper_eliminations[example])
    assert [c.variable for c in comparison] == list(VARIABLE_NAMES)
    for c in comparison:
        diffs = [(d.monomial, d.printed, d.recomputed) for d in c.mismatches]
        assert diffs == MISPRINTS.get((example, c.variable), []), c.variable
        assert c.recomputed_residual < 1e-40
        if diffs:
            assert c.printed_residual > 1e-4


def test_in_text_copies_agree_with_the_appendix(paper_values):
    e1 = paper_values["example1"]
    assert e1["basis_in_text"]["g7"] == e1["basis"]["g7"]
    assert e1["basis_in_text"]["g8"] == e1["basis"]["g8"]
    assert paper_values["example2"]["basis_in_text"]["h8"] == paper_values["example2"]["basis"]["h8"]


def test_elimination_ideals_nest(paper_eliminations):
    G = paper_eliminations["example1"].basis
    sizes = [len(elimination_basis(G, k)) for k in range(8, -1, -1)]
    assert sizes == [0, 1, 2, 3, 4, 5, 6, 7, 8]
    (g8,) = elimination_basis(G, 7)
    assert g8.as_expr().free_symbols == {VARIABLES[-1]}


def test_triangular_solve_records_every_step(paper_eliminations):
    e = paper_eliminations["example1"]
    assert [s.level for s in e.steps] == list(range(7, -1, -1))
    assert [len(s.points) for s in e.steps] == [4] * 8
    assert all(len(s.points[0]) == 8 - s.level for s in e.steps)
    assert e.step(6).variable == VARIABLES[6]


def test_six_complex_solutions_of_a_general_geometry():
    ideal = position_ideal([4, Rational(9, 2), Rational(11, 2)], geometry=GENERAL)
    e = eliminate(ideal)
    assert e.status == "finite" and e.eliminant.degree() == 6 and len(e.variety) == 6
    for point in e.variety:
        assert max(abs(v) for v in ideal.evaluate(point)) <= 1e-12
    for g in ideal.generators:
        assert max_residual(g, e.variety_mp) < 1e-40


def test_extension_when_the_last_variable_does_not_separate():
    # At cis_alpha = 1 the three leg circles are coaxal: two postures share the orientation.
    g = Geometry(0, 6, -4 + 3 * I, 0, 2, 3 * I)
    ideal = position_ideal([3, 5, 5], geometry=g)
    e = eliminate(ideal)
    assert e.eliminant.degree() == 5 and len(e.variety) == 6
    at_one = [p for p in e.variety if abs(p[-1] - 1) < 1e-12]
    assert len(at_one) == 2 and abs(at_one[0][0] - at_one[1][0]) > 1
    for point in e.variety:
        assert max(abs(v) for v in ideal.evaluate(point)) <= 1e-12
    # not in shape form: some element has a leading monomial of degree 2
    assert any(p.LM(order="lex").exponents[VARIABLES.index(VARIABLES[6])] == 2 for p in e.basis.polys)


def test_positive_dimensional_ideal_is_reported():
    g = Geometry(0, 6, 8 * I, 0, 6, 8 * I)  # congruent base and platform, equal legs: a circle of poses
    e = eliminate(position_ideal([5, 5, 5], geometry=g))
    assert e.status == "positive-dimensional" and e.eliminant is None and e.variety == []


def test_reduced_basis_is_reduced_and_monic(paper_eliminations):
    G = paper_eliminations["example2"].basis
    assert all(p.LC(order="lex") == 1 for p in G.polys)
    leads = [p.LM(order="lex") for p in G.polys]
    for p in G.polys:
        for m in p.monoms()[1:]:
            assert not any(all(a >= b for a, b in zip(m, lm.exponents)) for lm in leads)
