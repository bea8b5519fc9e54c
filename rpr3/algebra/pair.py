"""``re + i im`` over any commutative ring: the one Gaussian pair of the package's polynomial back-ends.

:class:`~rpr3.core.numbers.QI` is the Gaussian *rational*; :class:`GaussPair`
lifts the same arithmetic to rings whose elements are not numbers: python-flint
multivariate polynomials (the Cayley form of the eliminant, the charts of the
pose-space systems), ``fmpq`` or ``arb`` values.  Its parts are whatever the
caller puts in; a plain ``int`` works as a scalar of every such ring.

Examples
--------
>>> from flint import fmpq_mpoly_ctx
>>> ctx = fmpq_mpoly_ctx.get(("t",), "lex")
>>> (t,) = ctx.gens()
>>> z = GaussPair(t, 1) * GaussPair(t, -1)   # (t + i)(t - i)
>>> z.re, z.im
(t^2 + 1, 0)
>>> GaussPair(1, 2).conjugate() * 3
GaussPair(3, -6)
"""

from __future__ import annotations

from typing import Any

__all__ = ["GaussPair"]


class GaussPair:
    """``re + i im`` with ``re``, ``im`` in one commutative ring (or plain ints)."""

    __slots__ = ("im", "re")

    def __init__(self, re: Any, im: Any = 0) -> None:
        self.re = re
        self.im = im

    @staticmethod
    def _of(other: GaussPair | Any) -> GaussPair:
        return other if isinstance(other, GaussPair) else GaussPair(other)

    def __add__(self, other: GaussPair | Any) -> GaussPair:
        o = GaussPair._of(other)
        return GaussPair(self.re + o.re, self.im + o.im)

    __radd__ = __add__

    def __sub__(self, other: GaussPair | Any) -> GaussPair:
        o = GaussPair._of(other)
        return GaussPair(self.re - o.re, self.im - o.im)

    def __rsub__(self, other: GaussPair | Any) -> GaussPair:
        return GaussPair._of(other) - self

    def __neg__(self) -> GaussPair:
        return GaussPair(-self.re, -self.im)

    def __mul__(self, other: GaussPair | Any) -> GaussPair:
        o = GaussPair._of(other)
        return GaussPair(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)

    __rmul__ = __mul__

    def conjugate(self) -> GaussPair:
        """``re - i im``."""
        return GaussPair(self.re, -self.im)

    def __repr__(self) -> str:
        return f"GaussPair({self.re!r}, {self.im!r})"
