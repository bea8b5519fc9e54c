"""``map``: the number of real postures over a grid of legs, as a figure or as a table."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import TYPE_CHECKING

from ..core.numbers import positive_rational
from ..errors import InputError
from ..numeric.limits import LEG_RANGE, MAX_SAMPLES
from .common import (
    FIGURE_FORMATS,
    GEOMETRY_HELP,
    Progress,
    emit,
    emit_json,
    geometry_option,
    integer_option,
    output_file,
    written,
)
from .tables import TABLE_FORMATS, TableWriter, table_metadata

if TYPE_CHECKING:  # pragma: no cover
    from ..numeric.modemap import ModeGrid

__all__ = ["register", "COMMANDS"]


def _double(value: Fraction, name: str) -> float:
    """The double the kernel counts for ``value``, refused outside the kernel's range."""
    low, high = LEG_RANGE
    if not low <= value <= high:
        raise InputError(
            f"{name} must lie within {low:g} .. {high:g}, got {float(value):g}: the map's kernel works with the "
            "fourth powers of the legs in double precision (count takes any single triple)"
        )
    return float(value)


def _map_range(values: Sequence[str], name: str) -> tuple[tuple[Fraction, Fraction], tuple[float, float]]:
    """The exact ends of a range, and the doubles the samples are spaced between."""
    lo, hi = (positive_rational(v, name) for v in values)
    if not lo < hi:
        raise InputError(f"{name} must be increasing, got {float(lo):g} {float(hi):g}")
    flo, fhi = _double(lo, name), _double(hi, name)
    if not flo < fhi:
        raise InputError(f"{name}: LO and HI round to the same double ({flo!r}): the map's samples are doubles")
    return (lo, hi), (flo, fhi)


def _map_target(out: str, as_json: bool) -> str:
    """The output format of ``out``, after checking that it can be written."""
    if out == "-":
        if as_json:
            raise InputError("--out - puts the SVG on standard output; it cannot be combined with --json")
        return "svg"
    return output_file(out, "--out", tuple("." + f for f in FIGURE_FORMATS + TABLE_FORMATS)).lstrip(".")


def _map(args: argparse.Namespace) -> None:
    """Run ``map``: validate everything first, then compute, and write the figure or the table."""
    n = integer_option(args.n, "--n", 2, MAX_SAMPLES, "the map's memory and time grow with its square")
    geometry = geometry_option(args.geometry)
    sa_exact = positive_rational(args.sa, "--sa")
    sa = _double(sa_exact, "--sa")
    sb_exact, sb_range = _map_range(args.sb_range, "--sb-range")
    sc_exact, sc_range = _map_range(args.sc_range, "--sc-range")
    fmt = _map_target(args.out, args.json)
    # Imported here: the compiled kernel and matplotlib would slow every other command's start.
    import numpy as np

    from ..numeric.modemap import assembly_mode_counts

    with Progress("map", n * n, "triple") as bar:
        modes = assembly_mode_counts(sa, sb_range, sc_range, n, on_progress=bar.add, geometry=geometry)
    echo = {
        "geometry": geometry.to_dict(),
        "sa": str(sa_exact),
        "sb_range": [str(x) for x in sb_exact],
        "sc_range": [str(x) for x in sc_exact],
        "n": n,
    }
    if fmt in TABLE_FORMATS:
        _write_table(args, fmt, modes, sa, echo)
    else:
        _write_figure(args, fmt, modes, sa, sb_range, sc_range)
    # Continua (count -1, rpr3.numeric.limits.CONTINUUM) are reported apart, not binned.
    counts = modes.counts
    histogram = np.bincount(counts[counts >= 0].ravel(), minlength=7)
    samples = {str(k): int(v) for k, v in enumerate(histogram)}
    continua = int(modes.continuum.sum())
    if args.json:
        emit_json(
            "map",
            {**echo, "out": args.out, "format": fmt, "counts": samples}
            | {"resolved": int(modes.resolved.sum()), "continuum": continua},
        )
        return
    if args.out == "-":
        return
    shares = ", ".join(f"{k}: {v}" for k, v in samples.items() if v)
    extra = f", infinitely many: {continua}" if continua else ""
    emit(f"wrote {args.out}: {n} x {n} samples; real postures -> samples {shares}{extra}")


def _write_table(args: argparse.Namespace, fmt: str, modes: ModeGrid, sa: float, echo: dict[str, object]) -> None:
    """The long table: one row per sample, ``s_a, s_b, s_c, count, resolved``."""
    import numpy as np

    from ..numeric.limits import CONTINUUM

    sb, sc = np.meshgrid(modes.sb, modes.sc)
    columns = {
        "s_a": np.full(sb.size, sa),
        "s_b": sb.ravel(),
        "s_c": sc.ravel(),
        "count": modes.counts.ravel(),
        "resolved": modes.resolved.ravel(),
    }
    metadata = table_metadata("map", args.argv, **echo, count_continuum=CONTINUUM)
    with written(args.out) as temporary, TableWriter(temporary, fmt, metadata) as table:
        table.write(columns)


def _write_figure(
    args: argparse.Namespace,
    fmt: str,
    modes: ModeGrid,
    sa: float,
    sb_range: tuple[float, float],
    sc_range: tuple[float, float],
) -> None:
    from ..plot.modemap_figure import assembly_mode_map_figure
    from ..plot.style import save_svg

    fig = assembly_mode_map_figure(modes.counts, sb_range, sc_range, sa)
    if args.out == "-":
        sys.stdout.flush()
        save_svg(fig, sys.stdout.buffer)
        return
    with written(args.out) as temporary:
        save_svg(fig, temporary) if fmt == "svg" else fig.savefig(temporary, format=fmt)


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``map`` subcommand."""
    text = "the number of real postures over a grid of (s_b, s_c): a figure (SVG, PNG, PDF) or a table (CSV, Parquet)"
    p = subparsers.add_parser(
        "map",
        help=text,
        description=text[0].upper() + text[1:] + f".  Bounded work: at most {MAX_SAMPLES} samples per axis "
        "(4 million triples: about 5-20 s and 150 MB); a progress bar on a terminal; Ctrl-C stops it, "
        "leaving no output file.",
        epilog="Every count is exact: the samples the compiled kernel doubts are re-solved exactly.  A table has "
        "one row per sample, s_a, s_b, s_c (the doubles counted), count (-1: infinitely many postures) and "
        "resolved (re-solved exactly), and the geometry and the command in its metadata (CSV: '#' lines "
        "before the header row).  Parquet needs pyarrow (pip install 'rpr3-gauss[data]').",
    )
    p.set_defaults(subparser=p)
    p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a")
    p.add_argument("--sb-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_b")
    p.add_argument("--sc-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_c")
    p.add_argument("--n", required=True, metavar="N", help=f"samples per axis, an integer from 2 to {MAX_SAMPLES}")
    p.add_argument(
        "--out",
        "--svg",
        dest="out",
        required=True,
        metavar="OUT",
        help="the figure (.svg, .png, .pdf) or the table (.csv, .parquet), by its extension, "
        "or - for SVG on standard output; its folder must exist",
    )
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of a line")


#: Subcommand name -> handler.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {"map": _map}
