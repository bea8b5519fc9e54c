"""Cusps and shared-orientation points (rpr3.singular.cusps) against references that share none of its code.

What the references do not share with ``rpr3.singular.cusps``:

* ``tests/pose_reference.py`` (the pose-space oracle) finds Whitney cusps and
  shared-orientation folds numerically on a grid of the pose torus, refined by
  Newton's method at 60 digits, from real angles and the leg map written out
  by hand: no resultant, no chart, no exact arithmetic, no ball arithmetic;
  and it finds the shared-orientation points from their definition (a fold
  with a distinct twin of the same legs and orientation), not from the
  orientations where the position system degenerates.
* ``three_postures_nearby`` checks the *definition* of a cusp (three postures
  meet) at legs displaced into the cusp's wedge.
* The eliminant check (the old, orientation-based criterion: triple real
  roots of the tan-half-angle eliminant with the legs eliminated first)
  confirms that the cusps and the shared-orientation points together are
  exactly what an eliminant reports, so the split is the whole story.
"""

from __future__ import annotations

import functools
import json
import math
from fractions import Fraction

import mpmath
import pose_reference as pr
import pytest
from flint import fmpq, fmpq_mpoly_ctx
from hypothesis import given, settings
from hypothesis import strategies as st

from rpr3.certify.postures import solve
from rpr3.core.designs import GENERAL_GEOMETRY, SIX_MODE_GEOMETRY
from rpr3.core.geometry import GSR_GEOMETRY, PAPER_GEOMETRY, Geometry
from rpr3.core.numbers import MAX_DIGITS
from rpr3.errors import CertificationError, InputError
from rpr3.singular.cusps import cusps, shared_orientations, singular_points

#: A rational design of our own, with two real orientations where the position system degenerates.
OWN_GEOMETRY = Geometry(0, 12, "3+8*I", 0, 10, "5+9*I")

CASES = {
    "six-mode": (SIX_MODE_GEOMETRY, Fraction(15), 6, 4),
    "gsr": (GSR_GEOMETRY, Fraction("14.98"), 6, 4),
    "general": (GENERAL_GEOMETRY, Fraction(3), 4, 0),
    "own": (OWN_GEOMETRY, Fraction(9), 6, 4),
    "paper": (PAPER_GEOMETRY, Fraction(2), 0, 0),
}
#: The oracle's grid for shared-orientation points: on our design one fold sits 0.36 degrees from its
#: twin, which the oracle's default grid (1024 x 1024) misses; the exact search does not.
SHARED_GRID = {"own": 4096}


@functools.cache
def oracle_cusps(name: str) -> list:
    geometry, sa, *_ = CASES[name]
    return pr.pose_cusps(_design(geometry), sa)


@functools.cache
def oracle_shared(name: str) -> list:
    geometry, sa, *_ = CASES[name]
    return pr.shared_orientation_points(_design(geometry), sa, n=SHARED_GRID.get(name, 1024))


def _design(g: Geometry) -> pr.Design:
    return pr.Design(*(str(z) for z in (*g.base, *g.platform)))


def _gap(a: float, b: object) -> float:
    """``|a - b|`` for angles in degrees (b an mpf), across the +-180 seam."""
    d = (a - float(b) + 180.0) % 360.0 - 180.0
    return abs(d)


@pytest.fixture(
    scope="module", params=[pytest.param(n, marks=pytest.mark.slow) if n == "own" else n for n in sorted(CASES)]
)
def case(request):
    name = request.param
    geometry, sa, n_cusps, n_shared = CASES[name]
    return name, geometry, sa, n_cusps, n_shared, singular_points(sa, geometry=geometry)


def test_cusps_are_the_pose_space_cusps(case):
    name, _geometry, _sa, n_cusps, _, points = case
    oracle = oracle_cusps(name)
    assert len(points.cusps) == len(oracle) == n_cusps
    for c in points.cusps:
        o = min(oracle, key=lambda o: math.hypot(float(o.s_b) - c.sb, float(o.s_c) - c.sc))
        tol = c.enclosure_radius + 1e-12
        assert abs(c.sb - float(o.s_b)) <= tol and abs(c.sc - float(o.s_c)) <= tol
        assert _gap(c.alpha, o.alpha_deg) <= tol and _gap(c.theta_a, o.theta_deg) <= tol
        assert c.multiplicity == 3 and o.nondegenerate


def test_three_postures_meet_at_every_cusp(case):
    name, geometry, sa, *_ = case
    design = _design(geometry)
    for o in oracle_cusps(name):
        assert pr.three_postures_nearby(design, sa, o).ok


def test_shared_orientation_points_are_the_pose_space_ones(case):
    name, _geometry, _sa, _, n_shared, points = case
    oracle = oracle_shared(name)
    assert len(points.shared_orientation) == len(oracle) == n_shared
    for s in points.shared_orientation:
        o = min(oracle, key=lambda o: math.hypot(float(o.s_b) - s.sb, float(o.s_c) - s.sc))
        tol = s.enclosure_radius + 1e-12
        assert abs(s.sb - float(o.s_b)) <= tol and abs(s.sc - float(o.s_c)) <= tol
        assert _gap(s.alpha, o.alpha_deg) <= tol
        assert _gap(s.theta_a, o.theta_deg) <= tol and _gap(s.theta_a_twin, o.theta_twin_deg) <= tol
        assert o.det_j_twin != 0


def test_the_certified_solve_sees_the_twins():
    """At a shared-orientation point, rpr3.solve (another formulation) has two postures with its orientation."""
    s = shared_orientations(15, geometry=SIX_MODE_GEOMETRY)[0]
    legs = (15, Fraction(s.sb).limit_denominator(10**12), Fraction(s.sc).limit_denominator(10**12))
    near = [p for p in solve(legs, geometry=SIX_MODE_GEOMETRY).postures if abs(p.alpha - s.alpha) < 0.05]
    assert len(near) >= 2  # the fold's pair (split by the rounding of the legs) and the twin
    assert min(abs(p.theta_a - s.theta_a_twin) for p in near) < 0.05


# --- the eliminant's triple roots are the cusps and the shared-orientation points ------------

CT = fmpq_mpoly_ctx.get(("w", "ub", "uc"), "lex")


def _q(v) -> fmpq:
    v = Fraction(v)
    return fmpq(v.numerator, v.denominator)


def _tan_half_angle_eliminant(geometry: Geometry, ua: Fraction):
    """``R(w; u_b, u_c)`` of the tan-half-angle formulation (w = tan(alpha/2)), the factor 1 + w^2 removed."""
    w, ub, uc = CT.gens()
    ere, eim, den = 1 - w * w, 2 * w, 1 + w * w
    A, a = geometry.A, geometry.a
    ux, uy, r = [], [], []
    for K, k, u in ((geometry.B, geometry.b, ub), (geometry.C, geometry.c, uc)):
        dr, di, gr, gi = (k - a).re, (k - a).im, (A - K).re, (A - K).im
        mr, mi = dr * gr + di * gi, di * gr - dr * gi
        ux.append(ere * _q(dr) - eim * _q(di) + den * _q(gr))
        uy.append(eim * _q(dr) + ere * _q(di) + den * _q(gi))
        r.append(den * ((u - _q(ua)) / 2 - _q((dr * dr + di * di + gr * gr + gi * gi) / 2)) - ere * _q(mr) + eim * _q(mi))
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
        mpmath.mpf(int(c.p)) / int(c.q) * point[0] ** int(m[0]) * point[1] ** int(m[1]) * point[2] ** int(m[2])
        for m, c in zip(f.monoms(), f.coeffs())
    )


@pytest.mark.parametrize("name", ["six-mode", pytest.param("own", marks=pytest.mark.slow)])
def test_an_eliminant_sees_cusps_and_shared_orientation_points_alike(name):
    """Both kinds are triple roots of the tan-half-angle eliminant: an orientation-based search cannot tell them apart."""
    geometry, sa, *_ = CASES[name]
    derivs = [_tan_half_angle_eliminant(geometry, sa * sa)]
    for _ in range(3):
        derivs.append(derivs[-1].derivative("w"))
    points = [(o.alpha, o.s_b, o.s_c) for o in oracle_cusps(name)]
    points += [(o.alpha, o.s_b, o.s_c) for o in oracle_shared(name)]
    assert len(points) == CASES[name][2] + CASES[name][3]
    with mpmath.workdps(60):
        for alpha, sb, sc in points:
            point = (mpmath.tan(alpha / 2), sb * sb, sc * sc)
            values = [abs(_ev(f, point)) for f in derivs]
            assert values[0] < 1e-40 * values[3] and values[1] < 1e-40 * values[3] and values[2] < 1e-40 * values[3]
            assert values[3] > 0


# --- scaling, degenerate designs, input --------------------------------------------------------


@settings(max_examples=4, deadline=None)
@given(st.fractions(min_value=Fraction(1, 1000), max_value=1000).filter(lambda k: k > 0))
def test_scaling_the_design_scales_the_legs_and_keeps_the_angles(k):
    base = singular_points(3, geometry=GENERAL_GEOMETRY)
    scaled = singular_points(3 * k, geometry=GENERAL_GEOMETRY.scaled(k))
    assert [(c.alpha, c.theta_a) for c in scaled.cusps] == [(c.alpha, c.theta_a) for c in base.cusps]
    for c, d in zip(base.cusps, scaled.cusps):
        assert math.isclose(d.sb, c.sb * float(k), rel_tol=1e-14) and math.isclose(d.sc, c.sc * float(k), rel_tol=1e-14)


def test_huge_coordinates():
    k = Fraction(10**60)
    scaled = singular_points(15 * k, geometry=SIX_MODE_GEOMETRY.scaled(k))
    assert len(scaled.cusps) == 6 and len(scaled.shared_orientation) == 4


@pytest.mark.parametrize("k", ["1e-60", "1e60"])
def test_the_printed_cusps_scale_with_the_design(k, tmp_path, capsys):
    """The command's lines show significant digits: a design scaled by 1e60 or 1e-60 prints the same digits."""
    from rpr3.cli import main

    printed = {}
    for scale in ("1", k):
        path = tmp_path / f"design-{scale}.json"
        path.write_text(json.dumps(GENERAL_GEOMETRY.scaled(Fraction(scale)).to_dict()))
        assert main(["cusps", "--sa", str(3 * Fraction(scale)), "--geometry", str(path)]) == 0
        printed[scale] = [line for line in capsys.readouterr().out.splitlines() if "s_b =" in line]
    assert len(printed["1"]) == 4
    for plain, scaled in zip(printed["1"], printed[k]):
        b, c, rest = plain.split(", ", 2)
        b2, c2, rest2 = scaled.split(", ", 2)
        assert rest == rest2  # the angles
        for x, y in ((b, b2), (c, c2)):
            assert float(y.split("= ")[1]) == pytest.approx(float(x.split("= ")[1]) * float(k), rel=1e-9)


def test_paper_design_has_no_triple_posture_even_where_folds_cross():
    """The paper's (similar) design: singular at every alpha = 0 posture; no cusp at any s_a tried."""
    for sa in (2, 5, "7/2"):
        assert cusps(sa, geometry=PAPER_GEOMETRY) == []
    assert [p.multiplicity for p in solve((5, 4, 3)).postures] == [4]  # folds crossing: multiplicity four


def test_collinear_designs_answer_or_refuse_in_one_line():
    assert len(cusps(3, geometry=Geometry(0, 4, 9, 0, 2, "1+I"))) == 6  # collinear base
    with pytest.raises(CertificationError) as err:  # all six joints on one line
        cusps(1, geometry=Geometry(0, 1, 2, 0, 1, 3))
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("bad", [0, -1, "abc", float("nan"), "1e400", f"1e{MAX_DIGITS + 1}"])
def test_bad_first_leg_is_refused(bad):
    with pytest.raises(InputError):
        cusps(bad, geometry=SIX_MODE_GEOMETRY)
