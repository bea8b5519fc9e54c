"""Cusps (rpr3.singular.cusps) against an independent elimination and exact posture counts.

The independent check builds the classical tan-half-angle polynomial of
``tests/reference_solver.py`` (orientation ``w = tan(alpha/2)``, Cramer's rule
on the two linear equations, ``R = Nx^2 + Ny^2 - s_a^2 D^2``) with the squared
legs ``u_b, u_c`` kept symbolic, and eliminates the legs first (resultants in
``u_c`` then ``u_b``) -- the opposite order to rpr3, which eliminates the
orientation first from the Gauss-plane eliminant.
"""

import math
from fractions import Fraction

import mpmath
import pytest
from flint import fmpq, fmpq_mpoly_ctx, fmpq_poly

from rpr3.certify.counting import exact_count
from rpr3.core.designs import GENERAL_GEOMETRY, SIX_MODE_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY
from rpr3.singular.curve import singular_curve
from rpr3.singular.cusps import cusp_polynomial, cusps

CT = fmpq_mpoly_ctx.get(("w", "ub", "uc"), "lex")
SIX_BASE = ((0, 0), (16, 0), (0, 10))
SIX_PLATFORM = ((0, 0), (17, 0), (13, 16))
GENERAL_BASE = ((0, 0), (7, 0), (2, 5))
GENERAL_PLATFORM = ((Fraction(1, 3), 0), (3, -1), (1, 2))


def _q(v) -> fmpq:
    v = Fraction(v)
    return fmpq(v.numerator, v.denominator)


def reference_polynomial(base, platform, ua) -> object:
    """``R(w; u_b, u_c)`` of the tan-half-angle formulation, circular factor ``1 + w^2`` removed."""
    w, ub, uc = CT.gens()
    ere, eim, den = 1 - w * w, 2 * w, 1 + w * w
    (Ar, Ai), (ar, ai) = base[0], platform[0]
    ux, uy, r = [], [], []
    for j, u in ((1, ub), (2, uc)):
        (Kr, Ki), (kr, ki) = base[j], platform[j]
        dr, di, gr, gi = kr - ar, ki - ai, Ar - Kr, Ai - Ki
        mr, mi = dr * gr + di * gi, di * gr - dr * gi
        ux.append(ere * _q(dr) - eim * _q(di) + den * _q(gr))
        uy.append(eim * _q(dr) + ere * _q(di) + den * _q(gi))
        r.append(
            den * ((u - _q(ua)) / 2 - _q(Fraction(dr * dr + di * di + gr * gr + gi * gi, 2)))
            - ere * _q(mr)
            + eim * _q(mi)
        )
    D = ux[0] * uy[1] - uy[0] * ux[1]
    Nx, Ny = r[0] * uy[1] - uy[0] * r[1], ux[0] * r[1] - r[0] * ux[1]
    R = Nx * Nx + Ny * Ny - D * D * _q(ua)
    while True:
        quotient, rest = divmod(R, den)
        if not rest.is_zero():
            return R
        R = quotient


def _ev(f, point) -> mpmath.mpf:
    return sum(
        mpmath.mpf(int(c.p))
        / int(c.q)
        * point[0] ** int(m[0])
        * point[1] ** int(m[1])
        * point[2] ** int(m[2])
        for m, c in zip(f.monoms(), f.coeffs())
    )


def _orientation_candidates(R) -> list[float]:
    """Real ``w`` where ``R, R_w, R_ww`` can vanish together: legs eliminated first, exactly."""
    Rw = R.derivative("w")
    Rww = Rw.derivative("w")
    A = R.resultant(Rw, "uc")
    G = A.resultant(R.resultant(Rww, "uc"), "ub").gcd(A.resultant(Rw.resultant(Rww, "uc"), "ub"))
    coeffs = [fmpq(0)] * (G.degrees()[0] + 1)
    for m, c in zip(G.monoms(), G.coeffs()):
        coeffs[int(m[0])] += c
    return [float(r.real.mid()) for r, _ in fmpq_poly(coeffs).complex_roots() if r.imag == 0]


def test_paper_geometry_has_no_cusp_at_all():
    # R is even in tau and quadratic in tau^2 there: a triple root is impossible for every s_a
    for sa in (2, 3, Fraction(7, 2)):
        P, even = cusp_polynomial(sa, PAPER_GEOMETRY)
        assert even and P.degrees()[0] == 2
        assert cusps(sa, PAPER_GEOMETRY) == []


@pytest.fixture(scope="module")
def six_mode_cusps():
    return cusps(15, SIX_MODE_GEOMETRY)


@pytest.mark.slow
@pytest.mark.parametrize(
    "geometry, base, platform, sa, count",
    [
        (SIX_MODE_GEOMETRY, SIX_BASE, SIX_PLATFORM, 15, 10),
        (GENERAL_GEOMETRY, GENERAL_BASE, GENERAL_PLATFORM, 3, 4),
    ],
    ids=["six-mode", "general"],
)
def test_cusps_match_the_independent_elimination(geometry, base, platform, sa, count):
    found = cusps(sa, geometry)
    assert len(found) == count
    R = reference_polynomial(base, platform, sa * sa)
    derivs = [R]
    for _ in range(3):
        derivs.append(derivs[-1].derivative("w"))
    candidates = _orientation_candidates(R)
    mpmath.mp.dps = 60
    for c in found:
        w0 = mpmath.tan(mpmath.radians(c.alpha) / 2)  # e = cis(alpha), w = tan(alpha/2)
        assert min(abs(float(w0) - w) for w in candidates) < 1e-9
        ub, uc = (mpmath.mpf(u.mid().str(60, radius=False)) for u in (c.ub, c.uc))
        w0 = mpmath.findroot(lambda w, ub=ub, uc=uc: _ev(derivs[2], (w, ub, uc)), w0)
        point = (
            w0,
            mpmath.mpf(c.ub.mid().str(60, radius=False)),
            mpmath.mpf(c.uc.mid().str(60, radius=False)),
        )
        values = [abs(_ev(f, point)) for f in derivs]
        assert (
            values[0] < 1e-25 * values[3] and values[1] < 1e-12 * values[3]
        )  # a triple root, not more
        assert c.multiplicity == 3 and c.sb > 0 and c.sc > 0


@pytest.mark.slow
def test_counts_inside_the_cusp_wedge_differ_by_two(six_mode_cusps):
    # next to a cusp a vertical line s_b = const crosses the two branches close together;
    # between them two more postures are real than just outside (exact counts, rational legs)
    curve = singular_curve(15, SIX_MODE_GEOMETRY)
    checked = 0
    for c in six_mode_cusps[:4]:
        for delta in (Fraction(1, 200), -Fraction(1, 200)):
            sb = Fraction(c.sb).limit_denominator(10**6) + delta
            near = [x for x in curve.crossings(sb) if abs(x - c.sc) < 0.05]
            if len(near) != 2:
                continue
            lo, hi = near
            gap = Fraction(hi - lo).limit_denominator(10**9)
            inside = exact_count(
                [15, sb, Fraction((lo + hi) / 2).limit_denominator(10**9)], SIX_MODE_GEOMETRY
            )
            outside = exact_count(
                [15, sb, Fraction(lo).limit_denominator(10**9) - gap], SIX_MODE_GEOMETRY
            )
            assert abs(inside - outside) == 2, (c, sb, near, inside, outside)
            checked += 1
    assert checked >= 2


def test_cusp_balls_are_tight(six_mode_cusps):
    for c in six_mode_cusps:
        assert float(c.ub.rad()) < 1e-30 and float(c.uc.rad()) < 1e-30
        assert float(c.t.rad()) < 1e-30
        assert abs(-math.degrees(float(c.t.arg().mid())) - c.alpha) < 1e-9
