"""Dask design sweeps (rpr3.numeric.sweep) equal the serial computation."""

import csv
import io

import pytest

from rpr3.core.designs import SIX_MODE_GEOMETRY
from rpr3.numeric.batch import count_batch
from rpr3.numeric.sweep import design_grid, run_sweep

KW = {"sa": 15, "sb_range": (12.0, 20.0), "sc_range": (12.0, 20.0), "n": 12}


@pytest.mark.slow
def test_two_worker_cluster_equals_serial():
    serial = run_sweep(SIX_MODE_GEOMETRY, (11, 15), (14, 18), 3, workers=0, **KW)
    parallel = run_sweep(SIX_MODE_GEOMETRY, (11, 15), (14, 18), 3, workers=2, progress=False, **KW)
    assert serial.to_csv() == parallel.to_csv()
    rows = list(csv.DictReader(io.StringIO(serial.to_csv())))
    assert len(rows) == 9 and {r["c_re"] for r in rows} == {"11", "13", "15"}


def test_the_centre_design_is_the_six_mode_design():
    # (13, 16) is the six-mode design's own c: its row must agree with a direct count
    res = run_sweep(SIX_MODE_GEOMETRY, (11, 15), (14, 18), 3, workers=0, **KW)
    row = next(r for r in res.rows if r["c_re"] == "13" and r["c_im"] == "16")
    import numpy as np

    B, C = np.meshgrid(np.linspace(12.0, 20.0, 12), np.linspace(12.0, 20.0, 12))
    counts = count_batch(
        np.column_stack([np.full(B.size, 15.0), B.ravel(), C.ravel()]), SIX_MODE_GEOMETRY
    )
    assert row["six_share"] == round(float(np.mean(counts == 6)), 12) and row["max_modes"] == int(
        counts.max()
    )
    assert len(design_grid((0, 1), (0, 1), 4)) == 16
