"""The command line: ``rpr3 COMMAND`` (or ``python -m rpr3 COMMAND``), one module per command family.

The JSON printed with ``--json`` is a contract read by other tools: each
command's output follows its JSON Schema in ``rpr3/schemas`` (see
:mod:`rpr3.schemas`), starts with ``"schema_version"`` and ``"command"`` and
echoes the inputs (legs and lengths as exact rational strings).  A valid
question exits 0, even when its answer is "no real posture"; invalid input --
a number outside the grammar, a size over its stated bound, an output file
whose folder is missing or read-only, a FIFO for an input file -- prints the
usage line and one ``error:`` line on stderr and exits 2, before any long
work; a failed numeric step, a missing optional library, or an output that
fails while written (a full disk) exits 1; an interrupt (SIGINT) exits 130
and leaves no partial file.  Never a traceback.
Each subcommand imports only what it needs, so ``solve`` loads neither sympy,
numba nor matplotlib (see ``tests/test_cli.py``).

Examples
--------
>>> main(["--version"])  # doctest: +ELLIPSIS
rpr3 ...
0
"""

from __future__ import annotations

import argparse
import os
import sys
import warnings
from collections.abc import Callable, Sequence

from .._version import __version__
from ..errors import CertificationError, InputError, Rpr3Error
from . import batch, exact, maps, singular, sweep
from .common import OutputError, Parser, UsageError, clean

__all__ = ["main", "build_parser"]

def _prog(argv0: str) -> str:
    """``rpr3`` when run as the installed script, ``python -m rpr3`` when run as a module."""
    base = os.path.basename(argv0)
    return "python -m rpr3" if base in ("__main__.py", "-m", "-c", "") else base


def build_parser(prog: str | None = None) -> argparse.ArgumentParser:
    """The argument parser; ``prog`` defaults to how the program was invoked.

    Examples
    --------
    >>> build_parser("rpr3").format_usage()
    'usage: rpr3 [-h] [--version] COMMAND ...\\n'
    """
    parser = Parser(
        prog=prog or _prog(sys.argv[0]),
        description="Exact forward kinematics of planar 3-RPR parallel manipulators over the Gaussian rationals Q(i).",
        epilog="Run a command with --help for its options and the bound on its work.  Exit status: 0 for "
        "an answer (also 'no real posture'), 2 for invalid input (checked before any long work), 1 for a "
        "failed numeric step, a missing optional library or an output that failed while written, "
        "130 when interrupted (no partial file is left).",
    )
    parser.add_argument("--version", action="version", version=f"rpr3 {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for module in (exact, batch, maps, singular, sweep):
        module.register(sub)
    return parser



_COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {
    **exact.COMMANDS,
    **batch.COMMANDS,
    **maps.COMMANDS,
    **singular.COMMANDS,
    **sweep.COMMANDS,
}


#: Optional libraries, each with the extra that installs it: a command that needs a missing one says so.
_EXTRAS = {"dask": "sweep", "distributed": "sweep", "pyarrow": "data", "pandas": "data"}


def _fail(message: str, usage: str | None, code: int) -> int:
    print((usage or "") + "error: " + clean(message), file=sys.stderr)
    return code


def _run(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except UsageError as err:
        return _fail(str(err), err.parser.format_usage(), 2)
    except SystemExit as stop:  # --help, --version
        return stop.code if isinstance(stop.code, int) else 0
    args.argv = list(sys.argv[1:] if argv is None else argv)  # recorded in the tables a command writes
    try:
        _COMMANDS[args.command](args)
    except InputError as err:
        return _fail(str(err), args.subparser.format_usage(), 2)
    except CertificationError as err:
        return _fail(f"not proven: {err}", None, 1)
    except OutputError:  # reported by _main, which also mutes a dead standard output
        raise
    except Rpr3Error as err:  # a run that could not finish (a lost cluster, a missing optional library): one line
        return _fail(str(err), None, 1)
    except ModuleNotFoundError as err:
        extra = _EXTRAS.get((err.name or "").split(".")[0])
        if extra is None:
            raise
        return _fail(f"{args.command} needs {err.name}, not installed: pip install 'rpr3-gauss[{extra}]'", None, 1)
    return 0


def _mute_stdout() -> None:
    """Point file descriptor 1 at the null device, so the final flush at exit cannot fail again."""
    try:
        fd = sys.stdout.fileno()
    except (OSError, ValueError):  # not a real file (a test's capture): nothing to mute
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def _one_line_warning(message: Warning | str, category: type[Warning], *_: object, **__: object) -> str:
    return f"warning: {clean(str(message))}\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``rpr3`` and ``python -m rpr3``; returns the exit status."""
    if sys.stdout is None:
        return _fail("standard output is closed", None, 1)
    # Every number read is bounded by the grammar (rpr3.core.numbers.MAX_DIGITS), so the exact
    # answers it leads to may be printed in full: Python's 4300-digit cap on str(int) is lifted
    # while the command runs.  A warning prints as one line, as an error does.
    digits, formatter = sys.get_int_max_str_digits(), warnings.formatwarning
    sys.set_int_max_str_digits(0)
    warnings.formatwarning = _one_line_warning
    try:
        return _main(argv)
    finally:
        sys.set_int_max_str_digits(digits)
        warnings.formatwarning = formatter


def _main(argv: Sequence[str] | None) -> int:
    try:
        code = _run(argv)
        sys.stdout.flush()
    except BrokenPipeError:  # the reader left (| head): stop quietly
        _mute_stdout()
        return 1
    except OutputError as err:
        if err.path is not None:  # an output file: standard output is fine
            return _fail(str(err), None, 1)
        _mute_stdout()
        return _fail(f"cannot write to standard output: {err}", None, 1)
    except OSError as err:  # /dev/full and the like, at the final flush
        _mute_stdout()
        return _fail(f"cannot write to standard output: {err.strerror or err}", None, 1)
    except KeyboardInterrupt:
        return 130
    return code
