"""The command line: ``rpr3 COMMAND`` (or ``python -m rpr3 COMMAND``), one module per command family.

The JSON printed with ``--json`` is a contract read by other tools: each
command's output follows its JSON Schema in ``rpr3/schemas`` (see
:mod:`rpr3.schemas`), starts with ``"schema_version"`` and ``"command"`` and
echoes the inputs (legs and lengths as exact rational strings).  A valid
question exits 0, even when its answer is "no real posture"; invalid input
prints the usage line and one ``error:`` line on stderr and exits 2; a failed
numeric step or an unwritable standard output exits 1.  Never a traceback.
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
from collections.abc import Callable, Sequence

from .._version import __version__
from ..errors import CertificationError, InputError
from . import exact, maps, singular, sweep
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
        epilog="Run a command with --help for its options.  Exit status: 0 for an answer "
        "(also 'no real posture'), 2 for invalid input, 1 for a failed numeric step "
        "or unwritable output.",
    )
    parser.add_argument("--version", action="version", version=f"rpr3 {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for module in (exact, maps, singular, sweep):
        module.register(sub)
    return parser



_COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {
    **exact.COMMANDS,
    **maps.COMMANDS,
    **singular.COMMANDS,
    **sweep.COMMANDS,
}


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
    try:
        _COMMANDS[args.command](args)
    except InputError as err:
        return _fail(str(err), args.subparser.format_usage(), 2)
    except CertificationError as err:
        return _fail(f"not proven: {err}", None, 1)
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


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``rpr3`` and ``python -m rpr3``; returns the exit status."""
    if sys.stdout is None:
        return _fail("standard output is closed", None, 1)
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
    except OSError as err:  # /dev/full and the like
        _mute_stdout()
        return _fail(f"cannot write to standard output: {err.strerror or err}", None, 1)
    except KeyboardInterrupt:
        return 130
    return code
