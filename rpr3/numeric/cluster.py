"""Chunks of a sweep on Dask: a local cluster of worker processes, or a running scheduler.

:func:`open_cluster` checks where the work is to run before any work starts
(an :class:`~rpr3.errors.InputError` for a bad worker count, a bad address or
a scheduler that does not answer) and returns a function that opens the
client as a context manager; :func:`run_chunks` submits one task a chunk and
hands each finished chunk's result on as it comes, and turns a lost cluster
into :class:`SweepAborted` (the chunks handed on before stay handed on).

**Local workers start from a fork server.**  Dask starts each worker
process by ``spawn`` unless told otherwise: a fresh interpreter that imports
numpy, numba, distributed and the compiled kernel again, every worker at the
same time on the same cores.  A local cluster made here starts its workers
(and the ones it restarts after a crash) by ``forkserver`` instead, where the
platform has it: one single-threaded server process imports those modules
once and forks every worker from itself, so a fork never copies a process
that runs other threads.  Where there is no fork server (Windows), workers
are spawned.  Dask's periodic housekeeping, which feeds a dashboard a local
cluster does not have, is made rare (:data:`QUIET`): the statistical
profiler alone interrupts a task a hundred times a second.

Examples
--------
A sweep opens the client, runs its chunks and hands each on as it finishes::

    with open_cluster(workers=2, preload=["rpr3.numeric.sweep"])() as client:
        run_chunks(compute_chunk, spec, range(spec.chunks), client, keep=store)

The place is checked before anything starts:

>>> open_cluster(workers=10**6)
Traceback (most recent call last):
...
rpr3.errors.InputError: --workers must be an integer from 0 to ...
"""

from __future__ import annotations

import contextlib
import importlib.util
import logging
import multiprocessing
import os
import time
from collections.abc import Callable, Iterator, Sequence
from multiprocessing import forkserver
from typing import Any

from ..errors import InputError, Rpr3Error

__all__ = ["QUIET", "SweepAborted", "open_cluster", "run_chunks"]


class SweepAborted(Rpr3Error):
    """The cluster failed (workers or scheduler lost); the chunks already written are kept."""


def open_cluster(
    workers: int = 0, scheduler: str | None = None, *, timeout: float = 10.0, preload: Sequence[str] = ()
) -> Callable[[], contextlib.AbstractContextManager[Any]]:
    """A function that opens a Dask client (and its local cluster) as a context manager, checked now.

    Parameters
    ----------
    workers : int
        Local worker processes (one thread each); ignored with ``scheduler``.
    scheduler : str, optional
        The address of a running Dask scheduler (``tcp://host:8786``); it is
        reached now, within ``timeout`` seconds.
    timeout : float
        Seconds to reach the scheduler.
    preload : sequence of str
        Modules the local fork server imports before it forks the workers
        (the ones every task needs).

    Raises
    ------
    InputError
        No dask.distributed, a worker count outside 1 .. the cores of this
        machine, a malformed address or a scheduler that does not answer.
    """
    if importlib.util.find_spec("distributed") is None:
        raise InputError(_NO_DASK)
    if scheduler is None:
        limit = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
        if type(workers) is not int or not 1 <= workers <= limit:
            raise InputError(
                f"--workers must be an integer from 0 to {limit} (the cores of this machine), got {workers!r:.40}"
            )

        # The fork server starts first: it imports while this process imports Dask and starts the scheduler.
        start_method = _start_method(preload)
        distributed = _import_distributed()

        @contextlib.contextmanager
        def local() -> Iterator[Any]:
            import dask

            # Read whenever a worker process starts, so set for the cluster's lifetime.
            with dask.config.set({**start_method, **QUIET}):
                cluster = distributed.LocalCluster(
                    n_workers=workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                    # the scheduler's HTTP server on a free port: the default one may be another cluster's
                    scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
                    silence_logs=logging.CRITICAL,
                )
                try:
                    with distributed.Client(cluster) as client:
                        yield client
                finally:
                    cluster.close()

        return local
    client = _connect(_import_distributed(), scheduler, timeout)

    @contextlib.contextmanager
    def remote() -> Iterator[Any]:
        with client:
            yield client

    return remote


#: The Dask settings of a local cluster, which make its periodic housekeeping rare.  Each callback
#: runs on an event loop that takes the interpreter lock from a worker's task (or, in this process,
#: from the scheduler), and a local cluster has no dashboard to show what they measure (Dask's
#: default intervals in parentheses): the statistical profiler (every 10 ms), the event-loop
#: watchdog (20 ms), the memory monitor (100 ms; a chunk's memory is small and flat), the system
#: monitor (500 ms), and work stealing (100 ms; the scheduler hands equal chunks to workers as
#: they free up).
QUIET: dict[str, Any] = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.worker.memory.monitor-interval": "2s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.scheduler.work-stealing": False,
}


_NO_DASK = "--workers and --scheduler need dask.distributed: pip install 'rpr3-gauss[sweep]' (or --workers 0)"


def _import_distributed() -> Any:
    try:
        import distributed
    except ImportError:
        raise InputError(_NO_DASK) from None
    return distributed


def _start_method(preload: Sequence[str]) -> dict[str, Any]:
    """Dask's settings for workers forked from a server that has imported ``preload`` (none without one).

    The server is started here, before this process imports Dask, so that the two import at once
    until the first worker is forked.  A server already running (an earlier cluster of this
    process) keeps what it imported; Dask's own choice of modules for the server, made when it
    forks the first worker, comes after the start and so changes nothing.
    """
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return {}
    multiprocessing.get_context("forkserver").set_forkserver_preload(["distributed", *preload])
    forkserver.ensure_running()
    return {"distributed.worker.multiprocessing-method": "forkserver"}


def _scheduler_error(address: str, timeout: float, err: BaseException) -> InputError:
    if isinstance(err, (ValueError, TypeError)):
        return InputError(f"--scheduler {address!r:.80}: not an address such as tcp://host:8786 ({err!s:.80})")
    return InputError(f"--scheduler {address!r:.80}: no scheduler answered within {timeout:g} s ({type(err).__name__})")


def _connect(distributed: Any, address: str, timeout: float) -> Any:
    """A client of the scheduler at ``address``, or :class:`InputError` within ``timeout`` seconds."""
    # The client logs a failed connection at length before raising: the one error line is ours.
    logger = logging.getLogger("distributed")
    level = logger.level
    logger.setLevel(logging.CRITICAL)
    try:
        return distributed.Client(address, timeout=timeout)
    except Exception as err:  # a bad address (ValueError, TypeError) or no answer (OSError, TimeoutError)
        raise _scheduler_error(address, timeout, err) from None
    finally:
        logger.setLevel(level)


class _UnfetchedResultNotice(logging.Filter):
    """Drops asyncio's report of a result fetch that :func:`run_chunks` stopped waiting for.

    Dask fetches a result in a task that ends in ``AllExit`` when the fetch is given up; asyncio
    reports such a task, when it is collected (as late as the interpreter's exit), with a traceback
    on standard error.  The chunk is computed again or the run ends in :class:`SweepAborted`, which
    says what happened in one line.
    """

    def filter(self, record: logging.LogRecord) -> bool:
        from distributed.client import AllExit

        return not (record.exc_info and isinstance(record.exc_info[1], AllExit))


def _drop_unfetched_result_notices() -> None:
    logger = logging.getLogger("asyncio")
    if not any(isinstance(f, _UnfetchedResultNotice) for f in logger.filters):
        logger.addFilter(_UnfetchedResultNotice())


def run_chunks(
    fn: Callable[[Any, int], Any],
    spec: Any,
    todo: Sequence[int],
    client: Any,
    *,
    keep: Callable[[int, Any], None],
    retries: int = 2,
    worker_timeout: float = 60.0,
) -> None:
    """``keep(k, fn(spec, k))`` for every chunk ``k`` of ``todo``, each a task on ``client``'s cluster.

    Parameters
    ----------
    fn : callable
        The task: ``fn(spec, chunk)``, importable by the workers.
    spec : object
        Its first argument (pickled to the workers).
    todo : sequence of int
        The chunks to compute.
    client : distributed.Client
        The client, as :func:`open_cluster`'s function opens it.
    keep : callable
        Called in this process with each chunk and its result, in the order they finish.
    retries : int
        Times a chunk whose worker died is tried again elsewhere.
    worker_timeout : float
        Seconds the cluster may have no worker before :class:`SweepAborted`.

    Raises
    ------
    SweepAborted
        When a chunk's workers died ``retries + 1`` times, the scheduler is
        lost, or no worker came back within ``worker_timeout`` seconds.
    """
    import distributed

    _drop_unfetched_result_notices()
    run = f"{os.getpid()}-{time.time_ns()}"  # task keys unique to this run on a shared scheduler
    futures = {client.submit(fn, spec, k, retries=retries, pure=False, key=f"rpr3-sweep-{run}-{k}"): k for k in todo}
    pending = set(futures)
    idle_since: float | None = None
    while pending:
        try:
            finished, pending = distributed.wait(pending, timeout=2, return_when="FIRST_COMPLETED")
        except distributed.TimeoutError:
            finished = set()
        except OSError as err:  # the connection closed (CommClosedError is one)
            raise SweepAborted(f"lost the scheduler ({type(err).__name__})") from None
        kept = False
        for future in finished:
            try:
                # A result still on a worker that has died since is computed again, and without a
                # worker never: so wait a little, and otherwise in the loop, where no worker is noticed.
                result = future.result(timeout=2)
            except distributed.TimeoutError:
                pending.add(future)
                continue
            except distributed.KilledWorker:
                raise SweepAborted(
                    f"chunk {futures[future]} was on {retries + 1} workers that died; the chunks written are kept"
                ) from None
            except (OSError, distributed.client.FutureCancelledError) as err:
                raise SweepAborted(f"lost the scheduler ({type(err).__name__})") from None
            keep(futures[future], result)
            kept = True
        if kept:
            idle_since = None
            continue
        try:
            alive = bool(client.nthreads())
        except OSError as err:
            raise SweepAborted(f"lost the scheduler ({type(err).__name__})") from None
        if alive:
            idle_since = None
        elif idle_since is None:
            idle_since = time.monotonic()
        elif time.monotonic() - idle_since > worker_timeout:
            raise SweepAborted(f"the cluster has had no worker for {worker_timeout:g} s")
