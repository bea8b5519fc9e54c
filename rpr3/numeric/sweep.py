"""Design sweeps on Dask: one exact feature per design of a family, in parallel.

The family moves the platform joint ``c`` of a base design over a ``K x K``
grid of a rectangle of the complex plane (rational grid points, so every
design is exact).  Per design the sweep records, at a fixed ``s_a``:

* ``six_share``: the share of an ``n x n`` grid of legs ``(s_b, s_c)`` with
  six real assembly modes, from :func:`rpr3.numeric.batch.count_batch`
  (exact counts; flagged rows re-solved exactly);
* ``max_modes``: the largest count on that grid;
* ``cusps`` (only with ``with_cusps=True``, ~10 s a design): the number of
  cusps, :func:`rpr3.singular.cusps.cusps`, or -1 when a candidate stayed
  undecided.

:func:`run_sweep` starts a ``dask.distributed.LocalCluster`` with ``workers``
processes (one thread each) unless ``scheduler`` names a running one;
``workers=0`` computes serially in this process (the reference the tests
compare with).  Tasks are submitted with ``retries`` so a crashed worker's
design is recomputed elsewhere.  A tqdm progress bar goes to standard error,
only when it is a terminal unless ``progress`` says otherwise.
"""

from __future__ import annotations

import csv
import io
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import TypeAlias

import numpy as np

from ..core.geometry import Geometry
from .batch import count_batch

__all__ = ["SweepResult", "design_grid", "design_feature", "run_sweep"]

FIELDS = ("i", "j", "c_re", "c_im", "six_share", "max_modes", "cusps")

#: A row value: ``i, j, max_modes`` ints, ``c_re, c_im`` rational strings,
#: ``six_share`` a float, ``cusps`` an int or "" (not computed).
Cell: TypeAlias = "int | float | str"


@dataclass(frozen=True)
class SweepResult:
    """One row per design, in grid order (``i`` along the real axis, ``j`` along the imaginary one)."""

    rows: list[dict[str, Cell]]
    k: int

    def to_csv(self) -> str:
        """The table as CSV text (header ``FIELDS``)."""
        out = io.StringIO()
        writer = csv.DictWriter(out, fieldnames=FIELDS, lineterminator="\n")
        writer.writeheader()
        for row in self.rows:
            writer.writerow({k: row[k] for k in FIELDS})
        return out.getvalue()

    def grid(self, field: str) -> np.ndarray:
        """``field`` as a ``K x K`` array indexed ``[j, i]`` (rows: imaginary part)."""
        out = np.zeros((self.k, self.k))
        for row in self.rows:
            out[int(row["j"]), int(row["i"])] = float(row[field])
        return out


def design_grid(
    re_range: tuple[object, object], im_range: tuple[object, object], k: int
) -> list[tuple[int, int, Fraction, Fraction]]:
    """``(i, j, re, im)`` of the ``k x k`` rational grid over the rectangle, corners included.

    Examples
    --------
    >>> [(i, j, str(a), str(b)) for i, j, a, b in design_grid((0, 1), (2, 3), 2)][:2]
    [(0, 0, '0', '2'), (1, 0, '1', '2')]
    """
    if k < 2:
        raise ValueError("k must be at least 2")
    lo_r, hi_r, lo_i, hi_i = (Fraction(str(v)) for v in (*re_range, *im_range))
    return [
        (i, j, lo_r + (hi_r - lo_r) * i / (k - 1), lo_i + (hi_i - lo_i) * j / (k - 1))
        for j in range(k)
        for i in range(k)
    ]


def design_feature(
    base: Geometry,
    point: tuple[int, int, Fraction, Fraction],
    sa: float,
    sb_range: tuple[float, float],
    sc_range: tuple[float, float],
    n: int,
    with_cusps: bool = False,
) -> dict[str, Cell]:
    """The row of one design: ``base`` with its platform joint ``c`` moved to ``point``.

    Examples
    --------
    >>> from rpr3.core.designs import SIX_MODE_GEOMETRY
    >>> row = design_feature(SIX_MODE_GEOMETRY, (0, 0, Fraction(13), Fraction(16)), 15, (14, 18), (15, 19), 3)
    >>> row["max_modes"] >= 2, 0 <= row["six_share"] <= 1
    (True, True)
    """
    i, j, re, im = point
    geometry = Geometry(
        A=base.A,
        B=base.B,
        C=base.C,
        a=base.a,
        b=base.b,
        c=f"{re}{'+' if im >= 0 else '-'}{abs(im)}*I",
    )
    sb = np.linspace(*sb_range, n)
    sc = np.linspace(*sc_range, n)
    B, C = np.meshgrid(sb, sc)
    legs = np.column_stack([np.full(B.size, float(sa)), B.ravel(), C.ravel()])
    counts = count_batch(legs, geometry, workers=1)
    row: dict[str, Cell] = {
        "i": i,
        "j": j,
        "c_re": str(re),
        "c_im": str(im),
        "six_share": round(float(np.mean(counts == 6)), 12),
        "max_modes": int(counts.max()),
        "cusps": "",
    }
    if with_cusps:
        from ..errors import CertificationError
        from ..singular.cusps import cusps

        try:
            row["cusps"] = len(cusps(Fraction(str(sa)), geometry=geometry))
        except CertificationError:
            row["cusps"] = -1
    return row


def run_sweep(
    base: Geometry,
    re_range: tuple[object, object],
    im_range: tuple[object, object],
    k: int,
    *,
    sa: float,
    sb_range: tuple[float, float],
    sc_range: tuple[float, float],
    n: int,
    with_cusps: bool = False,
    workers: int = 2,
    scheduler: str | None = None,
    progress: bool | None = None,
    retries: int = 2,
) -> SweepResult:
    """Compute :func:`design_feature` over the ``k x k`` family, on Dask (see the module docstring).

    Examples
    --------
    >>> from rpr3.core.designs import SIX_MODE_GEOMETRY
    >>> res = run_sweep(SIX_MODE_GEOMETRY, (12, 14), (15, 17), 2, sa=15, sb_range=(14, 18),
    ...                 sc_range=(15, 19), n=3, workers=0)
    >>> len(res.rows), res.to_csv().splitlines()[0]
    (4, 'i,j,c_re,c_im,six_share,max_modes,cusps')
    """
    points = design_grid(re_range, im_range, k)
    show = sys.stderr.isatty() if progress is None else progress
    from tqdm import tqdm

    bar = tqdm(total=len(points), desc="designs", file=sys.stderr, disable=not show)
    args = (sa, (sb_range[0], sb_range[1]), (sc_range[0], sc_range[1]), n, with_cusps)
    try:
        if workers == 0 and scheduler is None:
            rows = []
            for p in points:
                rows.append(design_feature(base, p, *args))
                bar.update()
            return SweepResult(rows, k)
        rows = _on_dask(base, points, args, workers, scheduler, retries, bar)
    finally:
        bar.close()
    return SweepResult(sorted(rows, key=lambda r: (r["j"], r["i"])), k)


def _on_dask(
    base: Geometry,
    points: Sequence[tuple],
    args: tuple,
    workers: int,
    scheduler: str | None,
    retries: int,
    bar: object,
) -> list[dict[str, Cell]]:
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=40,
        )
    try:
        with Client(cluster if cluster is not None else scheduler) as client:
            futures = client.map(
                design_feature,
                [base] * len(points),
                points,
                *[[a] * len(points) for a in args],
                retries=retries,
                pure=True,
            )
            rows = []
            for future in as_completed(futures):
                rows.append(future.result())
                bar.update()  # type: ignore[attr-defined]
            return rows
    finally:
        if cluster is not None:
            cluster.close()
