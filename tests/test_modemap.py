"""Assembly-mode maps: counts on a grid, and the figure."""
from __future__ import annotations

import numpy as np
import pytest

from rpr3.certify.counting import exact_count
from rpr3.core.designs import SIX_MODE_GEOMETRY, TRANSLATION_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY
from rpr3.numeric.batch import count_batch_resolved
from rpr3.numeric.limits import CONTINUUM
from rpr3.numeric.modemap import MAX_SAMPLES, assembly_mode_counts
from rpr3.plot.maps import assembly_mode_map


def grid_legs(sa: float, sb_range, sc_range, n: int) -> np.ndarray:
    sb, sc = np.meshgrid(np.linspace(*sb_range, n), np.linspace(*sc_range, n))
    return np.stack([np.full(n * n, sa), sb.ravel(), sc.ravel()], axis=1)


def test_counts_follow_the_meshgrid_layout_and_are_exact() -> None:
    modes = assembly_mode_counts(2.0, (3.0, 4.0), (2.0, 3.0), 5, geometry=PAPER_GEOMETRY)
    legs = grid_legs(2.0, (3, 4), (2, 3), 5)
    exact = [exact_count(list(row), geometry=PAPER_GEOMETRY) for row in legs]
    assert modes.counts.ravel().tolist() == exact
    assert int(modes.resolved.sum()) == int(count_batch_resolved(legs)[1].sum()) and not modes.continuum.any()


def test_six_mode_map_has_every_even_count() -> None:
    modes = assembly_mode_counts(15.0, (2.0, 32.0), (2.0, 32.0), 120, geometry=SIX_MODE_GEOMETRY)
    assert set(np.unique(modes.counts)) == {0, 2, 4, 6}
    _, resolved = count_batch_resolved(grid_legs(15.0, (2, 32), (2, 32), 120), geometry=SIX_MODE_GEOMETRY)
    assert int(modes.resolved.sum()) == int(resolved.sum())
    rows = np.flatnonzero(resolved.reshape(120, 120).ravel())[:20]      # the doubted samples: exact
    legs = grid_legs(15.0, (2, 32), (2, 32), 120)
    assert [modes.counts.ravel()[k] for k in rows] == [exact_count(list(legs[k]), geometry=SIX_MODE_GEOMETRY) for k in rows]


def test_continuum_on_the_map() -> None:
    modes = assembly_mode_counts(5.0, (5.0, 6.0), (5.0, 6.0), 3, geometry=TRANSLATION_GEOMETRY)
    assert modes.continuum.tolist() == [[True, False, False], [False] * 3, [False] * 3]
    assert modes.counts[0, 0] == CONTINUUM and modes.resolved.sum() >= 1
    fig = assembly_mode_map(5.0, (5.0, 6.0), (5.0, 6.0), 3, geometry=TRANSLATION_GEOMETRY)
    assert fig.axes[0].images[0].get_array()[0, 0] == CONTINUUM  # drawn, in its own colour
    assert next(t.get_text() for t in fig.axes[1].get_yticklabels()) == r"$\infty$"


def test_map_figure() -> None:
    fig = assembly_mode_map(15.0, (2.0, 32.0), (2.0, 32.0), 40, geometry=SIX_MODE_GEOMETRY)
    assert fig.axes[0].images[0].get_array().shape == (40, 40)


@pytest.mark.parametrize("args", [
    (0.0, (1, 2), (1, 2), 10), (1.0, (2, 1), (1, 2), 10), (1.0, (0, 2), (1, 2), 10),
    (1.0, (1, 2), (1, 2), 1), (1.0, (1, 2), (1, 2), MAX_SAMPLES + 1), (1.0, (1, 2), (1, float("inf")), 10),
    (1.0, (1, 2), (1, 2), 2.5),
])
def test_bad_arguments(args) -> None:
    with pytest.raises(ValueError):
        assembly_mode_counts(*args, geometry=PAPER_GEOMETRY)
