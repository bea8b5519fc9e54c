"""Univariate polynomials over the Gaussian rationals Q(i), on python-flint.

A polynomial ``f = f_re + i f_im`` in ``Q(i)[t]`` is held as the pair of its
real and imaginary parts, two ``flint.fmpq_poly``; every product, sum and
remainder then runs in FLINT's C code, which is what makes the closed-form
route of :mod:`rpr3.exact.shape` faster than a Buchberger run in sympy.
Inversion modulo a polynomial ``m`` of degree ``n`` solves one ``2n x 2n``
rational linear system (multiplication by ``f`` on ``Q(i)[t]/(m)``, written
over Q), so a non-invertible ``f`` shows up as a singular matrix rather than
as a wrong answer.
"""
from __future__ import annotations

from typing import Union

import sympy
from flint import fmpq, fmpq_mat, fmpq_poly
from sympy import QQ_I

__all__ = ["GaussPoly", "gaussian_parts"]

Scalar = Union[int, fmpq]


def gaussian_parts(z: sympy.Expr) -> tuple[fmpq, fmpq]:
    """Real and imaginary parts of an exact ``p + q*I`` as ``fmpq``.

    Examples
    --------
    >>> gaussian_parts(sympy.Rational(3, 2) - 4*sympy.I)
    (3/2, -4)
    """
    re, im = sympy.sympify(z).as_real_imag()
    if not (re.is_Rational and im.is_Rational):
        raise ValueError(f"not a Gaussian rational: {z}")
    return fmpq(int(re.p), int(re.q)), fmpq(int(im.p), int(im.q))


class GaussPoly:
    """An element ``re + i*im`` of ``Q(i)[t]`` with ``re, im`` in ``Q[t]``.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> f = (t - GaussPoly.const(sympy.I)) * (t + 1)
    >>> f
    GaussPoly(t**2 + t*(1 - I) - I)
    >>> f.degree(), f.coeff(1)
    (2, (1, -1))
    """

    __slots__ = ("re", "im")

    def __init__(self, re: fmpq_poly, im: fmpq_poly | None = None) -> None:
        self.re = re
        self.im = fmpq_poly(0) if im is None else im

    @classmethod
    def const(cls, z: sympy.Expr | Scalar | tuple[Scalar, Scalar]) -> "GaussPoly":
        """The constant polynomial ``z`` (a Gaussian rational, or its parts)."""
        if isinstance(z, tuple):
            a, b = z
        elif isinstance(z, (int, fmpq)):
            a, b = z, 0
        else:
            a, b = gaussian_parts(z)
        return cls(fmpq_poly([a]), fmpq_poly([b]))

    @classmethod
    def gen(cls) -> "GaussPoly":
        """The indeterminate ``t``."""
        return cls(fmpq_poly([0, 1]))

    @classmethod
    def from_coeffs(cls, coeffs: list[tuple[fmpq, fmpq]]) -> "GaussPoly":
        """From ``[(re_0, im_0), (re_1, im_1), ...]``, lowest degree first."""
        return cls(fmpq_poly([c[0] for c in coeffs]), fmpq_poly([c[1] for c in coeffs]))

    # -- ring operations ---------------------------------------------------
    @staticmethod
    def _lift(other: "GaussPoly | Scalar") -> "GaussPoly":
        return other if isinstance(other, GaussPoly) else GaussPoly(fmpq_poly([other]))

    def __add__(self, other: "GaussPoly | Scalar") -> "GaussPoly":
        o = self._lift(other)
        return GaussPoly(self.re + o.re, self.im + o.im)

    __radd__ = __add__

    def __neg__(self) -> "GaussPoly":
        return GaussPoly(-self.re, -self.im)

    def __sub__(self, other: "GaussPoly | Scalar") -> "GaussPoly":
        o = self._lift(other)
        return GaussPoly(self.re - o.re, self.im - o.im)

    def __rsub__(self, other: Scalar) -> "GaussPoly":
        return self._lift(other) - self

    def __mul__(self, other: "GaussPoly | Scalar") -> "GaussPoly":
        if not isinstance(other, GaussPoly):
            return GaussPoly(self.re * other, self.im * other)
        # Karatsuba's three products instead of four.
        ac, bd = self.re * other.re, self.im * other.im
        cross = (self.re + self.im) * (other.re + other.im)
        return GaussPoly(ac - bd, cross - ac - bd)

    __rmul__ = __mul__

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, GaussPoly):
            return NotImplemented
        return self.re == other.re and self.im == other.im

    __hash__ = None  # type: ignore[assignment]

    def shift(self, k: int) -> "GaussPoly":
        """``t**k * self``."""
        return GaussPoly(self.re.left_shift(k), self.im.left_shift(k))

    def scale(self, a: fmpq, b: fmpq) -> "GaussPoly":
        """``(a + i b) * self``."""
        return GaussPoly(self.re * a - self.im * b, self.im * a + self.re * b)

    # -- coefficients ------------------------------------------------------
    def degree(self) -> int:
        """Degree in ``t`` (``-1`` for the zero polynomial)."""
        return max(self.re.degree(), self.im.degree())

    def is_zero(self) -> bool:
        return self.re == 0 and self.im == 0

    def coeff(self, k: int) -> tuple[fmpq, fmpq]:
        """``(re, im)`` of the coefficient of ``t**k``."""
        return self.re[k], self.im[k]

    def coeffs(self) -> list[tuple[fmpq, fmpq]]:
        """All coefficients, lowest degree first."""
        return [self.coeff(k) for k in range(self.degree() + 1)]

    def conjugate(self) -> "GaussPoly":
        """The polynomial with conjugated coefficients."""
        return GaussPoly(self.re, -self.im)

    def conjugate_reciprocal(self) -> "GaussPoly":
        """``f*(t) = t**n conj(f(1/conj(t)))``, ``n`` the degree."""
        n = self.degree()
        return GaussPoly.from_coeffs([(a, -b) for a, b in reversed(self.coeffs())]) if n >= 0 else self

    def monic(self) -> "GaussPoly":
        """``self`` divided by its leading coefficient."""
        a, b = self.coeff(self.degree())
        norm = a * a + b * b
        return self.scale(a / norm, -b / norm)

    def evaluate(self, z: complex) -> complex:
        """Numeric value at ``z`` (double precision)."""
        value = 0j
        for a, b in reversed(self.coeffs()):
            value = value * z + complex(float(a), float(b))
        return value

    # -- arithmetic modulo a monic polynomial ------------------------------
    def divrem(self, m: "GaussPoly") -> tuple["GaussPoly", "GaussPoly"]:
        """Quotient and remainder of ``self`` by the monic ``m``."""
        n = m.degree()
        f, quotient = self, [(fmpq(0), fmpq(0))] * max(self.degree() - n + 1, 0)
        for k in range(f.degree(), n - 1, -1):
            a, b = f.coeff(k)
            if a or b:
                quotient[k - n] = (a, b)
                f = f - m.scale(a, b).shift(k - n)
        return GaussPoly.from_coeffs(quotient), f

    def rem(self, m: "GaussPoly") -> "GaussPoly":
        """Remainder of ``self`` modulo the monic ``m``."""
        return self.divrem(m)[1] if self.degree() >= m.degree() else self

    def gcd(self, other: "GaussPoly") -> "GaussPoly":
        """The monic greatest common divisor (Euclid over the field Q(i)).

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> i = GaussPoly.const(sympy.I)
        >>> ((t - i) * (t + 1)).gcd((t - i) * (t - 2))
        GaussPoly(t - I)
        """
        a, b = self, other
        while not b.is_zero():
            a, b = b, a.rem(b.monic())
        return a.monic()

    def mulmod(self, other: "GaussPoly", m: "GaussPoly") -> "GaussPoly":
        """``self * other`` modulo the monic ``m``."""
        return (self * other).rem(m)

    def invmod(self, m: "GaussPoly") -> "GaussPoly | None":
        """The inverse of ``self`` modulo the monic ``m``, or ``None`` if none exists.

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> m = t * t + 1
        >>> (t + 1).invmod(m).mulmod(t + 1, m) == GaussPoly.const(1)
        True
        >>> (t - GaussPoly.const(sympy.I)).invmod(m) is None
        True
        """
        quotients = self.divmod_many([GaussPoly.const(1)], m)
        return None if quotients is None else quotients[0]

    def divmod_many(self, numerators: list["GaussPoly"], m: "GaussPoly") -> "list[GaussPoly] | None":
        """``[g / self mod m for g in numerators]``, or ``None`` if ``self`` is not a unit mod ``m``.

        Multiplication by ``self`` on ``Q(i)[t]/(m)``, a Q-vector space with
        basis ``t**k, i t**k`` (``k < n``), is a ``2n x 2n`` rational matrix;
        ``self`` is a unit exactly when that matrix is invertible, and one
        solve with several right-hand sides divides them all.

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> m = t * t + 1
        >>> (t + 1).divmod_many([t, t - 1], m)
        [GaussPoly(t/2 + 1/2), GaussPoly(t)]
        """
        n = m.degree()
        column = self.rem(m)
        rows = [[fmpq(0)] * (2 * n) for _ in range(2 * n)]
        for k in range(n):
            for j in range(n):
                a, b = column.coeff(j)
                # column k: self * t**k; column n + k: i * self * t**k = -b + i a
                rows[j][k], rows[n + j][k] = a, b
                rows[j][n + k], rows[n + j][n + k] = -b, a
            if k + 1 < n:
                column = column.shift(1).rem(m)
        rhs = [[fmpq(0)] * len(numerators) for _ in range(2 * n)]
        for c, g in enumerate(numerators):
            g = g.rem(m)
            for j in range(n):
                rhs[j][c], rhs[n + j][c] = g.coeff(j)
        try:
            sol = fmpq_mat(rows).solve(fmpq_mat(rhs), algorithm="dixon")
        except ZeroDivisionError:
            return None
        cols = sol.transpose().tolist()
        return [GaussPoly(fmpq_poly(col[:n]), fmpq_poly(col[n:])) for col in cols]

    # -- conversion --------------------------------------------------------
    def to_qq_i(self) -> list:
        """Coefficients as sympy ``QQ_I`` elements, lowest degree first."""
        return [QQ_I.new(a, b) for a, b in self.coeffs()]

    def as_expr(self, t: sympy.Symbol | None = None) -> sympy.Expr:
        """The sympy expression in ``t`` (default the symbol ``t``)."""
        t = sympy.Symbol("t") if t is None else t
        return sympy.Poly.from_list(list(reversed(self.to_qq_i())), t, domain=QQ_I).as_expr()

    def __repr__(self) -> str:
        return f"GaussPoly({self.as_expr()})"
