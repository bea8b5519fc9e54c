"""Univariate polynomials over the Gaussian rationals Q(i), on python-flint.

A polynomial ``f = f_re + i f_im`` in ``Q(i)[t]`` is held as the pair of its
real and imaginary parts, two ``flint.fmpq_poly``; every product, sum and
remainder then runs in FLINT's C code, which is what makes the closed-form
route of :mod:`rpr3.algebra.shape` faster than a Buchberger run in sympy.
Division by ``m`` never loops over coefficients in Python: with
``N = m conj(m) = m_re**2 + m_im**2`` (in ``Q[t]``, of degree ``2 deg m``)
the quotient of ``f`` by ``m`` is the quotient of ``f conj(m)`` by ``N``,
taken part by part in FLINT (one ``fmpq_poly`` division per part when ``m``
is real).  Inversion modulo ``m`` is the
extended Euclidean algorithm over Q(i) (:meth:`GaussPoly.invmod`) or one
``2n x 2n`` rational linear system (:meth:`GaussPoly.divmod_many`); a
non-unit shows up as a non-constant gcd or a singular matrix rather than as
a wrong answer.
"""

from __future__ import annotations

from typing import Any

from flint import fmpq, fmpq_mat, fmpq_poly

from ..core.convert import fmpq_pair_to_qq_i, qi_to_fmpq
from ..core.numbers import QI, gaussian  # noqa: F401  (QI: the doctests build constants with it)

__all__ = ["GaussPoly", "gaussian_parts"]

Scalar = int | fmpq


def gaussian_parts(z: object) -> tuple[fmpq, fmpq]:
    """Real and imaginary parts of an exact Gaussian rational as ``fmpq``.

    ``z`` is anything :func:`rpr3.core.numbers.gaussian` reads; strings go
    through the package's grammar, never through ``sympify``.

    Examples
    --------
    >>> gaussian_parts("3/2 - 4*I")
    (3/2, -4)
    """
    return qi_to_fmpq(gaussian(z))


class GaussPoly:
    """An element ``re + i*im`` of ``Q(i)[t]`` with ``re, im`` in ``Q[t]``.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> f = (t - GaussPoly.const(QI(0, 1))) * (t + 1)
    >>> f
    GaussPoly(t**2 + t*(1 - I) - I)
    >>> f.degree(), f.coeff(1)
    (2, (1, -1))
    """

    __slots__ = ("im", "re")

    def __init__(self, re: fmpq_poly, im: fmpq_poly | None = None) -> None:
        self.re = re
        self.im = fmpq_poly(0) if im is None else im

    @classmethod
    def const(cls, z: object) -> GaussPoly:
        """The constant polynomial ``z`` (a Gaussian rational, or its parts)."""
        if isinstance(z, tuple):
            a, b = z
        elif isinstance(z, (int, fmpq)) and not isinstance(z, bool):
            a, b = z, 0
        else:
            a, b = gaussian_parts(z)
        return cls(fmpq_poly([a]), fmpq_poly([b]))

    @classmethod
    def gen(cls) -> GaussPoly:
        """The indeterminate ``t``."""
        return cls(fmpq_poly([0, 1]))

    @classmethod
    def from_coeffs(cls, coeffs: list[tuple[fmpq, fmpq]]) -> GaussPoly:
        """From ``[(re_0, im_0), (re_1, im_1), ...]``, lowest degree first."""
        return cls(fmpq_poly([c[0] for c in coeffs]), fmpq_poly([c[1] for c in coeffs]))

    # -- ring operations ---------------------------------------------------
    @staticmethod
    def _lift(other: GaussPoly | Scalar) -> GaussPoly:
        return other if isinstance(other, GaussPoly) else GaussPoly.const(other)

    def __add__(self, other: GaussPoly | Scalar) -> GaussPoly:
        o = self._lift(other)
        return GaussPoly(self.re + o.re, self.im + o.im)

    __radd__ = __add__

    def __neg__(self) -> GaussPoly:
        return GaussPoly(-self.re, -self.im)

    def __sub__(self, other: GaussPoly | Scalar) -> GaussPoly:
        o = self._lift(other)
        return GaussPoly(self.re - o.re, self.im - o.im)

    def __rsub__(self, other: Scalar) -> GaussPoly:
        return self._lift(other) - self

    def __mul__(self, other: GaussPoly | Scalar) -> GaussPoly:
        if not isinstance(other, GaussPoly):
            return GaussPoly(self.re * other, self.im * other)
        # Four products, not Karatsuba's three: sums of parts with different
        # denominators cost more than a product in fmpq_poly.
        a, b, c, d = self.re, self.im, other.re, other.im
        return GaussPoly(a * c - b * d, a * d + b * c)

    __rmul__ = __mul__

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, GaussPoly):
            return NotImplemented
        return self.re == other.re and self.im == other.im

    __hash__ = None  # type: ignore[assignment]

    def shift(self, k: int) -> GaussPoly:
        """``t**k * self``."""
        return GaussPoly(self.re.left_shift(k), self.im.left_shift(k))

    def scale(self, a: fmpq, b: fmpq) -> GaussPoly:
        """``(a + i b) * self``."""
        return GaussPoly(self.re * a - self.im * b, self.im * a + self.re * b)

    # -- coefficients ------------------------------------------------------
    def degree(self) -> int:
        """Degree in ``t`` (``-1`` for the zero polynomial)."""
        return max(self.re.degree(), self.im.degree())

    def is_zero(self) -> bool:
        return self.re.is_zero() and self.im.is_zero()

    def coeff(self, k: int) -> tuple[fmpq, fmpq]:
        """``(re, im)`` of the coefficient of ``t**k``."""
        return self.re[k], self.im[k]

    def coeffs(self) -> list[tuple[fmpq, fmpq]]:
        """All coefficients, lowest degree first."""
        # fmpq_poly.coeffs() canonicalises each coefficient once; indexing
        # costs about twice as much with large coefficients.
        n = self.degree() + 1
        zero = [fmpq(0)] * n
        re, im = (self.re.coeffs() + zero)[:n], (self.im.coeffs() + zero)[:n]
        return list(zip(re, im))

    def conjugate(self) -> GaussPoly:
        """The polynomial with conjugated coefficients."""
        return GaussPoly(self.re, -self.im)

    def conjugate_reciprocal(self) -> GaussPoly:
        """``f*(t) = t**n conj(f(1/conj(t)))``, ``n`` the degree."""
        n = self.degree()
        return GaussPoly.from_coeffs([(a, -b) for a, b in reversed(self.coeffs())]) if n >= 0 else self

    def monic(self) -> GaussPoly:
        """``self`` divided by its leading coefficient."""
        a, b = self.coeff(self.degree())
        norm = a * a + b * b
        return self.scale(a / norm, -b / norm)

    def at(self, z: tuple[fmpq, fmpq]) -> tuple[fmpq, fmpq]:
        """The value at the Gaussian rational ``z = (re, im)``, exactly (Horner's rule), as ``(re, im)``.

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> (t * t + 1).at((fmpq(0), fmpq(1))), (t * 2 - 1).at((fmpq(1, 2), fmpq(3)))
        ((0, 0), (0, 6))
        """
        x, y = z
        re, im = fmpq(0), fmpq(0)
        for a, b in reversed(self.coeffs()):
            re, im = re * x - im * y + a, re * y + im * x + b
        return re, im

    # -- arithmetic modulo a monic polynomial ------------------------------
    def divrem(self, m: GaussPoly) -> tuple[GaussPoly, GaussPoly]:
        """Quotient and remainder of ``self`` by ``m`` (nonzero, usually monic).

        The remainder depends only on the ideal ``(m)``: dividing by a
        non-monic multiple with smaller coefficients gives the same remainder
        as by ``m.monic()``, and faster.

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> i = GaussPoly.const(QI(0, 1))
        >>> (t * t * t + 2).divrem(t - i)
        (GaussPoly(t**2 + I*t - 1), GaussPoly(2 - I))
        """
        if self.degree() < m.degree():
            return GaussPoly(fmpq_poly(0)), self
        if m.im.is_zero():
            q_re, r_re = divmod(self.re, m.re)
            q_im, r_im = divmod(self.im, m.re)
            return GaussPoly(q_re, q_im), GaussPoly(r_re, r_im)
        if self.degree() == m.degree():  # one step of long division
            a, b = self.coeff(self.degree())
            c, d = m.coeff(m.degree())
            norm = c * c + d * d
            a, b = (a * c + b * d) / norm, (b * c - a * d) / norm
            return GaussPoly.const((a, b)), self - m.scale(a, b)
        # f conj(m) = q N + R with N = m conj(m): q is also the quotient of f by m.
        norm_poly = m.re * m.re + m.im * m.im
        g = self * GaussPoly(m.re, -m.im)
        q = GaussPoly(g.re // norm_poly, g.im // norm_poly)
        return q, self - q * m

    def rem(self, m: GaussPoly) -> GaussPoly:
        """Remainder of ``self`` modulo ``m`` (nonzero, usually monic)."""
        return self.divrem(m)[1] if self.degree() >= m.degree() else self

    def gcd(self, other: GaussPoly) -> GaussPoly:
        """The monic greatest common divisor (Euclid over the field Q(i)).

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> i = GaussPoly.const(QI(0, 1))
        >>> ((t - i) * (t + 1)).gcd((t - i) * (t - 2))
        GaussPoly(t - I)
        """
        a, b = self, other
        while not b.is_zero():
            a, b = b, a.rem(b)
        return a.monic()

    def mulmod(self, other: GaussPoly, m: GaussPoly) -> GaussPoly:
        """``self * other`` modulo the monic ``m``."""
        return (self * other).rem(m)

    def invmod(self, m: GaussPoly) -> GaussPoly | None:
        """The inverse of ``self`` modulo ``m`` (nonzero, usually monic), or ``None`` if none exists.

        The extended Euclidean algorithm over Q(i), recursively: with ``f = self
        mod m``, an inverse ``u`` of ``m`` modulo ``f`` gives ``(1 - u m) / f``,
        an exact division.  Every division is by the smaller polynomial, which
        in :mod:`rpr3.algebra.shape` has the geometry's small coefficients, and
        nothing is made monic.

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> m = t * t + 1
        >>> (t + 1).invmod(m).mulmod(t + 1, m) == GaussPoly.const(1)
        True
        >>> (t - GaussPoly.const(QI(0, 1))).invmod(m) is None
        True
        """
        f = self.rem(m)
        if f.is_zero():
            return None if m.degree() > 0 else f
        if f.degree() == 0:
            a, b = f.coeff(0)
            norm = a * a + b * b
            return GaussPoly.const((a / norm, -b / norm))
        # Swap the roles (Euclid, one level): u m = 1 mod f gives v f = 1 mod m
        # with v = (1 - u m) / f, an exact division; deg v < deg m.
        u = m.rem(f).invmod(f)
        return None if u is None else (1 - u * m).divrem(f)[0]

    def divmod_many(self, numerators: list[GaussPoly], m: GaussPoly) -> list[GaussPoly] | None:
        """``[g / self mod m for g in numerators]``, or ``None`` if ``self`` is not a unit mod ``m``.

        Multiplication by ``self`` on ``Q(i)[t]/(m)``, a Q-vector space with
        basis ``t**k, i t**k`` (``k < n``), is a ``2n x 2n`` rational matrix;
        ``self`` is a unit exactly when that matrix is invertible, and one
        p-adic (Dixon) solve with several right-hand sides divides them all.
        With large coefficients this is faster than :meth:`invmod` and products,
        whose intermediate rationals grow.

        Examples
        --------
        >>> t = GaussPoly.gen()
        >>> m = t * t + 1
        >>> (t + 1).divmod_many([t, t - 1], m)
        [GaussPoly(t/2 + 1/2), GaussPoly(t)]
        """
        n = m.degree()
        column = self.rem(m)
        rows: list[list[fmpq | int]] = [[0] * (2 * n) for _ in range(2 * n)]
        for k in range(n):
            # column k: self * t**k; column n + k: i * self * t**k
            for j, (a, b) in enumerate(column.coeffs()):
                rows[j][k], rows[n + j][k] = a, b
                rows[j][n + k], rows[n + j][n + k] = -b, a
            if k + 1 < n:
                column = column.shift(1).rem(m)
        rhs: list[list[fmpq | int]] = [[0] * len(numerators) for _ in range(2 * n)]
        for c, g in enumerate(numerators):
            for j, (a, b) in enumerate(g.rem(m).coeffs()):
                rhs[j][c], rhs[n + j][c] = a, b
        try:
            # positional: python-flint's stub marks ``algorithm`` positional-only
            sol = fmpq_mat(rows).solve(fmpq_mat(rhs), "dixon")
        except ZeroDivisionError:
            return None
        return [GaussPoly(fmpq_poly(col[:n]), fmpq_poly(col[n:])) for col in sol.transpose().tolist()]

    # -- conversion --------------------------------------------------------
    def to_qq_i(self) -> list[Any]:
        """Coefficients as sympy ``QQ_I`` elements, lowest degree first."""
        return fmpq_pair_to_qq_i(self.coeffs())

    def as_expr(self, t: Any = None) -> Any:
        """The sympy expression in ``t`` (default the symbol ``t``); imports sympy."""
        import sympy

        t = sympy.Symbol("t") if t is None else t
        return sympy.Poly.from_list(list(reversed(self.to_qq_i())), t, domain=sympy.QQ_I).as_expr()

    def __repr__(self) -> str:
        return f"GaussPoly({self.as_expr()})"
