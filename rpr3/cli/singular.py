"""``python -m rpr3 cusps``, ``track`` and ``sweep`` (issue 8): cusps, loops of legs, design sweeps.

:func:`register` adds the subcommand to the main parser of :mod:`rpr3.cli`
and :data:`COMMANDS` maps its name to the handler; heavy imports happen inside
the handler.  The JSON printed with ``--json`` is a contract::

    {"sa": float, "count": n,
     "cusps": [{"sb": float, "sc": float, "alpha": float (degrees), "multiplicity": 3}, ...]}

sorted by ``(sb, sc, alpha)``.  Exit 0 when every candidate was decided
(the list is then proven complete, see :mod:`rpr3.singular.cusps`), 1 when a
candidate stayed undecided (a ``CertificationError``), 2 for invalid input.

``track --sa S_A --center SB SC --radius R [--samples N] --json`` prints::

    {"sa": float, "samples": N, "legs": [[sb, sc], ...],
     "alphas": [[alpha, ...] per sample, ascending, degrees],
     "paths": [[index at sample 0, 1, ..., N] or null per posture of sample 0],
     "permutation": {"start index": index after one turn}, "mode_changed": bool}

(see :mod:`rpr3.singular.track`; sample 0 is the sample with the most real
postures, and sample ``N`` is sample 0 again).  Exit 0 for an answer.

``sweep --re LO HI --im LO HI --k K --sa S_A --sb-range LO HI --sc-range LO HI
--n N --csv OUT [--svg OUT] [--workers W | --scheduler ADDRESS] [--cusps]``
writes the CSV table of :func:`rpr3.numeric.sweep.run_sweep` (columns
``i,j,c_re,c_im,six_share,max_modes,cusps``) and optionally the design-plane
figure; a progress bar on standard error when it is a terminal.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable

from .common import geometry_option

__all__ = ["register", "COMMANDS"]


def _cusps(args: argparse.Namespace) -> None:
    """Print the proven cusps (raises ``CertificationError`` when one candidate stays undecided)."""
    from ..core.numbers import positive_rational
    from ..singular.cusps import cusps

    sa = positive_rational(args.sa)
    found = cusps(sa, geometry_option(args.geometry))
    if args.json:
        print(
            json.dumps(
                {"sa": float(sa), "count": len(found), "cusps": [c.to_dict() for c in found]},
                indent=2,
            )
        )
        return
    print(f"{len(found)} cusp(s) at s_a = {args.sa} (proven, every candidate decided)")
    for c in found:
        print(f"s_b = {c.sb:.9f}, s_c = {c.sc:.9f}, alpha = {c.alpha:.6f} deg (triple root)")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``cusps`` and ``track`` subcommands."""
    register_cusps(subparsers)
    register_track(subparsers)


def register_cusps(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``cusps`` subcommand."""
    text = "the cusps (triple real roots of the eliminant) at a fixed s_a, every candidate decided"
    p = subparsers.add_parser("cusps", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a, a positive rational")
    p.add_argument(
        "--geometry",
        metavar="G",
        help="a geometry JSON file, - for standard input, or a name (default: paper)",
    )
    p.add_argument("--json", action="store_true", help="print JSON instead of lines")


def _track(args: argparse.Namespace) -> None:
    """Print the postures carried around the loop."""
    from ..errors import InputError
    from ..singular.track import track_loop

    try:
        samples = int(args.samples)
    except ValueError:
        raise InputError(f"--samples must be an integer, got {args.samples!r}") from None
    loop = track_loop(args.sa, tuple(args.center), args.radius, geometry_option(args.geometry), samples=samples)
    if args.json:
        print(json.dumps(loop.to_dict(), indent=2))
        return
    print(f"{len(loop.legs)} samples; real postures at the start: {len(loop.alphas[0])}")
    for start, end in sorted(loop.permutation.items()):
        print(
            f"posture {start} (alpha = {loop.alphas[0][start]:.4f} deg) returns as posture {end} "
            f"(alpha = {loop.alphas[0][end]:.4f} deg)"
        )
    print("assembly mode changed" if loop.mode_changed else "no assembly-mode change")


def register_track(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``track`` subcommand."""
    text = "real postures carried, with proof, around a circle of legs (s_b, s_c) at a fixed s_a"
    p = subparsers.add_parser("track", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a")
    p.add_argument("--center", nargs=2, required=True, metavar=("SB", "SC"), help="centre of the loop")
    p.add_argument("--radius", required=True, metavar="R", help="radius of the loop, a positive rational")
    p.add_argument("--samples", default="48", metavar="N", help="samples on the loop (default 48)")
    p.add_argument(
        "--geometry",
        metavar="G",
        help="a geometry JSON file, - for standard input, or a name (default: paper)",
    )
    p.add_argument("--json", action="store_true", help="print JSON instead of lines")


#: Subcommand name -> handler, merged into ``rpr3.cli._COMMANDS``.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {
    "cusps": _cusps,
    "track": _track,
}
