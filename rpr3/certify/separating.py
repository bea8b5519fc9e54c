"""A separating coordinate and the shape basis over it: the input of the certified solve.

A zero-dimensional position ideal whose reduced lex basis is in shape form
with respect to a last variable ``v`` is ``<x - h_x(v) for x != v, E(v)>``:
every solution is ``(h_x(t))_x`` at one root ``t`` of ``E``, and the local
multiplicity of the solution is the multiplicity of ``t``.  For the paper's
variable ``v = cisbar_alpha`` the closed form of :mod:`rpr3.algebra.shape`
gives this basis without Buchberger.  When ``cisbar_alpha`` does not separate
the solutions (two postures with one orientation) sympy's Buchberger
algorithm is run with another barred variable last (``cisbar_a``,
``cisbar_b``, ``cisbar_c``); the first order whose basis is in shape form is
used.  For every barred ``v = cisbar_k`` the conjugation symmetry ``sigma``
of :mod:`rpr3.certify.counting` acts on ``v`` as inversion in the unit circle
(``cis_k cisbar_k = 1`` on ``V(I)``), so ``E`` is self-inversive and the real
postures are exactly its roots on the circle.

Examples
--------
>>> from fractions import Fraction
>>> from rpr3.core.geometry import PAPER_GEOMETRY
>>> data = separating_shape((Fraction(2), Fraction(7, 2), Fraction(5, 2)), PAPER_GEOMETRY)
>>> data.status, data.variable, data.eliminant.degree(), data.method
('finite', 7, 4, 'closed form')
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from flint import fmpq

from ..algebra.gausspoly import GaussPoly
from ..algebra.sextic import exact_sextic_parts, legs_to_fmpq
from ..algebra.shape import shape_basis_of, split_spurious
from ..core.convert import qq_i_to_fmpq_pair
from ..core.geometry import Geometry
from ..errors import CertificationError, InputError, NotInShapePosition
from .roots import are_coprime_mod_p

__all__ = ["ShapeData", "separating_shape", "circle_eliminant", "BARRED_ORDER"]

#: Indices (in :data:`rpr3.core.variables.VARIABLE_NAMES`) of the last variables tried, in turn.
BARRED_ORDER: tuple[int, ...] = (7, 4, 5, 6)


@dataclass(frozen=True)
class ShapeData:
    """The solutions of one forward problem as ``x = h_x(t)`` over the roots of ``E(t)``.

    Attributes
    ----------
    status : str
        ``"finite"``, ``"positive-dimensional"`` or ``"inconsistent"``.
    variable : int
        Index of the separating variable ``t`` (7 is ``cisbar_alpha``).
    eliminant : GaussPoly or None
        Monic ``E``; ``None`` unless finite.
    coordinates : tuple of GaussPoly
        ``h_x`` for all eight variables in lex order (``t`` itself at ``variable``).
    method : str
        ``"closed form"`` or ``"buchberger"`` (sympy, with the variable order used).
    fallback_reason : str or None
        Why the closed form did not apply, when it did not.
    """

    status: str
    variable: int = 7
    eliminant: GaussPoly | None = None
    coordinates: tuple[GaussPoly, ...] = field(default_factory=tuple)
    method: str = "closed form"
    fallback_reason: str | None = None

    def __repr__(self) -> str:
        degree = None if self.eliminant is None else self.eliminant.degree()
        return f"ShapeData(status={self.status!r}, variable={self.variable}, degree={degree}, method={self.method!r})"


def separating_shape(legs: Sequence[Fraction], geometry: Geometry, method: str = "fast") -> ShapeData:
    """The shape data of the forward problem, from the closed form when it applies.

    Parameters
    ----------
    legs : three positive ``Fraction`` (already parsed)
    geometry : Geometry
    method : {"fast", "sympy"}
        ``"sympy"`` skips the closed form (for cross-checks).

    Raises
    ------
    CertificationError
        If no barred variable separates the solutions (never seen on a
        valid design; a separating linear form would be needed).
    """
    reason = None
    if method == "fast":
        try:
            basis = shape_basis_of(legs, geometry)
        except NotInShapePosition as err:
            reason = str(err)
        else:
            if not basis.is_consistent:
                return ShapeData("inconsistent")
            coords = tuple(basis.coordinates) + (GaussPoly.gen(),)
            return ShapeData("finite", 7, basis.eliminant, coords, "closed form")
    elif method != "sympy":
        raise InputError(f"method must be 'fast' or 'sympy', got {method!r}")
    return _buchberger_shape(legs, geometry, reason)


def _buchberger_shape(legs: Sequence[Fraction], geometry: Geometry, reason: str | None) -> ShapeData:
    from sympy import QQ_I, groebner

    from ..core.ideal import VARIABLES, position_ideal

    exprs = position_ideal(legs, geometry).exprs()
    bases = {}
    for v in BARRED_ORDER:
        order = [x for i, x in enumerate(VARIABLES) if i != v] + [VARIABLES[v]]
        G = groebner(exprs, *order, order="lex", domain=QQ_I)
        if G.exprs == [1]:
            return ShapeData("inconsistent", method="buchberger", fallback_reason=reason)
        if not G.is_zero_dimensional:
            return ShapeData("positive-dimensional", method="buchberger", fallback_reason=reason)
        bases[v] = G
        shape = _shape_form(G.polys, len(order))
        if shape is not None:
            eliminant, h = shape
            coords = [h[order.index(x)] if x != VARIABLES[v] else GaussPoly.gen() for x in VARIABLES]
            return ShapeData("finite", v, eliminant, tuple(coords), f"buchberger ({VARIABLES[v]} last)", reason)
    return _radical_shape(exprs, bases, reason)


def _radical_shape(exprs: list[Any], bases: dict[int, Any], reason: str | None) -> ShapeData:
    """Shape data when no lex basis of ``I`` is in shape form: multiple points.

    Seidenberg's lemma: a zero-dimensional ideal that contains a square-free
    polynomial in each variable is radical.  ``I`` holds the eliminant
    ``p_v(cisbar_k)`` of every barred variable, and ``cis_k cisbar_k = 1``
    turns the reversed square-free part of ``p_v`` into one in ``cis_k``; so
    ``J = I + <sqf(p_v)>`` is the radical of ``I``, with the same points, each
    simple.  Its basis over a separating barred ``v`` is in shape form and
    gives ``h_x``.  The multiplicity of each point in ``I`` is the local
    dimension of ``Q(i)[x]/I`` there, read off the characteristic polynomial
    of multiplication by ``v`` on that algebra (Stickelberger): ``v``
    separates the points, so a root of multiplicity ``m`` is one point of
    multiplicity ``m``.
    """
    from sympy import QQ_I, Poly, groebner

    from ..core.ideal import VARIABLES
    from .quotient import multiplication_matrices

    radical = list(exprs)
    for v, G in bases.items():
        last = Poly(G.exprs[-1], VARIABLES[v], domain=QQ_I)
        radical.append(last.sqf_part().as_expr())
    for v in BARRED_ORDER:
        order = [x for i, x in enumerate(VARIABLES) if i != v] + [VARIABLES[v]]
        J = groebner(radical, *order, order="lex", domain=QQ_I)
        shape = _shape_form(J.polys, len(order))
        if shape is None:
            continue
        _, h = shape
        mats = multiplication_matrices(bases[v])[1]
        chi = mats[-1].charpoly()  # multiplication by the last generator, v
        eliminant = GaussPoly.from_coeffs([qq_i_to_fmpq_pair(c) for c in reversed(chi)])
        coords = [h[order.index(x)] if x != VARIABLES[v] else GaussPoly.gen() for x in VARIABLES]
        return ShapeData(
            "finite", v, eliminant.monic(), tuple(coords), f"buchberger on the radical ({VARIABLES[v]} last)", reason
        )
    raise CertificationError("no barred coordinate separates the solutions of this forward problem")


def _univariate(terms: list[tuple[tuple[int, ...], Any]], last: int) -> GaussPoly:
    """``sum c t**e`` from sympy terms that involve only the last generator."""
    degree = max(m[last] for m, _ in terms)
    zero = fmpq(0)
    coeffs: list[tuple[fmpq, fmpq]] = [(zero, zero)] * (degree + 1)
    for m, c in terms:
        coeffs[m[last]] = qq_i_to_fmpq_pair(c)
    return GaussPoly.from_coeffs(coeffs)


def _shape_form(polys: list[Any], n: int) -> tuple[GaussPoly, dict[int, GaussPoly]] | None:
    """``(E, {i: h_i})`` if the reduced basis is ``x_i - h_i(t)``, ``E(t)``; else ``None``."""
    last = n - 1
    if len(polys) != n:
        return None
    eliminant: GaussPoly | None = None
    h: dict[int, GaussPoly] = {}
    for p in polys:
        terms = [(tuple(m), c) for m, c in p.terms()]
        leading = [(m, c) for m, c in terms if any(m[:last])]
        if not leading:
            eliminant = _univariate(terms, last)
            continue
        if len(leading) != 1 or sum(leading[0][0]) != 1 or leading[0][1] != 1:
            return None
        leading = [leading[0][0]]
        i = leading[0].index(1)
        rest = [(m, c) for m, c in terms if not any(m[:last])]
        h[i] = -_univariate(rest, last) if rest else GaussPoly.const(0)
    if eliminant is None or len(h) != last:
        return None
    return eliminant.monic(), h


def circle_eliminant(legs: Sequence[Fraction], geometry: Geometry, coprime: bool | None = None) -> GaussPoly | None:
    """The eliminant ``E`` in ``cisbar_alpha`` when that variable separates the solutions, else ``None``.

    The closed form without the coordinates: ``S`` with the factor it shares
    with ``D`` split off, certified as in :func:`rpr3.algebra.shape.shape_basis`
    (``None`` when ``D``, ``N_x`` and ``N_y`` share a root of ``S``).  The
    constant ``1`` means no complex solution.  ``coprime``: whether ``S`` and
    ``D`` are already known to share no root (``True``) or to share one
    (``False``; :func:`rpr3.certify.cayleytensor.separated_cayley_sextic`
    decides it from the legs); ``None`` decides it here.

    Examples
    --------
    >>> from rpr3.core.geometry import PAPER_GEOMETRY
    >>> circle_eliminant((Fraction(2), Fraction(7, 2), Fraction(5, 2)), PAPER_GEOMETRY).degree()
    4
    """
    parts = exact_sextic_parts(legs_to_fmpq(legs), geometry)
    S, D = parts.sextic, parts.d
    if coprime or (coprime is None and (are_coprime_mod_p(S, D) or S.gcd(D).degree() == 0)):
        return S.monic()
    E, S2 = split_spurious(S, D)
    if S2.gcd(parts.n_x).gcd(parts.n_y).degree() > 0:
        return None
    return E
