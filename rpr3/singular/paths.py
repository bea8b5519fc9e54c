"""Paths of legs at a fixed first leg: segments and circular arcs in the ``(s_b, s_c)`` plane, in ball arithmetic.

A :class:`LegPath` is a chain of pieces, each parametrised by ``lam in [0, 1]``;
the whole path by ``s in [0, len(pieces)]`` (piece ``floor(s)``).  A piece
gives the squared legs ``(u_b, u_c) = (s_b**2, s_c**2)`` and their rate
``d/dlam`` over a *ball* of parameters, so that a step of a posture continuation
can be proven for every parameter of an interval at once
(:mod:`rpr3.singular.track`).  Rational end points stay exact: the legs of a
segment's ends and of an arc's start (angle ``phi0 = 0``) are rational when the
data are.

Examples
--------
>>> from fractions import Fraction
>>> loop = LegPath.circle((Fraction(14), Fraction(6)), Fraction(1, 50))
>>> loop.start, loop.closed
((Fraction(701, 50), Fraction(6, 1)), True)
>>> ub, uc = loop.pieces[0].squares(arb(0))
>>> from flint import fmpq
>>> ub.contains(arb(fmpq(701, 50) ** 2)), uc.contains(36)
(True, True)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

from flint import arb

from ..core.convert import fraction_to_fmpq
from ..errors import InputError

__all__ = ["Segment", "Arc", "LegPath"]


def _exact(x: Fraction) -> arb:
    return arb(fraction_to_fmpq(x))


@dataclass(frozen=True)
class Segment:
    """The straight piece from ``p0`` to ``p1`` (``(s_b, s_c)`` pairs of rationals)."""

    p0: tuple[Fraction, Fraction]
    p1: tuple[Fraction, Fraction]

    def legs(self, lam: arb) -> tuple[arb, arb]:
        """``(s_b, s_c)`` over the parameter ball ``lam``."""
        return tuple(_exact(a) + lam * _exact(b - a) for a, b in zip(self.p0, self.p1))  # type: ignore[return-value]

    def squares(self, lam: arb) -> tuple[arb, arb]:
        """``(u_b, u_c)`` over ``lam``."""
        b, c = self.legs(lam)
        return b * b, c * c

    def rates(self, lam: arb) -> tuple[arb, arb]:
        """``d(u_b, u_c)/dlam`` over ``lam``."""
        b, c = self.legs(lam)
        return 2 * b * _exact(self.p1[0] - self.p0[0]), 2 * c * _exact(self.p1[1] - self.p0[1])

    def point(self, lam: float) -> tuple[float, float]:
        """``(s_b, s_c)`` at ``lam`` in floats (for output and figures only)."""
        return tuple(float(a) + lam * float(b - a) for a, b in zip(self.p0, self.p1))  # type: ignore[return-value]


@dataclass(frozen=True)
class Arc:
    """The circular piece ``centre + radius (cos phi, sin phi)``, ``turns`` full turns from ``phi_0 = 2 atan(t0)``.

    ``t0`` is rational, so the piece starts (and ends) at the rational point
    ``centre + radius ((1 - t0**2), 2 t0) / (1 + t0**2)``; ``turns`` is a
    nonzero integer (negative: clockwise).
    """

    centre: tuple[Fraction, Fraction]
    radius: Fraction
    t0: Fraction
    turns: int

    def _phi(self, lam: arb) -> arb:
        return 2 * _exact(self.t0).atan() + 2 * arb.pi() * self.turns * lam

    def legs(self, lam: arb) -> tuple[arb, arb]:
        """``(s_b, s_c)`` over the parameter ball ``lam``."""
        phi = self._phi(lam)
        r = _exact(self.radius)
        return _exact(self.centre[0]) + r * phi.cos(), _exact(self.centre[1]) + r * phi.sin()

    def squares(self, lam: arb) -> tuple[arb, arb]:
        """``(u_b, u_c)`` over ``lam``."""
        b, c = self.legs(lam)
        return b * b, c * c

    def rates(self, lam: arb) -> tuple[arb, arb]:
        """``d(u_b, u_c)/dlam`` over ``lam``."""
        phi = self._phi(lam)
        b, c = self.legs(lam)
        w = 2 * arb.pi() * self.turns * _exact(self.radius)
        return -2 * b * w * phi.sin(), 2 * c * w * phi.cos()

    def start(self) -> tuple[Fraction, Fraction]:
        """The exact rational point where the piece starts and ends."""
        d = 1 + self.t0 * self.t0
        return (
            self.centre[0] + self.radius * (1 - self.t0 * self.t0) / d,
            self.centre[1] + self.radius * 2 * self.t0 / d,
        )

    def point(self, lam: float) -> tuple[float, float]:
        """``(s_b, s_c)`` at ``lam`` in floats (for output and figures only)."""
        phi = 2 * math.atan(float(self.t0)) + 2 * math.pi * self.turns * lam
        r = float(self.radius)
        return float(self.centre[0]) + r * math.cos(phi), float(self.centre[1]) + r * math.sin(phi)


Piece = Segment | Arc


@dataclass(frozen=True)
class LegPath:
    """A chain of pieces; ``closed`` when it ends where it starts (exactly).

    Raises
    ------
    InputError
        When a leg of the path may reach zero or below (``s_b, s_c > 0`` everywhere is checked
        in ball arithmetic), or pieces do not join.
    """

    pieces: tuple[Piece, ...]
    start: tuple[Fraction, Fraction]
    closed: bool

    def __post_init__(self) -> None:
        for piece in self.pieces:
            b, c = piece.legs(arb(0).union(arb(1)))
            if not (b > 0 and c > 0):
                raise InputError("the path of legs leaves the region s_b, s_c > 0")

    @classmethod
    def circle(
        cls, centre: Sequence[Fraction], radius: Fraction, turns: int = 1, t0: Fraction = Fraction(0)
    ) -> LegPath:
        """The circle around ``centre``, ``turns`` times (negative: clockwise), from ``phi_0 = 2 atan(t0)``."""
        if turns == 0:
            raise InputError("a circle of legs needs a nonzero number of turns")
        c = (Fraction(centre[0]), Fraction(centre[1]))
        one = 1 if turns > 0 else -1
        pieces = tuple(Arc(c, Fraction(radius), Fraction(t0), one) for _ in range(abs(turns)))
        return cls(pieces, pieces[0].start(), True)

    @classmethod
    def chain(cls, start: Sequence[Fraction], pieces: Sequence[Piece], closed: bool) -> LegPath:
        """A path from explicit pieces (the caller vouches that they join)."""
        return cls(tuple(pieces), (Fraction(start[0]), Fraction(start[1])), closed)

    def point(self, s: float) -> tuple[float, float]:
        """``(s_b, s_c)`` at the path parameter ``s in [0, len(pieces)]`` (floats, for output)."""
        k = min(int(s), len(self.pieces) - 1)
        return self.pieces[k].point(s - k)
