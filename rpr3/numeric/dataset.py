"""The Parquet dataset of a sweep: one file per chunk of designs, written as each chunk finishes.

A dataset is a folder::

    atlas/
      _sweep.json         the sweep (family, leg grid, features, chunk size, version)
                          and every command line that wrote to it
      part-00000.parquet  designs 0 .. chunk_size - 1
      part-00001.parquet  ...

Each part carries the same sweep description in its Parquet metadata (key
``rpr3.sweep``), so a part read alone says what it holds; the command lines
live in ``_sweep.json`` only, so a part's bytes depend on the sweep and the
chunk, not on the run that computed it.  A part is written to a hidden
temporary name and renamed into place, so a killed run leaves whole parts or
none.  pyarrow skips names starting with ``_`` or ``.``: ``pyarrow.parquet.
read_table("atlas")`` reads the designs.  pyarrow is needed here only (the
``sweep`` extra); CSV output needs nothing.

Examples
--------
>>> import tempfile, pathlib
>>> folder = pathlib.Path(tempfile.mkdtemp()) / "ds"
>>> store = Dataset(str(folder), {"sweep": 1}, {"design": "int", "x": "str"})
>>> store.check(resume=False)
>>> store.open(["rpr3", "sweep"])
set()
>>> store.write(0, {"design": [0, 1], "x": ["1/2", "1"]})
>>> store.open(["rpr3", "sweep", "--resume"]), read_dataset(str(folder))[1]["x"]
({0}, ['1/2', '1'])
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Mapping, Sequence
from typing import Any

from ..errors import InputError

__all__ = ["MANIFEST", "METADATA_KEY", "Dataset", "part_name", "read_dataset", "require_pyarrow", "arrow_table"]

#: The sweep's description and run log, beside the parts.
MANIFEST = "_sweep.json"
#: The key of the sweep's description in each part's Parquet metadata.
METADATA_KEY = b"rpr3.sweep"
_PART = re.compile(r"part-(\d{5,})\.parquet")


def part_name(chunk: int) -> str:
    """The file name of chunk number ``chunk``.

    Examples
    --------
    >>> part_name(7)
    'part-00007.parquet'
    """
    return f"part-{chunk:05d}.parquet"


def require_pyarrow() -> Any:
    """``pyarrow.parquet``, or one clear error when pyarrow is not installed."""
    try:
        import pyarrow.parquet as pq
    except ImportError:
        raise InputError(
            "a Parquet dataset needs pyarrow: pip install 'rpr3-gauss[sweep]' (or write a table with --out F.csv)"
        ) from None
    return pq


def arrow_table(columns: Mapping[str, list], types: Mapping[str, str], description: Mapping[str, Any]) -> Any:
    """``columns`` as a ``pyarrow.Table`` of the given column types, ``description`` in its metadata."""
    import pyarrow as pa

    kinds = {"int": pa.int64(), "float": pa.float64(), "str": pa.string(), "bool": pa.bool_()}
    schema = pa.schema(
        [pa.field(name, kinds[kind]) for name, kind in types.items()],
        metadata={METADATA_KEY: json.dumps(description, sort_keys=True)},
    )
    return pa.Table.from_pydict({name: columns[name] for name in types}, schema=schema)


class Dataset:
    """A sweep's dataset folder at ``path`` (see the module docstring).

    ``description`` is the sweep as JSON-ready data; ``types`` maps each column
    to ``"int"``, ``"float"``, ``"str"`` or ``"bool"`` (all nullable).
    """

    def __init__(self, path: str, description: Mapping[str, Any], types: Mapping[str, str]) -> None:
        self.path = path
        self.description = dict(description)
        self.types = dict(types)

    def _manifest(self) -> dict[str, Any] | None:
        try:
            with open(os.path.join(self.path, MANIFEST), encoding="utf-8") as fh:
                data = json.load(fh)
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as err:
            raise InputError(f"--out {self.path!r}: cannot read {MANIFEST}: {err}") from None
        if not isinstance(data, dict) or "sweep" not in data:
            raise InputError(f"--out {self.path!r}: {MANIFEST} is not a sweep's manifest")
        return data

    def check(self, resume: bool) -> None:
        """Refuse, before any work, a target that cannot be written or holds another sweep.

        A new dataset needs an existing, writable parent folder and a path that
        is absent or an empty folder; ``resume`` also accepts a dataset of the
        same sweep (its parts are then kept).
        """
        path = self.path
        parent = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(parent):
            raise InputError(f"--out: folder {parent!r} does not exist (it is not created)")
        if not os.path.exists(path):
            if not os.access(parent, os.W_OK | os.X_OK):
                raise InputError(f"--out: folder {parent!r} is not writable")
            return
        if not os.path.isdir(path):
            raise InputError(f"--out {path!r} exists and is not a folder (a dataset is a folder of Parquet files)")
        if not os.access(path, os.W_OK | os.X_OK):
            raise InputError(f"--out: folder {path!r} is not writable")
        entries = [e for e in os.listdir(path) if not e.startswith(".")]
        if not entries:
            return
        manifest = self._manifest()
        if manifest is None:
            raise InputError(f"--out {path!r} is a folder that holds no sweep; choose a new or empty folder")
        if not resume:
            raise InputError(f"--out {path!r} already holds a sweep: add --resume to finish it, or choose a new folder")
        if manifest["sweep"] != self.description:
            old = manifest["sweep"]
            differ = sorted(k for k in {*old, *self.description} if old.get(k) != self.description.get(k))
            raise InputError(f"--resume: {path!r} holds a different sweep (it differs in {', '.join(differ)})")

    def open(self, argv: Sequence[str]) -> set[int]:
        """Create the folder and manifest (logging ``argv``); the chunks already written."""
        os.makedirs(self.path, exist_ok=True)
        manifest = self._manifest() or {"sweep": self.description, "runs": []}
        manifest["runs"].append({"argv": list(argv)})
        _replace(os.path.join(self.path, MANIFEST), (json.dumps(manifest, indent=2, sort_keys=True) + "\n").encode())
        done = set()
        for entry in os.listdir(self.path):
            if entry.startswith(".part-"):  # a write cut short by a kill
                os.unlink(os.path.join(self.path, entry))
            elif match := _PART.fullmatch(entry):
                done.add(int(match[1]))
        return done

    def write(self, chunk: int, columns: Mapping[str, list]) -> None:
        """Write chunk ``chunk`` (its rows as ``columns``) atomically."""
        pq = require_pyarrow()
        table = arrow_table(columns, self.types, self.description)
        final = os.path.join(self.path, part_name(chunk))
        temporary = os.path.join(self.path, "." + part_name(chunk) + ".tmp")
        try:
            pq.write_table(table, temporary)
            os.replace(temporary, final)
        except BaseException:
            if os.path.exists(temporary):
                os.unlink(temporary)
            raise


def _replace(path: str, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename (never a partial file)."""
    folder, name = os.path.split(path)
    temporary = os.path.join(folder, "." + name + ".tmp")
    try:
        with open(temporary, "wb") as fh:
            fh.write(data)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def read_dataset(path: str) -> tuple[dict[str, Any], dict[str, list]]:
    """``(description, columns)`` of the dataset at ``path``: its rows in design order.

    Raises
    ------
    InputError
        If ``path`` holds no sweep.
    """
    pq = require_pyarrow()
    try:
        with open(os.path.join(path, MANIFEST), encoding="utf-8") as fh:
            description = json.load(fh)["sweep"]
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise InputError(f"{path!r} is not a sweep dataset: {err}") from None
    parts = sorted(e for e in os.listdir(path) if _PART.fullmatch(e))
    import pyarrow as pa

    tables = [pq.read_table(os.path.join(path, p)) for p in parts]
    if not tables:
        return description, {}
    table = pa.concat_tables(tables).sort_by("design")
    return description, table.to_pydict()
