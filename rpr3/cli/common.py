"""What every command shares: the parser class, the one ``error:`` line, options, output files, JSON echo.

A command handler raises :class:`~rpr3.errors.InputError` for bad input (exit 2
with the command's usage), :class:`~rpr3.errors.CertificationError` when a
proof could not be completed (exit 1); :func:`emit` and :func:`emit_json` write
standard output and turn a write failure into :class:`OutputError`, and
:func:`written` writes a file whole or not at all (exit 1 when that fails after
the work).  Every option is read by the package's grammar and checked before
any long computation: numbers (:func:`integer_option`, :func:`option`),
output files (:func:`output_format`: the folder exists and takes files, the
file is not a folder, FIFO or device), worker counts (:func:`workers_option`).
Long work shows a progress bar on a terminal (:func:`progress`, on standard error).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import stat
import sys
import tempfile
from collections.abc import Callable, Iterator, Sequence
from typing import Any, TypeVar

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
    "option",
    "integer_option",
    "workers_option",
    "output_format",
    "written",
    "progress",
]

_T = TypeVar("_T")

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
    """Standard output, or an output file, could not be written (after the work: exit 1)."""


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
        raise OutputError(f"cannot write to standard output: {err.strerror or err}") from None


def option(name: str, read: Callable[..., _T], *args: object) -> _T:
    """``read(*args)``, its :class:`~rpr3.errors.InputError` prefixed with the option's ``name``.

    Examples
    --------
    >>> from rpr3.core.numbers import positive_rational
    >>> option("--sa", positive_rational, "0")
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: --sa: value must be positive, got 0
    """
    try:
        return read(*args)
    except InputError as err:
        raise InputError(f"{name}: {err}") from None


def integer_option(text: str, name: str, low: int, high: int, why: str = "") -> int:
    """An integer option written in the digits 0-9, from ``low`` to ``high`` (``why`` says whence the bound).

    Examples
    --------
    >>> integer_option("64", "--n", 2, 2000)
    64
    >>> integer_option("1_000", "--n", 2, 2000)
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: --n must be an integer from 2 to 2000 written in the digits 0-9, got '1_000'
    """
    digits = text.strip(" ")
    value = int(digits) if digits.isascii() and digits.isdigit() and len(digits) <= 12 else None
    if value is None or not low <= value <= high:
        reason = f" ({why})" if why and value is not None else ""
        raise InputError(
            f"{name} must be an integer from {low} to {high} written in the digits 0-9, got {text!r:.40}{reason}"
        )
    return value


def workers_option(text: str | None, name: str = "--workers") -> int | None:
    """Threads for the batch kernel: an integer from 1 to the machine's processors; None when not given."""
    if text is None:
        return None
    cores = os.cpu_count() or 1
    return integer_option(text, name, 1, cores, f"this machine has {cores} processor{'s' if cores != 1 else ''}")


def output_format(path: str, name: str, formats: Sequence[str]) -> str:
    """The format of the output file ``path`` (its extension, one of ``formats``), after checking it can be made.

    Checked before any work: the extension, that the folder exists and takes
    a new file (one is made and removed), and that ``path`` is not a folder,
    FIFO, device or other special file.  The file is then written beside it
    and renamed over it, whole or not at all (:func:`written`), so an existing
    read-only file in a writable folder is replaced, as ``mv`` would.

    Examples
    --------
    >>> output_format("/tmp/map.csv", "--out", ("svg", "csv"))
    'csv'
    >>> output_format("/nonexistent/map.svg", "--out", ("svg", "csv"))
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: --out: folder '/nonexistent' does not exist (it is not created)
    """
    fmt = os.path.splitext(path)[1].lower().lstrip(".")
    if fmt not in formats:
        names = ", ".join("." + f for f in formats)
        raise InputError(f"{name}: cannot tell the format of {path!r:.80}: use a name ending in {names}")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"{name}: folder {folder!r:.80} does not exist (it is not created)")
    try:  # the test that counts: a file made there (permissions, a read-only mount, a full quota)
        tempfile.TemporaryFile(dir=folder).close()
    except OSError as err:
        raise InputError(f"{name}: folder {folder!r:.80} does not take new files: {err.strerror or err}") from None
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return fmt
    except OSError as err:
        raise InputError(f"{name}: cannot use {path!r:.80}: {err.strerror or err}") from None
    if not stat.S_ISREG(mode):
        raise InputError(f"{name}: {path!r:.80} exists and is not a regular file (a folder, FIFO or device)")
    return fmt


@contextlib.contextmanager
def written(path: str) -> Iterator[str]:
    """A temporary path beside ``path`` to write to; it becomes ``path`` only if the block succeeds.

    Interrupted (SIGINT) or failed, the temporary file is removed: there is
    never a partial file at ``path``.  A write that fails (a full disk)
    raises :class:`OutputError` (exit 1: the input was valid).
    """
    folder = os.path.dirname(os.path.abspath(path))
    try:
        fd, temporary = tempfile.mkstemp(prefix=".rpr3-", suffix=os.path.splitext(path)[1], dir=folder)
    except OSError as err:
        raise OutputError(f"cannot write {path!r:.80}: {err.strerror or err}") from None
    os.close(fd)
    try:
        yield temporary
        os.replace(temporary, path)
    except OSError as err:
        raise OutputError(f"cannot write {path!r:.80}: {err.strerror or err}") from None
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)


def progress(total: int, unit: str, desc: str) -> Any:
    """A progress bar on standard error when it is a terminal (tqdm), silent otherwise."""
    from tqdm import tqdm

    quiet = sys.stderr is None or not sys.stderr.isatty()
    return tqdm(total=total, unit=unit, desc=desc, disable=quiet, file=sys.stderr, leave=False, dynamic_ncols=True)


def geometry_option(spec: str | None) -> Geometry:
    """The ``--geometry`` option: a name, ``-`` (a JSON file on standard input) or a JSON file; the paper's if None."""
    return option("--geometry", _geometry, spec)


def _geometry(spec: str | None) -> Geometry:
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
