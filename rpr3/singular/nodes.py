"""Nodes of the singular curve: leg triples with two singular postures, real (crunodes) or complex (acnodes).

At a fixed ``s_a`` the singular curve ``Delta(u_b, u_c) = 0`` of
:mod:`rpr3.singular.curve` has, besides its cusps, points where two of its
branches meet:

* a **crunode**: two real branches cross; two *different* real postures are
  singular at the same legs (two folds at once);
* an **acnode**: an isolated real point of the curve; the two singular
  postures there are a complex-conjugate pair, and no real count changes.

**Candidates, exactly.**  Every singular point of the curve has its ``u_b``
among the positive real roots of ``gcd(Res_uc(Delta, Delta_b),
Res_uc(Delta, Delta_c))`` and its ``u_c`` among those with the roles
exchanged; the roots are isolated in rational intervals, so a pair of intervals
holds at most one singular point.

**Each candidate decided, on postures.**  A candidate box is dropped when
``Delta`` or a partial derivative is proven nonzero on it; it is a cusp when it
holds the legs of a proven cusp (:mod:`rpr3.singular.cusps`); it is a node
when a Krawczyk test in pose space proves, with legs inside the box, two
singular postures with the same legs: two distinct real postures
``p_1 != p_2`` (``F(p_1) = F(p_2)``, ``det J = 0`` at both) for a crunode, or a
posture at complex angles, off the real torus, with real legs and
``det J = 0`` for an acnode (its conjugate is the second).  Anything else raises
:class:`~rpr3.errors.CertificationError`, so the list is complete.

Examples
--------
>>> from rpr3.core.designs import SIX_MODE_GEOMETRY
>>> [n.kind for n in nodes(15, geometry=SIX_MODE_GEOMETRY)]
['crunode', 'crunode', 'crunode', 'crunode', 'crunode', 'crunode']
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import Any

from flint import acb, arb, arb_mat, ctx, fmpq, fmpq_mpoly, fmpq_poly

from ..certify.isolate import excludes_zero, real_roots, refine_root
from ..certify.roots import round_ball
from ..core.angles import ball_degrees
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry
from ..core.numbers import positive_rational
from ..errors import CertificationError
from .curve import singular_curve
from .cusps import cusps
from .pose import PoseSystem, pose_system
from .trig import Powers, TrigPoly

__all__ = ["Node", "nodes"]

_LEVELS = (60, 120, 240)  # bits of the candidate intervals, tried in turn


@dataclass(frozen=True)
class Node:
    """A node of the singular curve at fixed ``s_a``.

    Attributes
    ----------
    sa : Fraction
    sb, sc : float
        The legs.
    kind : str
        ``"crunode"`` (two real singular postures) or ``"acnode"`` (a complex pair).
    postures : tuple
        ``(alpha, theta_a)`` in degrees of the two real singular postures of a crunode; empty for an acnode.
    enclosure_radius : float
        A proven bound on the error of ``sb`` and ``sc``.
    """

    sa: Fraction
    sb: float
    sc: float
    kind: str
    postures: tuple[tuple[float, float], ...] = ()
    enclosure_radius: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "sb": self.sb,
            "sc": self.sc,
            "kind": self.kind,
            "postures": [{"alpha": a, "theta_a": t} for a, t in self.postures],
            "enclosure_radius": self.enclosure_radius,
        }


def nodes(sa: object, *, geometry: object = PAPER_GEOMETRY) -> list[Node]:
    """Every node of the singular curve at ``sa`` with ``s_b, s_c > 0``, proven and classified (module docstring)."""
    return list(_nodes(positive_rational(sa, "s_a"), as_geometry(geometry)))


def _univariate(f: fmpq_mpoly, var: int) -> fmpq_poly:
    coeffs = [fmpq(0)] * (f.degrees()[var] + 1)
    for m, c in zip(f.monoms(), f.coeffs()):
        coeffs[m[var]] += c
    return fmpq_poly(coeffs)


def _candidates(delta: fmpq_mpoly, var: str) -> fmpq_poly:
    """``gcd(Res(Delta, Delta_b), Res(Delta, Delta_c))``, ``var`` eliminated: a coordinate of singular points."""
    keep = 0 if var == "uc" else 1
    db, dc = delta.derivative("ub"), delta.derivative("uc")
    return _univariate(delta.resultant(db, var), keep).gcd(_univariate(delta.resultant(dc, var), keep))


def _ball(lo: fmpq, hi: fmpq) -> arb:
    return arb(lo).union(arb(hi))


def _eval(f: fmpq_mpoly, u: tuple[arb, arb]) -> arb:
    total = arb(0)
    for m, c in zip(f.monoms(), f.coeffs()):
        total += arb(c) * u[0] ** int(m[0]) * u[1] ** int(m[1])
    return total


@lru_cache(maxsize=32)
def _nodes(sa: Fraction, geometry: Geometry) -> tuple[Node, ...]:
    delta = singular_curve(sa, geometry=geometry).polynomial
    if delta.total_degree() < 2:
        return ()
    gb, gc = _candidates(delta, "uc"), _candidates(delta, "ub")
    if gb.degree() <= 0 or gc.degree() <= 0:
        return ()
    sqb, sqc = gb / gb.gcd(gb.derivative()), gc / gc.gcd(gc.derivative())
    boxes = [(ib, ic) for ib in real_roots(gb, positive=True) for ic in real_roots(gc, positive=True)]
    system = pose_system(sa, geometry=geometry)
    found = cusps(sa, geometry=geometry)
    with ctx.workprec(512):  # the cusps' legs as balls from their proven posture boxes
        known = []
        for c in found:
            pw = Powers(c.theta, c.orientation)
            known.append((system.legs[0].at(pw), system.legs[1].at(pw)))
    out: list[Node] = []
    grads = (delta, delta.derivative("ub"), delta.derivative("uc"))
    for ib, ic in boxes:
        node = _decide(system, grads, known, ib, ic, sqb, sqc)
        if node is not None:
            out.append(node)
    return tuple(sorted(out, key=lambda n: (n.sb, n.sc)))


def _decide(
    system: PoseSystem,
    grads: tuple[fmpq_mpoly, ...],
    known: Sequence[tuple[arb, arb]],
    ib: tuple[fmpq, fmpq],
    ic: tuple[fmpq, fmpq],
    sqb: fmpq_poly,
    sqc: fmpq_poly,
) -> Node | None:
    for level, bits in enumerate(_LEVELS):
        with ctx.workprec(2 * bits + 64):
            u = (_ball(*ib), _ball(*ic))
            if any(excludes_zero(_eval(f, u)) for f in grads):
                return None
            if any(u[0].contains(b) and u[1].contains(c) for b, c in known):
                return None  # a cusp (the box holds one singular point): reported by rpr3.singular.cusps
            node = _crunode(system, u) or _acnode(system, u)
            if node is not None:
                return node
        if level + 1 < len(_LEVELS):
            eps = fmpq(1, 2 ** _LEVELS[level + 1])
            ib = refine_root(sqb, *ib, eps) if sqb(ib[0]) != 0 and sqb(ib[1]) != 0 else ib
            ic = refine_root(sqc, *ic, eps) if sqc(ic[0]) != 0 and sqc(ic[1]) != 0 else ic
    raise CertificationError(
        f"a singular point of the singular curve near (s_b, s_c) = ({float(ib[0]) ** 0.5:.6f}, "
        f"{float(ic[0]) ** 0.5:.6f}) is neither a cusp nor a proven node"
    )


# --- the pose-space systems, in complex ball arithmetic ----------------------------------------


def _powers(z: acb, n: int) -> dict[int, acb]:
    out = {0: acb(1), 1: z}
    inv = 1 / z
    out[-1] = inv
    for j in range(2, n + 1):
        out[j], out[-j] = out[j - 1] * z, out[-(j - 1)] * inv
    return out


def _at(f: TrigPoly, x: dict[int, acb], w: dict[int, acb]) -> acb:
    """``f`` at complex angles (all terms: no conjugate symmetry off the real torus)."""
    total = acb(0)
    for (j, k), (a, b) in f.terms.items():
        total += acb(arb(a), arb(b)) * x[j] * w[k]
    return total


class _Fields:
    """``u_b, u_c, det J`` and their partial derivatives at a posture of complex angles ``(theta, alpha)``."""

    def __init__(self, system: PoseSystem) -> None:
        j = system.jacobian
        self.values = (system.legs[0], system.legs[1], system.det)
        self.partials = ((j[0], j[1]), (j[2], j[3]), (system.det.d_theta(), system.det.d_alpha()))

    def __call__(self, theta: acb, alpha: acb) -> tuple[list[acb], list[list[acb]]]:
        x, w = _powers((acb(0, 1) * theta).exp(), 3), _powers((acb(0, 1) * alpha).exp(), 3)
        return [_at(f, x, w) for f in self.values], [[_at(g, x, w) for g in row] for row in self.partials]


def _krawczyk(f: Any, jac: Any, mid: list[arb], radius: float) -> list[arb] | None:
    """The box ``mid +/- radius`` when a Krawczyk test proves one real zero of ``f`` (n equations) in it."""
    n = len(mid)
    box = [arb(m, radius) for m in mid]
    try:
        y = arb_mat([[v.mid() for v in row] for row in jac(mid)]).inv()
    except ZeroDivisionError:
        return None
    y = arb_mat([[y[i, j].mid() for j in range(n)] for i in range(n)])
    e = arb_mat([[int(i == j) for j in range(n)] for i in range(n)]) - y * arb_mat(jac(box))
    k = (
        arb_mat([[m] for m in mid])
        - y * arb_mat([[v] for v in f(mid)])
        + e * arb_mat([[b - m] for b, m in zip(box, mid)])
    )
    # arb decides the strict inclusion exactly (end points rounded to the working precision would not)
    inside = all(box[i].contains_interior(k[i, 0]) for i in range(n))
    return box if inside else None


def _newton(f: Any, jac: Any, x: list[arb], steps: int = 60) -> list[arb] | None:
    x = [v.mid() for v in x]
    for _ in range(steps):
        try:
            step = arb_mat([[v.mid() for v in row] for row in jac(x)]).solve(arb_mat([[v.mid()] for v in f(x)]))
        except ZeroDivisionError:
            return None
        x = [(x[i] - step[i, 0]).mid() for i in range(len(x))]
        size = max(abs(float(step[i, 0].mid())) for i in range(len(x)))
        if not math.isfinite(size) or size > 10:
            return None
        if size < 2.0 ** (-ctx.prec + 30):
            break
    return x


def _start_postures(system: PoseSystem, u: tuple[arb, arb]) -> list[tuple[complex, complex]]:
    """All postures (complex angles) of the legs at the middle of ``u``, from the certified solve."""
    from ..certify.postures import solve

    legs = [Fraction(float(v.mid().sqrt())).limit_denominator(10**12) for v in u]
    solution = solve((system.sa, *legs), geometry=system.geometry)
    if solution.status != "finite":
        return []
    from ..core.variables import VARIABLE_NAMES

    ia, ial = VARIABLE_NAMES.index("cis_a"), VARIABLE_NAMES.index("cis_alpha")
    import cmath

    return [(-1j * cmath.log(p[ia]), -1j * cmath.log(p[ial])) for p in solution.variety]


def _crunode(system: PoseSystem, u: tuple[arb, arb]) -> Node | None:
    """Two distinct real singular postures with the same legs, proven, legs inside ``u``."""
    fields = _Fields(system)
    # at rounded legs near a crunode each singular posture is a close pair (two real, or a complex pair
    # with tiny imaginary parts): one start per pair
    starts: list[tuple[float, float]] = []
    for s in _start_postures(system, u):
        if abs(s[0].imag) + abs(s[1].imag) < 1e-6:
            q = (s[0].real, s[1].real)
            if all(math.dist(q, r) > 1e-5 for r in starts):
                starts.append(q)
    scored = []
    for p in starts:
        vals, _ = fields(acb(p[0]), acb(p[1]))
        scored.append((abs(complex(vals[2].mid())), p))
    scored.sort()
    if len(scored) < 2:
        return None

    def f(v: list[arb]) -> list[arb]:
        a, _ = fields(acb(v[0]), acb(v[1]))
        b, _ = fields(acb(v[2]), acb(v[3]))
        return [(a[0] - b[0]).real, (a[1] - b[1]).real, a[2].real, b[2].real]

    def jac(v: list[arb]) -> list[list[arb]]:
        _, da = fields(acb(v[0]), acb(v[1]))
        _, db = fields(acb(v[2]), acb(v[3]))
        zero = arb(0)
        return [
            [da[0][0].real, da[0][1].real, -db[0][0].real, -db[0][1].real],
            [da[1][0].real, da[1][1].real, -db[1][0].real, -db[1][1].real],
            [da[2][0].real, da[2][1].real, zero, zero],
            [zero, zero, db[2][0].real, db[2][1].real],
        ]

    (_, p1), (_, p2) = scored[0], scored[1]
    x = _newton(f, jac, [arb(p1[0]), arb(p1[1]), arb(p2[0]), arb(p2[1])])
    if x is None:
        return None
    box = _krawczyk(f, jac, x, 2.0 ** (-ctx.prec // 2))
    if box is None:
        return None
    if _same_posture(box[0:2], box[2:4]):
        return None
    legs, _ = fields(acb(box[0]), acb(box[1]))
    if not (u[0].contains(legs[0].real) and u[1].contains(legs[1].real)):
        return None
    return _node(system, legs[0].real, legs[1].real, "crunode", (box[0:2], box[2:4]))


def _acnode(system: PoseSystem, u: tuple[arb, arb]) -> Node | None:
    """A singular posture at complex angles with real legs (its conjugate is the other), proven, legs inside ``u``."""
    fields = _Fields(system)
    starts = [s for s in _start_postures(system, u) if abs(s[0].imag) + abs(s[1].imag) > 1e-9]
    scored = []
    for p in starts:
        vals, _ = fields(acb(p[0].real, p[0].imag), acb(p[1].real, p[1].imag))
        scored.append((abs(complex(vals[2].mid())), p))
    scored.sort(key=lambda s: s[0])
    for _, p in scored[:2]:

        def f(v: list[arb]) -> list[arb]:
            vals, _ = fields(acb(v[0], v[1]), acb(v[2], v[3]))
            return [vals[0].imag, vals[1].imag, vals[2].real, vals[2].imag]

        def jac(v: list[arb]) -> list[list[arb]]:
            # d/d(re) of an analytic g is g', d/d(im) is i g'
            _, d = fields(acb(v[0], v[1]), acb(v[2], v[3]))
            rows = []
            for k, pick in ((0, "imag"), (1, "imag"), (2, "real"), (2, "imag")):
                g_t, g_a = d[k]
                parts = [g_t, g_t * acb(0, 1), g_a, g_a * acb(0, 1)]
                rows.append([getattr(q, pick) for q in parts])
            return rows

        x = _newton(f, jac, [arb(p[0].real), arb(p[0].imag), arb(p[1].real), arb(p[1].imag)])
        if x is None:
            continue
        box = _krawczyk(f, jac, x, 2.0 ** (-ctx.prec // 2))
        if box is None or not (box[1].abs_lower() > 0 or box[3].abs_lower() > 0):
            continue  # not proven off the real torus
        vals, _ = fields(acb(box[0], box[1]), acb(box[2], box[3]))
        if u[0].contains(vals[0].real) and u[1].contains(vals[1].real):
            return _node(system, vals[0].real, vals[1].real, "acnode", ())
    return None


def _same_posture(p: Sequence[arb], q: Sequence[arb]) -> bool:
    two_pi = 2 * arb.pi()
    for a, b in zip(p, q):
        turns = round(float(((a - b) / two_pi).mid()))
        if not (a - b - turns * two_pi).contains(0) and not (a - b - turns * two_pi).overlaps(arb(0)):
            return False
    return True


def _node(system: PoseSystem, ub: arb, uc: arb, kind: str, postures: Sequence[Sequence[arb]]) -> Node:
    sb, sc = ub.sqrt(), uc.sqrt()
    values = [(round_ball(v), float((v - (round_ball(v) or float(v.mid()))).abs_upper())) for v in (sb, sc)]
    reported = tuple((ball_degrees(p[1]), ball_degrees(p[0])) for p in postures)
    (b, eb), (c, ec) = values
    return Node(
        system.sa,
        b if b is not None else float(sb.mid()),
        c if c is not None else float(sc.mid()),
        kind,
        reported,
        math.nextafter(max(eb, ec), math.inf),
    )
