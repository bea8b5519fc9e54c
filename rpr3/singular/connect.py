"""A non-singular assembly-mode change, planned: a closed path of legs that carries one posture to another.

At a fixed first leg, a loop of the other two legs around a cusp carries one
of the three postures that meet there back as another, without meeting a
singular posture (:mod:`rpr3.singular.track`).  :func:`connect` looks for a
closed path from the given legs that takes start posture ``start`` to start
posture ``end`` this way:

1. every cusp at ``s_a`` (:func:`rpr3.singular.cusps.cusps`, proven and
   complete), nearest first, gives candidate *excursions*: a segment from the
   legs to a rational point near the cusp, a circle round it (once, either way)
   and the segment back;
2. each excursion is tracked with every start posture, so it is a proven
   partial permutation of the postures (a posture that meets another on the way
   drops out);
3. a breadth-first search over the excursions finds the shortest chain of them
   that takes ``start`` to ``end``; the chain, tracked again as one path for
   the posture alone, is the answer, with its proof (``min_abs_det``).

The search region is the set of cusps and the radii tried; when no chain is
found, :class:`Connection` says why (which excursions were tried and what each
did to ``start``).  A loop that encloses no cusp cannot change a mode: by
:mod:`rpr3.singular.cusps`, the excursions above cover every cusp at this
``s_a``, but not paths that wind round several cusps at once.

Examples
--------
>>> from rpr3.core.designs import GENERAL_GEOMETRY
>>> found = connect((3, "4347/625", "9847/1250"), start=1, end=3, geometry=GENERAL_GEOMETRY)
>>> found.found, [(e.cusp, e.turns) for e in found.chain], found.track.carried[0].min_abs_det > 0
(True, [(2, 1)], True)
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry, parse_legs
from ..errors import CertificationError, InputError
from .cusps import Cusp, cusps
from .paths import Arc, LegPath, Segment
from .track import Track, track_path

__all__ = ["Excursion", "Connection", "connect"]


@dataclass(frozen=True)
class Excursion:
    """Out from the legs to a cusp, round it ``turns`` times (negative: clockwise) at ``radius``, and back.

    Attributes
    ----------
    cusp : int
        Index in :func:`~rpr3.singular.cusps.cusps` at this ``s_a``.
    turns : int
    radius : Fraction
    permutation : dict
        Start posture -> the start posture it returns as, for those that met no other.
    """

    cusp: int
    turns: int
    radius: Fraction
    permutation: dict[int, int] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {
            "cusp": self.cusp,
            "turns": self.turns,
            "radius": str(self.radius),
            "permutation": {str(k): v for k, v in sorted(self.permutation.items())},
        }


@dataclass(frozen=True)
class Connection:
    """The answer of :func:`connect`.

    Attributes
    ----------
    legs : (Fraction, Fraction, Fraction)
    start, end : int
        Start postures, in the order of :func:`rpr3.certify.postures.solve`.
    found : bool
    chain : list of Excursion
        The excursions of the path, in order (empty when not found).
    track : Track or None
        The path, tracked for ``start`` alone: its samples, leg points and proof.
    tried : list of Excursion
        Every excursion tracked in the search.
    reason : str
        Why no path was found (empty when found).
    """

    legs: tuple[Fraction, Fraction, Fraction]
    geometry: Geometry
    start: int
    end: int
    found: bool
    chain: list[Excursion]
    track: Track | None
    tried: list[Excursion]
    reason: str = ""

    def to_dict(self) -> dict[str, Any]:
        """The JSON of ``python -m rpr3 connect`` (without the echoed inputs)."""
        track = self.track
        carried = None if track is None else track.carried[0]
        return {
            "found": self.found,
            "start": self.start,
            "end": self.end,
            "chain": [e.to_dict() for e in self.chain],
            "path": None
            if track is None or carried is None
            else [
                {"s": s, "sb": b, "sc": c, "alpha": None if p is None else p[0], "theta_a": None if p is None else p[1]}
                for s, (b, c), p in zip(track.sample_points, track.sample_legs, carried.samples)
            ],
            "min_abs_det": None if carried is None else carried.min_abs_det,
            "tried": [e.to_dict() for e in self.tried],
            "reason": self.reason,
        }


def _rational(x: float) -> Fraction:
    return Fraction(x).limit_denominator(10**9)


def _excursion_path(legs: tuple[Fraction, Fraction], cusp: Cusp, radius: Fraction, turns: int) -> LegPath:
    """Segment to the circle round the cusp, the circle, and the segment back (a closed path)."""
    centre = (_rational(cusp.sb), _rational(cusp.sc))
    phi = math.atan2(float(legs[1] - centre[1]), float(legs[0] - centre[0]))
    if abs(phi) > 3.0:  # tan(phi / 2) blows up near pi: start the circle a little off the line
        phi = math.copysign(3.0, phi)
    t0 = Fraction(math.tan(phi / 2)).limit_denominator(10**6)
    arcs = [Arc(centre, radius, t0, 1 if turns > 0 else -1) for _ in range(abs(turns))]
    q = arcs[0].start()
    return LegPath.chain(legs, [Segment(legs, q), *arcs, Segment(q, legs)], closed=True)


def _radius(legs: tuple[Fraction, Fraction], cusp: Cusp, others: Sequence[Cusp]) -> Fraction:
    """A loop radius that keeps other cusps out and stays short of the start legs (a rational)."""
    gaps = [math.hypot(c.sb - cusp.sb, c.sc - cusp.sc) for c in others if c is not cusp]
    reach = math.hypot(float(legs[0]) - cusp.sb, float(legs[1]) - cusp.sc)
    r = min([0.25 * g for g in gaps] + [0.5 * reach, 0.05 * max(cusp.sb, cusp.sc), min(cusp.sb, cusp.sc) / 2])
    return Fraction(r).limit_denominator(1000) if r > 1e-3 else Fraction(r).limit_denominator(10**6)


def connect(
    legs: Sequence[object],
    *,
    start: int,
    end: int,
    geometry: object = PAPER_GEOMETRY,
    max_excursions: int = 16,
    samples: int = 96,
    progress: Callable[[float], None] | None = None,
) -> Connection:
    """A closed path of legs (fixed ``s_a``) carrying posture ``start`` to posture ``end``, never singular.

    Parameters
    ----------
    legs : three positive rationals ``(s_a, s_b, s_c)``
        Where the path starts and ends.
    start, end : int
        Real postures of ``legs``, numbered as :func:`rpr3.certify.postures.solve` lists them (from 0).
    geometry : Geometry, a name or the JSON-file dict
    max_excursions : int
        At most this many excursions are tracked (each loop round one cusp, one way); bounds the work.
    samples : int
        Output points along the answer's path.
    progress : callable, optional
        Called with the fraction of the search done.

    Raises
    ------
    InputError
        For bad input (posture indices out of range, singular start legs).
    """
    s_a, s_b, s_c = parse_legs(legs)
    g = as_geometry(geometry)
    if type(max_excursions) is not int or not 1 <= max_excursions <= 64:
        raise InputError(f"max_excursions must be an integer from 1 to 64, got {max_excursions!r:.40}")
    from ..certify.postures import solve

    count = len(solve((s_a, s_b, s_c), geometry=g).postures)
    for name, k in (("start", start), ("end", end)):
        if type(k) is not int or not 0 <= k < count:
            raise InputError(f"{name} must be a posture index from 0 to {count - 1}, got {k!r:.40}")
    if start == end:
        raise InputError("start and end are the same posture: nothing to connect")
    here = (s_b, s_c)
    found_cusps = cusps(s_a, geometry=g)
    order = sorted(range(len(found_cusps)), key=lambda i: math.hypot(found_cusps[i].sb - s_b, found_cusps[i].sc - s_c))
    plans = [(i, turns, _radius(here, found_cusps[i], found_cusps)) for i in order for turns in (1, -1)]
    plans = plans[:max_excursions]
    # breadth first over postures: an excursion is tracked for a posture only when the search reaches it
    edges: dict[tuple[int, int], int | None] = {}
    dead: set[int] = set()  # excursions whose path cannot be proven at all
    parent: dict[int, tuple[int, int]] = {}
    queue, seen = deque([start]), {start}
    budget = max_excursions * count
    while queue:
        node = queue.popleft()
        for k, (i, turns, radius) in enumerate(plans):
            if k in dead or len(edges) >= budget:
                continue
            try:
                track = track_path(
                    s_a, _excursion_path(here, found_cusps[i], radius, turns), geometry=g, samples=4, only=[node]
                )
            except (CertificationError, InputError):  # a path not proven, or leaving s > 0, is not used
                dead.add(k)
                continue
            nxt = track.carried[0].end
            edges[node, k] = nxt
            if progress:
                progress(min(1.0, len(edges) / budget))
            if nxt is None or nxt in seen:
                continue
            parent[nxt] = (node, k)
            if nxt == end:
                return _answer((s_a, s_b, s_c), g, start, end, parent, plans, found_cusps, edges, samples)
            seen.add(nxt)
            queue.append(nxt)
    tried = [Excursion(i, turns, radius, {n: e for (n, kk), e in edges.items() if kk == k and e is not None})
             for k, (i, turns, radius) in enumerate(plans)]
    reason = (
        "no cusp at this s_a"
        if not found_cusps
        else f"no chain of the {len(plans)} excursions tried takes posture {start} to posture {end} "
        f"(postures reached: {sorted(seen)})"
    )
    return Connection((s_a, s_b, s_c), g, start, end, False, [], None, tried, reason)


def _answer(
    legs: tuple[Fraction, Fraction, Fraction],
    geometry: Geometry,
    start: int,
    end: int,
    parent: dict[int, tuple[int, int]],
    plans: Sequence[tuple[int, int, Fraction]],
    found_cusps: Sequence[Cusp],
    edges: dict[tuple[int, int], int | None],
    samples: int,
) -> Connection:
    """The chain found by the search, tracked again as one closed path for ``start`` alone."""
    steps, node = [], end
    while node != start:
        node, k = parent[node]
        steps.append(k)
    steps.reverse()
    chain = []
    for k in steps:
        i, turns, radius = plans[k]
        chain.append(Excursion(i, turns, radius, {n: e for (n, kk), e in edges.items() if kk == k and e is not None}))
    here = legs[1:]
    pieces = [p for e in chain for p in _excursion_path(here, found_cusps[e.cusp], e.radius, e.turns).pieces]
    final = track_path(legs[0], LegPath.chain(here, pieces, True), geometry=geometry, samples=samples, only=[start])
    carried = final.carried[0]
    if carried.met is not None or carried.end != end:  # cannot happen: the same proofs, chained
        raise CertificationError("the chained path does not reproduce the excursions' permutation")
    return Connection(legs, geometry, start, end, True, chain, final, chain)


def _search(excursions: Sequence[Excursion], start: int, end: int) -> list[Excursion] | None:
    """The shortest chain of excursions taking ``start`` to ``end`` (breadth first), or None."""
    queue: deque[tuple[int, list[Excursion]]] = deque([(start, [])])
    seen = {start}
    while queue:
        node, chain = queue.popleft()
        for e in excursions:
            nxt = e.permutation.get(node)
            if nxt is None or nxt in seen:
                continue
            if nxt == end:
                return chain + [e]
            seen.add(nxt)
            queue.append((nxt, chain + [e]))
    return None
