"""Certified roots of a self-inversive polynomial over Q(i): enclosures, exact multiplicities, the unit circle.

A self-inversive ``E`` (``E* = u E``) of degree ``n`` has a real Cayley
form: ``P(tau) = c (tau + i)**n E((tau - i) / (tau + i))`` has rational
coefficients (:func:`cayley_real_form`), and ``t = (tau - i) / (tau + i)``
maps the real line onto the unit circle minus ``t = 1``, whose roots are the
``m = n - deg P`` lost to the degree drop.  Three facts are then decided,
none by comparing a float with a tolerance:

* **Multiplicity**, exactly: FLINT's square-free factorisation of ``P`` over
  Z; a Moebius map keeps multiplicities.
* **Where each root is**: Arb isolates the roots of each square-free factor
  in disjoint balls to the working precision (``fmpz_poly.complex_roots``),
  and ``t`` follows in ball arithmetic; the precision doubles until the balls
  of ``t`` are pairwise disjoint.
* **On the unit circle or not**, by proof: ``t`` is on the circle exactly
  when ``tau`` is real, and Arb returns the real roots of a rational
  polynomial with an imaginary part of exactly zero (isolated on the real
  line), the others with balls off it.  :func:`circle_root_count` counts them
  without computing the roots of ``E`` (Sturm's theorem,
  :mod:`rpr3.certify.sturm`), as the counts of :mod:`rpr3.certify.counting` do.

Examples
--------
>>> from rpr3.algebra.gausspoly import GaussPoly
>>> t = GaussPoly.gen()
>>> roots = certified_roots(t * t * t - 1)
>>> [(r.multiplicity, r.on_circle) for r in roots]
[(1, True), (1, True), (1, True)]
>>> circle_root_count((t - 2) * (t - GaussPoly.const("1/2")) * (t + 1) * (t + 1))
1
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import cast

from flint import acb, acb_poly, arb, ctx, fmpq, fmpq_poly, nmod_poly

from ..algebra.cayley import cayley
from ..algebra.gausspoly import GaussPoly
from ..algebra.pair import GaussPair
from ..core.angles import normalize_degrees
from ..core.convert import fmpq_to_fraction, qi_to_acb
from ..errors import CertificationError, InputError, InvariantError
from .sturm import real_root_count, real_root_intervals

__all__ = [
    "START_PREC",
    "MAX_PREC",
    "CertifiedRoot",
    "certified_roots",
    "self_inversive_unit",
    "to_acb_poly",
    "midpoint",
    "CircleRoot",
    "cayley_real_form",
    "cayley_roots",
    "cayley_argument",
    "cayley_transform",
    "cayley_circle_count",
    "cayley_circle_roots",
    "circle_root_count",
    "round_ball",
]

#: First working precision in bits; it doubles on demand.
START_PREC = 64
#: The precision cap in bits; past it a question that should be decidable raises CertificationError.
MAX_PREC = 1 << 14

_TAU = fmpq_poly([0, 1])


def midpoint(z: acb) -> complex:
    """The midpoint of the ball ``z`` as a complex double (for display, never for a decision).

    Examples
    --------
    >>> midpoint(acb(arb(1) / 4, 2))
    (0.25+2j)
    """
    return complex(float(z.real.mid()), float(z.imag.mid()))


@dataclass(frozen=True)
class CircleRoot:
    """One distinct root ``z = cis(argument)`` of a self-inversive polynomial on the unit circle.

    Attributes
    ----------
    argument : float
        ``arg z`` in degrees, in ``(-180, 180]`` (display only).
    multiplicity : int
        Multiplicity of ``z`` as a root (exact).
    interval : tuple of Fraction, or None
        An isolating interval of the Cayley parameter ``tau``, ``z = (tau - i) / (tau + i)``
        (exact), or ``None`` for ``z = 1``.
    """

    argument: float
    multiplicity: int
    interval: tuple[Fraction, Fraction] | None


@dataclass(frozen=True)
class CertifiedRoot:
    """One distinct root of a polynomial, certified.

    Attributes
    ----------
    ball : flint.acb
        An enclosure that contains this root and no other root.
    multiplicity : int
        Exact multiplicity (from the square-free factorisation).
    on_circle : bool
        Proven ``|z| = 1`` (``True``) or ``|z| != 1`` (``False``).
    exact : tuple of fmpq, or None
        ``(re, im)`` of the root when it is known exactly (``t = 1``).
    """

    ball: acb
    multiplicity: int
    on_circle: bool
    exact: tuple[fmpq, fmpq] | None = None

    @property
    def value(self) -> complex:
        """The midpoint, as a complex double (display only)."""
        return midpoint(self.ball)


def self_inversive_unit(f: GaussPoly) -> tuple[fmpq, fmpq] | None:
    """``u`` (as ``(re, im)``) with ``f* = u f``, or ``None`` if ``f`` is not self-inversive.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> self_inversive_unit(t * t + 1), self_inversive_unit(t - 2)
    ((1, 0), None)
    """
    n = f.degree()
    if n < 0:
        return None
    star = f.conjugate_reciprocal()
    a, b = f.coeff(n)
    c, d = star.coeff(n)
    norm = a * a + b * b
    u = ((c * a + d * b) / norm, (d * a - c * b) / norm)
    return u if f.scale(*u) == star else None


def _sqrt_minus_one(p: int) -> int:
    """A square root of -1 modulo the prime ``p = 1 mod 4`` (Euler's criterion on small bases)."""
    for a in range(2, 200):
        r = pow(a, (p - 1) // 4, p)
        if r * r % p == p - 1:
            return r
    raise InvariantError("no square root of -1 found")


_P = 9223372036854775337  # the largest prime below 2**63 that is 1 mod 4 (fits a machine word)
_I_MOD_P = _sqrt_minus_one(_P)


def _mod_p(f: GaussPoly) -> nmod_poly | None:
    """``f`` in ``F_p[t]`` with ``i -> r``, ``r**2 = -1 mod p``; ``None`` if a denominator or the degree is lost."""
    coeffs = []
    for a, b in f.coeffs():
        da, db = int(a.q), int(b.q)
        if da % _P == 0 or db % _P == 0:
            return None
        coeffs.append((int(a.p) * pow(da, -1, _P) + _I_MOD_P * int(b.p) * pow(db, -1, _P)) % _P)
    fp = nmod_poly(coeffs, _P)
    return fp if fp.degree() == f.degree() else None


def are_coprime_mod_p(f: GaussPoly, g: GaussPoly) -> bool:
    """A proof that ``f`` and ``g`` have no common root, when it answers ``True``.

    ``f`` and ``g`` are mapped to ``F_p[t]`` with ``i -> r``, ``r**2 = -1
    mod p``; with both degrees kept, ``gcd(f_p, g_p) = 1`` makes ``Res(f,
    g)`` prime to the prime above ``p``, hence nonzero.  ``False`` proves
    nothing; the caller then takes the gcd over Q(i).

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> are_coprime_mod_p(t * t + 1, t - 1), are_coprime_mod_p(t * t + 1, t * t - 2 * t + 5)
    (True, True)
    >>> are_coprime_mod_p((t - 1) * (t + 2), t - 1)
    False
    """
    fp, gp = _mod_p(f), _mod_p(g)
    return fp is not None and gp is not None and fp.gcd(gp).degree() == 0


def to_acb_poly(f: GaussPoly) -> acb_poly:
    """``f`` with every coefficient as a ball containing it, at the current ``flint.ctx.prec``.

    Examples
    --------
    >>> to_acb_poly(GaussPoly.gen() * 2 + 1).degree()
    1
    """
    return acb_poly([qi_to_acb(c) for c in f.coeffs()])


def cayley_roots(P: fmpq_poly) -> list[tuple[acb, int]]:
    """``(root, multiplicity)`` of the rational ``P`` at ``ctx.prec``; real roots have imaginary part exactly 0.

    Arb isolates the roots (``fmpz_poly.complex_roots``) and returns the real
    ones with an imaginary part of exactly zero: realness is proven.

    Examples
    --------
    >>> [(float(tau.real.mid()), k, tau.imag.is_zero()) for tau, k in cayley_roots(fmpq_poly([-1, 0, 1]) ** 2)]
    [(-1.0, 2, True), (1.0, 2, True)]
    """
    if P.degree() <= 0:
        return []
    # python-flint's stub says ``list[acb]``; fmpz_poly.complex_roots returns (root, multiplicity) pairs.
    return cast("list[tuple[acb, int]]", P.numer().complex_roots())


def cayley_argument(tau: float) -> float:
    """``arg((tau - i) / (tau + i)) = -2 atan2(1, tau)`` in degrees, in ``(-180, 180]`` (for display only).

    Examples
    --------
    >>> cayley_argument(0.0), cayley_argument(1.0)
    (180.0, -90.0)
    """
    return normalize_degrees(-2 * math.degrees(math.atan2(1.0, tau)))


def _disjoint(balls: list[acb]) -> bool:
    return not any(z.overlaps(w) for i, z in enumerate(balls) for w in balls[i + 1 :])


def certified_roots(f: GaussPoly, *, prec: int = START_PREC) -> list[CertifiedRoot]:
    """All distinct roots of the self-inversive ``f`` in disjoint balls, exact multiplicities, circle by proof.

    The roots come from the Cayley form ``P`` of :func:`cayley_real_form`,
    a polynomial over Q: FLINT factors it square-free over Z (exact
    multiplicities) and Arb isolates the roots of each factor to ``prec``
    bits (``fmpz_poly.complex_roots``), returning the real ones with an
    imaginary part of exactly zero.  Each root ``tau`` maps back to ``t =
    (tau - i) / (tau + i)`` in ball arithmetic, and ``t`` is on the unit
    circle exactly when ``tau`` is real; the ``m`` roots lost to the degree
    drop are ``t = 1``.  The precision doubles until the balls of ``t`` are
    pairwise disjoint.

    Parameters
    ----------
    f : GaussPoly
        Nonzero and self-inversive (``f* = u f``) over Q(i).
    prec : int
        Starting precision in bits (doubles until everything is decided).

    Raises
    ------
    InputError
        If ``f`` is zero or not self-inversive.
    CertificationError
        If the precision cap :data:`MAX_PREC` is reached first.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> f = (t - 1) * (t - 1) * (t - 2) * (t - GaussPoly.const("1/2"))
    >>> [(round(r.value.real, 6), r.multiplicity, r.on_circle) for r in certified_roots(f)]
    [(1.0, 2, True), (0.5, 1, False), (2.0, 1, False)]
    >>> [(r.multiplicity, r.on_circle) for r in certified_roots(t * t * t - 1)]
    [(1, True), (1, True), (1, True)]
    """
    if f.is_zero():
        raise InputError("the zero polynomial has no isolated roots")
    P, m = cayley_real_form(f)
    saved = ctx.prec
    try:
        p = prec
        while p <= MAX_PREC:
            ctx.prec = p
            i = acb(0, 1)
            roots = [CertifiedRoot(acb(1), m, True, (fmpq(1), fmpq(0)))] if m else []
            roots += [CertifiedRoot((tau - i) / (tau + i), k, tau.imag.is_zero()) for tau, k in cayley_roots(P)]
            if _disjoint([r.ball for r in roots]):
                return roots
            p *= 2
        raise CertificationError(f"roots not isolated below {MAX_PREC} bits of precision")
    finally:
        ctx.prec = saved


def cayley_real_form(f: GaussPoly) -> tuple[fmpq_poly, int]:
    """``(P, m)``: a rational ``P(tau)`` whose real roots are the circle roots of ``f`` other than 1.

    ``P`` is ``c (tau + i)**n f((tau - i)/(tau + i))`` with ``c = 1 + u`` (or
    ``i`` when ``u = -1``), real for self-inversive ``f``; a real root of
    ``P`` of multiplicity ``k`` is a circle root of ``f`` of multiplicity
    ``k``, and ``m = n - deg P`` is the multiplicity of ``z = 1``.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> cayley_real_form((t - 1) * (t - 1) * (t + 1))
    ((-16)*x, 2)
    """
    u = self_inversive_unit(f)
    if u is None:
        raise InputError("the polynomial is not self-inversive")
    n = f.degree()
    re, im = cayley_transform(f, n, (fmpq(0), fmpq(1)) if u == (fmpq(-1), fmpq(0)) else (1 + u[0], u[1]))
    if not im.is_zero():  # cannot happen for self-inversive f; never round it away
        raise InvariantError("the Cayley transform is not real")
    return re, n - re.degree()


def cayley_transform(f: GaussPoly, n: int, c: tuple[fmpq, fmpq] = (fmpq(1), fmpq(0))) -> tuple[fmpq_poly, fmpq_poly]:
    """Real and imaginary parts of ``c (tau + i)**n f((tau - i) / (tau + i))``, for ``deg f <= n``.

    Linear in ``f``; ``c`` is given as ``(re, im)``.  The transforms of the
    monomials come from :func:`rpr3.algebra.cayley.cayley` over ``fmpq_poly``,
    once per degree.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> cayley_transform(t + 1, 1)
    (2*x, 0)
    >>> cayley_transform(t + 1, 2)
    (2*x^2, 2*x)
    """
    ca, cb = c
    re, im = fmpq_poly(0), fmpq_poly(0)
    for (a, b), term in zip(f.coeffs(), _cayley_basis(n)):
        # c * f has coefficients (ca + i cb)(a_k + i b_k) = x + i y
        x, y = ca * a - cb * b, ca * b + cb * a
        re += term.re * x - term.im * y
        im += term.re * y + term.im * x
    return re, im


@lru_cache(maxsize=16)
def _cayley_basis(n: int) -> tuple[GaussPair, ...]:
    """The transforms of ``t**k``, ``k = 0..n``, at degree ``n``: :func:`cayley_transform` is linear."""
    return tuple(cayley([GaussPair(0)] * k + [GaussPair(1)], _TAU, n) for k in range(n + 1))


def cayley_circle_count(P: fmpq_poly, n: int) -> int:
    """Distinct unit-circle roots of ``f`` from its Cayley form ``P`` at degree ``n`` (:func:`cayley_transform`).

    The real roots of ``P`` (counted exactly by :func:`~rpr3.certify.sturm.real_root_count`), and
    ``t = 1`` when ``deg P < n``.  ``P`` must be real and nonzero.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> P, _ = cayley_transform((t - 1) * (t - 1) * (t + 1), 3)   # f* = f: P is real
    >>> P, cayley_circle_count(P, 3)
    ((-8)*x, 2)
    """
    return int(P.degree() < n) + real_root_count(P)


def cayley_circle_roots(P: fmpq_poly, m: int) -> list[CircleRoot]:
    """The distinct circle roots of ``f`` from its rational Cayley form ``P`` (:func:`cayley_real_form`), by argument.

    The real roots of ``P`` with their exact multiplicities, isolated by Sturm
    sequences in rational arithmetic (:func:`~rpr3.certify.sturm.real_root_intervals`:
    arb's complex isolation of :mod:`rpr3.certify.isolate` slows down by orders of magnitude on
    the Cayley forms of designs whose lengths span hundreds of orders), and
    ``t = 1`` with multiplicity ``m``, the degree lost to the Cayley form.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> P, m = cayley_real_form((t - 1) * (t - 1) * (t * t + 1))
    >>> [(r.argument, r.multiplicity) for r in cayley_circle_roots(P, m)]
    [(-90.0, 1), (0.0, 2), (90.0, 1)]
    """
    roots = [CircleRoot(0.0, m, None)] if m else []
    for lo, hi, k in real_root_intervals(P):
        bounds = (fmpq_to_fraction(lo), fmpq_to_fraction(hi))
        roots.append(CircleRoot(cayley_argument(float((bounds[0] + bounds[1]) / 2)), k, bounds))
    return sorted(roots, key=lambda r: r.argument)


def circle_root_count(f: GaussPoly) -> int:
    """The number of distinct roots of the self-inversive ``f`` on the unit circle, exactly.

    The real roots of the Cayley form are counted by Sturm's theorem in exact
    rational arithmetic, so the count rests on no tolerance.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> circle_root_count(GaussPoly.from_coeffs([(fmpq(1), 0), (fmpq(-213, 50), 0),
    ...                   (fmpq(165857, 25600), 0), (fmpq(-213, 50), 0), (fmpq(1), 0)]))
    2
    """
    P, m = cayley_real_form(f)
    return cayley_circle_count(P, P.degree() + m)


def round_ball(x: arb) -> float | None:
    """The double nearest to every point of ``x``, if there is one; else ``None``.

    A double ``c`` is returned only when the whole ball lies strictly inside
    ``c``'s rounding interval (half the smaller neighbouring gap on each
    side), checked in exact ball arithmetic: then ``c`` is the correctly
    rounded value of whatever exact number the ball contains.

    Examples
    --------
    >>> ctx.prec = 128
    >>> round_ball(arb(1) / 3) == 1 / 3, round_ball(arb("0.5 +/- 0.25"))
    (True, None)
    >>> ctx.prec = 53
    """
    if not x.is_finite():
        return None
    m = float(x.mid())
    for c in (m, math.nextafter(m, math.inf), math.nextafter(m, -math.inf)):
        half = arb(min(math.ulp(c), math.ulp(math.nextafter(abs(c), 0.0)) or math.ulp(0.0))) / 2
        if (x - c).abs_upper() < half:
            return c + 0.0
    return None
