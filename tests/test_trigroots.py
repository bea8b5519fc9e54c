"""Root isolation of rpr3.numeric.trigroots on trigonometric polynomials with known roots."""
from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from rpr3.numeric import trigroots
from rpr3.numeric.batch import GRID, MAX_DEPTH, SUBDIVIDE, grid_tables


@njit(cache=False)
def _isolate_compiled(c, tol, tabs, points, subdivide, max_depth, polish):
    roots = np.empty(trigroots.MAX_ROOTS)
    brackets = np.empty((trigroots.MAX_ROOTS, 2))
    stack = np.empty((trigroots.STACK, 3))
    grid = np.empty(points.shape[0])
    nr, flagged = trigroots._isolate_roots(c, tol, tabs, points, subdivide, max_depth, polish, roots, brackets,
                                          stack, grid)
    return roots[:nr].copy(), brackets[:nr].copy(), flagged


def _isolate(c, tol, tabs, points, polish):
    # SUBDIVIDE and MAX_DEPTH go in as arguments: read as globals inside compiled code they
    # are literals, and _isolate_roots would get a second specialisation (see test_packaging).
    return _isolate_compiled(c, tol, tabs, points, SUBDIVIDE, MAX_DEPTH, polish)


def coefficients(roots: list[float], pairs: list[tuple[float, float]]) -> np.ndarray:
    """``(a0, a1, b1, a2, b2, a3, b3)`` of ``prod sin((theta - r) / 2) * prod (cosh(y) - cos(theta - x))``.

    Each real root ``r`` comes in an even number (a degree-3 polynomial has
    six roots with multiplicity); each ``(x, y)`` is a pair of complex roots
    ``x +- i y`` (no real root).  Fitted exactly by least squares on 64
    points: the product is a trigonometric polynomial of degree
    ``len(roots) / 2 + len(pairs)`` <= 3.
    """
    theta = np.linspace(0, 2 * math.pi, 64, endpoint=False)
    values = np.ones_like(theta)
    for r in roots:
        values *= np.sin((theta - r) / 2)
    for x, y in pairs:
        values *= np.cosh(y) - np.cos(theta - x)
    basis = np.stack([np.ones_like(theta)] + [f(m * theta) for m in (1, 2, 3) for f in (np.cos, np.sin)], axis=1)
    c = np.linalg.lstsq(basis, values, rcond=None)[0]
    return c / np.abs(c).sum()


def circle_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs((a - b + math.pi) % (2 * math.pi) - math.pi)


@st.composite
def known_roots(draw: st.DrawFn) -> tuple[list[float], list[tuple[float, float]]]:
    """0, 2, 4 or 6 real roots at least 1e-3 apart, and complex pairs to make up the degree."""
    real = 2 * draw(st.integers(0, 3))
    roots = sorted(draw(st.lists(st.floats(0, 2 * math.pi), min_size=real, max_size=real)))
    if len(roots) > 1 and min(circle_distance(np.array(roots), np.roll(roots, 1))) < 1e-3:
        roots = []
    pairs = [(draw(st.floats(0, 2 * math.pi)), draw(st.floats(0.05, 2.0))) for _ in range(3 - len(roots) // 2)]
    return roots, pairs


#: At most this share of the examples may be flagged: roots 1e-3 apart or more are isolated on the
#: grid; none of 600 examples of known_roots was flagged, so 7 or more of 60 is a broken isolation.
FLAGGED_SHARE = 0.1


def test_isolated_roots_are_the_known_ones() -> None:
    """Every known root is found once, unless the polynomial is flagged (rarely: the share is checked)."""
    seen = {"examples": 0, "flagged": 0}
    points, tabs = grid_tables(GRID)

    @settings(max_examples=60, deadline=None)
    @given(known_roots())
    def found_once(case) -> None:
        roots, pairs = case
        c = coefficients(roots, pairs)
        polished, _, flagged = _isolate(c, 1e-13, tabs, points, True)
        counted, count_brackets, count_flagged = _isolate(c, 1e-13, tabs, points, False)
        assert flagged == count_flagged and len(polished) == len(counted)
        seen["examples"] += 1
        if flagged:
            seen["flagged"] += 1
            return
        assert_found(c, roots, polished, counted, count_brackets, points)

    found_once()
    assert seen["flagged"] <= FLAGGED_SHARE * seen["examples"], seen


def assert_found(c: np.ndarray, roots: list[float], polished: np.ndarray, counted: np.ndarray,
                 count_brackets: np.ndarray, points: np.ndarray) -> None:
    """The polished roots are the known ones, and each unpolished estimate sits in a bracket holding one."""
    assert len(polished) == len(roots)
    found = np.sort(polished % (2 * math.pi))
    for r in roots:  # each known root is found, to the accuracy the fitted coefficients allow
        slope = sum(m * (c[2 * m] * math.cos(m * r) - c[2 * m - 1] * math.sin(m * r)) for m in (1, 2, 3))
        assert circle_distance(found, r).min() < 1e-12 + 1e-14 / abs(slope)
    for (lo, hi), estimate in zip(count_brackets, counted):   # unpolished: a bracket holding the root
        assert lo <= estimate <= hi
        assert any(lo - 1e-12 <= (r - points[0]) % (2 * math.pi) + points[0] <= hi + 1e-12 for r in roots)


def test_close_roots_are_certified_or_flagged() -> None:
    points, tabs = grid_tables(GRID)
    for gap in (1e-2, 1e-4, 1e-5):
        c = coefficients([1.0, 1.0 + gap, 4.0, 5.0], [(2.5, 0.3)])
        roots, _, flagged = _isolate(c, 1e-13, tabs, points, True)
        assert not flagged and len(roots) == 4 and circle_distance(np.sort(roots), 1.0 + gap).min() < 1e-9
    c = coefficients([1.0, 1.0, 4.0, 5.0], [(2.5, 0.3)])       # a double root: never certified
    assert _isolate(c, 1e-13, tabs, points, True)[2]
