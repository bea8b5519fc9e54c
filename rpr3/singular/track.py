"""Postures carried with proof along a path of legs at a fixed first leg: assembly-mode changes, decided on postures.

A posture is a point ``(theta, alpha)`` of the pose torus (:mod:`rpr3.singular.pose`);
along a path of legs (:class:`~rpr3.singular.paths.LegPath`) each real posture
of the start is carried on its own, so two postures that share an orientation
are never confused.

**A step** from parameter ``lam_0`` to ``lam_1`` of a piece is accepted when a
parametric Krawczyk test proves, on a box ``X`` (the tube) of poses, that for
*every* parameter of ``[lam_0, lam_1]`` the leg equations
``u_b(theta, alpha) = s_b(lam)**2``, ``u_c(theta, alpha) = s_c(lam)**2`` have
exactly one solution in ``X``, with ``J`` regular on all of ``X``; and when the
proven boxes of the posture at ``lam_0`` and at ``lam_1`` (point Krawczyk tests)
lie inside ``X``.  The posture is then a continuous function of the parameter
inside the tube, no other posture comes into it, and the smallest ``|det J|``
over the tube bounds how far it stayed from a singular posture.  Steps grow
after a success and halve after a failure.  The Krawczyk tests and their
boxes are those of :mod:`rpr3.singular.boxes`.

**A meeting.**  When steps shrink below ``2**-30`` of a piece, the posture is
approaching a fold: a Krawczyk test on ``(u_b - s_b(lam)**2, u_c - s_c(lam)**2,
det J)`` in ``(theta, alpha, lam)`` then proves a unique, regular fold point in a
box that also holds the posture's last proven position (the path crosses the
singular curve there and two postures merge).  Two carried postures whose
fold boxes share that fold met each other; a partner that was not a start
posture (it appeared on the way) is reported as such.  Where neither a step nor
a fold can be proven, :class:`~rpr3.errors.CertificationError` is raised.

**A closed path** returns each surviving posture to one of the start
postures: its proven box at the end lies inside exactly one start box.  The
permutation of the start postures is the assembly-mode change; a posture that
comes back as *another* posture without meeting any is a non-singular
assembly-mode change.

Examples
--------
>>> from fractions import Fraction
>>> from rpr3.core.designs import GENERAL_GEOMETRY
>>> loop = track_loop(3, ("5", "3"), "1/10", geometry=GENERAL_GEOMETRY, samples=6)
>>> len(loop.carried), loop.permutation, loop.mode_changed
(2, {0: 0, 1: 1}, False)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any

from flint import arb, ctx

from ..core.angles import ball_degrees
from ..core.convert import fmpq_to_fraction, fraction_to_fmpq
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry
from ..core.numbers import positive_rational
from ..errors import CertificationError, InputError
from .boxes import (
    ball_box,
    box_inside,
    fold_box,
    leg_jacobian,
    leg_krawczyk,
    leg_newton,
    midpoint_matrix,
    posture_box,
    same_turn,
)
from .paths import LegPath, Piece
from .pose import PoseSystem, pose_system

__all__ = ["Meeting", "CarriedPosture", "Track", "track_path", "track_loop", "MAX_SAMPLES"]

#: The most output points a track reports (the steps themselves are chosen by the proofs).
MAX_SAMPLES = 10_000
_PREC = 128
_MIN_STEP = 2.0**-30
_FIRST_STEP = 1 / 64


@dataclass(frozen=True)
class Meeting:
    """Where a carried posture meets another at a fold (the path crosses the singular curve).

    Attributes
    ----------
    s : float
        Path parameter of the fold (piece ``floor(s)``).
    sb, sc : float
        The legs there.
    theta_a, alpha : float
        The fold posture (degrees).
    partner : int or None
        The start posture it meets; None when the other one was not a start posture.
    """

    s: float
    sb: float
    sc: float
    theta_a: float
    alpha: float
    partner: int | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "s": self.s,
            "sb": self.sb,
            "sc": self.sc,
            "theta_a": self.theta_a,
            "alpha": self.alpha,
            "partner": self.partner,
        }


@dataclass
class CarriedPosture:
    """One start posture along the path.

    Attributes
    ----------
    start : int
        Its index among the start postures (sorted by ``(alpha, theta_a)``).
    end : int or None
        The start posture it comes back as (closed paths), None if it met another.
    min_abs_det : float
        A proven lower bound of ``|det J|`` over every tube of its path while it was
        carried (``det J`` of the leg map in ``(theta, alpha)``): zero never, so it
        stayed regular.
    steps : int
        Proven steps.
    met : Meeting or None
    samples : list
        ``(alpha, theta_a)`` in degrees at each output point, None after a meeting.
    """

    start: int
    end: int | None = None
    min_abs_det: float = math.inf
    steps: int = 0
    met: Meeting | None = None
    samples: list[tuple[float, float] | None] = field(default_factory=list)
    _fold: tuple[arb, arb, arb] | None = field(default=None, repr=False)

    def to_dict(self) -> dict[str, Any]:
        return {
            "start": self.start,
            "end": self.end,
            "min_abs_det": self.min_abs_det if self.steps else None,
            "steps": self.steps,
            "met": None if self.met is None else self.met.to_dict(),
            "samples": [None if s is None else list(s) for s in self.samples],
        }


@dataclass(frozen=True)
class Track:
    """The postures of the start legs, carried along a path of legs (see the module docstring).

    Attributes
    ----------
    sa : Fraction
    geometry : Geometry
    path : LegPath
    sample_points : list of float
        The path parameters of the output points, and their legs in ``sample_legs``.
    start_postures : list of (float, float)
        ``(alpha, theta_a)`` of each start posture, degrees.
    carried : list of CarriedPosture
    """

    sa: Fraction
    geometry: Geometry
    path: LegPath
    sample_points: list[float]
    sample_legs: list[tuple[float, float]]
    start_postures: list[tuple[float, float]]
    carried: list[CarriedPosture]

    @property
    def permutation(self) -> dict[int, int]:
        """Start index -> the start posture it returns as, for the postures that met no other."""
        return {c.start: c.end for c in self.carried if c.end is not None}

    @property
    def mode_changed(self) -> bool:
        """Whether a posture came back as another one without meeting any (a non-singular assembly-mode change)."""
        return any(a != b for a, b in self.permutation.items())

    def to_dict(self) -> dict[str, Any]:
        """The JSON of ``python -m rpr3 track`` (without the echoed inputs)."""
        return {
            "sa": str(self.sa),
            "start_legs": [str(x) for x in self.path.start],
            "closed": self.path.closed,
            "samples": [{"s": s, "sb": b, "sc": c} for s, (b, c) in zip(self.sample_points, self.sample_legs)],
            "start_postures": [{"alpha": a, "theta_a": t} for a, t in self.start_postures],
            "postures": [c.to_dict() for c in self.carried],
            "permutation": {str(k): v for k, v in sorted(self.permutation.items())},
            "mode_changed": self.mode_changed,
        }


# --- carrying one posture ------------------------------------------------------------------


class _Carrier:
    def __init__(self, system: PoseSystem, path: LegPath, sample_points: Sequence[float]) -> None:
        self.system = system
        self.path = path
        self.samples = list(sample_points)

    def carry(
        self, index: int, x0: list[arb], box0: list[arb], tick: Callable[[float], None]
    ) -> tuple[CarriedPosture, list[arb] | None]:
        """The posture carried along the path, and its proven box at the end (None if it met another)."""
        out = CarriedPosture(index)
        x, box = x0, box0
        targets = sorted(set(self.samples))
        out.samples = [None] * len(self.samples)
        self._record(out, 0.0, x)
        for k, piece in enumerate(self.path.pieces):
            lam, h = 0.0, _FIRST_STEP
            ends = [s - k for s in targets if k < s < k + 1] + [1.0]
            while lam < 1.0:
                nxt = min(lam + h, next(e for e in ends if e > lam))
                ok = self._step(piece, x, box, lam, nxt, out)
                if ok is None:
                    h /= 2
                    if h < _MIN_STEP:
                        out.met, out._fold = self._meet(piece, k, x, lam)
                        return out, None
                    continue
                x, box = ok
                lam, h = nxt, min(h * 1.5, 0.25)
                out.steps += 1
                self._record(out, k + lam, x)
                tick(k + lam)
        tight = posture_box(self.system, x, self.path.pieces[-1].squares(arb(1)), ctx.prec - 32)
        if tight is None or not box_inside(tight, box):
            raise CertificationError("the end of a carried posture could not be refined")
        return out, tight

    def _record(self, out: CarriedPosture, s: float, x: Sequence[arb]) -> None:
        for j, p in enumerate(self.samples):
            if p == s:
                out.samples[j] = (ball_degrees(x[1]), ball_degrees(x[0]))

    def _step(
        self, piece: Piece, x: list[arb], box: list[arb], lam: float, nxt: float, out: CarriedPosture
    ) -> tuple[list[arb], list[arb]] | None:
        system = self.system
        u1 = piece.squares(arb(nxt))
        x1 = leg_newton(system, x, u1)
        if x1 is None:
            return None
        box1 = posture_box(system, x1, u1)
        if box1 is None:
            return None
        centre = [((a + b) / 2).mid() for a, b in zip(x, x1)]
        u = piece.squares(arb(lam).union(arb(nxt)))
        # the tube holds the poses of every leg pair of the ball u (a box, wider than the path's image),
        # which the linearised solve J^-1 (u - u_mid) bounds, and the chord between the two ends
        try:
            y = midpoint_matrix(leg_jacobian(system, centre)).inv()
        except ZeroDivisionError:
            return None
        spread = [sum(abs(float(y[i, j].mid())) * float(u[j].rad()) for j in range(2)) for i in range(2)]
        chord = [abs(float((b - a).mid())) for a, b in zip(x, x1)]
        tiny = 2.0 ** (-ctx.prec // 3)
        radius = [1.25 * s + 0.6 * c + tiny for s, c in zip(spread, chord)]
        tube = ball_box(centre, radius)
        if not (box_inside(box, tube) and box_inside(box1, tube)):
            return None
        det_lower = leg_krawczyk(system, centre, radius, u)
        if det_lower is None:
            return None
        out.min_abs_det = min(out.min_abs_det, det_lower)
        return x1, box1

    def _meet(self, piece: Piece, k: int, x: list[arb], lam: float) -> tuple[Meeting, tuple[arb, arb, arb]]:
        """The certified fold ahead of the posture (module docstring); raises when none can be proven."""
        system = self.system
        fold = fold_box(system, piece, x, lam)
        if fold is None:
            raise CertificationError(
                f"a posture could be carried no further at path parameter {k + lam:.9f} and no fold was proven there"
            )
        theta, alpha, where = fold
        b, c = piece.legs(where)
        return Meeting(
            k + float(where.mid()), float(b.mid()), float(c.mid()), ball_degrees(theta), ball_degrees(alpha)
        ), fold


# --- the public entry points ---------------------------------------------------------------------


def _start_postures(system: PoseSystem, legs: tuple[Fraction, Fraction, Fraction]) -> list[tuple[list[arb], list[arb]]]:
    """Pose-space boxes of the real postures of the start legs, from the certified solve."""
    from ..certify.postures import solve

    solution = solve(legs, geometry=system.geometry)
    if solution.status != "finite":
        raise InputError(f"the start legs have {solution.describe()}: nothing to carry")
    if any(p.singular for p in solution.postures):
        raise InputError("a start posture is singular: move the start of the path off the singular curve")
    u = [arb(fraction_to_fmpq(leg * leg)) for leg in legs[1:]]
    out = []
    for p in solution.postures:
        guess = [arb(math.radians(p.theta_a)), arb(math.radians(p.alpha))]
        x = leg_newton(system, guess, u)
        box = None if x is None else posture_box(system, x, u)
        if x is None or box is None:
            raise CertificationError("a start posture could not be refined in pose space")
        out.append((x, box))
    for i in range(len(out)):
        for j in range(i):
            if all(a.overlaps(b) for a, b in zip(out[i][1], out[j][1])):
                raise CertificationError("two start postures could not be separated in pose space")
    return out


def track_path(
    sa: object,
    path: LegPath,
    *,
    geometry: object = PAPER_GEOMETRY,
    samples: int = 48,
    only: Sequence[int] | None = None,
    progress: Callable[[float], None] | None = None,
) -> Track:
    """Carry every real posture of the path's start legs along ``path`` (see the module docstring).

    Parameters
    ----------
    sa : positive rational
        The fixed first leg.
    path : LegPath
    geometry : Geometry, a name or the JSON-file dict
    samples : int
        Output points, evenly spaced in the path parameter (``1 <= samples <=`` :data:`MAX_SAMPLES`);
        not the number of steps, which the proofs choose.
    only : sequence of int, optional
        Carry only these start postures (indices in the order of :func:`rpr3.certify.postures.solve`).
    progress : callable, optional
        Called with the fraction done (0 to 1) as the work goes on.

    Raises
    ------
    InputError
        For bad input, or a singular start posture.
    CertificationError
        Where neither a step nor a fold can be proven.
    """
    if type(samples) is not int or not 1 <= samples <= MAX_SAMPLES:
        raise InputError(f"samples must be an integer from 1 to {MAX_SAMPLES}, got {samples!r:.40}")
    a = positive_rational(sa, "s_a")
    g = as_geometry(geometry)
    system = pose_system(a, geometry=g)
    n = len(path.pieces)
    points = [n * j / samples for j in range(samples + 1)]
    legs = (a, path.start[0], path.start[1])
    with ctx.workprec(_PREC):
        starts = _start_postures(system, legs)
        start_boxes = [b for _, b in starts]
        carrier = _Carrier(system, path, points)
        carried = []
        chosen = range(len(starts)) if only is None else sorted(set(only))
        if any(not 0 <= i < len(starts) for i in chosen):
            raise InputError(f"posture indices run from 0 to {len(starts) - 1}, got {list(chosen)}")
        total = len(chosen) * n or 1
        for done, i in enumerate(chosen):
            x, box = starts[i]
            c, end_box = carrier.carry(i, x, box, _ticker(progress, done * n, total))
            if end_box is not None and path.closed:
                hits = [j for j, b in enumerate(start_boxes) if box_inside(same_turn(end_box, b), b)]
                if len(hits) != 1:
                    raise CertificationError("a carried posture came back to no single start posture")
                c.end = hits[0]
            carried.append(c)
        _pair_meetings(carried)
    if progress:
        progress(1.0)
    start_postures = [(ball_degrees(x[1]), ball_degrees(x[0])) for x, _ in starts]
    return Track(a, g, path, points, [path.point(s) for s in points], start_postures, carried)


def _ticker(progress: Callable[[float], None] | None, offset: int, total: int) -> Callable[[float], None]:
    """The progress callback of one posture: path parameter ``s`` -> fraction of the whole work."""

    def tick(s: float) -> None:
        if progress is not None:
            progress((offset + s) / total)

    return tick


def _pair_meetings(carried: list[CarriedPosture]) -> None:
    """Match postures that met at one fold (their fold boxes hold the same proven point)."""
    for c in carried:
        if c.met is None or c._fold is None:
            continue
        for d in carried:
            if d is c or d.met is None or d._fold is None:
                continue
            if all(a.overlaps(b) for a, b in zip(c._fold, d._fold)):
                c.met = replace(c.met, partner=d.start)


def track_loop(
    sa: object,
    center: Sequence[object],
    radius: object,
    *,
    geometry: object = PAPER_GEOMETRY,
    samples: int = 48,
    turns: int = 1,
    start: object = None,
    progress: Callable[[float], None] | None = None,
) -> Track:
    """Carry the postures around the circle of legs ``(s_b, s_c) = center + radius (cos phi, sin phi)``.

    Parameters
    ----------
    start : rational or None
        ``t0 = tan(phi_0 / 2)`` of the start point (a rational point of the
        circle); None chooses, among 64 rational points spread over the circle,
        the first with the most real postures (inside a cusp's wedge, when the
        loop goes round a cusp), none of them singular.
    turns : int
        Full turns, ``1 <= |turns| <= 8``; clockwise when negative.

    See :func:`track_path` for the rest.
    """
    b0, c0 = (positive_rational(v, name) for v, name in zip(center, ("centre s_b", "centre s_c")))
    r = positive_rational(radius, "radius")
    if type(turns) is not int or not 1 <= abs(turns) <= 8:
        raise InputError(f"turns must be a nonzero integer from -8 to 8, got {turns!r:.40}")
    g = as_geometry(geometry)
    if start is None:
        t0 = _richest_start(positive_rational(sa, "s_a"), (b0, c0), r, g)
    else:
        from ..core.numbers import gaussian

        t0 = gaussian(start).re
    return track_path(sa, LegPath.circle((b0, c0), r, turns, t0), geometry=g, samples=samples, progress=progress)


def _richest_start(sa: Fraction, centre: tuple[Fraction, Fraction], radius: Fraction, geometry: Geometry) -> Fraction:
    """``t0`` of a rational point of the loop with the most real postures, on no singular posture.

    The exact crossings of the loop with the singular curve cut it into arcs of
    constant count; each arc is tried once, at a rational point inside it.
    """
    from ..certify.postures import solve
    from .curve import singular_curve

    crossings = singular_curve(sa, geometry=geometry).circle_crossings(centre, radius)
    cuts = [tuple(map(fmpq_to_fraction, c)) for c in crossings]
    if not cuts:
        return Fraction(0)
    # a simple rational in the middle third of each arc (in t), away from both crossings
    inside = [
        _simplest_between(a + (b - a) / 3, b - (b - a) / 3)
        for a, b in ((cuts[k][1], cuts[k + 1][0]) for k in range(len(cuts) - 1))
    ]
    inside.append(_simplest_between(cuts[-1][1], None))  # the arc through the leftmost point, t = oo
    best, best_count = Fraction(0), -1
    for t0 in inside:
        postures = solve((sa, *LegPath.circle(centre, radius, 1, t0).start), geometry=geometry).postures
        if not any(p.singular for p in postures) and len(postures) > best_count:
            best, best_count = t0, len(postures)
    return best


def _simplest_between(lo: Fraction, hi: Fraction | None) -> Fraction:
    """The rational of smallest denominator in the open interval ``(lo, hi)`` (``hi = None``: no upper end).

    Examples
    --------
    >>> _simplest_between(Fraction(1, 3), Fraction(1, 2)), _simplest_between(Fraction(-7, 5), Fraction(3))
    (Fraction(2, 5), Fraction(0, 1))
    """
    if hi is not None and lo < 0 < hi:
        return Fraction(0)
    if hi is not None and hi <= 0:
        return -_simplest_between(-hi, -lo)
    whole = math.floor(lo)
    if hi is None or whole + 1 < hi:
        return Fraction(whole + 1)
    # lo and hi in [whole, whole + 1]: the continued fraction of the interval
    return whole + 1 / _simplest_between(1 / (hi - whole), 1 / (lo - whole) if lo > whole else None)
