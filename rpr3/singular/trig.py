"""Real trigonometric polynomials on the pose torus, exactly over Q(i), with ball evaluation and rational charts.

A posture at fixed ``s_a`` is a point ``(theta, alpha)`` of the torus (leg a's
direction and the platform's orientation).  Every quantity of the singularity
analysis (the squared legs, the Jacobian of the leg map, its determinant, the
cusp condition) is a real trigonometric polynomial in ``(theta, alpha)``,
written here as a Laurent polynomial

    f = sum c_jk x**j w**k,     x = cis(theta), w = cis(alpha),  c_jk in Q(i),

real because ``c_{-j,-k} = conj(c_jk)``.  Derivatives are exact
(``d/dtheta`` multiplies ``c_jk`` by ``i j``); :meth:`TrigPoly.at` encloses
``f`` over a box of angles in ball arithmetic; :meth:`TrigPoly.chart` gives the
polynomial over Q in ``T = tan((theta - theta_0)/2)``, ``W = tan((alpha -
alpha_0)/2)`` (``theta_0, alpha_0`` in ``{0, pi}``) on which resultants are taken.

Examples
--------
>>> from rpr3.core.numbers import QI
>>> cos_theta = TrigPoly({(1, 0): QI("1/2"), (-1, 0): QI("1/2")})
>>> (cos_theta * cos_theta).d_theta() == (cos_theta * cos_theta.d_theta()) * 2
True
>>> cos_theta.chart(1, 1)          # (1 - T^2)/(1 + T^2), times (1 + T^2)
-T^2 + 1
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import lru_cache

from flint import acb, arb, ctx, fmpq, fmpq_mpoly, fmpq_mpoly_ctx

from ..algebra.pair import GaussPair
from ..core.convert import qi_to_fmpq
from ..core.numbers import QI
from ..errors import InvariantError

__all__ = ["CHART_CTX", "Coefficient", "TrigPoly", "Powers"]

#: Polynomials in the chart variables ``T = tan((theta - theta_0)/2)``, ``W = tan((alpha - alpha_0)/2)``.
CHART_CTX = fmpq_mpoly_ctx.get(("T", "W"), "lex")

class Powers:
    """``x**j`` and ``w**k`` (``|j|, |k| <= n``) for angle balls ``theta``, ``alpha``: shared by many evaluations."""

    __slots__ = ("w", "x")

    def __init__(self, theta: arb, alpha: arb, n: int = 3) -> None:
        self.x = _powers(acb(0, theta).exp(), n)
        self.w = _powers(acb(0, alpha).exp(), n)


def _powers(z: acb, n: int) -> dict[int, acb]:
    out = {0: acb(1), 1: z}
    for j in range(2, n + 1):
        out[j] = out[j - 1] * z
    for j in range(1, n + 1):
        out[-j] = out[j].conjugate()  # |z| = 1 for every real angle in the ball
    return out


#: A coefficient ``re + i im`` of a :class:`TrigPoly`, as two python-flint rationals.
Coefficient = tuple[fmpq, fmpq]


def _pair(c: QI | Coefficient) -> Coefficient:
    return qi_to_fmpq(c) if isinstance(c, QI) else (fmpq(c[0]), fmpq(c[1]))


class TrigPoly:
    """``sum c_jk x**j w**k`` with ``x = cis(theta)``, ``w = cis(alpha)``, real-valued (see the module docstring).

    Parameters
    ----------
    terms : mapping ``(j, k) -> QI`` or ``(j, k) -> (re, im)``
        The coefficients; zeros are dropped.  They are kept as pairs of ``fmpq``
        (``terms``), so the exact algebra runs in FLINT.
    """

    __slots__ = ("_balls", "terms")

    def __init__(self, terms: Mapping[tuple[int, int], QI | Coefficient]) -> None:
        pairs = ((m, _pair(c)) for m, c in terms.items())
        self.terms: dict[tuple[int, int], Coefficient] = {m: c for m, c in pairs if c[0] != 0 or c[1] != 0}
        self._balls: dict[int, list[tuple[int, int, acb]]] = {}

    def __add__(self, other: TrigPoly) -> TrigPoly:
        out = dict(self.terms)
        for m, (a, b) in other.terms.items():
            old = out.get(m)
            out[m] = (a, b) if old is None else (old[0] + a, old[1] + b)
        return TrigPoly(out)

    def __sub__(self, other: TrigPoly) -> TrigPoly:
        return self + other * -1

    def __mul__(self, other: TrigPoly | QI | int) -> TrigPoly:
        if not isinstance(other, TrigPoly):
            x, y = _pair(QI(other) if isinstance(other, int) else other)
            return TrigPoly({m: (a * x - b * y, a * y + b * x) for m, (a, b) in self.terms.items()})
        out: dict[tuple[int, int], Coefficient] = {}
        for (j, k), (a, b) in self.terms.items():
            for (p, n), (c, d) in other.terms.items():
                key = (j + p, k + n)
                re, im = a * c - b * d, a * d + b * c
                old = out.get(key)
                out[key] = (re, im) if old is None else (old[0] + re, old[1] + im)
        return TrigPoly(out)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, TrigPoly) and self.terms == other.terms

    __hash__ = None  # type: ignore[assignment]  # mutable-looking value type: compared, never hashed

    def d_theta(self) -> TrigPoly:
        """``df/dtheta`` exactly (``c_jk`` times ``i j``)."""
        return TrigPoly({(j, k): (-j * b, j * a) for (j, k), (a, b) in self.terms.items() if j})

    def d_alpha(self) -> TrigPoly:
        """``df/dalpha`` exactly (``c_jk`` times ``i k``)."""
        return TrigPoly({(j, k): (-k * b, k * a) for (j, k), (a, b) in self.terms.items() if k})

    def degrees(self) -> tuple[int, int]:
        """``(max |j|, max |k|)``: the trigonometric degrees in ``theta`` and ``alpha``."""
        if not self.terms:
            return (0, 0)
        return (max(abs(j) for j, _ in self.terms), max(abs(k) for _, k in self.terms))

    def is_real(self) -> bool:
        """Whether ``c_{-j,-k} = conj(c_jk)`` for every term (the polynomial takes real values)."""
        zero = (fmpq(0), fmpq(0))
        return all(self.terms.get((-j, -k), zero) == (a, -b) for (j, k), (a, b) in self.terms.items())

    def _coefficient_balls(self) -> list[tuple[int, int, acb]]:
        """One half of the terms, ``(j, k) > (0, 0)``, as balls at the working precision (the rest is conjugate)."""
        prec = ctx.prec
        balls = self._balls.get(prec)
        if balls is None:
            balls = []
            for (j, k), (a, b) in self.terms.items():
                if (j, k) > (0, 0):
                    balls.append((j, k, acb(arb(a), arb(b)) * 2))
                elif (j, k) == (0, 0):
                    balls.append((0, 0, acb(arb(a), arb(b))))
            self._balls[prec] = balls
        return balls

    def at(self, powers: Powers) -> arb:
        """A ball holding ``f(theta, alpha)`` for every angle pair of the boxes behind ``powers``."""
        total = acb(0)
        for j, k, c in self._coefficient_balls():
            total += c * powers.x[j] * powers.w[k]
        return total.real

    def chart(self, sign_theta: int, sign_alpha: int) -> fmpq_mpoly:
        """``f`` times ``(1 + T**2)**m (1 + W**2)**n`` in the chart ``cis(theta) = s (1 + i T)/(1 - i T)``, over Q.

        ``sign_theta = s = 1`` centres the chart at ``theta = 0`` (``T = tan(theta/2)``,
        missing ``theta = pi``), ``-1`` at ``theta = pi``; likewise ``sign_alpha``.
        ``(m, n)`` are :meth:`degrees`, so the result is a polynomial.
        """
        m, n = self.degrees()
        tx, tw = _chart_powers(0, m), _chart_powers(1, n)
        total = GaussPair(CHART_CTX.constant(0), CHART_CTX.constant(0))
        for (j, k), (a, b) in self.terms.items():
            sign = (sign_theta if j % 2 else 1) * (sign_alpha if k % 2 else 1)
            coeff = GaussPair(a * sign, b * sign)
            total = total + coeff * tx[j] * tw[k]
        if not total.im.is_zero():  # cannot happen for a real f (is_real)
            raise InvariantError("the chart of a trigonometric polynomial is not real")
        return total.re

    def __repr__(self) -> str:
        return f"TrigPoly({len(self.terms)} terms, degrees {self.degrees()})"


@lru_cache(maxsize=16)
def _chart_powers(index: int, n: int) -> dict[int, GaussPair]:
    """``(1 + i v)**(n + j) (1 - i v)**(n - j)`` for ``|j| <= n``: ``cis(angle)**j`` times ``(1 + v**2)**n``.

    ``v`` is the chart variable number ``index`` (0 for ``T``, 1 for ``W``).
    """
    var = CHART_CTX.gens()[index]
    return {j: _product(var, n + j, n - j) for j in range(-n, n + 1)}


def _product(var: fmpq_mpoly, plus: int, minus: int) -> GaussPair:
    out = GaussPair(CHART_CTX.constant(1), CHART_CTX.constant(0))
    one = fmpq(1)
    for _ in range(plus):
        out = out * GaussPair(one, var)
    for _ in range(minus):
        out = out * GaussPair(one, -var)
    return out
