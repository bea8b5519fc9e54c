"""Benchmarks of rpr3 (``make bench``); not part of the tests.

One table, rows = cases, columns = routes to the exact reduced lex basis of
the position ideal over Q(i) (see ``benchmarks/routes.py``), each cell the
min and median wall time per basis over interleaved rounds (route A, B, C,
..., then again, so that load on the shared machine hits every route alike);
then the end-to-end ``rpr3.solve`` against a sympy pipeline that does the same
task (lex ``groebner``, the eliminant's roots, the postures from the shape
basis), the exact count (``count_real_postures``, ``exact_count``) against
sympy's basis and Sturm count, the whole ``python -m rpr3 solve`` and
``count`` processes against ``python -c "import numpy, flint"``, the first
batch call of a fresh process with no compiled cache and with the one a wheel
ships, and the exact-count batch throughput against numpy's batched
eigenvalues on the same cores (``benchmarks/bench_batch.py``).  Every route's
basis is checked equal to every other's, row by row, after
:func:`routes.normal_form`, and every table records the machine's load average
(1 minute) before and after its rounds: the machine is shared.

Printed as Markdown and written to ``benchmarks/results.md`` and
``benchmarks/results.json``.  The Singular column needs a Python with
``passagemath-singular`` (``--singular-python``; ``make bench`` makes
``.bench-venv`` for it) and is skipped, with a note, without one; it works
over Q(i) itself (a polynomial ring over the number field, Singular's
``ring (0,I),(...),lp; minpoly = I^2+1``), not with ``I`` as a ninth variable.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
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
        gens = [[[list(e), [str(re), str(im)]] for e, (re, im) in g.items()] for g in routes.gaussian_generators(ideal)]
        self.ask({"op": "load", "name": name, "gens": gens})
        basis = self.ask({"op": "basis", "name": name})
        normal = routes.normal_form(
            {tuple(e): (Fraction(re), Fraction(im)) for e, (re, im) in p} for p in basis
        )
        return (lambda inner: self.ask({"op": "time", "name": name, "inner": inner})), normal


# -- the three tables ------------------------------------------------------------------
def basis_table(singular: Singular, cases: list[str], rounds: int, target: float) -> list[dict]:
    rows = []
    for case in cases:
        legs, geometry = CASES[case]
        parsed = parse_legs(legs)
        ideal = position_ideal(parsed, geometry=geometry)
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
        load = os.getloadavg()[0]
        interleave(timed, rounds)
        reference = normals["rpr3"]
        rows.append({"case": case, "legs": [str(v) for v in parsed],
                     "equal": all(n == reference for n in normals.values()),
                     "routes": {e.name: stats(e.samples) for e in timed},
                     "load": [round(load, 2), round(os.getloadavg()[0], 2)]})
        print(f"  {case}: " + ", ".join(f"{k} {ms(v)}" for k, v in rows[-1]["routes"].items()),
              file=sys.stderr, flush=True)
    return rows


def sympy_postures(exprs: list[Any]) -> list[tuple[complex, ...]]:
    """The peer of ``rpr3.solve``, the same task in sympy: lex basis, eliminant roots, postures.

    sympy's lex ``groebner``; the roots of the eliminant (``nroots``, 15
    digits); those within ``1e-9`` of the unit circle (a tolerance, not a
    proof); every coordinate of their points from the shape basis ``x - h_x(t)``.
    """
    basis = sympy.groebner(exprs, *VARIABLES, order="lex", domain=sympy.QQ_I)
    t = VARIABLES[-1]
    polys = basis.polys
    eliminant, others = polys[-1], polys[:-1]
    out = []
    for root in sympy.Poly(eliminant.as_expr(), t).nroots(n=15):
        value = complex(root)
        if abs(abs(value) - 1) > 1e-9:
            continue
        point = []
        for g in others:  # x - h_x(t): h_x = x - g
            x = g.gens[next(k for k, e in enumerate(g.LM(order="lex").exponents) if e)]
            point.append(complex((x - g.as_expr()).subs(t, root).evalf(15)))
        out.append((*point, value))
    return out


def solve_table(rounds: int, target: float) -> list[dict]:
    import rpr3

    rows = []
    for case in ("paper example 1", "six-mode GSR", "general geometry"):
        legs, geometry = CASES[case]
        ideal = position_ideal(legs, geometry=geometry)
        exprs = ideal.exprs()
        load = os.getloadavg()[0]
        timed = [Timed("rpr3.solve", local(lambda legs=legs, g=geometry: rpr3.solve(legs, geometry=g)), target),
                 Timed("sympy basis + roots + postures", local(lambda exprs=exprs: sympy_postures(exprs)), target)]
        interleave(timed, rounds)
        same = len(rpr3.solve(legs, geometry=geometry).postures) == len(sympy_postures(exprs))
        rows.append({"case": case, "routes": {e.name: stats(e.samples) for e in timed}, "same_count": same,
                     "load": [round(load, 2), round(os.getloadavg()[0], 2)]})
    return rows


def count_table(rounds: int, target: float) -> list[dict]:
    """``count_real_postures`` (the count; and with its circle roots and eliminant) against
    ``exact_count`` and sympy's route (lex basis, then the Sturm count of the Cayley form)."""
    from rpr3.certify.circle import count_circle_roots
    from rpr3.certify.counting import count_real_postures, exact_count

    def sympy_count(exprs: list[Any]) -> int:
        basis = sympy.groebner(exprs, *VARIABLES, order="lex", domain=sympy.QQ_I)
        return count_circle_roots(sympy.Poly(basis.exprs[-1], VARIABLES[-1], domain=sympy.QQ_I))

    rows = []
    for case in ("paper example 1", "six-mode GSR", "general geometry", "100-digit legs"):
        legs, geometry = CASES[case]
        parsed = parse_legs(legs)
        exprs = position_ideal(parsed, geometry=geometry).exprs()
        load = os.getloadavg()[0]
        timed = [
            Timed("count_real_postures",
                  local(lambda p=parsed, g=geometry: count_real_postures(p, geometry=g)), target),
            Timed("... with roots and eliminant",
                  local(lambda p=parsed, g=geometry: count_real_postures(p, geometry=g).to_dict()), target),
            Timed("exact_count", local(lambda p=parsed, g=geometry: exact_count(p, geometry=g)), target),
            Timed("sympy basis + Sturm", local(lambda e=exprs: sympy_count(e)), target),
        ]
        interleave(timed, rounds)
        counts = {count_real_postures(parsed, geometry=geometry).count, exact_count(parsed, geometry=geometry),
                  sympy_count(exprs)}
        rows.append({"case": case, "routes": {e.name: stats(e.samples) for e in timed}, "equal": len(counts) == 1,
                     "load": [round(load, 2), round(os.getloadavg()[0], 2)]})
    return rows


def cli_table(rounds: int) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    commands = {
        "python -m rpr3 solve --legs 2 7/2 5/2 --json": [sys.executable, "-m", "rpr3", "solve", "--legs", "2", "7/2",
                                                          "5/2", "--json"],
        "python -m rpr3 count --legs 2 7/2 5/2 --json": [sys.executable, "-m", "rpr3", "count", "--legs", "2", "7/2",
                                                          "5/2", "--json"],
        'python -c "import numpy, flint"': [sys.executable, "-c", "import numpy, flint"],
    }
    samples: dict[str, list[float]] = {k: [] for k in commands}
    load = os.getloadavg()[0]
    for r in range(rounds + 1):
        for name, cmd in commands.items():
            start = time.perf_counter()
            subprocess.run(cmd, env=env, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
            if r:                                   # round 0 warms the file cache
                samples[name].append(time.perf_counter() - start)
    return {"routes": {k: stats(v) for k, v in samples.items()}, "load": [round(load, 2), round(os.getloadavg()[0], 2)]}


FIRST_CALL = (
    "import json, time; t0 = time.perf_counter()\n"
    "from rpr3.numeric.batch import count_batch, solve_batch\n"
    "t1 = time.perf_counter(); count_batch([[2, 3.5, 2.5]]); solve_batch([[2, 3.5, 2.5]])\n"
    "print(json.dumps([t1 - t0, time.perf_counter() - t1]))"
)


def first_call_table(rounds: int) -> dict:
    """The first batch call of a fresh process on a copy of the package, read-only, with a fresh home:
    with no compiled cache (numba compiles), and with the cache a wheel ships (``_jitcache``, setup.py).

    Each process runs as a user for whom the folders are read-only (``nobody``, when the bench runs as root).
    """
    from rpr3.numeric.jit import SHIPPED

    root = Path(tempfile.mkdtemp(prefix="rpr3-first-call-"))
    root.chmod(0o755)
    # As root, read-only folders bind no one: the process runs as the user nobody (as tests/test_jit.py does).
    user = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"] if os.geteuid() == 0 else []
    try:
        site = root / "site"
        shutil.copytree(ROOT / "rpr3", site / "rpr3", ignore=shutil.ignore_patterns("__pycache__", SHIPPED))
        env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "XDG_CACHE_HOME")}
        env.update(PYTHONPATH=str(site), PYTHONDONTWRITEBYTECODE="1")

        def run(home: Path) -> list[float]:
            home.mkdir(exist_ok=True)
            home.chmod(0o555)
            done = subprocess.run([*user, sys.executable, "-c", FIRST_CALL], env={**env, "HOME": str(home)},
                                  cwd=root, capture_output=True, text=True, check=True)
            return json.loads(done.stdout.splitlines()[-1])

        out: dict[str, Any] = {"load": [round(os.getloadavg()[0], 2)]}
        _folders(site, 0o555)
        out["no cache (compiles)"] = [run(root / f"home-cold-{k}") for k in range(2)]
        # the wheel's build step: one call of each kernel from a writable tree fills _jitcache
        _folders(site, 0o755)
        subprocess.run([sys.executable, "-c", "from rpr3.numeric.batch import compile_kernels; compile_kernels()"],
                       env={**env, "HOME": str(root / "home-build")}, cwd=root, check=True)
        _folders(site, 0o555)
        out["the wheel's cache"] = [run(root / f"home-shipped-{k}") for k in range(rounds)]
        out["load"].append(round(os.getloadavg()[0], 2))
        return out
    finally:
        _folders(root, 0o755)
        shutil.rmtree(root)


def _folders(tree: Path, mode: int) -> None:
    """Every folder of ``tree`` to ``mode`` (0o555: nothing can be written in it)."""
    for folder, _, _ in os.walk(tree):
        os.chmod(folder, mode)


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
            "`I` adjoined (FLINT has no multivariate polynomials over a number field); `Singular`: `std` "
            "(redSB, redTail) over the number field Q(i), `ring (0,I),(vars),lp; minpoly = I^2+1`.", ""]
    if result["notes"]:
        out += [f"Note: {n}" for n in result["notes"]] + [""]
    cols = ["rpr3", "rpr3 -> sympy", "sympy", "flint", "Singular"]
    table = ["| case | " + " | ".join(cols) + " | rpr3/flint | rpr3/Singular | rpr3/sympy | equal | load |",
             "|---" * (len(cols) + 6) + "|"]
    for row in result["basis"]:
        r = row["routes"]
        cells = [ms(r.get(c)) for c in cols]
        cells += [ratio(r["rpr3"], r.get("flint")), ratio(r["rpr3"], r.get("Singular")),
                  ratio(r["rpr3"], r.get("sympy")), "yes" if row["equal"] else "**NO**",
                  f"{row['load'][0]} -> {row['load'][1]}"]
        table.append(f"| {row['case']} | " + " | ".join(cells) + " |")
    out += captioned("The reduced lex basis by each route, ms per basis", table)
    out += ["", "## End to end: the real postures of one triple", "",
            "`rpr3.solve` (closed-form basis, certified roots and postures) against the same task in sympy: "
            "lex `groebner`, the eliminant's roots (`nroots`), those within 1e-9 of the unit circle, every "
            "coordinate from the shape basis (uncertified). ms, `min / median`; ratio of medians (below one: "
            "`rpr3` is faster); the load average before -> after.", ""]
    table = ["| case | rpr3.solve | sympy basis + roots + postures | ratio | same count | load |",
             "|---|---|---|---|---|---|"]
    for row in result["solve"]:
        a, b = row["routes"]["rpr3.solve"], row["routes"]["sympy basis + roots + postures"]
        table.append(f"| {row['case']} | {ms(a)} | {ms(b)} | {ratio(a, b)} | "
                     f"{'yes' if row['same_count'] else '**NO**'} | {row['load'][0]} -> {row['load'][1]} |")
    out += captioned("All real postures of one triple: rpr3.solve and a sympy pipeline, ms per problem", table)
    out += ["", "## The exact count of one triple", "",
            "`count_real_postures` (the count: the Cayley form of the sextic from the legs, Sturm over Q), the "
            "same with its circle roots isolated and its eliminant built (`.to_dict()`, what `rpr3 count "
            "--json` prints), `exact_count` (the batch solver's re-solve), and sympy's route (lex `groebner`, "
            "then the Sturm count of the eliminant's Cayley form). ms, `min / median`; ratio of medians to "
            "`exact_count`.", ""]
    table = ["| case | count_real_postures | ... with roots and eliminant | exact_count | sympy basis + Sturm "
             "| count / exact_count | equal | load |", "|---|---|---|---|---|---|---|---|"]
    for row in result["count"]:
        r = row["routes"]
        table.append(f"| {row['case']} | {ms(r['count_real_postures'])} | {ms(r['... with roots and eliminant'])} | "
                     f"{ms(r['exact_count'])} | {ms(r['sympy basis + Sturm'])} | "
                     f"{ratio(r['count_real_postures'], r['exact_count'])} | {'yes' if row['equal'] else '**NO**'} "
                     f"| {row['load'][0]} -> {row['load'][1]} |")
    out += captioned("The exact count of one triple by four routes, ms per problem", table)
    cli = result["cli"]["routes"]
    out += ["", "## A whole command from start to finish, ms", "",
            "`rpr3 solve` and `rpr3 count` as processes, beside a process that only imports the libraries "
            "they need.", ""]
    table = ["| command | min / median |", "|---|---|"]
    for name, s in cli.items():
        table.append(f"| `{name}` | {ms(s)} |")
    out += captioned("Whole rpr3 solve and rpr3 count processes and the imports alone, ms", table)
    solve_s, count_s, imports = cli.values()
    out += ["", f"Ratios of medians: solve / imports {ratio(solve_s, imports)}, "
            f"count / solve {ratio(count_s, solve_s)}; load {result['cli']['load'][0]} -> {result['cli']['load'][1]}.",
            ""]
    first = result["first_call"]
    out += ["## First batch call of a fresh process", "",
            "`from rpr3.numeric.batch import ...` then one `count_batch` and one `solve_batch` call, in a new "
            "process on a read-only copy of the package with a read-only, empty home folder: with no compiled "
            "cache (numba compiles every kernel function), and with the cache a wheel carries "
            "(`rpr3/numeric/_jitcache`, filled by `setup.py` when the wheel is built). Seconds, each run "
            "`import + first calls`.", ""]
    table = ["| cache | runs (import + first calls, s) |", "|---|---|"]
    for name in ("no cache (compiles)", "the wheel's cache"):
        runs = ", ".join(f"{a:.2f} + {b:.2f}" for a, b in first[name])
        table.append(f"| {name} | {runs} |")
    out += captioned("The first batch call of a fresh read-only process, s", table)
    out += ["", f"Load {first['load'][0]} -> {first['load'][1]}.", ""]
    out += ["## Batch: exact counts of a million leg triples on 2 cores, in thousands a second", "",
            "Thousands of triples per second, `best / median`: the rates of the fastest round (the minimum time, as in "
            f"the tables above) and of the median one, over {bench_batch.ROUNDS} interleaved rounds "
            "(`benchmarks/bench_batch.py`): "
            "`count` is `count_batch` and `solve` is `solve_batch` (`out=`: into arrays of an earlier call, "
            "`fresh`: new arrays), each the kernel plus the exact re-solve of every row it flags; the peer is "
            "`numpy.linalg.eigvals` on the stacked companion matrices of the sextic (uncertified, "
            "`| |z| - 1 | < 1e-6`; on 1e5 of the rows), on 2 processes as the kernel runs on 2 threads, with "
            "a congruent design's double root (no posture, shared by every triple) divided out as the kernel "
            "does; `numpy wrong` counts its rows whose count differs from the exact one.", ""]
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
    result["count"] = count_table(args.rounds, args.target)
    result["cli"] = cli_table(args.rounds)
    result["first_call"] = first_call_table(5)
    result["batch"] = bench_batch.table()
    text = markdown(result)
    print(text)
    (HERE / "results.md").write_text(text)
    (HERE / "results.json").write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
