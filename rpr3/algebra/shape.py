"""The reduced lex basis in shape form, computed and certified without Buchberger.

:mod:`rpr3.algebra.sextic` gives an element ``S(t)`` of the position ideal ``I``
(``t = cisbar_alpha``) and, where ``D(t)`` is invertible, every other
coordinate as a rational function of ``t``.  Split ``S = S1 * S2`` with ``S2``
collecting the roots of ``D`` (with their multiplicity in ``S``) and ``S1``
coprime to ``D``.  Then:

* ``I + <S2> = <1>`` when ``N_x`` and ``N_y`` have no common root with ``S2``:
  the elements ``s_a t D cis_a + N_x`` and ``s_a D cisbar_a + N_y`` of ``I``
  (Cramer's rule before the division) are units near each root of ``S2``,
  because ``D`` is nilpotent there.  Those roots of ``S`` are spurious, no
  solution lies over them, and ``I = I + <S1>`` (``S1, S2`` are coprime and
  ``S1 S2`` is in ``I``).  In the paper's similar triangles ``S2`` is the
  quadratic ``(t - p_ab/d_ab)(t - conj(d_ab/p_ab))`` and ``S1`` the quartic.
* modulo ``S1`` the denominator ``D`` is invertible, so ``I`` contains
  ``x - h_x(t)`` for every coordinate ``x``, with ``h_x`` reduced modulo
  ``E = S1 / lc(S1)``.  Conversely ``f1..f8`` vanish modulo those elements:
  ``f1..f4, f8`` by construction, ``f5`` because ``N_x N_y - s_a**2 t D**2 =
  S`` is divisible by ``E``, and ``f6, f7`` because the two linear equations
  hold identically after Cramer's rule.  So ``I = <x - h_x(t), E(t)>``.  The leading
  monomials ``cis_a, ..., cisbar_c, t**deg E`` are coprime, which makes this
  set a Groebner basis, and it is reduced: it *is* the reduced lex basis, in
  shape form, whatever the multiplicities of the roots of ``E`` (a singular
  posture is a double root of ``E`` and still passes).

When either certificate fails (``D`` and ``N_x``, ``N_y`` share a root of
``S``: two solutions with the same orientation, or a curve of them) the
ideal is not in shape position with respect to ``cisbar_alpha`` and
:func:`shape_basis` raises :class:`NotInShapePosition`;
:func:`rpr3.algebra.groebner.reduced_basis` then runs sympy's Buchberger instead.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from flint import fmpq, fmpz

from ..core.geometry import Geometry
from ..errors import NotInShapePosition
from .gausspoly import GaussPoly
from .pair import GaussPair
from .sextic import SexticParts, exact_sextic_parts, legs_to_fmpq

__all__ = ["NotInShapePosition", "ShapeBasis", "shape_basis", "shape_basis_of", "split_spurious"]


def split_spurious(S: GaussPoly, D: GaussPoly) -> tuple[GaussPoly, GaussPoly]:
    """``(S1, S2)``, both monic, with ``S1 S2 = S / lc(S)`` and ``S1`` coprime to ``D``.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> split_spurious((t - 2) * (t - 2) * (t + 1), t - 2)
    (GaussPoly(t + 1), GaussPoly(t**2 - 4*t + 4))
    """
    S1, S2 = S.monic(), GaussPoly.const(1)
    g = S1.gcd(D)
    while g.degree() > 0:
        S1 = S1.divrem(g)[0]
        S2 = S2 * g
        g = S1.gcd(g)
    return S1, S2


@lru_cache(maxsize=1)
def _options() -> Any:
    # The options sympy's groebner() attaches to its result, so that the two
    # GroebnerBasis objects compare equal.
    from sympy import QQ_I
    from sympy.polys import polyoptions

    from ..core.ideal import VARIABLES

    return polyoptions.build_options(VARIABLES, {"domain": QQ_I, "order": "lex", "polys": False})


@dataclass(frozen=True)
class ShapeBasis:
    """The reduced lex basis ``x - h_x(t)`` (``x`` = ``cis_a, ..., cisbar_c``), ``E(t)``.

    Attributes
    ----------
    eliminant : GaussPoly
        The monic ``E`` in ``t = cisbar_alpha``; the constant ``1`` when the
        equations have no complex solution.
    coordinates : tuple of GaussPoly
        ``h_x`` for the first seven variables of :data:`rpr3.core.ideal.VARIABLES`,
        each of degree below ``deg E``; empty when inconsistent.
    spurious : GaussPoly
        ``S2``: the factor of ``S`` over which no solution lies.
    parts : SexticParts
    """

    eliminant: GaussPoly
    coordinates: tuple[GaussPoly, ...]
    spurious: GaussPoly
    parts: SexticParts

    def __repr__(self) -> str:
        return f"ShapeBasis(degree={self.eliminant.degree()}, consistent={self.is_consistent})"

    @property
    def is_consistent(self) -> bool:
        return self.eliminant.degree() > 0

    def groebner(self) -> Any:
        """The same ``sympy.GroebnerBasis`` object that ``sympy.groebner`` returns (imports sympy)."""
        import sympy
        from sympy import QQ_I, Poly
        from sympy.polys.polyclasses import DMP

        opt = _options()
        gens = opt.gens
        n = len(gens)
        if not self.is_consistent:
            return sympy.GroebnerBasis._new([Poly.new(DMP(_nest([QQ_I.one], n - 1), QQ_I, n - 1), *gens)], opt)
        # sympy's dense recursive representation, built directly: going
        # through Poly.from_dict costs more than computing the basis.
        polys = []
        for i, h in enumerate(self.coordinates):
            rest = n - 2 - i  # variables strictly between x_i and cisbar_alpha
            rep = [_nest([QQ_I.one], rest), _nest(_dense(-h), rest)]
            polys.append(Poly.new(DMP(_nest(rep, i), QQ_I, n - 1), *gens))
        polys.append(Poly.new(DMP(_nest(_dense(self.eliminant), n - 1), QQ_I, n - 1), *gens))
        return sympy.GroebnerBasis._new(polys, opt)


def _dense(f: GaussPoly) -> list:
    """Coefficients of ``f`` as ``QQ_I`` elements, highest degree first (sympy's dense form)."""
    return list(reversed(f.to_qq_i()))


def _nest(rep: list, levels: int) -> list:
    """``rep`` as a polynomial of degree zero in ``levels`` further leading variables."""
    for _ in range(levels):
        rep = [rep]
    return rep


def shape_basis(ideal: Any) -> ShapeBasis:
    """Certified shape basis of a :class:`~rpr3.core.ideal.PositionIdeal`, or :class:`NotInShapePosition`.

    Examples
    --------
    >>> from rpr3.core.ideal import position_ideal
    >>> B = shape_basis(position_ideal([2, "7/2", "5/2"]))
    >>> B.eliminant
    GaussPoly(t**4 - 213*t**3/50 + 165857*t**2/25600 - 213*t/50 + 1)
    >>> B.spurious
    GaussPoly(t**2 - 5*t/2 + 1)
    """
    return shape_basis_of(ideal.legs, ideal.geometry)


def _over_t(f: GaussPoly, E: GaussPoly) -> GaussPoly:
    """``f / t`` modulo ``E`` (``E(0) != 0``, ``deg f < deg E``): an exact shift.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> E = t * t - 2
    >>> (_over_t(t + 1, E) * t).rem(E)
    GaussPoly(t + 1)
    """
    a, b = f.coeff(0)
    c, d = E.coeff(0)
    norm = c * c + d * d
    g = f - E.scale((a * c + b * d) / norm, (b * c - a * d) / norm)  # g(0) = 0
    return GaussPoly(g.re.right_shift(1), g.im.right_shift(1))


def _over_d(numerators: list[GaussPoly], D: GaussPoly, E: GaussPoly) -> list[GaussPoly] | None:
    """``[G / D mod E for G in numerators]``, each of degree below ``deg E``, or ``None`` if ``gcd(D, E) != 1``.

    ``E`` need not be monic.

    ``D`` is small (degree two, the geometry's coefficients) and ``E`` large,
    so the work is modulo ``D``: with ``u = G / E`` in ``Q(i)[t]/(D)``,
    ``(G - u E) / D`` is an exact division and already reduced modulo ``E``.
    Other degrees of ``D`` (special geometries) take the linear solve of
    :meth:`GaussPoly.divmod_many`.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> D, E = t * t + 1, t * t * t - 2
    >>> [(w * D).rem(E) for w in _over_d([t, t + 3], D, E)] == [t, t + 3]
    True
    """
    if D.degree() != 2 or E.degree() < 2:
        return D.divmod_many(numerators, E)
    # Gaussian-integer arithmetic modulo D: every rational factor below is a
    # unit, so it may be dropped as long as it is divided out at the end.
    ((d0, d1, d2), _), ((r0, r1), k_e) = _integral(D), _integral(E.rem(D))
    # (r0 + r1 t)(x + y t) = N modulo D, with x = r0 d2 - r1 d1, y = -r1 d2, N = r0 x + r1**2 d0.
    x = r0 * d2 - r1 * d1
    y = -(r1 * d2)
    norm = r0 * x + r1 * r1 * d0
    if norm.re == 0 and norm.im == 0:
        return None
    conj_d = GaussPoly(D.re, -D.im)
    norm_d = D.re * D.re + D.im * D.im
    out = []
    for G in numerators:
        G = G.rem(E)
        (g0, g1), k_g = _integral(G.rem(D))
        # d2 (g0 + g1 t)(x + y t) = v0 + v1 t modulo D (d2 t**2 = -d1 t - d0)
        a, b, h = g0 * x, g0 * y + g1 * x, g1 * y
        v0, v1 = d2 * a - h * d0, d2 * b - h * d1
        # With g0 + g1 t = k_g G and r0 + r1 t = k_e E modulo D:
        # d2 N k_g G = k_e (v0 + v1 t) E modulo D, so H is a multiple of D
        # and H / D = c G / D modulo E for the Gaussian integer c = d2 N k_g.
        c = d2 * norm * k_g
        H = (
            G.scale(c.re, c.im) - E.scale(v0.re * k_e, v0.im * k_e) - E.shift(1).scale(v1.re * k_e, v1.im * k_e)
        ) * conj_d
        n = c.re * c.re + c.im * c.im
        out.append(GaussPoly(H.re // norm_d, H.im // norm_d).scale(fmpq(c.re, n), fmpq(-c.im, n)))
    return out


def _integral(f: GaussPoly) -> tuple[list[GaussPair], fmpz]:
    """``(coefficients of k f as Gaussian integers, k)`` for a positive integer ``k``; degree padded to one.

    Read off FLINT's numerators and common denominators: no gcd is taken.

    Examples
    --------
    >>> t = GaussPoly.gen()
    >>> coeffs, k = _integral(t.scale(fmpq(1, 2), fmpq(1, 3)) + 1)
    >>> [(c.re, c.im) for c in coeffs], k
    ([(6, 0), (3, 2)], 6)
    """
    dr, di = f.re.denom(), f.im.denom()
    n = max(f.degree(), 1) + 1
    zero = [fmpz(0)] * n
    re = ([c * di for c in f.re.numer().coeffs()] + zero)[:n]
    im = ([c * dr for c in f.im.numer().coeffs()] + zero)[:n]
    return [GaussPair(a, b) for a, b in zip(re, im)], dr * di


def shape_basis_of(legs: Sequence[Any], geometry: Geometry) -> ShapeBasis:
    """:func:`shape_basis` from already-parsed legs (``Fraction``) and a geometry, without sympy."""
    parts = exact_sextic_parts(legs_to_fmpq(legs), geometry)
    S, Nx, Ny, D = parts.sextic, parts.n_x, parts.n_y, parts.d
    # s_a cisbar_a = -N_y/D, s_a cis_a = -N_x/(t D), cis_alpha = 1/t, modulo E.
    # The work is modulo M, a multiple of E by a unit: S (or S / S2) has far
    # smaller coefficients than the monic E = S / L, and remainders modulo M
    # and E are the same polynomials.
    E, S2, M = S.monic(), GaussPoly.const(1), S
    quotients = _over_d([Nx, Ny], D, M)
    if quotients is None:
        # D shares roots with S: split them off.
        E, S2 = split_spurious(S, D)
        if S2.gcd(Nx).gcd(Ny).degree() > 0:
            raise NotInShapePosition(
                "the denominator D and both numerators vanish at a root of the sextic: "
                "cisbar_alpha does not separate the solutions there"
            )
        if E.degree() == 0:
            return ShapeBasis(eliminant=E, coordinates=(), spurious=S2, parts=parts)
        M = S.divrem(S2)[0]
        quotients = _over_d([Nx, Ny], D, M)
        if quotients is None:  # excluded: E is coprime to D
            raise NotInShapePosition("D is not invertible modulo the eliminant")
    t = GaussPoly.gen()
    inv_t = _over_t(GaussPoly.const(1), M)
    sa_x, sa_y = -_over_t(quotients[0], M), -quotients[1]
    s_a, s_b, s_c = parts.legs
    (p_b, p_c), (d_b, d_c) = parts.p, parts.d_base
    one = GaussPoly.const(1)
    cis = [
        sa_x * (1 / s_a),
        (sa_x + inv_t.scale(*p_b) - one.scale(*d_b)) * (1 / s_b),
        (sa_x + inv_t.scale(*p_c) - one.scale(*d_c)) * (1 / s_c),
        inv_t,
    ]
    cisbar = [
        sa_y * (1 / s_a),
        (sa_y + t.scale(p_b[0], -p_b[1]) - one.scale(d_b[0], -d_b[1])) * (1 / s_b),
        (sa_y + t.scale(p_c[0], -p_c[1]) - one.scale(d_c[0], -d_c[1])) * (1 / s_c),
    ]
    coordinates = tuple(h.rem(E) for h in cis + cisbar)
    return ShapeBasis(eliminant=E, coordinates=coordinates, spurious=S2, parts=parts)
