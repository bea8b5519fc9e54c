"""The ideal of the 3-RPR position equations over the Gaussian rationals.

With ``cis_k`` the unit direction of leg ``k`` and ``cis_alpha`` the
platform's orientation, the two loop closures A -> O_a -> O_b -> B and
A -> O_a -> O_c -> C, their conjugates, and the four unit-circle constraints
give the paper's Proposition 2:

    f1 = s_a cis_a + p_ab cis_alpha - s_b cis_b - d_ab
    f2 = s_a cis_a + p_ac cis_alpha - s_c cis_c - d_ac
    f3 = s_a cisbar_a + conj(p_ab) cisbar_alpha - s_b cisbar_b - conj(d_ab)
    f4 = s_a cisbar_a + conj(p_ac) cisbar_alpha - s_c cisbar_c - conj(d_ac)
    f5..f8 = cis_k cisbar_k - 1

where ``p_ab = b - a`` (the paper's ``l_ab``), ``p_ac = c - a`` (``l_ac
cis_beta``), ``d_ab = B - A`` and ``d_ac = C - A``.  Each barred variable is
an independent unknown; that it is the conjugate of its partner is a property
of the real solutions, not an equation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy
from sympy import QQ_I, Poly, conjugate, expand, symbols

from rpr3.errors import InputError

from .geometry import PAPER_GEOMETRY, Geometry, parse_legs
from .variables import VARIABLE_NAMES

__all__ = ["VARIABLES", "PositionIdeal", "position_ideal", "as_poly", "leading_variable"]

#: The eight unknowns as sympy symbols, in the same order.
VARIABLES: tuple[sympy.Symbol, ...] = symbols(VARIABLE_NAMES)
cis_a, cis_b, cis_c, cis_alpha, cisbar_a, cisbar_b, cisbar_c, cisbar_alpha = VARIABLES


@dataclass(frozen=True)
class PositionIdeal:
    """The generators ``f1..f8`` for one geometry and one triple of legs.

    Attributes
    ----------
    geometry : Geometry
    legs : tuple of sympy.Rational
        ``(s_a, s_b, s_c)``.
    generators : tuple of sympy.Poly
        ``f1..f8`` as polynomials over ``QQ_I`` in :data:`VARIABLES`.
    """

    geometry: Geometry
    legs: tuple[sympy.Rational, sympy.Rational, sympy.Rational]
    generators: tuple[Poly, ...]

    @property
    def variables(self) -> tuple[sympy.Symbol, ...]:
        return VARIABLES

    def exprs(self) -> list[sympy.Expr]:
        """``f1..f8`` as sympy expressions."""
        return [g.as_expr() for g in self.generators]

    def evaluate(self, point: Sequence[complex]) -> list[complex]:
        """Values of ``f1..f8`` at a numeric point of C^8 (in lex order)."""
        return [complex(g.eval(dict(zip(VARIABLES, point))).evalf(30)) for g in self.generators]


def position_ideal(legs: Sequence[object], geometry: Geometry = PAPER_GEOMETRY) -> PositionIdeal:
    """The paper's ``I = <f1, ..., f8>`` for leg lengths ``legs``.

    Parameters
    ----------
    legs : three values read by :func:`rpr3.core.geometry.parse_legs`
    geometry : Geometry, default the paper's

    Examples
    --------
    >>> ideal = position_ideal(["2", "7/2", "5/2"])
    >>> ideal.exprs()[0]
    2*cis_a + 3*cis_alpha - 7*cis_b/2 - 6
    """
    s_a, s_b, s_c = parse_legs(legs)
    g = geometry
    exprs = [
        s_a * cis_a + g.p_ab * cis_alpha - s_b * cis_b - g.d_ab,
        s_a * cis_a + g.p_ac * cis_alpha - s_c * cis_c - g.d_ac,
        s_a * cisbar_a + conjugate(g.p_ab) * cisbar_alpha - s_b * cisbar_b - conjugate(g.d_ab),
        s_a * cisbar_a + conjugate(g.p_ac) * cisbar_alpha - s_c * cisbar_c - conjugate(g.d_ac),
        cis_a * cisbar_a - 1,
        cis_b * cisbar_b - 1,
        cis_c * cisbar_c - 1,
        cis_alpha * cisbar_alpha - 1,
    ]
    gens = tuple(Poly(expand(e), *VARIABLES, domain=QQ_I) for e in exprs)
    return PositionIdeal(geometry=g, legs=(s_a, s_b, s_c), generators=gens)


def as_poly(poly: sympy.Expr | Poly) -> Poly:
    """``poly`` (an expression or a Poly) as a Poly over ``QQ_I`` in the eight :data:`VARIABLES`.

    Examples
    --------
    >>> as_poly(cisbar_alpha**2 + 1).gens == VARIABLES
    True
    """
    expr = poly.as_expr() if isinstance(poly, Poly) else poly
    return Poly(expr, *VARIABLES, domain=QQ_I)


def leading_variable(poly: sympy.Expr | Poly) -> str:
    """Name of the lex-largest variable of ``poly`` (of :data:`~rpr3.core.variables.VARIABLE_NAMES`).

    The elements of a reduced lex basis are told apart by it: ``g1`` leads
    with ``cis_a``, ..., the eliminant ``g8`` with ``cisbar_alpha``.

    Raises
    ------
    ValueError
        For a constant.

    Examples
    --------
    >>> leading_variable(cisbar_c + cisbar_alpha**3), leading_variable(2 * cis_b * cisbar_a - 1)
    ('cisbar_c', 'cis_b')
    """
    lead = as_poly(poly).LM(order="lex").exponents
    for name, e in zip(VARIABLE_NAMES, lead):
        if e:
            return name
    raise InputError("a constant has no leading variable")
