from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given
from hypothesis import strategies as st
from sympy import I, Rational, conjugate, simplify

from rpr3.algebra.inversion import are_harmonic_conjugates, harmonic_ratios, inversion_relation, invert, invert_unit
from rpr3.core.numbers import QI
from rpr3.errors import InputError

finite = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False, allow_infinity=False)
gauss = st.builds(lambda p, q: p + q * I, st.fractions(max_denominator=1000).map(lambda f: Rational(f.numerator, f.denominator)),
                  st.fractions(max_denominator=1000).map(lambda f: Rational(f.numerator, f.denominator)))


def test_theorem_1_exactly():
    z, c, r = 2 + I, Rational(1, 2) - I, Rational(3, 2)
    z_inv = invert(z, c, r)
    assert inversion_relation(z, z_inv, c, r) == 0
    # z' lies on the ray from c through z
    ratio = simplify((z_inv - c) / (z - c))
    assert ratio.is_real and ratio > 0


def test_corollary_1_unit_circle():
    z = Rational(1, 2) + I / 3
    assert simplify(invert_unit(z) - z / (z * conjugate(z))) == 0
    assert invert_unit(sympy.exp(I * sympy.pi / 7)) == sympy.exp(I * sympy.pi / 7)  # points of S are fixed


def test_inside_goes_outside():
    z = np.array([0.3 + 0.1j, 2 - 5j])
    w = invert_unit(z)
    assert np.all((np.abs(z) < 1) != (np.abs(w) < 1))


def test_centre_has_no_inverse():
    with pytest.raises(ValueError):
        invert(0)
    with pytest.raises(ValueError):
        invert(sympy.Integer(1), 1, 2)
    with pytest.raises(ValueError):
        invert(1 + 1j, 0, -1)


@given(gauss.filter(lambda z: z != 0))
def test_inversion_is_an_involution_exactly(z):
    assert simplify(invert_unit(invert_unit(z)) - z) == 0


@given(finite, finite, finite, finite, st.floats(min_value=1e-2, max_value=1e2))
def test_inversion_is_an_involution_numerically(x, y, cx, cy, r):
    z, c = complex(x, y), complex(cx, cy)
    if abs(z - c) < 1e-3:
        return
    # inverting twice loses about |c| |z - c|**2 / r**2 units of the last place
    tol = 1e-12 * (1 + abs(c)) * (1 + abs(z - c)) ** 2 / r**2
    assert abs(invert(invert(z, c, r), c, r) - z) <= tol


def test_proposition_1_harmonic_conjugates():
    z = Rational(1, 2)
    assert harmonic_ratios(z, 1 / z) == (3, 3)
    assert are_harmonic_conjugates(z, invert_unit(z))
    assert not are_harmonic_conjugates(z, Rational(3))


@given(st.fractions(max_denominator=10**4).filter(lambda f: f not in (0, 1, -1)))
def test_proposition_1_for_every_real_z(f):
    z = Rational(f.numerator, f.denominator)
    assert are_harmonic_conjugates(z, 1 / z)
    assert are_harmonic_conjugates(float(z), 1 / float(z), tol=1e-9)


HOSTILE = ["__import__('os').system('echo pwned')", "exec('x=1')", "lambda: 1", "x", "sqrt(2)", "1/0", "٣", ""]


@pytest.mark.parametrize("text", HOSTILE)
@pytest.mark.parametrize("call", [
    lambda s: invert(s),
    lambda s: invert(2, center=s),
    lambda s: invert(2, radius=s),
    lambda s: invert_unit(s),
    lambda s: inversion_relation(s, 2),
    lambda s: harmonic_ratios(Rational(1, 2), s),
    lambda s: are_harmonic_conjugates(s, 2),
])
def test_strings_are_parsed_never_evaluated(text, call, capfd, monkeypatch):
    import os
    monkeypatch.setattr(os, "system", lambda *a: pytest.fail("os.system was called"))
    with pytest.raises(InputError):
        call(text)
    assert "pwned" not in capfd.readouterr().out


def test_strings_are_exact():
    assert invert("1/2") == 2 and isinstance(invert("1/2"), sympy.Integer)
    assert invert("1/2 + I/2") == 1 + I
    assert invert("3", center="1", radius="2") == 3
    assert inversion_relation("1/2", "2") == 0
    assert harmonic_ratios("1/2", "2") == (3, 3)
    assert are_harmonic_conjugates("1/3", "3") and not are_harmonic_conjugates("1/3", "3.000000000001")


def test_qi_and_fraction_are_exact():
    assert invert(Fraction(1, 3)) == 3 and isinstance(invert(Fraction(1, 3)), sympy.Basic)
    assert invert(QI(0, Fraction(1, 2))) == 2 * I
    # exact: 1/3 and 3.000000000001 are not harmonic conjugates, though they are to 1e-12
    assert not are_harmonic_conjugates(Fraction(1, 3), Fraction(3000000000001, 10**12))
    assert are_harmonic_conjugates(1 / 3, 3.000000000001)


def test_exact_errors_are_input_errors():
    with pytest.raises(InputError):
        invert("0")
    with pytest.raises(InputError):
        invert("2", radius="-1")
