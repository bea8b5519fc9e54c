"""The errata machinery of rpr3.paper (errata and the modules it draws on): every printed number against the recomputation."""
import json
from pathlib import Path
from types import SimpleNamespace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy import Rational

from rpr3.certify.postures import solve
from rpr3.core.decimals import DEGREE_DIGITS, format_complex
from rpr3.core.geometry import PAPER_EXAMPLES
from rpr3.core.numbers import gaussian
from rpr3.paper.conclusions import check_conclusions
from rpr3.paper.errata import check_paper, errata_to_json, load_errata, write_errata
from rpr3.paper.errata_records import CATEGORIES, Erratum
from rpr3.paper.errata_rules import (
    ERRATUM_KINDS,
    classify_coefficient,
    classify_complex,
    classify_decimal,
    classify_drawn_angle,
    classify_fraction,
    classify_pair,
)
from rpr3.paper.figures import PAPER_S, example_solution, postures_in_paper_order
from rpr3.paper.matching import match_printed, posture_distance
from rpr3.paper.tikz import drawn_platform, vertex_tolerance

ERRATA_JSON = Path(__file__).resolve().parent.parent / "rpr3" / "data" / "errata.json"

#: The slips known before the machinery was written, each confirmed by code:
#: (where, printed, recomputed, kind).
KNOWN = [
    ("Appendix A, g1, constant term (imaginary part)", "13606769/6454400", "13600769/6454400", "typo"),
    ("Appendix A, g7, coefficient of cisbar_alpha (real part)", "-254163/8063", "-254163/8068", "typo"),
    ("Sec. 3.1.1, g7 (in-text copy), coefficient of cisbar_alpha (real part)", "-254163/8063", "-254163/8068", "typo"),
    ("Sec. 3.1.1, V(I_6), pair 2", "(0.944+0.329i, 0.451+0.892i)", "(0.451+0.892i, 0.944+0.329i)", "swapped pair"),
    ("Sec. 3.1.1, Eq. (11), S, posture 2, theta_a", "95.32", "95.33", "rounding slip"),
    ("Sec. 3.1.1, Eq. (11), S, posture 2, theta_c", "-63.16", "-63.17", "rounding slip"),
    ("Fig. 3(b) caption, theta_a", "95.32", "95.33", "rounding slip"),
    ("Fig. 3(b) caption, theta_c", "-63.16", "-63.17", "rounding slip"),
    ("Fig. 4(a) caption, alpha", "alpha-107.36", "alpha=107.36", "missing symbol"),
    ("Fig. 3(a) TikZ, leg a, cylinder side -90, step", "-30.75", "-29.25", "drawing slip"),
    ("Fig. 4(a) TikZ, leg a, piston rod, start", "29.30", "29.70", "drawing slip"),
    ("Fig. 4(a) TikZ, leg a, piston rod, direction", "29.30", "29.70", "drawing slip"),
    ("Fig. 4(b) TikZ, leg a, cylinder side -90, side", "74.2", "74.80", "drawing slip"),
    ("Sec. 3.1.2, Eq. (13), V(I), solution 1, cisbar_alpha", "-0.298-0.954", "-0.298-0.954i", "missing symbol"),
    ("Sec. 3.1.2, Eq. (13), V(I), solution 3, cis_a", "-0.776-0.830i", "-0.776-0.630i", "typo"),
    ("Sec. 3.1.2, Eq. (13), V(I), solution 2, cis_b", "-0.996-0.086i", "-0.996+0.086i", "sign slip"),
    ("Sec. 3.1.2, Eq. (13), V(I), solution 3, cis_alpha", "0.954+0.301i", "0.953+0.302i", "rounding slip"),
    ("Sec. 3.1.2, Eq. (13), V(I), solution 4, cis_alpha", "0.954-0.301i", "0.953-0.302i", "rounding slip"),
    ("Sec. 3.1.2, Eq. (13), V(I), solution 1, cis_b", "-0.642+0.766i", "-0.643+0.766i", "rounding slip"),
]


@pytest.fixture(scope="module")
def solutions():
    return {name: solve(legs) for name, legs in PAPER_EXAMPLES.items()}


@pytest.fixture(scope="module")
def report(paper_values, solutions):
    return check_paper(paper_values, solutions)


def test_committed_errata_json_is_what_the_code_finds_now(report):
    assert ERRATA_JSON.read_text(encoding="utf-8") == errata_to_json(report.errata)
    assert load_errata() == report.errata  # the packaged copy is this file


def test_errata_json_has_the_documented_form():
    data = json.loads(ERRATA_JSON.read_text(encoding="utf-8"))
    assert isinstance(data, list) and data
    for item in data:
        assert {"where", "printed", "recomputed", "kind", "evidence"} <= set(item)
        assert all(isinstance(item[k], str) and item[k] for k in ("where", "printed", "recomputed", "kind", "evidence"))
        assert item["kind"] in ERRATUM_KINDS


@pytest.mark.parametrize("where, printed, recomputed, kind", KNOWN)
def test_each_known_slip_is_found_with_its_kind(report, where, printed, recomputed, kind):
    found = [e for e in report.errata if e.where == where]
    assert len(found) == 1, where
    assert (found[0].printed, found[0].recomputed, found[0].kind) == (printed, recomputed, kind)
    assert found[0].evidence


def test_evidence_is_built_from_numbers(report):
    by_where = {e.where: e for e in report.errata}
    g1 = by_where["Appendix A, g1, constant term (imaginary part)"].evidence
    assert "max |g1| = 9.3e-04" in g1 and "13606769 vs 13600769" in g1
    cis_a = by_where["Sec. 3.1.2, Eq. (13), V(I), solution 3, cis_a"].evidence
    assert "|printed| = 1.136, not on the unit circle" in cis_a
    theta = by_where["Sec. 3.1.1, Eq. (11), S, posture 2, theta_a"].evidence
    assert "95.33193" in theta and "V(I) value -0.093+0.996i is 95.33" in theta
    caption = by_where["Fig. 3(b) caption, theta_a"].evidence
    assert "draws theta_a at 95.33" in caption


def test_no_kind_is_unexplained_and_the_counts_per_kind(report):
    assert report.kinds() == {"typo": 4, "sign slip": 1, "swapped pair": 1, "rounding slip": 9,
                              "drawing slip": 5, "missing symbol": 2, "unexplained": 0}
    assert len(report.errata) == 22
    assert len({e.where for e in report.errata}) == len(report.errata)


def test_values_printed_correctly_give_no_erratum(report):
    wrong = {e.where for e in report.errata}
    checks = report.checks
    appendix_b = [c for c in checks if c.where.startswith("Appendix B")]
    assert len(appendix_b) == 40 and not any(c.where in wrong for c in appendix_b)
    s2 = [c for c in checks if c.where.startswith("Sec. 3.1.2, Eq. (14), S")]
    assert len(s2) == 16 and all(c.agrees for c in s2)
    v1 = [c for c in checks if c.where.startswith("Sec. 3.1.1, Eq. (10), V(I)")]
    assert len(v1) == 16 and all(c.agrees for c in v1)
    for cat in ("input data", "counts stated in words", "V(I_7)", "Fig. 1 points", "Fig. 2 markers",
                "TikZ leg lengths and joints", "TikZ platform polygons", "TikZ platform edges"):
        assert all(c.agrees for c in checks if c.category == cat), cat
    # dropped trailing zeros are not errata
    by_printed = {(c.where, c.printed): c for c in checks}
    assert by_printed[("Sec. 3.1.2, Eq. (13), V(I), solution 3, cisbar_a", "-0.776+0.63i")].agrees
    assert by_printed[("Sec. 3.1.2, Eq. (13), V(I), solution 4, cis_c", "0.01-i")].agrees
    assert by_printed[("Sec. 3.1.1, Eq. (11), S, posture 2, theta_b", "163.3")].agrees
    # Fig. 3(b) is drawn at 95.33, the recomputed value, not at its caption's 95.32
    assert by_printed[("Fig. 3(b) TikZ, leg a, direction", "95.33")].agrees


def test_every_category_is_checked(report):
    counts = {cat: (n, ok) for cat, n, ok in report.counts()}
    assert list(counts) == list(CATEGORIES)
    assert all(n > 0 for n, _ in counts.values())
    assert counts["basis coefficients"] == (95, 92)
    assert counts["V(I)"] == (48, 41)
    assert counts["S"] == (24, 22)
    assert counts["TikZ leg strokes"] == (234, 229)
    assert sum(n for n, _ in counts.values()) - sum(ok for _, ok in counts.values()) == len(report.errata)


def test_every_conclusion_of_the_paper_stands(paper_values, solutions):
    conclusions = check_conclusions(paper_values, solutions)
    assert len(conclusions) >= 10
    assert all(c.confirmed for c in conclusions), [c.claim for c in conclusions if not c.confirmed]


def test_a_wrong_printed_value_is_caught(paper_values, solutions):
    values = json.loads(json.dumps(paper_values))
    values["example2"]["S"][0][3] = "107.63"  # two digits exchanged
    values["example2"]["basis"]["h4"] = values["example2"]["basis"]["h4"].replace("12409/14400", "-12409/14400")
    found = {e.where: e.kind for e in check_paper(values, solutions).errata}
    assert found["Sec. 3.1.2, Eq. (14), S, posture 1, alpha"] == "typo"
    assert found["Appendix B, h4, coefficient of cisbar_alpha (real part)"] == "sign slip"


# --- classification rules on small synthetic cases ---------------------------------

def test_rule_sign_flip():
    assert classify_decimal("-0.5", 0.5, 3) == "sign slip"
    assert classify_complex("0.6-0.8i", 0.6 + 0.8j) == "sign slip"
    assert classify_complex("-0.6+0.8i", 0.6 + 0.8j) == "sign slip"
    assert classify_fraction("-7/3", "7/3") == "sign slip"
    assert classify_coefficient(gaussian("1/2 - 3/4*I"), gaussian("1/2 + 3/4*I")) == ("sign slip", "imaginary part")


def test_rule_swap():
    assert classify_pair(["0.6+0.8i", "1"], [1, 0.6 + 0.8j]) == "swapped pair"
    assert classify_pair(["1", "0.6+0.8i"], [1, 0.6 + 0.8j]) is None
    assert classify_coefficient(gaussian("3/4 + 1/2*I"), gaussian("1/2 + 3/4*I")) == ("swapped pair", "both parts")


def test_rule_rounding():
    assert classify_decimal("0.124", 0.12351, 3) is None            # correct rounding
    assert classify_decimal("0.123", 0.12351, 3) == "rounding slip"  # truncation
    assert classify_decimal("0.125", 0.12351, 3) == "rounding slip"  # one unit up
    assert classify_decimal("1.51", 1.4951, 2) == "rounding slip"  # one unit off
    assert classify_decimal("1.50", 1.4951, 2) is None
    assert classify_decimal("0.50", 0.4999, 3) is None               # a dropped trailing zero
    assert classify_complex("0.01-i", 0.0104 - 0.99995j) is None


def test_rule_typo():
    assert classify_decimal("0.830", 0.63, 3) == "typo"
    assert classify_decimal("0.380", 0.63, 3) == "unexplained"  # two digits changed
    assert classify_decimal("0.360", 0.63, 3) == "typo"         # neighbours exchanged
    assert classify_decimal("0.603", 0.63, 3) == "typo"
    assert classify_fraction("1239/100", "1249/100") == "typo"
    assert classify_fraction("7/31", "7/13") == "typo"
    assert classify_fraction("7/32", "5/13") == "unexplained"


def test_rule_missing_symbol_and_drawings():
    assert classify_complex("-0.298-0.954", -0.29846 - 0.95442j) == "missing symbol"
    assert classify_complex("-0.298-0.955", -0.29846 - 0.95442j) == "unexplained"
    assert classify_drawn_angle("60.75", 60.74783) is None
    assert classify_drawn_angle("60.76", 60.74783) == "drawing slip"
    assert classify_drawn_angle("-187.75", 172.25) is None       # the same direction, another branch


def test_vertex_tolerance_is_what_angle_rounding_explains():
    tol = vertex_tolerance([Rational(7, 2), 6, Rational(15, 2)])
    # O_a rotates about A with lever s_a; O_c with lever s_a + |c - a| = 7.5
    assert tol[0] == pytest.approx(3.5 * 0.005 * 3.141592653589793 / 180 + 1e-6)
    assert tol[2] == pytest.approx(7.5 * 0.005 * 3.141592653589793 / 180 + 1e-6)


def test_the_papers_polygons_are_the_construction_from_its_rounded_angles(paper_values):
    for ex in ("example1", "example2"):
        for fig in paper_values[ex]["figure_tikz"]:
            theta_a = fig["leg_angles"]["a"][0]
            alpha = fig["platform_edges"][0][0]
            joints = drawn_platform(theta_a, alpha, paper_values[ex]["legs"])
            for x, y in fig["platform_polygon"]:
                assert min(abs(complex(float(x), float(y)) - j) for j in joints) < 1e-7


@settings(max_examples=200, deadline=None)
@given(st.floats(-1.5, 1.5, allow_nan=False), st.floats(-1.5, 1.5, allow_nan=False))
def test_a_correctly_printed_value_always_agrees(x, y):
    z = complex(x, y)
    text = format_complex(z)
    assert classify_complex(text, z) is None
    if abs(round(y, 3)) >= 0.001:
        assert classify_complex(format_complex(z.conjugate()), z) == "sign slip"


def test_write_errata_is_byte_stable(tmp_path):
    errata = [Erratum("b", "1", "2", "typo", "one digit"), Erratum("a", "x", "y", "sign slip", "θ flipped", "S")]
    p1, p2 = write_errata(errata, tmp_path / "e1.json"), write_errata(errata, tmp_path / "e2.json")
    assert p1.read_bytes() == p2.read_bytes()
    text = p1.read_text(encoding="utf-8")
    assert text.endswith("]\n") and "θ" in text and text.index('"category"') < text.index('"evidence"')
    assert load_errata(p1) == errata  # the order is the caller's, the keys sorted


# --- the printed numbers of the example chapters -------------------------------------

@pytest.mark.parametrize("printed, value, kind", [
    ("0.944-0.329i", 0.94446895 - 0.32860068j, None),
    ("0.549", 0.54875489, None),
    ("-0.776+0.63i", -0.77646543 + 0.63015985j, None),
    ("0.01+i", 0.01048108 + 0.99994507j, None),
    ("0.954+0.301i", 0.95345705 + 0.30152888j, "rounding slip"),
    ("-0.642+0.766i", -0.64253997 + 0.76625217j, "rounding slip"),
    ("-0.996-0.086i", -0.99631892 + 0.085724015j, "sign slip"),      # the conjugate
    ("-0.298-0.954", -0.29845705 - 0.95442307j, "missing symbol"),   # the lost i
    ("-0.298-0.954", 0.5 + 0.5j, "unexplained"),
    ("-0.776-0.830i", -0.77646543 - 0.63015985j, "typo"),
])
def test_classify_complex_on_the_papers_values(printed, value, kind):
    assert classify_complex(printed, value) == kind


def test_example1_angles_and_the_two_slips():
    kinds = [[classify_decimal(f"{v:g}", a, DEGREE_DIGITS) for v, a in zip(row, p.angles)]
             for row, p in zip(PAPER_S["example1"], postures_in_paper_order("example1"))]
    assert kinds == [[None] * 4, ["rounding slip", None, "rounding slip", None]]


def test_match_printed_pairs_points_in_any_order(paper_values):
    variety = example_solution("example1").variety
    printed = paper_values["example1"]["V_I"]
    idx = match_printed(printed, variety)
    assert len(set(idx)) == len(idx) == 2
    for row, k in zip(printed, idx):
        assert all(classify_complex(t, v) is None for t, v in zip(row, variety[k]))
    assert match_printed(printed, list(reversed(variety))) == [len(variety) - 1 - k for k in idx]
    with pytest.raises(ValueError):
        match_printed(printed * 3, variety)


def test_fewer_disagreeing_coordinates_beat_a_smaller_distance():
    # one sign slip: the right partner agrees in one coordinate, the nearer point in none
    assert match_printed([["0.600", "-0.800"]], [[0.65 - 0j, -0.75 + 0j], [0.6 + 0j, 0.8 + 0j]]) == [1]


def test_posture_distance_is_taken_modulo_360():
    posture = SimpleNamespace(angles=(179.5, -179.5, 0.0, 360.0))
    assert posture_distance(["-179.5", "179.5", "0", "0"], posture) == pytest.approx(2.0)


@pytest.mark.parametrize("bad", ["__import__('os').system('echo pwned')", "1/2*I", "x"])
def test_classifiers_never_evaluate_strings(bad, capfd):
    from rpr3.errors import InputError
    from rpr3.paper.errata_rules import classify_coefficient, classify_fraction
    with pytest.raises(InputError):
        classify_fraction(bad, "1/2")
    if bad != "1/2*I":
        with pytest.raises(InputError):
            classify_coefficient(bad, "1/2")
    assert "pwned" not in capfd.readouterr().out
    assert classify_coefficient("1/3 - 2/5*I", "1/3 + 2/5*I") == ("sign slip", "imaginary part")
