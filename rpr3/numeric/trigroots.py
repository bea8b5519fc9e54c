"""Certified roots of a real trigonometric polynomial of degree three, compiled (numba).

The root-isolation half of :mod:`rpr3.numeric.kernel`: ``_isolate_roots``
finds the zeros of ``F(theta) = a0 + sum_{m<=3} a_m cos(m theta) + b_m
sin(m theta)`` on certified cells of a grid and polishes each by a bracketed
Halley iteration (or, to count only, brackets them); ``_dedupe_roots`` sorts them modulo ``2 pi``.  The
mathematics (global and local derivative bounds, the slack ``2 tol`` that
makes a test on computed values hold for the exact ``F``) is in
:mod:`rpr3.numeric.batch`.  Called from compiled code only (every
function is private: none has a Python wrapper, and none checks an array's size).

Examples
--------
Compiled code calls these (no Python wrapper is built).  Through the batch
solver: legs about ``1e-9`` past the paper's 2 -> 4 boundary give two roots
``5e-5`` rad apart, certified without the exact re-solve:

>>> import numpy as np
>>> from rpr3.numeric.batch import solve_batch
>>> sol = solve_batch([[3.32299634508912, 5.70499390848186, 6.90998781696373]])
>>> sol.count.tolist(), sol.resolved.tolist(), np.round(sol.alpha[0, 1:3], 4).tolist()
([4], [False], [-0.0016, 0.0016])
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import types

from .jit import jit

# The compiled functions are private: they have no Python wrapper (called from Python they
# would crash the interpreter) and trust their callers for array sizes.
__all__ = ["HELPER", "EPS", "MAX_ROOTS", "STACK"]

#: Options of the helper functions, called from compiled code only: no Python or C wrapper to build,
#: and no reference counting (``_nrt``): a helper neither allocates nor keeps an array, and
#: otherwise each call increments and decrements the count of every array argument, atomic
#: operations that cost a share of the kernel's time.  ``contract``, the one fast-math
#: flag allowed, lets the compiler fuse ``a * b + c`` into one instruction rounded once (where
#: the processor has it): each such result is as accurate or more than the two roundings it
#: replaces, so every error bound of the kernel still holds; it does not reorder or drop
#: operations as the other flags would.
HELPER: dict[str, Any] = {
    "error_model": "numpy",
    "no_cpython_wrapper": True,
    "no_cfunc_wrapper": True,
    "_nrt": False,
    "fastmath": {"contract"},
}
# Explicit signatures for the helpers called with literal integers: without one, numba
# compiles a specialisation per literal (``_dot`` four times, ``_local`` four times).
_f64, _i64, _vec = types.float64, types.int64, types.float64[::1]
_mat, _tabs, _ends = types.float64[:, ::1], types.float64[:, :, ::1], types.UniTuple(types.float64, 4)

EPS = float(np.finfo(np.float64).eps)
#: Room for roots per triple (six at most, more only from rounding near double roots).
MAX_ROOTS = 16
#: Pending cells per triple before giving up on a subdivision (then: flagged).
STACK = 256
#: Roots of one triple closer than this (radians) are one root seen twice: rounding
#: splits a double root of F into two up to a few 1e-7 apart.
_SAME_ROOT = 2e-6
#: ``|F|`` (unit amplitude) at an extremum below which it is a double root: rounding
#: in the coefficients and values of F is a few 1e-16.
_DOUBLE = 64.0 * EPS


@jit(**HELPER)
def _derivatives(c, th):
    """``F, F', F'', F'''`` of the trigonometric polynomial ``c`` at ``th``."""
    cs, sn = math.cos(th), math.sin(th)
    c2, s2 = 2.0 * cs * cs - 1.0, 2.0 * sn * cs
    c3, s3 = cs * (2.0 * c2 - 1.0), sn * (2.0 * c2 + 1.0)
    h1 = c[1] * cs + c[2] * sn
    h2 = c[3] * c2 + c[4] * s2
    h3 = c[5] * c3 + c[6] * s3
    d1 = c[2] * cs - c[1] * sn
    d2 = c[4] * c2 - c[3] * s2
    d3 = c[6] * c3 - c[5] * s3
    return (c[0] + h1 + h2 + h3, d1 + 2.0 * d2 + 3.0 * d3, -(h1 + 4.0 * h2 + 9.0 * h3), -(d1 + 8.0 * d2 + 27.0 * d3))


@jit(**HELPER)
def _hermite_start(lo, hi, f0, f1, d0, d1):
    """Zero of the cubic Hermite interpolant of ``F`` on ``[lo, hi]`` (two Newton steps from the secant point).

    Its error is ``O(B4 h**4)``.  The start for a zero of ``F'`` (interpolating
    ``F'`` and ``F''``), where a quintic would need ``F''''``.
    """
    h = hi - lo
    m0, m1 = d0 * h, d1 * h
    x = f0 / (f0 - f1)
    for _ in range(2):
        x2 = x * x
        x3 = x2 * x
        H = (2 * x3 - 3 * x2 + 1) * f0 + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * f1 + (x3 - x2) * m1
        dH = (6 * x2 - 6 * x) * f0 + (3 * x2 - 4 * x + 1) * m0 + (-6 * x2 + 6 * x) * f1 + (3 * x2 - 2 * x) * m1
        if dH == 0.0:
            break
        x = min(max(x - H / dH, 0.0), 1.0)
    return lo + x * h


@jit(_f64(_f64, _f64, _f64, _f64, _f64, _f64, _f64, _f64), **HELPER)
def _hermite5_start(lo, hi, f0, f1, d0, d1, e0, e1):
    """Zero of the quintic Hermite interpolant of ``F`` (values, ``F'`` and ``F''`` at both ends of ``[lo, hi]``).

    Its error, ``<= B6 h**6 / 46080``, is ~1e-7 on a grid cell: one Halley
    step then finishes the root.  It is reached by three Newton steps from the
    secant point (cheaper than two from the zero of the cubic interpolant,
    itself two Newton steps from the secant point).
    """
    h = hi - lo
    m0, m1, q0, q1 = d0 * h, d1 * h, 0.5 * e0 * h * h, 0.5 * e1 * h * h
    # H = f0 + m0 x + q0 x**2 + a3 x**3 + a4 x**4 + a5 x**5 with H, H', H'' = f1, m1, 2 q1 at x = 1
    r0, r1, r2 = f1 - f0 - m0 - q0, m1 - m0 - 2.0 * q0, 2.0 * q1 - 2.0 * q0
    a3 = 10.0 * r0 - 4.0 * r1 + 0.5 * r2
    a4 = -15.0 * r0 + 7.0 * r1 - r2
    a5 = 6.0 * r0 - 3.0 * r1 + 0.5 * r2
    x = f0 / (f0 - f1)
    for _ in range(3):
        H = f0 + x * (m0 + x * (q0 + x * (a3 + x * (a4 + x * a5))))
        dH = m0 + x * (2.0 * q0 + x * (3.0 * a3 + x * (4.0 * a4 + x * 5.0 * a5)))
        if dH == 0.0:
            break
        x = min(max(x - H / dH, 0.0), 1.0)
    return lo + x * h


@jit(types.UniTuple(_f64, 2)(_f64, _f64, _f64, _f64), **HELPER)
def _hermite_extremum(f0, f1, m0, m1):
    """``(x, sign(f0) H(x))`` at the minimum over ``[0, 1]`` of ``sign(f0) H``, ``H`` the cubic Hermite interpolant.

    ``H(0) = f0, H(1) = f1, H'(0) = m0, H'(1) = m1`` (``m = h F'``: the cell
    scaled to ``[0, 1]``); the minimum is at an end or where ``H' = 0``.
    """
    sgn = 1.0 if f0 >= 0.0 else -1.0
    b, c2, d = sgn * m0, sgn * (3.0 * (f1 - f0) - 2.0 * m0 - m1), sgn * (2.0 * (f0 - f1) + m0 + m1)
    best_x, best = (0.0, sgn * f0) if sgn * f0 <= sgn * f1 else (1.0, sgn * f1)
    # H' = b + 2 c2 x + 3 d x**2 = 0, the roots from the stable form of the quadratic formula
    qa, qb = 3.0 * d, 2.0 * c2
    disc = qb * qb - 4.0 * qa * b
    if disc < 0.0:
        return best_x, best
    q = -0.5 * (qb + math.copysign(math.sqrt(disc), qb))
    for x in (q / qa if qa != 0.0 else -1.0, b / q if q != 0.0 else -1.0):
        if 0.0 < x < 1.0:
            v = sgn * f0 + x * (b + x * (c2 + x * d))
            if v < best:
                best_x, best = x, v
    return best_x, best


@jit(_f64(_vec, _f64, _f64, _f64, _f64, _i64, _f64), **HELPER)
def _bracketed_zero(c, lo, hi, flo, fhi, order, th):
    """The zero of ``F`` (``order=0``) or ``F'`` (``order=1``) in ``[lo, hi]``, starting at ``th``.

    ``flo, fhi`` have opposite signs.  Halley's iteration, kept in the
    shrinking bracket by bisection.
    """
    for _ in range(100):
        g = _derivatives(c, th)
        if order == 0:
            f, df, ddf, dddf = g[0], g[1], g[2], g[3]
        else:
            f, df, ddf, dddf = g[1], g[2], g[3], math.inf
        if f == 0.0:
            return th
        if (f >= 0.0) == (flo >= 0.0):
            lo, flo = th, f
        else:
            hi = th
        den = 2.0 * df * df - f * ddf
        if den != 0.0:
            step = 2.0 * f * df / den
            nxt = th - step
            if lo <= nxt <= hi:
                # Halley's error after this step is about K step**3: stop once that is
                # below rounding (K from F's own derivatives, so close roots, where K
                # is large, get the steps they need).
                inv = 1.0 / df  # inf when df == 0: the test below then fails
                if abs(step) ** 3 * (0.25 * (ddf * inv) ** 2 + abs(dddf * inv) / 6.0) <= 1e-18:
                    return nxt
                if abs(step) <= 1e-9:
                    return nxt
                th = nxt
                continue
        if hi - lo <= 4.0 * EPS * (1.0 + abs(th)):
            return 0.5 * (lo + hi)
        th = 0.5 * (lo + hi)
    return th


@jit(_i64(_vec, _f64, _f64, _f64, _f64, _f64, types.boolean, _vec, _mat, _i64), **HELPER)
def _put(c, lo, hi, flo, fhi, start, polish, roots, brackets, nr):
    """Record the one root of ``F`` in ``[lo, hi]`` as root ``nr``; returns ``nr + 1``.

    With ``polish`` the root is refined to full precision (:func:`bracketed_zero`),
    else ``start`` is kept; ``brackets[nr]`` is ``(lo, hi)`` either way.
    """
    if nr < MAX_ROOTS:
        roots[nr] = _bracketed_zero(c, lo, hi, flo, fhi, 0, start) if polish else start
        brackets[nr, 0], brackets[nr, 1] = lo, hi
    return nr + 1


@jit(_i64(_vec, _f64, _f64, _f64, _ends, _ends, _ends, types.boolean, _vec, _mat, _i64), **HELPER)
def _split(c, lo, at, hi, g0, ge, g1, polish, roots, brackets, nr):
    """Record the two roots of ``F`` in ``[lo, at]`` and ``[at, hi]``; ``g0, ge, g1``: ``F..F'''`` at the three points.

    Polishing starts from each half's quintic Hermite zero: one Halley step
    then usually suffices, against three or four from the midpoint.
    """
    if polish:
        first = _hermite5_start(lo, at, g0[0], ge[0], g0[1], ge[1], g0[2], ge[2])
        second = _hermite5_start(at, hi, ge[0], g1[0], ge[1], g1[1], ge[2], g1[2])
    else:
        first, second = 0.5 * (lo + at), 0.5 * (at + hi)
    nr = _put(c, lo, at, g0[0], ge[0], first, polish, roots, brackets, nr)
    return _put(c, at, hi, ge[0], g1[0], second, polish, roots, brackets, nr)


@jit(_f64(_vec, _tabs, _i64, _i64), **HELPER)
def _dot(c, tabs, col, k):
    acc = 0.0
    for j in range(7):
        acc += c[j] * tabs[col, k, j]
    return acc


@jit(_f64(_vec, _f64, _f64, _f64, _f64, _f64, _f64, _f64), **HELPER)
def _stationary_error(c, lo, hi, D0, at, ddf, m2, tol):
    """A bound on ``|F(at) - F(x*)|``, ``x*`` the one zero of ``F'`` in ``[lo, hi]`` (``at`` approximates it).

    ``F'`` is evaluated a step ``delta ~ 4 tol / |F''(at)|`` either side of
    ``at``; if its signs there are those of the cell's ends (``D0`` at
    ``lo``), beyond ``tol``, then ``|x* - at| < delta`` and, as ``F'(x*) =
    0``, ``|F(at) - F(x*)| <= m2 delta**2`` (``m2`` bounds ``|F''|`` on the
    cell).  Where ``F''`` is too flat for that (a triple root, nearly) the
    bound is infinite.
    """
    if ddf == 0.0:
        return math.inf
    step = 4.0 * tol / abs(ddf) + 4.0 * EPS * (1.0 + abs(at))
    a, b = max(lo, at - step), min(hi, at + step)
    da, db = _derivatives(c, a)[1], _derivatives(c, b)[1]
    if not (min(abs(da), abs(db)) > tol and (da >= 0.0) == (D0 >= 0.0) and (db >= 0.0) != (D0 >= 0.0)):
        return math.inf
    delta = max(at - a, b - at) * (1.0 + 4.0 * EPS)
    return m2 * delta * delta


@jit(
    types.Tuple((_i64, _i64, types.boolean))(
        _vec, _f64, _f64, _f64, _f64, _f64, _ends, _ends, types.boolean, _vec, _mat, _i64, _mat, _i64, _f64
    ),
    **HELPER,
)
def _local(c, B4, B5, tol, lo, hi, g0, g1, polish, roots, brackets, nr, stack, ns, depth):
    """Settle one cell with local bounds; ``g0, g1`` are ``F..F'''`` at its ends (roots as in :func:`_put`).

    Returns ``(roots, pending cells, unsure)``, ``unsure`` when a sign the
    count rests on -- of ``F`` or ``F'`` at an end, or of ``F`` at the
    cell's one extremum (:func:`_stationary_error`) -- is within its error
    bound of zero, so that rounding could flip it.  Every bound test carries
    the slack ``2 tol``, so it holds for the exact ``F`` too.
    """
    h = hi - lo
    h2 = h * h
    F0, F1, D0, D1 = g0[0], g1[0], g0[1], g1[1]
    unsure = not min(abs(F0), abs(F1), abs(D0), abs(D1)) > tol
    cF = (F0 >= 0.0) != (F1 >= 0.0)
    cD = (D0 >= 0.0) != (D1 >= 0.0)
    sF = abs(F0) + abs(F1) - 2.0 * tol
    sD = abs(D0) + abs(D1) - 2.0 * tol
    m2 = max(abs(g0[2]), abs(g1[2])) + tol + B4 * h2 / 8.0
    m3 = max(abs(g0[3]), abs(g1[3])) + tol + B5 * h2 / 8.0
    monotone = (not cD) and sD > 0.5 * h2 * m3
    one_extremum = cD and sD > h2 * h / 6.0 * B4
    if unsure:
        pass  # no certificate: subdivide (and flag)
    elif cF:
        if monotone or one_extremum or sF > h2 * h / 6.0 * m3:
            start = _hermite5_start(lo, hi, F0, F1, D0, D1, g0[2], g1[2]) if polish else lo + F0 / (F0 - F1) * h
            return _put(c, lo, hi, F0, F1, start, polish, roots, brackets, nr), ns, False
    else:
        if monotone or sF > 0.5 * h2 * m2:
            return nr, ns, False
        # F is within B4 h**4 / 384 of its cubic Hermite interpolant H on the cell:
        # H's extremum, of either sign beyond that, settles the cell without F's.
        xm, hm = _hermite_extremum(F0, F1, D0 * h, D1 * h)
        gap = B4 * h2 * h2 / 384.0 + 2.0 * tol + 8.0 * EPS * (sF + abs(D0 * h) + abs(D1 * h))
        if hm > gap:
            return nr, ns, False
        if one_extremum and hm < -gap:
            at = lo + xm * h  # F(at) has the sign opposite to the ends: two roots
            return _split(c, lo, at, hi, g0, _derivatives(c, at), g1, polish, roots, brackets, nr), ns, False
        if one_extremum:
            at = _bracketed_zero(c, lo, hi, D0, D1, 1, _hermite_start(lo, hi, D0, D1, g0[2], g1[2]))
            ge = _derivatives(c, at)
            fe = ge[0]
            if abs(fe) <= _DOUBLE:  # F touches zero: a double root
                return _put(c, lo, hi, F0, F1, at, False, roots, brackets, nr), ns, True
            if (fe >= 0.0) != (F0 >= 0.0):
                # F(at) has the sign opposite to both ends, wherever the extremum is:
                # two roots, the most a single extremum allows.
                nr = _split(c, lo, at, hi, g0, ge, g1, polish, roots, brackets, nr)
                return nr, ns, not abs(fe) > 2.0 * tol
            # No root if F keeps the ends' sign at the true extremum x*, not only at at.
            slack = 2.0 * tol + _stationary_error(c, lo, hi, D0, at, ge[2], m2, tol)
            return nr, ns, not abs(fe) > slack
    if ns < STACK:
        stack[ns, 0] = lo
        stack[ns, 1] = hi
        stack[ns, 2] = depth
    return nr, ns + 1, unsure


@jit(inline="always", **HELPER)  # inlined into the kernel: see rpr3.numeric.kernel
def _isolate_roots(c, tol, tabs, points, subdivide, max_depth, polish, roots, brackets, stack, Fg):
    """Roots of ``F`` for one triple into ``roots`` (``Fg``: scratch for F on the grid); returns ``(count, flagged)``.

    ``tol`` bounds the error of every computed ``F^(k)``, ``k <= 3``; a grid
    value of ``F`` within it of zero (its sign unsure) flags the triple.
    Root ``k`` lies in ``brackets[k]``, an interval holding no other root;
    ``roots[k]`` is polished to full precision only with ``polish`` (else it
    is an estimate inside the bracket: enough to count).  Unflagged, the
    brackets are disjoint, so the roots are distinct and there are ``count`` of
    them.
    """
    M = points.shape[0] - 1
    # Unit amplitude: no overflow to guard against, so no (slow) hypot.
    R1 = math.sqrt(c[1] * c[1] + c[2] * c[2])
    R2 = math.sqrt(c[3] * c[3] + c[4] * c[4])
    R3 = math.sqrt(c[5] * c[5] + c[6] * c[6])
    B2 = R1 + 4.0 * R2 + 9.0 * R3
    B3 = R1 + 8.0 * R2 + 27.0 * R3
    B4 = R1 + 16.0 * R2 + 81.0 * R3
    B5 = R1 + 32.0 * R2 + 243.0 * R3
    h = points[1] - points[0]
    h2 = h * h
    # Global bounds first: they settle almost every cell with two comparisons.
    # Slack 2 tol: a bound that holds for the computed values holds for the exact F.
    room2, flat_d, room3 = 0.5 * h2 * B2 + 2 * tol, 0.5 * h2 * B3 + 2 * tol, h2 * h / 6.0 * B3 + 2 * tol
    nr, ns, flagged = 0, 0, False
    half = M // 2
    for col in range(half):
        # F = even + odd harmonics, and half a turn on even - odd (tabs is built so).
        even = c[0] * tabs[col, 0, 0] + c[3] * tabs[col, 0, 3] + c[4] * tabs[col, 0, 4]
        odd = c[1] * tabs[col, 0, 1] + c[2] * tabs[col, 0, 2] + c[5] * tabs[col, 0, 5] + c[6] * tabs[col, 0, 6]
        Fg[col] = even + odd
        Fg[col + half] = even - odd
        flagged = flagged or not (abs(Fg[col]) > tol and abs(Fg[col + half]) > tol)
    Fg[M] = Fg[0]  # the grid is closed
    for col in range(M):
        F0, F1 = Fg[col], Fg[col + 1]
        cF = (F0 >= 0.0) != (F1 >= 0.0)
        sF = abs(F0) + abs(F1)
        if not cF and sF > room2:
            continue  # no room for two roots: most cells end here
        D0, D1 = _dot(c, tabs, col, 1), _dot(c, tabs, col + 1, 1)
        monotone = ((D0 >= 0.0) == (D1 >= 0.0)) and abs(D0) + abs(D1) > flat_d and min(abs(D0), abs(D1)) > tol
        if cF and (monotone or sF > room3):
            lo, hi = points[col], points[col + 1]
            if polish:
                start = _hermite5_start(lo, hi, F0, F1, D0, D1, _dot(c, tabs, col, 2), _dot(c, tabs, col + 1, 2))
            else:
                start = lo + F0 / (F0 - F1) * (hi - lo)  # an estimate: counting needs only the bracket
            nr = _put(c, lo, hi, F0, F1, start, polish, roots, brackets, nr)
        elif cF or not monotone:
            g0 = (F0, D0, _dot(c, tabs, col, 2), _dot(c, tabs, col, 3))
            g1 = (F1, D1, _dot(c, tabs, col + 1, 2), _dot(c, tabs, col + 1, 3))
            lo, hi = points[col], points[col + 1]
            nr, ns, unsure = _local(c, B4, B5, tol, lo, hi, g0, g1, polish, roots, brackets, nr, stack, ns, 0)
            flagged = flagged or unsure
    flagged = flagged or ns > STACK
    top = 0
    while top < min(ns, STACK):
        lo, hi, depth = stack[top, 0], stack[top, 1], stack[top, 2]
        top += 1
        if depth >= max_depth:
            # F and F' both vanish to ~1e-13 on a cell of width ~1e-7: a double
            # root to working precision.  Keep it if F vanishes to rounding.
            flagged = True
            f0, f1 = _derivatives(c, lo)[0], _derivatives(c, hi)[0]
            if min(abs(f0), abs(f1)) <= _DOUBLE:
                nr = _put(c, lo, hi, f0, f1, lo if abs(f0) <= abs(f1) else hi, False, roots, brackets, nr)
            continue
        w = (hi - lo) / subdivide
        a, ga = lo, _derivatives(c, lo)
        for q in range(subdivide):
            b = lo + (q + 1) * w
            gb = _derivatives(c, b)
            nr, ns, unsure = _local(c, B4, B5, tol, a, b, ga, gb, polish, roots, brackets, nr, stack, ns, depth + 1)
            flagged = flagged or unsure
            a, ga = b, gb
    if nr > MAX_ROOTS:
        flagged = True
        nr = MAX_ROOTS
    return nr, flagged


@jit(**HELPER)
def _dedupe_roots(roots, nr):
    """Sort ``roots[:nr]`` modulo ``2 pi`` and drop repeats; returns ``(count, dropped)``."""
    two_pi = 2.0 * math.pi
    for k in range(nr):
        # Every root lies on the grid, in (0, 2 pi + h): no call of fmod, and
        # the subtraction is exact (Sterbenz).
        if roots[k] >= two_pi:
            roots[k] -= two_pi
    for k in range(1, nr):  # insertion sort: nr <= 16
        x, j = roots[k], k - 1
        while j >= 0 and roots[j] > x:
            roots[j + 1] = roots[j]
            j -= 1
        roots[j + 1] = x
    m = 0
    for k in range(nr):
        if m == 0 or roots[k] - roots[m - 1] >= _SAME_ROOT:
            roots[m] = roots[k]
            m += 1
    if m > 1 and roots[0] + two_pi - roots[m - 1] < _SAME_ROOT:
        m -= 1
    return m, m < nr
