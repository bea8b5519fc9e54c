"""``python -m rpr3 cusps``: the cusps of the singular curve at a fixed first leg.

:func:`register` adds the subcommand to the main parser of :mod:`rpr3.cli`
and :data:`COMMANDS` maps its name to the handler; heavy imports happen inside
the handler.  The JSON printed with ``--json`` is a contract::

    {"sa": float, "count": n,
     "cusps": [{"sb": float, "sc": float, "alpha": float (degrees), "multiplicity": 3}, ...]}

sorted by ``(sb, sc, alpha)``.  Exit 0 when every candidate was decided
(the list is then proven complete, see :mod:`rpr3.exact.cusps`), 1 when a
candidate stayed undecided (a ``CertificationError``), 2 for invalid input.
"""
from __future__ import annotations

import argparse
import json
from typing import Callable

__all__ = ["register", "COMMANDS"]


def _cusps(args: argparse.Namespace) -> None:
    """Print the proven cusps (raises ``CertificationError`` when one candidate stays undecided)."""
    from .cli import _geometry
    from .core.numbers import positive_rational
    from .exact.cusps import cusps

    sa = positive_rational(args.sa)
    found = cusps(sa, _geometry(args.geometry))
    if args.json:
        print(json.dumps({"sa": float(sa), "count": len(found), "cusps": [c.to_dict() for c in found]}, indent=2))
        return
    print(f"{len(found)} cusp(s) at s_a = {args.sa} (proven, every candidate decided)")
    for c in found:
        print(f"s_b = {c.sb:.9f}, s_c = {c.sc:.9f}, alpha = {c.alpha:.6f} deg (triple root)")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``cusps`` subcommand."""
    text = "the cusps (triple real roots of the eliminant) at a fixed s_a, every candidate decided"
    p = subparsers.add_parser("cusps", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a, a positive rational")
    p.add_argument("--geometry", metavar="G", help="a geometry JSON file, - for standard input, or a name (default: paper)")
    p.add_argument("--json", action="store_true", help="print JSON instead of lines")


#: Subcommand name -> handler, merged into :data:`rpr3.cli._COMMANDS`.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {"cusps": _cusps}
