"""Assembly-mode maps: counts on a grid, and the figure."""
from __future__ import annotations

import numpy as np
import pytest

from rpr3.numeric.batch import count_batch
from rpr3.core.designs import SIX_MODE_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY
from rpr3.numeric.modemap import MAX_SAMPLES, assembly_mode_counts, assembly_mode_map


def test_counts_follow_the_meshgrid_layout() -> None:
    counts = assembly_mode_counts(PAPER_GEOMETRY, 2.0, (3.0, 4.0), (2.0, 3.0), 5)
    sb, sc = np.meshgrid(np.linspace(3, 4, 5), np.linspace(2, 3, 5))
    legs = np.stack([np.full(25, 2.0), sb.ravel(), sc.ravel()], axis=1)
    assert np.array_equal(counts, count_batch(legs).reshape(5, 5))


def test_six_mode_map_has_every_even_count() -> None:
    counts = assembly_mode_counts(SIX_MODE_GEOMETRY, 15.0, (2.0, 32.0), (2.0, 32.0), 120)
    assert set(np.unique(counts)) == {0, 2, 4, 6}


def test_map_figure() -> None:
    fig = assembly_mode_map(SIX_MODE_GEOMETRY, 15.0, (2.0, 32.0), (2.0, 32.0), 40)
    assert fig.axes[0].images[0].get_array().shape == (40, 40)


@pytest.mark.parametrize("args", [
    (0.0, (1, 2), (1, 2), 10), (1.0, (2, 1), (1, 2), 10), (1.0, (0, 2), (1, 2), 10),
    (1.0, (1, 2), (1, 2), 1), (1.0, (1, 2), (1, 2), MAX_SAMPLES + 1), (1.0, (1, 2), (1, float("inf")), 10),
    (1.0, (1, 2), (1, 2), 2.5),
])
def test_bad_arguments(args) -> None:
    with pytest.raises(ValueError):
        assembly_mode_counts(PAPER_GEOMETRY, *args)
