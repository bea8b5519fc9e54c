"""Self-inversive and self-reciprocal polynomials.

For ``f(z) = c_n z**n + ... + c_0`` of degree ``n`` the conjugate reciprocal
is ``f*(z) = z**n conj(f(1/conj(z))) = sum conj(c_{n-i}) z**i`` and the
reciprocal is ``f+(z) = z**n f(1/z) = sum c_{n-i} z**i``.  ``f`` is
self-inversive when ``f* = u f`` for a constant ``u`` (then ``|u| = 1``), and
self-reciprocal when ``f+ = f``.  The roots of a self-inversive polynomial are
closed under inversion in the unit circle, ``z -> 1/conj(z)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import sympy
from sympy import Poly, conjugate, expand

from rpr3.errors import InputError

__all__ = [
    "conjugate_reciprocal",
    "reciprocal",
    "self_inversive_factor",
    "is_self_inversive",
    "is_self_reciprocal",
    "RootClassification",
    "classify_roots",
]


def _as_poly(f: sympy.Expr | Poly, z: sympy.Symbol | None) -> Poly:
    if isinstance(f, Poly):
        if len(f.gens) != 1:
            raise InputError("expected a univariate polynomial")
        return f
    p = Poly(f, z) if z is not None else Poly(f)
    if len(p.gens) != 1:
        raise InputError(f"expected a univariate polynomial, got generators {p.gens}")
    return p


def conjugate_reciprocal(f: sympy.Expr | Poly, z: sympy.Symbol | None = None) -> Poly:
    """The conjugate reciprocal ``f*(z) = z**n conj(f(1/conj(z)))``.

    ``n`` is the degree of ``f``; the coefficient list is reversed and
    conjugated.

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> conjugate_reciprocal(z**2 + sympy.I*z + 3, z).as_expr()
    3*z**2 - I*z + 1
    """
    p = _as_poly(f, z)
    coeffs = [expand(conjugate(c)) for c in reversed(p.all_coeffs())]
    return Poly.from_list(coeffs, *p.gens, domain=p.domain)


def reciprocal(f: sympy.Expr | Poly, z: sympy.Symbol | None = None) -> Poly:
    """The reciprocal ``f+(z) = z**n f(1/z)`` (coefficients reversed).

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> reciprocal(2*z**2 + 5*z + 1, z).as_expr()
    z**2 + 5*z + 2
    """
    p = _as_poly(f, z)
    return Poly.from_list(list(reversed(p.all_coeffs())), *p.gens, domain=p.domain)


def self_inversive_factor(f: sympy.Expr | Poly, z: sympy.Symbol | None = None) -> sympy.Expr | None:
    """The unimodular ``u`` with ``f* = u f``, or ``None`` if there is none.

    The paper's self-inversive case ``f* = f`` is ``u = 1``.

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> self_inversive_factor(z**2 - sympy.I, z)
    I
    >>> self_inversive_factor(z**2 + 2, z) is None
    True
    """
    p = _as_poly(f, z)
    if p.is_zero:
        raise InputError("the zero polynomial has no conjugate reciprocal")
    star = conjugate_reciprocal(p)
    if star.degree() != p.degree():
        return None
    u = expand(star.LC() / p.LC())
    return u if (star - p.mul_ground(u)).is_zero else None


def is_self_inversive(f: sympy.Expr | Poly, z: sympy.Symbol | None = None, *, strict: bool = False) -> bool:
    """Whether ``f* = u f`` with ``|u| = 1`` (``strict``: with ``u = 1``).

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> is_self_inversive(z**4 - sympy.Rational(213, 50)*z**3 + z**2 - sympy.Rational(213, 50)*z + 1, z)
    True
    """
    u = self_inversive_factor(f, z)
    return u is not None and (not strict or u == 1)


def is_self_reciprocal(f: sympy.Expr | Poly, z: sympy.Symbol | None = None) -> bool:
    """Whether ``f+ = f``, i.e. the coefficient list is a palindrome.

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> is_self_reciprocal(z**2 + 3*z + 1, z)
    True
    """
    p = _as_poly(f, z)
    return (reciprocal(p) - p).is_zero


@dataclass
class RootClassification:
    """Roots sorted by their position relative to the unit circle.

    Attributes
    ----------
    on_circle : list of complex
        Roots with ``| |z| - 1 | <= tol``; inversion leaves them fixed.
    inversive_pairs : list of (complex, complex)
        Pairs ``(z, 1/conj(z))`` with ``|z| < 1``.
    unpaired : list of complex
        Roots off the circle whose inverse is not a root (never the case for a
        self-inversive polynomial).
    """

    on_circle: list[complex] = field(default_factory=list)
    inversive_pairs: list[tuple[complex, complex]] = field(default_factory=list)
    unpaired: list[complex] = field(default_factory=list)


def classify_roots(roots: Sequence[complex], tol: float = 1e-9) -> RootClassification:
    """Split ``roots`` into roots on the unit circle and inversive pairs.

    Parameters
    ----------
    roots : sequence of complex
        Roots listed with multiplicity.
    tol : float
        Tolerance on ``|z| - 1`` and on the distance between ``1/conj(z)``
        and its partner, relative to ``max(1, |z|)``.

    Examples
    --------
    >>> c = classify_roots([0.5, 2.0, 1j])
    >>> c.on_circle, c.inversive_pairs
    ([1j], [((0.5+0j), (2+0j))])
    """
    result = RootClassification()
    remaining = [complex(r) for r in roots]
    while remaining:
        z = remaining.pop(0)
        if z == 0:
            result.unpaired.append(z)
            continue
        if abs(abs(z) - 1) <= tol * max(1.0, abs(z)):
            result.on_circle.append(z)
            continue
        w = 1 / np.conj(z)
        dist = [abs(w - r) for r in remaining]
        k = int(np.argmin(dist)) if dist else -1
        if k >= 0 and dist[k] <= tol * max(1.0, abs(w)):
            partner = remaining.pop(k)
            inner, outer = (z, partner) if abs(z) < 1 else (partner, z)
            result.inversive_pairs.append((inner, outer))
        else:
            result.unpaired.append(z)
    return result
