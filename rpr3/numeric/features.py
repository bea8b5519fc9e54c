"""The features a sweep can compute per design: their columns, their costs, what they need, the table's columns.

Each entry of :data:`FEATURES` is a :class:`Feature`, named as the command
line names it (``--features``): the columns it adds to a sweep's rows, a
rough cost per design (which sizes the chunks, :class:`~rpr3.numeric.sweep.SweepSpec`)
and the :mod:`rpr3.singular` function it needs, if any
(:func:`available_features` leaves out those the installed package lacks).
What each feature means and how it is computed is told by
:mod:`rpr3.numeric.sweep`.  :func:`sweep_columns` gives every column of a
sweep's table, in order, from its parameters and features: what the sweep
writes and what a table read back is typed by
(:class:`~rpr3.numeric.table.SweepTable`).

Examples
--------
>>> list(FEATURES["nodes"].columns), FEATURES["nodes"].needs
(['crunodes', 'acnodes', 'nodes'], ('rpr3.singular.nodes', 'nodes'))
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from .family import JOINTS

__all__ = ["FEATURES", "DEFAULT_FEATURES", "Feature", "available_features", "sweep_columns"]


@dataclass(frozen=True)
class Feature:
    """A per-design feature: its columns (name -> type) and a rough cost (seconds a design)."""

    columns: Mapping[str, str]
    cost: Callable[[int], float]
    #: ``(module, attribute)`` of the :mod:`rpr3.singular` function it needs, if any.
    needs: tuple[str, str] | None = None


_SHARE_COLUMNS = {f"legs_{k}": "int" for k in range(7)} | {"legs_continuum": "int"}
#: Every feature, by the name the command line uses.
FEATURES: dict[str, Feature] = {
    "shares": Feature(_SHARE_COLUMNS | {f"share_{k}": "float" for k in (0, 2, 4, 6)}, lambda n: 0.01 + 3e-6 * n * n),
    "max_modes": Feature({"max_modes": "int"}, lambda n: 0.01 + 3e-6 * n * n),
    "cusps": Feature({"cusps": "int"}, lambda n: 1.0, ("rpr3.singular.cusps", "cusps")),
    "shared_orientations": Feature(
        {"shared_orientations": "int"}, lambda n: 1.0, ("rpr3.singular.cusps", "shared_orientations")
    ),
    "nodes": Feature(
        {"crunodes": "int", "acnodes": "int", "nodes": "int"}, lambda n: 2.0, ("rpr3.singular.nodes", "nodes")
    ),
    "curve_length": Feature(
        {"curve_length_lo": "float", "curve_length_hi": "float"},
        lambda n: 5.0,
        ("rpr3.singular.curve", "SingularCurve.length"),
    ),
    "mode_change": Feature({"mode_change_found": "bool"}, lambda n: 20.0, ("rpr3.singular.connect", "connect")),
}
#: The features of a sweep that names none.
DEFAULT_FEATURES = ("shares", "max_modes")


def available_features() -> tuple[str, ...]:
    """The features whose functions the installed package provides.

    Examples
    --------
    >>> {"shares", "max_modes", "cusps"} <= set(available_features())
    True
    """
    out = []
    for name, feature in FEATURES.items():
        if feature.needs is not None:
            module, attribute = feature.needs
            try:
                target: Any = importlib.import_module(module)
            except ImportError:
                continue
            for part in attribute.split("."):
                target = getattr(target, part, None)
            if target is None:
                continue
        out.append(name)
    return tuple(out)


def sweep_columns(names: Sequence[str], features: Sequence[str]) -> list[tuple[str, str]]:
    """Every column of a sweep's table, in order, with its type.

    Parameters
    ----------
    names : sequence of str
        The family's parameter names.
    features : sequence of str
        Names of :data:`FEATURES`.

    Returns
    -------
    list of (str, str)
        ``(column, type)``: the design's index, its parameter values and
        their indices, its six joints (exact strings), then each feature's columns.  A name
        may repeat (a parameter named like a column): the caller refuses that
        (:class:`~rpr3.numeric.sweep.SweepSpec`).

    Examples
    --------
    >>> columns = sweep_columns(["x"], ["max_modes"])
    >>> columns[:4], columns[-1]
    ([('design', 'int'), ('x', 'str'), ('x_index', 'int'), ('A', 'str')], ('max_modes', 'int'))
    """
    out = [("design", "int"), *((n, "str") for n in names), *((f"{n}_index", "int") for n in names)]
    out += [(j, "str") for j in JOINTS]
    return out + [column for f in features for column in FEATURES[f].columns.items()]
