"""``map``: the number of real postures over a grid of legs, as a figure."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Sequence
from fractions import Fraction

from ..core.numbers import positive_rational
from ..errors import InputError
from .common import FIGURE_FORMATS, GEOMETRY_HELP, emit, emit_json, geometry_option

__all__ = ["register", "COMMANDS"]


def _map_range(values: Sequence[str], name: str) -> tuple[Fraction, Fraction]:
    lo, hi = (positive_rational(v, name) for v in values)
    if not lo < hi:
        raise InputError(f"{name} must be increasing, got {float(lo):g} {float(hi):g}")
    return lo, hi


def _map_target(out: str, as_json: bool) -> str:
    """The figure format of ``out``, after checking that it can be written."""
    if out == "-":
        if as_json:
            raise InputError("--out - puts the SVG on standard output; it cannot be combined with --json")
        return "svg"
    fmt = os.path.splitext(out)[1].lower().lstrip(".")
    if fmt not in FIGURE_FORMATS:
        raise InputError(f"cannot tell the figure format of {out!r}: use a name ending in .svg, .png or .pdf")
    folder = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(folder):
        raise InputError(f"folder {folder!r} does not exist (it is not created)")
    return fmt


def _map(args: argparse.Namespace) -> None:
    """Run ``map``: validate everything first, then compute, draw and write."""
    n_text = args.n
    if not (n_text.isascii() and n_text.isdigit() and len(n_text) <= 6):
        raise InputError(f"--n must be an integer written in the digits 0-9, got {n_text!r:.40}")
    geometry = geometry_option(args.geometry)
    sa_exact = positive_rational(args.sa, "--sa")
    sb_exact = _map_range(args.sb_range, "--sb-range")
    sc_exact = _map_range(args.sc_range, "--sc-range")
    sa = float(sa_exact)
    sb_range = (float(sb_exact[0]), float(sb_exact[1]))
    sc_range = (float(sc_exact[0]), float(sc_exact[1]))
    fmt = _map_target(args.out, args.json)
    # Imported here: the compiled kernel and matplotlib would slow every other command's start.
    import numpy as np

    from ..numeric.modemap import MAX_SAMPLES, assembly_mode_counts
    from ..plot.modemap_figure import assembly_mode_map_figure
    from ..plot.style import save_svg

    n = int(n_text)
    if not 2 <= n <= MAX_SAMPLES:
        raise InputError(f"--n must be an integer from 2 to {MAX_SAMPLES}, got {n}")
    modes = assembly_mode_counts(geometry, sa, sb_range, sc_range, n)
    counts = modes.counts
    fig = assembly_mode_map_figure(counts, sb_range, sc_range, sa)
    if args.out == "-":
        sys.stdout.flush()
        save_svg(fig, sys.stdout.buffer)
        return
    try:
        save_svg(fig, args.out) if fmt == "svg" else fig.savefig(args.out, format=fmt)
    except OSError as err:
        raise InputError(f"cannot write {args.out!r}: {err.strerror or err}") from None
    # Continua (count -1, see rpr3.numeric.batch) are reported apart, not binned.
    histogram = np.bincount(counts[counts >= 0].ravel(), minlength=7)
    samples = {str(k): int(v) for k, v in enumerate(histogram)}
    if args.json:
        emit_json(
            "map",
            {
                "geometry": geometry.to_dict(),
                "sa": str(sa_exact),
                "sb_range": [str(x) for x in sb_exact],
                "sc_range": [str(x) for x in sc_exact],
                "n": n,
                "out": args.out,
                "format": fmt,
                "counts": samples,
                "resolved": modes.resolved,
                "continuum": int(modes.continuum.sum()),
            },
        )
        return
    shares = ", ".join(f"{k}: {v}" for k, v in samples.items() if v)
    continua = int(modes.continuum.sum())
    extra = f", infinitely many: {continua}" if continua else ""
    emit(f"wrote {args.out}: {n} x {n} samples; real postures -> samples {shares}{extra}")




def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``map`` subcommand."""
    text = "the number of real postures over a grid of (s_b, s_c), drawn as an SVG, PNG or PDF figure"
    p = subparsers.add_parser("map", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a")
    p.add_argument("--sb-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_b")
    p.add_argument("--sc-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_c")
    p.add_argument("--n", required=True, metavar="N", help="samples per axis, an integer from 2 up")
    p.add_argument(
        "--out",
        "--svg",
        dest="out",
        required=True,
        metavar="OUT",
        help="the figure file, its format from the extension (.svg, .png, .pdf), "
        "or - for SVG on standard output; its folder must exist",
    )
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of a line")


#: Subcommand name -> handler.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {"map": _map}
