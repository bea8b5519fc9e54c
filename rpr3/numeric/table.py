"""A sweep's results as a table: its rows as columns, with the sweep's description, as CSV, Arrow or Parquet.

:func:`~rpr3.numeric.sweep.sweep` returns a :class:`SweepTable`;
:func:`read_sweep` reads one back from the Parquet dataset a sweep wrote
(:mod:`rpr3.numeric.dataset`).  The columns and their types follow from the
description (:func:`~rpr3.numeric.features.sweep_columns`), so a table read
back types its columns as the sweep that wrote it did.

Examples
--------
>>> table = SweepTable({"family": {"parameters": {"x": {}}}, "features": ["max_modes"]},
...                    {"design": [0, 1], "x": ["1", "2"], "x_index": [0, 1], "max_modes": [4, 6]})
>>> len(table), table.types()["max_modes"], table.axis("x").tolist()
(2, 'int', [1.0, 2.0])
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np

from ..errors import InputError
from .dataset import arrow_table, read_dataset, require_pyarrow
from .features import sweep_columns

__all__ = ["SweepTable", "read_sweep"]


@dataclass(frozen=True)
class SweepTable:
    """A sweep's rows as columns (name -> list, in design order), with the sweep's description."""

    description: dict[str, Any]
    columns: dict[str, list]

    def __len__(self) -> int:
        return len(self.columns.get("design", ()))

    def to_csv(self) -> str:
        """CSV text: a first line ``# rpr3 sweep`` and the description as JSON, then the header and rows."""
        out = io.StringIO()
        out.write("# rpr3 sweep " + json.dumps(self.description, sort_keys=True) + "\n")
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(self.columns)
        writer.writerows(zip(*self.columns.values()))
        return out.getvalue()

    def types(self) -> dict[str, str]:
        """Each column's type, as the sweep's description defines it."""
        return dict(sweep_columns(list(self.description["family"]["parameters"]), self.description["features"]))

    def to_arrow(self) -> Any:
        """The table as a ``pyarrow.Table`` (needs pyarrow), the description in its metadata."""
        require_pyarrow()
        return arrow_table(self.columns, self.types(), self.description)

    def to_parquet(self, path: str) -> None:
        """Write the table as one Parquet file (needs pyarrow), the description in its metadata."""
        require_pyarrow().write_table(self.to_arrow(), path)

    def grid(self, column: str) -> np.ndarray:
        """``column`` of a two-parameter family as an array ``[j, i]`` (``i`` the first parameter's index).

        Nulls become NaN.
        """
        names = list(self.description["family"]["parameters"])
        if len(names) != 2:
            raise InputError(f"a grid needs a family of two parameters, this one has {len(names)}")
        rows, cols = (self.columns[f"{n}_index"] for n in names[::-1])
        out = np.full((max(rows) + 1, max(cols) + 1), np.nan)
        for j, i, v in zip(rows, cols, self.columns[column]):
            out[j, i] = np.nan if v is None else float(v)
        return out

    def axis(self, parameter: str) -> np.ndarray:
        """The values of ``parameter`` by its index, as floats."""
        pairs = dict(zip(self.columns[f"{parameter}_index"], self.columns[parameter]))
        return np.array([float(Fraction(pairs[k])) for k in sorted(pairs)])


def read_sweep(path: str) -> SweepTable:
    """The :class:`SweepTable` of a dataset folder written by :func:`~rpr3.numeric.sweep.sweep`."""
    description, columns = read_dataset(path)
    return SweepTable(description, columns)
