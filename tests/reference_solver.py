"""Independent exact reference solver for the planar 3-RPR forward position problem.

This module is used only by the tests.  It deliberately shares no code with the
``rpr3`` solving routines: it uses the classical tan-half-angle formulation over
Q instead of the paper's Gauss-plane formulation, so that agreement between the
two is evidence that both are right.

Formulation
-----------
A pose is the orientation ``alpha`` and the point ``O_a``; platform joint ``k``
sits at ``O_k = O_a + (k - a) e`` with ``e = cis(alpha)``.  Put ``q = O_a - A``
and ``u_k = (k - a) e + (A - K)``, so that ``O_k - K = q + u_k``.  The legs give

    |q|^2 = s_a^2,    |q + u_k|^2 = s_k^2   (k = b, c).

Subtracting the first equation from the others leaves two equations that are
linear in ``q = (X, Y)``:

    2 Re(conj(q) u_k) = s_k^2 - s_a^2 - |u_k|^2.

With ``w = tan(alpha/2)``, ``e = ((1 - w^2) + 2 w i) / (1 + w^2)``; multiplying
by ``1 + w^2`` makes every coefficient a polynomial of nominal degree 2 in
``w``.  Cramer's rule gives ``X = N_x / D``, ``Y = N_y / D`` and substituting
into ``|q|^2 = s_a^2`` gives

    R(w) = N_x^2 + N_y^2 - s_a^2 D^2       (nominal degree 8).

Every real root ``w0`` of ``R`` with ``D(w0) != 0`` is exactly one real posture
(``X``, ``Y`` are then real and unique).  The real roots of ``D`` are the
orientations at which the linear system degenerates; there the system is solved
exactly in the number field ``Q(w0)`` (line-circle intersection, with the sign
of the discriminant decided exactly).  ``alpha = 180`` degrees (``w`` infinite)
is handled by the same exact routine in the chart ``v = 1/w`` at ``v = 0``.
The factor ``1 + w^2`` (roots ``w = +-i``, the circular points) never carries a
real posture and is divided out.

All decisions (how many postures, which roots carry one) are exact: they use
factorisation over Q, divisibility, and Sturm-type real root counting/isolation
from sympy.  Floating point (mpmath, 60 digits) is used only to print the
angles of postures that have already been decided to exist.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import NamedTuple

import mpmath
from sympy import QQ, Poly, Rational, symbols

GaussQ = tuple[Fraction, Fraction]
"""A Gaussian rational ``re + im*i`` as a pair of Fractions."""

Triple = tuple[GaussQ, GaussQ, GaussQ]

_W = symbols("w")
_DPS = 60
_NOMINAL_DEGREE = 8


class ReferencePosture(NamedTuple):
    """One real posture (assembly mode).

    Attributes
    ----------
    theta_a, theta_b, theta_c : float
        Leg angles ``arg(O_k - K)`` in degrees, in (-180, 180].
    alpha : float
        Platform orientation in degrees, in (-180, 180].
    multiplicity : int or None
        Multiplicity of ``w = tan(alpha/2)`` as a root of ``R`` (of its
        homogenisation for ``alpha = 180``).  ``> 1`` signals a singular
        posture when ``shared`` is False.  None for designs whose linear
        system is identically degenerate (``D == 0``), where ``R`` vanishes
        identically and carries no information.
    shared : bool
        True when the posture lies at an orientation where ``D`` vanishes.
        Several postures (real or complex) can then share the same ``w``, and
        ``multiplicity`` counts all of them together.
    """

    theta_a: float
    theta_b: float
    theta_c: float
    alpha: float
    multiplicity: int | None
    shared: bool


def _rat(x: Fraction | int) -> Rational:
    """Exact sympy Rational from a Fraction or int (never via strings)."""
    f = Fraction(x)
    return Rational(f.numerator, f.denominator)


def _cpoly(coeffs: list[Fraction]) -> Poly:
    """Poly in the chart variable over QQ from Fraction coefficients (high first)."""
    return Poly([_rat(c) for c in coeffs], _W, domain=QQ)


@dataclass(frozen=True)
class _Design:
    """A design with exact rational data, validated."""

    base: tuple[tuple[Fraction, Fraction], ...]
    platform: tuple[tuple[Fraction, Fraction], ...]
    legs: tuple[Fraction, Fraction, Fraction]


def _design(base: Triple, platform: Triple, legs: tuple) -> _Design:
    """Convert inputs to Fractions and reject invalid designs.

    Raises
    ------
    ValueError
        If two base joints or two platform joints coincide, or a leg is not
        positive.
    """
    b = tuple((Fraction(p[0]), Fraction(p[1])) for p in base)
    p = tuple((Fraction(q[0]), Fraction(q[1])) for q in platform)
    s = tuple(Fraction(x) for x in legs)
    if len(b) != 3 or len(p) != 3 or len(s) != 3:
        raise ValueError("need three base joints, three platform joints, three legs")
    for pts, what in ((b, "base"), (p, "platform")):
        if len(set(pts)) != 3:
            raise ValueError(f"coincident {what} joints")
    if min(s) <= 0:
        raise ValueError("legs must be positive")
    return _Design(b, p, s)  # type: ignore[arg-type]


@dataclass(frozen=True)
class _System:
    """The linear system ``Ux_k X + Uy_k Y = r_k`` (k = b, c) in one chart.

    In the chart ``w`` the polynomials are those of the module docstring; in
    the chart ``v = 1/w`` each polynomial ``P`` of nominal degree ``n`` is
    replaced by ``v^n P(1/v)``.  ``ere``, ``eim`` and ``den`` give
    ``e = (ere + i eim) / den``.
    """

    ux: tuple[Poly, Poly]
    uy: tuple[Poly, Poly]
    r: tuple[Poly, Poly]
    ere: Poly
    eim: Poly
    den: Poly
    sa2: Rational

    @property
    def det(self) -> Poly:
        """Cramer determinant ``D``."""
        return self.ux[0] * self.uy[1] - self.uy[0] * self.ux[1]

    @property
    def nx(self) -> Poly:
        """Cramer numerator of ``X``."""
        return self.r[0] * self.uy[1] - self.uy[0] * self.r[1]

    @property
    def ny(self) -> Poly:
        """Cramer numerator of ``Y``."""
        return self.ux[0] * self.r[1] - self.r[0] * self.ux[1]

    @property
    def resultant(self) -> Poly:
        """``R = N_x^2 + N_y^2 - s_a^2 D^2``."""
        d = self.det
        return self.nx**2 + self.ny**2 - d * d * self.sa2


def _system(d: _Design, chart: str) -> _System:
    """Build the linear system of ``d`` in chart ``"w"`` or ``"v"`` (= 1/w)."""
    one = Fraction(1)
    if chart == "w":
        ere, eim, den = [-one, 0, one], [2 * one, 0], [one, 0, one]
    else:
        ere, eim, den = [one, 0, -one], [2 * one, 0], [one, 0, one]
    ere_p, eim_p, den_p = _cpoly(ere), _cpoly(eim), _cpoly(den)
    (Ar, Ai), (ar, ai) = d.base[0], d.platform[0]
    sa2 = d.legs[0] ** 2
    ux, uy, r = [], [], []
    for j in (1, 2):
        (Kr, Ki), (kr, ki) = d.base[j], d.platform[j]
        dr, di = kr - ar, ki - ai  # k - a
        gr, gi = Ar - Kr, Ai - Ki  # A - K
        # m = (k - a) conj(A - K); |u|^2 (1 + w^2) = (|d|^2+|g|^2) den + 2 Re(m e) den
        mr, mi = dr * gr + di * gi, di * gr - dr * gi
        ux.append(ere_p * _rat(dr) - eim_p * _rat(di) + den_p * _rat(gr))
        uy.append(eim_p * _rat(dr) + ere_p * _rat(di) + den_p * _rat(gi))
        const = (d.legs[j] ** 2 - sa2 - dr * dr - di * di - gr * gr - gi * gi) / 2
        r.append(den_p * _rat(const) - ere_p * _rat(mr) + eim_p * _rat(mi))
    return _System(
        (ux[0], ux[1]), (uy[0], uy[1]), (r[0], r[1]), ere_p, eim_p, den_p, _rat(sa2)
    )


def _divides(g: Poly, h: Poly) -> bool:
    """True iff ``h`` vanishes at the roots of the irreducible ``g``."""
    return h.is_zero or h.rem(g).is_zero


def _bisect(
    g: Poly, interval: tuple[Rational, Rational], width: Rational
) -> tuple[Rational, Rational]:
    """Shrink an isolating interval of a real root of the irreducible ``g``.

    sympy's continued-fraction refinement is very slow on the huge-coefficient
    polynomials of nearly degenerate designs.  Exact bisection costs one
    integer Horner evaluation per halving: the sign of ``g(N/M)`` (``M > 0``)
    is that of ``sum c_i N^i M^(n-i)``.
    """
    coeffs = [Fraction(int(c.p), int(c.q)) for c in g.all_coeffs()]
    if len(coeffs) == 2:
        root = -coeffs[1] / coeffs[0]
        exact = Rational(root.numerator, root.denominator)
        return exact, exact
    common = math.lcm(*(c.denominator for c in coeffs))
    ints = [int(c * common) for c in coeffs]

    def positive(x: Fraction) -> bool:
        num, den = x.numerator, x.denominator
        acc, power = ints[0], 1
        for c in ints[1:]:
            power *= den
            acc = acc * num + c * power
        return acc > 0

    lo, hi = (Fraction(int(v.p), int(v.q)) for v in interval)
    target = Fraction(int(width.p), int(width.q))
    s_lo = positive(lo)
    while hi - lo > target:
        mid = (lo + hi) / 2
        if positive(mid) == s_lo:
            lo = mid
        else:
            hi = mid
    return Rational(lo.numerator, lo.denominator), Rational(hi.numerator, hi.denominator)


def _sign_at(h: Poly, g: Poly, interval: tuple[Rational, Rational]) -> int:
    """Exact sign of ``h(w0)``, ``w0`` the root of irreducible ``g`` in ``interval``.

    The isolating interval is refined until ``h`` has no root in it; then the
    sign of ``h`` on the interval is constant and read off at a rational point.
    """
    if _divides(g, h):
        return 0
    lo, hi = interval
    while h.count_roots(lo, hi) > 0:
        lo, hi = _bisect(g, (lo, hi), (hi - lo) / 16)
    val = h.eval((lo + hi) / 2)
    return 1 if val > 0 else -1


@dataclass(frozen=True)
class _Exact:
    """An exactly decided real posture, before numerical evaluation.

    ``kind`` is ``"cramer"`` (unique solution of the linear system) or
    ``"line"`` (degenerate orientation: point ``branch`` in {-1, 0, 1} of the
    intersection of the line ``n . q = rhs`` with the circle ``|q| = s_a``;
    ``row`` says which equation gives the line).
    """

    chart: str
    g: Poly
    interval: tuple[Rational, Rational]
    kind: str
    row: int
    branch: int
    multiplicity: int | None
    shared: bool


class _Infinite(Exception):
    """Raised internally when a one-parameter family of real postures is found."""


def _solve_at_root(
    sys: _System,
    chart: str,
    g: Poly,
    interval: tuple[Rational, Rational],
    multiplicity: int | None,
) -> list[_Exact]:
    """All real postures at the orientation given by a real root of ``g``.

    The coefficients of the linear system are reduced modulo the irreducible
    ``g`` (arithmetic in ``Q(w0)``), so every rank and consistency test is
    exact.

    Raises
    ------
    _Infinite
        If the system has rank 0 and is consistent (a whole circle of
        translations at this orientation).
    """
    if not _divides(g, sys.det):
        if _divides(g, sys.resultant):
            return [_Exact(chart, g, interval, "cramer", 0, 0, multiplicity, False)]
        return []
    rows = [j for j in (0, 1) if not (_divides(g, sys.ux[j]) and _divides(g, sys.uy[j]))]
    if not rows:
        if _divides(g, sys.r[0]) and _divides(g, sys.r[1]):
            raise _Infinite
        return []
    if not (_divides(g, sys.nx) and _divides(g, sys.ny)):
        return []  # inconsistent: parallel lines
    j = rows[0]
    disc = (sys.ux[j] ** 2 + sys.uy[j] ** 2) * sys.sa2 - sys.r[j] ** 2
    sign = _sign_at(disc, g, interval)
    branches = {1: [-1, 1], 0: [0], -1: []}[sign]
    return [_Exact(chart, g, interval, "line", j, br, multiplicity, True) for br in branches]


def _real_root_intervals(g: Poly) -> list[tuple[Rational, Rational]]:
    """Isolating intervals of the real roots of the square-free ``g``."""
    return [iv for iv, _ in g.intervals()]


def _strip_circular(p: Poly) -> Poly:
    """Divide out every factor ``1 + w^2`` (it has no real roots)."""
    circ = _cpoly([Fraction(1), Fraction(0), Fraction(1)])
    while True:
        q, rem = p.div(circ)
        if not rem.is_zero:
            return p
        p = q


def _positive_somewhere(f: Poly) -> bool:
    """Exactly decide whether the real polynomial ``f`` is positive at some real point."""
    if f.LC() > 0:
        return True
    # Negative at +infinity: positive somewhere iff f changes sign, i.e. has a
    # real root of odd multiplicity.
    return any(m % 2 == 1 and g.count_roots() > 0 for g, m in f.sqf_list()[1])


def _finite_postures(sys: _System) -> list[_Exact]:
    """Exactly decided real postures with ``alpha != 180`` (chart ``w``).

    Raises
    ------
    _Infinite
        If there are infinitely many real postures.
    """
    det = sys.det
    out: list[_Exact] = []
    if not det.is_zero:
        res = sys.resultant
        if res.is_zero:
            # Every real w with D(w) != 0 carries a real posture.
            raise _Infinite
        for g, m in _strip_circular(res).factor_list()[1]:
            for iv in _real_root_intervals(g):
                out.extend(_solve_at_root(sys, "w", g, iv, m))
        return out
    # D == 0 identically: the two linear equations are parallel for every w.
    nx, ny = sys.nx, sys.ny
    if not (nx.is_zero and ny.is_zero):
        # Generically inconsistent; solutions only where all minors vanish.
        candidates = nx.gcd(ny)
    else:
        j = 0 if not (sys.ux[0].is_zero and sys.uy[0].is_zero) else 1
        n2 = sys.ux[j] ** 2 + sys.uy[j] ** 2
        disc = n2 * sys.sa2 - sys.r[j] ** 2
        if disc.is_zero or _positive_somewhere(disc):
            # The line meets the circle for a whole interval of w.
            raise _Infinite
        candidates = disc * sys.ux[j].gcd(sys.uy[j])
    if candidates.degree() <= 0:
        return out
    for g, _ in candidates.factor_list()[1]:
        for iv in _real_root_intervals(g):
            out.extend(_solve_at_root(sys, "w", g, iv, None))
    return out


def _analyse(d: _Design) -> tuple[list[_Exact], dict[str, _System]] | None:
    """All real postures of ``d``, exactly decided; None if infinitely many."""
    systems = {"w": _system(d, "w"), "v": _system(d, "v")}
    try:
        postures = _finite_postures(systems["w"])
        sw = systems["w"]
        mult_inf = None if sw.det.is_zero else _NOMINAL_DEGREE - sw.resultant.degree()
        v_root = _cpoly([Fraction(1), Fraction(0)])
        zero = Rational(0)
        postures += _solve_at_root(systems["v"], "v", v_root, (zero, zero), mult_inf)
    except _Infinite:
        return None
    return postures, systems


def reference_count(base: Triple, platform: Triple, legs: tuple) -> int | None:
    """Exact number of real postures of a 3-RPR design.

    Parameters
    ----------
    base : tuple of three (Fraction, Fraction)
        Base joints A, B, C as (re, im) pairs.
    platform : tuple of three (Fraction, Fraction)
        Platform joints a, b, c in the platform frame as (re, im) pairs.
    legs : tuple of three Fraction
        Leg lengths s_a, s_b, s_c (> 0).

    Returns
    -------
    int or None
        The number of real postures (0..6), or None if there are infinitely
        many.  Decided with exact arithmetic only.
    """
    result = _analyse(_design(base, platform, legs))
    return None if result is None else len(result[0])


def _root_value(ex: _Exact) -> mpmath.mpf:
    """The chart coordinate of ``ex`` to about ``_DPS`` digits."""
    lo, hi = ex.interval
    lo, hi = _bisect(ex.g, (lo, hi), Rational(1, 10 ** (_DPS - 5)))
    mid = (lo + hi) / 2
    return mpmath.mpf(int(mid.p)) / int(mid.q)


def _ev(p: Poly, x: mpmath.mpf) -> mpmath.mpf:
    """Evaluate a Poly with rational coefficients at an mpf by Horner's rule."""
    acc = mpmath.mpf(0)
    for c in p.all_coeffs():
        acc = acc * x + mpmath.mpf(int(c.p)) / int(c.q)
    return acc


def _numeric(ex: _Exact, sys: _System, d: _Design) -> ReferencePosture:
    """Angles of an exactly decided posture, evaluated with mpmath."""
    x = _root_value(ex)
    if ex.kind == "cramer":
        det = _ev(sys.det, x)
        X, Y = _ev(sys.nx, x) / det, _ev(sys.ny, x) / det
    else:
        nx, ny, rhs = (_ev(p[ex.row], x) for p in (sys.ux, sys.uy, sys.r))
        n2 = nx * nx + ny * ny
        t = ex.branch * mpmath.sqrt(max(n2 * sys.sa2 - rhs * rhs, 0)) / n2
        X, Y = rhs * nx / n2 - t * ny, rhs * ny / n2 + t * nx
    den = _ev(sys.den, x)
    e = mpmath.mpc(_ev(sys.ere, x), _ev(sys.eim, x)) / den
    (Ar, Ai), (ar, ai) = d.base[0], d.platform[0]
    oa = mpmath.mpc(X, Y) + mpmath.mpc(_mpq(Ar), _mpq(Ai))
    thetas = []
    for (Kr, Ki), (kr, ki) in zip(d.base, d.platform):
        ok = oa + mpmath.mpc(_mpq(kr - ar), _mpq(ki - ai)) * e
        vec = ok - mpmath.mpc(_mpq(Kr), _mpq(Ki))
        thetas.append(float(mpmath.degrees(mpmath.atan2(vec.imag, vec.real))))
    alpha = 180.0 if ex.chart == "v" else float(mpmath.degrees(2 * mpmath.atan(x)))
    return ReferencePosture(*thetas, alpha, ex.multiplicity, ex.shared)


def _mpq(f: Fraction) -> mpmath.mpf:
    """Fraction to mpf at the working precision."""
    return mpmath.mpf(f.numerator) / f.denominator


def reference_postures(
    base: Triple, platform: Triple, legs: tuple
) -> list[ReferencePosture] | None:
    """The real postures of a 3-RPR design, sorted by ``alpha``.

    Parameters
    ----------
    base, platform, legs
        As for :func:`reference_count`.

    Returns
    -------
    list of ReferencePosture or None
        One entry per real posture (existence decided exactly; angles
        evaluated with 60-digit mpmath from exactly refined root intervals,
        accurate far beyond 1e-12), or None if there are infinitely many.
    """
    d = _design(base, platform, legs)
    result = _analyse(d)
    if result is None:
        return None
    postures, systems = result
    with mpmath.workdps(_DPS):
        out = [_numeric(ex, systems[ex.chart], d) for ex in postures]
    return sorted(out, key=lambda p: (p.alpha, p.theta_a))


class DegenerateFormulation(ValueError):
    """The leg-angle cross-check formulation degenerates for this design."""


class CrossCheckPosture(NamedTuple):
    """A real posture found by :func:`crosscheck_postures`.

    Attributes
    ----------
    theta_a, alpha : float
        Leg angle of leg a and orientation, in degrees.
    multiplicity : int
        Multiplicity of ``t = tan(theta_a/2)`` as a root of ``T``.
    """

    theta_a: float
    alpha: float
    multiplicity: int


def _leg_angle_system(d: _Design, chart: str) -> tuple[Poly, Poly, Poly, Poly]:
    """Rows ``a_k c + b_k s = r_k`` (k = b, c) in ``t = tan(theta_a/2)``.

    ``q = O_a - A = s_a ((1 - t^2) + 2 t i)/(1 + t^2)`` parametrises leg a, and
    ``e = c + s i`` is unknown.  With ``z_k = q + (A - K)`` and ``d_k = k - a``
    leg k reads ``2 Re(conj(z_k) d_k e) = s_k^2 - s_a^2 - |d_k|^2 - |A-K|^2 -
    2 Re(conj(q)(A - K))``, linear in ``(c, s)``.  Everything is multiplied by
    ``1 + t^2``; chart ``"v"`` is ``v = 1/t`` as for :func:`_system`.

    Returns
    -------
    tuple of Poly
        ``(Delta, C, S, T)``: the Cramer determinant, the numerators of ``c``
        and ``s``, and ``T = C^2 + S^2 - Delta^2`` (nominal degree 8).
    """
    one = Fraction(1)
    if chart == "w":
        qre, qim, den = [-one, 0, one], [2 * one, 0], [one, 0, one]
    else:
        qre, qim, den = [one, 0, -one], [2 * one, 0], [one, 0, one]
    sa = d.legs[0]
    Qr, Qi = _cpoly(qre) * _rat(sa), _cpoly(qim) * _rat(sa)
    den_p = _cpoly(den)
    (Ar, Ai), (ar, ai) = d.base[0], d.platform[0]
    rows = []
    for j in (1, 2):
        (Kr, Ki), (kr, ki) = d.base[j], d.platform[j]
        dr, di = _rat(kr - ar), _rat(ki - ai)
        gr, gi = _rat(Ar - Kr), _rat(Ai - Ki)
        Zr, Zi = Qr + den_p * gr, Qi + den_p * gi
        # m = conj(Z) d ; Re(m e) = m_r c - m_i s
        mr, mi = Zr * dr + Zi * di, Zr * di - Zi * dr
        const = _rat((d.legs[j] ** 2 - sa**2 - (kr - ar) ** 2 - (ki - ai) ** 2
                      - (Ar - Kr) ** 2 - (Ai - Ki) ** 2) / 2)
        rhs = den_p * const - (Qr * gr + Qi * gi)
        rows.append((mr, -mi, rhs))
    (a1, b1, r1), (a2, b2, r2) = rows
    delta = a1 * b2 - b1 * a2
    cnum = r1 * b2 - b1 * r2
    snum = a1 * r2 - r1 * a2
    return delta, cnum, snum, cnum**2 + snum**2 - delta**2


def crosscheck_postures(
    base: Triple, platform: Triple, legs: tuple
) -> list[CrossCheckPosture]:
    """Real postures by a second, leg-angle formulation (generic designs only).

    Instead of the orientation, the unknown is ``t = tan(theta_a/2)``: leg a's
    direction.  The other two legs are then linear in ``(cos alpha, sin
    alpha)``, solved by Cramer, and ``cos^2 + sin^2 = 1`` gives ``T(t)``.
    Each real root of ``T`` off the zeros of the determinant is one posture.

    Parameters
    ----------
    base, platform, legs
        As for :func:`reference_count`.

    Returns
    -------
    list of CrossCheckPosture
        Sorted by ``alpha``.  Existence is decided exactly.

    Raises
    ------
    DegenerateFormulation
        If a real root of ``T`` (or ``theta_a = 180``) is a zero of the
        determinant, or ``T`` vanishes identically; this check then has no
        verdict.
    """
    d = _design(base, platform, legs)
    delta, cnum, snum, T = _leg_angle_system(d, "w")
    if delta.is_zero or T.is_zero:
        raise DegenerateFormulation("identically degenerate")
    found: list[tuple[mpmath.mpf | None, Poly, Poly, Poly, int]] = []
    with mpmath.workdps(_DPS):
        for g, m in _strip_circular(T).factor_list()[1]:
            for lo, hi in _real_root_intervals(g):
                if _divides(g, delta):
                    raise DegenerateFormulation("real root of T on the determinant")
                lo, hi = _bisect(g, (lo, hi), Rational(1, 10 ** (_DPS - 5)))
                mid = (lo + hi) / 2
                found.append((mpmath.mpf(int(mid.p)) / int(mid.q), delta, cnum, snum, m))
        dv, cv, sv, tv = _leg_angle_system(d, "v")
        if tv.eval(0) == 0:
            if dv.eval(0) == 0:
                raise DegenerateFormulation("theta_a = 180 on the determinant")
            found.append((None, dv, cv, sv, _NOMINAL_DEGREE - T.degree()))
        out = []
        for t0, dl, cn, sn, m in found:
            x = mpmath.mpf(0) if t0 is None else t0
            alpha = mpmath.atan2(_ev(sn, x) / _ev(dl, x), _ev(cn, x) / _ev(dl, x))
            theta = mpmath.pi if t0 is None else 2 * mpmath.atan(t0)
            out.append(CrossCheckPosture(float(mpmath.degrees(theta)),
                                         float(mpmath.degrees(alpha)), m))
    return sorted(out, key=lambda p: (p.alpha, p.theta_a))


def _g(re: Fraction | int | str, im: Fraction | int | str = 0) -> GaussQ:
    """Gaussian rational from exact decimal strings or ints (Fraction parses them)."""
    return (Fraction(re), Fraction(im))


def _legs(*xs: Fraction | int | str) -> tuple[Fraction, Fraction, Fraction]:
    """Three exact legs."""
    return tuple(Fraction(x) for x in xs)  # type: ignore[return-value]


def _scaled(base: Triple, platform: Triple, legs: tuple, k: Fraction) -> tuple:
    """Every coordinate and leg multiplied by ``k`` (same postures' angles)."""
    sc = lambda pts: tuple((x * k, y * k) for x, y in pts)  # noqa: E731
    return sc(base), sc(platform), tuple(s * k for s in legs)


class ReferenceCase(NamedTuple):
    """A hard design with the count found by this module's exact solver.

    ``count`` is None for infinitely many real postures.
    """

    name: str
    base: Triple
    platform: Triple
    legs: tuple[Fraction, Fraction, Fraction]
    count: int | None


_PAPER = ((_g(0), _g(6), _g(0, 8)), (_g(0), _g(3), _g(0, 4)))
_CONGRUENT = ((_g(0), _g(6), _g(0, 8)), (_g(0), _g(6), _g(0, 8)))
_NONSEP = ((_g(0), _g(6), _g(-4, 3)), (_g(0), _g(2), _g(0, 3)))
_SIX = ((_g(0), _g(16), _g(0, 10)), (_g(0), _g(17), _g(13, 16)))
_GSR = (
    (_g(0), _g("15.91"), _g(0, 10)),
    (_g(0), _g("17.04"), _g("13.236375", "16.096707")),
)
_SINGULAR = (
    (_g(-3), _g(-3, -4), _g(0, -4)),
    (_g(1), _g(Fraction(6, 5), Fraction(8, 5)), _g(0, 2)),
)
_COLLINEAR_PLATFORM = ((_g(0), _g(6), _g(0, 8)), (_g(0), _g(1), _g(2)))
_COLLINEAR_BASE = ((_g(0), _g(4), _g(8)), (_g(0), _g(3), _g(0, 4)))
# Base and platform collinear with the same ratio: D vanishes identically.
_COLLINEAR_BOTH = ((_g(0), _g(4), _g(8)), (_g(0), _g(1), _g(2)))

_UNSCALED: list[ReferenceCase] = [
    ReferenceCase("paper-2", *_PAPER, _legs(2, "3.5", "2.5"), 2),
    ReferenceCase("paper-4", *_PAPER, _legs("3.5", 6, "7.5"), 4),
    ReferenceCase("paper-near-singular", *_PAPER,
                  _legs("2.5", "2.5", "2.49999999999999999999"), 0),
    ReferenceCase("congruent-translation", *_CONGRUENT, _legs(5, 5, 5), None),
    ReferenceCase("congruent-perturbed", *_CONGRUENT, _legs(5, 5, "5.0000000000001"), 4),
    # Two of the four share alpha = 0, where the Cramer determinant vanishes.
    ReferenceCase("non-separating", *_NONSEP, _legs(3, 5, 5), 4),
    ReferenceCase("non-separating-perturbed", *_NONSEP,
                  _legs(3, 5, 5 + Fraction(1, 10**30)), 4),
    ReferenceCase("six-modes", *_SIX, _legs(15, 16, 17), 6),
    ReferenceCase("gosselin-sefrioui-richard", *_GSR, _legs("14.98", "15.38", 12), 6),
    ReferenceCase("collinear-platform", *_COLLINEAR_PLATFORM, _legs(5, 5, 5), 2),
    ReferenceCase("collinear-base", *_COLLINEAR_BASE, _legs(5, 5, 5), 4),
    ReferenceCase("collinear-both-tangent", *_COLLINEAR_BOTH, _legs(5, 4, 5), 2),
    ReferenceCase("collinear-both-perturbed", *_COLLINEAR_BOTH, _legs(5, 4, "5.001"), 4),
    # One double root at alpha = 0: a singular posture.
    ReferenceCase("singular", *_SINGULAR, _legs(4, 7, 6), 3),
    # Same, platform frame turned by 180 degrees: the double root is at w = infinity.
    ReferenceCase("singular-at-180", _SINGULAR[0],
                  tuple((-x, -y) for x, y in _SINGULAR[1]), _legs(4, 7, 6), 3),
]

REFERENCE_CASES: list[ReferenceCase] = _UNSCALED + [
    ReferenceCase(f"{c.name}-x{label}", *_scaled(c.base, c.platform, c.legs, k), c.count)
    for c in _UNSCALED
    if c.name in {"paper-4", "six-modes", "non-separating", "singular", "congruent-translation"}
    for label, k in (("1e-40", Fraction(1, 10**40)), ("1e6", Fraction(10**6)))
]
"""Hard designs with the exact count found by :func:`reference_count`."""
