from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st
from sympy import I, Rational

from rpr3.core.geometry import parse_legs
from rpr3.core.numbers import MAX_DIGITS, QI, InputError, gaussian, positive_rational, qi_from_sympy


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
    "9" * (MAX_DIGITS + 1), f"1e{MAX_DIGITS + 1}", f"1e-{MAX_DIGITS + 1}", float("nan"), float("inf"), None, True, [1], sympy.sqrt(2),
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


@pytest.mark.parametrize("bad", [
    "٣", "３", "2²", "²", "1/٣", "٣+I",  # noqa: RUF001 (Arabic-Indic, fullwidth, superscript digits)
    "1\x00", "1\n", "\x1b[31m1", "1\u200b", "1\r", "7/2\t\x07",  # control / invisible characters
    "1" * (MAX_DIGITS + 1), " " * 60 + "1" * (MAX_DIGITS - 59),
])
def test_non_ascii_digits_control_characters_and_long_strings_refused(bad):
    with pytest.raises(InputError):
        gaussian(bad)
    with pytest.raises(InputError):
        positive_rational(bad, "leg")


def test_max_digits_is_the_limit_and_is_read_exactly():
    """10,000 digits and more are read exactly (beyond Python's 4300-digit cap on int(str)); one more is refused."""
    assert MAX_DIGITS >= 10_000
    assert gaussian("1" * MAX_DIGITS) == (10**MAX_DIGITS - 1) // 9
    digits = "7" * 5000 + "/" + "3" * (MAX_DIGITS - 5001)
    assert gaussian(digits) == QI(Fraction((10**5000 - 1) // 9 * 7, (10 ** (MAX_DIGITS - 5001) - 1) // 3))
    assert str(gaussian(digits)) == digits
    assert gaussian("1e-" + str(MAX_DIGITS)) == Fraction(1, 10**MAX_DIGITS)
    with pytest.raises(InputError, match="too long"):
        gaussian("1" * (MAX_DIGITS + 1))


def test_error_messages_escape_control_characters():
    with pytest.raises(InputError) as info:
        gaussian("1\x1b[2J")
    assert "\x1b" not in str(info.value) and "\\x1b" in str(info.value)


def test_numpy_scalars_and_decimal_accepted():
    assert positive_rational(np.float64(2.5)) == Fraction(5, 2)
    assert positive_rational(np.float32(2.5)) == Fraction(5, 2)
    assert positive_rational(np.float32(0.1)) == Fraction(1, 10)  # read by its shortest str, not its binary value
    assert positive_rational(np.int64(7)) == 7
    assert positive_rational(Decimal("2.5")) == Fraction(5, 2)
    assert gaussian(np.complex128(1 + 2j)) == QI(1, 2)


@pytest.mark.parametrize("bad", [True, False, np.bool_(True), Decimal("NaN"), Decimal("Infinity"), np.float64("nan"),
                                 np.array([1.0]), Decimal("1" * (MAX_DIGITS + 1))])
def test_bools_and_non_finite_refused(bad):
    with pytest.raises(InputError):
        gaussian(bad)


def test_legs_from_numpy_arrays_and_sequences():
    assert parse_legs(np.array([2, 3.5, 2.5])) == (2, Fraction(7, 2), Fraction(5, 2))
    assert parse_legs(np.array([2, 7, 5], dtype=np.int64)) == (2, 7, 5)
    assert parse_legs([np.float64(2), np.float32(3.5), Decimal("2.5")]) == (2, Fraction(7, 2), Fraction(5, 2))


@pytest.mark.parametrize("bad", [{2, 3, 4}, frozenset({2, 3, 4}), {"a": 1, "b": 2, "c": 3}, "234", b"234",
                                 np.array([[2, 3, 4]]), np.array([2, 3]), [2, 3], [2, 3, 4, 5], (True, 2, 3), 3])
def test_bad_leg_collections_refused(bad):
    with pytest.raises(InputError):
        parse_legs(bad)


@pytest.mark.parametrize("text", ["1/2", "__import__('os').system('true')", b"1"])
def test_qi_from_sympy_reads_no_text(text):
    """Text goes through the grammar (``gaussian``); the sympy bridge refuses it before sympy sees it."""
    with pytest.raises(InputError, match="not a Gaussian rational"):
        qi_from_sympy(text)


def test_qi_from_sympy_takes_numbers_and_sympy_values():
    assert qi_from_sympy(Fraction(1, 3)) == QI(Fraction(1, 3), 0) == qi_from_sympy(Rational(1, 3))
    assert qi_from_sympy(Rational(1, 2) - 3 * I) == gaussian("1/2 - 3*I")
