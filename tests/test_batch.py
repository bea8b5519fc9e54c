"""The numeric batch solver against the exact one."""
from __future__ import annotations

import math

import numpy as np
import pytest
from flint import fmpq
from geometry_strategies import geometry_and_legs
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numba import njit

from rpr3.algebra.sextic import exact_sextic_parts
from rpr3.certify.counting import count_real_postures, exact_count
from rpr3.certify.postures import solve
from rpr3.core.designs import (
    NON_SEPARATING_GEOMETRY,
    NON_SEPARATING_LEGS,
    SINGULAR_GEOMETRY,
    SINGULAR_LEGS,
    SIX_MODE_GEOMETRY,
    SIX_MODE_LEGS,
    TRANSLATION_GEOMETRY,
    TRANSLATION_LEGS,
)
from rpr3.core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY, Geometry
from rpr3.numeric import kernel
from rpr3.numeric.batch import (
    CONTINUUM,
    GRID,
    MAX_POSTURES,
    _safe_cells,
    count_batch,
    count_batch_resolved,
    grid_tables,
    solve_batch,
)


def floats(legs) -> list[float]:
    return [float(s) for s in legs]


def assert_matches_exact(batch, row: int, solution) -> None:
    n = batch.count[row]
    assert n == len(solution.postures)
    exact = sorted(solution.postures, key=lambda p: p.alpha)
    assert batch.alpha[row, :n] == pytest.approx([p.alpha for p in exact], abs=1e-8)
    for k, p in enumerate(exact):
        assert np.abs(batch.platform[row, k] - np.array(p.platform)).max() <= 1e-8 * max(1.0, np.abs(p.platform).max())
        assert [batch.theta_a[row, k], batch.theta_b[row, k], batch.theta_c[row, k]] == pytest.approx(
            [p.theta_a, p.theta_b, p.theta_c], abs=1e-7)
    assert np.all(batch.residual[row, :n] <= 1e-10)
    assert np.all(np.isnan(batch.alpha[row, n:]))


#: At most this share of random poses' legs may be flagged by the kernel: about 1 in 600 is
#: (measured over 600 examples of geometry_and_legs); 3 or more of 25 then has a chance of about 1e-5.
FLAGGED_SHARE = 0.1


def test_agrees_with_the_exact_solver() -> None:
    """Unflagged rows match the exact solver; flagged ones are re-solved by it, so only their share is checked."""
    seen = {"examples": 0, "flagged": 0}

    @settings(max_examples=25, deadline=None)
    @given(geometry_and_legs())
    def agrees(case) -> None:
        geometry, legs = case
        batch = solve_batch([floats(legs)], geometry=geometry)
        seen["examples"] += 1
        if batch.resolved[0]:   # within ~1e-13 of a singular configuration: its postures are solve's own
            seen["flagged"] += 1
            return
        assert_matches_exact(batch, 0, solve(legs, geometry=geometry))

    agrees()
    assert seen["flagged"] <= FLAGGED_SHARE * seen["examples"], seen


def test_paper_examples_and_six_modes() -> None:
    legs = [floats(PAPER_EXAMPLES["example1"]), floats(PAPER_EXAMPLES["example2"])]
    batch = solve_batch(legs)
    for row, key in enumerate(("example1", "example2")):
        assert_matches_exact(batch, row, solve(PAPER_EXAMPLES[key]))
    six = solve_batch([floats(SIX_MODE_LEGS)], geometry=SIX_MODE_GEOMETRY)
    assert six.count[0] == MAX_POSTURES and not six.resolved[0]
    assert_matches_exact(six, 0, solve(SIX_MODE_LEGS, geometry=SIX_MODE_GEOMETRY))


def test_many_triples_of_one_geometry() -> None:
    rng = np.random.default_rng(7)
    base = np.array([0, 16, 10j])
    plat = np.array([0, 17, 13 + 16j])
    pos = rng.uniform(-8, 20, 400) + 1j * rng.uniform(-8, 20, 400)
    w = np.exp(1j * rng.uniform(-math.pi, math.pi, 400))
    legs = np.round(np.abs(pos[:, None] + (plat - plat[0])[None, :] * w[:, None] - base[None, :]), 2)
    batch = solve_batch(legs, geometry=SIX_MODE_GEOMETRY)
    assert np.mean(batch.count >= 1) > 0.95        # the legs of a pose, rounded to 0.01
    assert np.array_equal(count_batch(legs, geometry=SIX_MODE_GEOMETRY), batch.count)
    assert np.nanmax(batch.residual) <= 1e-10
    for row in range(0, 400, 40):
        exact = count_real_postures([str(s) for s in legs[row]], geometry=SIX_MODE_GEOMETRY)
        assert batch.count[row] == exact.count


def test_double_root_and_shared_orientation_are_resolved_exactly() -> None:
    singular = solve_batch([floats(SINGULAR_LEGS)], geometry=SINGULAR_GEOMETRY)
    assert singular.resolved[0] and singular.count[0] == 3 == count_real_postures(SINGULAR_LEGS, geometry=SINGULAR_GEOMETRY).count
    shared = solve_batch([floats(NON_SEPARATING_LEGS)], geometry=NON_SEPARATING_GEOMETRY)
    assert shared.resolved[0]                          # two postures share alpha: t does not separate
    assert shared.count[0] == 4 == count_real_postures(NON_SEPARATING_LEGS, geometry=NON_SEPARATING_GEOMETRY).count and np.sum(np.abs(shared.alpha[0, :4]) < 1e-6) == 2


def test_threads_do_not_change_the_answer() -> None:
    rng = np.random.default_rng(3)
    legs = rng.uniform([1, 2, 2], [5, 8, 9], size=(3000, 3))
    one, two = solve_batch(legs, threads=1), solve_batch(legs, threads=2)
    assert np.array_equal(one.count, two.count)
    assert np.array_equal(np.nan_to_num(one.alpha), np.nan_to_num(two.alpha))


@pytest.mark.parametrize("legs", [[1, 2, 3], [[1, 2]], [[1, 2, -3]], [[1, 2, float("nan")]], [[0, 1, 1]]])
def test_invalid_legs_are_refused(legs) -> None:
    with pytest.raises(ValueError):
        solve_batch(legs)


# --- every count is exact -----------------------------------------------------------

def exact_counts(legs: np.ndarray, geometry) -> np.ndarray:
    """The independent count: the exact solver on each row's legs, read by ``repr``."""
    counts = [exact_count([float(s) for s in row], geometry=geometry) for row in legs]
    return np.array([CONTINUUM if c is None else c for c in counts])


#: Offsets from a boundary (in the segment's parameter) at which :func:`boundary_rows` samples.
STEPS = np.concatenate([-np.logspace(-6, -14, 17), [0.0], np.logspace(-14, -6, 17)])


def boundary_rows(low: tuple, high: tuple, geometry, gap: float = 1e-14) -> np.ndarray:
    """Legs on the segment ``low -> high`` around a change of the exact count, bisected to ``gap``.

    Returns the bracket's two ends and points at ``1e-14 .. 1e-6`` on both
    sides of it: both sides of the boundary and the boundary region itself.
    """
    a, b = np.array(low, float), np.array(high, float)

    def count(u: float) -> int | None:
        return exact_count(list(a + u * (b - a)), geometry=geometry)

    lo, hi = 0.0, 1.0
    c_lo = count(lo)
    assert c_lo != count(hi)
    while hi - lo > gap:
        mid = 0.5 * (lo + hi)
        if count(mid) == c_lo:
            lo = mid
        else:
            hi = mid
    us = np.concatenate([[lo, hi], lo + STEPS, hi + STEPS])
    return a + us[:, None] * (b - a)


@pytest.mark.parametrize("geometry, low, high", [
    (SIX_MODE_GEOMETRY, (15, 18, 15), SIX_MODE_LEGS),         # 4 -> 6 postures
    (PAPER_GEOMETRY, (2, 3.5, 2.5), (3.5, 6, 7.5)),            # 2 -> 4 (the paper's examples)
])
def test_counts_are_exact_at_and_near_a_boundary(geometry, low, high) -> None:
    rng = np.random.default_rng(11)
    near = boundary_rows(low, high, geometry)
    scale = np.array(high, float)
    legs = np.concatenate([near, scale * rng.uniform(0.4, 1.6, size=(150, 3))])
    count, resolved = count_batch_resolved(legs, geometry=geometry)
    exact = exact_counts(legs, geometry)
    assert np.array_equal(count, exact)                       # row by row
    assert set(exact[:2]) == {min(exact[:2]), max(exact[:2])} and exact[0] != exact[1]
    assert not np.any((count % 2 == 1) & (exact % 2 == 0))    # never odd unless exactly odd
    assert resolved[:len(near)].any()                          # the boundary region is re-solved
    assert np.array_equal(solve_batch(legs, geometry=geometry).count, exact)
    kernel, flagged = count_batch_resolved(legs, exact=False, geometry=geometry)
    assert np.array_equal(kernel[~flagged], exact[~flagged])   # the kernel alone, where it certifies
    offsets = np.abs(np.concatenate([[0.0, 0.0], STEPS, STEPS]))
    assert not flagged[:len(near)][offsets >= 1e-9].any()     # certified down to 1e-9 from the boundary


@settings(max_examples=12, deadline=None)
@given(geometry_and_legs(), st.tuples(*[st.floats(0.5, 2.0)] * 3))
def test_kernel_counts_next_to_a_boundary_are_exact_unless_flagged(case, factors) -> None:
    """On random designs, legs bisected to within 1e-14 of a change of the exact count."""
    geometry, legs = case
    low = np.array(floats(legs))
    high = low * np.array(factors)
    assume(exact_count(list(low), geometry=geometry) != exact_count(list(high), geometry=geometry))
    near = boundary_rows(tuple(low), tuple(high), geometry)
    kernel, flagged = count_batch_resolved(near, exact=False, geometry=geometry)
    exact = exact_counts(near, geometry)
    assert np.array_equal(kernel[~flagged], exact[~flagged])
    assert np.array_equal(count_batch(near, geometry=geometry), exact)


def test_continuum_is_reported_not_counted() -> None:
    legs = [floats(TRANSLATION_LEGS), [5.0, 6.0, 5.0]]
    sol = solve_batch(legs, geometry=TRANSLATION_GEOMETRY)
    assert exact_count(TRANSLATION_LEGS, geometry=TRANSLATION_GEOMETRY) is None
    assert sol.count.tolist() == [CONTINUUM, exact_count([5, 6, 5], geometry=TRANSLATION_GEOMETRY)]
    assert sol.continuum.tolist() == [True, False] and sol.resolved[0]
    assert np.array_equal(count_batch(legs, geometry=TRANSLATION_GEOMETRY), sol.count)


#: Directly congruent designs: the platform is the base translated, or turned by -90 degrees and translated.
CONGRUENT = [TRANSLATION_GEOMETRY, Geometry(0, 6, "2+3*I", "1+I", "1+7*I", "-2+3*I")]


@pytest.mark.parametrize("geometry", CONGRUENT)
def test_congruent_designs_are_counted_by_the_kernel(geometry) -> None:
    """The double root of S that every congruent design has is divided out: rows are not all re-solved.

    Before, every row was flagged (about 60 ms each in the exact re-solve).  Counts are checked against
    :func:`exact_count` on every flagged row and on a sample of the others; equal legs are a continuum.
    """
    rng = np.random.default_rng(5)
    legs = np.vstack([rng.uniform(1, 12, (3000, 3)), [[5, 5, 5], [5, 5, 5.0000000000001], [7, 7, 7]]])
    kernel, flagged = count_batch_resolved(legs, exact=False, geometry=geometry)
    assert flagged.sum() <= 10 and flagged[-3] and flagged[-1]
    exact = count_batch(legs, geometry=geometry)
    rows = np.concatenate([np.flatnonzero(flagged), rng.choice(len(legs) - 3, 40, replace=False)])
    for i in rows:
        e = exact_count([float(x) for x in legs[i]], geometry=geometry)
        assert exact[i] == (CONTINUUM if e is None else e)
    assert np.array_equal(kernel[~flagged], exact[~flagged])
    assert exact[-3:].tolist() == [CONTINUUM, 4, CONTINUUM]
    assert np.array_equal(solve_batch(legs, geometry=geometry).count, exact)


def test_out_buffers_are_reused_and_checked() -> None:
    legs = np.array([[2, 3.5, 2.5], [3.5, 6, 7.5]])
    buffer = np.full(2, 99, dtype=np.int64)
    assert count_batch(legs, out=buffer) is buffer and buffer.tolist() == [2, 4]
    first = solve_batch(legs)
    again = solve_batch(legs[::-1], out=first)
    assert again.alpha is first.alpha and again.count.tolist() == [4, 2]
    with pytest.raises(ValueError):
        count_batch(legs, out=np.empty(3, dtype=np.int64))
    with pytest.raises(ValueError):
        count_batch(legs, out=np.empty(2))


def zeros_of_d_on_the_circle(geometry) -> list[float]:
    """The angles ``theta`` (``t = exp(i theta)``) where the exact ``D(t)`` of rpr3.algebra.sextic vanishes on the circle."""
    d = exact_sextic_parts((fmpq(1), fmpq(1), fmpq(1)), geometry).d            # D does not depend on the legs
    roots = np.roots([complex(float(a), float(b)) for a, b in d.coeffs()][::-1])
    return [float(np.angle(t)) for t in roots if abs(abs(t) - 1) < 1e-9]


@pytest.mark.parametrize("geometry", [SIX_MODE_GEOMETRY, NON_SEPARATING_GEOMETRY, PAPER_GEOMETRY])
def test_cells_holding_a_zero_of_d_are_not_safe(geometry) -> None:
    points = grid_tables(GRID)[0]
    safe = _safe_cells(geometry, points)
    zeros = zeros_of_d_on_the_circle(geometry)
    assert len(zeros) == (0 if geometry is PAPER_GEOMETRY else 2) == np.sum(~safe)
    h = points[1] - points[0]
    for theta in zeros:
        cell = int(((theta - points[0]) % (2 * math.pi)) // h)
        assert not safe[cell]


@settings(max_examples=40, deadline=None)
@given(geometry_and_legs())
def test_no_zero_of_d_in_a_safe_cell(case) -> None:
    """Where the kernel skips the D != 0 check, the exact D(t) has no zero (its roots, found independently)."""
    geometry = case[0]
    points = grid_tables(GRID)[0]
    safe = _safe_cells(geometry, points)
    h = points[1] - points[0]
    for theta in zeros_of_d_on_the_circle(geometry):
        offset = (theta - points[0]) % (2 * math.pi)
        for cell in {int(offset // h), int((offset - 1e-9) // h) % GRID, int((offset + 1e-9) // h) % GRID}:
            assert not safe[cell]


def test_grid_tables_hold_the_basis_at_the_rounded_grid_points() -> None:
    """The half-turn tables against the basis evaluated in 40 digits at each float grid point.

    Each entry is within 16 eps of its magnitude ``m**k``: with unit amplitude
    that is far inside the 64 eps the kernel allows for evaluating ``F``.
    """
    import mpmath

    mpmath.mp.dps = 40
    points, tabs = grid_tables(GRID)
    eps = float(np.finfo(float).eps)
    for i, t in enumerate(points):
        for k in range(4):
            for j, (m, phase) in enumerate(zip([0, 1, 1, 2, 2, 3, 3], [0, 0, 1, 0, 1, 0, 1], strict=True)):
                exact = 0.0 if m == 0 and k > 0 else m**k * mpmath.cos(m * mpmath.mpf(t) + (k - phase) * mpmath.pi / 2)
                assert abs(tabs[i, k, j] - float(exact)) <= 16 * eps * max(m, 1) ** k, (i, k, j)
    with pytest.raises(ValueError, match="even number of cells"):
        grid_tables(33)


@njit(cache=False)
def _kernel_atan2(y: np.ndarray, x: np.ndarray, out: np.ndarray) -> None:
    kernel._atan2_many(y, x, out, y.shape[0])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e150, 1e150, allow_nan=False), st.floats(-1e150, 1e150, allow_nan=False)),
                min_size=1, max_size=50))
def test_the_kernels_atan2_agrees_with_the_c_library(points) -> None:
    """The kernel's own atan2 (the angles theta_k) is within 2 ulp of pi of libm's, and +pi on the negative axis."""
    y, x = (np.array(v, dtype=float) for v in zip(*points))
    out = np.empty(len(y))
    _kernel_atan2(y, x, out)
    reference = np.arctan2(y, x)
    on_negative_axis = (y == 0) & (x < 0)
    reference[on_negative_axis] = math.pi
    reference[(x == 0) & (y == 0)] = 0.0
    assert np.all(np.abs(out - reference) <= 2 * math.ulp(math.pi))
    small = np.abs(reference) < 1e-3
    assert np.all(np.abs(out - reference)[small] <= 4 * np.finfo(float).eps * np.abs(reference[small]))


def random_pose_legs(geometry, n: int, rng: np.random.Generator) -> np.ndarray:
    """Legs of ``n`` random poses of the platform around the base."""
    base = np.array([complex(k) for k in geometry.base])
    plat = np.array([complex(k) for k in geometry.platform])
    size = np.abs(base - base.mean()).max() + np.abs(plat - plat.mean()).max()
    centre = base.mean() - (plat.mean() - plat[0])
    pos = centre + size * (rng.uniform(-1, 1, n) + 1j * rng.uniform(-1, 1, n))
    w = np.exp(1j * rng.uniform(-np.pi, np.pi, n))
    return np.abs(pos[:, None] + (plat - plat[0])[None, :] * w[:, None] - base[None, :])


@pytest.mark.slow
def test_every_row_holds_count_postures_and_resolved_rows_the_certified_ones() -> None:
    """1e5 six-mode rows, a few hundred of them within 1e-14 .. 1e-6 of a change of the count (flagged often).

    Every row has exactly ``count`` non-NaN postures in every column (none for a continuum); a
    re-solved row's count is the exact one and its postures are those of the certified solve.
    """
    rng = np.random.default_rng(2026)
    legs = random_pose_legs(SIX_MODE_GEOMETRY, 100_000, rng)
    counts = exact_counts(legs[:80], SIX_MODE_GEOMETRY)
    pairs = [(legs[i], legs[i + 1]) for i in range(0, 80, 2) if counts[i] != counts[i + 1]]
    near = np.concatenate([boundary_rows(tuple(a), tuple(b), SIX_MODE_GEOMETRY) for a, b in pairs])
    legs[-len(near):] = near
    sol = solve_batch(legs, geometry=SIX_MODE_GEOMETRY)
    held = np.maximum(sol.count, 0)
    for column in (sol.alpha, sol.theta_a, sol.theta_b, sol.theta_c, sol.residual, sol.platform[:, :, 2]):
        assert np.array_equal((~np.isnan(column)).sum(axis=1), held)
    resolved = np.flatnonzero(sol.resolved)
    assert len(resolved) >= 50
    assert np.array_equal(sol.count[resolved], exact_counts(legs[resolved], SIX_MODE_GEOMETRY))
    for i in resolved[:: max(1, len(resolved) // 40)]:
        exact = sorted(solve([float(x) for x in legs[i]], geometry=SIX_MODE_GEOMETRY).postures, key=lambda p: p.alpha)
        assert sol.alpha[i, : len(exact)].tolist() == [p.alpha for p in exact]
        assert sol.platform[i, : len(exact), 1].tolist() == [p.platform[1] for p in exact]
    assert np.nanmax(sol.residual) <= 1e-10
