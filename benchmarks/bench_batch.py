"""Throughput of the exact-count batch solver at N = 1e6 (``python benchmarks/bench_batch.py``); not a test.

For the paper's geometry and the six-mode one, on the legs of random poses
(:func:`random_pose_legs`), prints how many rows the kernel flags and
the exact re-solve of them takes, the kernel's min and median triples per
second with a fresh output array and with a reused ``out=`` buffer, and the
resulting throughput of :func:`rpr3.numeric.batch.count_batch` (median),
with today's re-solve and with the planned 0.1 ms per row.
"""
from __future__ import annotations

import statistics
import time

import numba
import numpy as np

from rpr3.core.designs import SIX_MODE_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
from rpr3.numeric import batch



def random_pose_legs(geometry: Geometry, n: int, rng: np.random.Generator) -> np.ndarray:
    """Legs of ``n`` random poses around the base (each triple has at least one real posture)."""
    base = np.array([complex(k) for k in geometry.base])
    plat = np.array([complex(k) for k in geometry.platform])
    size = np.abs(base - base.mean()).max() + np.abs(plat - plat.mean()).max()
    centre = base.mean() - (plat.mean() - plat[0])
    pos = centre + size * (rng.uniform(-1, 1, n) + 1j * rng.uniform(-1, 1, n))
    w = np.exp(1j * rng.uniform(-np.pi, np.pi, n))
    return np.abs(pos[:, None] + (plat - plat[0])[None, :] * w[:, None] - base[None, :])

def timings(run, rounds: int) -> tuple[float, float]:
    """``(min, median)`` seconds of ``run()`` over ``rounds`` rounds, after one warm-up."""
    run()
    times = []
    for _ in range(rounds):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times), statistics.median(times)


def measure(geometry: Geometry, n: int = 10**6, rounds: int = 5, workers: int = 2, seed: int = 0,
            sample: int = 20) -> dict[str, float]:
    """Throughput of ``count_batch`` on ``n`` random pose legs, split into kernel and exact re-solve.

    The kernel alone (``exact=False``) is timed, min and median of ``rounds``,
    with fresh output arrays and with a reused ``out=`` buffer; the exact
    re-solve is timed on ``sample`` of the flagged rows and scaled to all of
    them.  ``total_*`` is ``n`` over the median kernel time plus that
    re-solve time: what ``count_batch`` on all ``n`` rows takes.
    """
    legs = random_pose_legs(geometry, n, np.random.default_rng(seed))
    buffer = np.empty(n, dtype=np.int64)
    kernel = lambda out=None: batch.count_batch_resolved(legs, geometry, workers=workers, out=out, exact=False)
    fresh = timings(kernel, rounds)
    reused = timings(lambda: kernel(buffer), rounds)
    _, flagged = kernel()
    some = np.flatnonzero(flagged)[:sample]
    start = time.perf_counter()
    batch.resolve_flagged(legs[some], buffer[:len(some)].copy(), np.ones(len(some), dtype=bool), geometry)
    per_row = (time.perf_counter() - start) / max(len(some), 1)
    resolve = per_row * int(flagged.sum())
    result = {"resolved": int(flagged.sum()), "resolve_row_ms": 1e3 * per_row, "resolve_s": resolve}
    for name, (t_min, t_median) in (("fresh", fresh), ("out", reused)):
        result[f"{name}_kernel_min"] = n / t_min
        result[f"{name}_kernel_median"] = n / t_median
        result[f"{name}_total_median"] = n / (t_median + resolve)
        result[f"{name}_total_fast"] = n / (t_median + 1e-4 * int(flagged.sum()))
    return result


def main() -> None:
    print(f"numba threads available: {numba.config.NUMBA_NUM_THREADS}; 2 used; N = 1e6, 5 rounds; triples/s")
    print(f"  {'geometry':9s} {'re-solved':>9s} {'ms/row':>7s} {'re-solve s':>10s} {'kernel min':>11s} {'kernel med':>11s}"
          f" {'out= min':>11s} {'out= med':>11s} {'total med':>11s} {'out= total':>11s} {'@0.1ms/row':>11s}")
    for name, geometry in (("paper", PAPER_GEOMETRY), ("six-mode", SIX_MODE_GEOMETRY)):
        r = measure(geometry)
        print(f"  {name:9s} {r['resolved']:9d} {r['resolve_row_ms']:7.1f} {r['resolve_s']:10.3f} {r['fresh_kernel_min']:11,.0f}"
              f" {r['fresh_kernel_median']:11,.0f} {r['out_kernel_min']:11,.0f} {r['out_kernel_median']:11,.0f}"
              f" {r['fresh_total_median']:11,.0f} {r['out_total_median']:11,.0f} {r['out_total_fast']:11,.0f}")


if __name__ == "__main__":
    main()
