"""rpr3.numeric.cluster: local workers forked from a server holding the kernel, no profiler, chunks handed on."""
from __future__ import annotations

import multiprocessing
import sys

import pytest

from rpr3.errors import InputError
from rpr3.numeric.cluster import open_cluster, run_chunks

pytest.importorskip("distributed")


def _worker_state(preload: str, chunk: int) -> dict:
    """What a task sees in its worker (this module imports no part of rpr3 but the cluster)."""
    import dask

    return {"chunk": chunk, "preloaded": preload in sys.modules,
            "profiler": dask.config.get("distributed.worker.profile.enabled")}


@pytest.mark.skipif("forkserver" not in multiprocessing.get_all_start_methods(), reason="no fork server here")
def test_workers_start_with_the_preloaded_modules_and_no_profiler():
    module = "rpr3.numeric.kernel"  # imported by no module of this test, so only the server can have loaded it
    kept: list[dict] = []
    with open_cluster(workers=2, preload=[module])() as client:
        run_chunks(_worker_state, module, [4, 1, 3], client, keep=lambda k, state: kept.append((k, state)))
    assert sorted(k for k, _ in kept) == [1, 3, 4]
    assert all(state["chunk"] == k and state["preloaded"] and state["profiler"] is False for k, state in kept)


@pytest.mark.parametrize("workers", [-1, 0, 10**6, 1.5, "2"])
def test_a_worker_count_outside_the_cores_is_refused_before_any_start(workers):
    with pytest.raises(InputError, match="--workers must be an integer"):
        open_cluster(workers=workers)
