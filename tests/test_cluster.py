"""rpr3.numeric.cluster: local workers forked from a server holding the kernel, quiet housekeeping, chunks handed on."""
from __future__ import annotations

import multiprocessing
import sys

import pytest

from rpr3.errors import InputError
from rpr3.numeric.cluster import QUIET, open_cluster, run_chunks

pytest.importorskip("distributed")


def _worker_state(preload: str, chunk: int) -> dict:
    """What a task sees in its worker (this module imports no part of rpr3 but the cluster)."""
    import dask

    return {"chunk": chunk, "preloaded": preload in sys.modules, "config": {key: dask.config.get(key) for key in QUIET}}


@pytest.mark.skipif("forkserver" not in multiprocessing.get_all_start_methods(), reason="no fork server here")
def test_workers_start_with_the_preloaded_modules_and_quiet_housekeeping():
    module = "rpr3.numeric.kernel"  # imported by no module of this test, so only the server can have loaded it
    kept: list[dict] = []
    with open_cluster(workers=2, preload=[module])() as client:
        run_chunks(_worker_state, module, [4, 1, 3], client, keep=lambda k, state: kept.append((k, state)))
    assert sorted(k for k, _ in kept) == [1, 3, 4]
    # Dask's defaults differ from every QUIET value, so each one seen in a worker came through the cluster
    assert all(state["chunk"] == k and state["preloaded"] and state["config"] == QUIET for k, state in kept)


@pytest.mark.parametrize("workers", [-1, 0, 10**6, 1.5, "2"])
def test_a_worker_count_outside_the_cores_is_refused_before_any_start(workers):
    with pytest.raises(InputError, match="--workers must be an integer"):
        open_cluster(workers=workers)
