"""Boxes of poses proven by Krawczyk tests on the leg equations: the proofs behind a tracked posture.

A posture of the legs ``(s_a, s_b, s_c)`` is a solution ``x = (theta, alpha)``
of the leg equations ``F(x) = u`` of a :class:`~rpr3.singular.pose.PoseSystem`,
``F = (u_b, u_c)`` and ``u = (s_b**2, s_c**2)``.  The tracking of
:mod:`rpr3.singular.track` rests on three kinds of box, each proven in ball
arithmetic by a Krawczyk test (with ``Y`` the inverse of the midpoint
Jacobian, ``K = m - Y F(m) + (I - Y J(X)) (X - m)`` strictly inside ``X``
proves exactly one solution in ``X`` and ``J`` regular on all of ``X``):

* **a posture**: a small box around a Newton point that holds exactly one
  solution of ``F = u`` (:func:`posture_box`);
* **a tube**: a box that holds exactly one solution for *every* ``u`` of a
  box of leg squares, with a proven lower bound of ``|det J|`` over it
  (:func:`leg_krawczyk`), so the posture cannot meet another inside it;
* **a fold**: a box of ``(theta, alpha, lam)`` that holds the one regular
  solution of ``F = u(lam)``, ``det J = 0`` along a piece of a path of legs
  (:func:`fold_box`).

Newton's method (:func:`leg_newton`) only proposes centres; whether a ball
lies inside another is decided exactly by arb (:func:`box_inside`), never by
comparing rounded end points.

Examples
--------
>>> import math
>>> from fractions import Fraction
>>> from flint import arb, ctx
>>> from rpr3.certify.postures import solve
>>> from rpr3.core.designs import GENERAL_GEOMETRY
>>> from rpr3.singular.pose import pose_system
>>> system = pose_system(3, geometry=GENERAL_GEOMETRY)
>>> p = solve((Fraction(3), Fraction(5), Fraction(3)), geometry=GENERAL_GEOMETRY).postures[0]
>>> with ctx.workprec(128):
...     u = [arb(25), arb(9)]
...     x = leg_newton(system, [arb(math.radians(p.theta_a)), arb(math.radians(p.alpha))], u)
...     box = posture_box(system, x, u)
>>> box is not None and all(b.rad() < 2.0**-60 for b in box)
True
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from flint import arb, arb_mat, ctx

from .paths import Piece
from .pose import PoseSystem
from .trig import Powers

__all__ = [
    "leg_jacobian",
    "midpoint_matrix",
    "leg_newton",
    "leg_krawczyk",
    "same_turn",
    "ball_box",
    "box_inside",
    "posture_box",
    "fold_box",
]


def _values(system: PoseSystem, x: Sequence[arb], u: Sequence[arb]) -> list[arb]:
    pw = Powers(x[0], x[1], 1)
    return [f.at(pw) - v for f, v in zip(system.legs, u)]


def leg_jacobian(system: PoseSystem, x: Sequence[arb]) -> arb_mat:
    """``J = d(u_b, u_c) / d(theta, alpha)`` enclosed over the balls ``x = (theta, alpha)``.

    Parameters
    ----------
    system : PoseSystem
    x : sequence of two arb
        A posture, or a box of postures.
    """
    pw = Powers(x[0], x[1], 1)
    j = [f.at(pw) for f in system.jacobian]
    return arb_mat([[j[0], j[1]], [j[2], j[3]]])


def midpoint_matrix(m: arb_mat) -> arb_mat:
    """The exact midpoints of the entries of ``m`` (radius zero): a preconditioner, not an enclosure.

    Examples
    --------
    >>> m = midpoint_matrix(arb_mat([[arb(1, 0.5), arb(2)]]))
    >>> [(float(m[0, j]), m[0, j].rad() == 0) for j in range(2)]
    [(1.0, True), (2.0, True)]
    """
    return arb_mat([[m[i, j].mid() for j in range(m.ncols())] for i in range(m.nrows())])


def leg_newton(system: PoseSystem, x: Sequence[arb], u: Sequence[arb], steps: int = 40) -> list[arb] | None:
    """Newton's method on midpoints for ``F(x) = u`` (a guess for the proofs; nothing decided from it).

    Parameters
    ----------
    system : PoseSystem
    x : sequence of two arb
        The start ``(theta, alpha)``; only the midpoints are used.
    u : sequence of two arb
        The leg squares ``(s_b**2, s_c**2)``; only the midpoints are used.
    steps : int
        The most iterations.

    Returns
    -------
    list of two arb, or None
        Exact points (radius zero); None when the midpoint Jacobian is singular,
        a step is not finite or longer than 4 radians (the guess left its posture).
    """
    x = [v.mid() for v in x]
    u = [v.mid() for v in u]
    tiny = 2.0 ** (-ctx.prec + 20)
    for _ in range(steps):
        f = arb_mat([[v.mid()] for v in _values(system, x, u)])
        try:
            step = midpoint_matrix(leg_jacobian(system, x)).solve(f)
        except ZeroDivisionError:
            return None
        x = [(x[i] - step[i, 0]).mid() for i in range(2)]
        size = max(abs(float(step[i, 0].mid())) for i in range(2))
        if not math.isfinite(size) or size > 4:
            return None
        if size <= tiny:
            return x
    return x


def leg_krawczyk(system: PoseSystem, centre: Sequence[arb], radius: Sequence[float], u: Sequence[arb]) -> float | None:
    """Prove one solution of ``F(x) = u`` in ``centre +/- radius`` for every ``u`` of the balls; None if not proven.

    Returns a proven lower bound of ``|det J|`` over the box: with ``Y`` the
    inverse of the midpoint Jacobian, ``det J(x) = det(Y J(x)) / det Y``, and
    ``det(Y J(x))`` is enclosed over the whole box (``Y J(box)`` is close to ``I``).

    Parameters
    ----------
    system : PoseSystem
    centre : sequence of two arb
        The box's centre is its midpoints.
    radius : sequence of two float
        Half-widths in ``theta`` and ``alpha``.
    u : sequence of two arb
        The leg squares; a wide ball makes the test parametric (a tube).
    """
    m = [v.mid() for v in centre]
    box = [arb(v, r) for v, r in zip(m, radius)]
    try:
        y = midpoint_matrix(midpoint_matrix(leg_jacobian(system, m)).inv())
    except ZeroDivisionError:
        return None
    fm = arb_mat([[v] for v in _values(system, m, u)])
    e = arb_mat([[1, 0], [0, 1]]) - y * leg_jacobian(system, box)
    k = arb_mat([[v] for v in m]) - y * fm + e * arb_mat([[b - v] for b, v in zip(box, m)])
    if not box_inside([k[0, 0], k[1, 0]], box):
        return None
    near_one = (1 - e[0, 0]) * (1 - e[1, 1]) - e[0, 1] * e[1, 0]
    det_y = (y[0, 0] * y[1, 1] - y[0, 1] * y[1, 0]).abs_upper()
    return float((near_one.abs_lower() / det_y).lower())


def same_turn(box: Sequence[arb], reference: Sequence[arb]) -> list[arb]:
    """``box`` moved by whole turns (exactly) to the branch of the angles of ``reference``.

    Examples
    --------
    >>> moved = same_turn([arb(7)], [arb(1)])
    >>> moved[0].overlaps(7 - 2 * arb.pi()), moved[0].overlaps(arb(7))
    (True, False)
    """
    two_pi = 2 * arb.pi()
    turns = [round(float((r.mid() - b.mid()) / two_pi)) for b, r in zip(box, reference)]
    return [b + k * two_pi for b, k in zip(box, turns)]


def ball_box(centre: Sequence[arb], radius: Sequence[float]) -> list[arb]:
    """The box ``mid(centre) +/- radius``, one ball per coordinate."""
    return [arb(v.mid(), r) for v, r in zip(centre, radius)]


def box_inside(inner: Sequence[arb], outer: Sequence[arb]) -> bool:
    """Each ball of ``inner`` in the interior of ``outer``'s, decided exactly by arb (no rounded end points).

    Examples
    --------
    >>> box_inside([arb(0, 1)], [arb(0, 2)]), box_inside([arb(0, 2)], [arb(0, 2)])
    (True, False)
    """
    return all(b.contains_interior(a) for a, b in zip(inner, outer))


def posture_box(system: PoseSystem, x: Sequence[arb], u: Sequence[arb], bits: int = 0) -> list[arb] | None:
    """A box around ``x`` (radius ``2**-bits``, default half the precision) proven to hold one solution of ``F = u``.

    None when :func:`leg_krawczyk` proves nothing on it.
    """
    r = [2.0 ** -(bits or ctx.prec // 2)] * 2
    return ball_box(x, r) if leg_krawczyk(system, x, r, u) is not None else None


def fold_box(system: PoseSystem, piece: Piece, x: Sequence[arb], lam: float) -> tuple[arb, arb, arb] | None:
    """``(theta, alpha, lam)`` balls of the unique regular fold near the posture, by Newton and Krawczyk in 3-D.

    The system is ``F(theta, alpha) = u(lam)``, ``det J = 0`` along ``piece``
    (its leg squares ``u(lam)``), started from the posture ``x`` at ``lam``.

    Returns
    -------
    tuple of three arb, or None
        Balls of radius ``2**(-prec/3)`` around the Newton point, once a
        Krawczyk box around it (that also reaches the posture) is proven to
        hold exactly one regular solution; None when no such box is proven or
        the fold lies outside the piece.
    """
    pd = (system.det.d_theta(), system.det.d_alpha())

    def f(v: Sequence[arb]) -> list[arb]:
        pw = Powers(v[0], v[1], 2)
        u = piece.squares(v[2])
        return [system.legs[0].at(pw) - u[0], system.legs[1].at(pw) - u[1], system.det.at(pw)]

    def jac(v: Sequence[arb]) -> arb_mat:
        pw = Powers(v[0], v[1], 2)
        j = [g.at(pw) for g in system.jacobian]
        r = piece.rates(v[2])
        return arb_mat([[j[0], j[1], -r[0]], [j[2], j[3], -r[1]], [pd[0].at(pw), pd[1].at(pw), arb(0)]])

    v = [x[0].mid(), x[1].mid(), arb(lam)]
    for _ in range(60):
        try:
            step = midpoint_matrix(jac(v)).solve(arb_mat([[w.mid()] for w in f(v)]))
        except ZeroDivisionError:
            return None
        v = [(v[i] - step[i, 0]).mid() for i in range(3)]
        if max(abs(float(step[i, 0].mid())) for i in range(3)) < 2.0 ** (-ctx.prec + 20):
            break
    if not -1e-9 <= float(v[2]) <= 1 + 1e-9:
        return None
    reach = [abs(float((v[i] - x[i].mid()).mid())) for i in range(2)] + [abs(float(v[2]) - lam)]
    for scale in (2.0, 8.0):
        # one radius for the three coordinates: the lam-width of a fold's box has to hold the
        # quadratic turn of the solution curve, not only the distance in lam to the last posture
        radius = [scale * max(*reach, 2.0 ** (-ctx.prec // 3))] * 3
        m = v
        box = [arb(w, r) for w, r in zip(m, radius)]
        try:
            y = midpoint_matrix(midpoint_matrix(jac(m)).inv())
        except ZeroDivisionError:
            return None
        k = (
            arb_mat([[w] for w in m])
            - y * arb_mat([[w] for w in f(m)])
            + (arb_mat([[int(i == j) for j in range(3)] for i in range(3)]) - y * jac(box))
            * arb_mat([[b - w] for b, w in zip(box, m)])
        )
        if box_inside([k[i, 0] for i in range(3)], box):
            tight = 2.0 ** (-ctx.prec // 3)  # the Newton point is far closer to the fold than the proven box
            return arb(m[0], tight), arb(m[1], tight), arb(m[2], tight)
    return None
