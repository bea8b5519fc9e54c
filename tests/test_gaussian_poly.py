"""Arithmetic in Q(i)[t] on python-flint pairs, against sympy's."""
from __future__ import annotations

import pytest
import sympy
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy import QQ_I, I, Poly, Rational

from rpr3.algebra.gausspoly import GaussPoly, gaussian_parts

t = sympy.Symbol("t")
rational = st.fractions(min_value=-50, max_value=50, max_denominator=9)
gauss = st.tuples(rational, rational)
polys = st.lists(gauss, min_size=1, max_size=7).map(
    lambda cs: GaussPoly.from_coeffs([(fmpq(a.numerator, a.denominator), fmpq(b.numerator, b.denominator)) for a, b in cs]))


def sym(f: GaussPoly) -> Poly:
    return Poly(f.as_expr(t), t, domain=QQ_I)


@settings(max_examples=60, deadline=None)
@given(polys, polys)
def test_ring_operations_match_sympy(f: GaussPoly, g: GaussPoly) -> None:
    assert sym(f * g) == sym(f) * sym(g)
    assert sym(f + g) == sym(f) + sym(g)
    assert sym(f - g) == sym(f) - sym(g)


@settings(max_examples=60, deadline=None)
@given(polys, polys)
def test_divrem_and_gcd_match_sympy(f: GaussPoly, g: GaussPoly) -> None:
    if g.degree() < 0:
        return
    m = g.monic()
    q, r = f.divrem(m)
    assert q * m + r == f and r.degree() < m.degree()
    if not f.is_zero():
        assert sym(f.gcd(g)) == sympy.gcd(sym(f), sym(g)).monic()


@settings(max_examples=40, deadline=None)
@given(polys, polys)
def test_invmod_exactly_when_coprime(f: GaussPoly, g: GaussPoly) -> None:
    if g.degree() < 1:
        return
    m = g.monic()
    inv = f.invmod(m)
    coprime = f.rem(m).degree() >= 0 and f.gcd(m).degree() == 0
    assert (inv is not None) == coprime
    if inv is not None:
        assert inv.mulmod(f, m) == GaussPoly.const(1)


def test_divmod_many_divides_every_numerator() -> None:
    tt = GaussPoly.gen()
    m = (tt * tt * tt - GaussPoly.const(2 + 0 * I) + GaussPoly.const(I) * tt).monic()
    d = tt + GaussPoly.const(3)
    nums = [tt, GaussPoly.const(1), tt * tt + GaussPoly.const(I)]
    for q, g in zip(d.divmod_many(nums, m), nums):
        assert q.mulmod(d, m) == g.rem(m)


def test_conjugate_reciprocal_and_parts() -> None:
    f = GaussPoly.from_coeffs([(fmpq(3), fmpq(0)), (fmpq(0), fmpq(1)), (fmpq(1), fmpq(0))])  # t^2 + i t + 3
    assert sym(f.conjugate_reciprocal()) == Poly(3 * t**2 - I * t + 1, t, domain=QQ_I)
    assert gaussian_parts(Rational(1, 3) - 2 * I) == (fmpq(1, 3), fmpq(-2))
    with pytest.raises(ValueError):
        gaussian_parts(sympy.sqrt(2))
