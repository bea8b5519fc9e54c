"""Data for the book's offline explorer page: the closed-form eliminant of each design.

The explorer (``book/explorer.md``, script ``book/_static/explorer.js``) runs
in the reader's browser with no server: for legs set by sliders it evaluates
the coefficients of the eliminant ``S(t)``, ``t = cisbar_alpha``, from
:func:`~rpr3.algebra.sextic.sextic_tensor` (a polynomial in ``t`` and the
squared legs, monomials :data:`~rpr3.algebra.sextic.LEG_MONOMIALS`), finds its
roots, keeps those on the unit circle and recovers each posture by the
linear back-substitution for ``O_a``. This module writes what the script
needs, for every design it offers, as a small JavaScript file (a JSON object
assigned to ``window.RPR3_DESIGNS``, so that it loads from ``file://`` too).

Examples
--------
>>> data = explorer_data()
>>> sorted(data["designs"]) == sorted(EXPLORER_DESIGNS)
True
>>> len(data["leg_monomials"]), len(data["designs"]["paper"]["tensor"][0])
(10, 7)
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ..algebra.sextic import LEG_MONOMIALS, sextic_tensor
from ..core.designs import SIX_MODE_GEOMETRY, SIX_MODE_LEGS
from ..core.geometry import PAPER_GEOMETRY, Geometry

__all__ = ["EXPLORER_DESIGNS", "explorer_data", "explorer_script", "write_explorer_script"]

#: The designs the explorer offers; each has a label, a geometry, starting legs and a slider range.
EXPLORER_DESIGNS: dict[str, tuple[str, Geometry, tuple[float, float, float], tuple[float, float]]] = {
    "paper": ("the paper's (similar right triangles)", PAPER_GEOMETRY, (2.0, 3.5, 2.5), (0.5, 12.0)),
    "six-mode": ("six assembly modes", SIX_MODE_GEOMETRY, tuple(float(s) for s in SIX_MODE_LEGS), (2.0, 32.0)),  # type: ignore[dict-item]
}


def _pair(z: Any) -> list[float]:
    w = complex(z)
    return [float(w.real), float(w.imag)]


def explorer_data() -> dict[str, Any]:
    """Everything the explorer computes from, as plain JSON types (floats as ``[re, im]``)."""
    designs = {}
    for key, (label, g, legs, (lo, hi)) in EXPLORER_DESIGNS.items():
        tensor = sextic_tensor(g)
        designs[key] = {
            "label": label,
            "base": [_pair(k) for k in g.base],
            "platform": [_pair(k) for k in g.platform],
            "p": [_pair(g.p_ab), _pair(g.p_ac)],
            "d": [_pair(g.d_ab), _pair(g.d_ac)],
            "legs": list(legs),
            "range": [lo, hi],
            "tensor": [[_pair(c) for c in row] for row in tensor],
        }
    return {"leg_monomials": [list(m) for m in LEG_MONOMIALS], "designs": designs}


def explorer_script() -> str:
    """The data file's text: byte-stable (keys sorted, floats as ``repr``)."""
    body = json.dumps(explorer_data(), sort_keys=True, separators=(",", ":"))
    return f"// Written by rpr3.display.explorer.write_explorer_script; do not edit.\nwindow.RPR3_DESIGNS = {body};\n"


def write_explorer_script(path: str | Path) -> Path:
    """Write :func:`explorer_script` to ``path`` (UTF-8) and return the path."""
    path = Path(path)
    path.write_text(explorer_script(), encoding="utf-8")
    return path
