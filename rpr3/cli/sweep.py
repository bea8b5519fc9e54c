"""``sweep``: features of every design of a family, in chunks, serially or on Dask, into a Parquet dataset.

``rpr3 sweep --family FILE`` (or the shorthand ``--re LO HI --im LO HI --k K
[--geometry G]``: the platform joint ``c`` over a ``K x K`` grid) ``--sa S_A
--sb-range LO HI --sc-range LO HI --n N --out DIR`` computes the features
named by ``--features`` (:data:`rpr3.numeric.features.FEATURES`) for every
design and writes them, one Parquet file per chunk of designs as each chunk
finishes, into the dataset folder ``DIR`` (:mod:`rpr3.numeric.dataset`);
``--resume`` computes only the chunks missing there.  ``--out F.csv`` writes
one CSV table at the end instead (small runs).  Everything is checked before
any work: numbers in the package's grammar, the output path, the sizes
(:data:`rpr3.numeric.family.MAX_DESIGNS` designs,
:data:`rpr3.numeric.sweep.MAX_LEGS` legs per axis), the worker count (at
most the machine's cores) and the scheduler (an answer within
``--connect-timeout`` seconds).  A lost cluster (workers that keep dying, no
worker for ``--worker-timeout`` seconds, the scheduler gone) is one
``error:`` line and exit 1, with every finished chunk kept.  SIGINT exits 130
and leaves no partial file.  ``--json`` prints a summary that follows
``rpr3/schemas/sweep.json``.
"""

from __future__ import annotations

import argparse
import io
import math
import os
import sys
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from ..core.designs import NAMED
from ..core.numbers import positive_rational
from ..errors import InputError
from .common import GEOMETRY_HELP, emit, emit_json, geometry_option, integer_option, output_file, write_file

if TYPE_CHECKING:  # pragma: no cover
    from ..numeric.family import Family

__all__ = ["register", "COMMANDS"]

#: The longest timeout accepted (seconds).
MAX_TIMEOUT = 3600


def _seconds(text: str, option: str) -> float:
    value = positive_rational(text, option)
    if value > MAX_TIMEOUT:
        raise InputError(f"{option} must be at most {MAX_TIMEOUT} seconds, got {value}")
    return float(value)


def _family(args: argparse.Namespace) -> Family:
    """The family of a family file, or of the ``--re --im --k`` shorthand."""
    from ..numeric.family import MAX_DESIGNS, load_family, platform_c_family

    shorthand = [name for name in ("re", "im", "k") if getattr(args, name) is not None]
    if args.family is not None:
        if shorthand or args.geometry is not None:
            given = ", ".join("--" + n for n in [*shorthand, *(["geometry"] if args.geometry else [])])
            raise InputError(f"--family names the whole family: drop {given}")
        return load_family(args.family)
    if len(shorthand) != 3:
        raise InputError("give --family FILE, or all of --re LO HI, --im LO HI and --k K")
    k = integer_option(args.k, "--k", 2, math.isqrt(MAX_DESIGNS))
    named = args.geometry is None or args.geometry in NAMED
    base = (args.geometry or "paper") if named else geometry_option(args.geometry)
    return platform_c_family(base, args.re, args.im, k)


def _sweep(args: argparse.Namespace) -> None:
    """Run ``sweep``: check everything, then compute chunk by chunk and write."""
    from ..numeric.cluster import SweepAborted
    from ..numeric.features import FEATURES
    from ..numeric.sweep import MAX_LEGS, LegGrid, SweepSpec, sweep

    family = _family(args)
    n = integer_option(args.n, "--n", 2, MAX_LEGS)
    legs = LegGrid(args.sa, args.sb_range, args.sc_range, n)
    features = [f.strip() for f in args.features.split(",")] if args.features else ["shares", "max_modes"]
    if args.cusps:
        features.append("cusps")
    chunk = None if args.chunk_size is None else integer_option(args.chunk_size, "--chunk-size", 1, len(family))
    start = None
    if args.start_legs is not None or args.start_posture is not None:
        if args.start_legs is None:
            raise InputError("--start-posture needs --start-legs")
        start = (args.start_legs, integer_option(args.start_posture or "0", "--start-posture", 0, 5))
    spec = SweepSpec(family, legs, features, chunk, start)
    family.check()
    as_csv = args.out.lower().endswith(".csv")
    if as_csv:
        if args.resume:
            raise InputError("--resume needs a dataset folder for --out, not a CSV file")
        output_file(args.out, "--out", (".csv",))
    if args.svg:
        if len(family.parameters) != 2:
            raise InputError(f"--svg draws a family of two parameters, this one has {len(family.parameters)}")
        output_file(args.svg, "--svg", (".svg",))
        if not any(kind in ("int", "float") for f in spec.features for kind in FEATURES[f].columns.values()):
            raise InputError("--svg needs a numeric feature")
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    workers = min(cores, 2) if args.workers is None else integer_option(args.workers, "--workers", 0, cores)
    if args.scheduler is not None and args.workers is not None:
        raise InputError("--scheduler uses that cluster's workers: drop --workers")
    connect_timeout = _seconds(args.connect_timeout, "--connect-timeout")
    worker_timeout = _seconds(args.worker_timeout, "--worker-timeout")
    if not as_csv:
        from ..numeric.dataset import require_pyarrow

        require_pyarrow()
    started = time.monotonic()
    chunks_before: list[int] = []
    try:
        table = sweep(
            spec,
            None if as_csv else args.out,
            workers=0 if args.scheduler is not None else workers,
            scheduler=args.scheduler,
            resume=args.resume,
            connect_timeout=connect_timeout,
            worker_timeout=worker_timeout,
            argv=["rpr3", *sys.argv[1:]] if sys.argv else None,
            on_chunk=chunks_before.append,
        )
    except SweepAborted as err:
        raise SweepAborted(f"{err}; {len(chunks_before)} chunk(s) written this run, finish with --resume") from None
    if as_csv:
        write_file(args.out, table.to_csv())
    if args.svg:
        from ..plot.style import save_svg
        from ..plot.sweep import table_figure

        figure = io.BytesIO()
        save_svg(table_figure(table), figure)
        write_file(args.svg, figure.getvalue())
    computed = len(chunks_before)
    undecided = {
        name: sum(v is None for v in table.columns[name])
        for f in spec.features
        for name in FEATURES[f].columns
        if any(v is None for v in table.columns[name])
    }
    if args.json:
        emit_json(
            "sweep",
            {
                "family": family.to_dict(),
                "legs": legs.to_dict(),
                "features": list(spec.features),
                "start": spec.to_dict().get("start"),
                "out": args.out,
                "format": "csv" if as_csv else "parquet",
                "designs": len(table),
                "chunk_size": spec.chunk_size,
                "chunks": spec.chunks,
                "chunks_computed": computed,
                "chunks_resumed": spec.chunks - computed,
                "workers": None if args.scheduler is not None else workers,
                "scheduler": args.scheduler,
                "columns": list(spec.column_types()),
                "undecided": undecided,
                "seconds": round(time.monotonic() - started, 3),
            },
        )
        return
    resumed = f" ({spec.chunks - computed} already there)" if computed < spec.chunks else ""
    doubts = "; undecided: " + ", ".join(f"{k} {v}" for k, v in undecided.items()) if undecided else ""
    emit(f"wrote {args.out}: {len(table)} designs in {spec.chunks} chunk(s){resumed}{doubts}")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` subcommand."""
    text = (
        "features of every design of a family (a family file, or the platform joint c over a rectangle), "
        "into a Parquet dataset, serially or on Dask"
    )
    epilog = (
        "Bounds: at most 100000 designs and 1000 legs per axis (24 MB of legs a design in each worker). "
        "Progress on standard error when it is a terminal; SIGINT exits 130 and keeps the finished chunks "
        "(no partial file); --resume finishes the run. Exit 1 when the cluster is lost."
    )
    p = subparsers.add_parser("sweep", help=text, description=text[0].upper() + text[1:] + ".", epilog=epilog)
    p.set_defaults(subparser=p)
    fam = p.add_argument_group("the family (a file, or the shorthand --re --im --k)")
    fam.add_argument("--family", metavar="FILE", help="a family file (JSON; see rpr3.numeric.family)")
    fam.add_argument("--re", nargs=2, metavar=("LO", "HI"), help="shorthand: range of Re c")
    fam.add_argument("--im", nargs=2, metavar=("LO", "HI"), help="shorthand: range of Im c")
    fam.add_argument("--k", metavar="K", help="shorthand: designs per axis (2 to 316)")
    fam.add_argument("--geometry", metavar="G", help="shorthand: the base design; " + GEOMETRY_HELP)
    legs = p.add_argument_group("the legs of every design")
    legs.add_argument("--sa", required=True, metavar="S_A", help="the fixed first leg")
    legs.add_argument("--sb-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_b")
    legs.add_argument("--sc-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_c")
    legs.add_argument("--n", required=True, metavar="N", help="legs per axis of the grid (2 to 1000)")
    p.add_argument(
        "--features",
        metavar="LIST",
        help="comma-separated: shares, max_modes, cusps, shared_orientations, nodes, curve_length, "
        "mode_change (default: shares,max_modes)",
    )
    p.add_argument("--cusps", action="store_true", help="add cusps to the features")
    p.add_argument("--start-legs", nargs=3, metavar=("S_A", "S_B", "S_C"), help="mode_change: the legs it starts from")
    p.add_argument("--start-posture", metavar="K", help="mode_change: the start posture, in solve's order (default 0)")
    p.add_argument(
        "--out",
        "--csv",
        dest="out",
        required=True,
        metavar="OUT",
        help="a dataset folder (one Parquet file per chunk; its parent must exist), or F.csv for one table",
    )
    p.add_argument("--resume", action="store_true", help="keep the chunks already in the dataset OUT")
    p.add_argument("--svg", metavar="F.svg", help="the design-plane figure of a two-parameter family")
    run = p.add_argument_group("where it runs")
    run.add_argument(
        "--workers", metavar="W", help="local worker processes, 0 (serial) to the machine's cores (default: up to 2)"
    )
    run.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (tcp://host:8786) instead")
    run.add_argument("--chunk-size", metavar="C", help="designs per task (default: about 10 s of work)")
    run.add_argument("--connect-timeout", default="10", metavar="S", help="seconds to reach the scheduler (default 10)")
    run.add_argument(
        "--worker-timeout", default="60", metavar="S", help="seconds without any worker before giving up (default 60)"
    )
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of a line")


#: Subcommand name -> handler.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {"sweep": _sweep}
