"""Numbers at the paper's precision, polynomials in LaTeX, and the tables of the chapters."""
from collections import Counter
from decimal import ROUND_DOWN, Decimal

import mpmath
import pytest
import sympy

from rpr3.core.decimals import (
    COMPLEX_DIGITS,
    DEGREE_DIGITS,
    format_complex,
    format_degrees,
    format_fixed,
    round_decimal,
    to_decimal,
)
from rpr3.core.ideal import VARIABLE_NAMES, VARIABLES
from rpr3.display.formatting import VARIABLE_LATEX, latex, latex_aligned, latex_terms, markdown_table, myst_markup


def test_the_papers_precision():
    assert (COMPLEX_DIGITS, DEGREE_DIGITS) == (3, 2)


def test_formatting_at_the_papers_precision():
    assert format_complex(0.944467 - 0.328604j) == "0.944-0.329i"
    assert format_complex(0.0104 - 0.99995j) == "0.010-1.000i"
    assert format_complex(complex(0.54875, -1e-70)) == "0.549"
    assert format_degrees(-89.39947) == "-89.40" and format_degrees(163.30372) == "163.30"


def test_never_negative_zero():
    assert format_complex(-0.0001 - 0.0001j) == "0.000"
    assert format_complex(-0.0001 + 0.5j) == "0.000+0.500i"
    assert format_complex(0.5 - 0.0004j) == "0.500"
    assert format_degrees(-0.001) == "0.00"
    assert format_complex(2 + 0j) == "2.000"
    assert round_decimal("-0.0004", 3) == 0 and not round_decimal("-0.0004", 3).is_signed()


def test_ties_go_to_the_even_digit_and_truncation_is_available():
    assert [format_fixed(x, 2) for x in ("0.125", "0.135", "-0.125", sympy.Rational(1, 8))] == [
        "0.12", "0.14", "-0.12", "0.12"]
    assert round_decimal(-63.1651269251, 2, ROUND_DOWN) == Decimal("-63.16")


def test_a_60_digit_value_is_rounded_as_itself_not_as_the_nearest_double():
    with mpmath.workdps(60):
        x = mpmath.mpf("0.1234999999999999999999") # the nearest double is 0.1235
    assert float(x) == 0.1235
    assert format_fixed(x, 3) == "0.123"
    assert format_complex(mpmath.mpc(x, 1)) == "0.123+1.000i"


def test_exact_and_printed_inputs():
    assert to_decimal("0.63") == Decimal("0.63")
    assert format_complex(sympy.Rational(3, 2) - sympy.I / 3) == "1.500-0.333i"
    assert format_degrees("29.7") == "29.70"
    assert format_complex(0.953457 + 0.301529j, 6) == "0.953457+0.301529i"


def test_variable_latex_keeps_each_variable_one_atom():
    assert list(VARIABLE_LATEX) == list(VARIABLE_NAMES)
    assert VARIABLE_LATEX["cis_a"] == r"{\operatorname{cis}_{a}}"
    assert VARIABLE_LATEX["cisbar_alpha"] == r"{\overline{\operatorname{cis}}_{\alpha}}"
    assert all(t.startswith("{") and t.endswith("}") for t in VARIABLE_LATEX.values())


def test_latex_in_lex_order_with_gaussian_coefficients():
    cis_a, cisbar_alpha = VARIABLES[0], VARIABLES[-1]
    poly = 3 * cisbar_alpha + cis_a**2 - (1 + sympy.I) * cis_a * cisbar_alpha
    assert latex_terms(poly) == [
        r"{\operatorname{cis}_{a}}^{2}",
        r"+\left(-1 - \mathrm{i}\right) {\operatorname{cis}_{a}} {\overline{\operatorname{cis}}_{\alpha}}",
        r"+3 {\overline{\operatorname{cis}}_{\alpha}}",
    ]
    assert latex(0) == "0"
    assert latex_aligned("g", poly).count(r"&\quad") == 0
    assert latex_aligned("g", poly, max_width=8).count(r"&\quad") == 2


def test_markdown_table_takes_cells_as_they_are_by_default():
    table = markdown_table(["$x$", "y"], [[1, "**a**"], [2.5, None]])
    assert table.splitlines() == ["| $x$ | y |", "|---|---|", "| 1 | **a** |", "| 2.5 | None |"]


def test_markdown_table_escapes_and_marks_up_the_papers_names():
    table = markdown_table(["where", "kind"], [["|g1| on V(I_7), piston_rod <b>", "typo"]], cell=myst_markup)
    assert table.splitlines()[2] == r"| \|$g_1$\| on $\mathbf{V}(I_7)$, piston\_rod \<b\> | typo |"
    assert Counter(table)["\n"] == 2
    assert myst_markup("cisbar_b, cis_alpha, theta_c, alpha-107.36, O_a, s_b, l_ab") == (
        r"$\overline{\operatorname{cis}}_b$, $\operatorname{cis}_\alpha$, $\theta_c$, $\alpha$-107.36, "
        r"$O_a$, $s_b$, $l_{ab}$")


@pytest.mark.parametrize("value", [0.5, -0.5, 1.5, 2.5])
def test_format_fixed_without_digits_keeps_every_digit(value):
    assert Decimal(format_fixed(value)) == to_decimal(value)
