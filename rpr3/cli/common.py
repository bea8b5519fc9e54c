"""What every command shares: the parser class, the one ``error:`` line, options, output files, JSON echo.

A command handler raises :class:`~rpr3.errors.InputError` for bad input (exit 2
with the command's usage), :class:`~rpr3.errors.CertificationError` when a
proof could not be completed (exit 1); :func:`emit` and :func:`emit_json` write
standard output and turn a write failure into :class:`OutputError`, and
:func:`written` and :func:`write_file` write a file whole or not at all (exit
1 when that fails after the work).  Every option is read by the package's
grammar and checked before any long computation: numbers
(:func:`integer_option`, :func:`option`), output files (:func:`output_file`:
the folder exists and takes files, the file is not a folder, FIFO or device),
worker counts (:func:`workers_option`).  Long work shows a progress bar on a
terminal (:class:`Progress`, on standard error).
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

from ..core.designs import NAMED, as_geometry
from ..core.geometry import MAX_GEOMETRY_FILE_BYTES, Geometry, geometry_from_json
from ..errors import InputError, Rpr3Error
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
    "output_file",
    "written",
    "write_file",
    "Progress",
]

_T = TypeVar("_T")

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


class OutputError(Rpr3Error):
    """Standard output (or, with ``path`` set, an output file) could not be written (after the work: exit 1)."""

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


def workers_option(text: str | None, name: str = "--workers") -> int | None:
    """Threads for the batch kernel: an integer from 1 to the machine's processors; None when not given."""
    if text is None:
        return None
    cores = os.cpu_count() or 1
    return integer_option(text, name, 1, cores, f"this machine has {cores} processor{'s' if cores != 1 else ''}")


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
        raise OutputError(f"cannot write {path!r:.80}: {err.strerror or err}", path) from None
    os.close(fd)
    try:
        yield temporary
        os.replace(temporary, path)
    except OSError as err:
        raise OutputError(f"cannot write {path!r:.80}: {err.strerror or err}", path) from None
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)


def geometry_option(spec: str | None) -> Geometry:
    """The ``--geometry`` option: a name, ``-`` (a JSON file on standard input) or a JSON file; the paper's if None."""
    return option("--geometry", _geometry, spec)


def _geometry(spec: str | None) -> Geometry:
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


def integer_option(text: str, name: str, lo: int, hi: int, why: str = "") -> int:
    """An integer option written in ASCII digits, from ``lo`` to ``hi`` (refused otherwise, before any work).

    ``why`` says whence the bound, in the error.

    Examples
    --------
    >>> integer_option("64", "--n", 2, 2000)
    64
    >>> integer_option("1_000", "--n", 2, 2000)
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: --n must be an integer written in the digits 0-9, got '1_000'
    """
    if not (text.isascii() and text.isdigit() and len(text) <= 12):
        raise InputError(f"{name} must be an integer written in the digits 0-9, got {text!r:.40}")
    value = int(text)
    if not lo <= value <= hi:
        raise InputError(f"{name} must be from {lo} to {hi}, got {value}" + (f" ({why})" if why else ""))
    return value


def output_file(path: str, name: str, suffixes: Sequence[str]) -> str:
    """The suffix of an output file (one of ``suffixes``), after checking it can be written.

    Checked before any long work, so a bad path never costs the
    computation: the suffix, that the folder exists and takes a new file (one
    is made and removed: permissions, a read-only mount, a full quota), and
    that ``path`` is not a folder, FIFO, device or other special file.  The
    file is then written beside it and renamed over it, whole or not at all
    (:func:`written`), so an existing read-only file in a writable folder is
    replaced, as ``mv`` would.

    Examples
    --------
    >>> output_file("/tmp/map.CSV", "--out", (".svg", ".csv"))
    '.csv'
    >>> output_file("/nonexistent/map.svg", "--out", (".svg", ".csv"))
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: --out: folder '/nonexistent' does not exist (it is not created)
    """
    suffix = os.path.splitext(path)[1].lower()
    if suffix not in suffixes:
        raise InputError(f"{name} {path!r:.80}: the name must end in {', '.join(suffixes)}")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"{name}: folder {folder!r:.80} does not exist (it is not created)")
    try:
        tempfile.TemporaryFile(dir=folder).close()
    except OSError as err:
        raise InputError(f"{name}: folder {folder!r:.80} does not take new files: {err.strerror or err}") from None
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return suffix
    except OSError as err:
        raise InputError(f"{name}: cannot use {path!r:.80}: {err.strerror or err}") from None
    if not stat.S_ISREG(mode):
        raise InputError(f"{name} {path!r:.80} exists and is not a regular file (a folder, FIFO or device)")
    return suffix


def write_file(path: str, data: str | bytes) -> None:
    """Write ``path`` whole or not at all (:func:`written`)."""
    with written(path) as temporary, open(temporary, "wb") as fh:
        fh.write(data.encode("utf-8") if isinstance(data, str) else data)


class Progress:
    """A progress bar on standard error (tqdm), shown only when standard error is a terminal.

    Called with the fraction done; ``total`` and ``unit`` make it count items
    (``bar.add(k)``) instead.  A context manager, or closed with :meth:`close`.
    """

    def __init__(self, what: str, total: int | None = None, unit: str = "it") -> None:
        self.bar: Any = None
        self.total = total
        try:
            tty = sys.stderr.isatty()
        except (AttributeError, ValueError):  # no standard error, or a closed one
            tty = False
        if tty:
            from tqdm import tqdm

            if total is None:
                self.bar = tqdm(
                    total=1000, desc=what, file=sys.stderr, leave=False, bar_format="{l_bar}{bar}| {elapsed}"
                )
            else:
                self.bar = tqdm(total=total, desc=what, unit=unit, file=sys.stderr, leave=False, dynamic_ncols=True)

    def __call__(self, fraction: float) -> None:
        if self.bar is not None:
            self.bar.update(int(self.bar.total * fraction) - self.bar.n)

    def add(self, done: int) -> None:
        """``done`` more items (with ``total``)."""
        if self.bar is not None:
            self.bar.update(done)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
