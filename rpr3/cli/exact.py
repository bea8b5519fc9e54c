"""``solve``, ``basis`` and ``count``: one forward problem, one leg triple."""

from __future__ import annotations

import argparse
from collections.abc import Callable

from ..core.geometry import Geometry, length_spread, parse_legs
from ..core.numbers import MAX_DIGITS
from ..errors import InputError
from .common import DECIMALS, GEOMETRY_HELP, emit, emit_json, fixed, geometry_option, inputs, option, point

__all__ = ["register", "COMMANDS", "MAX_SPREAD"]

#: Orders of magnitude from the shortest to the longest length that ``solve`` takes: its certified
#: roots lie about 10**-(2 spread) apart, and its time grows about as the fourth power of the spread.
MAX_SPREAD = 300


def _question(args: argparse.Namespace) -> tuple[tuple, Geometry]:
    """The legs and geometry of a one-triple command, each option read by the grammar."""
    return option("--legs", parse_legs, args.legs), geometry_option(args.geometry)


def _bounded_spread(legs: tuple, geometry: Geometry) -> None:
    spread = length_spread(legs, geometry)
    if spread > MAX_SPREAD:
        seconds = 12 * (spread / MAX_SPREAD) ** 4
        estimate = f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.0f} minutes" if seconds < 7200 else (
            f"{seconds / 3600:.0f} hours"
        )
        raise InputError(
            f"--legs, --geometry: the lengths span 10^{spread:.0f} (at most 10^{MAX_SPREAD}); the certified "
            f"solve would take about {estimate} or more; count gives the number of postures at once"
        )


def _solve(args: argparse.Namespace) -> None:
    from ..certify.postures import solve

    legs, geometry = _question(args)
    _bounded_spread(legs, geometry)
    solution = solve(legs, geometry=geometry)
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

    legs, geometry = _question(args)
    basis = reduced_basis(position_ideal(legs, geometry=geometry))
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

    legs, geometry = _question(args)
    count = count_real_postures(legs, geometry=geometry)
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
    bound = (
        f"Bounded work: numbers of at most {MAX_DIGITS} characters (the exact work grows with the square of "
        "their digits: about 30 s for 10,000 digits in every leg and joint on a 2-core machine)"
    )
    for name, text, work in (
        (
            "solve",
            "the real postures: leg angles and platform orientation in degrees, platform joints",
            f"{bound}, and lengths within 10^{MAX_SPREAD} of each other (the certified roots lie closer, "
            "the more orders of magnitude the lengths span).",
        ),
        (
            "basis",
            "the reduced lex Groebner basis of the position equations f1..f8 over Q(i)",
            f"{bound}; the basis printed is as long as the numbers make it.",
        ),
        (
            "count",
            "the exact number of real postures (no floating point)",
            f"{bound}; no root is isolated to count them, so lengths of any spread count as fast.",
        ),
    ):
        p = subparsers.add_parser(name, help=text, description=text[0].upper() + text[1:] + ".  " + work)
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
