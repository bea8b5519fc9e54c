"""The numeric batch solver against the exact one."""
from __future__ import annotations

import cmath
import math

import numpy as np
import pytest
from hypothesis import given, settings

from geometry_strategies import geometry_and_legs
from rpr3.numeric.batch import MAX_POSTURES, count_batch, solve_batch
from rpr3.exact.counting import count_real_postures
from rpr3.core.designs import (NON_SEPARATING_GEOMETRY, NON_SEPARATING_LEGS, SINGULAR_GEOMETRY, SINGULAR_LEGS,
                          SIX_MODE_GEOMETRY, SIX_MODE_LEGS)
from rpr3.core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY
from rpr3.exact.postures import solve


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


@settings(max_examples=25, deadline=None)
@given(geometry_and_legs())
def test_agrees_with_the_exact_solver(case) -> None:
    geometry, legs = case
    batch = solve_batch([floats(legs)], geometry)
    if batch.flagged[0]:   # within ~1e-13 of a singular configuration: nothing to compare
        return
    assert_matches_exact(batch, 0, solve(legs, geometry))


def test_paper_examples_and_six_modes() -> None:
    legs = [floats(PAPER_EXAMPLES["example1"]), floats(PAPER_EXAMPLES["example2"])]
    batch = solve_batch(legs)
    for row, key in enumerate(("example1", "example2")):
        assert_matches_exact(batch, row, solve(PAPER_EXAMPLES[key]))
    six = solve_batch([floats(SIX_MODE_LEGS)], SIX_MODE_GEOMETRY)
    assert six.count[0] == MAX_POSTURES and not six.flagged[0]
    assert_matches_exact(six, 0, solve(SIX_MODE_LEGS, SIX_MODE_GEOMETRY))


def test_many_triples_of_one_geometry() -> None:
    rng = np.random.default_rng(7)
    base = np.array([0, 16, 10j])
    plat = np.array([0, 17, 13 + 16j])
    pos = rng.uniform(-8, 20, 400) + 1j * rng.uniform(-8, 20, 400)
    w = np.exp(1j * rng.uniform(-math.pi, math.pi, 400))
    legs = np.round(np.abs(pos[:, None] + (plat - plat[0])[None, :] * w[:, None] - base[None, :]), 2)
    batch = solve_batch(legs, SIX_MODE_GEOMETRY)
    assert np.mean(batch.count >= 1) > 0.95        # the legs of a pose, rounded to 0.01
    assert np.array_equal(count_batch(legs, SIX_MODE_GEOMETRY), batch.count)
    assert np.nanmax(batch.residual) <= 1e-10
    for row in range(0, 400, 40):
        if not batch.flagged[row]:
            exact = count_real_postures([str(s) for s in legs[row]], SIX_MODE_GEOMETRY)
            assert batch.count[row] == exact.count


def test_double_root_and_shared_orientation_are_flagged_but_counted() -> None:
    singular = solve_batch([floats(SINGULAR_LEGS)], SINGULAR_GEOMETRY)
    assert singular.flagged[0] and singular.count[0] == 3
    shared = solve_batch([floats(NON_SEPARATING_LEGS)], NON_SEPARATING_GEOMETRY)
    assert shared.count[0] == 4 and np.sum(np.abs(shared.alpha[0, :4]) < 1e-6) == 2


def test_threads_do_not_change_the_answer() -> None:
    rng = np.random.default_rng(3)
    legs = rng.uniform([1, 2, 2], [5, 8, 9], size=(3000, 3))
    one, two = solve_batch(legs, workers=1), solve_batch(legs, workers=2)
    assert np.array_equal(one.count, two.count)
    assert np.array_equal(np.nan_to_num(one.alpha), np.nan_to_num(two.alpha))


@pytest.mark.parametrize("legs", [[1, 2, 3], [[1, 2]], [[1, 2, -3]], [[1, 2, float("nan")]], [[0, 1, 1]]])
def test_invalid_legs_are_refused(legs) -> None:
    with pytest.raises(ValueError):
        solve_batch(legs)
