"""Benchmarks of rpr3 (``make bench``); not part of the tests.

Prints two tables of medians:

1. the reduced lex basis over Q(i) of the paper's two examples, a general
   geometry and the same with ten-digit legs: sympy's Buchberger
   (``method="sympy"``), the certified closed form (``method="fast"``, sympy
   objects included), and Singular's ``std`` through passagemath's
   libsingular when ``passagemath-singular`` is importable;
2. the numeric batch solver (:func:`rpr3.numeric.batch.solve_batch`) on the legs of
   random poses, for the paper's geometry and a six-mode one, at
   N = 1e4 and 1e5, and a 400 x 400 assembly-mode map.
"""
from __future__ import annotations

import os
import platform
import statistics
import sys
import time
from typing import Callable

import numba
import numpy as np
import sympy

from rpr3.numeric.batch import count_batch, solve_batch
from rpr3.exact.groebner import reduced_basis
from rpr3.core.designs import GENERAL_GEOMETRY, GENERAL_LEGS, SIX_MODE_GEOMETRY, TEN_DIGIT_LEGS
from rpr3.core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY, Geometry
from rpr3.core.ideal import PositionIdeal, position_ideal
from rpr3.numeric.modemap import assembly_mode_counts

CASES = {
    "paper example 1": (PAPER_EXAMPLES["example1"], PAPER_GEOMETRY),
    "paper example 2": (PAPER_EXAMPLES["example2"], PAPER_GEOMETRY),
    "general geometry": (GENERAL_LEGS, GENERAL_GEOMETRY),
    "10-digit legs": (TEN_DIGIT_LEGS, GENERAL_GEOMETRY),
}


def median_seconds(run: Callable[[], object], repeat: int) -> float:
    run()                                           # warm caches (and the JIT)
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def singular_std() -> Callable[[PositionIdeal], Callable[[], object]] | None:
    """A factory of timed Singular ``std`` runs, or ``None`` without passagemath-singular."""
    try:
        from sage.all__sagemath_singular import QQ, PolynomialRing, QuadraticField
    except ImportError:
        return None
    K = QuadraticField(-1, "I")
    R = PolynomialRing(K, 8, "x", order="lex")

    def to_sage(poly: sympy.Poly):
        out = R.zero()
        for exps, c in poly.terms():
            re, im = (sympy.Rational(v) for v in c.as_real_imag())
            out += (K(QQ((int(re.p), int(re.q)))) + K(QQ((int(im.p), int(im.q)))) * K.gen()) * R.monomial(*exps)
        return out

    def factory(ideal: PositionIdeal) -> Callable[[], object]:
        gens = [to_sage(p) for p in ideal.generators]
        # A fresh ideal each run: Sage caches a Groebner basis on the ideal object.
        return lambda: R.ideal(gens).groebner_basis(algorithm="libsingular:std")

    return factory


def exact_table() -> None:
    singular = singular_std()
    print("Reduced lex Groebner basis over Q(i), median wall time per basis (ms)")
    if singular is None:
        print("  (passagemath-singular is not importable here: the Singular column is skipped)")
    head = f"  {'case':18s} {'sympy':>9s} {'fast':>9s} {'sympy/fast':>11s}"
    if singular:
        head += f" {'Singular':>9s} {'fast/Singular':>14s}"
    print(head)
    for name, (legs, geometry) in CASES.items():
        ideal = position_ideal(legs, geometry)
        assert reduced_basis(ideal, method="fast") == reduced_basis(ideal, method="sympy")
        t_sympy = median_seconds(lambda: reduced_basis(ideal, method="sympy"), 7)
        t_fast = median_seconds(lambda: reduced_basis(ideal, method="fast"), 201)
        line = f"  {name:18s} {t_sympy * 1e3:9.2f} {t_fast * 1e3:9.3f} {t_sympy / t_fast:11.0f}"
        if singular:
            t_sing = median_seconds(singular(ideal), 51)
            line += f" {t_sing * 1e3:9.3f} {t_fast / t_sing:14.2f}"
        print(line)


def random_pose_legs(geometry: Geometry, n: int, rng: np.random.Generator) -> np.ndarray:
    """Legs of ``n`` random poses around the base (each triple has at least one real posture)."""
    base = np.array([complex(k) for k in geometry.base])
    plat = np.array([complex(k) for k in geometry.platform])
    size = np.abs(base - base.mean()).max() + np.abs(plat - plat.mean()).max()
    centre = base.mean() - (plat.mean() - plat[0])
    pos = centre + size * (rng.uniform(-1, 1, n) + 1j * rng.uniform(-1, 1, n))
    w = np.exp(1j * rng.uniform(-np.pi, np.pi, n))
    return np.abs(pos[:, None] + (plat - plat[0])[None, :] * w[:, None] - base[None, :])


def batch_table() -> None:
    rng = np.random.default_rng(0)
    print("Numeric batch solver, legs of random poses (median of 5 runs)")
    print(f"  {'geometry':10s} {'N':>7s} {'triples/s':>12s} {'count only/s':>13s} {'max residual':>13s}"
          f" {'postures':>9s} {'flagged':>8s}")
    for gname, geometry in (("paper", PAPER_GEOMETRY), ("six-mode", SIX_MODE_GEOMETRY)):
        for n in (10_000, 100_000):
            legs = random_pose_legs(geometry, n, rng)
            t = median_seconds(lambda: solve_batch(legs, geometry), 5)
            tc = median_seconds(lambda: count_batch(legs, geometry), 5)
            sol = solve_batch(legs, geometry)
            print(f"  {gname:10s} {n:7d} {n / t:12,.0f} {n / tc:13,.0f} {np.nanmax(sol.residual):13.1e}"
                  f" {sol.count.mean():9.2f} {int(sol.flagged.sum()):8d}")
    print("Assembly-mode map, 400 x 400 (s_b, s_c) samples (median of 5 runs)")
    for gname, geometry, sa, rng_ in (("paper", PAPER_GEOMETRY, 2.0, (0.5, 12.0)),
                                      ("six-mode", SIX_MODE_GEOMETRY, 15.0, (2.0, 32.0))):
        t = median_seconds(lambda: assembly_mode_counts(geometry, sa, rng_, rng_, 400), 5)
        print(f"  {gname:10s} {t * 1e3:8.1f} ms")


def main() -> None:
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.processor() or 'cpu'}; "
          f"Python {sys.version.split()[0]}, sympy {sympy.__version__}, numpy {np.__version__}, "
          f"numba {numba.__version__} ({numba.get_num_threads()} threads)")
    exact_table()
    print()
    batch_table()


if __name__ == "__main__":
    main()
