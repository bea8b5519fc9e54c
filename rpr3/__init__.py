"""rpr3: the forward position problem of the 3-RPR planar manipulator in the Gauss plane.

The modules follow the paper:

- :mod:`rpr3.core.numbers`: exact Gaussian rationals and the parsing of input;
- :mod:`rpr3.core.geometry`: base, platform and legs of a 3-RPR;
- :mod:`rpr3.exact.inversion`: inversion in a circle (Theorem 1, Corollary 1, Proposition 1);
- :mod:`rpr3.exact.selfinversive`: conjugate reciprocal, self-inversive and self-reciprocal polynomials;
- :mod:`rpr3.core.ideal`: the position ideal ``I = <f1, ..., f8>`` over Q(i);
- :mod:`rpr3.exact.groebner`: reduced lex Groebner basis, elimination ideals, triangular solve;
- :mod:`rpr3.exact.postures`: real postures, in degrees, and the platform joints;
- :mod:`rpr3.cli`: the command line ``python -m rpr3``.

and go beyond it (chapter "Beyond the paper"):

- :mod:`rpr3.exact.sextic`, :mod:`rpr3.exact.gausspoly`, :mod:`rpr3.exact.shape`: the
  eliminant in closed form and the reduced basis without Buchberger;
- :mod:`rpr3.exact.circle`, :mod:`rpr3.exact.quotient`, :mod:`rpr3.exact.counting`: the
  exact number of real assembly modes;
- :mod:`rpr3.numeric.batch` (with :mod:`rpr3.numeric.kernel`) and :mod:`rpr3.numeric.modemap`:
  numeric postures of many leg triples at once, and assembly-mode maps (import
  them explicitly: they load a compiled kernel);
- :mod:`rpr3.core.designs`: manipulators with six modes, a singular pose, and more.

Examples
--------
>>> import rpr3
>>> sol = rpr3.solve(["7/2", 6, "15/2"])
>>> len(sol.postures), sol.self_inversive_factor
(4, 1)
"""
from .exact.groebner import Elimination, ExtensionStep, NumericalFailure, eliminate, elimination_basis, reduced_basis
from .core.geometry import GEOMETRIES, PAPER_EXAMPLES, PAPER_GEOMETRY, Geometry, geometry_from_dict, load_geometry, parse_legs
from .core.ideal import VARIABLE_NAMES, VARIABLES, PositionIdeal, position_ideal
from .exact.inversion import are_harmonic_conjugates, harmonic_ratios, inversion_relation, invert, invert_unit
from .core.numbers import InputError, gaussian, positive_rational
from .exact.selfinversive import (
    RootClassification,
    classify_roots,
    conjugate_reciprocal,
    is_self_inversive,
    is_self_reciprocal,
    reciprocal,
    self_inversive_factor,
)
from .exact.counting import ModeCount, count_real_postures
from .exact.postures import Posture, Solution, is_real_point, pose_legs, solve

__all__ = [
    # numbers and geometry
    "InputError", "gaussian", "positive_rational",
    "Geometry", "PAPER_GEOMETRY", "PAPER_EXAMPLES", "GEOMETRIES",
    "geometry_from_dict", "load_geometry", "parse_legs",
    # inversion
    "invert", "invert_unit", "inversion_relation", "harmonic_ratios", "are_harmonic_conjugates",
    # polynomials
    "conjugate_reciprocal", "reciprocal", "self_inversive_factor", "is_self_inversive",
    "is_self_reciprocal", "RootClassification", "classify_roots",
    # the ideal and its elimination
    "VARIABLE_NAMES", "VARIABLES", "PositionIdeal", "position_ideal",
    "reduced_basis", "elimination_basis", "eliminate", "Elimination", "ExtensionStep", "NumericalFailure",
    # postures
    "solve", "Solution", "Posture", "is_real_point", "pose_legs",
    # beyond the paper
    "count_real_postures", "ModeCount",
]
