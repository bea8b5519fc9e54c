"""Certified roots of self-inversive polynomials (rpr3.certify.roots) against polynomials built from their roots."""

from __future__ import annotations

from flint import acb, arb, ctx, fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from rpr3.algebra.gausspoly import GaussPoly
from rpr3.certify.roots import certified_roots, circle_root_count

T = GaussPoly.gen()


def circle_point(p: int, q: int) -> tuple[fmpq, fmpq]:
    """The rational point ((p^2 - q^2) + 2pq i) / (p^2 + q^2) of the unit circle."""
    n = p * p + q * q
    return fmpq(p * p - q * q, n), fmpq(2 * p * q, n)


def linear(z: tuple[fmpq, fmpq]) -> GaussPoly:
    return T - GaussPoly.const(z)


def _contains(root, z: tuple[fmpq, fmpq]) -> bool:
    """Whether the root's ball contains the exact ``z`` (as a ball far narrower than the root's)."""
    saved = ctx.prec
    ctx.prec = 1024
    try:
        return root.ball.contains(acb(arb(z[0]), arb(z[1])))
    finally:
        ctx.prec = saved


pq = st.tuples(st.integers(-6, 6), st.integers(-6, 6)).filter(lambda t: t != (0, 0))
inside = st.tuples(st.integers(-5, 5), st.integers(-5, 5), st.integers(2, 6)).filter(lambda t: t[:2] != (0, 0))


@settings(max_examples=80, deadline=None)
@given(
    st.lists(st.tuples(pq, st.integers(1, 3)), max_size=4),
    st.lists(st.tuples(inside, st.integers(1, 2)), max_size=2),
    pq,
)
def test_roots_multiplicities_and_circle_match_the_construction(on_circle, pairs, unit) -> None:
    """Every root found is one put in, with its multiplicity, and on the circle exactly when it was put there."""
    expected: dict[tuple[fmpq, fmpq], tuple[int, bool]] = {}
    for (p, q), m in on_circle:
        z = circle_point(p, q)
        expected[z] = (expected.get(z, (0, True))[0] + m, True)
    for (a, b, d), m in pairs:
        w = (fmpq(a, 3 * d), fmpq(b, 3 * d))  # a^2 + b^2 = 9 d^2 has no solution here: w is off the circle
        n = w[0] * w[0] + w[1] * w[1]
        for z in (w, (w[0] / n, w[1] / n)):
            expected[z] = (expected.get(z, (0, False))[0] + m, False)
    f = GaussPoly.const(circle_point(*unit))  # a unimodular leading coefficient: f stays self-inversive
    for z, (m, _) in expected.items():
        for _ in range(m):
            f = f * linear(z)
    if f.degree() < 1:
        return
    found = certified_roots(f)
    assert len(found) == len(expected)
    assert sum(r.multiplicity for r in found) == f.degree()
    for z, (m, on) in expected.items():
        hits = [r for r in found if _contains(r, z)]
        assert len(hits) == 1, (z, found)
        assert hits[0].multiplicity == m and hits[0].on_circle is on
    assert sum(r.on_circle for r in found) == circle_root_count(f)


def test_close_roots_are_separated_and_a_multiple_root_is_one_ball() -> None:
    """Two circle roots 1e-30 apart in angle are two balls; a triple root on the circle is one, of multiplicity 3."""
    z1, z2 = circle_point(10**15, 1), circle_point(10**15 + 1, 1)
    f = linear(z1) * linear(z2) * linear(circle_point(1, 2)) * linear(circle_point(1, 2)) * linear(circle_point(1, 2))
    found = certified_roots(f)
    assert sorted(r.multiplicity for r in found) == [1, 1, 3]
    assert all(r.on_circle for r in found)
    for z in (z1, z2):
        assert [r.multiplicity for r in found if _contains(r, z)] == [1]


def test_the_root_one_is_exact() -> None:
    """``t = 1``, lost to the Cayley form's degree drop, comes back exactly with its multiplicity."""
    f = linear((fmpq(1), fmpq(0))) * linear((fmpq(1), fmpq(0))) * (T + 1)
    found = certified_roots(f)
    assert [(r.exact, r.multiplicity, r.on_circle) for r in found if r.exact] == [((1, 0), 2, True)]
    assert [r.multiplicity for r in found if not r.exact] == [1]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.fractions(min_value=-10**6, max_value=10**6, max_denominator=10**6), st.integers(1, 3)),
                min_size=0, max_size=5),
       st.integers(1, 50), st.integers(0, 400))
def test_real_roots_of_polynomials_built_from_them(roots, c, spread):
    """Sturm counts, and isolating intervals of each square-free factor, against rational roots put in,
    with a root-free quadratic x**2 + c, and a factor with roots 10**-spread and 10**spread (far apart)."""
    from flint import fmpq_poly

    from rpr3.certify.isolate import real_roots
    from rpr3.certify.sturm import real_root_count

    distinct: dict = {}
    for r, k in roots:
        distinct[fmpq(r.numerator, r.denominator)] = distinct.get(fmpq(r.numerator, r.denominator), 0) + k
    P = fmpq_poly([c, 0, 1])
    for r, k in distinct.items():
        P *= fmpq_poly([-r, 1]) ** k
    far = fmpq(10) ** spread
    P *= fmpq_poly([1, -(far + 1 / far), 1])   # roots far and 1/far
    distinct[far] = distinct.get(far, 0) + 1
    distinct[1 / far] = distinct.get(1 / far, 0) + 1
    assert real_root_count(P) == len(distinct)
    intervals = sorted((lo, hi, k) for factor, k in P.factor_squarefree()[1] for lo, hi in real_roots(factor))
    assert len(intervals) == len(distinct)
    for (lo, hi, k), r in zip(intervals, sorted(distinct)):
        assert lo < r < hi and k == distinct[r]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-10**9, 10**9), min_size=2, max_size=8).filter(lambda c: c[-1] != 0))
def test_real_root_count_agrees_with_sympy(coefficients):
    """The Sturm count against sympy's own (an independent implementation)."""
    import sympy
    from flint import fmpq_poly

    from rpr3.certify.sturm import real_root_count

    x = sympy.Symbol("x")
    expected = len(set(sympy.Poly(list(reversed(coefficients)), x).real_roots()))
    assert real_root_count(fmpq_poly(coefficients)) == expected
