"""Exact real-root counts and isolating intervals of rational polynomials, by Sturm sequences.

The circle roots of a self-inversive polynomial other than ``t = 1`` are the
real roots of its rational Cayley form (:mod:`rpr3.certify.roots`), whose
coefficients span hundreds of orders of magnitude on designs with widely
spread lengths; arb's complex isolation (:mod:`rpr3.certify.isolate`) slows
down by orders of magnitude there, and it isolates every complex root where
only the real ones are asked for.  Sturm sequences over Q find the real roots alone:

* **Counting** (:func:`real_root_count`): the sign changes of the Sturm
  sequence ``P, P', -rem(P, P'), ...`` at ``-inf`` and ``+inf`` differ by the
  number of distinct real roots, read from leading coefficients and degrees
  in exact rational arithmetic.
* **Isolating** (:func:`real_root_intervals`): the sequence of each
  square-free factor is evaluated at dyadic points, bisecting ``(-M, M)``
  (``M`` Cauchy's bound raised to a power of two), a sign read from a ball
  that excludes zero, else from the exact value, until each interval holds
  one root; the interval is then narrowed by a Newton proposal that counts
  only once exact signs confirm it, or else by exact bisection.

Nothing is decided by comparing a float with a tolerance.

Examples
--------
>>> P = fmpq_poly([-2, 0, 1]) * fmpq_poly([1, 0, 1])
>>> real_root_count(P), [(float(lo), k) for lo, hi, k in real_root_intervals(P)]
(2, [(-1.4142135623730951, 1), (1.4142135623730951, 1)])
"""

from __future__ import annotations

from itertools import pairwise

from flint import arb, arb_poly, ctx, fmpq, fmpq_poly

from .isolate import exact_midpoint

__all__ = ["real_root_count", "real_root_intervals"]


def _sturm_chain(P: fmpq_poly) -> list[fmpq_poly]:
    """``P, P', -rem(P, P'), ...``: the Sturm sequence of ``P`` (its last term is ``gcd(P, P')``)."""
    chain = [P, P.derivative()]
    while not chain[-1].is_zero() and chain[-1].degree() > 0:
        chain.append(-(chain[-2] % chain[-1]))
    return [p for p in chain if not p.is_zero()]


def _variations_at_infinity(chain: list[fmpq_poly], direction: int) -> int:
    """Sign changes along the chain at ``+inf`` (``direction = 1``) or ``-inf`` (``-1``)."""
    signs = [(p.leading_coefficient() > 0) == (direction > 0 or p.degree() % 2 == 0) for p in chain]
    return sum(1 for a, b in pairwise(signs) if a != b)


def real_root_count(P: fmpq_poly) -> int:
    """The number of distinct real roots of the rational ``P``, exactly (Sturm's theorem).

    No root is isolated: the count holds however far apart or close the roots
    lie, in exact rational arithmetic.

    Examples
    --------
    >>> real_root_count(fmpq_poly([-2, 0, 1]) ** 2 * fmpq_poly([1, 0, 1]) * fmpq_poly([0, 1]))
    3
    """
    if P.degree() <= 0:
        return 0
    chain = _sturm_chain(P)
    return _variations_at_infinity(chain, -1) - _variations_at_infinity(chain, 1)


def _variations(chain: list[fmpq_poly], balls: list[arb_poly], x: fmpq) -> int:
    """Sign changes along the chain at ``x`` (zeros dropped).

    Each sign is read from the chain's ball polynomial at ``x`` (exact when
    ``x`` is dyadic) where the ball excludes zero, else from the exact value.
    """
    point, signs = arb(x), []
    for p, ball in zip(chain, balls):
        v = ball(point)
        if not (v > 0 or v < 0):
            exact = p(x)
            if exact == 0:
                continue
            signs.append(exact > 0)
        else:
            signs.append(bool(v > 0))
    return sum(1 for a, b in pairwise(signs) if a != b)


def real_root_intervals(P: fmpq_poly, bits: int = 60) -> list[tuple[fmpq, fmpq, int]]:
    """``(lo, hi, multiplicity)`` of each distinct real root of ``P``, by position, exactly.

    Each interval holds that root and no other; it is bisected (Sturm counts,
    then sign changes of the square-free factor) to a width below
    ``2**-bits`` times the root's magnitude (or ``2**-bits``), or is the point
    ``(r, r)`` of a rational root ``r``.  Multiplicities come from FLINT's
    square-free factorisation; nothing is decided in floating point, however
    far apart the roots lie.

    Examples
    --------
    >>> [(float(lo), k) for lo, hi, k in real_root_intervals(fmpq_poly([-2, 0, 1]) ** 2 * fmpq_poly([1, 1]))]
    [(-1.4142135623730951, 2), (-1.0, 1), (1.4142135623730951, 2)]
    """
    out: list[tuple[fmpq, fmpq, int]] = []
    if P.degree() <= 0:
        return out
    saved = ctx.prec
    try:
        ctx.prec = 128
        for factor, k in P.factor_squarefree()[1]:
            if factor.degree() < 1:
                continue
            chain = _sturm_chain(factor)
            balls = [arb_poly(p.coeffs()) for p in chain]
            # Cauchy's bound, raised to a power of two: every root lies in (-M, M), and every
            # bisection point is a dyadic number, exact as a ball.
            ratio = max(abs(c) for c in factor.coeffs()[:-1]) / abs(factor.leading_coefficient())
            bound = fmpq(2) ** max(1, int(ratio.p).bit_length() - int(ratio.q).bit_length() + 2)
            ends = (_variations(chain, balls, -bound), _variations(chain, balls, bound))
            pending = [(-bound, bound, *ends)]
            while pending:
                lo, hi, v_lo, v_hi = pending.pop()
                if v_lo - v_hi == 1:
                    out.append((*_refine(factor, lo, hi, bits), k))
                elif v_lo - v_hi > 1:
                    mid = (lo + hi) / 2
                    v_mid = _variations(chain, balls, mid)
                    pending += [(lo, mid, v_lo, v_mid), (mid, hi, v_mid, v_hi)]
    finally:
        ctx.prec = saved
    return sorted(out)


def _refine(sqf: fmpq_poly, lo: fmpq, hi: fmpq, bits: int) -> tuple[fmpq, fmpq]:
    """The one root of the square-free ``sqf`` in ``(lo, hi]``, in an interval ``2**-bits`` wide (relative).

    Newton's iteration in ball arithmetic proposes the root (fast); the
    proposal counts only once exact signs of ``sqf`` at both ends of its
    interval differ (there is one root in ``(lo, hi]``, so it is inside).
    Where that fails, exact bisection.  ``lo`` may be another root (the
    interval is open there): signs are taken against ``hi``'s.
    """
    if sqf(hi) == 0:
        return hi, hi
    s_hi = sqf(hi) > 0
    scale = fmpq(1, 2**bits)
    saved = ctx.prec
    try:
        ctx.prec = 2 * bits + 16
        p, dp = arb_poly(sqf.coeffs()), arb_poly(sqf.derivative().coeffs())
        x = (arb(lo) + arb(hi)) / 2
        for _ in range(bits):  # quadratic convergence: a handful of steps, unless the start is poor
            step = (p(x) / dp(x)).mid()
            if not step.is_finite():
                break
            x = (x - step).mid()
            # (float comparisons of midpoints: this only proposes; the exact signs below decide)
            if abs(float(step)) <= abs(float(x)) * 2.0 ** (-bits - 2):
                break
        guess = exact_midpoint(x) if x.is_finite() else None
    finally:
        ctx.prec = saved
    if guess is not None and lo < guess < hi:
        width = scale * max(abs(guess), fmpq(1)) / 2
        a, b = max(lo, guess - width), min(hi, guess + width)
        fa, fb = sqf(a), sqf(b)
        if fa == 0 and a != lo:
            return a, a
        if fb == 0:
            return b, b
        if a != lo and (fa > 0) != (fb > 0):
            return a, b
    while hi - lo > scale * max(abs(lo), abs(hi), fmpq(1)):
        mid = (lo + hi) / 2
        value = sqf(mid)
        if value == 0:
            return mid, mid
        if (value > 0) == s_hi:
            hi = mid
        else:
            lo = mid
    return lo, hi
