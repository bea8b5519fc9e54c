"""Tests of the pose-space oracle ``tests/pose_reference.py`` (it must not import rpr3)."""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path

import mpmath
import numpy as np
import pose_reference as pr
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from mpmath import mp, mpf
from pose_reference import (
    Design,
    GaussQ,
    continue_posture,
    cusp_function,
    det_j,
    det_j_np,
    jacobian,
    leg_angles,
    leg_lengths,
    leg_map,
    leg_map_np,
    match_posture,
    parse_gaussian,
    parse_real,
    pose_cusps,
    shared_orientation_points,
    singular_contours,
    solve_legs,
    three_postures_nearby,
    torus_distance,
)

SIX = Design(0, 16, "10*I", 0, 17, "13+16*I")
GSR = Design(0, "15.91", "10*I", 0, "17.04", "13.236375+16.096707*I")
PAPER = Design(0, 6, "8*I", 0, 3, "4*I")
GENERAL = Design(0, 7, "2+5*I", "1/3", "3-I", "1+2*I")

TIGHT = mpf("1e-40")


def _f(x: object) -> float:
    return float(x)


# --------------------------------------------------------------------------
# module hygiene and parsing
# --------------------------------------------------------------------------


def test_oracle_does_not_import_rpr3() -> None:
    src = Path(pr.__file__).read_text()
    assert "import rpr3" not in src and "from rpr3" not in src
    assert "sympify" not in src and "eval(" not in src


def test_global_precision_untouched() -> None:
    before = mp.dps
    solve_legs(GENERAL, ("5/2", 3, "7/2"))
    assert mp.dps == before


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("13+16*I", (13, 16)),
        ("10*I", (0, 10)),
        ("3-I", (3, -1)),
        ("-I", (0, -1)),
        ("I", (0, 1)),
        ("1/3", (Fraction(1, 3), 0)),
        ("13.236375+16.096707*I", (Fraction(13236375, 10**6), Fraction(16096707, 10**6))),
        ("2+5I", (2, 5)),
        ("(1/3)*I - 2.5e-1", (Fraction(-1, 4), Fraction(1, 3))),
        (" 7 / 2 ", (Fraction(7, 2), 0)),
        ("-(1+2*I)*I", (2, -1)),
    ],
)
def test_parse_gaussian_strings(text: str, expected: tuple[object, object]) -> None:
    g = parse_gaussian(text)
    assert g == GaussQ(Fraction(expected[0]), Fraction(expected[1]))  # type: ignore[arg-type]


def test_parse_other_inputs() -> None:
    assert parse_gaussian((Fraction(1, 3), "2/5")) == GaussQ(Fraction(1, 3), Fraction(2, 5))
    assert parse_gaussian(4) == GaussQ(Fraction(4), Fraction(0))
    assert parse_gaussian(Fraction(7, 3)) == GaussQ(Fraction(7, 3), Fraction(0))
    assert parse_real("15.38") == Fraction(1538, 100)
    assert isinstance(parse_real(mpf(2)), mpf)
    for bad in ("", "x", "1+", "(1", "3*"):
        with pytest.raises(ValueError):
            parse_gaussian(bad)
    with pytest.raises(ValueError):
        parse_real("1+I")
    with pytest.raises(ZeroDivisionError):
        parse_gaussian("1/0")


def test_design_is_exact_and_scalable() -> None:
    assert SIX.c == GaussQ(Fraction(13), Fraction(16))
    assert GSR.b.re == Fraction(1704, 100)
    s = GENERAL.scaled(Fraction(7, 3))
    assert s.a == GaussQ(Fraction(7, 9), Fraction(0))
    assert s.b == GaussQ(Fraction(7), Fraction(-7, 3))
    assert hash(SIX) == hash(Design(0, 16, "10I", "0", "17", (13, 16)))


# --------------------------------------------------------------------------
# leg map, Jacobian, cusp function against first principles
# --------------------------------------------------------------------------


def _legs_geometric(design: Design, sa: object, theta: mpf, alpha: mpf) -> tuple[mpf, mpf]:
    """u_b, u_c straight from the platform geometry (not from the trig coefficients)."""
    e = mpmath.expj(alpha)
    A, B, C, a, b, c = (g.to_mpc() for g in (design.A, design.B, design.C, design.a, design.b, design.c))
    Oa = A + pr._to_mpf(sa) * mpmath.expj(theta)
    return abs(Oa + (b - a) * e - B) ** 2, abs(Oa + (c - a) * e - C) ** 2


@pytest.mark.parametrize("design", [SIX, GENERAL, GSR])
def test_leg_map_and_derivatives_from_first_principles(design: Design) -> None:
    rng = np.random.default_rng(1)
    with mp.workdps(40):
        sa = 3
        for _ in range(3):
            th, al = (mpf(float(v)) for v in rng.uniform(-math.pi, math.pi, 2))
            ub, uc = leg_map(design, sa, th, al)
            gb, gc = _legs_geometric(design, sa, th, al)
            assert abs(ub - gb) < mpf("1e-35") * gb and abs(uc - gc) < mpf("1e-35") * gc
            # analytic Jacobian against numerical differentiation of the geometry
            (j11, j12), (j21, j22) = jacobian(design, sa, th, al)
            num = [
                mpmath.diff(lambda x, al=al: _legs_geometric(design, sa, x, al)[0], th),
                mpmath.diff(lambda y, th=th: _legs_geometric(design, sa, th, y)[0], al),
                mpmath.diff(lambda x, al=al: _legs_geometric(design, sa, x, al)[1], th),
                mpmath.diff(lambda y, th=th: _legs_geometric(design, sa, th, y)[1], al),
            ]
            for an, nu in zip((j11, j12, j21, j22), num):
                assert abs(an - nu) < mpf("1e-25") * (1 + abs(nu))
            # K = grad(detJ) . (-J12, J11), gradient of detJ by numerical differentiation
            gth = mpmath.diff(lambda x, al=al: det_j(design, sa, x, al), th)
            gal = mpmath.diff(lambda y, th=th: det_j(design, sa, th, y), al)
            k1 = gth * (-j12) + gal * j11
            k2 = gth * (-j22) + gal * j21
            assert abs(cusp_function(design, sa, th, al, row=1) - k1) < mpf("1e-22") * (1 + abs(k1))
            assert abs(cusp_function(design, sa, th, al, row=2) - k2) < mpf("1e-22") * (1 + abs(k2))
            # leg angles: directions of O_k - K
            ta, tb, tc, ad = leg_angles(design, sa, th, al)
            assert abs(ta - mpmath.degrees(th)) < 1e-30 or abs(abs(ta - mpmath.degrees(th)) - 360) < 1e-30
            assert -180 < tb <= 180 and -180 < tc <= 180 and -180 < ad <= 180


def test_numpy_versions_agree_with_mpmath() -> None:
    rng = np.random.default_rng(2)
    th = rng.uniform(-math.pi, math.pi, 50)
    al = rng.uniform(-math.pi, math.pi, 50)
    ub, uc = leg_map_np(SIX, 15, th, al)
    dj = det_j_np(SIX, 15, th, al)
    k1 = pr.cusp_function_np(SIX, 15, th, al, row=1)
    with mp.workdps(30):
        for i in range(50):
            mb, mc = leg_map(SIX, 15, th[i], al[i])
            assert ub[i] == pytest.approx(_f(mb), rel=1e-12) and uc[i] == pytest.approx(_f(mc), rel=1e-12)
            assert dj[i] == pytest.approx(_f(det_j(SIX, 15, th[i], al[i])), rel=1e-9, abs=1e-6)
            assert k1[i] == pytest.approx(_f(cusp_function(SIX, 15, th[i], al[i])), rel=1e-8, abs=1e-3)


def test_angle_conventions() -> None:
    with mp.workdps(30):
        assert pr._deg(-mp.pi) == 180
        assert pr._deg(mp.pi) == 180
        assert pr._deg(mpf(0)) == 0 and str(pr._deg(-mpf(0))) == "0.0"
        assert pr._deg(3 * mp.pi / 2) == -90
    assert torus_distance((math.pi - 1e-3, 0.0), (-math.pi + 1e-3, 0.0)) == pytest.approx(2e-3)
    assert match_posture([(0.0, 0.0), (3.1, -3.1), (1.0, 1.0)], (-3.1, 3.1)) == 1


def test_singular_contours_lie_on_the_singular_set() -> None:
    lines = singular_contours(GENERAL, 3, n=256)
    assert lines
    pts = np.concatenate(lines)
    assert np.all(np.abs(pts) <= math.pi + 1e-12)
    bj, cj = pr._jets_np(GENERAL, 3, pts[:, 0], pts[:, 1], 2)
    dj = pr._det_jet(bj, cj)
    dist = np.abs(dj[(0, 0)]) / np.hypot(dj[(1, 0)], dj[(0, 1)])  # first-order distance to {detJ = 0}
    h = 2 * math.pi / 256
    assert float(np.max(dist)) < 0.1 * h  # linear interpolation error is O(h^2)
    closed = [ln for ln in lines if np.allclose(ln[0], ln[-1])]
    open_ = [ln for ln in lines if not np.allclose(ln[0], ln[-1])]
    for ln in open_:  # open lines end on the seams of the square
        for end in (ln[0], ln[-1]):
            assert np.isclose(np.max(np.abs(end)), math.pi)
    assert closed or open_


# --------------------------------------------------------------------------
# forward problem
# --------------------------------------------------------------------------


def _check_postures(design: Design, legs: tuple[object, object, object], postures: list[pr.Posture]) -> None:
    with mp.workdps(60):
        sa = pr._to_mpf(legs[0])
        sb, sc = pr._to_mpf(legs[1]), pr._to_mpf(legs[2])
        for p in postures:
            _, lb, lc = leg_lengths(design, legs[0], p.theta, p.alpha)
            gb, gc = _legs_geometric(design, sa, p.theta, p.alpha)
            assert abs(lb - sb) < TIGHT and abs(lc - sc) < TIGHT
            assert abs(mpmath.sqrt(gb) - sb) < TIGHT and abs(mpmath.sqrt(gc) - sc) < TIGHT
            assert p.residual < TIGHT
            assert abs(p.det_j) > mpf("1e-6")  # generic legs: no singular posture


@pytest.mark.parametrize(
    ("design", "legs", "count"),
    [
        (SIX, (15, 16, 17), 6),
        (GSR, ("14.98", "15.38", 12), 6),
        (PAPER, (2, "7/2", "5/2"), 2),
        (PAPER, ("7/2", 6, "15/2"), 4),
        (GENERAL, ("5/2", 3, "7/2"), 2),
    ],
)
def test_solve_legs_counts_and_residuals(design: Design, legs: tuple[object, object, object], count: int) -> None:
    postures = solve_legs(design, legs)
    assert len(postures) == count
    _check_postures(design, legs, postures)


def test_paper_postures() -> None:
    two = solve_legs(PAPER, (2, "7/2", "5/2"))
    got = sorted((round(_f(p.alpha_deg), 2), round(_f(p.theta_a), 2)) for p in two)
    assert got == [(-19.18, 95.33), (19.18, 60.75)] or got == [(-19.18, 95.32), (19.18, 60.75)]
    four = solve_legs(PAPER, ("7/2", 6, "15/2"))
    assert sorted(round(_f(p.alpha_deg), 2) for p in four) == [-107.36, -17.55, 17.55, 107.36]


def _newton_float_roots(design: Design, legs: tuple[object, object, object], starts: np.ndarray) -> list[tuple[float, float]]:
    """Brute-force Newton from many torus starts (independent of the alpha scan)."""
    sa = float(pr._to_mpf(legs[0]))
    ub, uc = float(pr._to_mpf(legs[1])) ** 2, float(pr._to_mpf(legs[2])) ** 2
    cb, cc = pr._coefs_np(design, sa)
    roots: list[tuple[float, float]] = []
    for x0, y0 in starts:
        x, y, ok = pr._newton_float(cb, cc, ub, uc, float(x0), float(y0), max_step=0.3, maxit=100)
        if ok and all(torus_distance((x, y), r) > 1e-7 for r in roots):
            roots.append((x, y))
    return roots


@pytest.mark.parametrize(("design", "legs"), [(SIX, (15, 16, 17)), (GENERAL, ("5/2", 3, "7/2")), (PAPER, ("7/2", 6, "15/2"))])
def test_solve_legs_complete_against_random_newton(design: Design, legs: tuple[object, object, object]) -> None:
    postures = solve_legs(design, legs)
    starts = np.random.default_rng(3).uniform(-math.pi, math.pi, (300, 2))
    for r in _newton_float_roots(design, legs, starts):
        assert min(torus_distance(r, p.pose) for p in postures) < 1e-6


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.sampled_from([SIX, GENERAL, GSR]),
    st.floats(-math.pi, math.pi),
    st.floats(-math.pi, math.pi),
    st.sampled_from([Fraction(5, 2), Fraction(15), Fraction(7)]),
)
def test_solve_legs_recovers_a_random_pose(design: Design, theta: float, alpha: float, sa: Fraction) -> None:
    with mp.workdps(60):
        _, sb, sc = leg_lengths(design, sa, mpf(theta), mpf(alpha))
        postures = solve_legs(design, (sa, sb, sc))
        assert min(torus_distance((theta, alpha), p.pose) for p in postures) < 1e-12
        # a singular pose is a multiple root: only ~half the digits are then meaningful
        singular = abs(det_j(design, sa, mpf(theta), mpf(alpha))) < mpf("1e-20")
        assert all(p.residual < (mpf("1e-25") if singular else TIGHT) for p in postures)


def test_scale_invariance_of_postures() -> None:
    k = Fraction(7, 3)
    for design, legs in ((SIX, (15, 16, 17)), (GENERAL, (Fraction(5, 2), 3, Fraction(7, 2)))):
        base = solve_legs(design, legs)
        scaled = solve_legs(design.scaled(k), tuple(Fraction(v) * k for v in legs))
        assert len(base) == len(scaled)
        for p, q in zip(base, scaled):
            for x, y in ((p.theta_a, q.theta_a), (p.theta_b, q.theta_b), (p.theta_c, q.theta_c), (p.alpha_deg, q.alpha_deg)):
                assert abs(x - y) < TIGHT
            with mp.workdps(60):
                assert abs(q.det_j - p.det_j * k**4) < mpf("1e-35") * abs(q.det_j)


# --------------------------------------------------------------------------
# cusps
# --------------------------------------------------------------------------


@pytest.fixture(scope="module")
def six_cusps() -> list[pr.Cusp]:
    return pose_cusps(SIX, 15)


@pytest.fixture(scope="module")
def general_cusps() -> list[pr.Cusp]:
    return pose_cusps(GENERAL, 3)


def _check_cusps(design: Design, sa: object, cusps: list[pr.Cusp]) -> None:
    for c in cusps:
        assert c.nondegenerate and c.whitney > mpf("1e-3")
        assert c.residual < TIGHT
        assert abs(det_j(design, sa, c.theta, c.alpha, dps=60)) < mpf("1e-45")
        # both rows give K = 0: the image of the singular curve stops (zero velocity)
        for row in (1, 2):
            assert abs(cusp_function(design, sa, c.theta, c.alpha, row=row, dps=60)) < mpf("1e-40")
        chk = three_postures_nearby(design, sa, c)
        assert len(chk.inside) == 3, c
        assert len(chk.outside) == 1, c


def test_six_mode_cusps(six_cusps: list[pr.Cusp]) -> None:
    assert len(six_cusps) == 6
    _check_cusps(SIX, 15, six_cusps)
    # the cusp used by the continuation test below
    assert any(abs(c.s_b - mpf("14.00296")) < 1e-5 and abs(c.s_c - mpf("6.19513")) < 1e-5 for c in six_cusps)


def test_general_cusps(general_cusps: list[pr.Cusp]) -> None:
    assert len(general_cusps) == 4
    _check_cusps(GENERAL, 3, general_cusps)


@pytest.mark.parametrize("sa", [2, 3])
def test_paper_design_has_no_cusps(sa: int) -> None:
    assert pose_cusps(PAPER, sa) == []


def test_gsr_cusps_pass_self_check() -> None:
    cusps = pose_cusps(GSR, "14.98")
    assert cusps
    _check_cusps(GSR, "14.98", cusps)


def test_cusp_legs_give_a_triple_posture(six_cusps: list[pr.Cusp]) -> None:
    """solve_legs (alpha scan) at the cusp legs finds the cusp pose, singular."""
    for c in six_cusps[:3]:
        postures = solve_legs(SIX, (15, c.s_b, c.s_c))
        d = [torus_distance(c.pose, p.pose) for p in postures]
        i = int(np.argmin(d))
        assert d[i] < 1e-12
        assert abs(postures[i].det_j) < mpf("1e-15")


def test_cusps_scale_invariant(general_cusps: list[pr.Cusp]) -> None:
    k = Fraction(7, 3)
    scaled = pose_cusps(GENERAL.scaled(k), 3 * k)
    assert len(scaled) == len(general_cusps)
    with mp.workdps(60):
        for c, s in zip(general_cusps, scaled):
            assert abs(c.theta_deg - s.theta_deg) < TIGHT and abs(c.alpha_deg - s.alpha_deg) < TIGHT
            assert abs(c.s_b * k - s.s_b) < TIGHT and abs(c.s_c * k - s.s_c) < TIGHT


# --------------------------------------------------------------------------
# shared orientation
# --------------------------------------------------------------------------


@pytest.fixture(scope="module")
def six_shared() -> list[pr.SharedOrientationPoint]:
    return shared_orientation_points(SIX, 15)


def test_six_mode_shared_orientation_points(six_shared: list[pr.SharedOrientationPoint]) -> None:
    pts = six_shared
    assert len(pts) == 4
    # two pairs of equal orientation
    assert abs(pts[0].alpha - pts[1].alpha) < TIGHT and abs(pts[2].alpha - pts[3].alpha) < TIGHT
    assert abs(pts[1].alpha - pts[2].alpha) > 0.1
    assert [round(_f(p.alpha_deg), 2) for p in pts] == [1.70, 1.70, 50.34, 50.34]
    # loose comparison with the independent Groebner values quoted in the brief
    groebner = [(14.0032, 6.4880), (15.9342, 27.7716), (0.9729, 4.0247), (25.0803, 22.5080)]
    for p in pts:
        assert min(abs(_f(p.s_b) - gb) + abs(_f(p.s_c) - gc) for gb, gc in groebner) < 1e-3
    with mp.workdps(60):
        for p in pts:
            assert p.residual < TIGHT
            assert abs(det_j(SIX, 15, p.theta, p.alpha)) < mpf("1e-40")
            assert abs(p.det_j_twin) > 1  # the twin is a regular posture
            assert abs(mpmath.sin((p.theta_twin - p.theta) / 2)) > mpf("1e-3")
            assert leg_map(SIX, 15, p.theta_twin, p.alpha)[0] == pytest.approx(leg_map(SIX, 15, p.theta, p.alpha)[0], rel=1e-50)
            lb = leg_lengths(SIX, 15, p.theta_twin, p.alpha)
            assert abs(lb[1] - p.s_b) < TIGHT and abs(lb[2] - p.s_c) < TIGHT


def _alpha_star(design: Design) -> list[mpf]:
    """Orientations where two postures can share an orientation, found by a scan.

    Two postures with the same alpha and legs need the two leg equations at
    that alpha to depend on theta through the same function, i.e. the linear
    system of the loop equations is singular: Im(conj(w_b) w_c) = 0.
    """

    def g(al: mpf) -> mpf:
        e = mpmath.expj(al)
        wb = (design.b - design.a).to_mpc() * e + (design.A - design.B).to_mpc()
        wc = (design.c - design.a).to_mpc() * e + (design.A - design.C).to_mpc()
        return (mpmath.conj(wb) * wc).imag

    grid = np.linspace(-math.pi, math.pi, 2001)
    vals = [g(mpf(float(x))) for x in grid]
    return [mpmath.findroot(g, (mpf(float(grid[i])), mpf(float(grid[i + 1]))), solver="anderson") for i in range(2000) if vals[i] * vals[i + 1] < 0]


@pytest.mark.parametrize(("design", "sa"), [(SIX, 15), (GSR, "14.98"), (GENERAL, 3)])
def test_shared_orientation_complete_on_alpha_star_lines(design: Design, sa: object) -> None:
    """Every singular posture on an alpha* line with a distinct twin is reported, and nothing else."""
    pts = shared_orientation_points(design, sa)
    with mp.workdps(40):
        stars = _alpha_star(design)
        for p in pts:
            assert min(abs(pr._wrap(p.alpha - s)) for s in stars) < mpf("1e-30")
        expected = 0
        th = np.linspace(-math.pi, math.pi, 100001)
        for s in stars:
            v = det_j_np(design, sa, th, float(s))
            for i in np.nonzero(np.sign(v[:-1]) != np.sign(v[1:]))[0]:
                t = mpmath.findroot(lambda x, s=s: det_j(design, sa, x, s), (mpf(th[i]), mpf(th[i + 1])), solver="anderson")
                ub0 = leg_map(design, sa, t, s)[0]
                # a distinct twin exists iff theta is not an extremum of u_b(., alpha*)
                if abs(mpmath.diff(lambda x, s=s: leg_map(design, sa, x, s)[0], t)) > mpf("1e-20") * ub0:
                    expected += 1
        assert len(pts) == expected


def test_solve_legs_at_shared_point_finds_the_twins(six_shared: list[pr.SharedOrientationPoint]) -> None:
    p = six_shared[0]
    postures = solve_legs(SIX, (15, p.s_b, p.s_c))
    at_star = [q for q in postures if q.degenerate_orientation]
    assert len(at_star) == 2
    assert min(torus_distance(q.pose, (p.theta, p.alpha)) for q in at_star) < 1e-30
    assert min(torus_distance(q.pose, (p.theta_twin, p.alpha)) for q in at_star) < 1e-30
    for q in postures:
        assert q.residual < TIGHT


# --------------------------------------------------------------------------
# continuation around a cusp: non-singular assembly-mode change
# --------------------------------------------------------------------------


def test_circle_around_cusp_changes_assembly_mode(six_cusps: list[pr.Cusp]) -> None:
    cusp = min(six_cusps, key=lambda c: abs(c.s_b - 14.00296) + abs(c.s_c - 6.19513))
    wedge = three_postures_nearby(SIX, 15, cusp).wedge_direction
    phi0 = math.atan2(wedge[1], wedge[0])
    r = 1 / 50
    cb, cc = _f(cusp.s_b), _f(cusp.s_c)
    n = 400
    path = [(cb + r * math.cos(phi0 + 2 * math.pi * k / n), cc + r * math.sin(phi0 + 2 * math.pi * k / n)) for k in range(n)]
    path.append(path[0])
    start = solve_legs(SIX, (15, *path[0]))
    opposite = solve_legs(SIX, (15, *path[n // 2]))
    assert len(start) == len(opposite) + 2  # the circle starts inside the wedge
    results = [continue_posture(SIX, 15, path, p) for p in start]
    lost = [i for i, res in enumerate(results) if res.lost]
    changed = [i for i, res in enumerate(results) if not res.lost and match_posture(start, res.end) != i]
    same = [i for i, res in enumerate(results) if not res.lost and match_posture(start, res.end) == i]
    assert len(lost) == 2 and len(changed) == 1 and len(same) == len(start) - 3
    # the two lost postures meet each other at the same fold crossing
    a, b = (results[i].lost_at for i in lost)
    assert a is not None and b is not None and math.dist(a, b) < 1e-6
    assert all(results[i].min_sigma < 1e-4 for i in lost)
    # the mode change is non-singular: detJ keeps its sign and stays away from zero
    i = changed[0]
    res = results[i]
    j = match_posture(start, res.end)
    assert not res.det_sign_changed and res.min_sigma > 1e-3
    assert mpmath.sign(start[i].det_j) == mpmath.sign(start[j].det_j)
    assert torus_distance(res.end, start[j].pose) < 1e-30
    for k in same:
        assert not results[k].det_sign_changed
        assert torus_distance(results[k].end, start[k].pose) < 1e-30


def test_continuation_on_a_straight_path_matches_solve_legs() -> None:
    legs0, legs1 = (16, 17), (Fraction(33, 2), Fraction(35, 2))
    start = solve_legs(SIX, (15, *legs0))
    end = solve_legs(SIX, (15, *legs1))
    assert len(start) == len(end) == 6
    targets = set()
    for p in start:
        res = continue_posture(SIX, 15, [legs0, legs1], p)
        assert not res.lost and not res.det_sign_changed
        j = match_posture(end, res.end)
        assert torus_distance(res.end, end[j].pose) < 1e-30
        assert mpmath.sign(end[j].det_j) == mpmath.sign(p.det_j)
        targets.add(j)
    assert len(targets) == 6


# --------------------------------------------------------------------------
# resolution (slow)
# --------------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize(("design", "sa", "cusps", "shared"), [(SIX, 15, 6, 4), (GENERAL, 3, 4, 0), (GSR, "14.98", 6, 4)])
def test_counts_stable_under_grid_refinement(design: Design, sa: object, cusps: int, shared: int) -> None:
    for n in (512, 2048):
        assert len(pose_cusps(design, sa, n=n)) == cusps
        assert len(shared_orientation_points(design, sa, n=n)) == shared
