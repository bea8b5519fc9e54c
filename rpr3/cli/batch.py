"""``batch``: many leg triples of one design, from a CSV or Parquet table to another, exact counts.

Every triple is read by the package's grammar and solved by the compiled
batch solver (:mod:`rpr3.numeric.batch`) in chunks; the rows its kernel
doubts, and the rows whose legs no double holds (``1/3``), are re-solved
exactly from the legs as given, so every count (and with ``--postures``
every posture of a re-solved row) is exact.  The output table has the input's
leg columns as given, ``count`` (``-1``: infinitely many postures) and
``resolved``, with ``--postures`` the postures' columns
(:meth:`rpr3.numeric.solution.BatchSolution.columns`); the geometry and the
command line are in its metadata (:mod:`rpr3.cli.tables`).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence
from typing import Any

from ..core.numbers import positive_double
from ..errors import InputError
from .common import (
    GEOMETRY_HELP,
    Progress,
    emit,
    emit_json,
    geometry_option,
    integer_option,
    output_file,
    threads_option,
    written,
)
from .tables import TABLE_FORMATS, TableWriter, count_rows, read_legs, table_format, table_metadata

__all__ = ["register", "COMMANDS", "DEFAULT_CHUNK", "MAX_CHUNK"]

#: Rows per chunk, read, solved and written together (about 1 KB of memory a row with postures).
DEFAULT_CHUNK = 65_536
#: The largest chunk (about 1 GB with postures).
MAX_CHUNK = 1_000_000


def _floats(rows: list[Sequence[object]], first: int) -> tuple[Any, list[int], list[Sequence[object]]]:
    """The legs as doubles, and the rows (with their exact legs) whose doubles are not the values given."""
    import numpy as np

    legs = np.empty((len(rows), 3))
    inexact: list[int] = []
    exact: list[Sequence[object]] = []
    for i, row in enumerate(rows):
        values = []
        for k, value in enumerate(row):
            if value is None:
                raise InputError(f"--in: data row {first + i + 1}, s_{'abc'[k]}: missing")
            values.append(positive_double(value, f"--in: data row {first + i + 1}, s_{'abc'[k]}"))
        legs[i] = [x for x, _ in values]
        if any(e is not None for _, e in values):
            inexact.append(i)
            exact.append([x if e is None else e for x, e in values])
    return legs, inexact, exact


def _batch(args: argparse.Namespace) -> None:
    """Run ``batch``: check every option, then stream the table through the solver."""
    geometry = geometry_option(args.geometry)
    source_format = table_format(args.source, "--in")
    fmt = output_file(args.out, "--out", tuple("." + f for f in TABLE_FORMATS)).lstrip(".")
    threads = threads_option(args.threads)
    chunk = integer_option(args.chunk, "--chunk", 1, MAX_CHUNK, "rows held in memory at once")
    chunks = read_legs(args.source, source_format, chunk)
    import numpy as np

    from ..numeric.batch import count_batch_resolved, solve_batch
    from ..numeric.limits import CONTINUUM, MAX_POSTURES
    from ..numeric.resolve import resolve_rows

    metadata = table_metadata(
        "batch", args.argv, geometry=geometry.to_dict(), postures=args.postures, count_continuum=CONTINUUM
    )
    histogram = np.zeros(MAX_POSTURES + 1, dtype=np.int64)
    rows_done = resolved = continuum = 0
    with (
        written(args.out) as temporary,
        TableWriter(temporary, fmt, metadata) as table,
        Progress("batch", count_rows(args.source, source_format), "triple") as bar,
    ):
        for first, rows in chunks:
            legs, inexact, exact = _floats(rows, first)
            if args.postures:
                solution = solve_batch(legs, threads=threads, geometry=geometry)
            else:
                count, flags = count_batch_resolved(legs, threads=threads, geometry=geometry)
                solution = _counts(legs, count, flags, geometry)
            resolve_rows(solution, inexact, exact, geometry)
            columns = solution.columns(args.postures)
            for k, name in enumerate(("s_a", "s_b", "s_c")):
                columns[name] = _given([row[k] for row in rows])
            table.write(columns)
            finite = solution.count[solution.count >= 0]
            histogram += np.bincount(finite, minlength=MAX_POSTURES + 1)
            rows_done += len(rows)
            resolved += int(solution.resolved.sum())
            continuum += int((solution.count == CONTINUUM).sum())
            bar.add(len(rows))
    summary = {str(k): int(v) for k, v in enumerate(histogram)}
    if args.json:
        emit_json(
            "batch",
            {
                "geometry": geometry.to_dict(),
                "in": args.source,
                "out": args.out,
                "format": fmt,
                "postures": args.postures,
                "rows": rows_done,
                "counts": summary,
                "resolved": resolved,
                "continuum": continuum,
            },
        )
        return
    shares = ", ".join(f"{k}: {v}" for k, v in summary.items() if v)
    extra = f", infinitely many: {continuum}" if continuum else ""
    emit(f"wrote {args.out}: {rows_done} triples, {resolved} re-solved exactly; real postures -> rows {shares}{extra}")


def _counts(legs: Any, count: Any, flags: Any, geometry: Any) -> Any:
    """A counts-only :class:`~rpr3.numeric.solution.BatchSolution` (no posture arrays)."""
    import numpy as np

    from ..numeric.limits import CONTINUUM, MAX_POSTURES
    from ..numeric.solution import BatchSolution

    none = np.empty((0, MAX_POSTURES))
    return BatchSolution(
        legs, count, none, none, none, none, none.astype(complex), none, flags, count == CONTINUUM, geometry
    )


def _given(values: list[object]) -> Any:
    """A leg column as the input held it: doubles as doubles, text (``"7/2"``) as text."""
    import numpy as np

    if all(isinstance(v, float) for v in values):
        return np.array(values, dtype=float)
    return np.array([str(v) for v in values], dtype=object)


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``batch`` subcommand."""
    text = "many leg triples from a CSV or Parquet table: exact counts (and postures) into another table"
    p = subparsers.add_parser(
        "batch",
        help=text,
        description=text[0].upper() + text[1:] + ".  Bounded work: about 2-20 us a triple on the compiled "
        "solver, plus about 1-10 ms for each triple re-solved exactly (those within about 1e-11 of a "
        "singular configuration, and those whose legs no double holds); a progress bar on a terminal; "
        "Ctrl-C stops it, leaving no output file.",
        epilog="The input needs the columns s_a, s_b, s_c (a CSV header row; '#' lines are skipped; other "
        "columns are ignored); each value is a positive rational such as 2, 7/2 or 2.5.  A malformed "
        "value stops the run (exit 2) and no output is written.  The output has s_a, s_b, s_c as given, "
        "count (-1: infinitely many postures) and resolved (re-solved exactly), with --postures for "
        "each k of 1..6 alpha_k, theta_a_k, theta_b_k, theta_c_k (degrees), o_a_x_k ... o_c_y_k "
        "(platform joints) and residual_k, empty (NaN) past count.  Parquet needs pyarrow "
        "(pip install 'rpr3-gauss[data]').",
    )
    p.set_defaults(subparser=p)
    p.add_argument("--in", dest="source", required=True, metavar="IN", help="the legs: a .csv or .parquet file")
    p.add_argument(
        "--out", required=True, metavar="OUT", help="the result, .csv or .parquet; its folder must exist"
    )
    p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
    p.add_argument("--postures", action="store_true", help="write every posture too, not only the counts")
    p.add_argument("--threads", metavar="N", help="threads of the compiled solver (default: every processor)")
    p.add_argument(
        "--chunk",
        metavar="ROWS",
        default=str(DEFAULT_CHUNK),
        help=f"rows per chunk, read, solved and written together (default {DEFAULT_CHUNK}, at most {MAX_CHUNK})",
    )
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of a line")


#: Subcommand name -> handler.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {"batch": _batch}
