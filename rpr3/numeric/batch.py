"""Numeric forward kinematics for many leg triples of one geometry, at speed.

Only *real* postures are wanted, and they are the roots on the unit circle
of the sextic ``S`` of :mod:`rpr3.algebra.sextic`.  On ``t = cisbar_alpha =
exp(i theta)`` the self-inversive ``S`` (``S* = S``) makes
``F(theta) = t**-3 S(t)`` a real trigonometric polynomial of degree three,

    F(theta) = a0 + sum_{m=1..3} a_m cos(m theta) + b_m sin(m theta),

whose seven coefficients are linear in the ten monomials of degree <= 2 in
the squared legs: one matrix product gives them for the whole batch.  The
circle is compact, so no second chart is needed at ``t = 1``, and the roots
of ``F`` are isolated without eigenvalues, on a grid of :data:`GRID` cells:

* Two zeros of a function ``g`` in a cell of width ``h`` force
  ``|g(lo)| + |g(hi)| <= max|g''| h**2 / 2``, three force
  ``<= max|g'''| h**3 / 6`` (the interpolation error at the zeros).  With
  ``max|F^(k)| <= B_k = sum_m m**k |c_m|`` a cell is certified to hold no
  root (no sign change, no room for two) or exactly one (a sign change and
  ``F`` monotone, or no room for three).
* Where clustered roots make ``F`` flat the global ``B_k`` are poor, and the
  cell is looked at again with local bounds: ``max|F''|`` on the cell is at
  most ``max(|F''(lo)|, |F''(hi)|) + B4 h**2 / 8`` (and so on); ``F`` is
  within ``B4 h**4 / 384`` of its cubic Hermite interpolant, whose extremum
  settles most such cells; and a cell with a single extremum of ``F`` holds
  two roots exactly when ``F`` at the extremum has the sign opposite to its
  ends -- at the computed extremum ``x~`` that sign is trusted only beyond
  ``2 tol`` plus a proven bound on ``|F(x~) - F(x*)|``.
* A cell that still resists is cut into :data:`SUBDIVIDE` pieces, up to
  :data:`MAX_DEPTH` times; past that ``F`` and ``F'`` both vanish to about
  ``1e-13`` there -- a double root to working precision.

A triple is *flagged* whenever its numeric count could be wrong: the kernel
carries a bound ``tol`` on the rounding error of ``F`` and its derivatives
(from the coefficients' own cancellation) and flags a triple when a sign of
``F`` or ``F'`` it relies on -- at a grid point, a cell's end or an extremum
-- is within its error bound of zero (two roots, or two complex ones, about
to meet: legs within about ``1e-11`` of a singular configuration), ``tol``
itself is large (above ``1e-10``: ``F`` identically zero -- a continuum -- or
nearly), a subdivision ran out, or the count is odd (possible only at a
double root).  All other bound tests carry a slack of ``2 tol``, so an
unflagged count is the number of roots of the exact ``F``.

A root ``t`` of ``S`` on the circle is exactly one real posture when ``D(t)
!= 0`` (:mod:`rpr3.algebra.sextic`).  **Counting** (:func:`count_batch`, maps)
therefore isolates the roots without polishing them and proves ``D != 0`` at
each: at once on the grid cells where ``D`` has no zero for any legs
(``_safe_cells``; all of them for the paper's geometry), else from the
root's bracket, polished if that is too wide; a root where that fails flags
the triple.  **Solving** (:func:`solve_batch`) polishes every root and
computes its posture; it flags a triple also when two roots closer than
``2e-6`` merged into one, a root of ``F`` has no posture, or the two linear
equations for the posture are (nearly) dependent.
For a design whose platform is directly congruent to its base
(:func:`rpr3.algebra.sextic.congruence_rotation`), ``S`` has the double root
``t0`` whatever the legs, and no posture there unless the three legs are
equal (then a circle of them).  The kernel works on ``t0 S / (t - t0)**2``
instead (degree two in ``theta``), and triples of equal legs are flagged.
**Flagged rows are re-solved exactly** (:mod:`rpr3.numeric.resolve`) on the
rational value of the legs' decimals (``repr``): counting, by
:func:`rpr3.certify.counting.exact_count`; solving, by the certified solve
:func:`rpr3.certify.postures.solve`, whose postures replace the kernel's in
that row.  So every count returned is exact, every row holds exactly
``count`` postures (none for a continuum, reported as
:data:`~rpr3.numeric.limits.CONTINUUM`, ``-1``, and in ``continuum``), and a
re-solved row's postures are certified.

When solving, each root is polished by a bracketed Halley iteration from
the zero of the quintic Hermite interpolant of ``F`` on its cell.  The posture then
follows in closed form: with ``w = cis(alpha) = conj(t)`` and ``P_k = (k -
a) w - (K - A)``, the leg equations ``|z + P_k|**2 = s_k**2`` minus ``|z|**2
= s_a**2`` are two real linear equations for ``z = O_a - A``; where they
are ill-conditioned a few Newton steps on all three legs follow.  A posture
is kept only if its loop-closure residual ``max_k | |O_k - K| - s_k | / s_k``
is at most ``1e-10`` (a root of ``F`` with no posture flags the triple).

The per-triple work is a compiled kernel (:mod:`rpr3.numeric.kernel`); the
result is a :class:`~rpr3.numeric.solution.BatchSolution`.
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import lru_cache
from itertools import pairwise

import numpy as np

from ..algebra.sextic import LEG_MONOMIALS, congruence_rotation, sextic_tensor
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry
from ..core.numbers import gaussian_to_complex
from ..errors import InputError
from .kernel import _solve_kernel
from .limits import CONTINUUM, LEG_RANGE, MAX_POSTURES
from .resolve import resolve_flagged, resolve_rows
from .solution import BatchSolution

__all__ = [
    "GRID",
    "SUBDIVIDE",
    "MAX_DEPTH",
    "LEG_RANGE",
    "solve_batch",
    "count_batch",
    "count_batch_resolved",
    "compile_kernels",
]

#: Grid cells on the circle for the first certification pass.
GRID = 32
#: Pieces an uncertified cell is cut into at each refinement.  Halves rather than eighths,
#: as one or two halvings settle most such cells, each for one evaluation of the derivatives
#: of ``F`` instead of seven (the same rows flagged).
SUBDIVIDE = 2
#: Refinements before a cell is settled as a double root (width 2 pi / GRID / 2**18 ~ 7e-7).
MAX_DEPTH = 18
#: The grid starts off the round angles (alpha = 0, 90, ...) where designed
#: examples put their postures: a double root exactly on a grid point would
#: show up as two sign changes of rounding noise.
_OFFSET = (math.sqrt(5) - 1) / 2
#: Fewer rows than this per thread are not worth a thread.
_MIN_ROWS_PER_THREAD = 2048
#: Slices of rows per thread (see :func:`_run`).
_SLICES_PER_THREAD = 8


@dataclass(frozen=True)
class _Model:
    """Per-geometry constants of the solver."""

    trig: np.ndarray  # (monomials, 7): leg monomials -> (a0, a1, b1, a2, b2, a3, b3)
    first: np.ndarray  # each leg monomial is ext[first] * ext[second],
    second: np.ndarray  # ext = (s_a^2, s_b^2, s_c^2, 1)
    p: np.ndarray  # (2,) complex: p_b, p_c
    d: np.ndarray  # (2,) complex: d_b, d_c
    base: np.ndarray  # (3,) complex: A, B, C
    safe: np.ndarray  # (GRID,) bool: D proven nonzero on the grid cell (no check there when counting)
    congruent: bool  # trig is of t0 S / (t - t0)**2 (congruence_rotation): equal legs are a continuum


@lru_cache(maxsize=16)
def _model(geometry: Geometry) -> _Model:
    # Coefficients of t**0..t**6 of S, or of t**0..t**4 of t0 S / (t - t0)**2 for a congruent
    # design (whose double root t0 is no posture unless the legs are equal: see _run).
    e = sextic_tensor(geometry, reduced=True)
    half = (e.shape[1] - 1) // 2
    trig = np.zeros((e.shape[0], 7))
    trig[:, 0] = e[:, half].real  # t**-half e(t) on |t| = 1, e_{half-m} = conj(e_{half+m})
    for m in range(1, half + 1):
        trig[:, 2 * m - 1] = 2 * e[:, half + m].real
        trig[:, 2 * m] = -2 * e[:, half + m].imag
    factors = [[v for v, k in enumerate(exps) for _ in range(k)] + [3, 3] for exps in LEG_MONOMIALS]
    return _Model(
        trig=trig,
        first=np.array([f[0] for f in factors]),
        second=np.array([f[1] for f in factors]),
        p=np.array([gaussian_to_complex(geometry.p_ab), gaussian_to_complex(geometry.p_ac)]),
        d=np.array([gaussian_to_complex(geometry.d_ab), gaussian_to_complex(geometry.d_ac)]),
        base=np.array([gaussian_to_complex(k) for k in geometry.base]),
        safe=_safe_cells(geometry, grid_tables(GRID)[0]),
        congruent=congruence_rotation(geometry) is not None,
    )


def _safe_cells(geometry: Geometry, points: np.ndarray) -> np.ndarray:
    """Which cells of the grid ``points`` (in ``theta``) ``D`` is proven not to vanish on.

    ``D``, the determinant of the posture's two linear equations, is on
    ``w = cis(alpha) = exp(-i theta)`` the first-degree trigonometric
    polynomial ``det = 2 Im(conj(p_b w - d_b) (p_c w - d_c)) = A + Im(beta
    w)``, ``A = 2 Im(conj(p_b) p_c + conj(d_b) d_c)``, ``beta = 2 (p_b conj(d_c) -
    conj(d_b) p_c)``.  It has no zero at all when ``|A| > |beta|``; else, as
    ``|det''| <= |beta|``, none on a cell whose ends have one sign and
    ``min |det(end)| > |beta| h**2 / 8``.  Either is decided with a relative
    margin of ``1e-9``, far beyond rounding; a cell not proven safe is checked
    root by root (the kernel, :mod:`rpr3.numeric.kernel`).

    Examples
    --------
    >>> from rpr3.core.designs import SIX_MODE_GEOMETRY
    >>> points = grid_tables(GRID)[0]
    >>> bool(_safe_cells(PAPER_GEOMETRY, points).all()), int((~_safe_cells(SIX_MODE_GEOMETRY, points)).sum())
    (True, 2)
    """
    pb, pc = gaussian_to_complex(geometry.p_ab), gaussian_to_complex(geometry.p_ac)
    db, dc = gaussian_to_complex(geometry.d_ab), gaussian_to_complex(geometry.d_ac)
    constant = 2.0 * (pb.conjugate() * pc + db.conjugate() * dc).imag
    beta = 2.0 * abs(pb * dc.conjugate() - db.conjugate() * pc)
    margin = 1e-9 * (abs(constant) + beta)
    w = np.exp(-1j * points)
    det = 2.0 * (np.conj(pb * w - db) * (pc * w - dc)).imag
    h = points[1] - points[0]
    same_sign = np.sign(det[:-1]) == np.sign(det[1:])
    cells = same_sign & (np.minimum(np.abs(det[:-1]), np.abs(det[1:])) > beta * h * h / 8.0 + margin)
    return cells | (abs(constant) > beta + margin)


@lru_cache(maxsize=4)
def grid_tables(cells: int) -> tuple[np.ndarray, np.ndarray]:
    """The closed grid and ``[point, k, j]``: the ``k``-th derivative of basis function ``j`` there.

    The basis is ``1, cos t, sin t, cos 2t, sin 2t, cos 3t, sin 3t``.  The
    second half of the table is the first with the odd harmonics negated
    (``cells`` must be even), and the last point's row is the first's: the
    values at ``t + pi`` and ``t + 2 pi`` in exact arithmetic, off those at the
    rounded grid point by an ulp of the angle, far inside the error bound the
    kernel allows for evaluating ``F`` (:mod:`rpr3.numeric.kernel`).

    Examples
    --------
    >>> points, tabs = grid_tables(GRID)
    >>> bool(np.allclose(tabs[:, 0, 1], np.cos(points), rtol=0, atol=1e-14)), bool((tabs[GRID] == tabs[0]).all())
    (True, True)
    """
    if cells % 2:
        raise InputError(f"the grid needs an even number of cells, got {cells}")
    points = (np.arange(cells + 1) + _OFFSET) * (2 * math.pi / cells)
    m = np.array([0, 1, 1, 2, 2, 3, 3])
    phase = np.array([0, 0, 1, 0, 1, 0, 1]) * (math.pi / 2)  # sin x = cos(x - pi/2)
    half = cells // 2
    tabs = np.empty((cells + 1, 4, 7))
    for k in range(4):
        # d^k/dt^k cos(m t - phase) = m**k cos(m t - phase + k pi/2)
        tabs[:half, k, :] = m**k * np.cos(points[:half, None] * m - phase + k * math.pi / 2)
    tabs[:half, 1:, 0] = 0.0
    # Half a turn on, cos(m (t + pi) - phase) = (-1)**m cos(m t - phase): the kernel gets F at
    # both points from one pair of sums, its even and odd harmonics.  The grid closes on itself.
    tabs[half:cells] = tabs[:half] * (-1.0) ** m
    tabs[cells] = tabs[0]
    return points, tabs


def _check_legs(legs: object) -> np.ndarray:
    arr = np.ascontiguousarray(legs, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputError(f"legs must have shape (N, 3), got {arr.shape}")
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise InputError("leg lengths must be finite and positive")
    if np.any(arr < LEG_RANGE[0]) or np.any(arr > LEG_RANGE[1]):
        raise InputError(
            f"leg lengths must lie within {LEG_RANGE[0]:g} .. {LEG_RANGE[1]:g}: the batch kernel works with "
            "their fourth powers in double precision (rpr3.certify.postures.solve takes any)"
        )
    return arr


def _buffer(out: np.ndarray | None, shape: tuple[int, ...], dtype: type, name: str) -> np.ndarray:
    """``out`` if it fits (shape, dtype, C-contiguous), a fresh array if ``None``."""
    if out is None:
        return np.empty(shape, dtype=dtype)
    if out.shape != shape or out.dtype != np.dtype(dtype) or not out.flags.c_contiguous:
        raise InputError(
            f"{name} must be a C-contiguous {np.dtype(dtype)} array of shape {shape}, got {out.dtype} {out.shape}"
        )
    return out


def _run(
    arr: np.ndarray,
    geometry: Geometry,
    store: bool,
    threads: int | None,
    out: BatchSolution | None,
    count: np.ndarray | None,
    exact: bool = True,
) -> BatchSolution:
    model = _model(geometry)
    points, tabs = grid_tables(GRID)
    n = len(arr)
    shape = (n, MAX_POSTURES) if store else (0, MAX_POSTURES)
    given = out

    def old(name: str) -> np.ndarray | None:
        """The caller's array ``out.<name>``, or ``None`` without an ``out``."""
        return None if given is None else getattr(given, name)

    out = BatchSolution(
        arr,
        _buffer(old("count") if count is None else count, (n,), np.int64, "out.count"),
        _buffer(old("alpha"), shape, float, "out.alpha"),
        _buffer(old("theta_a"), shape, float, "out.theta_a"),
        _buffer(old("theta_b"), shape, float, "out.theta_b"),
        _buffer(old("theta_c"), shape, float, "out.theta_c"),
        _buffer(old("platform"), shape + (3,), complex, "out.platform"),
        _buffer(old("residual"), shape, float, "out.residual"),
        _buffer(old("resolved"), (n,), bool, "out.resolved"),
        _buffer(old("continuum"), (n,), bool, "out.continuum"),
        geometry,
    )
    posture_arrays = (out.alpha, out.theta_a, out.theta_b, out.theta_c, out.platform, out.residual)

    def run_rows(rows: slice) -> None:
        # Row slices of C-contiguous arrays stay C-contiguous: one compiled signature for all.
        alpha, theta_a, theta_b, theta_c, platform, residual = (a[rows] if store else a for a in posture_arrays)
        _solve_kernel(
            arr[rows],
            model.trig,
            model.first,
            model.second,
            tabs,
            points,
            model.p,
            model.d,
            model.base,
            SUBDIVIDE,
            MAX_DEPTH,
            model.safe,
            store,
            out.count[rows],
            alpha,
            theta_a,
            theta_b,
            theta_c,
            platform,
            residual,
            out.resolved[rows],
        )

    running = min(max(1, threads or os.cpu_count() or 1), -(-n // _MIN_ROWS_PER_THREAD))
    if running <= 1:
        run_rows(slice(0, n))
    else:
        # The kernel releases the interpreter lock.  Several slices per thread, taken
        # as threads come free: on a shared machine one slowed core then delays the
        # batch by a slice, not by half the rows.
        slices = min(running * _SLICES_PER_THREAD, -(-n // _MIN_ROWS_PER_THREAD))
        bounds = np.linspace(0, n, slices + 1).astype(int)
        with ThreadPoolExecutor(running) as pool:
            list(pool.map(run_rows, [slice(lo, hi) for lo, hi in pairwise(bounds)]))
    if model.congruent:
        # The kernel saw S without its double root t0, where equal legs give a circle of postures.
        out.resolved |= (arr[:, 0] == arr[:, 1]) & (arr[:, 1] == arr[:, 2])
    np.equal(out.count, CONTINUUM, out=out.continuum)
    if exact and store:
        rows = np.flatnonzero(out.resolved)
        resolve_rows(out, rows, [[float(x) for x in arr[i]] for i in rows], geometry)
    elif exact:
        resolve_flagged(arr, out.count, out.resolved, geometry)
        np.equal(out.count, CONTINUUM, out=out.continuum)
    return out


def solve_batch(
    legs: object, *, geometry: object = PAPER_GEOMETRY, threads: int | None = None, out: BatchSolution | None = None
) -> BatchSolution:
    """Real postures of every leg triple in ``legs`` (shape ``(N, 3)``), with exact counts.

    Parameters
    ----------
    legs : array_like, shape (N, 3)
        Positive leg lengths ``(s_a, s_b, s_c)`` per row (floats).
    geometry : Geometry, default the paper's
    threads : int, optional
        Threads; default all cores.
    out : BatchSolution, optional
        A previous result for ``N`` triples whose arrays are overwritten
        (and returned): reusing them saves the first-write cost of fresh
        arrays, large at ``N = 1e6``.

    Examples
    --------
    >>> sol = solve_batch([[2, 3.5, 2.5], [3.5, 6, 7.5]])
    >>> sol.count.tolist(), np.round(sol.alpha[0, :2], 2).tolist()
    ([2, 4], [-19.18, 19.18])
    >>> bool(np.nanmax(sol.residual) < 1e-12), sol.resolved.tolist()
    (True, [False, False])
    >>> solve_batch([[2, 3.5, 2.5], [3.5, 6, 7.5]], out=sol).alpha is sol.alpha     # the same buffers
    True
    >>> from rpr3.core.designs import TRANSLATION_GEOMETRY
    >>> sol = solve_batch([[5, 5, 5]], geometry=TRANSLATION_GEOMETRY)
    >>> sol.count.tolist(), sol.continuum.tolist(), sol.resolved.tolist()
    ([-1], [True], [True])
    """
    geometry = as_geometry(geometry)
    return _run(_check_legs(legs), geometry, True, threads, out, None)


def count_batch(
    legs: object, *, geometry: object = PAPER_GEOMETRY, threads: int | None = None, out: np.ndarray | None = None
) -> np.ndarray:
    """The exact number of real postures of each triple (:func:`solve_batch` without storing them).

    :data:`~rpr3.numeric.limits.CONTINUUM` (``-1``) marks infinitely many.  ``out``: an ``int64``
    array of shape ``(N,)`` to write into (and return), to reuse between calls.

    Examples
    --------
    >>> count_batch([[2, 3.5, 2.5], [3.5, 6, 7.5]]).tolist()
    [2, 4]
    >>> buffer = np.empty(2, dtype=np.int64)
    >>> count_batch([[2, 3.5, 2.5], [3.5, 6, 7.5]], out=buffer) is buffer
    True
    """
    geometry = as_geometry(geometry)
    return _run(_check_legs(legs), geometry, False, threads, None, out).count


def count_batch_resolved(
    legs: object,
    *,
    geometry: object = PAPER_GEOMETRY,
    threads: int | None = None,
    out: np.ndarray | None = None,
    exact: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """``(count, resolved)``: :func:`count_batch` and which rows were re-solved exactly.

    ``exact=False`` skips the re-solve: ``count`` is then the kernel's own on
    the ``resolved`` (flagged) rows and may be wrong there -- a way to time the
    kernel alone, or to re-solve the flagged rows later with
    :func:`~rpr3.numeric.resolve.resolve_flagged`.

    Examples
    --------
    >>> count, resolved = count_batch_resolved([[2, 3.5, 2.5]])
    >>> count.tolist(), resolved.tolist()
    ([2], [False])
    """
    geometry = as_geometry(geometry)
    sol = _run(_check_legs(legs), geometry, False, threads, None, out, exact)
    return sol.count, sol.resolved


def compile_kernels() -> None:
    """Compile the counting and the solving kernel, or load them from the cache (:mod:`rpr3.numeric.jit`).

    A first call of each, on one triple: what ``setup.py`` runs to put the
    compiled code into a wheel, and what an image or a cluster worker can run
    once before its first batch.

    Examples
    --------
    >>> compile_kernels()
    """
    solve_batch([[2, 3.5, 2.5]], threads=1)
    count_batch([[2, 3.5, 2.5]], threads=1)
