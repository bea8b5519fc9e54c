"""Postures tracked, with proof, along a closed loop of leg lengths.

The loop is the closed polygon through ``N`` rational points of the circle
``(s_b, s_c) = (b0 + r cos theta, c0 + r sin theta)`` at fixed ``s_a``; it
starts at the first sample with the most real postures (inside a cusp's
wedge when the loop goes around a cusp).  The postures are the real roots of
the Cayley form ``R(tau; u)`` of :func:`rpr3.singular.curve.cayley_form`
(``tau = oo`` is ``t = 1``; a second chart ``sigma = 1/tau`` is used for
``|tau| > 3``).

**At the samples** every real root is isolated exactly (rational intervals,
signs of exact rational polynomials, :func:`rpr3.certify.isolate.real_roots`).

**Along a segment** (legs linear in ``lambda in [0, 1]``) each root is carried
by steps ``Lambda = [lambda_0, lambda_1]``: an interval ``J`` is accepted when,
in ball arithmetic over the whole of ``Lambda``, ``R'`` excludes zero on ``J``
(at most one root of ``R(.; lambda)`` in ``J`` for each ``lambda``) and ``R``
has strict opposite signs at the two ends of ``J`` (at least one).  So the root
is a continuous function of ``lambda`` inside ``J`` over ``Lambda`` -- no other
root meets it.  At ``lambda_1`` (rational legs) it is re-isolated exactly
inside ``J`` and the next step starts there.  A step that cannot be accepted
down to ``2**-24`` of the segment marks the root untracked (two roots meet:
the loop crosses the singular curve for that pair).  At the end of a segment
the carried root's ball on the unit circle overlaps exactly one of the next
sample's root balls, which are disjoint: that is the matching.

The permutation of the tracked roots after one turn is the assembly-mode
change; it is not the identity when the loop goes around a cusp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from flint import acb, arb, arb_poly, ctx, fmpq, fmpq_mpoly, fmpq_poly

from ..certify.isolate import excludes_zero, real_roots, refine_root
from ..core.angles import circle_alpha
from ..core.convert import fraction_to_fmpq
from ..core.geometry import Geometry
from ..core.numbers import positive_rational
from ..errors import InputError
from .curve import CTX, cayley_form

__all__ = ["Track", "track_loop"]

_SWITCH = fmpq(3)  # chart 0 (tau) while |tau| <= 3, chart 1 (sigma = 1/tau) beyond
_MIN_STEP = fmpq(1, 2**24)
_WIDTH = fmpq(1, 2**60)


@dataclass(frozen=True)
class Track:
    """A loop of legs and the postures carried along it.

    Attributes
    ----------
    sa : float
    legs : list of (Fraction, Fraction)
        The samples ``(s_b, s_c)``, in order; the loop closes back on ``legs[0]``.
    alphas : list of list of float
        Per sample, the orientations (degrees) of the real postures, ascending.
    paths : list of list of int or None
        For each posture of sample 0, its index in ``alphas[k]`` at samples
        ``k = 0..N`` (``N`` is sample 0 again), or None when it was not
        carried through (it meets another posture on the way).
    """

    sa: float
    legs: list[tuple[Fraction, Fraction]]
    alphas: list[list[float]]
    paths: list[list[int] | None]

    @property
    def permutation(self) -> dict[int, int]:
        """Start index -> index after one turn, for the postures carried all the way."""
        return {p[0]: p[-1] for p in self.paths if p is not None}

    @property
    def mode_changed(self) -> bool:
        """True when a carried posture comes back as another one (an assembly-mode change)."""
        return any(a != b for a, b in self.permutation.items())

    def to_dict(self) -> dict[str, object]:
        """The JSON of ``python -m rpr3 track`` (see :mod:`rpr3.cli.singular`)."""
        return {
            "sa": self.sa,
            "samples": len(self.legs),
            "legs": [[float(b), float(c)] for b, c in self.legs],
            "alphas": self.alphas,
            "paths": self.paths,
            "permutation": {str(k): v for k, v in sorted(self.permutation.items())},
            "mode_changed": self.mode_changed,
        }


def _coefficients(R: fmpq_mpoly, chart: int) -> list[fmpq_mpoly]:
    """Coefficients in the chart variable of ``R`` (``sigma**n R(1/sigma)`` in chart 1), in ``(u_a, u_b, u_c)``."""
    n = R.degrees()[0]
    out = [CTX.constant(0) for _ in range(n + 1)]
    for m, c in zip(R.monoms(), R.coeffs()):
        k = int(m[0]) if chart == 0 else n - int(m[0])
        out[k] += CTX.from_dict({(0,) + tuple(m[1:]): c})
    return out


def _at(coeffs: list[fmpq_mpoly], u: tuple) -> list:
    """Coefficient values at ``u = (u_a, u_b, u_c)`` (rationals or balls)."""
    vals = []
    for f in coeffs:
        total: int | fmpq | arb = 0
        for m, c in zip(f.monoms(), f.coeffs()):
            term = c if not isinstance(u[0], arb) else arb(c)
            for v, e in zip(u, m[1:]):
                if e:
                    term = term * v ** int(e)
            total = total + term
        vals.append(total)
    return vals


def _isolate(
    coeffs: tuple[list[fmpq_mpoly], list[fmpq_mpoly]], u: tuple[fmpq, fmpq, fmpq]
) -> list[tuple[int, fmpq, fmpq]]:
    """Every real root at rational legs, once: ``(chart, lo, hi)``; chart 0 owns ``|tau| <= 3``."""
    out = []
    for chart in (0, 1):
        poly = fmpq_poly(_at(coeffs[chart], u))
        for lo, hi in real_roots(poly, bits=60):
            sqf = poly / poly.gcd(poly.derivative())
            while lo < _SWITCH < hi or lo < -_SWITCH < hi or lo < 1 / _SWITCH < hi or lo < -1 / _SWITCH < hi:
                lo, hi = refine_root(sqf, lo, hi, (hi - lo) / 2)
            inner = max(abs(lo), abs(hi)) <= _SWITCH if chart == 0 else max(abs(lo), abs(hi)) < 1 / _SWITCH
            if inner:
                out.append((chart, lo, hi))
    return out


def _circle(chart: int, lo: fmpq, hi: fmpq) -> acb:
    """The ball of ``t = (tau - i)/(tau + i)`` over the interval (``tau = 1/sigma`` in chart 1)."""
    x = arb(lo).union(arb(hi))
    return acb(x, -1) / acb(x, 1) if chart == 0 else acb(1, -x) / acb(1, x)


def _carry(coeffs, slopes, chart: int, lo: fmpq, hi: fmpq, legs0: tuple, legs1: tuple) -> tuple[int, fmpq, fmpq] | None:
    """Carry one root from ``lambda = 0`` to ``1`` (module docstring), or None when a step fails.

    ``slopes[chart][k]`` are the partial derivatives of coefficient ``k`` in
    ``(u_a, u_b, u_c)``; the sign of ``R`` at the ends of ``J`` over a step
    uses the mean-value form ``R(x; mid) + (Lambda - mid) dR/dlambda(x; Lambda)``,
    much tighter than evaluating with ball coefficients.
    """
    lam, h = fmpq(0), fmpq(1, 8)
    d = [b - a for a, b in zip(legs0, legs1)]
    while lam < 1:
        nxt = min(fmpq(1), lam + h)
        L = arb(lam).union(arb(nxt))
        u = tuple((arb(a) + L * e) ** 2 for a, e in zip(legs0, d))
        poly = arb_poly(_at(coeffs[chart], u))  # R over the step: for the sign of R'
        mid = (lam + nxt) / 2
        centre = arb_poly(_at(coeffs[chart], tuple(arb((a + mid * e) ** 2) for a, e in zip(legs0, d))))
        rate = arb_poly(
            [
                sum((2 * (arb(a) + L * e) * e * v for a, e, v in zip(legs0, d, _at(row, u))), arb(0))
                for row in slopes[chart]
            ]
        )  # dR/dlambda over the step, coefficient-wise
        half = arb(0, float((nxt - lam) / 2) * (1 + 2**-40))
        # the mean-value form R(x; Lambda) of this step (loop values bound as defaults)
        value = lambda x, c=centre, h=half, r=rate: c(x) + h * r(x)  # noqa: E731
        exact = fmpq_poly(_at(coeffs[chart], tuple((a + nxt * e) ** 2 for a, e in zip(legs0, d))))
        guess = _predict(exact, lo, hi)
        ok = False
        if guess is not None:
            for widen in (1, 4, 16, 64):  # ball overestimation needs a wider J
                mid, spread = (guess[0] + guess[1]) / 2, (guess[1] - guess[0]) * widen / 2
                a, b = mid - spread, mid + spread
                if not excludes_zero(poly.derivative()(arb(a).union(arb(b)))):
                    break
                ends = value(arb(a)), value(arb(b))
                if (ends[0] > 0 and ends[1] < 0) or (ends[0] < 0 and ends[1] > 0):
                    ok = True
                    break
        if not ok:
            h /= 2
            if h < _MIN_STEP:
                return None
            continue
        sqf = exact / exact.gcd(exact.derivative())
        lo, hi = refine_root(sqf, a, b, _WIDTH) if sqf(a) != 0 and sqf(b) != 0 else (a, b)
        lam, h = nxt, min(h * 2, fmpq(1, 4))
        if chart == 0 and min(abs(lo), abs(hi)) > _SWITCH:
            chart, lo, hi = 1, 1 / hi, 1 / lo
        elif chart == 1 and min(abs(lo), abs(hi)) > 1 / _SWITCH:
            chart, lo, hi = 0, 1 / hi, 1 / lo
    return chart, lo, hi


def _predict(exact: fmpq_poly, lo: fmpq, hi: fmpq) -> tuple[fmpq, fmpq] | None:
    """An interval around the old root and the nearest sign change of ``exact`` (the root one step on)."""
    x0 = (lo + hi) / 2
    f = [float(c) for c in exact.coeffs()]
    df = [k * c for k, c in enumerate(f)][1:]
    x = float(x0)
    for _ in range(30):  # Newton in floats: only a guess, checked in ball arithmetic by the caller
        dv = sum(c * x**k for k, c in enumerate(df))
        if dv == 0 or not math.isfinite(dv):
            return None
        x -= sum(c * x**k for k, c in enumerate(f)) / dv
    if not math.isfinite(x):
        return None
    x1 = fraction_to_fmpq(Fraction(x))
    span = abs(x1 - x0) + (hi - lo) + fmpq(1, 2**40)
    a, b = min(x0, x1) - span / 2, max(x0, x1) + span / 2
    return (a, b) if a < b else None


def track_loop(
    sa: object, center: tuple[object, object], radius: object, geometry: Geometry, samples: object = 48
) -> Track:
    """Carry every real posture around the loop of legs of the module docstring.

    Examples
    --------
    >>> from rpr3.core.designs import GENERAL_GEOMETRY
    >>> loop = track_loop(3, ("5", "3"), "1/10", GENERAL_GEOMETRY, samples=6)
    >>> [len(a) for a in loop.alphas], loop.mode_changed
    ([2, 2, 2, 2, 2, 2], False)
    """
    if not isinstance(samples, int) or samples < 4:
        raise InputError(f"samples must be an integer from 4 up, got {samples!r}")
    a = fraction_to_fmpq(positive_rational(sa))
    b0, c0, r = (positive_rational(v) for v in (*center, radius))
    pts = []
    for k in range(samples):
        theta = 2 * math.pi * k / samples
        sb = b0 + Fraction(math.cos(theta)).limit_denominator(10**6) * r
        sc = c0 + Fraction(math.sin(theta)).limit_denominator(10**6) * r
        if sb <= 0 or sc <= 0:
            raise InputError("the loop leaves the positive quadrant of (s_b, s_c)")
        pts.append((sb, sc))
    old = ctx.prec
    ctx.prec = 128
    try:
        return _track(a, pts, cayley_form(geometry))
    finally:
        ctx.prec = old


def _track(a: fmpq, pts: list[tuple[Fraction, Fraction]], R: fmpq_mpoly) -> Track:
    samples = len(pts)
    coeffs = (_coefficients(R, 0), _coefficients(R, 1))
    slopes = tuple([[c.derivative(v) for v in ("ua", "ub", "uc")] for c in cs] for cs in coeffs)
    legs = [(a, fraction_to_fmpq(sb), fraction_to_fmpq(sc)) for sb, sc in pts]
    roots = [_isolate(coeffs, (x * x, y * y, z * z)) for x, y, z in legs]
    start = max(range(samples), key=lambda k: (len(roots[k]), -k))
    legs, pts, roots = (
        legs[start:] + legs[:start],
        pts[start:] + pts[:start],
        roots[start:] + roots[:start],
    )
    balls = [[_circle(*x) for x in rs] for rs in roots]
    order = [sorted(range(len(bs)), key=lambda i: circle_alpha(bs[i])) for bs in balls]
    rank = [{i: j for j, i in enumerate(o)} for o in order]
    paths: list[list[int] | None] = []
    for i0 in range(len(roots[0])):
        path = [rank[0][i0]]
        current = roots[0][i0]
        state: tuple[int, fmpq, fmpq] | None = current
        for k in range(samples):
            nxt = (k + 1) % samples
            state = _carry(coeffs, slopes, *current, legs[k], legs[nxt])
            if state is None:
                break
            ball = _circle(*state)
            hits = [j for j, other in enumerate(balls[nxt]) if ball.overlaps(other)]
            if len(hits) != 1:
                state = None
                break
            current = state = roots[nxt][hits[0]]
            path.append(rank[nxt][hits[0]])
        paths.append(path if state is not None else None)
    alphas = [[circle_alpha(bs[i]) for i in o] for bs, o in zip(balls, order)]
    return Track(float(a), pts, alphas, paths)
