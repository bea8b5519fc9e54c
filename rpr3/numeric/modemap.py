"""Assembly-mode maps: the number of real postures over a grid of two legs.

For a fixed ``s_a`` the plane of ``(s_b, s_c)`` splits into regions of 0, 2,
4 or 6 real postures (roots on the unit circle come and go in pairs), whose
borders are the singular configurations.  :func:`assembly_mode_counts`
samples it with :func:`rpr3.numeric.batch.count_batch`; :func:`assembly_mode_map`
draws it with :func:`rpr3.plot.figures.assembly_mode_map_figure`.
"""
from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from .batch import count_batch
from ..plot.figures import assembly_mode_map_figure
from ..core.geometry import Geometry, PAPER_GEOMETRY

__all__ = ["MAX_SAMPLES", "assembly_mode_counts", "assembly_mode_map"]

#: Samples per axis at most (a 2000 x 2000 map is four million triples).
MAX_SAMPLES = 2000


def _check(sa: float, sb_range: tuple[float, float], sc_range: tuple[float, float], n: int) -> None:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 2 <= n <= MAX_SAMPLES:
        raise ValueError(f"n must be an integer from 2 to {MAX_SAMPLES}, got {n!r}")
    if not (math.isfinite(sa) and sa > 0):
        raise ValueError(f"sa must be a positive number, got {sa!r}")
    for name, (lo, hi) in (("sb_range", sb_range), ("sc_range", sc_range)):
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
            raise ValueError(f"{name} must satisfy 0 < low < high, got ({lo!r}, {hi!r})")


def assembly_mode_counts(geometry: Geometry, sa: float, sb_range: tuple[float, float],
                         sc_range: tuple[float, float], n: int) -> np.ndarray:
    """``counts[i, j]``: real postures for ``s_b = sb[j]``, ``s_c = sc[i]`` (``np.meshgrid`` layout).

    ``sb = np.linspace(*sb_range, n)`` and likewise ``sc``.

    Examples
    --------
    >>> assembly_mode_counts(PAPER_GEOMETRY, 3.5, (3.0, 6.0), (5.0, 7.5), 2).tolist()
    [[2, 2], [4, 4]]
    """
    _check(float(sa), tuple(map(float, sb_range)), tuple(map(float, sc_range)), n)
    sb, sc = np.meshgrid(np.linspace(*sb_range, n), np.linspace(*sc_range, n))
    legs = np.stack([np.full(sb.size, float(sa)), sb.ravel(), sc.ravel()], axis=1)
    return count_batch(legs, geometry).reshape(n, n)


def assembly_mode_map(geometry: Geometry = PAPER_GEOMETRY, sa: float = 2.0, sb_range: tuple[float, float] = (1.0, 8.0),
                      sc_range: tuple[float, float] = (1.0, 8.0), n: int = 400, *, title: str | None = None) -> Figure:
    """The assembly-mode map as a figure (save it with :func:`rpr3.plot.figures.save_svg`).

    Examples
    --------
    >>> fig = assembly_mode_map(PAPER_GEOMETRY, 2.0, (3.0, 4.0), (2.0, 3.0), 3)
    >>> fig.axes[0].images[0].get_array().shape
    (3, 3)
    """
    counts = assembly_mode_counts(geometry, sa, sb_range, sc_range, n)
    return assembly_mode_map_figure(counts, sb_range, sc_range, sa, title=title)
