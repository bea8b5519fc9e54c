"""Cusps of the singular curve: three postures meeting in one, all of them, proven.

At a fixed first leg ``s_a`` a cusp is a point ``(u_b, u_c) = (s_b**2, s_c**2)``,
``u_b, u_c > 0``, where the eliminant ``S(t)`` has a root of multiplicity
exactly three on the unit circle.  We work with the real Cayley form
``R(tau; u_b, u_c)`` of :func:`rpr3.singular.curve.cayley_form` (real
roots = circle roots), in a variable ``x``: ``x = tau``, or ``x = tau**2``
when ``R`` is even in ``tau`` (platforms similar to the base, such as the
paper's).  A triple root of ``R`` at ``tau_0 != 0`` is a triple root of the
polynomial ``P(x)`` at ``x_0 = tau_0**2 > 0`` and conversely; roots at
``tau = 0`` and ``tau = oo`` of an even ``R`` have even multiplicity, never
three.  A cusp is a real solution of the square system ``P = P' = P'' = 0``.

**Candidates (exact).**  With ``F`` the square-free part of ``disc_x(P)``
(its factors involving the legs), ``r2 = res_x(P', P'')`` and
``r3 = res_x(P, P'')``, every cusp has ``u_b`` among the positive real roots
of ``h_b = gcd(res_uc(F, r2), res_uc(F, r3))`` and ``u_c`` among those of the
same with the roles exchanged.  The roots are isolated exactly, so each
candidate box ``I_b x I_c`` holds exactly one root pair ``(u_b*, u_c*)``:
it is a cusp or not, and it is decided below.

**Deciding a box (proven, ball arithmetic).**  The real ``x`` line is covered
by two compact charts, ``|x| <= X0`` for ``P`` and ``|sigma| <= 1/X0`` for the
reversed polynomial ``sigma**n P(1/sigma)`` (``sigma = 1/x``; a Moebius change
keeps multiplicities; ``X0 = 13/10`` so that no special value sits on the
seam).  Each chart is bisected; an interval is dropped as soon as ``P``,
``P'`` or ``P''`` (coefficients enclosed over the whole box) excludes zero
on it.  What is left are small clusters.  On each cluster hull (times the
box) ``P'''`` must exclude zero -- so ``P''`` is monotone there and at most
one triple root sits in the cluster, and a root there has multiplicity exactly
three -- and a Krawczyk test on ``(P, P', P'')`` in ``(x, u_b, u_c)`` must
prove a zero in a box whose ``(u_b, u_c)`` part lies inside the candidate box
(so it is ``(u_b*, u_c*)``).  A box whose charts are all dropped holds no cusp.
Anything else is retried with narrower candidate boxes and more precision, and
if still undecided raises ``CertificationError``.

**Degenerate triple roots.**  Where the quadratic part of ``P(x_0; u)`` in
the legs degenerates (``D(x_0) = 4 q_20 q_02 - q_11**2 = 0``) the conic can be
a double line and the Krawczyk Jacobian is singular; those triple roots are
found and proven exactly by a Groebner basis over Q (``_degenerate``), and
a cluster that Krawczyk cannot prove is accepted only when such a root lies in
it with its legs inside the candidate box.  The six-mode design has four of
them at ``s_a = 15``.

**Completeness.**  ``F`` keeps the odd-multiplicity factors of the formal
discriminant (``res_x(P, P') / lc``, so roots at ``x = oo`` are covered); at a
triple root that is a regular solution of the system the discriminant is
locally the reduced cusp ``4 p**3 + 27 q**2``, so it lies on such a factor and
is a candidate.  Every candidate is then decided, so the list is complete
for regular cusps and for the degenerate ones above; any other degenerate
candidate raises instead of being guessed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import mpmath
import sympy
from flint import acb, arb, arb_mat, arb_poly, ctx, fmpq, fmpq_mpoly, fmpq_poly

from ..certify.isolate import excludes_zero, real_roots, refine_root
from ..core.angles import circle_alpha
from ..core.convert import fraction_to_fmpq
from ..core.geometry import Geometry
from ..core.numbers import positive_rational
from ..errors import CertificationError
from .cuspform import (
    XCTX,
    ball,
    cusp_polynomial,
    evaluate,
    exact_cusp_polynomial,
    leg_part,
    reverse,
    to_mpf,
    univariate,
    x_coefficient,
)

__all__ = ["Cusp", "cusps", "cusp_polynomial"]

_SEAM = fmpq(13, 10)
_BITS = (120, 240, 480)  # candidate box widths 2**-bits tried in turn
_DEGENERATE_PREC = 2048  # bits of the exactly decided degenerate roots' balls (finer than any candidate box)


@dataclass(frozen=True)
class Cusp:
    """A cusp at fixed ``s_a``: legs, orientation and proven enclosures.

    Attributes
    ----------
    sa, sb, sc : float
        The legs (``sb, sc`` rounded from enclosures of width below ``1e-30``).
    alpha : float
        The orientation in degrees where three postures coalesce, ``t = cisbar(alpha)``.
    multiplicity : int
        Three (proven).
    t : flint.acb
        A ball holding the triple root ``t = cisbar(alpha)`` of ``S``.
    ub, uc : flint.arb
        Balls holding ``s_b**2`` and ``s_c**2``.
    """

    sa: float
    sb: float
    sc: float
    alpha: float
    multiplicity: int = 3
    t: acb = field(default_factory=lambda: acb(1), compare=False, repr=False)
    ub: arb = field(default_factory=arb, compare=False, repr=False)
    uc: arb = field(default_factory=arb, compare=False, repr=False)

    def to_dict(self) -> dict[str, float | int]:
        """``{"sb", "sc", "alpha", "multiplicity"}`` (the JSON of ``python -m rpr3 cusps``)."""
        return {
            "sb": self.sb,
            "sc": self.sc,
            "alpha": self.alpha,
            "multiplicity": self.multiplicity,
        }


@lru_cache(maxsize=32)
def _candidates(sa: fmpq, geometry: Geometry) -> tuple[tuple[fmpq_mpoly, ...], fmpq_poly, fmpq_poly]:
    """``((F, r2, r3), h_b, h_c)`` (see the module docstring)."""
    P, _ = exact_cusp_polynomial(sa, geometry)
    P1 = P.derivative("x")
    P2 = P1.derivative("x")
    lead = x_coefficient(P, P.degrees()[0])
    F = leg_part(P.resultant(P1, "x") / lead, odd=True)  # res = lc * disc: the formal discriminant
    r2, r3 = leg_part(P1.resultant(P2, "x")), leg_part(P.resultant(P2, "x"))
    hb = F.resultant(r2, "uc").gcd(F.resultant(r3, "uc"))
    hc = F.resultant(r2, "ub").gcd(F.resultant(r3, "ub"))
    if hb.is_zero() or hc.is_zero():
        raise CertificationError("the discriminant and the triple-root resultants share a curve")
    return (F, r2, r3), univariate(hb, 1), univariate(hc, 2)


def _clusters(polys: list[arb_poly], lo: fmpq, hi: fmpq, width: fmpq) -> list[tuple[fmpq, fmpq]]:
    """Maximal runs of ``[lo, hi]`` (bisected down to ``width``) where no ``polys`` excludes zero."""
    stack, left = [(lo, hi)], []
    while stack:
        a, b = stack.pop()
        x = ball(a, b)
        if any(excludes_zero(p(x)) for p in polys):
            continue
        if b - a <= width:
            left.append((a, b))
        else:
            m = (a + b) / 2
            stack += [(m, b), (a, m)]
    left.sort()
    runs: list[tuple[fmpq, fmpq]] = []
    for a, b in left:
        if runs and runs[-1][1] == a:
            runs[-1] = (runs[-1][0], b)
        else:
            runs.append((a, b))
    return runs


def _krawczyk(system: list[fmpq_mpoly], x0: list[mpmath.mpf], rad: list[fmpq]) -> list[arb] | None:
    """The box ``x0 +/- rad`` when a Krawczyk test proves a unique zero of ``system`` in it."""
    k = len(system)
    jac = [[g.derivative(v) for v in ("x", "ub", "uc")] for g in system]
    mid = [arb(mpmath.nstr(v, mpmath.mp.dps)).mid() for v in x0]
    box = [m + arb(0, float(r)) for m, r in zip(mid, rad)]
    fm = arb_mat([[evaluate(f, tuple(mid), arb)] for f in system])
    J = arb_mat([[evaluate(d, tuple(box), arb) for d in row] for row in jac])
    Y = mpmath.inverse(mpmath.matrix([[evaluate(d, tuple(x0), to_mpf) for d in row] for row in jac]))
    Ya = arb_mat([[arb(mpmath.nstr(Y[i, j], 40)).mid() for j in range(k)] for i in range(k)])
    K = (
        arb_mat([[m] for m in mid])
        - Ya * fm
        + (arb_mat(k, k, [int(i == j) for i in range(k) for j in range(k)]) - Ya * J)
        * arb_mat([[b - m] for b, m in zip(box, mid)])
    )
    inside = all(bool(K[i, 0].lower() > box[i].lower() and K[i, 0].upper() < box[i].upper()) for i in range(k))
    return box if inside else None


def _newton(system: list[fmpq_mpoly], x: list[mpmath.mpf], steps: int = 60) -> list[mpmath.mpf]:
    """Newton's method in mpmath until the step stops shrinking (only a starting point for Krawczyk)."""
    jac = [[g.derivative(v) for v in ("x", "ub", "uc")] for g in system]
    tiny = mpmath.mpf(2) ** (-mpmath.mp.prec + 8)
    for _ in range(steps):
        f = mpmath.matrix([evaluate(g, tuple(x), to_mpf) for g in system])
        J = mpmath.matrix([[evaluate(d, tuple(x), to_mpf) for d in row] for row in jac])
        step = mpmath.lu_solve(J, f)
        x = list(mpmath.matrix(x) - step)
        if mpmath.norm(step) <= tiny * (1 + mpmath.norm(mpmath.matrix(x))):
            break
    return x


def _decide(
    P: fmpq_mpoly,
    box: tuple[fmpq, fmpq, fmpq, fmpq],
    even: bool,
    degenerate: tuple[tuple[tuple[arb, arb, arb], ...], ...],
) -> list[tuple[arb, int, arb, arb]] | None:
    """The triple roots ``(x or sigma ball, chart, u_b ball, u_c ball)`` at the box's root pair; None if undecided."""
    blo, bhi, clo, chi = box
    B, C = ball(blo, bhi), ball(clo, chi)
    found = []
    for chart in (0, 1):
        Q = P if chart == 0 else reverse(P, P.degrees()[0])
        system = [Q]
        for _ in range(3):
            system.append(system[-1].derivative("x"))
        balls = [
            arb_poly([evaluate(x_coefficient(g, k), (arb(0), B, C), arb) for k in range(max(g.degrees()[0], 0) + 1)])
            for g in system
        ]
        bound = _SEAM if chart == 0 else 1 / _SEAM
        lo = fmpq(0) if even else -bound
        for a, b in _clusters(balls[:3], lo, bound, fmpq(1, 2**40)):
            if not excludes_zero(balls[3](ball(a, b))):
                return None  # the third derivative may vanish: uniqueness and multiplicity unproven
            try:
                x = _newton(system[:3], [to_mpf((a + b) / 2), to_mpf((blo + bhi) / 2), to_mpf((clo + chi) / 2)])
            except ZeroDivisionError:
                return None
            kbox: Sequence[arb] | None = _krawczyk(
                system[:3], x, [(bhi - blo) / 16, (bhi - blo) / 16, (chi - clo) / 16]
            )
            inside = lambda k: bool(k[1] > B.lower() and k[1] < B.upper() and k[2] > C.lower() and k[2] < C.upper())  # noqa: E731
            if kbox is None or not inside(kbox):  # singular Jacobian: try the exactly decided degenerate roots
                kbox = next((d for d in degenerate[chart] if d[0].overlaps(ball(a, b)) and inside(d)), None)
            if kbox is None or not inside(kbox):
                return None
            xb = kbox[0]
            if not (xb > a and xb < b):  # must be the cluster's own root (P'' is monotone on it)
                return None
            if even and not xb > 0:
                return None  # x = 0 has even multiplicity in tau; a tiny positive root cannot be told apart
            if abs(xb) < bound:
                found.append((xb, chart, kbox[1], kbox[2]))
            elif not abs(xb) > bound:
                return None  # on the seam between the charts
    return found


def _circle_points(xb: arb, chart: int, even: bool) -> list[acb]:
    """The roots ``t = (tau - i)/(tau + i)`` of ``S`` behind a chart value (``tau = 1/sigma`` in chart 1)."""
    taus = [xb.sqrt(), -xb.sqrt()] if even else [xb]
    if chart == 0:
        return [acb(r, -1) / acb(r, 1) for r in taus]
    return [acb(1, -r) / acb(1, r) for r in taus]


@lru_cache(maxsize=32)
def _cusps(sa: fmpq, geometry: Geometry) -> tuple[Cusp, ...]:
    P, even = exact_cusp_polynomial(sa, geometry)
    if P.degrees()[0] < 3:  # no triple root unless P vanishes identically in x (a continuum, not a cusp)
        return ()
    polys, hb, hc = _candidates(sa, geometry)
    F, r2, r3 = polys
    sqb, sqc = hb / hb.gcd(hb.derivative()), hc / hc.gcd(hc.derivative())
    pending = [
        (blo, bhi, clo, chi)
        for blo, bhi in real_roots(hb, bits=_BITS[0], positive=True)
        for clo, chi in real_roots(hc, bits=_BITS[0], positive=True)
    ]
    out: list[Cusp] = []
    old = ctx.prec, mpmath.mp.dps
    try:
        for bits in _BITS:
            ctx.prec = 3 * bits
            mpmath.mp.dps = ctx.prec // 3
            undecided = []
            for blo, bhi, clo, chi in pending:
                eps = fmpq(1, 2**bits)
                (blo, bhi), (clo, chi) = (
                    refine_root(sqb, blo, bhi, eps),
                    refine_root(sqc, clo, chi, eps),
                )
                point = (arb(0), ball(blo, bhi), ball(clo, chi))
                if any(excludes_zero(evaluate(f, point, arb)) for f in (F, r2, r3)):
                    continue  # not a common zero of the candidate curves
                roots = _decide(
                    P,
                    (blo, bhi, clo, chi),
                    even,
                    (_degenerate(sa, geometry, 0), _degenerate(sa, geometry, 1)),
                )
                if roots is None:
                    undecided.append((blo, bhi, clo, chi))
                    continue
                for xb, chart, ub, uc in roots:
                    for t in _circle_points(xb, chart, even):
                        out.append(
                            Cusp(
                                float(sa),
                                float(ub.sqrt().mid()),
                                float(uc.sqrt().mid()),
                                circle_alpha(t),
                                3,
                                t,
                                ub,
                                uc,
                            )
                        )
            pending = undecided
            if not pending:
                break
    finally:
        ctx.prec, mpmath.mp.dps = old
    if pending:
        raise CertificationError(
            f"{len(pending)} candidate cusp box(es) neither excluded nor proven near (s_b, s_c) = "
            f"{[(round(float(b) ** 0.5, 6), round(float(c) ** 0.5, 6)) for b, _, c, _ in pending]}"
        )
    return tuple(sorted(out, key=lambda c: (c.sb, c.sc, c.alpha)))


def cusps(sa: object, geometry: Geometry) -> list[Cusp]:
    """Every cusp at fixed ``s_a`` with ``s_b, s_c > 0``, proven; raises if a candidate stays undecided.

    A ``CertificationError`` (from ``rpr3.errors``) is raised when a candidate
    is neither excluded nor proven at the finest precision.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> cusps(2, PAPER_GEOMETRY)  # R is a quadratic in tau**2 there: no triple root for any s_a
    []
    """
    return list(_cusps(fraction_to_fmpq(positive_rational(sa)), geometry))


def _quadratic_form_degeneracy(Q: fmpq_mpoly) -> fmpq_poly:
    """``D(x) = 4 q_20 q_02 - q_11**2``: where the quadratic part of ``Q`` in ``(u_b, u_c)`` is degenerate."""
    q = {(int(m[1]), int(m[2])): None for m in Q.monoms()}
    coeff = {
        k: univariate(
            XCTX.from_dict({m: c for m, c in zip(Q.monoms(), Q.coeffs()) if (m[1], m[2]) == k})
            if k in q
            else XCTX.constant(0),
            0,
        )
        for k in ((2, 0), (1, 1), (0, 2))
    }
    return 4 * coeff[(2, 0)] * coeff[(0, 2)] - coeff[(1, 1)] ** 2


def _sympy(f: fmpq_mpoly, gens: tuple) -> sympy.Expr:
    return sympy.Add(
        *[
            sympy.Rational(int(c.p), int(c.q)) * gens[0] ** int(m[0]) * gens[1] ** int(m[1]) * gens[2] ** int(m[2])
            for m, c in zip(f.monoms(), f.coeffs())
        ]
    )


def _ball_poly(expr: sympy.Poly, values: dict) -> arb:
    """Evaluate a sympy polynomial with rational coefficients at arb values."""
    total = arb(0)
    for mono, c in expr.terms():
        term = arb(fmpq(int(c.p), int(c.q)))
        for g, e in zip(expr.gens, mono):
            if e:
                term = term * values[g] ** e
        total += term
    return total


@lru_cache(maxsize=32)
def _degenerate(sa: fmpq, geometry: Geometry, chart: int) -> tuple[tuple[arb, arb, arb], ...]:
    """Triple roots ``(x ball, u_b ball, u_c ball)`` of the chart at which ``D(x) = 0``, decided exactly.

    There the quadratic part of ``Q(x_0; u)`` in the legs is degenerate and the
    Krawczyk Jacobian is singular (the conic is a double line, ``grad_u Q = 0``
    on it).  For each irreducible factor ``m`` of ``D`` a lex Groebner basis of
    ``(m, Q, Q', Q'')`` (sympy, exact over Q) must be triangular:
    ``m(x)``, a polynomial of degree at most two in ``u_c``, one linear in
    ``u_b``; its real solutions are then enclosed in balls (signs of the
    discriminants and leading coefficients proven) and ``Q''' != 0`` proves
    multiplicity three.  Any other shape raises.
    """
    old = ctx.prec
    ctx.prec = _DEGENERATE_PREC
    try:
        return _degenerate_at_prec(sa, geometry, chart)
    finally:
        ctx.prec = old


def _degenerate_at_prec(sa: fmpq, geometry: Geometry, chart: int) -> tuple[tuple[arb, arb, arb], ...]:
    P, _ = exact_cusp_polynomial(sa, geometry)
    Q = P if chart == 0 else reverse(P, P.degrees()[0])
    x, ub, uc = sympy.symbols("x ub uc")
    system = [Q]
    for _ in range(3):
        system.append(system[-1].derivative("x"))
    out = []
    for m, _ in _quadratic_form_degeneracy(Q).factor()[1]:
        if m.degree() < 1:
            continue
        reals = [ball(lo, hi) for lo, hi in real_roots(m, bits=_DEGENERATE_PREC - 64)]
        if not reals:
            continue
        G = sympy.groebner(
            [_sympy(XCTX.from_dict({(k, 0, 0): c for k, c in enumerate(m.coeffs())}), (x, ub, uc))]
            + [_sympy(f, (x, ub, uc)) for f in system[:3]],
            ub,
            uc,
            x,
            order="lex",
        )
        polys = [sympy.Poly(g, ub, uc, x) for g in G.exprs]
        if polys == [sympy.Poly(1, ub, uc, x)]:
            continue
        lin = [p for p in polys if p.degree(ub) == 1]
        mid = [p for p in polys if p.degree(ub) == 0 and p.degree(uc) > 0]
        if len(polys) != 3 or len(lin) != 1 or len(mid) != 1 or mid[0].degree(uc) > 2 or lin[0].degree(uc) > 1:
            raise CertificationError("a degenerate triple-root system of unexpected shape")
        g1, g2 = lin[0], mid[0]
        for x0 in reals:
            coeffs = [
                _ball_poly(sympy.Poly(g2.as_expr().coeff(uc, k), ub, uc, x), {x: x0}) for k in range(g2.degree(uc) + 1)
            ]
            for u in _real_quadratic_roots(coeffs):
                vals = {x: x0, uc: u, ub: arb(0)}
                lead = _ball_poly(sympy.Poly(g1.as_expr().coeff(ub, 1), ub, uc, x), vals)
                rest = _ball_poly(sympy.Poly(g1.as_expr().coeff(ub, 0), ub, uc, x), vals)
                if not excludes_zero(lead):
                    raise CertificationError("a degenerate triple root whose leg u_b is not determined")
                b = -rest / lead
                third = evaluate(system[3], (x0, b, u), arb)
                if not excludes_zero(third):
                    raise CertificationError("a degenerate root of multiplicity above three")
                out.append((x0, b, u))
    return tuple(out)


def _real_quadratic_roots(coeffs: list[arb]) -> list[arb]:
    """Real roots of ``c0 + c1 u (+ c2 u**2)`` with ball coefficients; raises when a sign is undecided."""
    if len(coeffs) == 2:
        if not excludes_zero(coeffs[1]):
            raise CertificationError("a degenerate triple root with an undetermined leg")
        return [-coeffs[0] / coeffs[1]]
    c0, c1, c2 = coeffs
    disc = c1 * c1 - 4 * c0 * c2
    if not excludes_zero(c2) or not excludes_zero(disc):
        raise CertificationError("a degenerate triple root with an undecided discriminant")
    if disc < 0:
        return []
    r = disc.sqrt()
    return [(-c1 - r) / (2 * c2), (-c1 + r) / (2 * c2)]
