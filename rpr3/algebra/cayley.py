"""The Cayley transform ``(tau + i)**n f((tau - i)/(tau + i))``, once, for coefficients in any ring.

``t = (tau - i)/(tau + i)`` maps the real line onto the unit circle minus
``t = 1``; for a self-inversive ``f`` of degree ``n`` the transform is real up to
a unimodular constant, and its real roots are the roots of ``f`` on the circle.
:func:`cayley` expands ``sum_k c_k (tau - i)**k (tau + i)**(n - k)`` with the
ring operations alone, so the same code serves python-flint rational
polynomials, multivariate polynomials (coefficients depending on the legs) and
plain Gaussian rationals; the coefficients and the result are
:class:`~rpr3.algebra.pair.GaussPair`.

Examples
--------
>>> from flint import fmpq_poly
>>> tau = fmpq_poly([0, 1])
>>> t3 = [GaussPair(0), GaussPair(0), GaussPair(0), GaussPair(1)]   # f = t**3
>>> out = cayley(t3, tau)                                           # (tau - i)**3
>>> out.re, out.im
(x^3 + (-3)*x, (-3)*x^2 + 1)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rpr3.errors import InputError

from .pair import GaussPair

__all__ = ["cayley"]


def cayley(coeffs: Sequence[GaussPair], tau: Any, n: int | None = None) -> GaussPair:
    """``sum_k coeffs[k] (tau - i)**k (tau + i)**(n - k)``, ``n`` the formal degree (default ``len(coeffs) - 1``)."""
    n = len(coeffs) - 1 if n is None else n
    if n < len(coeffs) - 1:
        raise InputError(f"the formal degree {n} is below the degree {len(coeffs) - 1}")
    minus, plus = GaussPair(tau, -1), GaussPair(tau, 1)
    # powers of (tau - i) and (tau + i), built once
    pm, pp = [GaussPair(1)], [GaussPair(1)]
    for _ in range(n):
        pm.append(pm[-1] * minus)
        pp.append(pp[-1] * plus)
    total = GaussPair(0)
    for k, c in enumerate(coeffs):
        total = total + c * pm[k] * pp[n - k]
    return total
