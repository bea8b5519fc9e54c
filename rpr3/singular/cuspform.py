"""The cusp polynomial ``P(x; u_b, u_c)`` of :mod:`rpr3.singular.cusps` and the operations on it.

``P`` is the real Cayley form ``R(tau; u_a, u_b, u_c)`` of
:func:`rpr3.singular.curve.cayley_form` at a fixed ``u_a = s_a**2``, in
``x = tau`` or, when ``R`` is even in ``tau``, ``x = tau**2``; a polynomial in
:data:`XCTX`.  Its helpers here (factors involving the legs, coefficients in
``x``, the reversed chart ``sigma**n P(1/sigma)``, evaluation in balls or
mpmath floats) are shared by the candidate search and the exact treatment of
degenerate triple roots.

Examples
--------
>>> from rpr3.core.geometry import PAPER_GEOMETRY
>>> P, even = cusp_polynomial(2, PAPER_GEOMETRY)
>>> reverse(P, P.degrees()[0]).degrees(), float(evaluate(P, (ball(1, 1), ball(2, 2), ball(3, 3)), arb).mid()) != 0
((2, 2, 2), True)
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

import mpmath
from flint import arb, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly

from ..core.convert import fraction_to_fmpq
from ..core.geometry import Geometry
from ..core.numbers import positive_rational
from .curve import cayley_form

__all__ = [
    "XCTX",
    "exact_cusp_polynomial",
    "leg_part",
    "univariate",
    "evaluate",
    "to_mpf",
    "ball",
    "reverse",
    "x_coefficient",
]

#: ``(x, u_b, u_c)`` with ``x = tau`` or ``tau**2``.
XCTX = fmpq_mpoly_ctx.get(("x", "ub", "uc"), "lex")


def cusp_polynomial(sa: object, geometry: Geometry) -> tuple[fmpq_mpoly, bool]:
    """``(P(x; u_b, u_c), even)``: ``R`` at ``u_a = s_a**2``, in ``x = tau**2`` when ``R`` is even.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> P, even = cusp_polynomial(2, PAPER_GEOMETRY)
    >>> P.degrees(), even
    ((2, 2, 2), True)
    """
    return exact_cusp_polynomial(fraction_to_fmpq(positive_rational(sa)), geometry)


@lru_cache(maxsize=32)
def exact_cusp_polynomial(sa: fmpq, geometry: Geometry) -> tuple[fmpq_mpoly, bool]:
    """:func:`rpr3.singular.cusps.cusp_polynomial` for ``s_a`` already read as a positive ``fmpq`` (cached)."""
    R = cayley_form(geometry)
    acc: dict[tuple[int, int, int], fmpq] = {}
    for m, c in zip(R.monoms(), R.coeffs()):  # several powers of u_a fold onto one monomial
        key = (m[0], m[2], m[3])
        acc[key] = acc.get(key, fmpq(0)) + c * (sa * sa) ** int(m[1])
    even = all(m[0] % 2 == 0 for m, c in acc.items() if c != 0)
    if even:
        acc = {(m[0] // 2, m[1], m[2]): c for m, c in acc.items()}
    return XCTX.from_dict({m: c for m, c in acc.items() if c != 0}), even


def leg_part(f: fmpq_mpoly, odd: bool = False) -> fmpq_mpoly:
    """The product of the distinct factors of ``f`` that involve ``u_b`` or ``u_c`` (of odd multiplicity if ``odd``)."""
    out = XCTX.constant(1)
    for factor, mult in f.factor()[1]:
        if any(factor.degrees()[1:]) and (mult % 2 == 1 or not odd):
            out *= factor
    return out


def univariate(f: fmpq_mpoly, var: int) -> fmpq_poly:
    """``f``, a polynomial in variable ``var`` alone, as an ``fmpq_poly``."""
    coeffs = [fmpq(0)] * (f.degrees()[var] + 1)
    for m, c in zip(f.monoms(), f.coeffs()):
        coeffs[m[var]] += c
    return fmpq_poly(coeffs)


def evaluate(f: fmpq_mpoly, point: tuple, conv: Callable[[fmpq], Any]) -> Any:
    """``f`` at ``point`` in the arithmetic of ``conv`` (``arb`` balls or ``to_mpf`` floats)."""
    total: Any = conv(fmpq(0))  # balls or mpmath floats: whatever ring conv maps into
    for m, c in zip(f.monoms(), f.coeffs()):
        term: Any = conv(c)
        for v, e in zip(point, m):
            if e:
                term = term * v ** int(e)
        total = total + term
    return total


def to_mpf(q: fmpq) -> mpmath.mpf:
    """``q`` at mpmath's working precision."""
    return mpmath.mpf(int(q.p)) / int(q.q)


def ball(lo: fmpq, hi: fmpq) -> arb:
    """A ball containing the interval ``[lo, hi]``."""
    return arb(lo).union(arb(hi))


def reverse(f: fmpq_mpoly, n: int) -> fmpq_mpoly:
    """``sigma**n f(1/sigma)`` in the first variable."""
    return XCTX.from_dict({(n - m[0],) + tuple(m[1:]): c for m, c in zip(f.monoms(), f.coeffs())})


def x_coefficient(g: fmpq_mpoly, k: int) -> fmpq_mpoly:
    """The coefficient of ``x**k`` in ``g``, a polynomial in ``(u_b, u_c)``."""
    return XCTX.from_dict(
        {(0,) + tuple(m[1:]): c for m, c in zip(g.monoms(), g.coeffs()) if m[0] == k} or {(0, 0, 0): 0}
    )
