"""Groebner elimination: the reduced lex basis, elimination ideals, triangular solve.

The reduced basis comes from the certified closed form of
:mod:`rpr3.algebra.shape` when the last variable separates the solutions, and
from sympy's Buchberger algorithm otherwise or on request (``method``).

With the lex order ``cis_a > ... > cisbar_alpha`` the reduced Groebner basis
``G`` of ``I`` contains bases ``G_l = G ∩ Q(i)[x_{l+1}, ..., x_8]`` of the
elimination ideals ``I_l`` (Cox, Little and O'Shea, Ch. 3).  ``G_7`` is one
univariate polynomial in ``cisbar_alpha``, the eliminant.  Its roots form
``V(I_7)``; each step ``V(I_l) -> V(I_{l-1})`` solves the elements of
``G_{l-1}`` that involve the new variable at every partial solution.

The extension does not assume shape form (every ``g_i`` linear in its
leading variable): for a zero-dimensional ideal ``G_{l-1}`` holds an element
whose leading monomial is a pure power of the new variable, so its leading
coefficient is a nonzero constant and every partial solution extends; the
candidates it gives are kept only where every other element of ``G_{l-1}``
vanishes too.  Roots are computed with mpmath at :data:`WORKING_DIGITS`
digits from the exact coefficients.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import mpmath
import sympy
from sympy import QQ_I, Poly, groebner

from ..core.convert import qi_to_mpc
from ..core.ideal import VARIABLES, PositionIdeal
from ..core.numbers import qi_from_sympy
from ..errors import InputError, NotInShapePosition, NumericalFailure
from .shape import shape_basis

__all__ = [
    "METHODS",
    "WORKING_DIGITS",
    "NumericalFailure",
    "ExtensionStep",
    "Elimination",
    "reduced_basis",
    "elimination_basis",
    "eliminate",
    "univariate_roots",
]

#: Decimal digits of the numeric root step (the only inexact step).
WORKING_DIGITS = 60
#: Relative residual below which a candidate satisfies a basis element.
_RESIDUAL_TOL = mpmath.mpf(10) ** -25
#: Candidates closer than this (relative) are the same point (a multiple root).
_SAME_POINT_TOL = mpmath.mpf(10) ** -12


#: Routes to the reduced basis, the certified closed form of
#: :mod:`rpr3.algebra.shape` (falling back to sympy when it does not apply), or
#: sympy's Buchberger algorithm throughout.
METHODS: tuple[str, ...] = ("fast", "sympy")


def reduced_basis(ideal: PositionIdeal, method: str = "fast") -> sympy.GroebnerBasis:
    """The reduced lex Groebner basis of ``ideal`` over ``QQ_I``.

    Parameters
    ----------
    ideal : PositionIdeal
    method : {"fast", "sympy"}
        ``"fast"``: the closed-form shape basis of :mod:`rpr3.algebra.shape`,
        which proves itself correct or hands over to sympy; ``"sympy"``:
        ``sympy.groebner(..., order='lex', domain=QQ_I)``.  Both return the
        same object, the reduced basis being unique.

    Examples
    --------
    >>> from rpr3.core.ideal import position_ideal
    >>> G = reduced_basis(position_ideal([2, "7/2", "5/2"]))
    >>> len(G.exprs), G.exprs[-1]
    (8, cisbar_alpha**4 - 213*cisbar_alpha**3/50 + 165857*cisbar_alpha**2/25600 - 213*cisbar_alpha/50 + 1)
    >>> G == reduced_basis(position_ideal([2, "7/2", "5/2"]), method="sympy")
    True
    """
    return _basis_and_route(ideal, method)[0]


def _basis_and_route(ideal: PositionIdeal, method: str) -> tuple[sympy.GroebnerBasis, str, str | None]:
    """The basis, the route that computed it, and why the fast route was left (if it was)."""
    if method not in METHODS:
        raise InputError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    reason = None
    if method == "fast":
        try:
            return shape_basis(ideal).groebner(), "fast", None
        except NotInShapePosition as err:
            reason = str(err)
    return groebner(ideal.exprs(), *VARIABLES, order="lex", domain=QQ_I), "sympy", reason


def elimination_basis(basis: Sequence[Poly] | sympy.GroebnerBasis, level: int) -> list[Poly]:
    """``G_l``: the elements of ``basis`` in the last ``8 - level`` variables only.

    Examples
    --------
    >>> from rpr3.core.ideal import position_ideal
    >>> G = reduced_basis(position_ideal([2, "7/2", "5/2"]))
    >>> [p.as_expr().free_symbols for p in elimination_basis(G, 7)]
    [{cisbar_alpha}]
    """
    if not 0 <= level <= len(VARIABLES):
        raise InputError(f"level must be between 0 and {len(VARIABLES)}")
    polys = basis.polys if isinstance(basis, sympy.GroebnerBasis) else list(basis)
    return [p for p in polys if all(m[:level] == (0,) * level for m in p.monoms())]


def univariate_roots(coeffs: Sequence[mpmath.mpc]) -> list[mpmath.mpc]:
    """All roots, with multiplicity, of the polynomial with ``coeffs`` (highest first)."""
    coeffs = list(coeffs)
    if len(coeffs) < 2:
        return []
    if len(coeffs) == 2:
        return [-coeffs[1] / coeffs[0]]
    try:
        return list(mpmath.polyroots(coeffs, maxsteps=400, extraprec=4 * WORKING_DIGITS))
    except mpmath.libmp.NoConvergence as err:
        raise NumericalFailure(f"root finding did not converge: {err}") from None


def _dedupe(points: list[tuple[mpmath.mpc, ...]]) -> list[tuple[mpmath.mpc, ...]]:
    kept: list[tuple[mpmath.mpc, ...]] = []
    for p in points:
        if not any(max(abs(a - b) / max(1, abs(b)) for a, b in zip(p, q)) <= _SAME_POINT_TOL for q in kept):
            kept.append(p)
    return kept


def _specialise(poly: Poly, level: int, values: tuple[mpmath.mpc, ...]) -> list[mpmath.mpc]:
    """Coefficients (in the variable ``x_level``, highest first) of ``poly`` at ``values``."""
    degree = poly.degree(VARIABLES[level])
    out = [mpmath.mpc(0)] * (degree + 1)
    for monom, coeff in zip(poly.monoms(), poly.coeffs()):
        term = qi_to_mpc(qi_from_sympy(coeff))
        for exp, v in zip(monom[level + 1 :], values):
            if exp:
                term *= v**exp
        out[degree - monom[level]] += term
    return out


def _residual(coeffs: list[mpmath.mpc], x: mpmath.mpc) -> mpmath.mpf:
    value = mpmath.polyval(coeffs, x)
    scale = sum(abs(c) * max(1, abs(x)) ** (len(coeffs) - 1 - k) for k, c in enumerate(coeffs))
    return abs(value) / max(scale, mpmath.mpf(1))


@dataclass
class ExtensionStep:
    """One step ``V(I_{l+1}) -> V(I_l)`` of the triangular solve.

    Attributes
    ----------
    level : int
        ``l``: the step computes ``V(I_l)``.
    variable : sympy.Symbol
        The coordinate this step adds, ``x_{l+1}``.
    basis : list of Poly
        ``G_l``.
    new_elements : list of Poly
        The elements of ``G_l`` that involve ``variable`` (``G_l \\ G_{l+1}``).
    points : list of tuple of complex
        ``V(I_l)``: values of ``(x_{l+1}, ..., x_8)``.
    """

    level: int
    variable: sympy.Symbol
    basis: list[Poly]
    new_elements: list[Poly]
    points: list[tuple[complex, ...]] = field(default_factory=list)


@dataclass
class Elimination:
    """The reduced basis of an ideal and the record of its triangular solve.

    Attributes
    ----------
    ideal : PositionIdeal
    basis : sympy.GroebnerBasis
    status : str
        ``"finite"`` (zero-dimensional), ``"positive-dimensional"``
        (infinitely many complex solutions) or ``"inconsistent"`` (``G = [1]``).
    steps : list of ExtensionStep
        From ``V(I_7)`` down to ``V(I_0) = V(I)``; empty unless finite.
    method : str
        The route that computed ``basis``: ``"fast"`` or ``"sympy"``.
    fallback_reason : str or None
        Why the fast route handed over to sympy, when it was asked for and did.
    """

    ideal: PositionIdeal
    basis: sympy.GroebnerBasis
    status: str
    steps: list[ExtensionStep] = field(default_factory=list)
    _exact_points: list[tuple[mpmath.mpc, ...]] = field(default_factory=list, repr=False)
    method: str = "sympy"
    fallback_reason: str | None = None

    @property
    def eliminant(self) -> Poly | None:
        """The generator of ``I_7``, univariate in ``cisbar_alpha``."""
        if self.status != "finite":
            return None
        (e,) = elimination_basis(self.basis, len(VARIABLES) - 1)
        return Poly(e.as_expr(), VARIABLES[-1], domain=QQ_I)

    @property
    def variety(self) -> list[tuple[complex, ...]]:
        """``V(I)``: every complex solution, each once, in lex variable order."""
        return self.steps[-1].points if self.steps else []

    @property
    def variety_mp(self) -> list[tuple[mpmath.mpc, ...]]:
        """``V(I)`` at :data:`WORKING_DIGITS` digits."""
        return list(self._exact_points)

    def step(self, level: int) -> ExtensionStep:
        """The step that computed ``V(I_level)``."""
        for s in self.steps:
            if s.level == level:
                return s
        raise InputError(level)


def eliminate(ideal: PositionIdeal, method: str = "fast") -> Elimination:
    """Reduced lex basis of ``ideal`` and its triangular solve ``V(I_7) -> ... -> V(I)``.

    ``method`` picks the route to the basis, as in :func:`reduced_basis`.

    Examples
    --------
    >>> from rpr3.core.ideal import position_ideal
    >>> e = eliminate(position_ideal([2, "7/2", "5/2"]))
    >>> e.status, len(e.variety), [s.level for s in e.steps], e.method
    ('finite', 4, [7, 6, 5, 4, 3, 2, 1, 0], 'fast')
    """
    basis, route, reason = _basis_and_route(ideal, method)
    if basis.exprs == [1]:
        return Elimination(ideal, basis, "inconsistent", method=route, fallback_reason=reason)
    if not basis.is_zero_dimensional:
        return Elimination(ideal, basis, "positive-dimensional", method=route, fallback_reason=reason)
    result = Elimination(ideal, basis, "finite", method=route, fallback_reason=reason)
    n = len(VARIABLES)
    with mpmath.workdps(WORKING_DIGITS):
        points: list[tuple[mpmath.mpc, ...]] = [()]
        for level in range(n - 1, -1, -1):
            g_l = elimination_basis(basis, level)
            new = [p for p in g_l if p.degree(VARIABLES[level]) > 0]
            points = _extend(new, level, points)
            result.steps.append(
                ExtensionStep(
                    level=level,
                    variable=VARIABLES[level],
                    basis=g_l,
                    new_elements=new,
                    points=[tuple(complex(v) for v in p) for p in points],
                )
            )
        result._exact_points = points
    return result


def _extend(new: list[Poly], level: int, points: list[tuple[mpmath.mpc, ...]]) -> list[tuple[mpmath.mpc, ...]]:
    x = VARIABLES[level]
    # A zero-dimensional lex basis has an element whose leading monomial is a
    # pure power of x; its leading coefficient is a constant, so its roots
    # contain the new coordinate of every extension.
    monic = [
        p
        for p in new
        if p.LM(order="lex").exponents == (0,) * level + (p.degree(x),) + (0,) * (len(VARIABLES) - level - 1)
    ]
    pivot = min(monic, key=lambda p: p.degree(x))
    extended: list[tuple[mpmath.mpc, ...]] = []
    if level == len(VARIABLES) - 1:
        # The eliminant is exact: its squarefree part has the same roots, each
        # simple, which the numeric root finder resolves to full precision.
        pivot = Poly(pivot.as_expr(), x, domain=QQ_I).sqf_part()
        pivot = Poly(pivot.as_expr(), *VARIABLES, domain=QQ_I)
    for partial in points:
        candidates = univariate_roots(_specialise(pivot, level, partial))
        others = [_specialise(p, level, partial) for p in new if p is not pivot]
        found = [(r,) + partial for r in candidates if all(_residual(c, r) <= _RESIDUAL_TOL for c in others)]
        if not found:
            raise NumericalFailure(f"no extension of a partial solution to {x} passed the residual test")
        extended.extend(_dedupe(found))
    return _dedupe(extended)
