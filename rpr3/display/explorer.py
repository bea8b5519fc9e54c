"""Data for the book's offline explorer page: every named design, exactly.

The explorer (``book/explorer.md``) solves the forward position problem in
the reader's browser with no server: ``book/_static/explorer-exact.js``
redoes the closed form of :mod:`rpr3.algebra.sextic` and
:mod:`rpr3.algebra.shape` in exact rational arithmetic from a design's six
joints, and ``book/_static/explorer.js`` draws the result. This module
writes what the scripts need, for every design the command line knows by
name (:data:`rpr3.core.designs.NAMED`), as a small JavaScript file (a JSON
object assigned to ``window.RPR3_DESIGNS``, so that it loads from
``file://`` too): the joints as exact rational strings, starting legs, a
slider range, and, for the starting legs where ``cisbar_alpha`` does not
separate the solutions (the closed form does not apply and the browser
cannot decide), the answer of :func:`rpr3.certify.postures.solve`.

Examples
--------
>>> data = explorer_data()
>>> sorted(data["designs"]) == sorted(EXPLORER_DESIGNS)
True
>>> data["designs"]["paper"]["base"], data["designs"]["paper"]["legs"]
([['0', '0'], ['6', '0'], ['0', '8']], ['2', '7/2', '5/2'])
>>> [entry["legs"] for entry in data["designs"]["non-separating"]["table"]]
[['3', '5', '5']]
"""

from __future__ import annotations

import json
import math
from fractions import Fraction
from pathlib import Path
from typing import Any

from ..certify.postures import solve
from ..core.designs import DESIGNS, NAMED
from ..core.geometry import Geometry
from ..core.numbers import QI

__all__ = ["EXPLORER_DESIGNS", "explorer_data", "explorer_script", "write_explorer_script", "posture_record"]

#: Labels of the designs, by the name the command line knows them.
_LABELS = {
    "paper": "the paper's (similar right triangles)",
    "gsr": "Gosselin, Sefrioui and Richard (1992)",
    "six-mode": "six assembly modes",
    "singular": "a singular posture",
    "non-separating": "two postures with one orientation",
    "general": "a general design",
}
#: Starting legs of the designs that :data:`rpr3.core.designs.DESIGNS` gives none.
_START_LEGS: dict[str, tuple[Fraction, Fraction, Fraction]] = {
    "paper": (Fraction(2), Fraction(7, 2), Fraction(5, 2)),
    "gsr": (Fraction(1498, 100), Fraction(1538, 100), Fraction(12)),
}


def _designs() -> dict[str, tuple[str, Geometry, tuple[Fraction, ...]]]:
    out: dict[str, tuple[str, Geometry, tuple[Fraction, ...]]] = {}
    for name, geometry in NAMED.items():
        legs = tuple(Fraction(s) for s in DESIGNS[name][1]) if name in DESIGNS else _START_LEGS[name]
        out[name] = (_LABELS[name], geometry, legs)
    return out


#: Every design the explorer offers, ``name -> (label, geometry, starting legs)``.
EXPLORER_DESIGNS: dict[str, tuple[str, Geometry, tuple[Fraction, ...]]] = _designs()


def _rational(x: Fraction) -> str:
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def _pair(z: QI) -> list[str]:
    return [_rational(z.re), _rational(z.im)]


def _range(geometry: Geometry, legs: tuple[Fraction, ...]) -> list[float]:
    """A slider range that holds the starting legs and every leg the joints make likely.

    From a tenth of the shortest starting leg to the longest distance between a
    base joint and a platform joint placed anywhere within the platform's
    size of the base, rounded to halves.
    """
    pts = [complex(float(z.re), float(z.im)) for z in geometry.base]
    plat = [complex(float(z.re), float(z.im)) for z in geometry.platform]
    size = max(abs(p - r) for p in pts for r in pts) + max(abs(p - r) for p in plat for r in plat)
    hi = max(float(max(legs)) * 1.5, size)
    return [max(0.5, math.floor(float(min(legs)) * 2 / 10) / 2), math.ceil(hi * 2) / 2]


def posture_record(legs: tuple[Fraction, ...], geometry: Geometry) -> dict[str, Any]:
    """The answer of :func:`rpr3.certify.postures.solve` in the form the explorer reports.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> r = posture_record((Fraction(5), Fraction(4), Fraction(3)), PAPER_GEOMETRY)
    >>> r["count"], r["singular"], [p["multiplicity"] for p in r["postures"]]
    (1, True, [4])
    """
    solution = solve(legs, geometry=geometry)
    return {
        "count": len(solution.postures),
        "singular": solution.singular,
        "complex_solutions": len(solution.variety),
        "postures": [
            {
                "alpha": p.alpha,
                "theta_a": p.theta_a,
                "theta_b": p.theta_b,
                "theta_c": p.theta_c,
                "platform": [[z.real, z.imag] for z in p.platform],
                "multiplicity": p.multiplicity,
                "singular": p.singular,
            }
            for p in solution.postures
        ],
    }


def explorer_data() -> dict[str, Any]:
    """Everything the explorer computes from, as plain JSON types."""
    designs = {}
    for name, (label, g, legs) in EXPLORER_DESIGNS.items():
        table = []
        if solve(legs, geometry=g).shape.method != "closed form":
            table.append({"legs": [_rational(s) for s in legs], "result": posture_record(legs, g)})
        designs[name] = {
            "label": label,
            "base": [_pair(k) for k in g.base],
            "platform": [_pair(k) for k in g.platform],
            "legs": [_rational(s) for s in legs],
            "range": _range(g, legs),
            "table": table,
        }
    return {"designs": designs}


def explorer_script() -> str:
    """The data file's text: byte-stable (keys sorted, floats as ``repr``)."""
    body = json.dumps(explorer_data(), sort_keys=True, separators=(",", ":"))
    return f"// Written by rpr3.display.explorer.write_explorer_script; do not edit.\nwindow.RPR3_DESIGNS = {body};\n"


def write_explorer_script(path: str | Path) -> Path:
    """Write :func:`explorer_script` to ``path`` (UTF-8) and return the path."""
    path = Path(path)
    path.write_text(explorer_script(), encoding="utf-8")
    return path
