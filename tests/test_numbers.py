from fractions import Fraction

import pytest
import sympy
from hypothesis import given, strategies as st
from sympy import I, Rational

from rpr3.core.numbers import MAX_DIGITS, InputError, gaussian, positive_rational


@pytest.mark.parametrize("text, expected", [
    ("7/2", Rational(7, 2)),
    ("15.91", Rational(1591, 100)),
    ("3+7*I", 3 + 7 * I),
    ("3 + 7i", 3 + 7 * I),
    ("-2.5i", -Rational(5, 2) * I),
    ("I*3", 3 * I),
    ("-I", -I),
    ("1e-3 - 4/3*I", Rational(1, 1000) - Rational(4, 3) * I),
    ("8*I", 8 * I),
])
def test_strings_are_read_exactly(text, expected):
    assert gaussian(text) == expected


def test_floats_are_read_by_their_decimal_repr():
    assert gaussian(0.1) == Rational(1, 10)
    assert gaussian(15.91) == Rational(1591, 100)
    assert gaussian(2 + 0.5j) == 2 + I / 2


def test_ints_fractions_and_sympy_values():
    assert gaussian(3) == 3
    assert gaussian(Fraction(7, 2)) == Rational(7, 2)
    assert gaussian(Rational(1, 3) + 2 * I) == Rational(1, 3) + 2 * I


@pytest.mark.parametrize("bad", [
    "nan", "inf", "", "3+", "abc", "1/0", "2+3i+4", "3 4", "__import__('os')",
    "9" * (MAX_DIGITS + 1), "1e999", float("nan"), float("inf"), None, True, [1], sympy.sqrt(2),
])
def test_bad_values_are_refused(bad):
    with pytest.raises(InputError):
        gaussian(bad)


@pytest.mark.parametrize("bad", ["0", "-1", "2+I", "-0.5", 0])
def test_leg_lengths_must_be_positive_reals(bad):
    with pytest.raises(InputError):
        positive_rational(bad, "leg")


@given(st.fractions(max_denominator=10**6), st.fractions(max_denominator=10**6))
def test_round_trip_through_the_printed_form(p, q):
    z = Rational(p.numerator, p.denominator) + Rational(q.numerator, q.denominator) * I
    assert gaussian(str(z)) == z
