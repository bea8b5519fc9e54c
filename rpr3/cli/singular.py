"""``cusps``, ``track``, ``connect`` and ``singular``: the singularities of a design at a fixed first leg.

Every command decides on postures (:mod:`rpr3.singular`), takes its numbers
in the package's grammar, checks every input and output path before any long
work (one ``error:`` line, exit 2), shows progress on a terminal for long
work (``track``, ``connect``), and prints with ``--json`` an object with
``schema_version``, ``command`` and the inputs echoed (rationals as strings),
valid against ``rpr3/schemas/<command>.json``.  Exit 1 when a proof cannot be
completed (:class:`~rpr3.errors.CertificationError`), 130 on SIGINT (no file
is left half-written: outputs are written whole at the end).

Work bounds: ``cusps`` and ``singular`` take about a second for the named
designs (longer for coordinates of many digits); ``track`` is bounded by the
number of proven steps, a few seconds for a loop round a cusp; ``connect``
tracks at most ``--max-excursions`` loops.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
from collections.abc import Callable
from fractions import Fraction
from typing import TYPE_CHECKING

from ..core.numbers import positive_rational
from .common import (
    GEOMETRY_HELP,
    Progress,
    emit,
    emit_json,
    geometry_option,
    integer_option,
    output_file,
    write_file,
)

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["register", "COMMANDS"]


def _rational(text: str, name: str) -> Fraction:
    """A rational number of either sign, in the package's grammar."""
    from ..core.numbers import gaussian
    from ..errors import InputError

    try:
        z = gaussian(text)
    except InputError as err:
        raise InputError(f"{name}: {err}") from None
    if not z.is_real:
        raise InputError(f"{name} must be a real number, got {text!r:.40}")
    return z.re


def _svg(fig: Figure) -> bytes:
    from ..plot.style import save_svg

    buf = io.BytesIO()
    save_svg(fig, buf)
    return buf.getvalue()


# --- cusps -----------------------------------------------------------------------------------


def _cusps(args: argparse.Namespace) -> None:
    """The proven cusps and shared-orientation points at ``--sa``."""
    from ..singular.cusps import singular_points

    sa = positive_rational(args.sa, "--sa")
    geometry = geometry_option(args.geometry)
    points = singular_points(sa, geometry=geometry)
    if args.json:
        emit_json("cusps", {**points.to_dict(), "geometry": geometry.to_dict()})
        return
    emit(f"{len(points.cusps)} cusp(s) at s_a = {sa} (three postures meet; proven, and the list is complete)")
    for c in points.cusps:
        emit(f"  s_b = {c.sb:.10g}, s_c = {c.sc:.10g}, alpha = {c.alpha:.6f} deg, theta_a = {c.theta_a:.6f} deg")
    if points.shared_orientation:
        emit(
            f"{len(points.shared_orientation)} shared-orientation point(s): a fold and a second posture with the "
            "same orientation (the eliminant has a triple root there; not cusps)"
        )
        for s in points.shared_orientation:
            emit(
                f"  s_b = {s.sb:.10g}, s_c = {s.sc:.10g}, alpha = {s.alpha:.6f} deg, "
                f"theta_a = {s.theta_a:.6f} (fold) and {s.theta_a_twin:.6f} deg"
            )


def _register_cusps(subparsers: argparse._SubParsersAction) -> None:
    text = "the cusps at a fixed s_a (three postures meeting), proven and complete, and the shared-orientation points"
    p = subparsers.add_parser("cusps", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument(
        "--sa",
        required=True,
        metavar="S_A",
        help="the fixed length of leg a, a positive rational within 10^12 of the sides of the design",
    )
    p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
    p.add_argument("--json", action="store_true", help="print JSON instead of lines")


# --- track -----------------------------------------------------------------------------------


def _track_table(track: object) -> str:
    """The carried postures at the output points as CSV: s, s_b, s_c, posture, alpha, theta_a."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["s", "sb", "sc", "posture", "alpha", "theta_a"])
    for c in track.carried:  # type: ignore[attr-defined]
        for s, (b, cc), p in zip(track.sample_points, track.sample_legs, c.samples):  # type: ignore[attr-defined]
            if p is not None:
                writer.writerow([repr(s), repr(b), repr(cc), c.start, repr(p[0]), repr(p[1])])
    return out.getvalue()


def _track(args: argparse.Namespace) -> None:
    """Carry the postures around the loop; print the permutation and the proofs."""
    from ..singular.track import MAX_SAMPLES, track_loop

    sa = positive_rational(args.sa, "--sa")
    centre = tuple(positive_rational(v, "--center") for v in args.center)
    radius = positive_rational(args.radius, "--radius")
    samples = integer_option(args.samples, "--samples", 1, MAX_SAMPLES)
    turns = integer_option(args.turns.lstrip("-"), "--turns", 1, 8) * (-1 if args.turns.startswith("-") else 1)
    start = None if args.start is None else _rational(args.start, "--start")
    geometry = geometry_option(args.geometry)
    kind = None if args.out is None else output_file(args.out, "--out", (".csv", ".svg"))
    bar = Progress("track")
    try:
        loop = track_loop(
            sa, centre, radius, geometry=geometry, samples=samples, turns=turns, start=start, progress=bar
        )
    finally:
        bar.close()
    if kind == ".csv":
        write_file(args.out, _track_table(loop))
    elif kind == ".svg":
        from ..plot.singular import track_figure

        write_file(args.out, _svg(track_figure(loop)))
    if args.json:
        emit_json(
            "track",
            {
                "geometry": geometry.to_dict(),
                "center": [str(v) for v in centre],
                "radius": str(radius),
                "turns": turns,
                **loop.to_dict(),
            },
        )
        return
    emit(f"{len(loop.carried)} real postures at the start legs {', '.join(map(str, (sa, *loop.path.start)))}")
    for c in loop.carried:
        alpha, theta = loop.start_postures[c.start]
        head = f"posture {c.start} (alpha {alpha:.4f}, theta_a {theta:.4f} deg)"
        if c.met is not None:
            partner = "a posture born on the way" if c.met.partner is None else f"posture {c.met.partner}"
            emit(f"{head} meets {partner} at s_b = {c.met.sb:.10g}, s_c = {c.met.sc:.10g} (a fold)")
        else:
            emit(f"{head} returns as posture {c.end}; |det J| >= {c.min_abs_det:.3g} all the way ({c.steps} steps)")
    emit("a non-singular assembly-mode change" if loop.mode_changed else "no assembly-mode change")


def _register_track(subparsers: argparse._SubParsersAction) -> None:
    text = "every real posture carried, with proof, around a circle of legs (s_b, s_c) at a fixed s_a"
    p = subparsers.add_parser("track", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a")
    p.add_argument("--center", nargs=2, required=True, metavar=("SB", "SC"), help="centre of the loop of legs")
    p.add_argument("--radius", required=True, metavar="R", help="radius of the loop, a positive rational")
    p.add_argument(
        "--samples",
        default="48",
        metavar="N",
        help="output points on the loop (default 48; the steps are chosen by the proofs)",
    )
    p.add_argument("--turns", default="1", metavar="K", help="full turns, 1 to 8, negative for clockwise (default 1)")
    p.add_argument(
        "--start",
        metavar="T",
        help="start at the rational point with tan(phi/2) = T of the circle (default: the arc with the most postures)",
    )
    p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
    p.add_argument("--out", metavar="FILE", help="also write the carried postures as a table (.csv) or a figure (.svg)")
    p.add_argument("--json", action="store_true", help="print JSON instead of lines")


# --- connect ---------------------------------------------------------------------------------


def _connect(args: argparse.Namespace) -> None:
    """Plan a non-singular assembly-mode change from posture --from to posture --to."""
    from ..core.geometry import parse_legs
    from ..singular.connect import connect
    from ..singular.track import MAX_SAMPLES

    legs = parse_legs(args.legs)
    start = integer_option(args.from_, "--from", 0, 5)
    end = integer_option(args.to, "--to", 0, 5)
    excursions = integer_option(args.max_excursions, "--max-excursions", 1, 64)
    samples = integer_option(args.samples, "--samples", 1, MAX_SAMPLES)
    geometry = geometry_option(args.geometry)
    kind = None if args.out is None else output_file(args.out, "--out", (".csv", ".svg"))
    bar = Progress("connect")
    try:
        found = connect(
            legs, start=start, end=end, geometry=geometry, max_excursions=excursions, samples=samples, progress=bar
        )
    finally:
        bar.close()
    if kind is not None and found.track is not None:
        if kind == ".csv":
            write_file(args.out, _track_table(found.track))
        else:
            from ..plot.singular import connection_figure

            write_file(args.out, _svg(connection_figure(found)))
    if args.json:
        emit_json("connect", {"legs": [str(v) for v in legs], "geometry": geometry.to_dict(), **found.to_dict()})
        return
    if not found.found:
        emit(f"no non-singular path found from posture {start} to posture {end}: {found.reason}")
        return
    carried = found.track.carried[0] if found.track is not None else None
    emit(
        f"posture {start} becomes posture {end} along {len(found.chain)} loop(s) round cusps "
        + ", ".join(
            f"#{e.cusp} ({'anticlockwise' if e.turns > 0 else 'clockwise'}, radius {e.radius})" for e in found.chain
        )
    )
    if carried is not None:
        emit(
            f"never singular: |det J| >= {carried.min_abs_det:.3g} along the whole path ({carried.steps} proven steps)"
        )
    if kind is not None and found.track is None:
        emit(f"nothing written to {args.out}: no path")


def _register_connect(subparsers: argparse._SubParsersAction) -> None:
    text = "a closed path of legs (fixed s_a, round cusps) carrying one real posture to another, never singular"
    p = subparsers.add_parser("connect", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument(
        "--legs", nargs=3, required=True, metavar=("S_A", "S_B", "S_C"), help="where the path starts and ends"
    )
    p.add_argument(
        "--from", dest="from_", required=True, metavar="K", help="the posture to move (0-based, as solve lists them)"
    )
    p.add_argument("--to", required=True, metavar="L", help="the posture to reach")
    p.add_argument("--max-excursions", default="16", metavar="M", help="loops tracked at most (default 16)")
    p.add_argument("--samples", default="96", metavar="N", help="output points along the path (default 96)")
    p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
    p.add_argument("--out", metavar="FILE", help="also write the path as a table (.csv) or a figure (.svg)")
    p.add_argument("--json", action="store_true", help="print JSON instead of lines")


# --- singular -------------------------------------------------------------------------------

#: Most lines per direction that ``singular`` samples.
MAX_LINES = 2000


def _singular(args: argparse.Namespace) -> None:
    """The singular curve as data: its polynomial, certified points in a window, cusps and nodes."""
    from ..errors import InputError
    from ..singular.curve import singular_curve
    from ..singular.cusps import singular_points
    from ..singular.nodes import nodes

    sa = positive_rational(args.sa, "--sa")
    ranges = []
    for name, values in (("--sb-range", args.sb_range), ("--sc-range", args.sc_range)):
        lo, hi = (positive_rational(v, name) for v in values)
        if not lo < hi:
            raise InputError(f"{name} must be increasing, got {lo} {hi}")
        ranges.append((lo, hi))
    n = integer_option(args.n, "--n", 1, MAX_LINES)
    geometry = geometry_option(args.geometry)
    kind = None if args.out is None else output_file(args.out, "--out", (".csv",))
    curve = singular_curve(sa, geometry=geometry)
    points = []
    (b0, b1), (c0, c1) = ranges
    for k in range(n):
        sb = b0 + (b1 - b0) * Fraction(2 * k + 1, 2 * n)
        sc = c0 + (c1 - c0) * Fraction(2 * k + 1, 2 * n)
        points += [(float(sb), y, "sb") for y in curve.crossings(sb) if c0 <= y <= c1]
        points += [(x, float(sc), "sc") for x in curve.crossings_at_sc(sc) if b0 <= x <= b1]
    special = singular_points(sa, geometry=geometry)
    found = nodes(sa, geometry=geometry)
    if kind == ".csv":
        head = f"# rpr3 singular: s_a = {sa}, geometry = {json.dumps(geometry.to_dict(), separators=(',', ':'))}\n"
        head += "# points of the singular curve on the lines s_b = const (line = sb) and s_c = const (line = sc)\n"
        rows = "".join(f"{b!r},{c!r},{line}\n" for b, c, line in points)
        write_file(args.out, head + "sb,sc,line\n" + rows)
    factors = [
        {"polynomial": str(f), "multiplicity": int(m), "degree": int(f.total_degree())}
        for f, m in curve.polynomial.factor()[1]
    ]
    if args.json:
        emit_json(
            "singular",
            {
                "sa": str(sa),
                "geometry": geometry.to_dict(),
                "variables": ["ub", "uc"],
                "degree": int(curve.degree),
                "factors": factors,
                "window": {"sb_range": [str(v) for v in ranges[0]], "sc_range": [str(v) for v in ranges[1]], "n": n},
                "points": [{"sb": b, "sc": c, "line": line} for b, c, line in points],
                "cusps": [c.to_dict() for c in special.cusps],
                "nodes": [v.to_dict() for v in found],
                "shared_orientation": [s.to_dict() for s in special.shared_orientation],
            },
        )
        return
    emit(
        f"singular curve at s_a = {sa}: degree {curve.degree} in (u_b, u_c) = (s_b^2, s_c^2), {len(factors)} factor(s)"
    )
    emit(f"{len(points)} certified points on {2 * n} lines of the window")
    counts = (len(special.cusps), len(found), len(special.shared_orientation))
    emit("{} cusp(s), {} node(s), {} shared-orientation point(s)".format(*counts))
    for v in found:
        emit(f"  {v.kind}: s_b = {v.sb:.10g}, s_c = {v.sc:.10g}")


def _register_singular(subparsers: argparse._SubParsersAction) -> None:
    text = "the singular curve at a fixed s_a as data: its exact polynomial, certified points, cusps and nodes"
    p = subparsers.add_parser("singular", help=text, description=text[0].upper() + text[1:] + ".")
    p.set_defaults(subparser=p)
    p.add_argument("--sa", required=True, metavar="S_A", help="the fixed length of leg a")
    p.add_argument("--sb-range", nargs=2, default=["1/2", "40"], metavar=("LO", "HI"), help="the window in s_b")
    p.add_argument("--sc-range", nargs=2, default=["1/2", "40"], metavar=("LO", "HI"), help="the window in s_c")
    p.add_argument(
        "--n", default="100", metavar="N", help=f"lines per direction sampled (default 100, at most {MAX_LINES})"
    )
    p.add_argument("--geometry", metavar="G", help=GEOMETRY_HELP)
    p.add_argument("--out", metavar="FILE", help="also write the sampled points as a table (.csv)")
    p.add_argument("--json", action="store_true", help="print JSON instead of lines")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``cusps``, ``track``, ``connect`` and ``singular`` subcommands."""
    _register_cusps(subparsers)
    _register_track(subparsers)
    _register_connect(subparsers)
    _register_singular(subparsers)


#: Subcommand name -> handler.
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {
    "cusps": _cusps,
    "track": _track,
    "connect": _connect,
    "singular": _singular,
}
