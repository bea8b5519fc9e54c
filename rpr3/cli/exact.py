"""``solve``, ``basis`` and ``count``: one forward problem, one leg triple."""

from __future__ import annotations

import argparse
from collections.abc import Callable

from ..core.geometry import parse_legs
from .common import DECIMALS, GEOMETRY_HELP, emit, emit_json, fixed, geometry_option, inputs, point

__all__ = ["register", "COMMANDS"]


def _solve(args: argparse.Namespace) -> None:
    from ..certify.postures import solve

    solution = solve(parse_legs(args.legs), geometry_option(args.geometry))
    if args.json:
        emit_json("solve", solution.to_dict())
        return
    emit(solution.describe())
    if not solution.postures:
        return
    names = ("theta_a", "theta_b", "theta_c", "alpha")
    width = DECIMALS + 10
    emit(" ".join(f"{n + ' (deg)':>{width}}" for n in names) + f" {'mult.':>5}   O_a, O_b, O_c")
    for p in solution.postures:
        row = " ".join(f"{fixed(a):>{width}}" for a in p.angles) + f" {p.multiplicity:>5}   "
        emit(row + ", ".join(point(z) for z in p.platform) + f"   (+/- {p.enclosure_radius:.1e})")


def _basis(args: argparse.Namespace) -> None:
    from ..algebra.groebner import reduced_basis
    from ..core.ideal import VARIABLE_NAMES, position_ideal

    legs, geometry = parse_legs(args.legs), geometry_option(args.geometry)
    basis = reduced_basis(position_ideal(legs, geometry))
    status = (
        "inconsistent"
        if list(basis.exprs) == [1]
        else "finite"
        if basis.is_zero_dimensional
        else "positive-dimensional"
    )
    if args.json:
        emit_json(
            "basis",
            {
                **inputs(legs, geometry),
                "status": status,
                "variables": list(VARIABLE_NAMES),
                "basis": [str(g) for g in basis.exprs],
            },
        )
        return
    emit(f"reduced lex basis over Q(i), {' > '.join(VARIABLE_NAMES)} ({status})")
    for k, g in enumerate(basis.exprs, 1):
        emit(f"  g{k} = {g}")


def _count(args: argparse.Namespace) -> None:
    from ..certify.counting import count_real_postures

    legs, geometry = parse_legs(args.legs), geometry_option(args.geometry)
    count = count_real_postures(legs, geometry)
    if args.json:
        emit_json("count", {**inputs(legs, geometry), **count.to_dict()})
        return
    if count.count is None:
        emit(count.describe())
        return
    emit(f"{count.count} real posture{'s' if count.count != 1 else ''} (counted exactly, {count.method})")
    if count.circle_roots:
        width = DECIMALS + 10
        emit(f"{'alpha (deg)':>{width}} {'mult.':>5}")
        for alpha, root in zip(count.alphas, count.circle_roots):
            emit(f"{fixed(alpha):>{width}} {root.multiplicity:>5}")




def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``solve``, ``basis`` and ``count`` subcommands."""
    for name, text in (
        ("solve", "the real postures: leg angles and platform orientation in degrees, platform joints"),
        ("basis", "the reduced lex Groebner basis of the position equations f1..f8 over Q(i)"),
        ("count", "the exact number of real postures (no floating point)"),
    ):
        p = subparsers.add_parser(name, help=text, description=text[0].upper() + text[1:] + ".")
        p.set_defaults(subparser=p)
        p.add_argument(
            "--legs",
            nargs=3,
            required=True,
            metavar=("S_A", "S_B", "S_C"),
            help="leg lengths, positive rationals such as 2 7/2 2.5 (ASCII digits)",
        )
        p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
        p.add_argument("--json", action="store_true", help="print JSON instead of a table")


#: Subcommand name -> handler.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {"solve": _solve, "basis": _basis, "count": _count}
