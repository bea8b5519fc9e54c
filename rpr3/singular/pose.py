"""The leg map at a fixed first leg, and certified solutions of square systems on the pose torus.

At fixed ``s_a`` a posture is a point ``(theta, alpha)`` of the torus:
``theta = theta_a`` is the direction of leg a and ``alpha`` the platform's
orientation, so that

    O_a = A + s_a cis(theta),   O_k = O_a + (k - a) cis(alpha),   u_k = abs(O_k - K)**2  (k = b, c).

The *leg map* ``F = (u_b, u_c)`` sends a posture to the squared lengths of the
other two legs; the postures of legs ``(s_a, s_b, s_c)`` are the points of the
fibre ``F = (s_b**2, s_c**2)``.  No eliminant is involved: a posture is a
point, not an orientation, so two postures with one ``alpha`` are two points.

:class:`PoseSystem` holds, exactly over Q(i), the real trigonometric
polynomials of the analysis (:class:`~rpr3.singular.trig.TrigPoly`): the legs,
the Jacobian ``J = dF/d(theta, alpha)``, ``det J`` (zero exactly at the
singular postures), the two cusp conditions (the derivative of ``det J``
along a kernel vector of ``J``, built from either row) and the orientations at
which the position system is singular (``degenerate``: the two base-side
vectors ``(k - a) cis(alpha) - (K - A)`` are parallel there, so two postures
share the orientation whatever the legs).

:func:`torus_roots` finds *every* real solution of a square system
``f_1 = f_2 = 0`` on the torus, each in a box proven to hold exactly one:

* **Candidates, exactly.**  In each of four rational charts
  ``T = tan((theta - theta_0)/2)``, ``W = tan((alpha - alpha_0)/2)``,
  ``theta_0, alpha_0 in {0, pi}``, the system becomes two polynomials over Q;
  their resultants in ``W`` and in ``T`` are univariate, and a solution has its
  ``T`` among the real roots of the first and its ``W`` among those of the
  second.  The chart centred at ``0`` owns ``|T| <= 1`` (``|theta| <= pi/2``),
  the other ``|T| < 1``, so every point of the torus belongs to one chart; the
  roots are isolated in rational intervals (exact signs), and a pair of
  intervals holds at most one solution.
* **Each pair decided in ball arithmetic.**  The pair box is dropped when
  ``f_1`` or ``f_2`` is proven nonzero on it; otherwise Newton's method gives
  a point, and a Krawczyk test on a small box around it, inside the pair box,
  proves a unique solution there (and that the Jacobian of the system is
  regular at it).  Undecided pairs are narrowed and retried at higher
  precision; past the last level a :class:`~rpr3.errors.CertificationError`
  is raised.  Nothing is decided by comparing a float with a tolerance.

Examples
--------
>>> from fractions import Fraction
>>> from rpr3.core.designs import SIX_MODE_GEOMETRY
>>> system = pose_system(Fraction(15), geometry=SIX_MODE_GEOMETRY)
>>> system.det.degrees(), system.kernel[0].degrees()
((2, 2), (3, 3))
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache

from flint import acb, arb, arb_mat, ctx, fmpq, fmpq_mpoly, fmpq_poly

from ..certify.isolate import excludes_zero, real_roots, refine_root
from ..core.convert import qi_to_acb
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry, length_spread
from ..core.numbers import QI, positive_rational
from ..errors import CertificationError, InputError
from .trig import Powers, TrigPoly

__all__ = [
    "PoseSystem",
    "pose_system",
    "TorusRoot",
    "torus_roots",
    "tighten",
    "alpha_roots",
    "krawczyk",
    "newton",
    "angle_ball",
    "PRECISIONS",
    "joints",
    "SquareSystem",
    "MAX_SPREAD",
]

#: Decimal orders of magnitude the first leg and the sides of a design may span
#: (:func:`rpr3.core.geometry.length_spread`): beyond, the proofs of the singular
#: layer run out of precision (at 10^19 already, on the six-mode design).
MAX_SPREAD = 12

#: Working precisions (bits) tried in turn when a candidate is not decided.
PRECISIONS = (128, 256, 512, 1024)
_CHARTS = ((1, 1), (1, -1), (-1, 1), (-1, -1))


@dataclass(frozen=True, eq=False)
class PoseSystem:
    """The exact trigonometric polynomials of the leg map at one ``s_a`` (see the module docstring).

    Attributes
    ----------
    sa : Fraction
    geometry : Geometry
    legs : (TrigPoly, TrigPoly)
        ``u_b``, ``u_c``.
    jacobian : tuple
        Four TrigPoly, ``du_b/dtheta, du_b/dalpha, du_c/dtheta, du_c/dalpha``.
    det : TrigPoly
        ``det J``.
    kernel : (TrigPoly, TrigPoly)
        ``grad(det J) . v`` for the kernel vector ``v = (-J12, J11)`` of row b and
        ``v = (-J22, J21)`` of row c; at a singular posture where that row of ``J`` is
        nonzero it vanishes exactly when the kernel is tangent to the singular curve.
    degenerate : TrigPoly
        ``Im(conj(v_b) v_c)`` with ``v_k = (k - a) cis(alpha) - (K - A)``, a function of ``alpha``
        alone: zero at the orientations where the position system is singular.
    """

    sa: Fraction
    geometry: Geometry
    legs: tuple[TrigPoly, TrigPoly]
    jacobian: tuple[TrigPoly, TrigPoly, TrigPoly, TrigPoly]
    det: TrigPoly
    kernel: tuple[TrigPoly, TrigPoly]
    degenerate: TrigPoly
    _sides: tuple[tuple[QI, QI], tuple[QI, QI]] = field(repr=False)

    def base_side(self, k: int, powers: Powers) -> acb:
        """``v_k = (k - a) cis(alpha) - (K - A)`` for ``k = 1, 2`` (legs b, c)."""
        p, d = self._sides[k - 1]
        return qi_to_acb(p) * powers.w[1] - qi_to_acb(d)


@lru_cache(maxsize=64)
def _pose_system(sa: Fraction, geometry: Geometry) -> PoseSystem:
    spread = length_spread((sa,), geometry)
    if spread > MAX_SPREAD:
        raise InputError(
            f"s_a and the design's sides span 10^{spread:.0f} (at most 10^{MAX_SPREAD}): the singular analysis "
            "certifies points whose separation shrinks with the spread, past the precision it raises to"
        )
    s = QI(sa)
    sides = ((geometry.p_ab, geometry.d_ab), (geometry.p_ac, geometry.d_ac))
    legs = []
    for p, d in sides:
        z = TrigPoly({(1, 0): s, (0, 1): p, (0, 0): -d})  # O_k - K
        zc = TrigPoly({(-1, 0): s, (0, -1): p.conjugate(), (0, 0): -d.conjugate()})
        legs.append(z * zc)
    ub, uc = legs
    j11, j12, j21, j22 = ub.d_theta(), ub.d_alpha(), uc.d_theta(), uc.d_alpha()
    det = j11 * j22 - j12 * j21
    dt, da = det.d_theta(), det.d_alpha()
    kernel_b = da * j11 - dt * j12
    kernel_c = da * j21 - dt * j22
    (pb, db), (pc, dc) = sides
    vb = TrigPoly({(0, 1): pb, (0, 0): -db})
    vbc = TrigPoly({(0, -1): pb.conjugate(), (0, 0): -db.conjugate()})
    vc = TrigPoly({(0, 1): pc, (0, 0): -dc})
    vcc = TrigPoly({(0, -1): pc.conjugate(), (0, 0): -dc.conjugate()})
    # Im(conj(v_b) v_c) = (conj(v_b) v_c - v_b conj(v_c)) / (2i)
    degenerate = (vbc * vc - vb * vcc) * QI(0, Fraction(-1, 2))
    return PoseSystem(sa, geometry, (ub, uc), (j11, j12, j21, j22), det, (kernel_b, kernel_c), degenerate, sides)


def pose_system(sa: object, *, geometry: object = PAPER_GEOMETRY) -> PoseSystem:
    """The :class:`PoseSystem` of a design at the first leg ``sa`` (a positive rational; cached).

    Examples
    --------
    >>> system = pose_system(2)
    >>> all(f.is_real() for f in (*system.legs, system.det, *system.kernel, system.degenerate))
    True
    """
    return _pose_system(positive_rational(sa, "s_a"), as_geometry(geometry))


def joints(theta_a: float, alpha: float, *, sa: object, geometry: object = PAPER_GEOMETRY) -> tuple[complex, ...]:
    """The platform joints ``(O_a, O_b, O_c)`` of the posture ``(theta_a, alpha)`` (degrees), in floats, for drawing.

    Examples
    --------
    >>> [round(abs(z), 9) for z in joints(60.75, 19.18, sa=2)[:1]]
    [2.0]
    """
    g = as_geometry(geometry)
    o_a = complex(g.A) + float(positive_rational(sa, "s_a")) * cmath.exp(1j * math.radians(theta_a))
    turn = cmath.exp(1j * math.radians(alpha))
    return tuple(o_a + (complex(k) - complex(g.a)) * turn for k in g.platform)


# --- angles as balls -----------------------------------------------------------------


def angle_ball(chart_sign: int, t: arb) -> arb:
    """``theta_0 + 2 atan(t)``: the angle behind a chart value (``theta_0 = 0`` or ``pi`` for ``chart_sign`` 1, -1)."""
    base = 2 * t.atan()
    return base if chart_sign == 1 else base + arb.pi()


# --- Newton and Krawczyk --------------------------------------------------------------


class SquareSystem:
    """Two trigonometric polynomials on the torus with their partial derivatives (exact; evaluated in balls)."""

    def __init__(self, polys: Sequence[TrigPoly]) -> None:
        self.polys = list(polys)
        self.partials = [[f.d_theta(), f.d_alpha()] for f in self.polys]
        self.degree = max(max(f.degrees()) for f in self.polys + [g for row in self.partials for g in row])

    def values(self, theta: arb, alpha: arb) -> list[arb]:
        pw = Powers(theta, alpha, self.degree)
        return [f.at(pw) for f in self.polys]

    def jacobian(self, theta: arb, alpha: arb) -> arb_mat:
        pw = Powers(theta, alpha, self.degree)
        return arb_mat([[g.at(pw) for g in row] for row in self.partials])


def newton(
    system: Sequence[TrigPoly] | SquareSystem, theta: arb, alpha: arb, steps: int = 80
) -> tuple[arb, arb] | None:
    """Newton's method from ``(theta, alpha)`` on midpoints at the working precision; None if it breaks down.

    Only a starting point for :func:`krawczyk`: nothing is decided from it.
    """
    sq = system if isinstance(system, SquareSystem) else SquareSystem(system)
    x = [theta.mid(), alpha.mid()]
    tiny = arb(2) ** (-ctx.prec + 24)
    for _ in range(steps):
        f = arb_mat([[v.mid()] for v in sq.values(*x)])
        jac = sq.jacobian(*x)
        mid = arb_mat([[jac[i, j].mid() for j in range(2)] for i in range(2)])
        try:
            step = mid.solve(f)
        except ZeroDivisionError:
            return None
        new = [(x[i] - step[i, 0]).mid() for i in range(2)]
        size = max(abs(step[i, 0].mid()) for i in range(2))
        if not all(math.isfinite(float(v)) for v in new):
            return None
        x = new
        if size <= tiny:
            break
    return x[0], x[1]


def krawczyk(system: Sequence[TrigPoly] | SquareSystem, point: tuple[arb, arb], radius: arb) -> tuple[arb, arb] | None:
    """The box ``point +/- radius`` when the Krawczyk test proves one solution in it (and a regular Jacobian)."""
    sq = system if isinstance(system, SquareSystem) else SquareSystem(system)
    m = [point[0].mid(), point[1].mid()]
    box = [arb(v, radius.upper()) for v in m]
    fm = arb_mat([[v] for v in sq.values(*m)])
    jm = sq.jacobian(*m)
    try:
        y = arb_mat([[jm[i, j].mid() for j in range(2)] for i in range(2)]).inv()
    except ZeroDivisionError:
        return None
    y = arb_mat([[y[i, j].mid() for j in range(2)] for i in range(2)])
    jx = sq.jacobian(*box)
    k = (
        arb_mat([[v] for v in m])
        - y * fm
        + (arb_mat([[1, 0], [0, 1]]) - y * jx) * arb_mat([[b - v] for b, v in zip(box, m)])
    )
    # arb decides the strict inclusion exactly (end points rounded to the working precision would not)
    inside = all(box[i].contains_interior(k[i, 0]) for i in range(2))
    return (box[0], box[1]) if inside else None


# --- every solution of a square system on the torus -----------------------------------------


@dataclass(frozen=True)
class TorusRoot:
    """One real solution of a square system on the torus, in a box proven to hold exactly one.

    Attributes
    ----------
    theta, alpha : flint.arb
        The box (radians, in the chart's branch: ``theta`` in ``[-pi/2, 3 pi/2]``).
    chart : (int, int)
        The chart that owns the solution (see the module docstring).
    """

    theta: arb
    alpha: arb
    chart: tuple[int, int]


def _univariate(f: fmpq_mpoly, var: int) -> fmpq_poly:
    coeffs = [fmpq(0)] * (f.degrees()[var] + 1)
    for m, c in zip(f.monoms(), f.coeffs()):
        coeffs[m[var]] += c
    return fmpq_poly(coeffs)


def _owned_roots(poly: fmpq_poly, closed: bool) -> list[tuple[fmpq, fmpq]]:
    """Isolating intervals of the real roots in ``[-1, 1]`` (``closed``) or ``(-1, 1)``, none straddling ``+-1``."""
    if poly.degree() <= 0:
        return []
    sqf = poly / poly.gcd(poly.derivative())
    out = []
    for lo, hi in real_roots(poly, bits=60):
        for edge in (fmpq(1), fmpq(-1)):
            while lo < edge < hi and sqf(edge) != 0:
                lo, hi = refine_root(sqf, lo, hi, (hi - lo) / 2)
        exact_edge = any(lo < e < hi and sqf(e) == 0 for e in (fmpq(1), fmpq(-1)))
        if exact_edge:
            if closed:
                out.append((lo, hi))
        elif lo > -1 and hi < 1:
            out.append((lo, hi))
    return out


def _ball(lo: fmpq, hi: fmpq) -> arb:
    return arb(lo).union(arb(hi))


def torus_roots(polys: Sequence[TrigPoly], *, what: str = "system") -> tuple[list[TorusRoot], list[TorusRoot]]:
    """Every real solution of ``polys = (f_1, f_2) = 0`` on the torus (see the module docstring).

    Returns
    -------
    (roots, undecided)
        ``roots``: proven solutions, one per box, each with a regular Jacobian;
        ``undecided``: pair boxes (at the finest precision) in which neither
        ``f_1`` nor ``f_2`` was excluded and no regular solution was proven, for
        the caller to decide by other means (a degenerate solution, such as a
        point where the zero curves of ``f_1`` cross, sits in one of them).

    Raises
    ------
    CertificationError
        If the two polynomials share a curve of zeros (a resultant vanishes identically).
    """
    f1, f2 = polys
    square = SquareSystem(polys)
    roots: list[TorusRoot] = []
    undecided: list[TorusRoot] = []
    # The theta chart centred at pi is the one centred at 0 composed with T -> -1/T, which leaves the
    # resultant eliminating W unchanged but for the reversal v**N p(-1/v) (N from the formal degree in T,
    # twice the trigonometric degree, and the actual degrees in W); likewise for alpha.  So four
    # resultants serve the four charts: in T from the charts centred at theta = 0, in W from alpha = 0.
    degrees = (f1.degrees(), f2.degrees())
    eliminants: dict[tuple[int, int, int], fmpq_poly] = {}
    for s in (1, -1):
        for var, chart in ((0, (1, s)), (1, (s, 1))):
            F1, F2 = f1.chart(*chart), f2.chart(*chart)
            res = F1.resultant(F2, "W" if var == 0 else "T")
            if res.is_zero():
                raise CertificationError(f"the {what} vanishes on a whole curve of postures (a common factor)")
            q = _univariate(res, var)
            other = 1 - var  # the eliminated variable: its actual degrees enter the reversal's exponent
            n = 2 * degrees[0][var] * F2.degrees()[other] + 2 * degrees[1][var] * F1.degrees()[other]
            flipped = (-1, s) if var == 0 else (s, -1)
            eliminants[(var, *chart)] = q
            eliminants[(var, *flipped)] = _reverse(q, n)
    owned = {key: _owned_roots(q, key[1 + key[0]] == 1) for key, q in eliminants.items()}
    squarefree = {key: q / q.gcd(q.derivative()) for key, q in eliminants.items()}
    for chart in _CHARTS:
        for it in owned[0, *chart]:
            for iw in owned[1, *chart]:
                root, proven = _decide(square, chart, it, iw, squarefree[0, *chart], squarefree[1, *chart])
                if root is not None:
                    (roots if proven else undecided).append(root)
    return roots, undecided


def _reverse(p: fmpq_poly, n: int) -> fmpq_poly:
    """``v**n p(-1/v)``: the polynomial of the chart centred at ``pi`` (``n`` a bound of the formal degree)."""
    coeffs = p.coeffs()
    n = max(n, len(coeffs) - 1)
    out = [fmpq(0)] * (n + 1)
    for k, c in enumerate(coeffs):
        out[n - k] = -c if k % 2 else c
    return fmpq_poly(out)


def _decide(
    square: SquareSystem,
    chart: tuple[int, int],
    it: tuple[fmpq, fmpq],
    iw: tuple[fmpq, fmpq],
    sqt: fmpq_poly,
    sqw: fmpq_poly,
) -> tuple[TorusRoot | None, bool]:
    """``(root, True)`` for the proven solution in the pair box ``it x iw``, ``(None, True)`` when it holds none.

    ``(box, False)`` when neither was proven at the finest precision.
    """
    for level, prec in enumerate(PRECISIONS):
        with ctx.workprec(prec):
            theta = angle_ball(chart[0], _ball(*it))
            alpha = angle_ball(chart[1], _ball(*iw))
            if any(excludes_zero(v) for v in square.values(theta, alpha)):
                return None, True
            x = newton(square, theta, alpha)
            if x is not None and theta.contains(x[0]) and alpha.contains(x[1]):
                radius = arb(2) ** (-(prec // 2) - 8)
                box = krawczyk(square, x, radius)
                if box is not None and theta.contains(box[0]) and alpha.contains(box[1]):
                    return TorusRoot(box[0], box[1], chart), True
        if level + 1 < len(PRECISIONS):
            eps = fmpq(1, 2 ** (PRECISIONS[level + 1] // 2))
            it = refine_root(sqt, *it, eps) if sqt(it[0]) != 0 and sqt(it[1]) != 0 else it
            iw = refine_root(sqw, *iw, eps) if sqw(iw[0]) != 0 and sqw(iw[1]) != 0 else iw
    return TorusRoot(theta, alpha, chart), False


def alpha_roots(f: TrigPoly) -> list[arb]:
    """The real zeros of ``f``, a polynomial of ``alpha`` alone, as balls (radians; exact isolation in two charts).

    Examples
    --------
    >>> from rpr3.core.numbers import QI
    >>> sin_alpha = TrigPoly({(0, 1): QI(0, "-1/2"), (0, -1): QI(0, "1/2")})
    >>> [float(a.mid()) for a in alpha_roots(sin_alpha)]
    [0.0, 3.141592653589793]
    """
    if any(j for j, _ in f.terms):
        raise InputError("alpha_roots needs a polynomial of alpha alone")
    out = []
    for sign in (1, -1):
        poly = _univariate(f.chart(1, sign), 1)
        out += [angle_ball(sign, _ball(lo, hi)) for lo, hi in _owned_roots(poly, sign == 1)]
    return out


def tighten(polys: Sequence[TrigPoly], root: TorusRoot, prec: int) -> TorusRoot:
    """The same solution in a box of radius about ``2**(-prec/2)``, proven inside the old one.

    Raises
    ------
    CertificationError
        If the refinement cannot be proven (never seen for a regular solution).
    """
    square = SquareSystem(polys)
    with ctx.workprec(prec):
        x = newton(square, root.theta, root.alpha)
        if x is not None:
            box = krawczyk(square, x, arb(2) ** (-(prec // 2) - 8))
            if box is not None and root.theta.contains(box[0]) and root.alpha.contains(box[1]):
                return TorusRoot(box[0], box[1], root.chart)
    raise CertificationError("a proven solution could not be refined")
