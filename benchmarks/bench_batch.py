"""Throughput of the exact-count batch solver (``python benchmarks/bench_batch.py``; also a table of ``make bench``).

For the paper's geometry, the six-mode one and a congruent one (platform =
base translated: ``S`` has a double root at ``t = 1`` for all legs, divided
out by the kernel), on the legs of ``N = 1e6``
random poses (:func:`random_pose_legs`), four routes run in interleaved
rounds (a rotating order, so that load on the shared machine hits each
alike), each reported as triples per second, min and median:

* ``count_batch, out=``: :func:`rpr3.numeric.batch.count_batch` writing into
  a reused buffer -- the kernel on 2 threads *and* the exact re-solve of every
  row it flags: exact counts for all rows (the target: >= 1e6 triples/s);
* ``count_batch, fresh``: the same returning a new array;
* ``solve_batch, out=``: :func:`rpr3.numeric.batch.solve_batch` into the
  reused arrays of an earlier result (528 MB at ``N = 1e6``): every posture
  as well, polished and checked, and the same exact counts;
* ``kernel alone``: the counting kernel without the re-solve (``exact=False``);
* ``numpy eigvals``: the peer, the textbook vectorised route -- the sextic's
  coefficients as one matrix product, then ``numpy.linalg.eigvals`` of the
  stacked companion matrices and a count of moduli within ``1e-6`` of one
  (uncertified; on the first ``N / 10`` rows, its rate scaled per triple).
  It does the same task as the kernel on the same cores: the rows split over
  ``workers`` processes (numpy's batched ``eigvals`` holds the interpreter
  lock, so threads would not help it; LAPACK's 6 x 6 eigensolver is serial), and for a
  congruent design the double root ``t0`` that every triple shares and that
  is no posture (:func:`rpr3.algebra.sextic.congruence_rotation`) divided out
  first, as the kernel divides it out.

The re-solved rows are counted, and every route's counts are checked against
``count_batch``'s (the peer's may differ where its tolerance guesses wrong:
the number of such rows is reported, not asserted).  The machine's load
average (1 minute) before and after each geometry's rounds is recorded.
"""
from __future__ import annotations

import os
import statistics
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from rpr3.algebra.sextic import LEG_MONOMIALS, congruence_rotation, sextic_tensor
from rpr3.core.designs import SIX_MODE_GEOMETRY, TRANSLATION_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
from rpr3.numeric import batch

GEOMETRIES = {"paper": PAPER_GEOMETRY, "six-mode": SIX_MODE_GEOMETRY, "congruent": TRANSLATION_GEOMETRY}
#: Interleaved rounds per route.
ROUNDS = 7
ROUTES = ("count_batch, out=", "count_batch, fresh", "solve_batch, out=", "kernel alone", "numpy eigvals")


def random_pose_legs(geometry: Geometry, n: int, rng: np.random.Generator) -> np.ndarray:
    """Legs of ``n`` random poses around the base (each triple has at least one real posture)."""
    base = np.array([complex(k) for k in geometry.base])
    plat = np.array([complex(k) for k in geometry.platform])
    size = np.abs(base - base.mean()).max() + np.abs(plat - plat.mean()).max()
    centre = base.mean() - (plat.mean() - plat[0])
    pos = centre + size * (rng.uniform(-1, 1, n) + 1j * rng.uniform(-1, 1, n))
    w = np.exp(1j * rng.uniform(-np.pi, np.pi, n))
    return np.abs(pos[:, None] + (plat - plat[0])[None, :] * w[:, None] - base[None, :])


def _numpy_counts(legs: np.ndarray, tensor: np.ndarray, t0: complex | None) -> np.ndarray:
    squares = legs**2
    monomials = np.stack([np.prod(squares ** np.array(e), axis=1) for e in LEG_MONOMIALS], axis=1)
    coeffs = monomials @ tensor  # t**0 .. t**6
    if t0 is not None:
        # S = (t - t0)**2 Q for every triple: the quartic Q by synthetic division, twice (highest first).
        for _ in range(2):
            high = coeffs[:, ::-1]
            quotient = np.empty_like(high[:, :-1])
            quotient[:, 0] = high[:, 0]
            for k in range(1, high.shape[1] - 1):
                quotient[:, k] = high[:, k] + t0 * quotient[:, k - 1]
            coeffs = quotient[:, ::-1]
    degree = coeffs.shape[1] - 1
    companion = np.zeros((len(legs), degree, degree), dtype=complex)
    companion[:, 1:, :-1] = np.eye(degree - 1)
    companion[:, :, -1] = -coeffs[:, :degree] / coeffs[:, degree:]
    roots = np.linalg.eigvals(companion)
    return np.sum(np.abs(np.abs(roots) - 1.0) < 1e-6, axis=1)


_POOLS: dict[int, ProcessPoolExecutor] = {}


def numpy_counts(legs: np.ndarray, geometry: Geometry, workers: int = 2) -> np.ndarray:
    """The peer: roots of the sextic by companion-matrix eigenvalues, ``| |z| - 1 | < 1e-6`` counted.

    On ``workers`` processes (started once, outside the timing), and with a
    congruent design's double root divided out (see the module's docstring).
    """
    tensor = sextic_tensor(geometry)
    rotation = congruence_rotation(geometry)
    t0 = None if rotation is None else complex(rotation)
    if workers == 1:
        return _numpy_counts(legs, tensor, t0)
    pool = _POOLS.get(workers) or _POOLS.setdefault(workers, ProcessPoolExecutor(workers))
    parts = np.array_split(legs, workers)
    return np.concatenate(list(pool.map(_numpy_counts, parts, [tensor] * workers, [t0] * workers)))


def measure(geometry: Geometry, n: int = 10**6, rounds: int = ROUNDS, workers: int = 2, seed: int = 0) -> dict:
    """Triples per second of each route (best and median of ``rounds`` interleaved rounds) and the checks."""
    legs = random_pose_legs(geometry, n, np.random.default_rng(seed))
    peer_rows = legs[: n // 10]
    buffer = np.empty(n, dtype=np.int64)
    solution = batch.solve_batch(legs, threads=workers, geometry=geometry)
    runs: dict[str, tuple[Callable[[], object], int]] = {
        "count_batch, out=": (lambda: batch.count_batch(legs, threads=workers, out=buffer, geometry=geometry), n),
        "count_batch, fresh": (lambda: batch.count_batch(legs, threads=workers, geometry=geometry), n),
        "solve_batch, out=": (lambda: batch.solve_batch(legs, threads=workers, out=solution, geometry=geometry), n),
        "kernel alone": (lambda: batch.count_batch_resolved(legs, threads=workers, exact=False, geometry=geometry), n),
        "numpy eigvals": (lambda: numpy_counts(peer_rows, geometry, workers), len(peer_rows)),
    }
    for run, _ in runs.values():
        run()  # warm-up: compiled code, caches, the per-geometry model
    samples: dict[str, list[float]] = {name: [] for name in runs}
    names = list(runs)
    load_before = os.getloadavg()[0]
    for r in range(rounds):
        for k in range(len(names)):
            name = names[(k + r) % len(names)]
            run = runs[name][0]
            start = time.perf_counter()
            run()
            samples[name].append(time.perf_counter() - start)
    load_after = os.getloadavg()[0]
    exact = batch.count_batch(legs, threads=workers, geometry=geometry)
    kernel, flagged = batch.count_batch_resolved(legs, threads=workers, exact=False, geometry=geometry)
    assert np.array_equal(buffer, exact) and np.array_equal(solution.count, exact)
    assert np.array_equal(kernel[~flagged], exact[~flagged])
    return {
        # The rates of the fastest round (the minimum time, as in the other tables of the bench) and of
        # the median one, shown in the table; the slowest round's is kept in results.json.
        "rates": {
            k: {
                "best": runs[k][1] / min(v),
                "median": runs[k][1] / statistics.median(v),
                "slowest": runs[k][1] / max(v),
                "n": len(v),
            }
            for k, v in samples.items()
        },
        "n": n,
        "resolved": int(flagged.sum()),
        "peer_disagrees": int(np.sum(numpy_counts(peer_rows, geometry, workers) != exact[: len(peer_rows)])),
        "peer_rows": len(peer_rows),
        "workers": workers,
        "load": [round(load_before, 2), round(load_after, 2)],
    }


def table(rounds: int = ROUNDS, n: int = 10**6) -> dict[str, dict]:
    """:func:`measure` for each of :data:`GEOMETRIES`."""
    return {name: measure(geometry, n=n, rounds=rounds) for name, geometry in GEOMETRIES.items()}


#: Column headings short enough for the book's column (the routes keep their names in the JSON).
_SHORT = {"count_batch, out=": "count, out=", "count_batch, fresh": "count, fresh", "solve_batch, out=": "solve, out="}


def markdown(result: dict[str, dict]) -> list[str]:
    """The table as Markdown lines (thousands of triples/s, ``best / median``; ratios of medians to the peer)."""
    out = [
        "| geometry | re-solved rows | " + " | ".join(_SHORT.get(k, k) for k in ROUTES)
        + " | count, out= / numpy | numpy wrong | load |",
        "|---" * (len(ROUTES) + 5) + "|",
    ]
    for name, r in result.items():
        rates = r["rates"]
        # thousands, so that the ten columns fit the book's column
        cells = [f"{rates[k]['best'] / 1e3:,.0f}k / {rates[k]['median'] / 1e3:,.0f}k" for k in ROUTES]
        speedup = rates["count_batch, out="]["median"] / rates["numpy eigvals"]["median"]
        out.append(
            f"| {name} | {r['resolved']} of {r['n']:,} | " + " | ".join(cells)
            + f" | {speedup:.3g} | {r['peer_disagrees']} of {r['peer_rows']:,} | {r['load'][0]} -> {r['load'][1]} |"
        )
    return out


def main() -> None:
    print(f"N = 1e6 random poses, 2 threads, {ROUNDS} interleaved rounds; triples/s, best / median round")
    print("\n".join(markdown(table())))


if __name__ == "__main__":
    main()
