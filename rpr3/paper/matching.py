"""Pairing printed points with the recomputed ones they stand for.

The paper lists its solutions in its own order, and some of their printed
coordinates are wrong; :func:`match_printed` pairs them with the recomputed
ones whatever order either lists them in.  Used by the errata check and by
the paper's figures (to draw the postures in the order of the paper's ``S``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from ..core.angles import angle_gap
from ..errors import InputError
from .errata_rules import classify_complex
from .transcription import parse_printed_complex

__all__ = ["lenient_complex", "point_score", "posture_distance", "match_printed"]


def lenient_complex(text: str) -> complex | None:
    """A printed complex number, read with its ``i`` put back if it lost it; None if unreadable.

    Examples
    --------
    >>> lenient_complex("-0.298-0.954"), lenient_complex("x")
    ((-0.298-0.954j), None)
    """
    for t in (text, text + "i"):
        try:
            return parse_printed_complex(t)
        except ValueError:
            continue
    return None


def point_score(printed: Sequence[str], point: Sequence[Any]) -> tuple[int, float]:
    """Fewer disagreeing coordinates first, then the smaller distance.

    The default score of :func:`match_printed`.

    Examples
    --------
    >>> bad, dist = point_score(["1.000", "0.500"], [1 + 0j, 0.6 + 0j])
    >>> bad, round(dist, 6)
    (1, 0.1)
    """
    bad, dist = 0, 0.0
    for text, z in zip(printed, point):
        bad += classify_complex(text, z) is not None
        w = lenient_complex(text)
        dist += abs(w - complex(z)) if w is not None else 0.0
    return (bad, dist)


def posture_distance(printed: Sequence[Any], posture: Any) -> float:
    """Sum of the gaps, in degrees modulo 360, between printed angles and ``posture.angles``.

    The score :func:`match_printed` uses to pair the paper's ``S`` (or the
    angles of a drawing) with the recomputed postures.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> posture = SimpleNamespace(angles=(95.33, 163.30, -63.17, -19.18))
    >>> round(posture_distance(["95.32", "163.3", "-63.16", "-379.18"], posture), 6)
    0.02
    """
    return sum(abs(angle_gap(p, a)) for p, a in zip(printed, posture.angles))


def match_printed(
    printed: Sequence[Any], candidates: Sequence[Any], score: Callable[[Any, Any], Any] | None = None
) -> list[int]:
    """For each printed point, the index of the recomputed one it stands for.

    Every (printed, candidate) pair is scored, and pairs are taken best score
    first, each printed point and each candidate at most once; so the paper's
    solutions are paired with ours whatever order either lists them in, and a
    misprinted coordinate cannot pull a point to the wrong partner.

    Parameters
    ----------
    printed : sequence
        The printed points, e.g. the rows of the paper's ``V(I)``.
    candidates : sequence
        The recomputed points, at least as many.
    score : callable, optional
        ``score(printed_point, candidate)``, smaller is better.  By default
        points are sequences of printed complex numbers and of recomputed
        ones: the fewer coordinates that disagree at the paper's rounding
        (:func:`~rpr3.paper.errata_rules.classify_complex`), then the smaller distance, wins.  For
        angles use :func:`.posture_distance`.

    Returns
    -------
    list of int
        ``candidates`` indices, one per printed point, all different.

    Raises
    ------
    InputError
        If there are more printed points than candidates.

    Examples
    --------
    >>> match_printed([["1.000"], ["-1.000"]], [[-1 + 0j], [1 + 0j], [1j]])
    [1, 0]
    >>> match_printed([["0.01-i", "0.6"]], [[1j, 0.6], [-1j, 0.6]])
    [1]
    """
    if len(printed) > len(candidates):
        raise InputError(f"{len(printed)} printed points but only {len(candidates)} recomputed ones")
    score = point_score if score is None else score
    pairs = sorted(
        ((score(p, c), i, j) for i, p in enumerate(printed) for j, c in enumerate(candidates)),
        key=lambda t: (t[0], t[1], t[2]),
    )
    chosen: dict[int, int] = {}
    used: set[int] = set()
    for _, i, j in pairs:
        if i not in chosen and j not in used:
            chosen[i] = j
            used.add(j)
    return [chosen[i] for i in range(len(printed))]
