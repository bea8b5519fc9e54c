"""The bounds of the double-precision solvers, importable without loading the compiled kernel.

The command line checks its options against them before any work (and before
numba is imported); :mod:`rpr3.numeric.batch` and :mod:`rpr3.numeric.modemap`
enforce them.

Examples
--------
>>> LEG_RANGE, MAX_SAMPLES
((1e-75, 1e+75), 2000)
"""

from __future__ import annotations

__all__ = ["LEG_RANGE", "MAX_SAMPLES", "MAX_POSTURES", "CONTINUUM"]

#: Leg lengths the batch kernel takes (their fourth powers, the leg monomials, stay normal doubles).
LEG_RANGE = (1e-75, 1e75)
#: The most samples per axis of an assembly-mode map (a 2000 x 2000 map is four million triples,
#: about 150 MB and 5-20 s on two cores).
MAX_SAMPLES = 2000
#: A 3-RPR has at most six assembly modes.
MAX_POSTURES = 6
#: The count of a triple with infinitely many postures (a positive-dimensional ideal) in an array of
#: counts; a single exact count (:func:`rpr3.certify.counting.exact_count`) is ``None`` there.
CONTINUUM = -1
