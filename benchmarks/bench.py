"""Benchmarks of rpr3 (``make bench``); not part of the tests.

One table, rows = cases, columns = routes to the exact reduced lex basis of
the position ideal over Q(i) (see ``benchmarks/routes.py``), each cell the
min and median wall time per basis over interleaved rounds (route A, B, C,
..., then again, so that load on the shared machine hits every route alike);
then the end-to-end ``rpr3.solve`` against sympy's lex ``groebner`` on the
same ideal, the whole ``python -m rpr3 solve --json`` process against
``python -c "import numpy, flint"``, and the exact-count batch throughput
against numpy's batched eigenvalues (``benchmarks/bench_batch.py``).  Every route's basis is checked equal to
every other's, row by row, after :func:`routes.normal_form`.

Printed as Markdown and written to ``benchmarks/results.md`` and
``benchmarks/results.json``.  The Singular column needs a Python with
``passagemath-singular`` (``--singular-python``; ``make bench`` makes
``.bench-venv`` for it) and is skipped, with a note, without one.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import random
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from fractions import Fraction
from pathlib import Path
from typing import Any

import bench_batch
import flint
import mpmath
import routes
import sympy
import sympy.external.gmpy

from rpr3.algebra.shape import shape_basis_of
from rpr3.core.designs import GENERAL_GEOMETRY, GENERAL_LEGS, TEN_DIGIT_LEGS
from rpr3.core.geometry import GSR_GEOMETRY, PAPER_EXAMPLES, PAPER_GEOMETRY, Geometry, parse_legs
from rpr3.core.ideal import VARIABLES, position_ideal

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def digit_legs(n: int) -> tuple[Fraction, Fraction, Fraction]:
    """``1.234567891234...``, ``e``, ``pi`` cut to ``n`` significant digits (``n = 10``: TEN_DIGIT_LEGS)."""
    mpmath.mp.dps = n + 20
    scale = 10 ** (n - 1)
    return (Fraction(int(("1234567891" * (n // 10 + 1))[:n]), scale),
            Fraction(int(mpmath.floor(mpmath.e * scale)), scale),
            Fraction(int(mpmath.floor(mpmath.pi * scale)), scale))


def random_legs(digits: int, seed: int) -> tuple[Fraction, Fraction, Fraction]:
    """Three quotients of random ``digits``-digit integers (so in ``(0.1, 10)``), seeded."""
    rng = random.Random(seed)
    lo, hi = 10 ** (digits - 1), 10 ** digits - 1
    return tuple(Fraction(rng.randint(lo, hi), rng.randint(lo, hi)) for _ in range(3))  # type: ignore[return-value]


assert digit_legs(10) == parse_legs(TEN_DIGIT_LEGS)

CASES: dict[str, tuple[Any, Geometry]] = {
    "paper example 1": (PAPER_EXAMPLES["example1"], PAPER_GEOMETRY),
    "paper example 2": (PAPER_EXAMPLES["example2"], PAPER_GEOMETRY),
    "general geometry": (GENERAL_LEGS, GENERAL_GEOMETRY),
    "six-mode GSR": (("14.98", "15.38", "12"), GSR_GEOMETRY),
    "10-digit legs": (TEN_DIGIT_LEGS, GENERAL_GEOMETRY),
    "40-digit legs": (digit_legs(40), GENERAL_GEOMETRY),
    "100-digit legs": (digit_legs(100), GENERAL_GEOMETRY),
    "random 100-digit rationals": (random_legs(100, seed=0), GENERAL_GEOMETRY),
}


# -- timing ----------------------------------------------------------------------
class Timed:
    """One route on one case: ``run(inner)`` returns seconds per call over ``inner`` calls."""

    def __init__(self, name: str, run: Callable[[int], float], target: float) -> None:
        self.name, self.run, self.samples = name, run, []
        first = run(1)                              # warms caches; calibrates the batch
        self.inner = max(1, int(target / max(first, 1e-7)))
        self.slow = first > 5.0


def local(fn: Callable[[], object]) -> Callable[[int], float]:
    def run(inner: int) -> float:
        start = time.perf_counter()
        for _ in range(inner):
            fn()
        return (time.perf_counter() - start) / inner
    return run


def interleave(timed: list[Timed], rounds: int) -> None:
    """``rounds`` rounds; in each, every route runs one batch, in a rotating order."""
    for r in range(rounds):
        for k in range(len(timed)):
            entry = timed[(k + r) % len(timed)]
            if entry.slow and len(entry.samples) >= 2:
                continue                            # a route taking seconds: two timed runs
            entry.samples.append(entry.run(entry.inner))


def stats(samples: list[float]) -> dict[str, float]:
    return {"min": min(samples), "median": statistics.median(samples), "n": len(samples)}


# -- Singular, in its own process ------------------------------------------------------
class Singular:
    """The ``singular_worker.py`` process, or ``None``-like when it cannot start."""

    def __init__(self, python: str | None) -> None:
        self.proc, self.version, self.note = None, None, None
        if not python or not Path(python).exists():
            self.note = f"no Python with passagemath-singular ({python or 'none given'}): Singular column skipped"
            return
        self.proc = subprocess.Popen([python, str(HERE / "singular_worker.py")], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            self.version = self.ask({"op": "version"})
        except (BrokenPipeError, json.JSONDecodeError):
            self.note = f"{python} cannot import passagemath-singular: Singular column skipped"
            self.proc = None

    def ask(self, msg: dict) -> Any:
        assert self.proc is not None and self.proc.stdin and self.proc.stdout
        self.proc.stdin.write(json.dumps(msg) + "\n")
        self.proc.stdin.flush()
        return json.loads(self.proc.stdout.readline())

    def route(self, name: str, ideal: Any) -> tuple[Callable[[int], float], routes.Normal]:
        gens = [[[list(e), c] for e, c in g.items()] for g in routes.adjoined_generators(ideal)]
        self.ask({"op": "load", "name": name, "gens": gens})
        basis = self.ask({"op": "basis", "name": name})
        normal = routes.from_adjoined_i({tuple(e): Fraction(n, d) for e, (n, d) in p} for p in basis)
        return (lambda inner: self.ask({"op": "time", "name": name, "inner": inner})), normal


# -- the three tables ------------------------------------------------------------------
def basis_table(singular: Singular, cases: list[str], rounds: int, target: float) -> list[dict]:
    rows = []
    for case in cases:
        legs, geometry = CASES[case]
        parsed = parse_legs(legs)
        ideal = position_ideal(parsed, geometry)
        exprs = ideal.exprs()
        vec = routes.flint_setup(ideal)
        shape = shape_basis_of(parsed, geometry)
        normals = {
            "rpr3": routes.rpr3_normal(shape),
            "rpr3 -> sympy": routes.sympy_normal(shape.groebner()),
            "flint": routes.flint_normal(routes.flint_basis(vec)),
        }
        timed = [
            Timed("rpr3", local(lambda parsed=parsed, geometry=geometry: shape_basis_of(parsed, geometry)), target),
            Timed("rpr3 -> sympy", local(shape.groebner), target),
            Timed("sympy", local(lambda exprs=exprs: sympy.groebner(exprs, *VARIABLES, order="lex", domain=sympy.QQ_I)),
                  target),
            Timed("flint", local(lambda vec=vec: routes.flint_basis(vec)), target),
        ]
        normals["sympy"] = routes.sympy_normal(sympy.groebner(exprs, *VARIABLES, order="lex", domain=sympy.QQ_I))
        if singular.proc:
            run, normals["Singular"] = singular.route(case, ideal)
            timed.append(Timed("Singular", run, target))
        interleave(timed, rounds)
        reference = normals["rpr3"]
        rows.append({"case": case, "legs": [str(v) for v in parsed],
                     "equal": all(n == reference for n in normals.values()),
                     "routes": {e.name: stats(e.samples) for e in timed}})
        print(f"  {case}: " + ", ".join(f"{k} {ms(v)}" for k, v in rows[-1]["routes"].items()),
              file=sys.stderr, flush=True)
    return rows


def solve_table(rounds: int, target: float) -> list[dict]:
    import rpr3

    rows = []
    for case in ("paper example 1", "six-mode GSR"):
        legs, geometry = CASES[case]
        ideal = position_ideal(legs, geometry)
        exprs = ideal.exprs()
        timed = [Timed("rpr3.solve", local(lambda legs=legs, geometry=geometry: rpr3.solve(legs, geometry)), target),
                 Timed("sympy groebner", local(lambda exprs=exprs: sympy.groebner(exprs, *VARIABLES, order="lex",
                                                                                  domain=sympy.QQ_I)), target)]
        interleave(timed, rounds)
        rows.append({"case": case, "routes": {e.name: stats(e.samples) for e in timed}})
    return rows


def cli_table(rounds: int) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    commands = {
        "python -m rpr3 solve --legs 2 7/2 5/2 --json": [sys.executable, "-m", "rpr3", "solve", "--legs", "2", "7/2",
                                                          "5/2", "--json"],
        'python -c "import numpy, flint"': [sys.executable, "-c", "import numpy, flint"],
    }
    samples: dict[str, list[float]] = {k: [] for k in commands}
    for r in range(rounds + 1):
        for name, cmd in commands.items():
            start = time.perf_counter()
            subprocess.run(cmd, env=env, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
            if r:                                   # round 0 warms the file cache
                samples[name].append(time.perf_counter() - start)
    return {k: stats(v) for k, v in samples.items()}


# -- report ------------------------------------------------------------------------------
def machine(singular: Singular) -> dict[str, str]:
    model = "unknown"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    return {"cpu": model, "cores": str(os.cpu_count()), "python": sys.version.split()[0],
            "python-flint": flint.__version__,
            "sympy": f"{sympy.__version__} (ground types {sympy.external.gmpy.GROUND_TYPES})",
            "Singular": singular.version or "not measured", "platform": platform.platform()}


def ms(s: dict[str, float] | None) -> str:
    return "—" if s is None else f"{s['min'] * 1e3:.3g} / {s['median'] * 1e3:.3g}"


def ratio(a: dict[str, float] | None, b: dict[str, float] | None) -> str:
    return "—" if a is None or b is None else f"{a['median'] / b['median']:.3g}"


def captioned(caption: str, table: list[str]) -> list[str]:
    """A Markdown table as a MyST ``{table}`` with its caption (the book numbers it)."""
    return ["```{table} " + caption, *table, "```"]


def markdown(result: dict) -> str:
    out = ["# rpr3 benchmarks", "", "Machine: " + ", ".join(f"{k} {v}" for k, v in result["machine"].items()), ""]
    out += ["## Reduced lex basis over Q(i)", "",
            "Wall time per basis in ms, `min / median` over interleaved rounds; ratios of medians.",
            "`rpr3`: `shape_basis_of` (GaussPoly basis); `rpr3 -> sympy`: `ShapeBasis.groebner()`, "
            "the conversion alone; `flint`: `fmpz_mpoly_vec.buchberger_naive().autoreduction()` with "
            "`I` adjoined; `Singular`: `std` (redSB, redTail) in `ring (0),(vars, I),lp`.", ""]
    if result["notes"]:
        out += [f"Note: {n}" for n in result["notes"]] + [""]
    cols = ["rpr3", "rpr3 -> sympy", "sympy", "flint", "Singular"]
    table = ["| case | " + " | ".join(cols) + " | rpr3/flint | rpr3/Singular | rpr3/sympy | equal |",
             "|---" * (len(cols) + 5) + "|"]
    for row in result["basis"]:
        r = row["routes"]
        cells = [ms(r.get(c)) for c in cols]
        cells += [ratio(r["rpr3"], r.get("flint")), ratio(r["rpr3"], r.get("Singular")),
                  ratio(r["rpr3"], r.get("sympy")), "yes" if row["equal"] else "**NO**"]
        table.append(f"| {row['case']} | " + " | ".join(cells) + " |")
    out += captioned("The reduced lex basis by each route, ms per basis", table)
    out += ["", "## End to end: `rpr3.solve` against sympy's lex `groebner` on the same ideal "
            "(ms; a ratio below one means `rpr3` is faster)", ""]
    table = ["| case | rpr3.solve | sympy groebner | ratio |", "|---|---|---|---|"]
    for row in result["solve"]:
        a, b = row["routes"]["rpr3.solve"], row["routes"]["sympy groebner"]
        table.append(f"| {row['case']} | {ms(a)} | {ms(b)} | {ratio(a, b)} |")
    out += captioned("rpr3.solve and sympy's groebner, ms per problem", table)
    out += ["", "## A whole command from start to finish, ms: `rpr3 solve` against importing the libraries "
            "it needs", ""]
    table = ["| command | min / median |", "|---|---|"]
    cli = result["cli"]
    for name, s in cli.items():
        table.append(f"| `{name}` | {ms(s)} |")
    out += captioned("A whole rpr3 solve process and the imports alone, ms", table)
    a, b = cli.values()
    out += ["", f"Ratio of medians: {ratio(a, b)}", ""]
    out += ["## Batch: exact counts of a million leg triples on 2 threads, in triples per second", "",
            "Triples per second, `best / median`: the rates of the fastest round (the minimum time, as in "
            f"the tables above) and of the median one, over {bench_batch.ROUNDS} interleaved rounds "
            "(`benchmarks/bench_batch.py`): "
            "`count_batch` is the kernel plus the exact re-solve of every row it flags; the peer is "
            "`numpy.linalg.eigvals` on the stacked companion matrices of the sextic (uncertified, "
            "`| |z| - 1 | < 1e-6`; on 1e5 of the rows), and `numpy wrong` counts its rows whose count "
            "differs from the exact one.", ""]
    out += captioned("Exact counts per second, by geometry, against numpy's eigenvalues",
                     bench_batch.markdown(result["batch"])) + [""]
    return "\n".join(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--singular-python", default=os.environ.get("RPR3_SINGULAR_PYTHON"),
                        help="a Python with passagemath-singular (default $RPR3_SINGULAR_PYTHON)")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--target", type=float, default=0.02, help="seconds per timed batch")
    parser.add_argument("--only", nargs="*", choices=list(CASES), help="basis rows to run (default all)")
    args = parser.parse_args()
    singular = Singular(args.singular_python)
    result: dict[str, Any] = {"machine": machine(singular), "notes": [n for n in [singular.note] if n]}
    result["basis"] = basis_table(singular, args.only or list(CASES), args.rounds, args.target)
    result["solve"] = solve_table(args.rounds, args.target)
    result["cli"] = cli_table(args.rounds)
    result["batch"] = bench_batch.table()
    text = markdown(result)
    print(text)
    (HERE / "results.md").write_text(text)
    (HERE / "results.json").write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
