"""Command line: ``python -m rpr3 {basis,solve,count} --legs s_a s_b s_c [--geometry F] [--json]``.

``python -m rpr3 map --sa X --sb-range LO HI --sc-range LO HI --n N --svg OUT
[--geometry F] [--json]`` draws an assembly-mode map.

The JSON printed with ``--json`` is a contract read by other tools.  A valid
question exits 0, even when its answer is "no real posture"; invalid input
exits 2 with one line on stderr and no traceback.
"""
from __future__ import annotations

import argparse
import json
import sys
from typing import Sequence

import numpy as np

from .exact.counting import ModeCount, count_real_postures
from .exact.groebner import NumericalFailure
from .core.geometry import Geometry, geometry_by_name, load_geometry, parse_legs
from .core.ideal import VARIABLE_NAMES
from .core.numbers import InputError, positive_rational
from .exact.postures import Solution, solve

__all__ = ["main", "build_parser"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2, as promised
        raise InputError(message)


_GEOMETRY_HELP = 'JSON {"base": {"A","B","C"}, "platform": {"a","b","c"}}; default: the paper\'s'


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m rpr3", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, help_text in (("basis", "print the reduced lex Groebner basis of f1..f8"),
                            ("solve", "solve the forward position problem"),
                            ("count", "count the real assembly modes exactly (no floating point)")):
        p = sub.add_parser(name, help=help_text)
        p.add_argument("--legs", nargs=3, required=True, metavar=("S_A", "S_B", "S_C"),
                       help="leg lengths, positive rationals such as 2 7/2 2.5")
        p.add_argument("--geometry", metavar="FILE", help=_GEOMETRY_HELP)
        p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p = sub.add_parser("map", help="draw the number of real postures over a grid of (s_b, s_c) as SVG")
    p.add_argument("--geometry", metavar="FILE", help=_GEOMETRY_HELP)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a")
    p.add_argument("--sb-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_b")
    p.add_argument("--sc-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_c")
    p.add_argument("--n", required=True, metavar="N", help="samples per axis (see rpr3.numeric.modemap.MAX_SAMPLES)")
    p.add_argument("--svg", required=True, metavar="OUT", help="the SVG file to write")
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of a line")
    return parser


def _geometry(path: str | None) -> Geometry:
    return geometry_by_name("paper") if path is None else load_geometry(path)


def _basis_payload(solution: Solution) -> dict[str, object]:
    return {"variables": list(VARIABLE_NAMES),
            "basis": [str(g) for g in solution.elimination.basis.exprs],
            "status": solution.status}


def _solve_payload(solution: Solution) -> dict[str, object]:
    e = solution.eliminant
    u = solution.self_inversive_factor
    return {
        "status": solution.status,
        "message": solution.describe(),
        "eliminant": None if e is None else {
            "variable": VARIABLE_NAMES[-1],
            "coefficients": [str(c) for c in e.all_coeffs()],
        },
        "self_inversive": u is not None,
        "self_inversive_factor": None if u is None else str(u),
        "roots": [[z.real, z.imag] for z in solution.roots],
        "complex_solutions": len(solution.variety),
        "postures": [p.to_dict() for p in solution.postures],
    }


def _print_basis(solution: Solution) -> None:
    print(f"reduced lex basis over Q(i), {' > '.join(VARIABLE_NAMES)}")
    for k, g in enumerate(solution.elimination.basis.exprs, 1):
        print(f"  g{k} = {g}")
    if solution.status != "finite":
        print(solution.describe())


def _print_solution(solution: Solution) -> None:
    print(solution.describe())
    e = solution.eliminant
    if e is None:
        return
    u = solution.self_inversive_factor
    print(f"eliminant in {VARIABLE_NAMES[-1]}: {e.as_expr()}")
    print(f"self-inversive: {'yes, E* = (' + str(u) + ') E' if u is not None else 'no'}")
    print("roots: " + ", ".join(f"{z.real:.6f}{z.imag:+.6f}i" for z in solution.roots))
    if solution.postures:
        print(f"{'theta_a':>10} {'theta_b':>10} {'theta_c':>10} {'alpha':>10}   O_a, O_b, O_c")
        for p in solution.postures:
            joints = ", ".join(f"({z.real:.4f}, {z.imag:.4f})" for z in p.platform)
            flag = "   singular" if p.singular else ""
            print(" ".join(f"{a:10.2f}" for a in p.angles) + f"   {joints}{flag}")


def _print_count(count: ModeCount) -> None:
    print(count.describe())
    if count.eliminant is not None:
        print(f"eliminant in {VARIABLE_NAMES[-1]}: {count.eliminant.as_expr()}")
        print(f"self-inversive: E* = ({count.self_inversive_factor}) E")
    for alpha, root in zip(count.alphas, count.circle_roots):
        print(f"  unit-circle root at alpha = {alpha:9.4f} deg, multiplicity {root.multiplicity}")


def _map_range(values: Sequence[str], name: str) -> tuple[float, float]:
    lo, hi = (float(positive_rational(v, name)) for v in values)
    if not lo < hi:
        raise InputError(f"{name} must be increasing, got {lo:g} {hi:g}")
    return lo, hi


def _map(args: argparse.Namespace) -> dict[str, object]:
    """Run ``map``: validate everything first, then compute, draw and write."""
    # Imported here: the compiled kernel and matplotlib would slow every other command's start.
    from .plot.figures import assembly_mode_map_figure, save_svg
    from .numeric.modemap import MAX_SAMPLES, assembly_mode_counts

    geometry = _geometry(args.geometry)
    sa = float(positive_rational(args.sa, "--sa"))
    sb_range = _map_range(args.sb_range, "--sb-range")
    sc_range = _map_range(args.sc_range, "--sc-range")
    if not args.n.isdigit() or not 2 <= int(args.n) <= MAX_SAMPLES:
        raise InputError(f"--n must be an integer from 2 to {MAX_SAMPLES}, got {args.n!r}")
    n = int(args.n)
    counts = (modes := assembly_mode_counts(geometry, sa, sb_range, sc_range, n)).counts
    fig = assembly_mode_map_figure(counts, sb_range, sc_range, sa)
    try:
        save_svg(fig, args.svg)
    except OSError as err:
        raise InputError(f"cannot write {args.svg!r}: {err.strerror}") from None
    histogram = np.bincount(counts.ravel(), minlength=7)
    return {"svg": str(args.svg), "n": n, "sa": sa, "sb_range": list(sb_range), "sc_range": list(sc_range),
            "counts": {str(k): int(v) for k, v in enumerate(histogram)},
            "resolved": modes.resolved, "continuum": int(modes.continuum.sum())}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status."""
    try:
        args = build_parser().parse_args(argv)
        if args.command == "map":
            summary = _map(args)
            if args.json:
                print(json.dumps(summary, indent=2))
            else:
                shares = ", ".join(f"{k}: {v}" for k, v in summary["counts"].items() if v)  # type: ignore[union-attr]
                print(f"wrote {summary['svg']}: {summary['n']} x {summary['n']} samples; postures -> samples {shares}")
            return 0
        legs = parse_legs(args.legs)
        geometry = _geometry(args.geometry)
        if args.command == "count":
            count = count_real_postures(legs, geometry)
            if args.json:
                print(json.dumps(count.to_dict(), indent=2))
            else:
                _print_count(count)
            return 0
        solution = solve(legs, geometry)
    except InputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except NumericalFailure as err:
        print(f"error: numeric root step failed: {err}", file=sys.stderr)
        return 1
    payload = _basis_payload(solution) if args.command == "basis" else _solve_payload(solution)
    if args.json:
        print(json.dumps(payload, indent=2))
    elif args.command == "basis":
        _print_basis(solution)
    else:
        _print_solution(solution)
    return 0
