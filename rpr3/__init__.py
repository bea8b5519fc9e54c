"""rpr3: the forward position problem of the 3-RPR planar manipulator in the Gauss plane.

The package is layered; imports flow one way, top to bottom (import-linter
checks it, ``pyproject.toml``):

- :mod:`rpr3.core`: exact Gaussian rationals and their grammar, decimals and
  angles, designs, the position ideal, and the one place that converts
  representations;
- :mod:`rpr3.algebra`: polynomials over Q(i), the closed-form eliminant,
  Groebner bases, inversion and self-inversive polynomials;
- :mod:`rpr3.certify`: real roots isolated exactly, roots on the unit circle,
  exact counts and the certified solve;
- :mod:`rpr3.singular`: the singular curve, cusps and postures tracked along
  loops of legs, decided on postures;
- :mod:`rpr3.numeric`: the compiled batch solver, assembly-mode maps, sweeps;
- :mod:`rpr3.plot`: figures, as byte-stable SVG;
- :mod:`rpr3.paper`: the paper's printed values, their check, its figures;
- :mod:`rpr3.display`: LaTeX and Markdown for the book;
- :mod:`rpr3.cli`: the command line ``python -m rpr3``.

The names below are the public API.  They load on first use, so that
``import rpr3`` and the ``solve`` command import neither sympy nor numba nor
matplotlib.

Examples
--------
>>> import rpr3
>>> sol = rpr3.solve(["7/2", 6, "15/2"])
>>> len(sol.postures), sol.certified, sol.self_inversive_factor
(4, True, QI('1'))
"""

from __future__ import annotations

import importlib
from typing import Any

from ._version import __version__

#: Public name -> the module that defines it.
_EXPORTS: dict[str, str] = {
    # errors
    "Rpr3Error": "rpr3.errors",
    "InputError": "rpr3.errors",
    "CertificationError": "rpr3.errors",
    "NumericalFailure": "rpr3.errors",
    # numbers and designs
    "QI": "rpr3.core.numbers",
    "gaussian": "rpr3.core.numbers",
    "positive_rational": "rpr3.core.numbers",
    "Geometry": "rpr3.core.geometry",
    "PAPER_GEOMETRY": "rpr3.core.geometry",
    "PAPER_EXAMPLES": "rpr3.core.geometry",
    "GEOMETRIES": "rpr3.core.geometry",
    "geometry_from_dict": "rpr3.core.geometry",
    "load_geometry": "rpr3.core.geometry",
    "parse_legs": "rpr3.core.geometry",
    # the ideal
    "VARIABLE_NAMES": "rpr3.core.variables",
    "VARIABLES": "rpr3.core.ideal",
    "PositionIdeal": "rpr3.core.ideal",
    "position_ideal": "rpr3.core.ideal",
    # inversion and self-inversive polynomials
    "invert": "rpr3.algebra.inversion",
    "invert_unit": "rpr3.algebra.inversion",
    "inversion_relation": "rpr3.algebra.inversion",
    "harmonic_ratios": "rpr3.algebra.inversion",
    "are_harmonic_conjugates": "rpr3.algebra.inversion",
    "conjugate_reciprocal": "rpr3.algebra.selfinversive",
    "reciprocal": "rpr3.algebra.selfinversive",
    "self_inversive_factor": "rpr3.algebra.selfinversive",
    "is_self_inversive": "rpr3.algebra.selfinversive",
    "is_self_reciprocal": "rpr3.algebra.selfinversive",
    "RootClassification": "rpr3.algebra.selfinversive",
    "classify_roots": "rpr3.algebra.selfinversive",
    # elimination
    "reduced_basis": "rpr3.algebra.groebner",
    "elimination_basis": "rpr3.algebra.groebner",
    "eliminate": "rpr3.algebra.groebner",
    "Elimination": "rpr3.algebra.groebner",
    "ExtensionStep": "rpr3.algebra.groebner",
    # the certified solve and the exact count
    "solve": "rpr3.certify.postures",
    "Solution": "rpr3.certify.postures",
    "Posture": "rpr3.certify.postures",
    "is_real_point": "rpr3.certify.postures",
    "pose_legs": "rpr3.certify.postures",
    "count_real_postures": "rpr3.certify.counting",
    "ModeCount": "rpr3.certify.counting",
    # many leg triples at once (loads the compiled kernel)
    "count_batch": "rpr3.numeric.batch",
    "solve_batch": "rpr3.numeric.batch",
}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'rpr3' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
