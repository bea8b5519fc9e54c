"""The compiled per-triple kernel of :mod:`rpr3.numeric.batch` (numba).

One call handles a batch (or a slice of one: :mod:`rpr3.numeric.batch` runs
slices in threads, the kernel releasing the interpreter lock); for each leg triple it finds the
roots of ``F(theta)`` on certified cells of a grid (see :mod:`rpr3.numeric.batch`
for the mathematics), polishes them with a bracketed Halley iteration, and
turns each into a posture by the closed-form back-substitution, refined by
Newton's method where Cramer's rule is ill-conditioned.  Written as scalar
loops because the work per triple is data dependent: most cells are settled
by two comparisons, a few need local derivative bounds, fewer still a
subdivision.  Vectorised numpy pays for the worst case on every cell and,
with thousands of small array operations per batch, cannot use a second
core (the interpreter lock); this kernel does neither.

Compilation: every function is compiled once and cached on disk
(``cache=True``: next to this file, or in numba's per-user cache folder when
the installation is read-only, or in ``NUMBA_CACHE_DIR``).  Three choices keep
the first call of a fresh installation short (measured with an empty cache:
about 10 s of compilation before, 4.5 s now, import included; 0.1 s once
cached): the kernel is serial and ``nogil`` (the threads of
:func:`rpr3.numeric.batch.solve_batch` use the cores) rather than numba's
``parallel=True``; no helper is force-inlined and none builds a Python
wrapper; the helpers called with literal integers have explicit signatures,
so that each is compiled once instead of once per literal.

Examples
--------
>>> from rpr3.numeric.batch import solve_batch   # the way in: it prepares the arguments
>>> solve_batch([[2, 3.5, 2.5]]).count.tolist()
[2]
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit, types

__all__ = ["MAX_ROOTS", "solve_kernel"]

#: Options of the helper functions, called from compiled code only: no Python or C wrapper to build.
_HELPER: dict[str, Any] = {"cache": True, "error_model": "numpy", "no_cpython_wrapper": True, "no_cfunc_wrapper": True}
# Explicit signatures for the helpers called with literal integers: without one, numba
# compiles a specialisation per literal (``_dot`` four times, ``_local`` four times).
_f64, _i64, _vec = types.float64, types.int64, types.float64[::1]
_mat, _tabs, _ends = types.float64[:, ::1], types.float64[:, :, ::1], types.UniTuple(types.float64, 4)

_EPS = float(np.finfo(np.float64).eps)
#: Room for roots per triple (six at most, more only from rounding near double roots).
MAX_ROOTS = 16
#: Pending cells per triple before giving up on a subdivision (then: flagged).
_STACK = 256
#: Triples per block of the kernel loop (scratch buffers are per block).
_BLOCK = 256
#: Roots of one triple closer than this (radians) are one root seen twice: rounding
#: splits a double root of F into two up to a few 1e-7 apart.
_SAME_ROOT = 2e-6
_CRAMER_OK = 1e-13
#: Below this relative determinant the two linear equations are treated as dependent.
_DEPENDENT = 1e-5
_POSTURE_OK = 1e-10
#: ``|F|`` (unit amplitude) at an extremum below which it is a double root: rounding
#: in the coefficients and values of F is a few 1e-16.
_DOUBLE = 64.0 * _EPS
#: ``|F|`` at an extremum below which the triple is flagged as near-singular.
_NEAR = 1e-9
#: Largest error bound ``tol`` on the computed ``F, F', F'', F'''`` (unit amplitude)
#: that is trusted: 10 times below :data:`_NEAR`, so no extremum test that passes
#: can be decided by rounding (the bound is pessimistic: typically 1e-12 .. 1e-11).
#: A larger ``tol`` (cancellation in the coefficients, or ``F = 0`` identically:
#: a continuum) flags the triple.
_COND = 1e-10


@njit(**_HELPER)
def _eval4(c, th):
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


@njit(**_HELPER)
def _hermite_start(lo, hi, f0, f1, d0, d1):
    """Zero of the cubic Hermite interpolant of ``F`` on ``[lo, hi]`` (two Newton steps from the secant point).

    Its error is ``O(B4 h**4)``: Halley then needs one or two steps, not three.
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


@njit(_f64(_vec, _f64, _f64, _f64, _f64, _i64, _f64), **_HELPER)
def _zero(c, lo, hi, flo, fhi, order, th):
    """The zero of ``F`` (``order=0``) or ``F'`` (``order=1``) in ``[lo, hi]``, starting at ``th``.

    ``flo, fhi`` have opposite signs.  Halley's iteration, kept in the
    shrinking bracket by bisection.
    """
    for _ in range(100):
        g = _eval4(c, th)
        if order == 0:
            f, df, ddf = g[0], g[1], g[2]
        else:
            f, df, ddf = g[1], g[2], g[3]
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
                if abs(step) <= 1e-6:  # cubic convergence: the error is now ~1e-18
                    return nxt
                th = nxt
                continue
        if hi - lo <= 4.0 * _EPS * (1.0 + abs(th)):
            return 0.5 * (lo + hi)
        th = 0.5 * (lo + hi)
    return th


@njit(_f64(_vec, _tabs, _i64, _i64), **_HELPER)
def _dot(c, tabs, col, k):
    acc = 0.0
    for j in range(7):
        acc += c[j] * tabs[col, k, j]
    return acc


@njit(
    types.Tuple((_i64, _i64, types.boolean))(
        _vec, _f64, _f64, _f64, _f64, _f64, _ends, _ends, _vec, _i64, _mat, _i64, _f64
    ),
    **_HELPER,
)
def _local(c, B4, B5, tol, lo, hi, g0, g1, roots, nr, stack, ns, depth):
    """Settle one cell with local bounds; ``g0, g1`` are ``F..F'''`` at its ends.

    Returns ``(roots, pending cells, near)``, ``near`` when ``F`` at an
    extremum is within :data:`_NEAR` of zero (a configuration within about
    that of a singular one), or when a sign of ``F`` or ``F'`` at an end is
    within the error bound ``tol`` (a sign rounding could flip).  Every bound
    test carries the slack ``2 tol``, so it holds for the exact ``F`` too.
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
            if nr < MAX_ROOTS:
                roots[nr] = _zero(c, lo, hi, F0, F1, 0, _hermite_start(lo, hi, F0, F1, D0, D1))
            return nr + 1, ns, False
    else:
        if monotone or sF > 0.5 * h2 * m2:
            return nr, ns, False
        if one_extremum:
            at = _zero(c, lo, hi, D0, D1, 1, _hermite_start(lo, hi, D0, D1, g0[2], g1[2]))
            fe = _eval4(c, at)[0]
            if abs(fe) <= _DOUBLE:  # F touches zero: a double root
                if nr < MAX_ROOTS:
                    roots[nr] = at
                return nr + 1, ns, True
            near = not abs(fe) > _NEAR
            if (fe >= 0.0) != (F0 >= 0.0):
                if nr + 1 < MAX_ROOTS:
                    roots[nr] = _zero(c, lo, at, F0, fe, 0, 0.5 * (lo + at))
                    roots[nr + 1] = _zero(c, at, hi, fe, F1, 0, 0.5 * (at + hi))
                return nr + 2, ns, near
            return nr, ns, near
    if ns < _STACK:
        stack[ns, 0] = lo
        stack[ns, 1] = hi
        stack[ns, 2] = depth
    return nr, ns + 1, unsure


@njit(**_HELPER)
def _roots(c, tol, tabs, points, subdivide, max_depth, roots, stack, Fg):
    """Roots of ``F`` for one triple into ``roots`` (``Fg``: scratch for F on the grid); returns ``(count, flagged)``.

    ``tol`` bounds the error of every computed ``F^(k)``, ``k <= 3``; a grid
    value of ``F`` within it of zero (its sign unsure) flags the triple.
    """
    M = points.shape[0] - 1
    R1, R2, R3 = math.hypot(c[1], c[2]), math.hypot(c[3], c[4]), math.hypot(c[5], c[6])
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
    for col in range(M + 1):
        Fg[col] = _dot(c, tabs, col, 0)
        flagged = flagged or not abs(Fg[col]) > tol
    for col in range(M):
        F0, F1 = Fg[col], Fg[col + 1]
        cF = (F0 >= 0.0) != (F1 >= 0.0)
        sF = abs(F0) + abs(F1)
        if not cF and sF > room2:
            continue  # no room for two roots: most cells end here
        D0, D1 = _dot(c, tabs, col, 1), _dot(c, tabs, col + 1, 1)
        monotone = ((D0 >= 0.0) == (D1 >= 0.0)) and abs(D0) + abs(D1) > flat_d and min(abs(D0), abs(D1)) > tol
        if cF and (monotone or sF > room3):
            if nr < MAX_ROOTS:
                roots[nr] = _zero(
                    c,
                    points[col],
                    points[col + 1],
                    F0,
                    F1,
                    0,
                    _hermite_start(points[col], points[col + 1], F0, F1, D0, D1),
                )
            nr += 1
        elif cF or not monotone:
            g0 = (F0, D0, _dot(c, tabs, col, 2), _dot(c, tabs, col, 3))
            g1 = (F1, D1, _dot(c, tabs, col + 1, 2), _dot(c, tabs, col + 1, 3))
            nr, ns, near = _local(c, B4, B5, tol, points[col], points[col + 1], g0, g1, roots, nr, stack, ns, 0)
            flagged = flagged or near
    flagged = flagged or ns > _STACK
    top = 0
    while top < min(ns, _STACK):
        lo, hi, depth = stack[top, 0], stack[top, 1], stack[top, 2]
        top += 1
        if depth >= max_depth:
            # F and F' both vanish to ~1e-13 on a cell of width ~1e-7: a double
            # root to working precision.  Keep it if F vanishes to rounding.
            flagged = True
            f0, f1 = _eval4(c, lo)[0], _eval4(c, hi)[0]
            if min(abs(f0), abs(f1)) <= _DOUBLE:
                if nr < MAX_ROOTS:
                    roots[nr] = lo if abs(f0) <= abs(f1) else hi
                nr += 1
            continue
        w = (hi - lo) / subdivide
        a, ga = lo, _eval4(c, lo)
        for q in range(subdivide):
            b = lo + (q + 1) * w
            gb = _eval4(c, b)
            nr, ns, near = _local(c, B4, B5, tol, a, b, ga, gb, roots, nr, stack, ns, depth + 1)
            flagged = flagged or near
            a, ga = b, gb
    if nr > MAX_ROOTS:
        flagged = True
        nr = MAX_ROOTS
    return nr, flagged


@njit(**_HELPER)
def _dedupe(roots, nr):
    """Sort ``roots[:nr]`` modulo ``2 pi`` and drop repeats; returns ``(count, dropped)``."""
    two_pi = 2.0 * math.pi
    for k in range(nr):
        roots[k] = roots[k] % two_pi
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


@njit(**_HELPER)
def _residual(z, w, s, p, d):
    """``max_k | |O_k - K| - s_k | / s_k``, to first order: ``| |v|**2 - s**2 | / (2 s**2)``."""
    r = abs(z.real * z.real + z.imag * z.imag - s[0] * s[0]) / (2.0 * s[0] * s[0])
    for k in range(2):
        v = z + p[k] * w - d[k]
        r = max(r, abs(v.real * v.real + v.imag * v.imag - s[k + 1] * s[k + 1]) / (2.0 * s[k + 1] * s[k + 1]))
    return r


@njit(**_HELPER)
def _refine(z, w, s, p, d):
    """Newton steps on ``|O_k - K|**2 = s_k**2`` in ``(Re z, Im z, alpha)``; returns ``(z, w, residual)``.

    A step is kept only if it lowers the residual: at a singular posture the
    Jacobian is singular and a full step would throw the point away.
    """
    res = _residual(z, w, s, p, d)
    for _ in range(4):
        if res <= _CRAMER_OK:
            break
        v0, v1, v2 = z, z + p[0] * w - d[0], z + p[1] * w - d[1]
        g0 = abs(v0) ** 2 - s[0] * s[0]
        g1 = abs(v1) ** 2 - s[1] * s[1]
        g2 = abs(v2) ** 2 - s[2] * s[2]
        a00, a01 = 2.0 * v0.real, 2.0 * v0.imag
        a10, a11, a12 = 2.0 * v1.real, 2.0 * v1.imag, 2.0 * (v1.conjugate() * (1j * p[0] * w)).real
        a20, a21, a22 = 2.0 * v2.real, 2.0 * v2.imag, 2.0 * (v2.conjugate() * (1j * p[1] * w)).real
        m0, m1, m2 = a11 * a22 - a12 * a21, a10 * a22 - a12 * a20, a10 * a21 - a11 * a20
        dj = a00 * m0 - a01 * m1
        if dj == 0.0:
            break
        x0 = (g0 * m0 - a01 * (g1 * a22 - a12 * g2)) / dj
        x1 = (a00 * (g1 * a22 - a12 * g2) - g0 * m1) / dj
        x2 = (a00 * (a11 * g2 - g1 * a21) - a01 * (a10 * g2 - g1 * a20) + g0 * m2) / dj
        z2, w2 = z - complex(x0, x1), w * complex(math.cos(x2), -math.sin(x2))
        res2 = _residual(z2, w2, s, p, d)
        if not res2 < res:
            break
        z, w, res = z2, w2, res2
    return z, w, res


@njit(**_HELPER)
def _postures(theta, s, p, d):
    """The postures over ``t = exp(i theta)``: ``(count, dependent, z1, w1, res1, z2, w2, res2)``.

    ``z = O_a - A``, ``w = cis(alpha)``.  ``|z + P_k|**2 - |z|**2 = s_k**2 -
    s_a**2`` are two real linear equations in ``z``; normally one solution.
    When they are dependent (``D(t) = 0``: ``cisbar_alpha`` does not separate)
    the line they share meets ``|z| = s_a`` in up to two postures.
    """
    w = complex(math.cos(theta), -math.sin(theta))
    P0, P1 = p[0] * w - d[0], p[1] * w - d[1]
    r0 = s[1] * s[1] - s[0] * s[0] - abs(P0) ** 2
    r1 = s[2] * s[2] - s[0] * s[0] - abs(P1) ** 2
    det = 2.0 * (P0.real * P1.imag - P0.imag * P1.real)
    if abs(det) > _DEPENDENT * abs(P0) * abs(P1):
        z = complex(r0 * P1.imag - r1 * P0.imag, r1 * P0.real - r0 * P1.real) / det
        res = _residual(z, w, s, p, d)
        if not res <= _CRAMER_OK:
            z, w, res = _refine(z, w, s, p, d)
        return 1, False, z, w, res, z, w, res
    P, r = (P0, r0) if abs(P0) >= abs(P1) else (P1, r1)
    if abs(P) == 0.0:
        return 0, True, 0j, w, math.inf, 0j, w, math.inf
    foot = (r / (2.0 * abs(P) ** 2)) * P  # nearest point of the line Re(conj(z) P) = r / 2
    reach = s[0] * s[0] - abs(foot) ** 2
    if reach < -1e-9 * s[0] * s[0]:
        return 0, True, 0j, w, math.inf, 0j, w, math.inf
    along = 1j * P / abs(P) * math.sqrt(max(reach, 0.0))
    za, wa, ra = _refine(foot + along, w, s, p, d)
    if reach <= 0.0:
        return 1, True, za, wa, ra, za, wa, ra
    zb, wb, rb = _refine(foot - along, w, s, p, d)
    return 2, True, za, wa, ra, zb, wb, rb


@njit(types.boolean(_f64, types.complex128, _vec, types.complex128[::1], _i64, _f64), **_HELPER)
def _seen(a, z, keep_a, keep_z, m, scale):
    # An explicit loop: numba compiles no generator inside any().
    for j in range(m):  # noqa: SIM110
        if abs(keep_a[j] - a) < 1e-6 and abs(keep_z[j] - z) < 1e-8 * scale:
            return True
    return False


@njit(**_HELPER)
def _coefficients(s, trig, first, second, c):
    """``F``'s coefficients for legs ``s`` into ``c``, scaled to unit amplitude; returns ``tol``.

    ``tol`` bounds the error of every computed ``F^(k)(theta)``, ``k <= 3``,
    against the exact ``F`` of the legs' decimal values (``repr``): each
    ``c_j`` is a sum of ten products, each off by at most ``24 eps``
    relative (``trig`` rounded from the exact tensor; ``s`` read from its
    decimal and squared; two products; the sum), so ``sum_j |dc_j| <= 24 eps
    sum |terms|``; a derivative multiplies by at most ``3**3`` and evaluating
    adds ``64 eps``.  ``NaN`` (``F`` identically zero: a continuum) when the
    coefficients all cancel.
    """
    ext = (s[0] * s[0], s[1] * s[1], s[2] * s[2], 1.0)
    size = 0.0
    for j in range(7):
        c[j] = 0.0
    for m in range(trig.shape[0]):
        mono = ext[first[m]] * ext[second[m]]
        for j in range(7):
            term = mono * trig[m, j]
            c[j] += term
            size += abs(term)
    # F's scale is irrelevant to its roots; unit amplitude makes tolerances absolute.
    total = 0.0
    for j in range(7):
        total += abs(c[j])
    for j in range(7):
        c[j] /= total
    return 27.0 * 24.0 * _EPS * size / total + 64.0 * _EPS


@njit(cache=True, nogil=True, error_model="numpy")
def solve_kernel(
    legs,
    trig,
    first,
    second,
    tabs,
    points,
    p,
    d,
    base,
    subdivide,
    max_depth,
    store,
    count,
    alpha,
    theta_a,
    theta_b,
    theta_c,
    platform,
    residual,
    flagged,
):
    """Fill the output arrays, one row per leg triple.

    ``trig[m, j]`` maps leg monomial ``m = ext[first[m]] * ext[second[m]]``,
    ``ext = (s_a**2, s_b**2, s_c**2, 1)``, to coefficient ``j`` of ``F``.
    ``store=False`` fills ``count`` and ``flagged`` only (the postures are
    still computed: a root of ``F`` counts only if it is a posture); with
    ``store`` the posture arrays are filled, NaN past ``count``.
    """
    n = legs.shape[0]
    nan = math.nan
    for blk in range((n + _BLOCK - 1) // _BLOCK):
        c = np.empty(7)
        Fg = np.empty(points.shape[0])
        roots = np.empty(MAX_ROOTS)
        stack = np.empty((_STACK, 3))
        keep_a = np.empty(MAX_ROOTS)
        keep_z = np.empty(MAX_ROOTS, dtype=np.complex128)
        keep_w = np.empty(MAX_ROOTS, dtype=np.complex128)
        keep_r = np.empty(MAX_ROOTS)
        for i in range(blk * _BLOCK, min(n, (blk + 1) * _BLOCK)):
            s = legs[i]
            tol = _coefficients(s, trig, first, second, c)
            # Flagged: every row whose count could differ from the exact one.  The
            # root count of the exact F is certified unless a sign or bound test fell
            # within tol, an extremum within _NEAR of zero, a subdivision ran out,
            # roots merged, a posture failed, the two linear equations were
            # (near-)dependent, or the count is odd (a finite ideal gives that only
            # at a double root, which the exact re-solve then confirms).
            certain = tol <= _COND
            nr, flag = _roots(c, tol if certain else 1.0, tabs, points, subdivide, max_depth, roots, stack, Fg)
            flag = flag or not certain
            nr, dropped = _dedupe(roots, nr)
            flag = flag or dropped
            m = 0
            for k in range(nr):
                found, dependent, z1, w1, r1, z2, w2, r2 = _postures(roots[k], s, p, d)
                if dependent:
                    flag = True  # t (nearly) fails to separate: 0, 1 or 2 postures, by rounding
                for q in range(found):
                    z, w, res = (z1, w1, r1) if q == 0 else (z2, w2, r2)
                    if not res <= _POSTURE_OK or m == MAX_ROOTS:
                        flag = True
                        continue
                    a = math.degrees(math.atan2(w.imag, w.real))
                    if _seen(a, z, keep_a, keep_z, m, s[0]):
                        continue  # the dependent branch met a posture twice
                    j = m - 1  # insertion by alpha
                    while j >= 0 and keep_a[j] > a:
                        keep_a[j + 1], keep_z[j + 1], keep_w[j + 1], keep_r[j + 1] = (
                            keep_a[j],
                            keep_z[j],
                            keep_w[j],
                            keep_r[j],
                        )
                        j -= 1
                    keep_a[j + 1], keep_z[j + 1], keep_w[j + 1], keep_r[j + 1] = a, z, w, res
                    m += 1
            if m > alpha.shape[1]:
                flag = True
                m = alpha.shape[1]
            flag = flag or m % 2 == 1
            count[i] = m
            flagged[i] = flag
            if not store:
                continue
            for k in range(m):
                z, w = keep_z[k], keep_w[k]
                O_a = base[0] + z
                O_b = O_a + p[0] * w
                O_c = O_a + p[1] * w
                alpha[i, k] = keep_a[k]
                theta_a[i, k] = math.degrees(math.atan2(z.imag, z.real))
                v = O_b - base[1]
                theta_b[i, k] = math.degrees(math.atan2(v.imag, v.real))
                v = O_c - base[2]
                theta_c[i, k] = math.degrees(math.atan2(v.imag, v.real))
                platform[i, k, 0], platform[i, k, 1], platform[i, k, 2] = O_a, O_b, O_c
                residual[i, k] = keep_r[k]
            for k in range(m, alpha.shape[1]):
                alpha[i, k] = theta_a[i, k] = theta_b[i, k] = theta_c[i, k] = residual[i, k] = nan
                platform[i, k, 0] = platform[i, k, 1] = platform[i, k, 2] = complex(nan, nan)
