"""Design sweeps: features of every design of a family, in chunks, serially or on Dask, into a dataset.

A sweep is a :class:`SweepSpec`: a :class:`~rpr3.numeric.family.Family` of
designs, a :class:`LegGrid` (a fixed ``s_a`` and an ``n x n`` grid of exact
rational legs ``(s_b, s_c)``), the features to compute and the chunk size.
Per design, each feature named adds its columns
(:data:`~rpr3.numeric.features.FEATURES`, the registry of features):

* ``shares``: ``legs_0`` ... ``legs_6`` and ``legs_continuum``, how many legs
  of the grid have that many real postures (exact counts:
  :func:`rpr3.numeric.batch.count_batch_resolved`, every row the kernel
  flags decided by :func:`rpr3.certify.counting.exact_count` at its rational
  legs), and ``share_0``, ``share_2``, ``share_4``, ``share_6`` (those counts
  over ``n**2``);
* ``max_modes``: the largest count on the grid (exact);
* ``cusps``: the number of cusps at ``s_a`` (:func:`rpr3.singular.cusps.cusps`,
  proven and complete);
* ``shared_orientations``: the number of points at ``s_a`` where a fold
  posture and a regular one share an orientation
  (:func:`rpr3.singular.cusps.shared_orientations`);
* ``nodes``: ``crunodes``, ``acnodes`` and ``nodes``, the nodes of the
  singular curve at ``s_a`` (:func:`rpr3.singular.nodes.nodes`, proven:
  two real singular postures with the same legs, or a complex pair);
* ``curve_length``: ``curve_length_lo`` and ``curve_length_hi``, a certified
  enclosure of the singular curve's length in the leg window
  (``SingularCurve.length``);
* ``mode_change``: ``mode_change_found``, whether a proven non-singular
  path of legs carries the posture ``start`` of the legs ``start_legs`` (see
  :class:`SweepSpec`) to another of their postures
  (``rpr3.singular.connect.connect``, tried for every other posture); false
  means that none of the paths it tries does, not that none exists; null when
  the design has no posture ``start`` there or the legs are singular.

A proven feature is null for a design where its proof stayed undecided, or
where it is not defined (a design singular at every posture).

A feature whose function the installed :mod:`rpr3.singular` does not provide
is refused when the sweep is made
(:func:`~rpr3.numeric.features.available_features`).  Every row also holds
the design's index, its parameter values (exact strings) and indices, and its
six joints (exact strings); :func:`~rpr3.numeric.features.sweep_columns`
lists the columns in order, and :func:`sweep` returns the rows as a
:class:`~rpr3.numeric.table.SweepTable`.

**Chunks.**  Designs ``[k c, (k + 1) c)`` form chunk ``k`` (``c`` the chunk
size, by default sized from the cost estimates of
:data:`~rpr3.numeric.features.FEATURES` to run for about
:data:`CHUNK_SECONDS` seconds, and at most an eighth of the family).  A chunk
is one task: a worker imports the compiled kernel once and keeps it for every
chunk it is given.  :func:`sweep` runs the chunks serially (``workers=0``), on
a ``dask.distributed.LocalCluster`` of ``workers`` processes, or on a running
scheduler (``scheduler``) (:mod:`rpr3.numeric.cluster`); the results are written chunk by chunk into a
Parquet dataset (:mod:`rpr3.numeric.dataset`) as they come, so an interrupted
sweep resumed with ``resume=True`` computes only the missing chunks, and the
dataset is the same as an uninterrupted run's.  The chunking depends on the
sweep only, never on the workers.

Examples
--------
>>> from rpr3.numeric.family import platform_c_family
>>> spec = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 2), LegGrid(15, (14, 18), (15, 19), 3))
>>> table = sweep(spec)
>>> len(table), table.columns["c"][0], table.columns["max_modes"]
(4, '12 + 15*I', [6, 6, 6, 6])
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import numpy as np

from .._version import __version__
from ..core.geometry import parse_legs
from ..core.numbers import positive_rational
from ..errors import CertificationError, InputError
from .cluster import open_cluster, run_chunks
from .dataset import Dataset
from .family import JOINTS, Family, family_from_dict
from .features import DEFAULT_FEATURES, FEATURES, available_features, sweep_columns
from .limits import LEG_RANGE
from .table import SweepTable, read_sweep

__all__ = [
    "CHUNK_SECONDS",
    "MAX_LEGS",
    "LegGrid",
    "SweepSpec",
    "sweep_spec_from_dict",
    "compute_chunk",
    "sweep",
]

#: The leg grid has at most this many points per axis (``n**2`` triples a design, 24 bytes each).
MAX_LEGS = 1000
#: A chunk is sized to run for about this long (seconds, from the cost estimates).
CHUNK_SECONDS = 10.0


def _kernel_leg(value: Fraction, option: str) -> Fraction:
    """``value``, refused outside the batch kernel's range (its doubles' fourth powers)."""
    low, high = LEG_RANGE
    if not low <= value <= high:
        shown = f"{float(value):g}" if value < 1e300 else "more than 1e300"
        raise InputError(f"{option} must lie within {low:g} .. {high:g} (the batch kernel's doubles), got {shown}")
    return value


@dataclass(frozen=True)
class LegGrid:
    """A fixed ``s_a`` and the ``n x n`` grid of exact legs ``s_b, s_c`` over two ranges, ends included.

    Examples
    --------
    >>> grid = LegGrid(15, (14, 18), ("15", "19"), 3)
    >>> grid.exact()[:2], grid.floats().shape
    ([(Fraction(15, 1), Fraction(14, 1), Fraction(15, 1)), (Fraction(15, 1), Fraction(16, 1), Fraction(15, 1))], (9, 3))
    """

    sa: Fraction
    sb_range: tuple[Fraction, Fraction]
    sc_range: tuple[Fraction, Fraction]
    n: int

    def __init__(self, sa: object, sb_range: Sequence[object], sc_range: Sequence[object], n: int) -> None:
        object.__setattr__(self, "sa", _kernel_leg(positive_rational(sa, "--sa"), "--sa"))
        for name, given in (("sb_range", sb_range), ("sc_range", sc_range)):
            option = "--" + name.replace("_", "-")
            if len(given) != 2:
                raise InputError(f"{option} needs two values LO HI")
            lo, hi = (_kernel_leg(positive_rational(v, option), option) for v in given)
            if not lo < hi:
                raise InputError(f"{option} must be increasing, got {lo} {hi}")
            object.__setattr__(self, name, (lo, hi))
        if type(n) is not int or not 2 <= n <= MAX_LEGS:
            raise InputError(f"--n must be an integer from 2 to {MAX_LEGS}, got {n!r:.40}")
        object.__setattr__(self, "n", n)

    def _axis(self, lo: Fraction, hi: Fraction) -> list[Fraction]:
        return [lo + (hi - lo) * Fraction(k, self.n - 1) for k in range(self.n)]

    def exact(self) -> list[tuple[Fraction, Fraction, Fraction]]:
        """The ``n**2`` triples ``(s_a, s_b, s_c)``, ``s_b`` varying fastest."""
        return [self.exact_at(i) for i in range(self.n * self.n)]

    def exact_at(self, i: int) -> tuple[Fraction, Fraction, Fraction]:
        """Triple number ``i`` of :meth:`exact` (without building the others)."""
        row, col = divmod(i, self.n)
        (b0, b1), (c0, c1) = self.sb_range, self.sc_range
        return (self.sa, b0 + (b1 - b0) * Fraction(col, self.n - 1), c0 + (c1 - c0) * Fraction(row, self.n - 1))

    def floats(self) -> np.ndarray:
        """:meth:`exact` rounded to doubles (each correctly), shape ``(n**2, 3)``."""
        sb, sc = (np.array([float(x) for x in self._axis(*r)]) for r in (self.sb_range, self.sc_range))
        B, C = np.meshgrid(sb, sc)
        return np.column_stack([np.full(B.size, float(self.sa)), B.ravel(), C.ravel()])

    def to_dict(self) -> dict[str, Any]:
        return {
            "sa": str(self.sa),
            "sb_range": [str(x) for x in self.sb_range],
            "sc_range": [str(x) for x in self.sc_range],
            "n": self.n,
        }


@dataclass(frozen=True)
class SweepSpec:
    """What a sweep computes: the family, the leg grid, the features, the chunk size.

    ``chunk_size`` ``None`` sizes chunks from the cost estimates (see the
    module docstring).  ``start`` is ``(legs, posture)``, the start of the
    ``mode_change`` feature: three leg lengths and a posture index in the
    order of :func:`rpr3.certify.postures.solve`.

    Raises
    ------
    InputError
        For an unknown or unavailable feature, a column name used twice, or a
        chunk size out of range.
    """

    family: Family
    legs: LegGrid
    features: tuple[str, ...] = DEFAULT_FEATURES
    chunk_size: int = 0
    start: tuple[tuple[Fraction, Fraction, Fraction], int] | None = None

    def __init__(
        self,
        family: Family,
        legs: LegGrid,
        features: Sequence[str] = DEFAULT_FEATURES,
        chunk_size: int | None = None,
        start: tuple[Sequence[object], int] | None = None,
    ) -> None:
        features = tuple(dict.fromkeys(features))
        unknown = [f for f in features if f not in FEATURES]
        if unknown or not features:
            named = ", ".join(unknown) or "(none)"
            raise InputError(f"--features: unknown feature(s) {named}; known: {', '.join(FEATURES)}")
        missing = [f for f in features if f not in available_features()]
        if missing:
            needs = ", ".join(".".join(FEATURES[f].needs or ()) for f in missing)
            raise InputError(f"--features {', '.join(missing)}: this version of rpr3 has no {needs}")
        object.__setattr__(self, "family", family)
        object.__setattr__(self, "legs", legs)
        object.__setattr__(self, "features", features)
        if ("mode_change" in features) != (start is not None):
            raise InputError("the mode_change feature needs a start (legs and posture), and a start needs that feature")
        if start is not None:
            posture = start[1]
            if type(posture) is not int or not 0 <= posture < 6:
                raise InputError(f"the start posture must be an integer from 0 to 5, got {posture!r:.40}")
            object.__setattr__(self, "start", (parse_legs(start[0]), posture))
        if chunk_size is None:
            seconds = sum(FEATURES[f].cost(legs.n) for f in features)
            chunk_size = max(1, min(int(CHUNK_SECONDS / seconds), -(-len(family) // 8)))
        if type(chunk_size) is not int or not 1 <= chunk_size <= len(family):
            raise InputError(f"--chunk-size must be an integer from 1 to {len(family)}, got {chunk_size!r:.40}")
        object.__setattr__(self, "chunk_size", chunk_size)
        names = [name for name, _ in self._columns()]
        if len(set(names)) != len(names):
            clash = sorted({n for n in names if names.count(n) > 1})
            raise InputError(f"the parameter name(s) {', '.join(clash)} clash with a column of the sweep")

    @property
    def chunks(self) -> int:
        """The number of chunks."""
        return -(-len(self.family) // self.chunk_size)

    def _columns(self) -> list[tuple[str, str]]:
        return sweep_columns(self.family.names, self.features)

    def column_types(self) -> dict[str, str]:
        """Every column of the table, in order, with its type."""
        return dict(self._columns())

    def _start_dict(self) -> dict[str, Any]:
        if self.start is None:
            return {}
        return {"start": {"legs": [str(x) for x in self.start[0]], "posture": self.start[1]}}

    def to_dict(self) -> dict[str, Any]:
        """The sweep as JSON data (exact strings), stored with its results."""
        return {
            "rpr3": __version__,
            "family": self.family.to_dict(),
            "legs": self.legs.to_dict(),
            "features": list(self.features),
            "chunk_size": self.chunk_size,
            "designs": len(self.family),
        } | self._start_dict()


def sweep_spec_from_dict(data: Mapping[str, Any]) -> SweepSpec:
    """The :class:`SweepSpec` that :meth:`SweepSpec.to_dict` describes (a dataset's or ``--json``'s description).

    Raises
    ------
    InputError
        For a missing key, or what :class:`SweepSpec` refuses.

    Examples
    --------
    >>> from rpr3.numeric.family import platform_c_family
    >>> spec = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 2), LegGrid(15, (14, 18), (15, 19), 3))
    >>> sweep_spec_from_dict(spec.to_dict()) == spec
    True
    """
    try:
        legs, start = data["legs"], data.get("start")
        return SweepSpec(
            family_from_dict(data["family"]),
            LegGrid(legs["sa"], legs["sb_range"], legs["sc_range"], legs["n"]),
            data["features"],
            data["chunk_size"],
            None if start is None else (start["legs"], start["posture"]),
        )
    except (KeyError, TypeError) as err:
        raise InputError(f"not the description of a sweep (no {err!s:.60})") from None


def _counts(spec: SweepSpec, geometry: Any, floats: np.ndarray) -> np.ndarray:
    """Exact counts on the leg grid: the kernel's, and ``exact_count`` at the rational legs where it is unsure."""
    from ..certify.counting import exact_count
    from .batch import count_batch_resolved
    from .limits import CONTINUUM

    count, flagged = count_batch_resolved(floats, threads=1, exact=False, geometry=geometry)
    for i in np.flatnonzero(flagged):
        value = exact_count(spec.legs.exact_at(int(i)), geometry=geometry)
        count[i] = CONTINUUM if value is None else value
    return count


def _proven(fn: Callable[[], Any]) -> Any:
    """``fn()``, or ``None`` (a null in the table) when its proof stayed undecided or it is undefined."""
    try:
        return fn()
    except (CertificationError, InputError):  # InputError: a design singular at every posture, say
        return None


def _interval(value: Any) -> tuple[float, float]:
    """The float ends of an enclosure: a ``flint.arb`` or a pair ``(lo, hi)``."""
    if hasattr(value, "lower") and hasattr(value, "upper"):
        return float(value.lower()), float(value.upper())
    lo, hi = value
    return float(lo), float(hi)


def _design_features(spec: SweepSpec, geometry: Any, floats: np.ndarray) -> dict[str, Any]:
    row: dict[str, Any] = {}
    features = set(spec.features)
    sa = spec.legs.sa
    if features & {"shares", "max_modes"}:
        count = _counts(spec, geometry, floats)
        if "shares" in features:
            histogram = np.bincount(count[count >= 0], minlength=7)
            row |= {f"legs_{k}": int(histogram[k]) for k in range(7)}
            row["legs_continuum"] = int(np.sum(count < 0))
            row |= {f"share_{k}": int(histogram[k]) / len(count) for k in (0, 2, 4, 6)}
        if "max_modes" in features:
            row["max_modes"] = int(count.max())
    if "cusps" in features:
        from ..singular.cusps import cusps

        row["cusps"] = _proven(lambda: len(cusps(sa, geometry=geometry)))
    if "shared_orientations" in features:
        from ..singular.cusps import shared_orientations

        row["shared_orientations"] = _proven(lambda: len(shared_orientations(sa, geometry=geometry)))
    if "nodes" in features:
        from ..singular.nodes import nodes

        kinds = _proven(lambda: [node.kind for node in nodes(sa, geometry=geometry)])
        row["crunodes"] = None if kinds is None else kinds.count("crunode")
        row["acnodes"] = None if kinds is None else kinds.count("acnode")
        row["nodes"] = None if kinds is None else len(kinds)
    if "curve_length" in features:
        from ..singular.curve import singular_curve

        curve: Any = singular_curve(sa, geometry=geometry)
        window = _proven(lambda: _interval(curve.length(spec.legs.sb_range, spec.legs.sc_range)))
        row["curve_length_lo"], row["curve_length_hi"] = (None, None) if window is None else window
    if "mode_change" in features and spec.start is not None:
        row["mode_change_found"] = _mode_change(spec.start, geometry)
    return row


def _mode_change(start: tuple[tuple[Fraction, Fraction, Fraction], int], geometry: Any) -> bool | None:
    """Whether ``connect`` finds a path from the start posture to any other; ``None`` if it cannot start."""
    from ..certify.postures import solve
    from ..singular.connect import connect

    legs, posture = start
    count = len(solve(legs, geometry=geometry).postures)
    if posture >= count:
        return None
    try:
        return any(connect(legs, start=posture, end=e, geometry=geometry).found for e in range(count) if e != posture)
    except (InputError, CertificationError):  # singular start legs, or a proof left undecided
        return None


def _task_modules(spec: SweepSpec) -> list[str]:
    """The modules a task of ``spec`` imports (what a worker is best started with).

    This module brings what it imports at load time (the feature registry,
    the table, the family); the others are those its features import on
    first use.
    """
    modules = [__name__]
    if {"shares", "max_modes"} & set(spec.features):
        modules += [f"{__package__}.batch", "rpr3.certify.counting"]
    return modules + [needs[0] for f in spec.features if (needs := FEATURES[f].needs) is not None]


def compute_chunk(spec: SweepSpec, chunk: int) -> dict[str, list]:
    """The rows of chunk ``chunk``, as columns (what one task computes).

    Examples
    --------
    >>> from rpr3.numeric.family import platform_c_family
    >>> spec = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 2), LegGrid(15, (14, 18), (15, 19), 3),
    ...                  ["max_modes"], chunk_size=3)
    >>> compute_chunk(spec, 1)["design"], spec.chunks
    ([3], 2)
    """
    floats = spec.legs.floats()
    columns: dict[str, list] = {name: [] for name in spec.column_types()}
    start = chunk * spec.chunk_size
    for design in spec.family.designs(start, start + spec.chunk_size):
        row: dict[str, Any] = {"design": design.index}
        row |= {name: str(v) for name, v in zip(spec.family.names, design.values)}
        row |= {f"{name}_index": k for name, k in zip(spec.family.names, design.indices)}
        row |= {j: str(getattr(design.geometry, j)) for j in JOINTS}
        row |= _design_features(spec, design.geometry, floats)
        for name in columns:
            columns[name].append(row[name])
    return columns


def sweep(
    spec: SweepSpec,
    out: str | None = None,
    *,
    workers: int = 0,
    scheduler: str | None = None,
    resume: bool = False,
    progress: bool | None = None,
    retries: int = 2,
    connect_timeout: float = 10.0,
    worker_timeout: float = 60.0,
    argv: Sequence[str] | None = None,
    on_chunk: Callable[[int], None] | None = None,
) -> SweepTable:
    """Run ``spec``; with ``out``, into the Parquet dataset folder ``out`` as chunks finish.

    Parameters
    ----------
    workers : int
        Local worker processes (one thread each) of a ``LocalCluster``; 0
        computes in this process.  Ignored with ``scheduler``.
    scheduler : str, optional
        The address of a running Dask scheduler (``tcp://host:8786``).
    resume : bool
        Keep the chunks already in ``out`` and compute only the others.
    progress : bool, optional
        A tqdm bar on standard error; by default only when it is a terminal.
    retries : int
        Times a chunk whose worker died is tried again elsewhere.
    connect_timeout, worker_timeout : float
        Seconds to reach the scheduler; seconds to wait while the cluster has
        no worker before giving up with :class:`~rpr3.numeric.cluster.SweepAborted`.
    argv : sequence of str, optional
        The command line, logged in the dataset's manifest.
    on_chunk : callable, optional
        Called with each chunk number once its rows are stored.

    Returns
    -------
    SweepTable
        Every design's row (read back from ``out`` when given).

    Raises
    ------
    ~rpr3.numeric.cluster.SweepAborted
        When the workers or the scheduler are lost; the chunks already
        written stay, and ``resume=True`` finishes the sweep.
    """
    store = None
    if out is not None:
        store = Dataset(out, json.loads(json.dumps(spec.to_dict())), spec.column_types())
        store.check(resume)
    open_client = None
    if workers or scheduler is not None:
        open_client = open_cluster(workers, scheduler, timeout=connect_timeout, preload=_task_modules(spec))
    done = store.open(argv or ["rpr3.numeric.sweep.sweep"]) if store is not None else set()
    todo = [k for k in range(spec.chunks) if k not in done]
    parts: dict[int, dict[str, list]] = {}

    def keep(chunk: int, columns: dict[str, list]) -> None:
        if store is not None:
            store.write(chunk, columns)
        else:
            parts[chunk] = columns
        bar.update(len(columns["design"]))
        if on_chunk is not None:
            on_chunk(chunk)

    from tqdm import tqdm

    show = sys.stderr.isatty() if progress is None else progress
    designs = sum(min(spec.chunk_size, len(spec.family) - k * spec.chunk_size) for k in todo)
    bar = tqdm(total=designs, desc="designs", unit="design", file=sys.stderr, disable=not show)
    try:
        if open_client is None:
            for k in todo:
                keep(k, compute_chunk(spec, k))
        else:
            with open_client() as client:
                run_chunks(compute_chunk, spec, todo, client, keep=keep, retries=retries, worker_timeout=worker_timeout)
    finally:
        bar.close()
    if store is not None:
        return read_sweep(store.path)
    names = spec.column_types()
    columns = {name: [v for k in sorted(parts) for v in parts[k][name]] for name in names}
    return SweepTable(json.loads(json.dumps(spec.to_dict())), columns)
