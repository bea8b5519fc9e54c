"""The exact number of real assembly modes, and why the eliminant is self-inversive.

**Symmetry.**  Let ``sigma`` swap every variable with the conjugate of its
barred partner, ``(cis_k, cisbar_k) -> (conj(cisbar_k), conj(cis_k))``.  With
real legs, ``f1(sigma p) = conj(f3(p))``, ``f2 <-> f4`` likewise, and each
``f5..f8`` goes to its own conjugate (:func:`conjugation_symmetry`), so
``sigma`` maps ``V(I)`` onto itself, multiplicities included.  On the last
coordinate ``sigma`` is ``t -> conj(cis_alpha) = 1/conj(t)``: the roots of
the eliminant ``E(t)`` are closed under inversion in the unit circle, which
is ``E* = u E`` for a unimodular ``u``.  (As polynomials: applying ``sigma``
to ``E(cisbar_alpha)`` gives ``conj(E)(cis_alpha)`` in ``I``, and
``cis_alpha = 1/t`` modulo ``f8``, so ``E*`` lies in ``I``, has the degree
of ``E`` and is a multiple of it.)  ``u`` is ``1`` only in special
geometries, such as the paper's, where ``E`` is then real as well;
:func:`rpr3.algebra.sextic.unimodular_factor` gives it in closed form.

**Real postures.**  A point of ``V(I)`` is a real posture exactly when
``sigma`` fixes it.  If ``cisbar_alpha`` separates the solutions (the
reduced basis is in shape form) the single point over a root ``t`` on the
unit circle is sent by ``sigma`` to a point over ``1/conj(t) = t``, i.e. to
itself: it is real.  Off-circle roots pair up as ``t, 1/conj(t)`` and give
pairs of non-real points.  So the real assembly modes are the *distinct*
roots of ``E`` on the circle, counted exactly by
:func:`rpr3.certify.circle.count_circle_roots`, and a multiple root is a
singular posture.  When ``cisbar_alpha`` does not separate (two postures
with one orientation), a circle root can carry two real postures or a pair
of non-real ones; :func:`count_real_postures` detects this and counts on the
quotient algebra instead (:mod:`rpr3.certify.quotient`).

**Routes.**  :func:`count_real_postures` takes the eliminant from the closed
form when it certifies ``cisbar_alpha`` as separating
(:func:`rpr3.certify.separating.circle_eliminant`, python-flint, no sympy) and
reads the circle roots from its rational Cayley form, as
:func:`rpr3.certify.postures.solve` does; only where the closed form cannot
decide does sympy's Buchberger run.  :func:`exact_count` is the count alone,
for the batch solver's re-solves.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import TYPE_CHECKING, Any

from flint import fmpq_poly

from ..algebra.gausspoly import GaussPoly
from ..algebra.sextic import legs_to_fmpq
from ..core.angles import normalize_degrees
from ..core.convert import qi_from_fmpq, qq_i_to_fmpq_pair
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry, parse_legs
from ..core.variables import VARIABLE_NAMES
from ..errors import InputError
from .cayleytensor import separated_cayley_sextic, separated_circle_count
from .roots import (
    CircleRoot,
    cayley_circle_count,
    cayley_circle_roots,
    cayley_real_form,
    circle_root_count,
    self_inversive_unit,
)
from .separating import circle_eliminant
from .sturm import real_root_count

if TYPE_CHECKING:  # pragma: no cover
    import sympy
    from sympy import Poly

    from ..core.ideal import PositionIdeal

__all__ = ["conjugation_symmetry", "ModeCount", "count_real_postures", "exact_count", "is_shape_basis"]


def conjugation_symmetry(ideal: PositionIdeal) -> tuple[int, ...]:
    """The permutation ``pi`` with ``sigma(f_j) = f_pi(j)`` (0-based).

    ``sigma(f)`` swaps ``cis_k`` with ``cisbar_k`` and conjugates the
    coefficients, so that ``sigma(f)(p) = conj(f(sigma p))``.

    Raises
    ------
    InputError
        If ``sigma`` does not permute the generators.

    Examples
    --------
    >>> from rpr3.core.ideal import position_ideal
    >>> conjugation_symmetry(position_ideal([2, "7/2", "5/2"]))
    (2, 3, 0, 1, 4, 5, 6, 7)
    """
    import sympy
    from sympy import QQ_I, Poly

    from ..core.ideal import VARIABLES

    n = len(VARIABLES) // 2
    gens = list(ideal.generators)
    perm = []
    for g in gens:
        image = Poly.from_dict(
            {m[n:] + m[:n]: QQ_I.convert(sympy.conjugate(c)) for m, c in g.terms()}, *VARIABLES, domain=QQ_I
        )
        matches = [k for k, h in enumerate(gens) if h == image]
        if not matches:
            raise InputError("the conjugation symmetry does not permute the generators")
        perm.append(matches[0])
    return tuple(perm)


def is_shape_basis(basis: sympy.GroebnerBasis) -> bool:
    """Whether the reduced lex basis is ``x - h_x(t)`` for all but the last variable, and ``E(t)``.

    Examples
    --------
    >>> from rpr3.algebra.groebner import reduced_basis
    >>> from rpr3.core.ideal import position_ideal
    >>> is_shape_basis(reduced_basis(position_ideal([2, "7/2", "5/2"])))
    True
    """
    n = len(VARIABLE_NAMES)
    leads = sorted(p.LM(order="lex").exponents for p in basis.polys)
    expected = sorted([tuple(int(k == i) for k in range(n)) for i in range(n - 1)])
    return len(leads) == n and leads[1:] == expected and sum(leads[0][:-1]) == 0 and leads[0][-1] > 0


def _alpha(argument: float) -> float:
    """``alpha = -arg(cisbar_alpha)`` in ``(-180, 180]``."""
    return normalize_degrees(-argument)


def _circle_roots(P: fmpq_poly, m: int) -> tuple[CircleRoot, ...]:
    """The distinct circle roots of a polynomial from its rational Cayley form ``P``, by ``alpha``."""
    return tuple(sorted(cayley_circle_roots(P, m), key=lambda r: _alpha(r.argument)))


@dataclass(frozen=True)
class ModeCount:
    """The exact count of real assembly modes for one geometry and legs.

    Attributes
    ----------
    status : str
        ``"finite"``, ``"positive-dimensional"`` or ``"inconsistent"``.
    count : int or None
        The number of real postures; ``None`` when there are infinitely many
        complex solutions (or, never seen, no separating form was found).
    method : str
        ``"unit circle"`` (the Cayley form's real roots) or ``"quotient algebra"``.
    separating : bool
        Whether ``cisbar_alpha`` separates the solutions, so that ``count``
        equals ``len(circle_roots)`` and multiplicities mark singular postures.
    circle_roots : tuple of CircleRoot
        Distinct roots of the eliminant (in ``cisbar_alpha``) on the unit circle, by ``alpha``.
    eliminant_poly : GaussPoly or None
        The monic eliminant in ``cisbar_alpha``, ``None`` unless finite.

    ``count`` is decided first; ``separating``, the eliminant and the circle
    roots (isolated exactly) are found on first use, as the count
    itself does not need them.
    """

    status: str
    count: int | None
    method: str
    #: ``(P, m)``: the rational Cayley form whose real roots, and ``t = 1`` with multiplicity ``m``,
    #: are the circle roots; None when there are none to find.
    cayley: tuple[fmpq_poly, int] | None = field(default=None, repr=False, hash=False)
    #: ``(eliminant, separating)``, or a function that finds them (they cost more than the count).
    source: _Details | Callable[[], _Details] = field(default=(None, True), repr=False, compare=False)

    @cached_property
    def _details(self) -> _Details:
        return self.source() if callable(self.source) else self.source

    @property
    def separating(self) -> bool:
        return self._details[1]

    @property
    def eliminant_poly(self) -> GaussPoly | None:
        return self._details[0]

    @cached_property
    def circle_roots(self) -> tuple[CircleRoot, ...]:
        return () if self.cayley is None else _circle_roots(*self.cayley)

    @property
    def eliminant(self) -> Poly | None:
        """The monic eliminant as a sympy ``Poly`` in ``cisbar_alpha`` over ``QQ_I`` (imports sympy)."""
        if self.eliminant_poly is None:
            return None
        import sympy

        t = sympy.Symbol(VARIABLE_NAMES[-1])
        return sympy.Poly(self.eliminant_poly.as_expr(t), t, domain=sympy.QQ_I)

    @property
    def self_inversive_factor(self) -> sympy.Expr | None:
        """``u`` with ``E* = u E``, as a sympy number (imports sympy); ``None`` unless finite."""
        u = None if self.eliminant_poly is None else self_inversive_unit(self.eliminant_poly)
        if u is None:
            return None
        from ..core.numbers import qi_to_sympy

        return qi_to_sympy(qi_from_fmpq(*u))

    @property
    def alphas(self) -> list[float]:
        """The platform orientations of the circle roots in degrees, ``alpha = -arg(cisbar_alpha)``."""
        return [_alpha(r.argument) for r in self.circle_roots]

    @property
    def multiplicities(self) -> list[int]:
        return [r.multiplicity for r in self.circle_roots]

    @property
    def singular(self) -> int | None:
        """How many real postures are singular (double roots), when ``separating``."""
        return sum(m > 1 for m in self.multiplicities) if self.separating else None

    def describe(self) -> str:
        """One sentence: the count and what it rests on."""
        if self.status == "positive-dimensional":
            return "infinitely many complex solutions: the position ideal is positive-dimensional"
        if self.status == "inconsistent":
            return "0 real assembly modes: the position equations have no complex solution"
        k = len(self.circle_roots)
        if self.separating:
            extra = f"; {self.singular} of them singular (multiple root)" if self.singular else ""
            return (
                f"{self.count} real assembly mode{'s' if self.count != 1 else ''}: the distinct roots of the "
                f"eliminant on the unit circle, cisbar_alpha separating the solutions{extra}"
            )
        if self.count is None:
            return (
                f"cisbar_alpha does not separate the solutions and no separating real form was found; "
                f"the eliminant has {k} distinct roots on the unit circle"
            )
        return (
            f"{self.count} real assembly mode{'s' if self.count != 1 else ''}, counted on the quotient algebra: "
            f"cisbar_alpha does not separate the solutions, so the {k} distinct roots of the eliminant "
            f"on the unit circle {'happen to match' if k == self.count else 'do not count them'}"
        )

    def to_dict(self) -> dict[str, object]:
        """The JSON form printed by ``python -m rpr3 count --json`` (schema ``rpr3/schemas/count.json``).

        ``singular`` is a bool per circle root and ``singular_count`` their
        number, as in ``solve``; both are ``None`` when ``cisbar_alpha`` does
        not separate the solutions (a multiple root may then be two postures).

        Examples
        --------
        >>> from rpr3.core.designs import SINGULAR_GEOMETRY
        >>> d = count_real_postures([4, 7, 6], geometry=SINGULAR_GEOMETRY).to_dict()
        >>> d["count"], d["singular_count"], [r["singular"] for r in d["circle_roots"]]
        (3, 1, [False, True, False])
        """
        e = self.eliminant_poly
        u = None if e is None else self_inversive_unit(e)
        return {
            "status": self.status,
            "count": self.count,
            "message": self.describe(),
            "method": self.method,
            "separating": self.separating,
            "circle_roots": [
                {
                    "alpha": a,
                    "multiplicity": r.multiplicity,
                    "singular": r.multiplicity > 1 if self.separating else None,
                }
                for a, r in zip(self.alphas, self.circle_roots)
            ],
            "singular_count": self.singular,
            "circle_roots_equal_postures": self.count == len(self.circle_roots),
            "eliminant": None
            if e is None
            else {
                "variable": VARIABLE_NAMES[-1],
                "coefficients": [str(qi_from_fmpq(*c)) for c in reversed(e.coeffs())],
            },
            "self_inversive": u is not None,
            "self_inversive_factor": None if u is None else str(qi_from_fmpq(*u)),
        }

    def __repr__(self) -> str:
        return f"ModeCount(status={self.status!r}, count={self.count}, method={self.method!r})"


def count_real_postures(legs: Sequence[object], *, geometry: object = PAPER_GEOMETRY) -> ModeCount:
    """The exact number of real assembly modes, with no floating point.

    The route of :func:`rpr3.certify.postures.solve`: the eliminant from the
    closed form where it certifies ``cisbar_alpha`` as separating, its
    circle roots from the rational Cayley form; sympy's Buchberger only
    where the closed form cannot decide (see the module's docstring).

    Parameters
    ----------
    legs : three positive rationals ``(s_a, s_b, s_c)``
    geometry : Geometry, default the paper's

    Examples
    --------
    >>> c = count_real_postures([2, "7/2", "5/2"])
    >>> c.count, c.separating, c.multiplicities, c.self_inversive_factor
    (2, True, [1, 1], 1)
    >>> from rpr3.core.geometry import Geometry
    >>> singular = Geometry(-3, "-3-4*I", "-4*I", 1, "6/5+8/5*I", "2*I")
    >>> c = count_real_postures([4, 7, 6], geometry=singular)
    >>> c.count, c.multiplicities, c.singular
    (3, [1, 2, 1], 1)
    """
    geometry = as_geometry(geometry)
    parsed = parse_legs(legs)
    s = legs_to_fmpq(parsed)
    separated = separated_cayley_sextic(s, geometry)
    if separated is not None:
        # S and D share no circle root: the Cayley form of S straight from the legs has the real
        # postures as its real roots (S and the eliminant differ only off the circle).  When they
        # share no root at all, S itself, made monic, is the closed form's eliminant.
        P, coprime = separated
        return ModeCount(
            "finite",
            cayley_circle_count(P, 6),
            "unit circle",
            (P, 6 - P.degree()),
            lambda: _eliminant_and_separation(parsed, geometry, coprime),
        )
    eliminant = circle_eliminant(parsed, geometry)
    if eliminant is None:
        return _count_by_buchberger(parsed, geometry)
    if eliminant.degree() == 0:
        return ModeCount("inconsistent", 0, "unit circle")
    P, m = cayley_real_form(eliminant)
    return ModeCount("finite", real_root_count(P) + (m > 0), "unit circle", (P, m), (eliminant, True))


_Details = tuple["GaussPoly | None", bool]


def _eliminant_and_separation(
    legs: tuple[Fraction, Fraction, Fraction], geometry: Geometry, coprime: bool
) -> tuple[GaussPoly | None, bool]:
    """The eliminant, and whether ``cisbar_alpha`` separates: from the closed form, or from sympy's basis."""
    eliminant = circle_eliminant(legs, geometry, coprime)
    if eliminant is not None:
        return eliminant, True
    basis, eliminant = _buchberger(legs, geometry)
    return eliminant, is_shape_basis(basis)


def _buchberger(legs: tuple[Fraction, Fraction, Fraction], geometry: Geometry) -> tuple[Any, GaussPoly | None]:
    """sympy's reduced lex basis, and its monic eliminant in ``cisbar_alpha`` (None unless finite)."""
    from sympy import QQ_I, Poly

    from ..algebra.groebner import elimination_basis, reduced_basis
    from ..core.ideal import VARIABLES, position_ideal

    basis = reduced_basis(position_ideal(legs, geometry=geometry), method="sympy")
    if basis.exprs == [1] or not basis.is_zero_dimensional:
        return basis, None
    (last,) = elimination_basis(basis, len(VARIABLES) - 1)
    coefficients = Poly(last.as_expr(), VARIABLES[-1], domain=QQ_I).all_coeffs()
    return basis, GaussPoly.from_coeffs([qq_i_to_fmpq_pair(c) for c in reversed(coefficients)]).monic()


def _count_by_buchberger(legs: tuple[Fraction, Fraction, Fraction], geometry: Geometry) -> ModeCount:
    """:func:`count_real_postures` where the closed form does not decide: sympy's reduced basis."""
    from .quotient import real_point_count

    basis, eliminant = _buchberger(legs, geometry)
    if basis.exprs == [1]:
        return ModeCount("inconsistent", 0, "unit circle")
    if eliminant is None:
        return ModeCount("positive-dimensional", None, "none", source=(None, False))
    P, m = cayley_real_form(eliminant)
    if is_shape_basis(basis):
        return ModeCount("finite", real_root_count(P) + (m > 0), "unit circle", (P, m), (eliminant, True))
    return ModeCount("finite", real_point_count(basis), "quotient algebra", (P, m), (eliminant, False))


def exact_count(legs: Sequence[object], *, geometry: object = PAPER_GEOMETRY) -> int | None:
    """The exact number of real postures, ``None`` for infinitely many (see :func:`count_real_postures`).

    The fast route, for the batch solver's re-solves, on python-flint with
    no sympy: the Cayley form of the sextic straight from the legs
    (:func:`rpr3.certify.cayleytensor.separated_circle_count`); where ``S`` and
    ``D`` share a root on the circle, the closed-form eliminant; only when
    ``cisbar_alpha`` does not separate the solutions does it hand over to
    :func:`count_real_postures`.

    Examples
    --------
    >>> exact_count([2, "7/2", "5/2"])
    2
    """
    geometry = as_geometry(geometry)
    parsed = parse_legs(legs)
    count = separated_circle_count(legs_to_fmpq(parsed), geometry)
    if count is not None:
        return count
    eliminant = circle_eliminant(parsed, geometry)
    if eliminant is None:
        return count_real_postures(parsed, geometry=geometry).count
    return circle_root_count(eliminant) if eliminant.degree() > 0 else 0
