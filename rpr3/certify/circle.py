"""Roots on the unit circle of a self-inversive polynomial, counted exactly.

The Cayley map ``z = (tau - i) / (tau + i)`` sends the real line onto the
unit circle minus the point ``z = 1`` (reached as ``tau -> infinity``).  For
``f`` of degree ``n`` put

    P(tau) = (tau + i)**n f((tau - i) / (tau + i)) = sum_k c_k (tau - i)**k (tau + i)**(n - k).

If ``f* = u f`` then, for real ``tau``, ``conj(P(tau)) = u P(tau)``; so
``(1 + u) P`` (or ``i P`` when ``u = -1``) takes real values on the real line
and has real, here rational, coefficients.  Its real roots are the roots of
``f`` on the circle other than ``1``, with the same multiplicities; the
multiplicity of ``z = 1`` itself is the drop in degree, ``n - deg P``,
because the coefficient of ``tau**n`` in ``P`` is ``f(1)``.  Sturm's theorem
then counts the distinct real roots of a rational polynomial with rational
arithmetic only: no floating point decides anything here.

This is the sympy ``Poly`` face of :mod:`rpr3.certify.roots` (the book and
:mod:`rpr3.certify.quotient` hold sympy polynomials); both take the transform
from :func:`rpr3.algebra.cayley.cayley` and isolate roots with
:mod:`rpr3.certify.isolate`.
"""

from __future__ import annotations

import sympy
from sympy import QQ, QQ_I, I, Poly

from ..algebra.cayley import cayley
from ..algebra.pair import GaussPair
from ..algebra.selfinversive import self_inversive_factor
from ..core.convert import qq_poly_to_fmpq_poly
from ..errors import InputError, InvariantError
from .roots import CircleRoot, cayley_circle_roots

__all__ = ["cayley_real_form", "sturm_count", "count_circle_roots", "circle_roots"]

_TAU = sympy.Symbol("tau")


def cayley_real_form(f: Poly) -> tuple[Poly, int]:
    """``(c P(tau), m)``: a rational polynomial whose real roots are ``f``'s circle roots.

    Parameters
    ----------
    f : sympy.Poly
        Univariate over ``QQ_I`` (or a subdomain), self-inversive.

    Returns
    -------
    P : sympy.Poly over QQ in ``tau``
        ``c (tau + i)**n f((tau - i)/(tau + i))`` with ``c`` the unimodular
        correction above; its real roots, with multiplicity, are the roots of
        ``f`` on the unit circle except ``1``.
    m : int
        The multiplicity of ``z = 1`` as a root of ``f``.

    Raises
    ------
    InputError
        If ``f`` is not self-inversive.

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> cayley_real_form(Poly((z - 1)**2 * (z + 1), z))
    (Poly(-16*tau, tau, domain='QQ'), 2)
    """
    u = self_inversive_factor(f)
    if u is None:
        raise InputError("the polynomial is not self-inversive")
    n = f.degree()
    coeffs = [GaussPair(*c.as_real_imag()) for c in reversed(f.set_domain(QQ_I).all_coeffs())]
    P = cayley(coeffs, Poly(_TAU, _TAU, domain=QQ), n) * GaussPair(*(I if u == -1 else 1 + u).as_real_imag())
    if not P.im.is_zero:  # cannot happen for self-inversive f; never round it away
        raise InvariantError("the Cayley transform is not real")
    return P.re.set_domain(QQ), n - P.re.degree()


def sturm_count(P: Poly) -> int:
    """Number of distinct real roots of the rational polynomial ``P``.

    sympy's ``Poly.count_roots`` counts them exactly (Sturm sequences over Q).

    Examples
    --------
    >>> x = sympy.Symbol("x")
    >>> sturm_count(Poly((x - 1)**2 * (x**2 - 2) * (x**2 + 1), x))
    3
    """
    return int(P.count_roots()) if P.degree() > 0 else 0


def count_circle_roots(f: Poly) -> int:
    """Distinct roots on the unit circle of the self-inversive ``f``, exactly.

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> count_circle_roots(Poly(z**4 - sympy.Rational(213, 50)*z**3
    ...                         + sympy.Rational(165857, 25600)*z**2 - sympy.Rational(213, 50)*z + 1, z))
    2
    """
    P, m = cayley_real_form(f)
    return sturm_count(P) + (m > 0)


def circle_roots(f: Poly) -> list[CircleRoot]:
    """The distinct circle roots of ``f``, by argument, with their multiplicities.

    Examples
    --------
    >>> z = sympy.Symbol("z")
    >>> [(round(r.argument, 6), r.multiplicity) for r in circle_roots(Poly((z - 1)**2 * (z**2 + 1), z))]
    [(-90.0, 1), (0.0, 2), (90.0, 1)]
    """
    P, m = cayley_real_form(f)
    return cayley_circle_roots(qq_poly_to_fmpq_poly(P), m)
