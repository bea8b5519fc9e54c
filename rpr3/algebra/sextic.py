"""The eliminant in closed form: the linear structure of ``f1..f4``.

Write ``t = cisbar_alpha``, ``x = cis_a``, ``y = cisbar_a``.  Modulo ``f8``
the orientation is ``cis_alpha = 1/t``; ``f1..f4`` give ``cis_b, cis_c,
cisbar_b, cisbar_c`` linearly in ``x, y, t, 1/t``; and ``f6, f7`` become,
after ``x y = 1`` (``f5``) and a factor ``t``, two equations *linear* in
``x, y``::

    s_a t P_k x + s_a q_k y + c_k = 0,        k = b, c

with ``P_k = conj(p_k) t - conj(d_k)``, ``q_k = p_k - d_k t`` and
``c_k = (s_a**2 - s_k**2) t + q_k P_k`` (``p_k, d_k`` the platform and base
sides of :mod:`rpr3.core.ideal`).  Cramer's rule gives

    s_a x = -N_x / (t D),   s_a y = -N_y / D,

    D = P_b q_c - P_c q_b,   N_x = c_b q_c - c_c q_b,   N_y = P_b c_c - P_c c_b,

and ``x y = 1`` turns into the sextic

    S(t) = N_x N_y - s_a**2 t D**2,

an element of the position ideal (each step above is an ideal operation;
no division happens before ``S`` is formed).  Its leading coefficient

    L = d_b d_c conj(p_b p_c) (conj(p_b) - conj(p_c)) (d_b - d_c)

depends on the geometry alone and is never zero; the constant coefficient is
``conj(L)``.  So ``S`` always has degree six and ``S* = S`` exactly, and the
monic ``S / L`` has ``(S/L)* = u (S/L)`` with ``u = L / conj(L)``
(:func:`unimodular_factor`): ``u = 1`` exactly when ``L`` is real, as in the
paper's geometry, and ``u != 1`` for a general one.

Leg lengths enter only through their squares, ``S`` is quadratic in them:
:func:`sextic_tensor` gives the coefficients once per geometry for the
vectorised solver of :mod:`rpr3.numeric.batch`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import TYPE_CHECKING

from flint import fmpq

from ..core.convert import fraction_to_fmpq
from ..core.geometry import Geometry, parse_legs
from ..core.numbers import QI
from ..errors import InvariantError
from .gausspoly import GaussPoly, gaussian_parts

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

__all__ = [
    "SexticParts",
    "sextic_parts",
    "exact_sextic_parts",
    "leading_coefficient",
    "unimodular_factor",
    "sextic_tensor",
    "sextic_pieces",
    "congruence_rotation",
    "LEG_MONOMIALS",
]


@dataclass(frozen=True)
class SexticParts:
    """The closed-form pieces for one geometry and one triple of legs (exact).

    Attributes
    ----------
    sextic : GaussPoly
        ``S(t)``, degree six, ``S* = S``.
    n_x, n_y, d : GaussPoly
        ``N_x``, ``N_y``, ``D``: ``s_a cis_a = -N_x/(t D)``, ``s_a cisbar_a = -N_y/D``.
    legs : tuple of flint.fmpq
        ``(s_a, s_b, s_c)``.
    p, d_base : tuple
        ``(p_b, p_c)`` and ``(d_b, d_c)`` as real and imaginary parts.
    """

    sextic: GaussPoly
    n_x: GaussPoly
    n_y: GaussPoly
    d: GaussPoly
    legs: tuple[fmpq, fmpq, fmpq]
    p: tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]
    d_base: tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]


@lru_cache(maxsize=64)
def _geometry_parts(
    geometry: Geometry,
) -> tuple[tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]], tuple[tuple[fmpq, fmpq], tuple[fmpq, fmpq]]]:
    return (
        (gaussian_parts(geometry.p_ab), gaussian_parts(geometry.p_ac)),
        (gaussian_parts(geometry.d_ab), gaussian_parts(geometry.d_ac)),
    )


def sextic_parts(legs: Sequence[object], geometry: Geometry) -> SexticParts:
    """``S, N_x, N_y, D`` exactly, over Q(i), with python-flint.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> s = sextic_parts([2, "7/2", "5/2"], PAPER_GEOMETRY).sextic
    >>> s.degree(), s.conjugate_reciprocal() == s
    (6, True)
    """
    return exact_sextic_parts(legs_to_fmpq(parse_legs(legs)), geometry)


def legs_to_fmpq(legs: Sequence[Fraction | int]) -> tuple[fmpq, fmpq, fmpq]:
    """Three parsed leg lengths ``(s_a, s_b, s_c)`` as ``fmpq``, exactly."""
    s_a, s_b, s_c = (fraction_to_fmpq(v) for v in legs)
    return (s_a, s_b, s_c)


@lru_cache(maxsize=64)
def _leg_free_parts(geometry: Geometry) -> tuple[GaussPoly, ...]:
    """``D``, ``t q_b``, ``t q_c``, ``t P_b``, ``t P_c``, ``q_b q_c (P_b - P_c)``, ``P_b P_c (q_c - q_b)``, ``t D**2``.

    With ``c_k = (s_a**2 - s_k**2) t + q_k P_k`` the legs enter ``N_x`` and
    ``N_y`` linearly, through two scalars each::

        N_x = (u_a - u_b) t q_c - (u_a - u_c) t q_b + q_b q_c (P_b - P_c)
        N_y = (u_a - u_c) t P_b - (u_a - u_b) t P_c + P_b P_c (q_c - q_b)

    (``u_k = s_k**2``), so everything else is computed once per geometry.
    """
    p, d = _geometry_parts(geometry)
    t = GaussPoly.gen()
    P = [t.scale(a, -b) - GaussPoly.const((c, -e)) for (a, b), (c, e) in zip(p, d)]
    q = [GaussPoly.const(z) - t.scale(*w) for z, w in zip(p, d)]
    D = P[0] * q[1] - P[1] * q[0]
    return (
        D,
        q[0].shift(1),
        q[1].shift(1),
        P[0].shift(1),
        P[1].shift(1),
        q[0] * q[1] * (P[0] - P[1]),
        P[0] * P[1] * (q[1] - q[0]),
        (D * D).shift(1),
    )


def exact_sextic_parts(s: tuple[fmpq, fmpq, fmpq], geometry: Geometry) -> SexticParts:
    """:func:`sextic_parts` for legs already read as positive ``fmpq``.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> parts = exact_sextic_parts((fmpq(2), fmpq(7, 2), fmpq(5, 2)), PAPER_GEOMETRY)
    >>> parts.sextic == parts.n_x * parts.n_y - parts.d * parts.d * GaussPoly.gen() * 4
    True
    """
    p, d = _geometry_parts(geometry)
    D, tq_b, tq_c, tP_b, tP_c, x0, y0, tD2 = _leg_free_parts(geometry)
    ua, ub, uc = (v * v for v in s)
    Nx = tq_c * (ua - ub) - tq_b * (ua - uc) + x0
    Ny = tP_b * (ua - uc) - tP_c * (ua - ub) + y0
    S = Nx * Ny - tD2 * ua
    return SexticParts(sextic=S, n_x=Nx, n_y=Ny, d=D, legs=s, p=p, d_base=d)


def leading_coefficient(geometry: Geometry) -> QI:
    """``L = d_b d_c conj(p_b p_c) (conj(p_b) - conj(p_c)) (d_b - d_c)``, the ``t**6`` coefficient of ``S``.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> leading_coefficient(PAPER_GEOMETRY)
    QI('28800')
    """
    g = geometry
    pb, pc, db, dc = g.p_ab, g.p_ac, g.d_ab, g.d_ac
    return db * dc * (pb * pc).conjugate() * (pb.conjugate() - pc.conjugate()) * (db - dc)


def unimodular_factor(geometry: Geometry) -> QI:
    """``u = L / conj(L)``: ``(S/L)* = u (S/L)`` for every choice of legs.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
    >>> unimodular_factor(PAPER_GEOMETRY)
    QI('1')
    >>> unimodular_factor(Geometry(0, 6, "-4+3*I", 0, 2, "3*I"))
    QI('-35263/35425 - 3384*I/35425')
    """
    L = leading_coefficient(geometry)
    return L / L.conjugate()


def congruence_rotation(geometry: Geometry) -> QI | None:
    """``t0`` with ``S = (t - t0)**2 S~`` for all legs, when the platform is directly congruent to the base.

    Directly congruent: turned by ``w0 = conj(t0)``, ``|w0| = 1``, the
    platform is the base translated (``p_k w0 = d_k``, ``k = b, c``).  At
    that orientation every leg is ``|O_a - A|``: the postures there form a
    circle when ``s_a = s_b = s_c`` and there are none otherwise, yet
    ``t0`` is a double root of ``S`` (and of ``D``) whatever the legs.
    ``None`` for every other geometry.

    Examples
    --------
    >>> from rpr3.core.designs import TRANSLATION_GEOMETRY
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> congruence_rotation(TRANSLATION_GEOMETRY), congruence_rotation(PAPER_GEOMETRY)
    (QI('1'), None)
    >>> S = sextic_parts([3, 4, 6], TRANSLATION_GEOMETRY).sextic
    >>> S.rem((GaussPoly.gen() - 1) * (GaussPoly.gen() - 1)).is_zero()
    True
    """
    w0 = geometry.d_ab / geometry.p_ab
    if w0 * geometry.p_ac != geometry.d_ac or w0.abs2() != 1:
        return None
    return w0.conjugate()


#: Exponents of ``(s_a**2, s_b**2, s_c**2)`` in the monomials of :func:`sextic_tensor`.
LEG_MONOMIALS: tuple[tuple[int, int, int], ...] = tuple(
    (i, j, k) for i in range(3) for j in range(3) for k in range(3) if i + j + k <= 2
)


@lru_cache(maxsize=64)
def sextic_pieces(geometry: Geometry) -> tuple[GaussPoly, ...]:
    """``S_m`` with ``S = sum_m u**m S_m`` exactly, ``u = (s_a**2, s_b**2, s_c**2)``, ``m`` in :data:`LEG_MONOMIALS`.

    ``N_x = X_0 + sum_k u_k X_k`` and ``N_y = Y_0 + sum_k u_k Y_k`` are
    linear in the squared legs (the ``X_k``, ``Y_k`` depend on the geometry
    alone), so ``S = N_x N_y - u_a t D**2`` is quadratic in them.  As ``S* =
    S`` for all real ``u``, each ``S_m`` is its own conjugate reciprocal at
    degree six.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> pieces = sextic_pieces(PAPER_GEOMETRY)
    >>> u = (fmpq(4), fmpq(49, 4), fmpq(25, 4))
    >>> S = GaussPoly.const(0)
    >>> for (i, j, k), piece in zip(LEG_MONOMIALS, pieces):
    ...     S = S + piece * (u[0] ** i * u[1] ** j * u[2] ** k)
    >>> S == sextic_parts([2, "7/2", "5/2"], PAPER_GEOMETRY).sextic
    True
    """
    _, tq_b, tq_c, tP_b, tP_c, x0, y0, tD2 = _leg_free_parts(geometry)
    X = (tq_c - tq_b, -tq_c, tq_b)
    Y = (tP_b - tP_c, tP_c, -tP_b)
    pieces = []
    for exps in LEG_MONOMIALS:
        legs = [v for v, e in enumerate(exps) for _ in range(e)]  # (1, 0, 1) -> [0, 2]: u_a u_c
        if not legs:
            pieces.append(x0 * y0)
        elif len(legs) == 1:
            (j,) = legs
            piece = X[j] * y0 + x0 * Y[j]
            pieces.append(piece - tD2 if j == 0 else piece)  # -u_a t D**2
        else:
            j, k = legs
            pieces.append(X[j] * Y[j] if j == k else X[j] * Y[k] + X[k] * Y[j])
    return tuple(pieces)


@lru_cache(maxsize=32)
def sextic_tensor(geometry: Geometry, *, reduced: bool = False) -> np.ndarray:
    """Complex coefficients of ``S`` as a polynomial in ``t`` and the squared legs.

    Parameters
    ----------
    geometry : Geometry
    reduced : bool
        For a directly congruent design (:func:`congruence_rotation`),
        the coefficients of ``t0 S / (t - t0)**2`` instead, of degree four
        and, like ``S``, equal to their own conjugate reciprocal; the
        division is exact, before rounding.  Other designs: ``S`` either way.

    Returns
    -------
    numpy.ndarray, complex, shape ``(len(LEG_MONOMIALS), 7)`` (or ``5``, reduced)
        Entry ``[m, k]`` is the coefficient of ``t**k`` times the leg monomial
        ``LEG_MONOMIALS[m]``, so that the coefficients of ``S`` for legs
        ``(s_a, s_b, s_c)`` are ``monomials @ tensor``.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> T = sextic_tensor(PAPER_GEOMETRY)
    >>> import numpy as np
    >>> u = np.array([4.0, 49 / 4, 25 / 4])
    >>> mono = np.array([np.prod(u ** np.array(e)) for e in LEG_MONOMIALS])
    >>> S = sextic_parts([2, "7/2", "5/2"], PAPER_GEOMETRY).sextic
    >>> bool(np.allclose(mono @ T, [complex(float(a), float(b)) for a, b in S.coeffs()]))
    True
    """
    import numpy as np  # only the batch route builds the tensor, once per geometry: the solve path stays light

    t0 = congruence_rotation(geometry) if reduced else None
    pieces = sextic_pieces(geometry)
    if t0 is not None:
        # (t - t0)**2 divides S for all legs, so it divides every piece: divide exactly, then round
        t = GaussPoly.gen()
        double = (t - GaussPoly.const(t0)) * (t - GaussPoly.const(t0))
        scale = gaussian_parts(t0)
        quotients = []
        for piece in pieces:
            quotient, remainder = piece.divrem(double)
            if not remainder.is_zero():  # cannot happen (see congruence_rotation); never round it away
                raise InvariantError("S is not divisible by (t - t0)**2")
            quotients.append(quotient.scale(*scale))
        pieces = tuple(quotients)
    # each exact coefficient rounded once
    out = np.zeros((len(LEG_MONOMIALS), 7 if t0 is None else 5), dtype=complex)
    for m, piece in enumerate(pieces):
        for k, (a, b) in enumerate(piece.coeffs()):
            out[m, k] = complex(float(a), float(b))
    return out
