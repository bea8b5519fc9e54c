"""The singular locus in joint space: the discriminant of the eliminant.

A real posture is singular when two roots of the eliminant ``S(t)`` of
:mod:`rpr3.algebra.sextic` meet on the unit circle.  We work with its real
Cayley form (as in :mod:`rpr3.certify.circle`),

    R(tau) = (tau + i)**6 S((tau - i) / (tau + i)),

real because ``S* = S``; its real roots are the circle roots of ``S`` other
than ``t = 1``.  Both ``S`` and ``R`` are quadratic in the squared legs
``u = (u_a, u_b, u_c) = (s_a**2, s_b**2, s_c**2)``, and ``disc_tau(R)`` is a
constant multiple of ``disc_t(S)`` (a Moebius change of variable multiplies
the discriminant of a degree-``n`` polynomial by a constant when the degree is
kept formally ``n``), so it is a polynomial over Q in ``u`` alone.  It is
computed and factored over Q with python-flint multivariate polynomials,
then cleaned of spurious factors:

* **Leg-free factors of** ``R``.  For a platform similar to the base (the
  paper's geometry) ``R`` splits off a quadratic in ``tau`` whose
  coefficients do not depend on the legs: its roots are not postures (the
  reduced basis has a quartic eliminant there), so it is divided out before
  the discriminant is taken (:func:`cayley_form`).
* **Even multiplicities.**  At a generic real point of a factor that divides
  the discriminant once, ``R`` has exactly one double root, and since ``R``
  is real that root is real: two real postures meet.  A factor of even
  multiplicity is where two double roots appear together, for real legs a
  complex-conjugate pair (an inverse pair ``z, 1/conj(z)`` of ``S`` meeting
  another off the circle) -- the real count does not change there -- so it
  is dropped.  The tests cross both kinds of curve and check the exact count
  with :func:`rpr3.certify.counting.exact_count`.
* **Constants and powers of the u's** (monomial content) are dropped.

The result is :func:`singular_polynomial`; :func:`singular_curve` fixes
``s_a`` and gives the plane curve in ``(u_b, u_c)`` with certified samples
for drawing.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

from flint import fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly

from ..algebra.cayley import cayley
from ..algebra.pair import GaussPair
from ..algebra.sextic import LEG_MONOMIALS, sextic_pieces
from ..certify.isolate import real_roots
from ..core.convert import fraction_to_fmpq
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry
from ..core.numbers import positive_rational
from ..errors import CertificationError

__all__ = [
    "CTX",
    "LEG_CTX",
    "PLANE_CTX",
    "cayley_form",
    "singular_polynomial",
    "SingularCurve",
    "singular_curve",
]

#: Polynomials in ``(tau, u_a, u_b, u_c)``.
CTX = fmpq_mpoly_ctx.get(("tau", "ua", "ub", "uc"), "lex")
#: Polynomials in the squared legs ``(u_a, u_b, u_c)``.
LEG_CTX = fmpq_mpoly_ctx.get(("ua", "ub", "uc"), "lex")
#: Polynomials in ``(u_b, u_c)`` (a fixed ``s_a``).
PLANE_CTX = fmpq_mpoly_ctx.get(("ub", "uc"), "lex")


def _primitive(f: fmpq_mpoly) -> fmpq_mpoly:
    """``f`` divided by its leading coefficient's sign and its rational content."""
    content = f.factor()[0]
    return f / content


@lru_cache(maxsize=16)
def cayley_form(geometry: Geometry) -> fmpq_mpoly:
    """``R(tau; u_a, u_b, u_c)`` over Q, leg-free factors removed, primitive.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> from rpr3.core.designs import SIX_MODE_GEOMETRY
    >>> cayley_form(PAPER_GEOMETRY).degrees(), cayley_form(SIX_MODE_GEOMETRY).degrees()
    ((4, 2, 2, 2), (6, 2, 2, 2))
    """
    tau, *u = CTX.gens()
    monomials = [u[0] ** i * u[1] ** j * u[2] ** k for i, j, k in LEG_MONOMIALS]
    coeffs = [GaussPair(CTX.constant(0), CTX.constant(0)) for _ in range(7)]  # S = sum_k coeffs[k] t**k
    for mono, piece in zip(monomials, sextic_pieces(geometry)):
        for k, (a, b) in enumerate(piece.coeffs()):
            coeffs[k] = coeffs[k] + GaussPair(mono * a, mono * b)
    R = cayley(coeffs, tau, 6)
    if not R.im.is_zero():  # cannot happen: S* = S exactly (rpr3.algebra.sextic)
        raise CertificationError("the Cayley form of S is not real")
    out = CTX.constant(1)
    for factor, mult in R.re.factor()[1]:
        if any(factor.degrees()[1:]):
            out *= factor**mult
    return _primitive(out)


@lru_cache(maxsize=16)
def singular_polynomial(geometry: Geometry) -> fmpq_mpoly:
    """The singular locus ``Delta(u_a, u_b, u_c) = 0`` of a geometry, exact and cleaned.

    The product of the factors of ``disc_tau(R)`` of odd multiplicity that
    involve the legs (see the module docstring), primitive over Z.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> sorted(str(f) for f, _ in singular_polynomial(PAPER_GEOMETRY).factor()[1])  # doctest: +NORMALIZE_WHITESPACE
    ['25*ua^2 - 32*ua*ub - 18*ua*uc + 16*ub^2 - 2592*ub + 9*uc^2 - 2592*uc + 291600',
     '25*ua^2 - 32*ua*ub - 18*ua*uc + 16*ub^2 - 288*ub + 9*uc^2 - 288*uc + 3600']
    """
    disc = cayley_form(geometry).discriminant("tau")
    out = LEG_CTX.constant(1)
    for factor, mult in disc.factor()[1]:
        if mult % 2 == 1 and factor.total_degree() > 0 and len(factor.monoms()) > 1:
            out *= LEG_CTX.from_dict({m[1:]: c for m, c in zip(factor.monoms(), factor.coeffs())})
    return _primitive(out)


@dataclass(frozen=True)
class SingularCurve:
    """The singular curve at a fixed first leg, in the squared legs ``(u_b, u_c)``.

    Attributes
    ----------
    sa : flint.fmpq
    polynomial : flint.fmpq_mpoly
        ``Delta(s_a**2, u_b, u_c)`` in :data:`~rpr3.singular.curve.PLANE_CTX`.
    """

    sa: fmpq
    polynomial: fmpq_mpoly

    @property
    def degree(self) -> int:
        """Total degree in ``(u_b, u_c)`` (in the legs ``(s_b, s_c)`` it is twice that)."""
        return self.polynomial.total_degree()

    def crossings(self, sb: object) -> list[float]:
        """The legs ``s_c > 0`` where the curve meets the line ``s_b = sb``, from certified balls.

        Examples
        --------
        >>> from rpr3.core.geometry import PAPER_GEOMETRY
        >>> [round(x, 6) for x in singular_curve(2, geometry=PAPER_GEOMETRY).crossings(4)]
        [2.123221, 5.957511]
        """
        return [float((lo + hi) / 2) ** 0.5 for lo, hi in real_roots(self.line(sb), positive=True)]

    def line(self, sb: object) -> fmpq_poly:
        """``Delta`` on the vertical line ``s_b = sb``, a polynomial in ``u_c = s_c**2`` (exact).

        A root of multiplicity two or more is a point where branches of the curve
        meet the line together (a node on it) or touch it.

        Examples
        --------
        >>> from rpr3.core.designs import SIX_MODE_GEOMETRY
        >>> [m for f, m in singular_curve(15, geometry=SIX_MODE_GEOMETRY).line(14).factor()[1] if f.degree() == 1]
        [2]
        """
        ub = fraction_to_fmpq(positive_rational(sb, "s_b")) ** 2
        line = self.polynomial.subs({"ub": ub})
        coeffs = [fmpq(0)] * (line.degrees()[1] + 1)
        for (_, k), c in zip(line.monoms(), line.coeffs()):
            coeffs[k] = c
        return fmpq_poly(coeffs)

    def circle_crossings(self, centre: tuple[Fraction, Fraction], radius: Fraction) -> list[tuple[fmpq, fmpq]]:
        """Where the curve meets the circle of legs ``centre + radius ((1 - t**2), 2 t) / (1 + t**2)``.

        Isolating rational intervals of the parameters ``t`` (exact; the point
        ``t = oo``, the circle's leftmost point, is not a parameter).  Between two
        consecutive crossings no leg triple of the circle is on the curve.

        Examples
        --------
        >>> from fractions import Fraction
        >>> from rpr3.core.geometry import PAPER_GEOMETRY
        >>> len(singular_curve(2, geometry=PAPER_GEOMETRY).circle_crossings((Fraction(4), Fraction(4)), Fraction(2)))
        2
        """
        b0, c0, r = (fraction_to_fmpq(Fraction(v)) for v in (*centre, radius))
        t = fmpq_poly([0, 1])
        d = 1 + t * t
        sb, sc = b0 * d + r * (1 - t * t), c0 * d + r * 2 * t  # the legs times (1 + t**2)
        ub, uc = sb * sb, sc * sc  # the squared legs times (1 + t**2)**2
        n = self.degree
        total = fmpq_poly([0])
        for (i, j), c in zip(self.polynomial.monoms(), self.polynomial.coeffs()):
            total += c * ub ** int(i) * uc ** int(j) * d ** (2 * (n - int(i) - int(j)))
        return real_roots(total)

    def crossings_at_sc(self, sc: object) -> list[float]:
        """The legs ``s_b > 0`` where the curve meets the line ``s_c = sc`` (certified, as :meth:`crossings`).

        Examples
        --------
        >>> from rpr3.core.geometry import PAPER_GEOMETRY
        >>> len(singular_curve(2, geometry=PAPER_GEOMETRY).crossings_at_sc(4))
        2
        """
        uc = fraction_to_fmpq(positive_rational(sc, "s_c")) ** 2
        line = self.polynomial.subs({"uc": uc})
        coeffs = [fmpq(0)] * (line.degrees()[0] + 1)
        for (k, _), c in zip(line.monoms(), line.coeffs()):
            coeffs[k] = c
        return [float((lo + hi) / 2) ** 0.5 for lo, hi in real_roots(fmpq_poly(coeffs), positive=True)]

    def samples(self, sb_values: Iterable[object]) -> list[tuple[float, float]]:
        """``(s_b, s_c)`` points of the curve on the vertical lines ``s_b in sb_values`` (for drawing)."""
        return [(float(fraction_to_fmpq(positive_rational(b))), c) for b in sb_values for c in self.crossings(b)]


def singular_curve(sa: object, *, geometry: object = PAPER_GEOMETRY) -> SingularCurve:
    """The curve ``Delta(s_a**2, u_b, u_c) = 0`` of the plane of the two other legs.

    Examples
    --------
    >>> from rpr3.core.designs import SIX_MODE_GEOMETRY
    >>> curve = singular_curve(15, geometry=SIX_MODE_GEOMETRY)
    >>> curve.degree
    12
    """
    a = fraction_to_fmpq(positive_rational(sa, "s_a"))
    f = singular_polynomial(as_geometry(geometry)).subs({"ua": a * a})
    poly = PLANE_CTX.from_dict({m[1:]: c for m, c in zip(f.monoms(), f.coeffs())})
    return SingularCurve(a, poly)
