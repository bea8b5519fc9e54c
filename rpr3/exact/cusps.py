"""Cusps of the singular curve: three postures meeting in one.

At a fixed first leg ``s_a`` a cusp is a point ``(u_b, u_c)`` of the
singular curve of :mod:`rpr3.exact.discriminant` where the Cayley form
``R(tau; u_b, u_c)`` has a real root of multiplicity three, i.e. a solution
of the square system ``R = R' = R'' = 0`` (derivatives in ``tau``).

**Finding every candidate (exact).**  With ``Delta`` the singular curve,
``r2 = res_tau(R', R'')`` and ``r3 = res_tau(R, R'')`` (both vanish at a
cusp), every cusp has ``u_b`` among the real roots of
``gcd(res_uc(Delta, r2), res_uc(Delta, r3))`` and ``u_c`` among those of the
same with ``u_b`` and ``u_c`` exchanged.  All resultants and gcds are exact
(python-flint, over Q); the positive real roots are isolated by
:func:`rpr3.exact.discriminant.positive_real_roots`.

**Deciding each candidate box (proven).**  A box (product of two isolating
intervals) is discarded when ball arithmetic (arb) shows ``Delta``, ``r2`` or
``r3`` nonzero on it.  Otherwise a Krawczyk test on ``(R, R', R'')`` in a
small box around a Newton-refined point proves a unique solution there, and
``R''' != 0`` on that box proves the multiplicity is exactly three.  A box
that is neither discarded nor proven raises
:class:`rpr3.errors.CertificationError`: nothing is guessed.  A triple root
at ``t = 1`` (``tau = oo``) is excluded beforehand, exactly.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath
from flint import arb, arb_mat, ctx, fmpq, fmpq_mpoly, fmpq_mpoly_ctx, fmpq_poly

from ..core.convert import fraction_to_fmpq
from ..core.geometry import Geometry
from ..core.numbers import positive_rational
from ..errors import CertificationError
from .discriminant import cayley_form, positive_real_roots, singular_curve

__all__ = ["Cusp", "cusps", "cusp_search", "cusp_system"]

TCTX = fmpq_mpoly_ctx.get(("tau", "ub", "uc"), "lex")


@dataclass(frozen=True)
class Cusp:
    """A cusp of the singular curve at fixed ``s_a``.

    Attributes
    ----------
    sa, sb, sc : float
        The legs (``sb, sc`` from proven enclosures of width below ``1e-15``).
    alpha : float
        The orientation where three postures coalesce, in degrees, ``alpha = -arg(cisbar_alpha)``.
    multiplicity : int
        Three (proven).
    """

    sa: float
    sb: float
    sc: float
    alpha: float
    multiplicity: int = 3

    def to_dict(self) -> dict[str, float | int]:
        return {"sb": self.sb, "sc": self.sc, "alpha": self.alpha, "multiplicity": self.multiplicity}


def _to_tctx(f: fmpq_mpoly, names: tuple[str, ...]) -> fmpq_mpoly:
    """Re-home ``f`` (variables ``names``) in ``(tau, ub, uc)``; other variables must be absent."""
    index = [names.index(v) if v in names else None for v in ("tau", "ub", "uc")]
    terms = {}
    for m, c in zip(f.monoms(), f.coeffs()):
        if any(e for k, e in enumerate(m) if k not in index):
            raise ValueError("a variable was left unsubstituted")
        terms[tuple(0 if k is None else m[k] for k in index)] = c
    return TCTX.from_dict(terms) if terms else TCTX.constant(0)


def cusp_system(sa: object, geometry: Geometry) -> tuple[fmpq_mpoly, fmpq_mpoly]:
    """``(R, Delta)`` at fixed ``s_a``, in ``(tau, u_b, u_c)``."""
    a = fraction_to_fmpq(positive_rational(sa))
    R = _to_tctx(cayley_form(geometry).subs({"ua": a * a}), ("tau", "ua", "ub", "uc"))
    F = _to_tctx(singular_curve(sa, geometry).polynomial, ("ub", "uc"))
    return R, F


def _univariate(f: fmpq_mpoly, var: int) -> fmpq_poly:
    coeffs = [fmpq(0)] * (f.degrees()[var] + 1)
    for m, c in zip(f.monoms(), f.coeffs()):
        coeffs[m[var]] += c
    return fmpq_poly(coeffs)


def _eval(f: fmpq_mpoly, x: tuple, conv) -> object:
    total = conv(fmpq(0))
    for m, c in zip(f.monoms(), f.coeffs()):
        term = conv(c)
        for v, e in zip(x, m):
            if e:
                term = term * v ** int(e)
        total = total + term
    return total


def _arb(q: fmpq) -> arb:
    return arb(q)


def _mpf(q: fmpq) -> mpmath.mpf:
    return mpmath.mpf(int(q.p)) / int(q.q)


def _excludes_zero(x: arb) -> bool:
    return bool(x > 0 or x < 0)


def _boxes(F: fmpq_mpoly, g: fmpq_mpoly, h: fmpq_mpoly) -> list[tuple[fmpq, fmpq, fmpq, fmpq]]:
    """Boxes ``(blo, bhi, clo, chi)``, ``u_b, u_c > 0``, holding every common zero of ``F, g, h`` (see module docstring)."""
    hb = F.resultant(g, "uc").gcd(F.resultant(h, "uc"))
    hc = F.resultant(g, "ub").gcd(F.resultant(h, "ub"))
    if hb.is_zero() or hc.is_zero():
        raise CertificationError("the polynomials share a curve: the candidates are not isolated")
    out = []
    for blo, bhi in positive_real_roots(_univariate(hb, 1), bits=120):
        for clo, chi in positive_real_roots(_univariate(hc, 2), bits=120):
            box = (arb(0), arb((blo + bhi) / 2, float(bhi - blo)), arb((clo + chi) / 2, float(chi - clo)))
            if not any(_excludes_zero(_eval(f, box, _arb)) for f in (F, g, h)):
                out.append((blo, bhi, clo, chi))
    return out


def _cusps_at_infinity(R: fmpq_mpoly, sa: object) -> list[Cusp]:
    """Triple roots at ``tau = oo`` (``t = 1``, ``alpha = 0``): the top three coefficients of ``R`` vanish.

    When the second coefficient vanishes identically (symmetric designs such as
    the paper's) the other two are a square system in ``(u_b, u_c)``, solved and
    proven like the finite cusps; if the fourth vanishes identically too the
    point is a root of multiplicity at least four (no cusp); any other
    coincidence raises.
    """
    n = R.degrees()[0]
    lead = [TCTX.from_dict({(0,) + m[1:]: c for m, c in zip(R.monoms(), R.coeffs()) if m[0] == k} or {(0, 0, 0): 0})
            for k in (n, n - 1, n - 2, n - 3)]
    if lead[0].is_constant():
        return []
    boxes = _boxes(*lead[:3])
    if boxes and not lead[1].is_zero():
        raise CertificationError("a triple root at t = 1 cannot be decided for this geometry")
    system = [lead[0], lead[2]]
    out = []
    for blo, bhi, clo, chi in boxes:
        x = [_mpf((blo + bhi) / 2), _mpf((clo + chi) / 2)]
        sub = [g.subs({"tau": 0}) for g in system]
        sys2 = [TCTX.from_dict({m[1:] + (0,): c for m, c in zip(g.monoms(), g.coeffs())}) for g in sub]
        jac2 = [[g.derivative(v) for v in ("tau", "ub")] for g in sys2]
        x = _newton(sys2, jac2, x)
        box = tuple(arb(mpmath.nstr(v, 60), 1e-39 * (1 + abs(float(v)))) for v in x)
        if not _krawczyk(sys2, jac2, x, 1e-40):
            raise CertificationError("a candidate triple root at t = 1 was neither excluded nor proven")
        if lead[3].is_zero():  # R even in tau: a root of multiplicity >= 4 at t = 1, not a cusp
            continue
        if not _excludes_zero(_eval(lead[3], (arb(0),) + box, _arb)):
            raise CertificationError("a root of multiplicity above three at t = 1")
        out.append(Cusp(float(positive_rational(sa)), math.sqrt(float(x[0])), math.sqrt(float(x[1])), 0.0))
    return out


def _krawczyk(system: list[fmpq_mpoly], jac: list[list[fmpq_mpoly]], x0: list[mpmath.mpf], rad: float) -> bool:
    """Prove a unique zero of ``system`` in the box ``x0 +/- rad (1 + |x0|)``."""
    k = len(system)
    mid = [arb(mpmath.nstr(v, 60)) for v in x0]
    mid = [arb(m.mid()) for m in mid]
    box = [m + arb(0, rad * (1 + abs(float(v)))) for m, v in zip(mid, x0)]
    fm = arb_mat([[_eval(f, tuple(mid), _arb)] for f in system])
    J = [[_eval(d, tuple(box), _arb) for d in row] for row in jac]
    Jm = mpmath.matrix([[_eval(d, tuple(x0), _mpf) for d in row] for row in jac])
    Y = mpmath.inverse(Jm)
    Ya = arb_mat([[arb(mpmath.nstr(Y[i, j], 40)).mid() for j in range(k)] for i in range(k)])
    K = arb_mat([[m] for m in mid]) - Ya * fm + (arb_mat(k, k, [int(i == j) for i in range(k) for j in range(k)]) - Ya * arb_mat(J)) * arb_mat([[b - m] for b, m in zip(box, mid)])
    return all(bool(K[i, 0].lower() > box[i].lower() and K[i, 0].upper() < box[i].upper()) for i in range(k))


def _newton(system, jac, x: list[mpmath.mpf], steps: int = 40) -> list[mpmath.mpf]:
    for _ in range(steps):
        f = mpmath.matrix([_eval(g, tuple(x), _mpf) for g in system])
        J = mpmath.matrix([[_eval(d, tuple(x), _mpf) for d in row] for row in jac])
        x = list(mpmath.matrix(x) - mpmath.lu_solve(J, f))
    return x


def _alpha(tau: float) -> float:
    # cisbar_alpha = (tau - i)/(tau + i) has argument -2 atan2(1, tau); alpha is minus that
    angle = 2 * math.degrees(math.atan2(1.0, tau))
    return angle - 360.0 if angle > 180.0 else angle


def cusps(sa: object, geometry: Geometry) -> list[Cusp]:
    """The cusps at fixed ``s_a``, all of them, proven; raises if any candidate stays undecided.

    Examples
    --------
    >>> from rpr3.core.designs import SIX_MODE_GEOMETRY
    >>> cusps(15, SIX_MODE_GEOMETRY)  # doctest: +SKIP
    """
    found, undecided = cusp_search(sa, geometry)
    if undecided:
        raise CertificationError(f"{len(undecided)} candidate cusp box(es) neither excluded nor proven "
                                 f"near (s_b, s_c) = {[(round(b, 6), round(c, 6)) for b, c in undecided]}")
    return found


def cusp_search(sa: object, geometry: Geometry) -> tuple[list[Cusp], list[tuple[float, float]]]:
    """The proven cusps at fixed ``s_a`` (``s_b, s_c > 0``) and the ``(s_b, s_c)`` of undecided candidates.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> found, undecided = cusp_search(15, __import__("rpr3.core.designs").core.designs.SIX_MODE_GEOMETRY)  # doctest: +SKIP
    """
    R, F = cusp_system(sa, geometry)
    R1 = R.derivative("tau")
    R2 = R1.derivative("tau")
    R3 = R2.derivative("tau")
    r2, r3 = R1.resultant(R2, "tau"), R.resultant(R2, "tau")
    system = [R, R1, R2]
    jac = [[g.derivative(v) for v in ("tau", "ub", "uc")] for g in system]
    found: list[Cusp] = []
    undecided: list[tuple[float, float]] = []
    old = ctx.prec
    ctx.prec, mpmath.mp.dps = 320, 80
    try:
        found.extend(_cusps_at_infinity(R, sa))
        for blo, bhi, clo, chi in _boxes(F, r2, r3):
            try:
                found.append(_prove(system, jac, R3, blo, bhi, clo, chi, sa))
            except CertificationError:
                undecided.append((float(blo) ** 0.5, float(clo) ** 0.5))
    finally:
        ctx.prec = old
    return sorted(found, key=lambda c: (c.sb, c.sc)), undecided


def _prove(system, jac, R3, blo, bhi, clo, chi, sa) -> Cusp:
    ub, uc = (blo + bhi) / 2, (clo + chi) / 2
    line = _univariate(system[0].subs({"ub": ub, "uc": uc}), 0)
    taus = [float(r.real.mid()) for r, _ in line.complex_roots()]
    for tau in sorted(set(taus), key=lambda v: abs(_eval(system[2], (mpmath.mpf(v), _mpf(ub), _mpf(uc)), _mpf))):
        try:
            x = _newton(system, jac, [mpmath.mpf(tau), _mpf(ub), _mpf(uc)])
        except ZeroDivisionError:
            continue
        if abs(x[1] - _mpf(ub)) > 1e-20 * (1 + abs(x[1])) or abs(x[2] - _mpf(uc)) > 1e-20 * (1 + abs(x[2])):
            continue  # Newton left the candidate box
        if _krawczyk(system, jac, x, 1e-25):
            box = tuple(arb(mpmath.nstr(v, 60), 1e-24 * (1 + abs(float(v)))) for v in x)
            if not _excludes_zero(_eval(R3, box, _arb)):
                raise CertificationError("a root of multiplicity above three")
            return Cusp(float(positive_rational(sa)), math.sqrt(float(x[1])), math.sqrt(float(x[2])), _alpha(float(x[0])))
    raise CertificationError("a candidate cusp box was neither excluded nor proven")
