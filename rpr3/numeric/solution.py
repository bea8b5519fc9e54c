"""The batch solver's result: real postures of many leg triples as arrays, named columns or a table.

:func:`~rpr3.numeric.batch.solve_batch` returns a :class:`BatchSolution`, one
row per leg triple, its postures padded with NaN (a result of counts only
has posture arrays with no rows).  It reads as named columns, a
``pyarrow.Table`` or a ``pandas.DataFrame`` that record the geometry and the
package version (the tables of the ``batch`` command), and
:func:`~rpr3.numeric.resolve.resolve_rows` re-solves rows of it exactly.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.geometry import Geometry
from ..errors import InputError, require
from .limits import CONTINUUM, MAX_POSTURES

__all__ = ["BatchSolution"]


@dataclass
class BatchSolution:
    """Real postures of many leg triples, padded to :data:`~rpr3.numeric.limits.MAX_POSTURES` with NaN.

    Attributes
    ----------
    legs : ndarray
        The ``(N, 3)`` leg lengths.
    count : ndarray
        The exact number of real postures of each triple, shape ``(N,)``
        (``int64``); :data:`~rpr3.numeric.limits.CONTINUUM` (``-1``) for infinitely many.
    alpha, theta_a, theta_b, theta_c : ndarray
        Angles in degrees, ``(-180, 180]``, shape ``(N, 6)``, sorted by
        ``alpha``; NaN past the kernel's count.
    platform : ndarray
        ``(O_a, O_b, O_c)`` of each posture (complex), shape ``(N, 6, 3)``.
    residual : ndarray
        ``max_k | |O_k - K| - s_k | / s_k``, at most ``1e-10``, shape ``(N, 6)``.
    resolved : ndarray
        Booleans, shape ``(N,)``: triples the kernel flagged (:mod:`rpr3.numeric.batch`),
        re-solved by the certified :func:`~rpr3.certify.postures.solve`: their
        postures are its certified ones (residual included), ``count`` of them.
        Every row, re-solved or not, has ``count`` non-NaN postures (none for
        a continuum).
    continuum : ndarray
        Booleans, shape ``(N,)``: ``count == CONTINUUM``.
    """

    legs: np.ndarray
    count: np.ndarray
    alpha: np.ndarray
    theta_a: np.ndarray
    theta_b: np.ndarray
    theta_c: np.ndarray
    platform: np.ndarray
    residual: np.ndarray
    resolved: np.ndarray
    continuum: np.ndarray
    geometry: Geometry | None = None

    def columns(self, postures: bool = True) -> dict[str, np.ndarray]:
        """The result as named columns, one row per triple: the table of :meth:`to_arrow`.

        ``s_a, s_b, s_c`` (the legs), ``count`` (:data:`~rpr3.numeric.limits.CONTINUUM` for
        infinitely many), ``resolved``, then with ``postures`` for each ``k``
        of 1..6: ``alpha_k, theta_a_k, theta_b_k, theta_c_k`` (degrees),
        ``o_a_x_k, o_a_y_k, o_b_x_k, o_b_y_k, o_c_x_k, o_c_y_k`` (the
        platform joints) and ``residual_k``, NaN past ``count``.

        Examples
        --------
        >>> from rpr3.numeric.batch import solve_batch
        >>> cols = solve_batch([[2, 3.5, 2.5]]).columns()
        >>> list(cols)[:6], len(cols), cols["alpha_1"].round(2).tolist()
        (['s_a', 's_b', 's_c', 'count', 'resolved', 'alpha_1'], 71, [-19.18])
        """
        out = {"s_a": self.legs[:, 0], "s_b": self.legs[:, 1], "s_c": self.legs[:, 2]}
        out |= {"count": self.count, "resolved": self.resolved}
        if postures:
            if self.alpha.shape[0] != len(self.count):
                raise InputError("this result holds counts only (count_batch): no posture columns")
            for k in range(MAX_POSTURES):
                n = k + 1
                out |= {f"alpha_{n}": self.alpha[:, k], f"theta_a_{n}": self.theta_a[:, k]}
                out |= {f"theta_b_{n}": self.theta_b[:, k], f"theta_c_{n}": self.theta_c[:, k]}
                for j, joint in enumerate("abc"):
                    out[f"o_{joint}_x_{n}"] = self.platform[:, k, j].real
                    out[f"o_{joint}_y_{n}"] = self.platform[:, k, j].imag
                out[f"residual_{n}"] = self.residual[:, k]
        return out

    def metadata(self) -> dict[str, str]:
        """What a table of this result records about itself: the geometry and the package version (JSON)."""
        from .._version import __version__

        geometry = None if self.geometry is None else self.geometry.to_dict()
        return {"rpr3": json.dumps({"version": __version__, "geometry": geometry, "count_continuum": CONTINUUM})}

    def to_arrow(self, postures: bool = True) -> Any:
        """A ``pyarrow.Table`` of :meth:`columns`, :meth:`metadata` in its schema (needs pyarrow: the ``data`` extra).

        Examples
        --------
        >>> from rpr3.numeric.batch import solve_batch
        >>> table = solve_batch([[2, 3.5, 2.5], [3.5, 6, 7.5]]).to_arrow(postures=False)
        >>> table.column_names, table["count"].to_pylist()
        (['s_a', 's_b', 's_c', 'count', 'resolved'], [2, 4])
        """
        pa: Any = require("pyarrow", "Arrow tables", "data")
        return pa.table(self.columns(postures)).replace_schema_metadata(self.metadata())

    def to_pandas(self, postures: bool = True) -> Any:
        """A ``pandas.DataFrame`` of :meth:`columns`, :meth:`metadata` in ``attrs`` (needs pandas: the ``data`` extra).

        Examples
        --------
        >>> from rpr3.numeric.batch import solve_batch
        >>> frame = solve_batch([[2, 3.5, 2.5]]).to_pandas()
        >>> int(frame.loc[0, "count"]), round(float(frame.loc[0, "alpha_2"]), 2)
        (2, 19.18)
        """
        pd: Any = require("pandas", "pandas data frames", "data")
        frame = pd.DataFrame(self.columns(postures))
        frame.attrs.update(self.metadata())
        return frame

    def __repr__(self) -> str:
        return (
            f"BatchSolution(N={len(self.count)}, postures={int(self.count[self.count > 0].sum())}, "
            f"resolved={int(self.resolved.sum())}, continuum={int(self.continuum.sum())})"
        )
