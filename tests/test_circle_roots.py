"""Exact counting of unit-circle roots: Cayley map and Sturm sequences."""
from __future__ import annotations

import cmath
import math

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy import QQ_I, I, Poly, Rational

from rpr3.algebra.selfinversive import self_inversive_factor
from rpr3.certify.circle import cayley_real_form, circle_roots, count_circle_roots, sturm_count

z = sympy.Symbol("z")


def circle_point(p: int, q: int) -> sympy.Expr:
    """The rational point ((p^2 - q^2) + 2pq i) / (p^2 + q^2) of the unit circle."""
    return (Rational(p * p - q * q) + 2 * p * q * I) / (p * p + q * q)


pq = st.tuples(st.integers(-6, 6), st.integers(-6, 6)).filter(lambda t: t != (0, 0))
inside = st.tuples(st.integers(-5, 5), st.integers(-5, 5), st.integers(2, 6)).map(
    lambda t: Rational(t[0], t[2] * 3) + Rational(t[1], t[2] * 3) * I).filter(lambda w: w != 0)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(pq, st.integers(1, 3)), max_size=4), st.lists(inside, max_size=2), pq)
def test_count_matches_the_construction(on_circle, pairs, unit) -> None:
    roots: dict[sympy.Expr, int] = {}
    for (p, q), m in on_circle:
        w = sympy.expand(circle_point(p, q))
        roots[w] = roots.get(w, 0) + m
    expr = circle_point(*unit)                       # a unimodular leading coefficient
    for w, m in roots.items():
        expr *= (z - w) ** m
    for w in pairs:
        expr *= (z - w) * (z - 1 / sympy.conjugate(w))
    f = Poly(sympy.expand(expr), z, domain=QQ_I)
    if f.degree() < 1:
        return
    assert self_inversive_factor(f) is not None
    assert count_circle_roots(f) == len(roots)
    found = circle_roots(f)
    expected = sorted((math.degrees(cmath.phase(complex(w))), m) for w, m in roots.items())
    expected = [(180.0 if a == -180.0 else a, m) for a, m in expected]
    assert [r.multiplicity for r in found] == [m for _, m in sorted(expected)]
    assert [r.argument for r in found] == pytest.approx([a for a, _ in sorted(expected)], abs=1e-9)


def test_root_at_one_is_a_degree_drop() -> None:
    P, m = cayley_real_form(Poly((z - 1) ** 3 * (z + 1) * (z - I), z, domain=QQ_I))
    assert m == 3 and P.degree() == 2 and P.domain == sympy.QQ
    assert [(round(r.argument, 9), r.multiplicity) for r in circle_roots(Poly((z - 1) ** 3 * (z + 1), z))] == [
        (0.0, 3), (180.0, 1)]


def test_not_self_inversive_is_refused() -> None:
    with pytest.raises(ValueError):
        cayley_real_form(Poly(z**2 + 2, z))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-20, 20), min_size=2, max_size=8).filter(lambda c: c[0] != 0),
       st.lists(st.integers(-3, 3), max_size=3))
def test_sturm_counts_distinct_real_roots(coeffs, repeated) -> None:
    x = sympy.Symbol("x")
    P = Poly(coeffs, x) * Poly(np.prod([(x - r) ** 2 for r in repeated]) if repeated else 1, x)
    assert sturm_count(P) == len(set(P.real_roots()))
