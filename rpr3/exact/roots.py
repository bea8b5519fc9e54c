"""Certified roots of a polynomial over Q(i): enclosures, exact multiplicities, the unit circle.

Three facts are decided here, none by comparing a float with a tolerance:

* **Multiplicity**, exactly: Yun's square-free factorisation over Q(i)
  (:meth:`~rpr3.exact.gausspoly.GaussPoly.squarefree_factors`) splits ``E``
  into coprime square-free factors ``F_k``; a root of ``F_k`` has multiplicity
  ``k``.
* **Where each root is**: python-flint's ``acb_poly.roots`` isolates the
  roots of each ``F_k`` in disjoint complex balls, from coefficient balls that
  contain the exact Gaussian rationals (Arb's inclusion principle makes the
  enclosures valid for the exact polynomial).  The working precision doubles
  until every ball is isolated and the balls of all factors are pairwise
  disjoint.
* **On the unit circle or not**, by proof: the roots of a self-inversive ``E``
  (``E* = u E``) are permuted, with their multiplicities, by inversion in the
  circle ``sigma(z) = 1/conj(z)``.  With all roots in disjoint balls ``B_j``,
  a root is fixed by ``sigma`` (on the circle) when ``sigma(B_j)`` meets no
  ball but ``B_j``, and is not when ``sigma(B_j)`` misses ``B_j``.  The
  number of circle roots is cross-checked against the Cayley-map count of
  :func:`circle_root_count`, an independent certificate (real roots of a
  rational polynomial, certified real by Arb).

Examples
--------
>>> from rpr3.exact.gausspoly import GaussPoly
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

from ..core.convert import qi_to_acb
from ..errors import CertificationError
from .gausspoly import GaussPoly

__all__ = [
    "START_PREC",
    "MAX_PREC",
    "CertifiedRoot",
    "certified_roots",
    "self_inversive_unit",
    "is_squarefree_mod_p",
    "to_acb_poly",
    "midpoint",
    "cayley_real_form",
    "circle_root_count",
    "arb_to_fraction_bounds",
    "round_ball",
]

#: First working precision in bits; it doubles on demand.
START_PREC = 64
#: The precision cap in bits; past it a question that should be decidable raises CertificationError.
MAX_PREC = 1 << 14


def midpoint(z: acb) -> complex:
    """The midpoint of the ball ``z`` as a complex double (for display, never for a decision).

    Examples
    --------
    >>> midpoint(acb(arb(1) / 4, 2))
    (0.25+2j)
    """
    return complex(float(z.real.mid()), float(z.imag.mid()))


@dataclass(frozen=True)
class CertifiedRoot:
    """One distinct root of a polynomial, certified.

    Attributes
    ----------
    ball : flint.acb
        An enclosure that contains this root and no other root.
    multiplicity : int
        Exact multiplicity (from the square-free factorisation).
    on_circle : bool or None
        Proven ``|z| = 1`` (``True``) or ``|z| != 1`` (``False``); ``None``
        when the polynomial is not self-inversive and nothing was asked.
    factor : int
        Index of the square-free factor the root belongs to.
    exact : tuple of fmpq, or None
        ``(re, im)`` of the root when it is a Gaussian rational (a linear factor).
    """

    ball: acb
    multiplicity: int
    on_circle: bool | None
    factor: int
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
    raise ArithmeticError("no square root of -1 found")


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


def is_squarefree_mod_p(f: GaussPoly) -> bool:
    """A proof that ``f`` is square-free over Q(i), when it answers ``True``.

    ``f`` is mapped to ``F_p[t]`` with ``i -> r``, ``r**2 = -1 mod p``.  If
    the degree is kept and ``gcd(f_p, f_p') = 1`` then ``Res(f, f')`` is not
    divisible by the prime above ``p``, so it is nonzero and ``f`` is
    square-free.  ``False`` proves nothing (an unlucky prime or a multiple
    root); the caller then factors over Q(i).

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> is_squarefree_mod_p(t * t + 1), is_squarefree_mod_p((t - 1) * (t - 1))
    (True, False)
    """
    fp = _mod_p(f)
    return fp is not None and fp.gcd(fp.derivative()).degree() == 0


def are_coprime_mod_p(f: GaussPoly, g: GaussPoly) -> bool:
    """A proof that ``f`` and ``g`` have no common root, when it answers ``True``.

    As :func:`is_squarefree_mod_p`: with both degrees kept modulo ``p``,
    ``gcd(f_p, g_p) = 1`` makes ``Res(f, g)`` nonzero.  ``False`` proves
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


def _isolate(factors: list[tuple[GaussPoly, int]]) -> list[tuple[acb, int, int, tuple[fmpq, fmpq] | None]]:
    """Root balls of every factor at the current ``ctx.prec``, or raise ValueError."""
    out: list[tuple[acb, int, int, tuple[fmpq, fmpq] | None]] = []
    for index, (F, k) in enumerate(factors):
        if F.degree() == 1:
            # A monic linear factor's root is the Gaussian rational -c0, known exactly.
            a0, b0 = F.coeff(0)
            out.append((acb(arb(-a0), arb(-b0)), k, index, (-a0, -b0)))
            continue
        poly = to_acb_poly(F)
        try:
            # Arb's own refinement, in C, when it reaches the tolerance at this precision ...
            refined = poly.roots(tol=arb(2) ** (16 - ctx.prec), maxprec=ctx.prec)
        except ValueError:
            # ... else isolation (maxprec lets Arb iterate longer on hard clusters) and Krawczyk.
            slope = poly.derivative()
            refined = [_newton(poly, slope, z) for z in poly.roots(maxprec=8 * ctx.prec)]
        out.extend((z, k, index, None) for z in refined)
    for i, (z, *_) in enumerate(out):
        for w, *_ in out[i + 1 :]:
            if z.overlaps(w):
                raise ValueError("root balls of different factors overlap")
    return out


def _newton(f: acb_poly, df: acb_poly, ball: acb) -> acb:
    """Shrink an isolating ``ball`` of a simple root to about the working precision, with proof.

    Plain Newton steps on the midpoint give an approximation ``m``; a small
    box ``B`` around it is then checked with the Krawczyk operator
    ``K = m - f(m)/c + (1 - f'(B)/c)(B - m)``, ``c = f'(m)``: if ``K`` lies
    in the interior of ``B``, then ``B`` holds exactly one root (Krawczyk's
    theorem; ``f(z) - f(m)`` is ``(z - m)`` times the mean of ``f'`` on the
    segment, which lies in the convex box ``f'(B)``).  As ``B`` sits inside
    the isolating ``ball``, that root is ours, and ``K`` encloses it.  If the
    check fails the isolating ball is returned unchanged (still correct).
    """
    m = ball.mid()
    for _ in range(2 * ctx.prec):
        slope = df(m)
        if slope.contains(0):
            return ball
        nxt = (m - f(m) / slope).mid()
        if not ball.contains(nxt):
            return ball
        done = (nxt - m).abs_upper() <= arb(2) ** (8 - ctx.prec) * (1 + m.abs_upper())
        m = nxt
        if done:
            break
    c = df(m)
    radius = 4 * (f(m) / c).abs_upper() + arb(2) ** (4 - ctx.prec) * (1 + m.abs_upper())
    for _ in range(8):
        box = m + acb(arb(0, radius), arb(0, radius))
        if not ball.contains(box):
            return ball
        k = m - f(m) / c + (1 - df(box) / c) * (box - m)
        if box.contains_interior(k):
            return k
        radius *= 4
    return ball


def _circle_flags(balls: list[acb]) -> list[bool] | None:
    """The sigma-test above for every ball, or ``None`` if some ball is undecided."""
    flags = []
    for j, z in enumerate(balls):
        if z.contains(0):
            return None
        image = 1 / z.conjugate()
        hits = [k for k, w in enumerate(balls) if image.overlaps(w)]
        if hits == [j]:
            flags.append(True)
        elif j not in hits:
            flags.append(False)
        else:
            return None
    return flags


def certified_roots(f: GaussPoly, *, circle: bool = True, prec: int = START_PREC) -> list[CertifiedRoot]:
    """All distinct roots of ``f`` in disjoint balls, with exact multiplicities.

    Parameters
    ----------
    f : GaussPoly
        Nonzero, over Q(i).
    circle : bool
        Also decide, by proof, which roots lie on the unit circle; ``f`` must
        then be self-inversive (``f* = u f``).
    prec : int
        Starting precision in bits (doubles until everything is decided).

    Raises
    ------
    CertificationError
        If the precision cap :data:`MAX_PREC` is reached first, or if the
        circle count disagrees with :func:`circle_root_count` (never seen; it
        would be a bug, reported rather than hidden).

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> f = (t - 1) * (t - 1) * (t - 2) * (t - GaussPoly.const("1/2"))
    >>> [(round(r.value.real, 6), r.multiplicity, r.on_circle) for r in certified_roots(f)]
    [(0.5, 1, False), (2.0, 1, False), (1.0, 2, True)]
    """
    if f.is_zero():
        raise ValueError("the zero polynomial has no isolated roots")
    factors = [(f.monic(), 1)] if is_squarefree_mod_p(f) else f.squarefree_factors()
    if circle and self_inversive_unit(f) is None:
        raise ValueError("the circle test needs a self-inversive polynomial")
    expected = circle_root_count(f) if circle else None
    saved = ctx.prec
    try:
        p = prec
        while p <= MAX_PREC:
            ctx.prec = p
            try:
                isolated = _isolate(factors)
            except ValueError:
                p *= 2
                continue
            balls = [z for z, *_ in isolated]
            flags: list[bool | None] = [None] * len(balls)
            if circle:
                proven = _circle_flags(balls)
                if proven is None:
                    p *= 2
                    continue
                if sum(proven) != expected:
                    raise CertificationError(
                        f"{sum(proven)} roots proven on the unit circle, but the Cayley count is {expected}"
                    )
                flags = list(proven)
            return [CertifiedRoot(z, k, flag, index, exact) for (z, k, index, exact), flag in zip(isolated, flags)]
        raise CertificationError(f"roots not isolated below {MAX_PREC} bits of precision")
    finally:
        ctx.prec = saved


@lru_cache(maxsize=16)
def _cayley_basis(n: int) -> tuple[tuple[fmpq_poly, fmpq_poly], ...]:
    """Real and imaginary parts of ``(tau - i)**k (tau + i)**(n - k)``, ``k = 0..n``."""
    i = GaussPoly.const((fmpq(0), fmpq(1)))
    tau = GaussPoly.gen()
    minus, plus = [GaussPoly.const(1)], [GaussPoly.const(1)]
    for _ in range(n):
        minus.append(minus[-1] * (tau - i))
        plus.append(plus[-1] * (tau + i))
    return tuple((q.re, q.im) for q in (minus[k] * plus[n - k] for k in range(n + 1)))


def cayley_real_form(f: GaussPoly) -> tuple[fmpq_poly, int]:
    """``(P, m)``: a rational ``P(tau)`` whose real roots are the circle roots of ``f`` other than 1.

    ``P`` is ``c (tau + i)**n f((tau - i)/(tau + i))`` with ``c = 1 + u`` (or
    ``i`` when ``u = -1``), real for self-inversive ``f``; a real root of
    ``P`` of multiplicity ``k`` is a circle root of ``f`` of multiplicity
    ``k``, and ``m = n - deg P`` is the multiplicity of ``z = 1``.  (The same
    construction as :func:`rpr3.exact.circle.cayley_real_form`, on
    python-flint instead of sympy.)

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> cayley_real_form((t - 1) * (t - 1) * (t + 1))
    ((-16)*x, 2)
    """
    u = self_inversive_unit(f)
    if u is None:
        raise ValueError("the polynomial is not self-inversive")
    n = f.degree()
    # c * f = (ca + i cb) f has coefficients (ca + i cb)(a_k + i b_k); only the real part of P is kept,
    # its imaginary part vanishing identically is checked below.
    ca, cb = (fmpq(0), fmpq(1)) if u == (fmpq(-1), fmpq(0)) else (1 + u[0], u[1])
    re, im = fmpq_poly(0), fmpq_poly(0)
    for (a, b), (R, J) in zip(f.coeffs(), _cayley_basis(n)):
        x, y = ca * a - cb * b, ca * b + cb * a
        re += R * x - J * y
        im += R * y + J * x
    if not im.is_zero():  # cannot happen for self-inversive f; never round it away
        raise ArithmeticError("the Cayley transform is not real")
    return re, n - re.degree()


def circle_root_count(f: GaussPoly) -> int:
    """The number of distinct roots of the self-inversive ``f`` on the unit circle, exactly.

    The real roots of the Cayley form are certified real by Arb
    (``fmpz_poly.complex_roots`` returns them with an exactly zero imaginary
    part), so the count rests on no tolerance.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> circle_root_count(GaussPoly.from_coeffs([(fmpq(1), 0), (fmpq(-213, 50), 0),
    ...                   (fmpq(165857, 25600), 0), (fmpq(-213, 50), 0), (fmpq(1), 0)]))
    2
    """
    P, m = cayley_real_form(f)
    count = int(m > 0)
    if P.degree() > 0:
        # python-flint's stub says ``list[acb]``; fmpz_poly.complex_roots returns
        # (root, multiplicity) pairs.
        roots = cast("list[tuple[acb, int]]", P.numer().complex_roots())
        count += sum(1 for z, _ in roots if z.imag.is_zero())
    return count


def arb_to_fraction_bounds(x: arb) -> tuple[Fraction, Fraction]:
    """The exact endpoints of the ball ``x`` as fractions."""
    lo_man, lo_exp = x.lower().man_exp()
    hi_man, hi_exp = x.upper().man_exp()
    return _dyadic(int(lo_man), int(lo_exp)), _dyadic(int(hi_man), int(hi_exp))


def _dyadic(man: int, exp: int) -> Fraction:
    return Fraction(man * 2**exp) if exp >= 0 else Fraction(man, 2**-exp)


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
