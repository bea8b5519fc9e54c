"""The compiled per-triple kernel of :mod:`rpr3.numeric.batch` (numba).

One call handles a batch (or a slice of one: :mod:`rpr3.numeric.batch` runs
slices in threads, the kernel releasing the interpreter lock); for each leg
triple it finds the roots of ``F(theta)`` on certified cells of a grid
(:mod:`rpr3.numeric.trigroots`; see :mod:`rpr3.numeric.batch` for the
mathematics).  Counting, it proves ``D != 0`` at each root and stops;
solving, it turns each root into a posture by the closed-form
back-substitution, refined by Newton's method where Cramer's rule is
ill-conditioned.  Written as scalar
loops because the work per triple is data dependent: most cells are settled
by two comparisons, a few need local derivative bounds, fewer still a
subdivision.  Vectorised numpy pays for the worst case on every cell and,
with thousands of small array operations per batch, cannot use a second
core (the interpreter lock); this kernel does neither.

Compilation: every function is compiled once and cached on disk
(:mod:`rpr3.numeric.jit`: beside this file, in ``NUMBA_CACHE_DIR`` or in the
user's cache folder, and read from the cache a wheel ships).  Without a
cache the first call compiles for seconds, once cached it loads in a
fraction of one.  Choices that keep the compilation short: the kernel is serial and ``nogil`` (the threads of
:func:`rpr3.numeric.batch.solve_batch` use the cores) rather than numba's
``parallel=True``; no helper builds a Python wrapper; the helpers called
with literal integers have explicit signatures, so that each is compiled
once instead of once per literal.  Three helpers called for every triple
are inlined by numba (``inline="always"``: ``_isolate_roots``,
``_postures``, ``_coefficients``): a call between compiled functions
passes every array as a struct of seven or more words, a cost these three
calls avoid; inlining more helpers gains nothing and lengthens the compilation.

Examples
--------
>>> from rpr3.numeric.batch import solve_batch   # the way in: it prepares the arguments
>>> solve_batch([[2, 3.5, 2.5]]).count.tolist()
[2]
"""

from __future__ import annotations

import math

import numpy as np
from numba import types

from .jit import jit
from .trigroots import EPS, HELPER, MAX_ROOTS, STACK, _bracketed_zero, _dedupe_roots, _derivatives, _isolate_roots

# The kernel is private: it trusts its caller (rpr3.numeric.batch) for every array size,
# and numba checks no bounds.
__all__: list[str] = []

#: Triples per block of the kernel loop (scratch buffers are per block).
_BLOCK = 256
_CRAMER_OK = 1e-13
#: Below this relative determinant the two linear equations are treated as dependent.
_DEPENDENT = 1e-5
_POSTURE_OK = 1e-10
#: Largest error bound ``tol`` on the computed ``F, F', F'', F'''`` (unit amplitude)
#: that is trusted (the bound is pessimistic: typically 1e-12 .. 1e-11).  A larger
#: ``tol`` (cancellation in the coefficients, or ``F = 0`` identically: a continuum)
#: flags the triple.
_COND = 1e-10


@jit(**HELPER)
def _norm2(z):
    """``|z|**2`` without the square root of ``abs``."""
    return z.real * z.real + z.imag * z.imag


#: ``(tan(7.5), tan(22.5), tan(37.5))`` degrees: where the nearest of the reference angles changes.
_MIDDLES = (math.tan(math.pi / 24), math.tan(math.pi / 8), math.tan(5 * math.pi / 24))
_TAN15, _TAN30 = math.tan(math.pi / 12), math.tan(math.pi / 6)


@jit(types.void(types.float64[::1], types.float64[::1], types.float64[::1], types.int64), **HELPER)
def _atan2_many(y, x, out, n):
    """``out[j] = atan2(y[j], x[j])``, ``j < n``, within 2 ulp of ``pi`` (``+pi`` on the negative real axis).

    Three of these per posture took a fifth of the solving kernel's time as
    calls of the C library.  ``t = min(|x|, |y|) / max(|x|, |y|)`` in
    ``[0, 1]`` is taken to ``u = (t - c) / (1 + t c)`` with ``c = tan(k pi / 12)``
    the nearest of four, so that ``atan t = k pi / 12 + atan u`` with ``|u| <=
    tan(pi / 24) < 0.132``; atan's Taylor series ``u - u**3/3 + ...`` to
    ``u**21`` then leaves out less than ``1e-19`` relative.  Every choice is
    a select, not a branch, so that the compiler runs four angles at a time
    in vector registers.
    """
    for j in range(n):
        yj, xj = y[j], x[j]
        ax, ay = abs(xj), abs(yj)
        swap = ay > ax
        num = ax if swap else ay
        den = ay if swap else ax
        first = num < _MIDDLES[0] * den
        second = num < _MIDDLES[1] * den
        third = num < _MIDDLES[2] * den
        c = (0.0 if first else _TAN15) if second else (_TAN30 if third else 1.0)
        base = (0.0 if first else math.pi / 12.0) if second else (math.pi / 6.0 if third else math.pi / 4.0)
        u = (num - c * den) / (den + c * num)
        u2 = u * u
        series = 1.0 / 21.0
        for k in range(9, -1, -1):  # Horner in u**2, unrolled by the compiler
            series = 1.0 / (2 * k + 1) - u2 * series
        a = base + u * series
        a = 0.5 * math.pi - a if swap else a
        a = math.pi - a if xj < 0.0 else a
        a = a if yj >= 0.0 else -a
        out[j] = a if den != 0.0 else (0.0 if xj >= 0.0 else math.pi)


@jit(**HELPER)
def _residual(z, w, s, p, d):
    """``max_k | |O_k - K| - s_k | / s_k``, to first order: ``| |v|**2 - s**2 | / (2 s**2)``."""
    r = abs(_norm2(z) - s[0] * s[0]) / (2.0 * s[0] * s[0])
    for k in range(2):
        r = max(r, abs(_norm2(z + p[k] * w - d[k]) - s[k + 1] * s[k + 1]) / (2.0 * s[k + 1] * s[k + 1]))
    return r


@jit(**HELPER)
def _refine(z, w, a, s, p, d):
    """Newton steps on ``|O_k - K|**2 = s_k**2`` in ``(Re z, Im z, alpha)``; returns ``(z, w, alpha, residual)``.

    ``w = cis(alpha)``, ``a = alpha`` in radians: it follows the steps, so
    that no ``atan2`` is needed for it.

    A step is kept only if it lowers the residual: at a singular posture the
    Jacobian is singular and a full step would throw the point away.
    """
    res = _residual(z, w, s, p, d)
    for _ in range(4):
        if res <= _CRAMER_OK:
            break
        v0, v1, v2 = z, z + p[0] * w - d[0], z + p[1] * w - d[1]
        g0 = _norm2(v0) - s[0] * s[0]
        g1 = _norm2(v1) - s[1] * s[1]
        g2 = _norm2(v2) - s[2] * s[2]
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
        z, w, a, res = z2, w2, a - x2, res2
    return z, w, a, res


@jit(**HELPER)
def _linear(theta, p, d):
    """``(w, P_b, P_c, det)`` over ``t = exp(i theta)``: ``w = cis(alpha)``, ``P_k = p_k w - d_k``.

    ``det = 2 Im(conj(P_b) P_c)`` is the determinant of the posture's two
    real linear equations (``D(t)`` up to a unit).
    """
    w = complex(math.cos(theta), -math.sin(theta))
    P0, P1 = p[0] * w - d[0], p[1] * w - d[1]
    return w, P0, P1, 2.0 * (P0.real * P1.imag - P0.imag * P1.real)


@jit(inline="always", **HELPER)
def _postures(theta, s, p, d):
    """The postures over ``t = exp(i theta)``: ``(count, dependent, z1, w1, a1, res1, z2, w2, a2, res2)``.

    ``z = O_a - A``, ``w = cis(alpha)``, ``a = alpha`` in radians (``-theta``
    unless refined).  ``|z + P_k|**2 - |z|**2 = s_k**2 -
    s_a**2`` are two real linear equations in ``z``; normally one solution.
    When they are dependent (``D(t) = 0``: ``cisbar_alpha`` does not separate)
    the line they share meets ``|z| = s_a`` in up to two postures.
    """
    w, P0, P1, det = _linear(theta, p, d)
    a = -theta
    n0, n1 = _norm2(P0), _norm2(P1)
    r0 = s[1] * s[1] - s[0] * s[0] - n0
    r1 = s[2] * s[2] - s[0] * s[0] - n1
    if det * det > _DEPENDENT * _DEPENDENT * n0 * n1:  # |det| > _DEPENDENT |P0| |P1|, without square roots
        z = complex(r0 * P1.imag - r1 * P0.imag, r1 * P0.real - r0 * P1.real) / det
        res = _residual(z, w, s, p, d)
        if not res <= _CRAMER_OK:
            z, w, a, res = _refine(z, w, a, s, p, d)
        return 1, False, z, w, a, res, z, w, a, res
    P, r = (P0, r0) if abs(P0) >= abs(P1) else (P1, r1)
    if abs(P) == 0.0:
        return 0, True, 0j, w, a, math.inf, 0j, w, a, math.inf
    foot = (r / (2.0 * _norm2(P))) * P  # nearest point of the line Re(conj(z) P) = r / 2
    reach = s[0] * s[0] - _norm2(foot)
    if reach < -1e-9 * s[0] * s[0]:
        return 0, True, 0j, w, a, math.inf, 0j, w, a, math.inf
    along = 1j * P / abs(P) * math.sqrt(max(reach, 0.0))
    za, wa, aa, ra = _refine(foot + along, w, a, s, p, d)
    if reach <= 0.0:
        return 1, True, za, wa, aa, ra, za, wa, aa, ra
    zb, wb, ab, rb = _refine(foot - along, w, a, s, p, d)
    return 2, True, za, wa, aa, ra, zb, wb, ab, rb


@jit(
    types.boolean(
        types.float64, types.complex128, types.float64[::1], types.complex128[::1], types.int64, types.float64
    ),
    **HELPER,
)
def _seen(a, z, keep_a, keep_z, m, scale):
    # An explicit loop: numba compiles no generator inside any().
    for j in range(m):  # noqa: SIM110
        if abs(keep_a[j] - a) < 1e-6 and _norm2(keep_z[j] - z) < (1e-8 * scale) ** 2:
            return True
    return False


@jit(**HELPER)
def _collect(roots, nr, s, p, d, keep_a, keep_z, keep_w, keep_r):
    """The postures over the polished roots, sorted by alpha into ``keep_*``; returns ``(count, failed)``.

    ``failed`` when a root has no posture to ``_POSTURE_OK``, more than
    :data:`MAX_ROOTS` postures come out, or the two linear equations are
    (nearly) dependent at a root: ``t`` then (nearly) fails to separate, and
    rounding decides between 0, 1 and 2 postures.
    """
    failed = False
    m = 0
    for k in range(nr):
        found, dependent, z1, w1, a1, r1, z2, w2, a2, r2 = _postures(roots[k], s, p, d)
        failed = failed or dependent
        for q in range(found):
            z, w, a, res = (z1, w1, a1, r1) if q == 0 else (z2, w2, a2, r2)
            if not res <= _POSTURE_OK or m == MAX_ROOTS:
                failed = True
                continue
            # alpha in (-180, 180] as core.angles has it, inline: this runs compiled, in numba
            a = math.degrees(a + 2.0 * math.pi if a <= -math.pi else a - 2.0 * math.pi if a > math.pi else a)
            if _seen(a, z, keep_a, keep_z, m, s[0]):
                continue  # the dependent branch met a posture twice
            j = m - 1  # insertion by alpha
            while j >= 0 and keep_a[j] > a:
                keep_a[j + 1], keep_z[j + 1], keep_w[j + 1], keep_r[j + 1] = keep_a[j], keep_z[j], keep_w[j], keep_r[j]
                j -= 1
            keep_a[j + 1], keep_z[j + 1], keep_w[j + 1], keep_r[j + 1] = a, z, w, res
            m += 1
    return m, failed


@jit(**HELPER)
def _nonzero_near(th, r, p, d):
    """Whether ``det`` (:func:`_linear`) is proven nonzero on ``[th - r, th + r]``.

    On ``w = exp(-i theta)``, ``det = A + Im(beta w)`` with ``beta = 2 (p_b
    conj(d_c) - conj(d_b) p_c)``, so ``det' = -Re(beta w)``, ``|det''| <=
    |beta|`` and, by Taylor at ``th``, ``|det(x) - det(th)| <= |det'(th)| r +
    |beta| r**2 / 2``; ``noise`` bounds the rounding of the computed ``det``
    and ``det'``.
    """
    w, _, _, value = _linear(th, p, d)
    beta = 2.0 * (p[0] * d[1].conjugate() - d[0].conjugate() * p[1])
    slope = -(beta * w).real
    noise = 64.0 * EPS * (abs(p[0]) + abs(d[0])) * (abs(p[1]) + abs(d[1]))
    return abs(value) > (abs(slope) + noise) * r + 0.5 * abs(beta) * r * r + noise


@jit(**HELPER)
def _separated(c, tol, roots, brackets, nr, p, d, safe, points):
    """Whether ``D`` is proven nonzero at every root of ``F`` (``roots[k]`` in ``brackets[k]``).

    Proven at once for a bracket inside a ``safe`` cell of the grid
    ``points``; else by :func:`_nonzero_near` on the bracket, and if that is
    too wide for the proof, after polishing the root and shrinking its bracket
    to ``~4 tol / |F'|`` around it by a sign change of ``F`` beyond ``tol``.
    """
    h = points[1] - points[0]
    for k in range(nr):
        lo, hi, th = brackets[k, 0], brackets[k, 1], roots[k]
        cell = min(max(int((lo - points[0]) / h), 0), safe.shape[0] - 1)
        if lo < points[cell] and cell > 0:  # the division rounded across a grid point
            cell -= 1
        elif hi > points[cell + 1] and cell + 1 < safe.shape[0]:
            cell += 1
        if points[cell] <= lo and hi <= points[cell + 1] and safe[cell]:
            continue
        if _nonzero_near(th, max(th - lo, hi - th), p, d):
            continue
        th = _bracketed_zero(c, lo, hi, _derivatives(c, lo)[0], _derivatives(c, hi)[0], 0, th)
        slope = abs(_derivatives(c, th)[1])
        if slope == 0.0:
            return False
        r = 4.0 * tol / slope + 64.0 * EPS * (1.0 + abs(th))  # where |F| outgrows its error bound
        a, b = max(lo, th - r), min(hi, th + r)
        fa, fb = _derivatives(c, a)[0], _derivatives(c, b)[0]
        if not (min(abs(fa), abs(fb)) > tol and (fa >= 0.0) != (fb >= 0.0)):
            return False
        if not _nonzero_near(th, max(th - a, b - th) * (1.0 + 4.0 * EPS), p, d):
            return False
    return True


@jit(inline="always", **HELPER)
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
    return 27.0 * 24.0 * EPS * size / total + 64.0 * EPS


@jit(nogil=True, error_model="numpy", fastmath={"contract"})  # see trigroots.HELPER
def _solve_kernel(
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
    safe,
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
    ``store=False`` fills ``count`` and ``flagged`` only: the roots of ``F``
    are isolated, not polished, and each is checked to have ``D != 0``
    (at once where its cell of the grid is ``safe``: ``D`` has no zero
    there, whatever the legs).  With ``store`` every root is polished and turned into its
    posture, and a root of ``F`` counts only if it is one; the posture arrays
    are filled, NaN past ``count``.
    """
    n = legs.shape[0]
    nan = math.nan
    for blk in range((n + _BLOCK - 1) // _BLOCK):
        c = np.empty(7)
        Fg = np.empty(points.shape[0])
        roots = np.empty(MAX_ROOTS)
        brackets = np.empty((MAX_ROOTS, 2))
        stack = np.empty((STACK, 3))
        keep_a = np.empty(MAX_ROOTS)
        keep_z = np.empty(MAX_ROOTS, dtype=np.complex128)
        keep_w = np.empty(MAX_ROOTS, dtype=np.complex128)
        keep_r = np.empty(MAX_ROOTS)
        # (x, y) of O_k - K for the three legs of each posture, and their angles
        leg_x = np.ones(3 * MAX_ROOTS + 4)
        leg_y = np.ones(3 * MAX_ROOTS + 4)
        leg_angle = np.empty(3 * MAX_ROOTS + 4)
        for i in range(blk * _BLOCK, min(n, (blk + 1) * _BLOCK)):
            s = legs[i]
            tol = _coefficients(s, trig, first, second, c)
            # Flagged: every row whose count could differ from the exact one.  The
            # root count of the exact F is certified unless a sign or bound test fell
            # within its error bound (at an extremum: two roots or none about to
            # meet, within ~1e-12 of a singular configuration), a subdivision ran out,
            # roots merged, a posture failed, the two linear equations were
            # (near-)dependent, or the count is odd (a finite ideal gives that only
            # at a double root, which the exact re-solve then confirms).
            certain = tol <= _COND
            nr, flag = _isolate_roots(
                c, tol if certain else 1.0, tabs, points, subdivide, max_depth, store, roots, brackets, stack, Fg
            )
            flag = flag or not certain
            if store:
                nr, dropped = _dedupe_roots(roots, nr)
                m, failed = _collect(roots, nr, s, p, d, keep_a, keep_z, keep_w, keep_r)
                flag = flag or dropped or failed
            else:
                # Counting only: a root t on the circle with D(t) != 0 is exactly one
                # real posture (see rpr3.algebra.sextic), so only D is checked.
                m = nr
                flag = flag or not _separated(c, tol, roots, brackets, nr, p, d, safe, points)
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
                vb, vc = O_b - base[1], O_c - base[2]
                leg_y[3 * k], leg_x[3 * k] = z.imag, z.real
                leg_y[3 * k + 1], leg_x[3 * k + 1] = vb.imag, vb.real
                leg_y[3 * k + 2], leg_x[3 * k + 2] = vc.imag, vc.real
                platform[i, k, 0], platform[i, k, 1], platform[i, k, 2] = O_a, O_b, O_c
                residual[i, k] = keep_r[k]
            # Whole vectors of four angles: the padding holds finite numbers from earlier rows.
            _atan2_many(leg_y, leg_x, leg_angle, (3 * m + 3) // 4 * 4)
            for k in range(m):
                theta_a[i, k] = math.degrees(leg_angle[3 * k])
                theta_b[i, k] = math.degrees(leg_angle[3 * k + 1])
                theta_c[i, k] = math.degrees(leg_angle[3 * k + 2])
            for k in range(m, alpha.shape[1]):
                alpha[i, k] = theta_a[i, k] = theta_b[i, k] = theta_c[i, k] = residual[i, k] = nan
                platform[i, k, 0] = platform[i, k, 1] = platform[i, k, 2] = complex(nan, nan)
