"""Real roots of rational polynomials, isolated and refined exactly, and the sign of a ball.

Every real root the package reports is a rational interval with a proven sign
change of the square-free polynomial (one root inside), found by Arb's
isolation and then bisected with exact rational signs
(:func:`real_roots`, :func:`refine_root`); a ball is nonzero only when
:func:`excludes_zero` proves it.  Nothing here compares a float with a
tolerance.
"""

from __future__ import annotations

from typing import cast

from flint import acb, arb, fmpq, fmpq_poly, fmpz, fmpz_poly

from ..errors import CertificationError

__all__ = ["exact_midpoint", "excludes_zero", "refine_root", "real_roots"]


def excludes_zero(x: arb) -> bool:
    """True when the ball ``x`` is proven nonzero (every point of it).

    Examples
    --------
    >>> excludes_zero(arb(1, 0.5)), excludes_zero(arb(0, 1e-30))
    (True, False)
    """
    return bool(x > 0 or x < 0)


def exact_midpoint(x: object) -> fmpq:
    """The midpoint of the arb ``x`` as an exact rational (a dyadic number).

    Examples
    --------
    >>> from flint import arb
    >>> exact_midpoint(arb("0.375 +/- 0.1"))
    3/8
    """
    man, exp = x.mid().man_exp()  # type: ignore[attr-defined]
    return fmpq(man) * fmpq(2) ** int(exp) if exp >= 0 else fmpq(man, fmpz(2) ** int(-exp))


def refine_root(sqf: fmpq_poly, lo: fmpq, hi: fmpq, eps: fmpq) -> tuple[fmpq, fmpq]:
    """Bisect ``[lo, hi]`` (a sign change of the square-free ``sqf``, one root) below width ``eps``.

    The interval never shrinks to a point: a rational root met at a midpoint
    is kept strictly inside, so the result is always an open isolating interval.

    Examples
    --------
    >>> lo, hi = refine_root(fmpq_poly([-1, 2]), fmpq(0), fmpq(1), fmpq(1, 100))
    >>> lo < fmpq(1, 2) < hi, hi - lo < fmpq(1, 100)
    (True, True)
    """
    slo = sqf(lo) > 0
    while hi - lo >= eps:
        mid = (lo + hi) / 2
        sm = sqf(mid)
        if sm == 0:  # a simple root exactly at mid: keep it strictly inside
            lo, hi = (lo + mid) / 2, (mid + hi) / 2
            slo = sqf(lo) > 0
        elif (sm > 0) == slo:
            lo = mid
        else:
            hi = mid
    return lo, hi


def real_roots(poly: fmpq_poly, *, bits: int = 60, positive: bool = False) -> list[tuple[fmpq, fmpq]]:
    """Isolating intervals ``(lo, hi)`` of the real (or the positive) roots, of width below ``2**-bits``.

    ``fmpz_poly.complex_roots`` (arb) isolates the roots of the square-free
    part in disjoint balls, real ones with an exactly zero imaginary part.  Each
    real root gets a rational interval with a proven sign change of the
    square-free part that lies inside the gap to the other balls (so it holds
    exactly that root; a root that is exactly rational gets a small interval
    around it), which is then bisected with exact rational signs.  Nothing is
    decided in floating point.  Each interval is open: its end points are not roots.

    Examples
    --------
    >>> roots = real_roots(fmpq_poly([-2, 0, 1]) * fmpq_poly([1, 1]), positive=True)
    >>> [(float(lo), hi - lo <= fmpq(1, 2**60)) for lo, hi in roots]
    [(1.4142135623730951, True)]
    >>> [float((lo + hi) / 2) for lo, hi in real_roots(fmpq_poly([0, -1, 0, 1]))]  # -1, 0, 1 exactly
    [-1.0, 0.0, 1.0]
    """
    if poly.degree() <= 0:
        return []
    sqf = poly / poly.gcd(poly.derivative())
    num = fmpz_poly(list(sqf.numer()))
    eps = fmpq(1, fmpz(2) ** bits)
    # python-flint's stub says list[acb]; fmpz_poly.complex_roots really returns (root, multiplicity) pairs
    balls = [r for r, _ in cast("list[tuple[acb, int]]", num.complex_roots())]
    # from the exact midpoint and radius: arb's lower() and upper() round to the working
    # precision, which can merge the spans of two roots closer than 2**-53 (relative)
    spans = []
    for r in balls:
        mid, rad = exact_midpoint(r.real.mid()), exact_midpoint(r.real.rad())
        spans.append((mid - rad, mid + rad))
    out = []
    for k, r in enumerate(balls):
        if r.imag != 0 or (positive and not r.real > 0):
            continue
        lo, hi = spans[k]
        # room to the nearest other root ball, so a widened interval still holds one root
        gaps = [a - hi for a, _ in spans if a > hi] + [lo - b for _, b in spans if b < lo]
        room = first = min(gaps) / 4 if gaps else fmpq(1)
        while sqf(lo) == 0 or sqf(hi) == 0 or (sqf(lo) > 0) == (sqf(hi) > 0):
            if room < eps * eps:  # cannot happen for a simple root of a square-free polynomial
                raise CertificationError("root enclosure without a sign change")
            lo, hi, room = lo - room, hi + room, room / 2
            if positive and lo <= 0:
                lo = spans[k][0] / 2
        # end points on the grid of eps/8, outward, where the room allows (less than a
        # quarter of the gap is added): short dyadic end points, widths of about eps
        grid = eps / 8
        if grid <= first:
            glo, ghi = fmpq((lo / grid).floor()) * grid, fmpq((hi / grid).ceil()) * grid
            if sqf(glo) != 0 and sqf(ghi) != 0 and not (positive and glo <= 0):
                lo, hi = glo, ghi
        out.append(refine_root(sqf, lo, hi, eps))
    return sorted(out)
