"""Cusps at a fixed first leg: the postures where three assembly modes coalesce, all of them, proven.

Everything is decided on *postures*, points ``(theta, alpha)`` of the pose
torus (:mod:`rpr3.singular.pose`), not on roots of an eliminant.

**Cusps.**  A posture is singular where ``det J = 0`` for the leg map
``F = (u_b, u_c)``; there ``J`` has rank one and a kernel vector
``v = (-J12, J11)`` (from row b; from row c where row b vanishes).  A cusp is a
point of the singular curve at which ``v`` is tangent to it,
``K = grad(det J) . v = 0``, with first-order contact.  Every real solution of
``det J = K = 0`` is found and proven by :func:`~rpr3.singular.pose.torus_roots`;
a solution is a cusp when

* the Krawczyk test proved it a *regular* solution of ``(det J, K)``: then
  ``grad(det J) != 0`` (the singular curve is smooth there) and ``K`` has a
  simple zero along it, which with ``v`` tangent is Whitney's condition for a
  cusp of a map of the plane: near it ``F`` is ``(x, y**3 + x y)`` in local
  coordinates, so three postures meet there, and two on the other side;
* the row of ``J`` that gave ``v`` is proven nonzero (otherwise ``K`` vanishes
  for no geometric reason: such points are re-examined with the other row and
  dropped when that ``K`` is proven nonzero);
* both legs are proven positive.

A candidate that is not a regular solution (a point where the singular curve
crosses itself in pose space) is dropped only when it is proven not to be a
triple posture: its other-row ``K`` is nonzero, or the design admits no posture
of multiplicity three at all (the real Cayley form of the eliminant is a
polynomial in ``tau**2`` of degree at most two and the position system is
regular at every real orientation, as for platforms similar to the base).  Any
other undecided candidate raises :class:`~rpr3.errors.CertificationError`;
so the list is complete.

**Shared orientations.**  Where the two base-side vectors ``(k - a) cis(alpha)
- (K - A)`` are parallel (:attr:`~rpr3.singular.pose.PoseSystem.degenerate`,
at most two real orientations of a design), the linear part of the position
system is singular and every leg triple reachable there has *two* postures with
that orientation, mirror images across the direction of ``v_b``.  Where one of
them is a fold (``det J = 0``), the eliminant has a triple root (a double root
for the fold, a simple one for its twin), which an eliminant-based search
reports as a cusp.  :func:`shared_orientations` finds those points exactly as
solutions of ``(det J, degenerate) = 0`` and proves the twin distinct; they are
not cusps, and the singular curve is smooth there.

Examples
--------
>>> from rpr3.core.designs import SIX_MODE_GEOMETRY
>>> points = singular_points(15, geometry=SIX_MODE_GEOMETRY)
>>> len(points.cusps), len(points.shared_orientation)
(6, 4)
>>> cusps(2)   # the paper's design: no posture of multiplicity three, at any s_a
[]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache
from typing import Any

from flint import acb, arb, ctx

from ..certify.isolate import excludes_zero
from ..certify.roots import round_ball
from ..core.angles import degrees_ball, normalize_degrees
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry
from ..core.numbers import positive_rational
from ..errors import CertificationError, InputError
from .curve import cayley_form
from .pose import (
    PoseSystem,
    TorusRoot,
    alpha_roots,
    krawczyk,
    newton,
    pose_system,
    tighten,
    torus_roots,
)
from .trig import Powers

__all__ = ["Cusp", "SharedOrientation", "SingularPoints", "singular_points", "cusps", "shared_orientations"]

#: Bits of the final refinement: every reported float is correctly rounded from enclosures this tight, or its
#: error is bounded by ``enclosure_radius``.
_REPORT_PREC = 256


@dataclass(frozen=True)
class Cusp:
    """A cusp at fixed ``s_a``: three postures coalesce into this one.

    Attributes
    ----------
    sa : Fraction
        The fixed first leg, exactly.
    sb, sc : float
        The other two legs.
    alpha, theta_a : float
        The posture: orientation and leg a's direction, degrees in ``(-180, 180]``.
    multiplicity : int
        Three.
    enclosure_radius : float
        A proven bound on the error of ``sb``, ``sc`` (units of length) and of the
        angles (degrees).
    theta, orientation : flint.arb
        The proven box of the posture (radians).
    """

    sa: Fraction
    sb: float
    sc: float
    alpha: float
    theta_a: float
    multiplicity: int = 3
    enclosure_radius: float = 0.0
    theta: arb = field(default_factory=arb, compare=False, repr=False)
    orientation: arb = field(default_factory=arb, compare=False, repr=False)

    def to_dict(self) -> dict[str, Any]:
        """The JSON of one cusp in ``python -m rpr3 cusps --json``."""
        return {
            "sb": self.sb,
            "sc": self.sc,
            "alpha": self.alpha,
            "theta_a": self.theta_a,
            "multiplicity": self.multiplicity,
            "enclosure_radius": self.enclosure_radius,
        }


@dataclass(frozen=True)
class SharedOrientation:
    """A fold posture and a second posture with the same legs and the same orientation (not a cusp).

    Attributes
    ----------
    sa : Fraction
    sb, sc : float
        The legs.
    alpha : float
        The shared orientation (degrees).
    theta_a : float
        Leg a's direction at the fold posture (degrees).
    theta_a_twin : float
        Leg a's direction at the other posture (degrees), proven regular (``det J != 0``).
    enclosure_radius : float
        A proven bound on the error of every number above.
    """

    sa: Fraction
    sb: float
    sc: float
    alpha: float
    theta_a: float
    theta_a_twin: float
    enclosure_radius: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """The JSON of one point in ``"shared_orientation"`` of ``python -m rpr3 cusps --json``."""
        return {
            "sb": self.sb,
            "sc": self.sc,
            "alpha": self.alpha,
            "theta_a": self.theta_a,
            "theta_a_twin": self.theta_a_twin,
            "enclosure_radius": self.enclosure_radius,
        }


@dataclass(frozen=True)
class SingularPoints:
    """The cusps and the shared-orientation points of one design at one ``s_a``, each list sorted by ``(sb, sc)``."""

    sa: Fraction
    geometry: Geometry
    cusps: tuple[Cusp, ...]
    shared_orientation: tuple[SharedOrientation, ...]

    def to_dict(self) -> dict[str, Any]:
        """``{"sa", "count", "cusps", "shared_orientation"}`` (``sa`` as an exact rational string)."""
        return {
            "sa": str(self.sa),
            "count": len(self.cusps),
            "cusps": [c.to_dict() for c in self.cusps],
            "shared_orientation": [s.to_dict() for s in self.shared_orientation],
        }


def singular_points(sa: object, *, geometry: object = PAPER_GEOMETRY) -> SingularPoints:
    """Every cusp and every shared-orientation point at the first leg ``sa``, proven (see the module docstring).

    Raises
    ------
    InputError
        For an invalid ``sa`` or geometry, or a design that is singular at
        every posture or at every orientation (nothing isolated to report).
    CertificationError
        If a candidate is neither excluded nor proven.
    """
    return _singular_points(positive_rational(sa, "s_a"), as_geometry(geometry))


def cusps(sa: object, *, geometry: object = PAPER_GEOMETRY) -> list[Cusp]:
    """The cusps at ``sa`` (three postures coalescing), proven and complete; see :func:`singular_points`."""
    return list(singular_points(sa, geometry=geometry).cusps)


def shared_orientations(sa: object, *, geometry: object = PAPER_GEOMETRY) -> list[SharedOrientation]:
    """The shared-orientation points at ``sa`` (fold plus twin posture); see :func:`singular_points`."""
    return list(singular_points(sa, geometry=geometry).shared_orientation)


@lru_cache(maxsize=64)
def _singular_points(sa: Fraction, geometry: Geometry) -> SingularPoints:
    system = pose_system(sa, geometry=geometry)
    if not system.det.terms:
        raise InputError("every posture of this design is singular (det J vanishes identically)")
    if not system.degenerate.terms:
        raise InputError("the position system of this design is singular at every orientation")
    found = [_cusp(system, r) for r in _cusp_roots(system)]
    shared = [_shared(system, r) for r in _shared_roots(system)]
    return SingularPoints(
        sa,
        geometry,
        tuple(sorted((c for c in found if c is not None), key=lambda c: (c.sb, c.sc, c.alpha))),
        tuple(sorted((s for s in shared if s is not None), key=lambda s: (s.sb, s.sc, s.alpha))),
    )


def _row_nonzero(system: PoseSystem, row: int, pw: Powers) -> bool:
    j = system.jacobian
    return any(excludes_zero(f.at(pw)) for f in (j[2 * row], j[2 * row + 1]))


def _cusp_roots(system: PoseSystem) -> list[TorusRoot]:
    """The proven cusps among the solutions of ``det J = K_b = 0`` (module docstring)."""
    kb, kc = system.kernel
    roots, undecided = torus_roots((system.det, kb), what="cusp condition")
    out = []
    for r in roots:
        with ctx.workprec(256):
            pw = Powers(r.theta, r.alpha)
            if _row_nonzero(system, 0, pw):
                out.append(r)
                continue
            if excludes_zero(kc.at(pw)):
                continue  # row b vanishes: K_b = 0 says nothing, and K_c != 0
            x = newton((system.det, kc), r.theta, r.alpha)
            box = None if x is None else krawczyk((system.det, kc), x, arb(2) ** -100)
            if box is None or not _row_nonzero(system, 1, Powers(*box)):
                raise CertificationError(_where("a cusp candidate whose kernel is not decided", r))
            out.append(TorusRoot(box[0], box[1], r.chart))
    for r in undecided:
        with ctx.workprec(1024):
            pw = Powers(r.theta, r.alpha)
            if excludes_zero(kc.at(pw)):
                continue
            rank_zero = not (_row_nonzero(system, 0, pw) or _row_nonzero(system, 1, pw))
        if not _no_triple_postures(system.sa, system.geometry):
            what = (
                "a posture where J may vanish entirely (all joints on one line?)"
                if rank_zero
                else "a point where the singular curve crosses itself in pose space"
            )
            raise CertificationError(_where(what + ", whose multiplicity is not decided", r))
    return out


def _shared_roots(system: PoseSystem) -> list[TorusRoot]:
    roots, undecided = torus_roots((system.det, system.degenerate), what="shared-orientation condition")
    if undecided:
        raise CertificationError(_where("an undecided fold at a singular orientation", undecided[0]))
    return roots


def _where(what: str, r: TorusRoot) -> str:
    return f"{what} near theta_a = {float(degrees_ball(r.theta).mid()):.6f}, alpha = " + (
        f"{float(degrees_ball(r.alpha).mid()):.6f} degrees"
    )


@lru_cache(maxsize=64)
def _no_triple_postures(sa: Fraction, geometry: Geometry) -> bool:
    """Whether no posture of the design can have multiplicity exactly three (an exact argument).

    The real Cayley form ``R(tau)`` of the eliminant (leg-free factors
    removed; its real roots are the circle roots of ``S`` other than ``t = 1``)
    is then ``Q(tau**2)`` with ``deg Q <= 2``: a root ``tau_0 != 0`` has the
    multiplicity of ``tau_0**2`` in ``Q``, at most two, and ``tau = 0`` or
    ``oo`` have even multiplicity; with the position system regular at every
    real orientation (``degenerate`` has no real zero) a posture's multiplicity
    is that of its orientation's root.
    """
    R = cayley_form(geometry)
    if any(m[0] % 2 for m in R.monoms()) or R.degrees()[0] > 4:
        return False
    return not alpha_roots(pose_system(sa, geometry=geometry).degenerate)


def _report(x: arb) -> tuple[float, float]:
    """``(float, error bound)``: the correctly rounded value when it can be told, else the midpoint."""
    value = round_ball(x)
    if value is None:
        value = float(x.mid()) + 0.0
    return value, float((x - value).abs_upper())


def _legs(system: PoseSystem, pw: Powers) -> tuple[arb, arb]:
    ub, uc = (f.at(pw) for f in system.legs)
    if not (ub > 0 and uc > 0):
        raise CertificationError("a singular point whose leg lengths are not proven positive")
    return ub.sqrt(), uc.sqrt()


def _cusp(system: PoseSystem, root: TorusRoot) -> Cusp | None:
    polys = (system.det, system.kernel[0])
    with ctx.workprec(_REPORT_PREC):
        fine = tighten(polys, root, _REPORT_PREC) if _row_nonzero(system, 0, Powers(root.theta, root.alpha)) else root
        pw = Powers(fine.theta, fine.alpha)
        sb, sc = _legs(system, pw)
        values = [_report(v) for v in (sb, sc, degrees_ball(fine.alpha), degrees_ball(fine.theta))]
    radius = max(e for _, e in values)
    (b, _), (c, _), (alpha, _), (theta, _) = values
    return Cusp(
        system.sa,
        b,
        c,
        normalize_degrees(alpha),
        normalize_degrees(theta),
        3,
        math.nextafter(radius, math.inf),
        fine.theta,
        fine.alpha,
    )


def _shared(system: PoseSystem, root: TorusRoot) -> SharedOrientation | None:
    """The shared-orientation point of a fold at a singular orientation; None where the twins coincide."""
    polys = (system.det, system.degenerate)
    with ctx.workprec(_REPORT_PREC):
        fine = tighten(polys, root, _REPORT_PREC)
        pw = Powers(fine.theta, fine.alpha)
        # the fibre at this orientation: u_b - u_a is 2 s_a Re(cis(theta) conj(v_b)) plus a constant, so the
        # twin mirrors cis(theta) across the direction of v_b (or of v_c, parallel to it, when v_b = 0)
        v = system.base_side(1, pw)
        if not (v.real.abs_lower() > 0 or v.imag.abs_lower() > 0):
            v = system.base_side(2, pw)
        x = pw.x[1]
        if not excludes_zero((x * v.conjugate()).imag):
            endpoint = _arg(v)
            for e in (endpoint, endpoint + arb.pi()):
                if _contains_mod_2pi(root.theta, e):
                    return None  # the end of the segment of reachable legs: both postures are this one
            raise CertificationError(_where("a fold at a singular orientation whose twin is not decided", root))
        twin = (v / v.conjugate()) * x.conjugate()
        twin_theta = _arg(twin)
        det_twin = system.det.at(Powers(twin_theta, fine.alpha))
        if not excludes_zero(det_twin):
            raise CertificationError(_where("a shared-orientation twin whose regularity is not decided", root))
        sb, sc = _legs(system, pw)
        values = [
            _report(w) for w in (sb, sc, degrees_ball(fine.alpha), degrees_ball(fine.theta), degrees_ball(twin_theta))
        ]
    radius = max(e for _, e in values)
    (b, _), (c, _), (alpha, _), (theta, _), (theta2, _) = values
    return SharedOrientation(
        system.sa,
        b,
        c,
        normalize_degrees(alpha),
        normalize_degrees(theta),
        normalize_degrees(theta2),
        math.nextafter(radius, math.inf),
    )


def _arg(z: acb) -> arb:
    """``arg z`` as a ball (continuous for balls off the negative real axis; callers reduce angles mod 2 pi)."""
    if z.real > 0 or z.imag > 0 or z.imag < 0:
        return z.arg()
    return (-z).arg() + arb.pi()


def _contains_mod_2pi(box: arb, angle: arb) -> bool:
    two_pi = 2 * arb.pi()
    turns = round((float(box.mid()) - float(angle.mid())) / float(two_pi.mid()))
    return bool(box.contains(angle + turns * two_pi))
