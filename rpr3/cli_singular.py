"""``python -m rpr3 cusps``: the cusps of the singular curve at a fixed first leg.

:func:`register` adds the subcommand to the main parser; heavy imports happen
inside the handler.  ``track`` and ``sweep`` are not implemented yet.
"""
from __future__ import annotations

import argparse
import json

__all__ = ["register"]


def _cusps(args: argparse.Namespace) -> int:
    """Print the proven cusps; exit 0 when every candidate was decided, 3 otherwise."""
    from .core.geometry import PAPER_GEOMETRY, load_geometry
    from .exact.cusps import cusp_search

    geometry = load_geometry(args.geometry) if args.geometry else PAPER_GEOMETRY
    found, undecided = cusp_search(args.sa, geometry)
    out = {"sa": float(found[0].sa) if found else args.sa, "count": len(found),
           "cusps": [c.to_dict() for c in found],
           "undecided": [{"sb": b, "sc": c} for b, c in undecided]}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for c in found:
            print(f"s_b = {c.sb:.9g}, s_c = {c.sc:.9g}, alpha = {c.alpha:.6f} deg (triple root)")
        if undecided:
            print(f"{len(undecided)} candidate(s) undecided")
    return 0 if not undecided else 3


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``cusps`` subcommand (``set_defaults(handler=...)``)."""
    p = subparsers.add_parser("cusps", help="cusps of the singular curve at a fixed s_a (exact, proven)")
    p.add_argument("--sa", required=True, help="the first leg, a positive rational")
    p.add_argument("--geometry", help="geometry JSON file (default: the paper's)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(handler=_cusps)
