"""``sweep``: a family of designs, one exact feature per design, on Dask."""

from __future__ import annotations

import argparse
from collections.abc import Callable

from .common import geometry_option

__all__ = ["register", "COMMANDS"]


def _sweep(args: argparse.Namespace) -> None:
    """Run the sweep and write its table (and figure)."""
    import pathlib

    from ..errors import InputError
    from ..numeric.sweep import run_sweep

    try:
        k, n, workers = int(args.k), int(args.n), int(args.workers)
        ranges = [(float(r[0]), float(r[1])) for r in (args.sb_range, args.sc_range)]  # nargs=2: two values each
        float(args.sa)
    except ValueError as err:
        raise InputError(f"sweep: {err}") from None
    if k < 2 or n < 2 or workers < 0:
        raise InputError("sweep: --k and --n must be at least 2, --workers at least 0")
    result = run_sweep(
        geometry_option(args.geometry),
        tuple(args.re),
        tuple(args.im),
        k,
        sa=float(args.sa),
        sb_range=ranges[0],
        sc_range=ranges[1],
        n=n,
        with_cusps=args.cusps,
        workers=workers,
        scheduler=args.scheduler,
    )
    pathlib.Path(args.csv).write_text(result.to_csv())
    if args.svg:
        from ..plot.style import save_svg
        from ..plot.sweep import sweep_figure

        save_svg(sweep_figure(result), args.svg)
    print(f"wrote {args.csv}: {len(result.rows)} designs")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` subcommand."""
    text = "a family of designs (platform joint c over a rectangle), one exact feature per design, on Dask"
    p = subparsers.add_parser("sweep", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--geometry", metavar="G", help="the base design (default: paper)")
    p.add_argument("--re", nargs=2, required=True, metavar=("LO", "HI"), help="range of Re c")
    p.add_argument("--im", nargs=2, required=True, metavar=("LO", "HI"), help="range of Im c")
    p.add_argument("--k", required=True, metavar="K", help="designs per axis")
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed first leg")
    p.add_argument("--sb-range", nargs=2, required=True, metavar=("LO", "HI"))
    p.add_argument("--sc-range", nargs=2, required=True, metavar=("LO", "HI"))
    p.add_argument("--n", required=True, metavar="N", help="legs per axis of each design's grid")
    p.add_argument("--workers", default="2", metavar="W", help="local worker processes (0: serial); default 2")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler to use instead")
    p.add_argument("--cusps", action="store_true", help="also count cusps at s_a (slow: ~10 s a design)")
    p.add_argument("--csv", required=True, metavar="OUT", help="the CSV table")
    p.add_argument("--svg", metavar="OUT", help="the design-plane figure")



#: Subcommand name -> handler.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {"sweep": _sweep}
