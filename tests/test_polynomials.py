
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy import QQ_I, I, Poly, Rational, Symbol, conjugate, expand

from rpr3.algebra.selfinversive import (
    classify_roots,
    conjugate_reciprocal,
    is_self_inversive,
    is_self_reciprocal,
    reciprocal,
    self_inversive_factor,
)

z = Symbol("z")
G8 = z**4 - Rational(213, 50) * z**3 + Rational(165857, 25600) * z**2 - Rational(213, 50) * z + 1
H8 = z**4 - Rational(131, 100) * z**3 + Rational(12409, 14400) * z**2 - Rational(131, 100) * z + 1


def test_conjugate_reciprocal_matches_its_definition():
    f = (2 + I) * z**3 - I * z + Rational(1, 3)
    # coefficient form, as in the paper: f*(z) = sum conj(c_{n-i}) z^i
    assert conjugate_reciprocal(f, z).all_coeffs() == [Rational(1, 3), I, 0, 2 - I]


def test_reciprocal_reverses_coefficients():
    assert reciprocal(2 * z**2 + 5 * z + 1, z).all_coeffs() == [1, 5, 2]


def test_the_papers_eliminants_are_self_reciprocal_and_self_inversive():
    for f in (G8, H8):
        assert is_self_reciprocal(f, z)
        assert is_self_inversive(f, z, strict=True)
        assert self_inversive_factor(f, z) == 1


def test_unimodular_factor_other_than_one():
    f = z**2 + (1 + I) * z + I  # f* = z^2 + (1 - I) z - I = -I f
    assert self_inversive_factor(f, z) == -I
    assert is_self_inversive(f, z) and not is_self_inversive(f, z, strict=True)
    assert not is_self_reciprocal(f, z)


def test_not_self_inversive():
    assert self_inversive_factor(z**2 + 2, z) is None
    assert self_inversive_factor(z**3 + z, z) is None  # a root at 0 has no inverse
    with pytest.raises(ValueError):
        self_inversive_factor(sympy.Integer(0) * z, z)


def test_classification_of_g8():
    roots = [complex(r) for r in Poly(G8, z).nroots(n=30)]
    c = classify_roots(roots)
    assert len(c.on_circle) == 2 and len(c.inversive_pairs) == 1 and not c.unpaired
    inner, outer = c.inversive_pairs[0]
    assert abs(inner * outer.conjugate() - 1) < 1e-12


def _gaussian(draw_p, draw_q):
    return Rational(draw_p.numerator, draw_p.denominator) + Rational(draw_q.numerator, draw_q.denominator) * I


fractions = st.fractions(min_value=-20, max_value=20, max_denominator=50)


@st.composite
def self_inversive_polynomials(draw):
    """f = g + u g* has f* = conj(u) f... built as a product of root pairs and circle roots."""
    n_pairs = draw(st.integers(0, 2))
    n_circle = draw(st.integers(0 if n_pairs else 1, 3))
    f = sympy.Integer(1)
    for _ in range(n_pairs):
        w = _gaussian(draw(fractions), draw(fractions))
        if w == 0 or expand(w * conjugate(w)) == 1:
            w = Rational(1, 2)
        f *= (z - w) * (z - 1 / conjugate(w))
    for _ in range(n_circle):
        t = Rational(draw(fractions))
        f *= z - (1 - t**2 + 2 * t * I) / (1 + t**2)  # a rational point of the unit circle
    return Poly(expand(f), z, domain=QQ_I)


@settings(max_examples=40, deadline=None)
@given(self_inversive_polynomials())
def test_roots_of_self_inversive_polynomials_are_closed_under_inversion(f):
    assert self_inversive_factor(f) is not None
    roots = [complex(r) for r in f.sqf_part().nroots(n=30, maxsteps=200)]
    for r in roots:
        image = 1 / r.conjugate()
        assert min(abs(image - s) for s in roots) <= 1e-6 * max(1, abs(image))
