"""Exact re-solves of batch rows: the rows the kernel flags, or whose legs no double holds.

The compiled kernel (:mod:`rpr3.numeric.batch`) flags a triple whenever its
numeric count could be wrong.  :func:`resolve_flagged` overwrites the counts
of the flagged rows by :func:`rpr3.certify.counting.exact_count`;
:func:`resolve_rows` re-solves rows of a
:class:`~rpr3.numeric.solution.BatchSolution` from exact legs, postures
included (:func:`rpr3.certify.postures.solve`), and marks them ``resolved``.
So every count the batch solver returns is exact, and a re-solved row's
postures are certified.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..certify.counting import exact_count
from ..core.geometry import Geometry
from ..core.numbers import gaussian_to_complex
from .limits import CONTINUUM
from .solution import BatchSolution

__all__ = ["resolve_flagged", "resolve_rows"]


def resolve_flagged(legs: np.ndarray, count: np.ndarray, flagged: np.ndarray, geometry: Geometry) -> None:
    """Overwrite ``count`` on the ``flagged`` rows by the exact count (in place).

    Each flagged row is re-solved by :func:`rpr3.certify.counting.exact_count`
    on its legs read as the rationals their decimals (``repr``) spell;
    infinitely many postures become :data:`~rpr3.numeric.limits.CONTINUUM`.

    Examples
    --------
    >>> from rpr3.core.designs import TRANSLATION_GEOMETRY
    >>> count = np.array([2, 2])
    >>> resolve_flagged(np.array([[5.0, 5.0, 5.0], [2.0, 3.5, 2.5]]), count, np.array([True, True]),
    ...                 TRANSLATION_GEOMETRY)
    >>> count.tolist()
    [-1, 4]
    """
    for i in np.flatnonzero(flagged):
        exact = exact_count([float(x) for x in legs[i]], geometry=geometry)
        count[i] = CONTINUUM if exact is None else exact


def resolve_rows(
    out: BatchSolution, rows: Sequence[int] | np.ndarray, legs: Sequence[Sequence[object]], geometry: Geometry
) -> None:
    """Re-solve ``rows`` of ``out`` exactly from ``legs`` (one exact triple per row), in place.

    With postures (:func:`~rpr3.numeric.batch.solve_batch`) each row takes
    count and postures from the certified :func:`~rpr3.certify.postures.solve`
    (sorted by ``alpha``, the residual that of the certified joints: rounding
    only); counts only, the count from
    :func:`~rpr3.certify.counting.exact_count`.  The rows are marked
    ``resolved``.  :func:`~rpr3.numeric.batch.solve_batch` calls it on the
    rows its kernel flags, with the rationals their decimals spell; a caller
    whose legs are exact values that no double holds passes those.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> from rpr3.numeric.batch import solve_batch
    >>> sol = solve_batch([[1 / 3, 0.5, 0.5]])
    >>> resolve_rows(sol, [0], [("1/3", "1/2", "1/2")], PAPER_GEOMETRY)
    >>> sol.count.tolist(), sol.resolved.tolist()
    ([0], [True])
    """
    from ..certify.postures import solve

    with_postures = out.alpha.shape[0] == len(out.count)
    base = np.array([gaussian_to_complex(k) for k in geometry.base])
    for i, exact_legs in zip(rows, legs):
        out.resolved[i] = True
        if not with_postures:
            exact = exact_count(exact_legs, geometry=geometry)
            out.count[i] = CONTINUUM if exact is None else exact
            out.continuum[i] = exact is None
            continue
        solution = solve(exact_legs, geometry=geometry)
        postures = sorted(solution.postures, key=lambda p: p.alpha)
        out.count[i] = CONTINUUM if solution.status == "positive-dimensional" else len(postures)
        out.continuum[i] = solution.status == "positive-dimensional"
        for name in ("alpha", "theta_a", "theta_b", "theta_c", "residual"):
            getattr(out, name)[i] = np.nan
        out.platform[i] = complex(np.nan, np.nan)
        lengths = np.array([float(s) for s in solution.legs])
        for k, p in enumerate(postures):
            out.alpha[i, k], out.theta_a[i, k], out.theta_b[i, k], out.theta_c[i, k] = p.alpha, *p.angles[:3]
            joints = np.array(p.platform)
            out.platform[i, k] = joints
            out.residual[i, k] = float(np.max(np.abs(np.abs(joints - base) - lengths) / lengths))
