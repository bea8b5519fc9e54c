"""Reading the paper's transcription: printed polynomials and complex numbers, as printed."""
import re

import pytest
from sympy import I, Rational

from rpr3.algebra.groebner import eliminate
from rpr3.core.geometry import PAPER_EXAMPLES
from rpr3.core.ideal import VARIABLE_NAMES, position_ideal
from rpr3.paper.transcription import (
    compare_basis,
    compare_polynomials,
    parse_printed_complex,
    parse_printed_polynomial,
    split_printed_complex,
)


@pytest.mark.parametrize("text, value", [
    ("0.944-0.329i", 0.944 - 0.329j), ("1.822", 1.822), ("0.01-i", 0.01 - 1j), ("0.01+i", 0.01 + 1j),
    ("-0.776+0.63i", -0.776 + 0.63j), ("-0.626+0.780i", -0.626 + 0.78j), ("0.549", 0.549),
])
def test_parse_printed_complex_on_the_papers_forms(text, value):
    assert parse_printed_complex(text) == value


@pytest.mark.parametrize("text", ["-0.298-0.954", "0.944-0.329", "i0.5", "", "0.9.1"])
def test_parse_printed_complex_refuses_what_is_not_a_number(text):
    with pytest.raises(ValueError):
        parse_printed_complex(text)


def test_split_keeps_the_printed_digits():
    assert split_printed_complex("-0.776+0.63i") == ("-0.776", "+0.63")
    assert split_printed_complex("0.01+i") == ("0.01", "+1")


def test_transcribed_caption_texts_agree_with_caption_numbers(paper_values):
    for ex in ("example1", "example2"):
        for text, numbers in zip(paper_values[ex]["figure_caption_texts"], paper_values[ex]["figure_captions"]):
            assert re.findall(r"(-?\d+(?:\.\d+)?)\$", text) == numbers


@pytest.mark.parametrize("example", ["example1", "example2"])
def test_printed_basis_is_paired_by_leading_variable(paper_values, example):
    elimination = eliminate(position_ideal(PAPER_EXAMPLES[example]))
    comparison = compare_basis(paper_values[example]["basis"], elimination)
    assert [c.variable for c in comparison] == list(VARIABLE_NAMES)
    assert [c.name[1:] for c in comparison] == [str(k) for k in range(1, 9)]
    assert all(c.recomputed_residual < 1e-40 for c in comparison)


def test_compare_basis_refuses_a_basis_with_other_leading_variables(paper_values):
    elimination = eliminate(position_ideal(PAPER_EXAMPLES["example1"]))
    with pytest.raises(ValueError, match="leading variables"):
        compare_basis({"g8": paper_values["example1"]["basis"]["g8"]}, elimination)


def test_compare_polynomials_lists_each_differing_coefficient():
    p = parse_printed_polynomial("cisbar_alpha**2 + (1/2 + I)*cisbar_alpha + 1/3")
    q = parse_printed_polynomial("cisbar_alpha**2 + (1/2 - I)*cisbar_alpha + 1/3")
    (m,) = compare_polynomials(p, q)
    assert m.monomial == "cisbar_alpha" and compare_polynomials(p, p) == []


@pytest.mark.parametrize("text", [
    "__import__('os').system('echo pwned')", "cisbar_alpha.__class__", "exp(cisbar_alpha)",
    "2**99**99", "cisbar_alpha**(10**9)", "cisbar_alpha**123", "x + 1", "1" * 20_001,
])
def test_printed_polynomials_are_checked_before_sympy(text, capfd):
    from rpr3.errors import InputError
    from rpr3.paper.transcription import parse_printed_polynomial
    with pytest.raises(InputError):
        parse_printed_polynomial(text)
    assert "pwned" not in capfd.readouterr().out


def test_printed_polynomial_small_powers_accepted():
    from rpr3.paper.transcription import parse_printed_polynomial
    assert parse_printed_polynomial("cisbar_alpha**12 + (1/2 - I)*cisbar_alpha").coeffs()[-1] == Rational(1, 2) - I


@pytest.mark.parametrize("text", [
    "(((cisbar_alpha + 1)**99)**99)**99",       # 34 characters, once an exhausted memory
    "(cisbar_alpha + cis_a + cis_b + cis_c + cisbar_a + cisbar_b)**20",   # too many terms
    "cisbar_alpha**65", "(cisbar_alpha + 1)/(cisbar_alpha)", "1/0", "1/(I - I)", "cisbar_alpha ** -1",
    "3 cisbar_alpha", "cisbar_alpha +", "(1 + I", "1 + I)", "٣*cisbar_alpha", "cis_a**2**2",
])
def test_printed_polynomials_are_read_by_the_grammar_within_bounds(text):
    from rpr3.errors import InputError
    from rpr3.paper.transcription import parse_printed_polynomial
    with pytest.raises(InputError):
        parse_printed_polynomial(text)


def test_printed_polynomials_agree_with_sympy_on_the_transcription(paper_values):
    """Every printed basis element, read by the grammar, equals sympy's reading of the same text."""
    import sympy

    from rpr3.core.ideal import VARIABLE_NAMES, VARIABLES
    from rpr3.paper.transcription import parse_printed_polynomial
    names = dict(zip(VARIABLE_NAMES, VARIABLES)) | {"I": sympy.I}
    for example in ("example1", "example2"):
        for text in paper_values[example]["basis"].values():
            expected = sympy.expand(sympy.sympify(text, locals=names, rational=True))   # the transcription is ours
            assert sympy.expand(parse_printed_polynomial(text).as_expr() - expected) == 0
    assert parse_printed_polynomial("(cisbar_alpha - 1/2)**2 * 4 / 2").as_expr() == sympy.expand(
        2 * (VARIABLES[-1] - sympy.Rational(1, 2)) ** 2)
