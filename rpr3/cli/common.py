"""What every command shares: the parser class, the one ``error:`` line, output, geometry, JSON echo.

A command handler raises :class:`~rpr3.errors.InputError` for bad input (exit 2
with the command's usage), :class:`~rpr3.errors.CertificationError` when a
proof could not be completed (exit 1); :func:`emit` and :func:`emit_json` write
standard output and turn a write failure into :class:`OutputError`.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from typing import Any

from ..core.designs import NAMED, as_geometry
from ..core.geometry import MAX_GEOMETRY_FILE_BYTES, Geometry, geometry_from_json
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
    "integer_option",
    "output_file",
    "write_file",
    "Progress",
]

#: Decimals of every angle (degrees) and coordinate printed by ``solve``, ``count`` and ``map``.
DECIMALS = 4
#: ``map`` output formats, chosen by the file's extension.
FIGURE_FORMATS = ("svg", "png", "pdf")
_MAX_MESSAGE = 300
GEOMETRY_HELP = (
    f'a JSON file {{"base": {{"A","B","C"}}, "platform": {{"a","b","c"}}}}, '
    f"- to read it from standard input, or a name: {', '.join(NAMED)} (default: paper)"
)


class UsageError(InputError):
    """A command line argparse refused; carries the parser whose usage to show."""

    def __init__(self, message: str, parser: argparse.ArgumentParser) -> None:
        super().__init__(message)
        self.parser = parser


class OutputError(Exception):
    """Standard output (or, with ``path`` set, an output file) could not be written."""

    def __init__(self, message: str, path: str | None = None) -> None:
        super().__init__(message)
        self.path = path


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
        return as_geometry("paper")
    if spec == "-":
        if sys.stdin is None:
            raise InputError("--geometry -: standard input is closed")
        try:
            raw = sys.stdin.buffer.read(MAX_GEOMETRY_FILE_BYTES + 1)
        except OSError as err:
            raise InputError(f"cannot read standard input: {err.strerror or err}") from None
        return geometry_from_json(raw, "standard input")
    return as_geometry(spec)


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


def integer_option(text: str, name: str, lo: int, hi: int) -> int:
    """An integer option written in ASCII digits, from ``lo`` to ``hi`` (refused otherwise, before any work)."""
    if not (text.isascii() and text.isdigit() and len(text) <= 12):
        raise InputError(f"{name} must be an integer written in the digits 0-9, got {text!r:.40}")
    value = int(text)
    if not lo <= value <= hi:
        raise InputError(f"{name} must be from {lo} to {hi}, got {value}")
    return value


def output_file(path: str, name: str, suffixes: Sequence[str]) -> str:
    """The suffix of an output file, after checking it can be written: its folder exists, it is not special.

    Checked before any long work, so a bad path never costs the computation.
    """
    suffix = os.path.splitext(path)[1].lower()
    if suffix not in suffixes:
        raise InputError(f"{name} {path!r:.80}: the name must end in {', '.join(suffixes)}")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"{name}: folder {folder!r:.80} does not exist (it is not created)")
    if not os.access(folder, os.W_OK):
        raise InputError(f"{name}: folder {folder!r:.80} is not writable")
    if os.path.exists(path) and not os.path.isfile(path):
        raise InputError(f"{name} {path!r:.80} exists and is not a regular file")
    return suffix


def write_file(path: str, data: str | bytes) -> None:
    """Write ``path`` whole or not at all (a temporary file renamed over it)."""
    tmp = f"{path}.{os.getpid()}.tmp"
    try:
        with open(tmp, "wb") as fh:
            fh.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.replace(tmp, path)
    except OSError as err:
        raise OutputError(f"cannot write {path!r}: {err.strerror or err}", path) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


class Progress:
    """A progress bar on standard error (tqdm), shown only when standard error is a terminal."""

    def __init__(self, what: str) -> None:
        self.bar: Any = None
        try:
            tty = sys.stderr.isatty()
        except (AttributeError, ValueError):  # no standard error, or a closed one
            tty = False
        if tty:
            from tqdm import tqdm

            self.bar = tqdm(total=1000, desc=what, file=sys.stderr, leave=False, bar_format="{l_bar}{bar}| {elapsed}")

    def __call__(self, fraction: float) -> None:
        if self.bar is not None:
            self.bar.update(int(1000 * fraction) - self.bar.n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
