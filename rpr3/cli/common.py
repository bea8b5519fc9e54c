"""What every command shares: the parser class, the one ``error:`` line, output, geometry, JSON echo.

A command handler raises :class:`~rpr3.errors.InputError` for bad input (exit 2
with the command's usage), :class:`~rpr3.errors.CertificationError` when a
proof could not be completed (exit 1); :func:`emit` and :func:`emit_json` write
standard output and turn a write failure into :class:`OutputError`.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import Any

from ..core.designs import DESIGNS, geometry_named
from ..core.geometry import GEOMETRIES, MAX_GEOMETRY_FILE_BYTES, Geometry, geometry_from_json, load_geometry
from ..errors import InputError
from ..schemas import SCHEMA_VERSION

__all__ = [
    "DECIMALS",
    "FIGURE_FORMATS",
    "GEOMETRY_HELP",
    "UsageError",
    "OutputError",
    "Parser",
    "clean",
    "emit",
    "emit_json",
    "geometry_option",
    "inputs",
    "fixed",
    "point",
]

#: Decimals of every angle (degrees) and coordinate printed by ``solve``, ``count`` and ``map``.
DECIMALS = 4
#: ``map`` output formats, chosen by the file's extension.
FIGURE_FORMATS = ("svg", "png", "pdf")
_MAX_MESSAGE = 300
_GEOMETRY_NAMES = (*GEOMETRIES, *DESIGNS)
GEOMETRY_HELP = (
    f'a JSON file {{"base": {{"A","B","C"}}, "platform": {{"a","b","c"}}}}, '
    f"- to read it from standard input, or a name: {', '.join(_GEOMETRY_NAMES)} (default: paper)"
)


class UsageError(InputError):
    """A command line argparse refused; carries the parser whose usage to show."""

    def __init__(self, message: str, parser: argparse.ArgumentParser) -> None:
        super().__init__(message)
        self.parser = parser


class OutputError(Exception):
    """Standard output could not be written."""


class Parser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose refusals raise :class:`UsageError` (one ``error:`` line, exit 2)."""

    def error(self, message: str) -> None:  # type: ignore[override]  # usage + one line, exit 2
        """Raise :class:`UsageError` with ``message`` instead of printing and exiting."""
        raise UsageError(message, self)


def clean(message: str) -> str:
    """``message`` with control characters escaped and its length bounded."""
    text = "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in message)
    return text if len(text) <= _MAX_MESSAGE else text[: _MAX_MESSAGE - 3] + "..."


def emit(text: str) -> None:
    """Write one line to standard output; a failed write raises :class:`OutputError`."""
    try:
        sys.stdout.write(text + "\n")
    except BrokenPipeError:
        raise
    except OSError as err:
        raise OutputError(err.strerror or str(err)) from None


def geometry_option(spec: str | None) -> Geometry:
    """The ``--geometry`` option: a name, ``-`` (a JSON file on standard input) or a JSON file; the paper's if None."""
    if spec is None:
        return geometry_named("paper")
    if spec == "-":
        if sys.stdin is None:
            raise InputError("--geometry -: standard input is closed")
        try:
            raw = sys.stdin.buffer.read(MAX_GEOMETRY_FILE_BYTES + 1)
        except OSError as err:
            raise InputError(f"cannot read standard input: {err.strerror or err}") from None
        return geometry_from_json(raw, "standard input")
    if spec in _GEOMETRY_NAMES:
        return geometry_named(spec)
    return load_geometry(spec)


def emit_json(command: str, payload: dict[str, object]) -> None:
    """Print ``payload`` as the JSON of ``command``: the schema version and command name first."""
    emit(json.dumps({"schema_version": SCHEMA_VERSION, "command": command, **payload}, indent=2))


def inputs(legs: Sequence[object], geometry: Geometry) -> dict[str, object]:
    """The echo of a question in the JSON output: legs as exact strings, the geometry as a dict."""
    return {"legs": [str(s) for s in legs], "geometry": geometry.to_dict()}


def fixed(x: float) -> str:
    """``x`` with :data:`DECIMALS` decimals."""
    return f"{x:.{DECIMALS}f}"


def point(z: Any) -> str:
    """A point of the plane as ``(x, y)`` with :data:`DECIMALS` decimals."""
    z = complex(z)
    return f"({fixed(z.real)}, {fixed(z.imag)})"
