"""Assembly-mode maps: the exact number of real postures over a grid of two legs.

For a fixed ``s_a`` the plane of ``(s_b, s_c)`` splits into regions of 0, 2,
4 or 6 real postures (roots on the unit circle come and go in pairs), whose
borders are the singular configurations.  :func:`assembly_mode_counts`
samples it with :func:`rpr3.numeric.batch.count_batch_resolved` (exact counts:
the samples the fast kernel doubts are re-solved exactly);
:func:`rpr3.plot.maps.assembly_mode_map` draws it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..core.geometry import PAPER_GEOMETRY, Geometry  # noqa: F401  (PAPER_GEOMETRY: the doctests use it)
from ..errors import InputError
from .batch import CONTINUUM, count_batch_resolved
from .limits import MAX_SAMPLES

__all__ = ["MAX_SAMPLES", "ModeCounts", "assembly_mode_counts"]

#: Triples counted between two calls of ``on_progress`` (and two chances to stop on SIGINT).
_BLOCK = 1 << 16


@dataclass(frozen=True)
class ModeCounts:
    """Exact counts of real postures on a grid of ``(s_b, s_c)``.

    Attributes
    ----------
    counts : ndarray
        ``counts[i, j]`` for ``s_b = sb[j]``, ``s_c = sc[i]`` (``np.meshgrid``
        layout), ``int64``; :data:`rpr3.numeric.batch.CONTINUUM` (``-1``)
        where there are infinitely many postures.
    resolved : int
        How many samples the fast kernel flagged and
        :func:`rpr3.certify.counting.exact_count` re-solved.
    continuum : ndarray
        Booleans, the shape of ``counts``: the samples with infinitely many postures.
    flagged : ndarray
        Booleans, the shape of ``counts``: the samples re-solved exactly.
    sb, sc : ndarray
        The axes: ``counts[i, j]`` is at ``s_b = sb[j]``, ``s_c = sc[i]``.
    """

    counts: np.ndarray
    resolved: int
    continuum: np.ndarray
    flagged: np.ndarray
    sb: np.ndarray
    sc: np.ndarray


def _check(sa: float, sb_range: tuple[float, ...], sc_range: tuple[float, ...], n: object) -> None:
    # the ranges as the caller's iterables read them (their length is checked here), ``n`` as given
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 2 <= n <= MAX_SAMPLES:
        raise InputError(f"n must be an integer from 2 to {MAX_SAMPLES}, got {n!r}")
    if not (math.isfinite(sa) and sa > 0):
        raise InputError(f"sa must be a positive number, got {sa!r}")
    for name, (lo, hi) in (("sb_range", sb_range), ("sc_range", sc_range)):
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
            raise InputError(f"{name} must satisfy 0 < low < high, got ({lo!r}, {hi!r})")


def assembly_mode_counts(
    geometry: Geometry,
    sa: float,
    sb_range: tuple[float, float],
    sc_range: tuple[float, float],
    n: int,
    on_progress: Callable[[int], None] | None = None,
) -> ModeCounts:
    """The exact counts over ``sb = np.linspace(*sb_range, n)`` and likewise ``sc``.

    ``on_progress(k)`` is called after each block of ``k`` triples (a
    progress bar; an interrupt then stops between blocks).

    Examples
    --------
    >>> m = assembly_mode_counts(PAPER_GEOMETRY, 3.5, (3.0, 6.0), (5.0, 7.5), 2)
    >>> m.counts.tolist(), m.resolved, bool(m.continuum.any())
    ([[2, 2], [4, 4]], 0, False)
    >>> from rpr3.core.designs import TRANSLATION_GEOMETRY      # congruent triangles, s_a = s_b = s_c
    >>> m = assembly_mode_counts(TRANSLATION_GEOMETRY, 5.0, (5.0, 6.0), (5.0, 6.0), 2)
    >>> m.counts.tolist(), m.continuum.tolist()
    ([[-1, 4], [4, 4]], [[True, False], [False, False]])
    """
    _check(float(sa), tuple(map(float, sb_range)), tuple(map(float, sc_range)), n)
    sb_axis, sc_axis = np.linspace(*sb_range, n), np.linspace(*sc_range, n)
    sb, sc = np.meshgrid(sb_axis, sc_axis)
    legs = np.stack([np.full(sb.size, float(sa)), sb.ravel(), sc.ravel()], axis=1)
    count = np.empty(len(legs), dtype=np.int64)
    resolved = np.empty(len(legs), dtype=bool)
    for lo in range(0, len(legs), _BLOCK):
        block = slice(lo, lo + _BLOCK)
        count[block], resolved[block] = count_batch_resolved(legs[block], geometry)
        if on_progress is not None:
            on_progress(len(legs[block]))
    counts = count.reshape(n, n)
    return ModeCounts(counts, int(resolved.sum()), counts == CONTINUUM, resolved.reshape(n, n), sb_axis, sc_axis)
