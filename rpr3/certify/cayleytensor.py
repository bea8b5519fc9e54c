"""The sextic's Cayley form as a linear map of the leg monomials: exact counts without forming ``S``.

``S`` is quadratic in the squared legs, ``S = sum_m u**m S_m``
(:func:`rpr3.algebra.sextic.sextic_pieces`), and each ``S_m`` is its own
conjugate reciprocal at degree six.  So the Cayley form

    P(tau) = 2 (tau + i)**6 S((tau - i) / (tau + i)) = sum_m u**m P_m(tau)

is a real polynomial whose coefficients are a fixed rational ``7 x 10``
matrix (:func:`cayley_tensor`, once per geometry) times the ten leg
monomials.  Its real roots are the circle roots of ``S`` other than
``t = 1``, which is a root exactly when ``deg P < 6`` (the coefficient of
``tau**6`` is ``2 S(1)``).

Each circle root of ``S`` where ``D`` (the determinant of
:mod:`rpr3.algebra.sextic`) does not vanish is exactly one real posture, and a
real posture has ``|t| = 1``; so when ``S`` and ``D`` have no common root *on
the circle*, the number of real postures is the number of distinct circle
roots of ``S``, whatever happens off it.  In ``tau`` that is decided over Q:
``Q_D = (tau + i)**2 D((tau - i) / (tau + i)) = A + i B`` has the roots of
``D``, and ``G = A**2 + B**2`` those and their conjugates; ``P`` being real,
its common roots with ``D`` are among the roots of ``gcd(P, G)``, on the
circle exactly when real.  ``t = 1`` is a common root when both degrees
drop (``deg P < 6``, ``deg G < 4``).  Otherwise the caller takes the general
route.

Examples
--------
>>> from flint import fmpq
>>> from rpr3.core.geometry import PAPER_GEOMETRY
>>> separated_circle_count((fmpq(2), fmpq(7, 2), fmpq(5, 2)), PAPER_GEOMETRY)
2
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from flint import fmpq, fmpq_mat, fmpq_poly

from ..algebra.sextic import LEG_MONOMIALS, exact_sextic_parts, sextic_pieces
from ..core.geometry import Geometry
from ..errors import InvariantError
from .roots import cayley_circle_count, cayley_transform

__all__ = ["CayleyTensor", "cayley_tensor", "cayley_sextic", "separated_cayley_sextic", "separated_circle_count"]

_DEGREE = 6


@dataclass(frozen=True)
class CayleyTensor:
    """The per-geometry constants of :func:`cayley_sextic` and :func:`separated_circle_count`.

    Attributes
    ----------
    matrix : flint.fmpq_mat
        ``7 x len(LEG_MONOMIALS)``: column ``m`` holds the coefficients of
        ``tau**0 .. tau**6`` in ``P_m``.
    spurious : flint.fmpq_poly
        ``G = |Q_D|**2``, whose roots are those of ``D`` in ``tau`` and their
        conjugates.
    """

    matrix: fmpq_mat
    spurious: fmpq_poly


@lru_cache(maxsize=64)
def cayley_tensor(geometry: Geometry) -> CayleyTensor:
    """The Cayley tensor of ``geometry`` (exact).

    Raises
    ------
    InvariantError
        If a ``P_m`` is not real (it cannot be: each ``S_m`` is self-inversive).

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> T = cayley_tensor(PAPER_GEOMETRY)
    >>> T.matrix.nrows(), T.matrix.ncols(), T.spurious.degree()
    (7, 10, 4)
    """
    columns = []
    for piece in sextic_pieces(geometry):
        re, im = cayley_transform(piece, _DEGREE, (fmpq(2), fmpq(0)))
        if not im.is_zero():  # never round it away
            raise InvariantError("a piece of the Cayley form is not real")
        columns.append([re[k] for k in range(_DEGREE + 1)])
    entries = [columns[m][k] for k in range(_DEGREE + 1) for m in range(len(columns))]
    # D does not depend on the legs: take it from any triple.
    D = exact_sextic_parts((fmpq(1), fmpq(1), fmpq(1)), geometry).d
    A, B = cayley_transform(D, 2)
    return CayleyTensor(fmpq_mat(_DEGREE + 1, len(columns), entries), A * A + B * B)


def cayley_sextic(s: tuple[fmpq, fmpq, fmpq], geometry: Geometry) -> fmpq_poly:
    """``P(tau) = 2 (tau + i)**6 S((tau - i)/(tau + i))`` for the legs ``s`` (exact, rational).

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> cayley_sextic((fmpq(2), fmpq(7, 2), fmpq(5, 2)), PAPER_GEOMETRY).degree()
    6
    """
    u = [v * v for v in s]
    monomials = [u[0] ** i * u[1] ** j * u[2] ** k for i, j, k in LEG_MONOMIALS]
    coefficients = cayley_tensor(geometry).matrix * fmpq_mat(len(monomials), 1, monomials)
    return fmpq_poly([coefficients[k, 0] for k in range(_DEGREE + 1)])


def separated_cayley_sextic(s: tuple[fmpq, fmpq, fmpq], geometry: Geometry) -> tuple[fmpq_poly, bool] | None:
    """``(P, coprime)``: :func:`cayley_sextic` when ``S`` and ``D`` share no root on the circle, else ``None``.

    The real roots of ``P``, with their multiplicities, are then the real
    postures other than ``t = 1``, and ``6 - deg P`` the multiplicity of
    ``t = 1``.  ``coprime``: ``S`` and ``D`` share no root at all
    (``gcd(P, G) = 1``), so that ``S`` itself, made monic, is the eliminant of
    the closed form.  ``None`` hands over to the general route: ``S`` and
    ``D`` share a circle root (a congruent design, a non-separating triple),
    ``S`` vanishes identically (a continuum) or ``D`` does.

    Examples
    --------
    >>> from rpr3.core.designs import TRANSLATION_GEOMETRY
    >>> separated_cayley_sextic((fmpq(3), fmpq(4), fmpq(6)), TRANSLATION_GEOMETRY) is None
    True
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> separated_cayley_sextic((fmpq(2), fmpq(7, 2), fmpq(5, 2)), PAPER_GEOMETRY)[1]   # S, D share t = 2, 1/2
    False
    """
    P = cayley_sextic(s, geometry)
    G = cayley_tensor(geometry).spurious
    if P.is_zero() or G.is_zero() or (P.degree() < _DEGREE and G.degree() < 4):
        return None
    common = P.gcd(G)
    if common.degree() > 0 and cayley_circle_count(common, common.degree()) > 0:
        return None
    return P, common.degree() == 0


def separated_circle_count(s: tuple[fmpq, fmpq, fmpq], geometry: Geometry) -> int | None:
    """The exact number of real postures when ``S`` and ``D`` share no root on the circle, else ``None``.

    See :func:`separated_cayley_sextic`.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> separated_circle_count((fmpq(2), fmpq(7, 2), fmpq(5, 2)), PAPER_GEOMETRY)
    2
    """
    separated = separated_cayley_sextic(s, geometry)
    return None if separated is None else cayley_circle_count(separated[0], _DEGREE)
