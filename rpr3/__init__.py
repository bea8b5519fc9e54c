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
from typing import TYPE_CHECKING, Any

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
    # singularities, decided on postures
    "singular_points": "rpr3.singular.cusps",
    "cusps": "rpr3.singular.cusps",
    "nodes": "rpr3.singular.nodes",
    "singular_curve": "rpr3.singular.curve",
    "track_loop": "rpr3.singular.track",
    "connect": "rpr3.singular.connect",
    # many leg triples at once (loads the compiled kernel)
    "count_batch": "rpr3.numeric.batch",
    "solve_batch": "rpr3.numeric.batch",
}

__all__ = ["__version__", *_EXPORTS]

if TYPE_CHECKING:  # the names as the checkers see them; at run time they load on first use
    from .algebra.groebner import Elimination as Elimination
    from .algebra.groebner import ExtensionStep as ExtensionStep
    from .algebra.groebner import eliminate as eliminate
    from .algebra.groebner import elimination_basis as elimination_basis
    from .algebra.groebner import reduced_basis as reduced_basis
    from .algebra.inversion import are_harmonic_conjugates as are_harmonic_conjugates
    from .algebra.inversion import harmonic_ratios as harmonic_ratios
    from .algebra.inversion import inversion_relation as inversion_relation
    from .algebra.inversion import invert as invert
    from .algebra.inversion import invert_unit as invert_unit
    from .algebra.selfinversive import RootClassification as RootClassification
    from .algebra.selfinversive import classify_roots as classify_roots
    from .algebra.selfinversive import conjugate_reciprocal as conjugate_reciprocal
    from .algebra.selfinversive import is_self_inversive as is_self_inversive
    from .algebra.selfinversive import is_self_reciprocal as is_self_reciprocal
    from .algebra.selfinversive import reciprocal as reciprocal
    from .algebra.selfinversive import self_inversive_factor as self_inversive_factor
    from .certify.counting import ModeCount as ModeCount
    from .certify.counting import count_real_postures as count_real_postures
    from .certify.postures import Posture as Posture
    from .certify.postures import Solution as Solution
    from .certify.postures import is_real_point as is_real_point
    from .certify.postures import pose_legs as pose_legs
    from .certify.postures import solve as solve
    from .core.geometry import GEOMETRIES as GEOMETRIES
    from .core.geometry import PAPER_EXAMPLES as PAPER_EXAMPLES
    from .core.geometry import PAPER_GEOMETRY as PAPER_GEOMETRY
    from .core.geometry import Geometry as Geometry
    from .core.geometry import geometry_from_dict as geometry_from_dict
    from .core.geometry import load_geometry as load_geometry
    from .core.geometry import parse_legs as parse_legs
    from .core.ideal import VARIABLES as VARIABLES
    from .core.ideal import PositionIdeal as PositionIdeal
    from .core.ideal import position_ideal as position_ideal
    from .core.numbers import QI as QI
    from .core.numbers import gaussian as gaussian
    from .core.numbers import positive_rational as positive_rational
    from .core.variables import VARIABLE_NAMES as VARIABLE_NAMES
    from .errors import CertificationError as CertificationError
    from .errors import InputError as InputError
    from .errors import NumericalFailure as NumericalFailure
    from .errors import Rpr3Error as Rpr3Error
    from .numeric.batch import count_batch as count_batch
    from .numeric.batch import solve_batch as solve_batch
    from .singular.connect import connect as connect
    from .singular.curve import singular_curve as singular_curve
    from .singular.cusps import cusps as cusps
    from .singular.cusps import singular_points as singular_points
    from .singular.nodes import nodes as nodes
    from .singular.track import track_loop as track_loop



def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'rpr3' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
