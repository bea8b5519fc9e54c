"""Inversion in a circle of the Gauss plane (Theorem 1, Corollary 1, Proposition 1).

The inverse of ``z`` in the circle with centre ``c`` and radius ``r`` is the
point ``z'`` on the ray from ``c`` through ``z`` with
``|z - c| |z' - c| = r**2``; in complex form ``(z' - c) conj(z - c) = r**2``.
Each function is exact when any argument is exact -- a sympy expression, a
:class:`~rpr3.core.numbers.QI`, a ``Fraction`` or a string such as ``"1/2 + I"``
(read by :func:`rpr3.core.numbers.gaussian`, never evaluated) -- and vectorised
on numpy input otherwise.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np
import sympy
from sympy import conjugate, expand, simplify

from ..core.numbers import QI, gaussian, qi_to_sympy
from ..errors import InputError

__all__ = [
    "invert",
    "invert_unit",
    "inversion_relation",
    "harmonic_ratios",
    "are_harmonic_conjugates",
]


_EXACT_TYPES = (sympy.Basic, QI, Fraction, str)


def _is_exact(*values: Any) -> bool:
    return any(isinstance(v, _EXACT_TYPES) for v in values)


def _exact(*values: Any) -> tuple[sympy.Expr, ...]:
    """Each value as a sympy expression; anything not already sympy goes through ``gaussian``."""
    return tuple(v if isinstance(v, sympy.Basic) else qi_to_sympy(gaussian(v)) for v in values)


def invert(z: Any, center: Any = 0, radius: Any = 1) -> Any:
    """Inverse of ``z`` in the circle of centre ``center`` and radius ``radius``.

    Theorem 1: ``z' = c + r**2 / conj(z - c)``.

    Parameters
    ----------
    z : complex, numpy array, sympy expression, QI, Fraction or str
        Point(s) to invert; must differ from the centre.  A string is read by
        :func:`rpr3.core.numbers.gaussian` (``"1/2"``, ``"3+7*I"``).
    center, radius : complex / positive real, exact or numeric

    Returns
    -------
    Same kind as the input: a sympy expression (exact) or numpy values.

    Raises
    ------
    InputError
        (a ``ValueError``) if ``z`` is the centre (its inverse is the point at
        infinity), the radius is not positive, or a string is not a Gaussian
        rational.

    Examples
    --------
    >>> invert(sympy.Rational(1, 2))
    2
    >>> invert("1/2 + I/2")
    1 + I
    >>> invert(2 + 1j, center=1, radius=2)
    (3+2j)
    """
    if _is_exact(z, center, radius):
        z, center, radius = _exact(z, center, radius)
        if not radius.is_positive:
            raise InputError(f"radius must be positive, got {radius}")
        w = expand(z - center)
        if w == 0:
            raise InputError("the centre of the circle has no inverse (it maps to infinity)")
        return simplify(center + radius**2 / conjugate(w))
    if not np.all(np.asarray(radius) > 0):
        raise InputError(f"radius must be positive, got {radius}")
    w = np.asarray(z, dtype=complex) - center
    if np.any(w == 0):
        raise InputError("the centre of the circle has no inverse (it maps to infinity)")
    out = center + radius**2 / np.conj(w)
    return complex(out) if np.ndim(out) == 0 else out


def invert_unit(z: Any) -> Any:
    """Inverse in the unit circle, ``1 / conj(z) = z / |z|**2`` (Corollary 1).

    Examples
    --------
    >>> invert_unit(sympy.I / 2)
    2*I
    """
    return invert(z, 0, 1)


def inversion_relation(z: Any, z_inv: Any, center: Any = 0, radius: Any = 1) -> Any:
    """Left side minus right side of Theorem 1, ``(z' - c) conj(z - c) - r**2``.

    Zero (exactly, for exact input) exactly when ``z_inv`` is the inverse of ``z``.

    Examples
    --------
    >>> inversion_relation(sympy.Rational(1, 2), 2)
    0
    """
    if _is_exact(z, z_inv, center, radius):
        z, z_inv, center, radius = _exact(z, z_inv, center, radius)
        return simplify(expand((z_inv - center) * conjugate(z - center) - radius**2))
    return (np.asarray(z_inv) - center) * np.conj(np.asarray(z) - center) - radius**2


def harmonic_ratios(z: Any, z_prime: Any, x: Any = -1, y: Any = 1) -> tuple[Any, Any]:
    """The two sides of the harmonic-conjugate condition on a line.

    Returns ``(Z'X / Z'Y, -ZX / ZY)`` with directed segments
    ``PQ = q - p``.  Proposition 1: for real ``z`` and ``z' = 1/z`` with
    ``X = -1``, ``Y = 1`` the two are equal.

    Examples
    --------
    >>> harmonic_ratios(sympy.Rational(1, 2), 2)
    (3, 3)
    """
    if _is_exact(z, z_prime, x, y):
        z, z_prime, x, y = _exact(z, z_prime, x, y)
        return simplify((x - z_prime) / (y - z_prime)), simplify(-(x - z) / (y - z))
    return (x - z_prime) / (y - z_prime), -(x - z) / (y - z)


def are_harmonic_conjugates(z: Any, z_prime: Any, x: Any = -1, y: Any = 1, tol: float = 1e-12) -> bool:
    """Whether ``Z, Z'`` are harmonic conjugates with respect to ``X, Y``.

    Exact when any argument is exact (sympy, QI, Fraction, str), to relative
    tolerance ``tol`` otherwise.

    Examples
    --------
    >>> are_harmonic_conjugates(sympy.Rational(1, 3), 3)
    True
    >>> are_harmonic_conjugates("1/3", "3")
    True
    """
    lhs, rhs = harmonic_ratios(z, z_prime, x, y)
    if isinstance(lhs, sympy.Basic):
        return bool(simplify(lhs - rhs) == 0)
    return bool(np.all(np.abs(lhs - rhs) <= tol * np.maximum(1.0, np.abs(rhs))))
