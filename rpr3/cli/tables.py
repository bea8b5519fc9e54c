"""Tables in and out of the command line: CSV (always) and Parquet (with pyarrow, the ``data`` extra).

A table written here carries what produced it: the command line, the package
version and the geometry, as JSON -- in a CSV, as ``#`` comment lines before
the header row (``pandas.read_csv(path, comment="#")`` reads past them); in
Parquet, as the schema's key-value metadata.  Columns are written chunk by
chunk (:class:`TableWriter`), so a table of any length needs the memory of one
chunk; floats are written in their shortest exact form (``repr``) and NaN as
an empty CSV field.  Reading (:func:`read_legs`) streams the three leg
columns ``s_a, s_b, s_c`` of a CSV (header row; ``#`` lines skipped) or a
Parquet file in chunks, every value read by the package's grammar.
"""

from __future__ import annotations

import csv
import json
import os
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

from .._version import __version__
from ..core.geometry import read_regular_file
from ..errors import InputError, require

__all__ = [
    "TABLE_FORMATS",
    "LEG_COLUMNS",
    "table_metadata",
    "table_format",
    "TableWriter",
    "read_legs",
    "count_rows",
]

#: Table formats by file extension.
TABLE_FORMATS = ("csv", "parquet")
#: The columns of leg triples, in and out.
LEG_COLUMNS = ("s_a", "s_b", "s_c")


def table_metadata(command: str, argv: Sequence[str], **fields: object) -> dict[str, str]:
    """The ``rpr3`` metadata of a table: version, command line ``argv`` and ``fields``, as one JSON string.

    Examples
    --------
    >>> sorted(json.loads(table_metadata("map", ["map", "--n", "4"], n=4)["rpr3"]))
    ['command', 'command_line', 'n', 'version']
    """
    record = {"version": __version__, "command": command, "command_line": list(argv), **fields}
    return {"rpr3": json.dumps(record, separators=(",", ":"))}


def _text(values: Any) -> list[str]:
    """One column as CSV fields: floats by ``repr`` (NaN empty), the rest by ``str``."""
    import numpy as np

    array = np.asarray(values)
    if array.dtype.kind == "f":
        return ["" if x != x else repr(x) for x in array.tolist()]
    if array.dtype.kind == "b":
        return ["true" if x else "false" for x in array.tolist()]
    return [str(x) for x in array.tolist()]


class TableWriter:
    """Columns written chunk by chunk to ``path`` as CSV or Parquet, with ``metadata`` (a context manager)."""

    def __init__(self, path: str, fmt: str, metadata: Mapping[str, str]) -> None:
        self.path, self.fmt, self.metadata = path, fmt, dict(metadata)
        self._csv: Any = None
        self._parquet: Any = None
        self._file: Any = None
        self._header = False

    def __enter__(self) -> TableWriter:
        if self.fmt == "parquet":
            require("pyarrow.parquet", "Parquet files", "data")
        else:
            self._file = open(self.path, "w", newline="", encoding="utf-8")
            for key, value in self.metadata.items():
                self._file.write(f"# {key}: {value}\n")
            self._csv = csv.writer(self._file, lineterminator="\n")
        return self

    def write(self, columns: Mapping[str, Any]) -> None:
        """Append rows: ``columns`` maps each column name to its values (equal lengths, the same names every time)."""
        if self.fmt == "parquet":
            import pyarrow as pa
            import pyarrow.parquet as pq

            table = pa.table(dict(columns)).replace_schema_metadata(self.metadata)
            if self._parquet is None:
                self._parquet = pq.ParquetWriter(self.path, table.schema)
            self._parquet.write_table(table)
            return
        if not self._header:
            self._csv.writerow(list(columns))
            self._header = True
        self._csv.writerows(zip(*(_text(v) for v in columns.values())))

    def __exit__(self, *exc: object) -> None:
        if self._parquet is not None:
            self._parquet.close()
        if self._file is not None:
            self._file.close()


def count_rows(path: str, fmt: str) -> int:
    """The number of data rows of a leg table (for the progress bar; a CSV's lines, less header and comments)."""
    if fmt == "parquet":
        pq: Any = require("pyarrow.parquet", "Parquet files", "data")
        return int(pq.ParquetFile(path).metadata.num_rows)
    rows = -1  # the header
    with open(path, "rb") as fh:
        for line in fh:
            rows += bool(line.strip()) and not line.startswith(b"#")
    return max(rows, 0)


def read_legs(path: str, fmt: str, chunk: int, name: str = "--in") -> Iterator[tuple[int, list[Sequence[object]]]]:
    """``(first row, rows)`` chunks of the leg columns of a CSV or Parquet table, values as stored.

    Raises
    ------
    InputError
        If ``path`` is not a regular readable file, or lacks a column ``s_a``, ``s_b`` or ``s_c``.
    """
    read_regular_file(path, 0, f"{name} file")  # a FIFO, device or folder is refused at once, before any work
    return _parquet_legs(path, chunk, name) if fmt == "parquet" else _csv_legs(path, chunk, name)


def _parquet_legs(path: str, chunk: int, name: str) -> Iterator[tuple[int, list[Sequence[object]]]]:
    pq: Any = require("pyarrow.parquet", "Parquet files", "data")
    try:
        source = pq.ParquetFile(path)
    except Exception as err:  # pyarrow raises its own ArrowInvalid for a file that is not Parquet
        raise InputError(f"{name}: {path!r:.80} is not a Parquet file ({str(err)[:120]})") from None
    missing = [c for c in LEG_COLUMNS if c not in source.schema_arrow.names]
    if missing:
        raise InputError(f"{name}: {path!r:.80} has no column {', '.join(missing)} (needs s_a, s_b, s_c)")
    first = 0
    for batch in source.iter_batches(batch_size=chunk, columns=list(LEG_COLUMNS)):
        columns = [batch.column(c).to_pylist() for c in LEG_COLUMNS]
        rows: list[Sequence[object]] = list(zip(*columns))
        yield first, rows
        first += len(rows)


def _csv_legs(path: str, chunk: int, name: str) -> Iterator[tuple[int, list[Sequence[object]]]]:
    with open(path, newline="", encoding="utf-8", errors="strict") as fh:
        lines = (line for line in fh if line.strip() and not line.startswith("#"))
        reader = csv.reader(lines)
        try:
            header = next(reader)
        except StopIteration:
            raise InputError(f"{name}: {path!r:.80} is empty (needs a header row s_a,s_b,s_c)") from None
        except (UnicodeDecodeError, csv.Error) as err:
            raise InputError(f"{name}: {path!r:.80} is not a UTF-8 CSV file ({str(err)[:100]})") from None
        header = [h.strip() for h in header]
        missing = [c for c in LEG_COLUMNS if c not in header]
        if missing:
            raise InputError(f"{name}: {path!r:.80} has no column {', '.join(missing)} in its header row")
        where = [header.index(c) for c in LEG_COLUMNS]
        first, rows = 0, list[Sequence[object]]()
        try:
            for row in reader:
                if len(row) != len(header):
                    raise InputError(
                        f"{name}: data row {first + len(rows) + 1} has {len(row)} fields, the header {len(header)}"
                    )
                rows.append([row[k] for k in where])
                if len(rows) == chunk:
                    yield first, rows
                    first, rows = first + len(rows), []
        except (UnicodeDecodeError, csv.Error) as err:
            raise InputError(f"{name}: {path!r:.80} is not a UTF-8 CSV file ({str(err)[:100]})") from None
        if rows:
            yield first, rows


def table_format(path: str, name: str) -> str:
    """The table format of an input file by its extension."""
    fmt = os.path.splitext(path)[1].lower().lstrip(".")
    if fmt not in TABLE_FORMATS:
        raise InputError(f"{name}: cannot tell the format of {path!r:.80}: use a name ending in .csv or .parquet")
    return fmt
