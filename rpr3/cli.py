"""The command line: ``rpr3 {solve,basis,count,map}`` (or ``python -m rpr3 ...``).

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
import json
import os
import sys
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import Any

from ._version import __version__
from .cli_singular import COMMANDS as SINGULAR_COMMANDS
from .cli_singular import register as register_singular
from .core.designs import DESIGNS, geometry_named
from .core.geometry import GEOMETRIES, MAX_GEOMETRY_FILE_BYTES, Geometry, geometry_from_json, load_geometry, parse_legs
from .core.numbers import positive_rational
from .errors import CertificationError, InputError
from .schemas import SCHEMA_VERSION

__all__ = ["main", "build_parser", "DECIMALS", "FIGURE_FORMATS"]

#: Decimals of every angle (degrees) and coordinate printed by ``solve``, ``count`` and ``map``.
DECIMALS = 4
#: ``map`` output formats, chosen by the file's extension.
FIGURE_FORMATS = ("svg", "png", "pdf")
_MAX_MESSAGE = 300
_GEOMETRY_NAMES = (*GEOMETRIES, *DESIGNS)
_GEOMETRY_HELP = (
    f'a JSON file {{"base": {{"A","B","C"}}, "platform": {{"a","b","c"}}}}, '
    f"- to read it from standard input, or a name: {', '.join(_GEOMETRY_NAMES)} (default: paper)"
)


class _UsageError(InputError):
    """A command line argparse refused; carries the parser whose usage to show."""

    def __init__(self, message: str, parser: argparse.ArgumentParser) -> None:
        super().__init__(message)
        self.parser = parser


class _OutputError(Exception):
    """Standard output could not be written."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]  # usage + one line, exit 2
        raise _UsageError(message, self)


def _prog(argv0: str) -> str:
    """``rpr3`` when run as the installed script, ``python -m rpr3`` when run as a module."""
    base = os.path.basename(argv0)
    return "python -m rpr3" if base in ("__main__.py", "-m", "-c", "") else base


def build_parser(prog: str | None = None) -> argparse.ArgumentParser:
    """The argument parser; ``prog`` defaults to how the program was invoked.

    Examples
    --------
    >>> build_parser("rpr3").format_usage()
    'usage: rpr3 [-h] [--version] {solve,basis,count,map} ...\\n'
    """
    parser = _Parser(
        prog=prog or _prog(sys.argv[0]),
        description="Exact forward kinematics of planar 3-RPR parallel manipulators over the Gaussian rationals Q(i).",
        epilog="Run a command with --help for its options.  Exit status: 0 for an answer "
        "(also 'no real posture'), 2 for invalid input, 1 for a failed numeric step "
        "or unwritable output.",
    )
    parser.add_argument("--version", action="version", version=f"rpr3 {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="{solve,basis,count,map}", parser_class=_Parser)
    for name, text in (
        ("solve", "the real postures: leg angles and platform orientation in degrees, platform joints"),
        ("basis", "the reduced lex Groebner basis of the position equations f1..f8 over Q(i)"),
        ("count", "the exact number of real postures (no floating point)"),
    ):
        p = sub.add_parser(name, help=text, description=text[0].upper() + text[1:] + ".")
        p.set_defaults(subparser=p)
        p.add_argument(
            "--legs",
            nargs=3,
            required=True,
            metavar=("S_A", "S_B", "S_C"),
            help="leg lengths, positive rationals such as 2 7/2 2.5 (ASCII digits)",
        )
        p.add_argument("--geometry", metavar="G", help=_GEOMETRY_HELP)
        p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    text = "the number of real postures over a grid of (s_b, s_c), drawn as an SVG, PNG or PDF figure"
    p = sub.add_parser("map", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--geometry", metavar="G", help=_GEOMETRY_HELP)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a")
    p.add_argument("--sb-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_b")
    p.add_argument("--sc-range", nargs=2, required=True, metavar=("LO", "HI"), help="first and last s_c")
    p.add_argument("--n", required=True, metavar="N", help="samples per axis, an integer from 2 up")
    p.add_argument(
        "--out",
        "--svg",
        dest="out",
        required=True,
        metavar="OUT",
        help="the figure file, its format from the extension (.svg, .png, .pdf), "
        "or - for SVG on standard output; its folder must exist",
    )
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of a line")
    register_singular(sub)
    return parser


def _clean(message: str) -> str:
    """``message`` with control characters escaped and its length bounded."""
    text = "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii") for c in message)
    return text if len(text) <= _MAX_MESSAGE else text[: _MAX_MESSAGE - 3] + "..."


def _emit(text: str) -> None:
    try:
        sys.stdout.write(text + "\n")
    except BrokenPipeError:
        raise
    except OSError as err:
        raise _OutputError(err.strerror or str(err)) from None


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


def _emit_json(command: str, payload: dict[str, object]) -> None:
    """Print ``payload`` as the JSON of ``command``: the schema version and command name first."""
    _emit(json.dumps({"schema_version": SCHEMA_VERSION, "command": command, **payload}, indent=2))


def _inputs(legs: Sequence[object], geometry: Geometry) -> dict[str, object]:
    """The echo of a question in the JSON output: legs as exact strings, the geometry as a dict."""
    return {"legs": [str(s) for s in legs], "geometry": geometry.to_dict()}


def _fixed(x: float) -> str:
    return f"{x:.{DECIMALS}f}"


def _point(z: Any) -> str:
    z = complex(z)
    return f"({_fixed(z.real)}, {_fixed(z.imag)})"


def _solve(args: argparse.Namespace) -> None:
    from .exact.postures import solve

    solution = solve(parse_legs(args.legs), _geometry(args.geometry))
    if args.json:
        _emit_json("solve", solution.to_dict())
        return
    _emit(solution.describe())
    if not solution.postures:
        return
    names = ("theta_a", "theta_b", "theta_c", "alpha")
    width = DECIMALS + 10
    _emit(" ".join(f"{n + ' (deg)':>{width}}" for n in names) + f" {'mult.':>5}   O_a, O_b, O_c")
    for p in solution.postures:
        row = " ".join(f"{_fixed(a):>{width}}" for a in p.angles) + f" {p.multiplicity:>5}   "
        _emit(row + ", ".join(_point(z) for z in p.platform) + f"   (+/- {p.enclosure_radius:.1e})")


def _basis(args: argparse.Namespace) -> None:
    from .core.ideal import VARIABLE_NAMES, position_ideal
    from .exact.groebner import reduced_basis

    legs, geometry = parse_legs(args.legs), _geometry(args.geometry)
    basis = reduced_basis(position_ideal(legs, geometry))
    status = (
        "inconsistent"
        if list(basis.exprs) == [1]
        else "finite"
        if basis.is_zero_dimensional
        else "positive-dimensional"
    )
    if args.json:
        _emit_json(
            "basis",
            {
                **_inputs(legs, geometry),
                "status": status,
                "variables": list(VARIABLE_NAMES),
                "basis": [str(g) for g in basis.exprs],
            },
        )
        return
    _emit(f"reduced lex basis over Q(i), {' > '.join(VARIABLE_NAMES)} ({status})")
    for k, g in enumerate(basis.exprs, 1):
        _emit(f"  g{k} = {g}")


def _count(args: argparse.Namespace) -> None:
    from .exact.counting import count_real_postures

    legs, geometry = parse_legs(args.legs), _geometry(args.geometry)
    count = count_real_postures(legs, geometry)
    if args.json:
        _emit_json("count", {**_inputs(legs, geometry), **count.to_dict()})
        return
    if count.count is None:
        _emit(count.describe())
        return
    _emit(f"{count.count} real posture{'s' if count.count != 1 else ''} (counted exactly, {count.method})")
    if count.circle_roots:
        width = DECIMALS + 10
        _emit(f"{'alpha (deg)':>{width}} {'mult.':>5}")
        for alpha, root in zip(count.alphas, count.circle_roots):
            _emit(f"{_fixed(alpha):>{width}} {root.multiplicity:>5}")


def _map_range(values: Sequence[str], name: str) -> tuple[Fraction, Fraction]:
    lo, hi = (positive_rational(v, name) for v in values)
    if not lo < hi:
        raise InputError(f"{name} must be increasing, got {float(lo):g} {float(hi):g}")
    return lo, hi


def _map_target(out: str, as_json: bool) -> str:
    """The figure format of ``out``, after checking that it can be written."""
    if out == "-":
        if as_json:
            raise InputError("--out - puts the SVG on standard output; it cannot be combined with --json")
        return "svg"
    fmt = os.path.splitext(out)[1].lower().lstrip(".")
    if fmt not in FIGURE_FORMATS:
        raise InputError(f"cannot tell the figure format of {out!r}: use a name ending in .svg, .png or .pdf")
    folder = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(folder):
        raise InputError(f"folder {folder!r} does not exist (it is not created)")
    return fmt


def _map(args: argparse.Namespace) -> None:
    """Run ``map``: validate everything first, then compute, draw and write."""
    n_text = args.n
    if not (n_text.isascii() and n_text.isdigit() and len(n_text) <= 6):
        raise InputError(f"--n must be an integer written in the digits 0-9, got {n_text!r:.40}")
    geometry = _geometry(args.geometry)
    sa_exact = positive_rational(args.sa, "--sa")
    sb_exact = _map_range(args.sb_range, "--sb-range")
    sc_exact = _map_range(args.sc_range, "--sc-range")
    sa = float(sa_exact)
    sb_range = (float(sb_exact[0]), float(sb_exact[1]))
    sc_range = (float(sc_exact[0]), float(sc_exact[1]))
    fmt = _map_target(args.out, args.json)
    # Imported here: the compiled kernel and matplotlib would slow every other command's start.
    import numpy as np

    from .numeric.modemap import MAX_SAMPLES, assembly_mode_counts
    from .plot.modemap_figure import assembly_mode_map_figure
    from .plot.style import save_svg

    n = int(n_text)
    if not 2 <= n <= MAX_SAMPLES:
        raise InputError(f"--n must be an integer from 2 to {MAX_SAMPLES}, got {n}")
    modes = assembly_mode_counts(geometry, sa, sb_range, sc_range, n)
    counts = modes.counts
    fig = assembly_mode_map_figure(counts, sb_range, sc_range, sa)
    if args.out == "-":
        sys.stdout.flush()
        save_svg(fig, sys.stdout.buffer)
        return
    try:
        save_svg(fig, args.out) if fmt == "svg" else fig.savefig(args.out, format=fmt)
    except OSError as err:
        raise InputError(f"cannot write {args.out!r}: {err.strerror or err}") from None
    # Continua (count -1, see rpr3.numeric.batch) are reported apart, not binned.
    histogram = np.bincount(counts[counts >= 0].ravel(), minlength=7)
    samples = {str(k): int(v) for k, v in enumerate(histogram)}
    if args.json:
        _emit_json(
            "map",
            {
                "geometry": geometry.to_dict(),
                "sa": str(sa_exact),
                "sb_range": [str(x) for x in sb_exact],
                "sc_range": [str(x) for x in sc_exact],
                "n": n,
                "out": args.out,
                "format": fmt,
                "counts": samples,
                "resolved": modes.resolved,
                "continuum": int(modes.continuum.sum()),
            },
        )
        return
    shares = ", ".join(f"{k}: {v}" for k, v in samples.items() if v)
    continua = int(modes.continuum.sum())
    extra = f", infinitely many: {continua}" if continua else ""
    _emit(f"wrote {args.out}: {n} x {n} samples; real postures -> samples {shares}{extra}")


_COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {
    "solve": _solve,
    "basis": _basis,
    "count": _count,
    "map": _map,
    **SINGULAR_COMMANDS,
}


def _fail(message: str, usage: str | None, code: int) -> int:
    print((usage or "") + "error: " + _clean(message), file=sys.stderr)
    return code


def _run(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except _UsageError as err:
        return _fail(str(err), err.parser.format_usage(), 2)
    except SystemExit as stop:  # --help, --version
        return stop.code if isinstance(stop.code, int) else 0
    try:
        _COMMANDS[args.command](args)
    except InputError as err:
        return _fail(str(err), args.subparser.format_usage(), 2)
    except CertificationError as err:
        return _fail(f"the numeric root step failed: {err}", None, 1)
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
    except (_OutputError, OSError) as err:  # /dev/full and the like
        _mute_stdout()
        message = err.strerror if isinstance(err, OSError) and err.strerror else str(err)
        return _fail(f"cannot write to standard output: {message}", None, 1)
    except KeyboardInterrupt:
        return 130
    return code
