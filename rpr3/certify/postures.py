"""The forward position problem, solved and certified: real postures in degrees.

:func:`solve` takes the shape basis ``x = h_x(t)``, ``E(t)`` of
:mod:`rpr3.certify.separating` (closed form, or Buchberger when
``cisbar_alpha`` does not separate) and certifies everything it reports with
python-flint ball arithmetic (:mod:`rpr3.certify.roots`):

* the distinct roots of ``E`` in disjoint balls, each with its exact
  multiplicity; ``singular`` means multiplicity > 1, an exact property of the
  ideal, unchanged when the design is scaled;
* which roots lie on the unit circle, by proof (the real roots of the
  rational Cayley form): they, and only they, are the real postures, so the
  number of postures is the exact count of
  :func:`rpr3.certify.roots.circle_root_count` by construction;
* the angles and platform joints, as balls from ``h_x(t)``; the precision
  doubles until each printed float is the correctly rounded value of the
  exact one (up to :data:`rpr3.certify.roots.MAX_PREC` bits; past it the
  midpoint is printed, and ``enclosure_radius`` still bounds its error).

Angles are ``theta = arg(cis)`` in degrees in ``(-180, 180]``, platform
joints ``O_k = K + s_k cis_k``.  No fixed precision and no tolerance decide
anything on this path, and it imports neither sympy nor mpmath unless the
closed form does not apply (then sympy's Buchberger runs).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import Any

from flint import acb, arb, ctx

from ..algebra.gausspoly import GaussPoly
from ..core.angles import normalize_degrees
from ..core.convert import fraction_to_fmpq, qi_from_fmpq, qi_to_acb
from ..core.designs import as_geometry
from ..core.geometry import PAPER_GEOMETRY, Geometry, parse_legs
from ..core.numbers import QI
from ..core.variables import VARIABLE_NAMES
from .roots import MAX_PREC, CertifiedRoot, certified_roots, midpoint, round_ball, self_inversive_unit, to_acb_poly
from .separating import ShapeData, separating_shape

__all__ = ["Posture", "Solution", "solve", "is_real_point", "pose_legs"]


@dataclass(frozen=True)
class Posture:
    """One real assembly mode of the manipulator, certified.

    Attributes
    ----------
    theta_a, theta_b, theta_c : float
        Leg directions in degrees, ``(-180, 180]``.
    alpha : float
        Platform orientation in degrees.
    platform : tuple of complex
        ``(O_a, O_b, O_c)`` in the base frame.
    point : tuple of complex
        The point of ``V(I)``, in lex variable order (midpoints).
    singular : bool
        Whether the posture is a multiple solution (the legs lose control there).
    multiplicity : int
        Its exact multiplicity as a solution of ``f1..f8``.
    enclosure_radius : float
        A proven bound on the error of every number reported above (degrees
        for angles, the design's unit of length for joints).
    """

    theta_a: float
    theta_b: float
    theta_c: float
    alpha: float
    platform: tuple[complex, complex, complex]
    point: tuple[complex, ...]
    singular: bool = False
    multiplicity: int = 1
    enclosure_radius: float = 0.0

    @property
    def angles(self) -> tuple[float, float, float, float]:
        """``(theta_a, theta_b, theta_c, alpha)`` in degrees."""
        return (self.theta_a, self.theta_b, self.theta_c, self.alpha)

    def to_dict(self) -> dict[str, object]:
        """The JSON form printed by ``python -m rpr3 solve --json``."""
        return {
            "theta_a": self.theta_a,
            "theta_b": self.theta_b,
            "theta_c": self.theta_c,
            "alpha": self.alpha,
            "platform": [[z.real, z.imag] for z in self.platform],
            "singular": self.singular,
            "multiplicity": self.multiplicity,
            "enclosure_radius": self.enclosure_radius,
        }

    def __repr__(self) -> str:
        flag = ", singular" if self.singular else ""
        a, b, c, alpha = self.angles
        return f"Posture(theta_a={a:.2f}, theta_b={b:.2f}, theta_c={c:.2f}, alpha={alpha:.2f}{flag})"


def is_real_point(point: Sequence[complex], tol: float = 1e-9) -> bool:
    """Whether ``point`` (8 numeric coordinates, lex order) looks like a real posture.

    A numeric screen for data from outside (for instance printed values);
    :func:`solve` never uses it: it decides realness by proof.

    Examples
    --------
    >>> is_real_point([1j, 1, -1, 1, -1j, 1, -1, 1])
    True
    >>> is_real_point([2, 1, 1, 1, 0.5, 1, 1, 1])
    False
    """
    cis, cisbar = point[:4], point[4:]
    return all(abs(abs(z) - 1) <= tol and abs(w - z.conjugate()) <= tol for z, w in zip(cis, cisbar))


@dataclass
class Solution:
    """Everything the solver knows about one forward position problem.

    Attributes
    ----------
    legs : tuple of Fraction
    geometry : Geometry
    shape : ShapeData
        The separating variable, the eliminant and ``h_x``.
    roots_certified : list of CertifiedRoot
        Distinct roots of the eliminant, in disjoint balls.
    postures : list of Posture
        The real assembly modes, each once.
    variety : list of tuple of complex
        ``V(I)``: every complex solution, each once (midpoints of certified balls).
    """

    legs: tuple[Fraction, Fraction, Fraction]
    geometry: Geometry
    shape: ShapeData
    roots_certified: list[CertifiedRoot] = field(default_factory=list)
    postures: list[Posture] = field(default_factory=list)
    variety: list[tuple[complex, ...]] = field(default_factory=list)

    @property
    def status(self) -> str:
        """``"finite"``, ``"positive-dimensional"`` or ``"inconsistent"``."""
        return self.shape.status

    @property
    def certified(self) -> bool:
        """Every number reported is backed by a proof (always, when finite or inconsistent)."""
        return self.status in ("finite", "inconsistent")

    @property
    def variable(self) -> str | None:
        """Name of the variable of the eliminant (``cisbar_alpha`` unless it does not separate)."""
        return VARIABLE_NAMES[self.shape.variable] if self.status == "finite" else None

    @property
    def eliminant_poly(self) -> GaussPoly | None:
        """The monic eliminant ``E`` as a :class:`~rpr3.algebra.gausspoly.GaussPoly`."""
        return self.shape.eliminant

    @property
    def roots(self) -> list[complex]:
        """``V(I_7)``: the distinct roots of the eliminant (midpoints)."""
        return [r.value for r in self.roots_certified]

    @property
    def singular(self) -> bool:
        """Whether any real posture is singular."""
        return any(p.singular for p in self.postures)

    @cached_property
    def self_inversive_factor(self) -> QI | None:
        """``u`` with ``E* = u E`` for the eliminant ``E``, or ``None``."""
        e = self.shape.eliminant
        u = None if e is None else self_inversive_unit(e)
        return None if u is None else qi_from_fmpq(*u)

    @cached_property
    def ideal(self) -> Any:
        """The :class:`~rpr3.core.ideal.PositionIdeal` (built on first use; imports sympy)."""
        from ..core.ideal import position_ideal

        return position_ideal(self.legs, geometry=self.geometry)

    @cached_property
    def elimination(self) -> Any:
        """The paper's route, :func:`rpr3.algebra.groebner.eliminate` (on first use; imports sympy)."""
        from ..algebra.groebner import eliminate

        return eliminate(self.ideal)

    @property
    def eliminant(self) -> Any:
        """The eliminant as a sympy ``Poly`` in its variable (imports sympy)."""
        e = self.shape.eliminant
        if e is None:
            return None
        import sympy

        return sympy.Poly(e.as_expr(sympy.Symbol(self.variable)), sympy.Symbol(self.variable), domain=sympy.QQ_I)

    def describe(self) -> str:
        """One sentence on what kind of answer this is."""
        if self.status == "positive-dimensional":
            return "infinitely many postures: the position ideal is positive-dimensional"
        if self.status == "inconsistent":
            return "no posture: the position equations have no complex solution"
        n = len(self.postures)
        if n == 0:
            return f"no real posture ({len(self.variety)} complex solutions, none real)"
        k = sum(p.singular for p in self.postures)
        extra = f"; {k} singular (multiple solution)" if k else ""
        return f"{n} real posture{'s' if n != 1 else ''} of {len(self.variety)} complex solutions{extra}"

    def to_dict(self) -> dict[str, object]:
        """The JSON form printed by ``python -m rpr3 solve --json`` (schema ``rpr3/schemas/solve.json``).

        Examples
        --------
        >>> d = solve([2, "7/2", "5/2"]).to_dict()
        >>> d["legs"], d["status"], d["singular_count"], [p["singular"] for p in d["postures"]]
        (['2', '7/2', '5/2'], 'finite', 0, [False, False])
        """
        e, u = self.shape.eliminant, self.self_inversive_factor
        return {
            "status": self.status,
            "message": self.describe(),
            "certified": self.certified,
            "legs": [str(s) for s in self.legs],
            "geometry": self.geometry.to_dict(),
            "method": self.shape.method,
            "eliminant": None
            if e is None
            else {
                "variable": self.variable,
                "coefficients": [str(qi_from_fmpq(a, b)) for a, b in reversed(e.coeffs())],
            },
            "self_inversive": u is not None,
            "self_inversive_factor": None if u is None else str(u),
            "roots": [
                {"value": [r.value.real, r.value.imag], "multiplicity": r.multiplicity, "on_unit_circle": r.on_circle}
                for r in self.roots_certified
            ],
            "complex_solutions": len(self.variety),
            "singular_count": sum(p.singular for p in self.postures),
            "postures": [p.to_dict() for p in self.postures],
        }

    def __repr__(self) -> str:
        return f"Solution({self.describe()!r})"


def _degrees(z: acb) -> arb:
    """``arg z`` in degrees as a ball, continuous across the negative real axis."""
    if z.real > 0 or z.imag > 0 or z.imag < 0:
        return z.arg() * 180 / arb.pi()
    # Near the cut: arg(-z) is near 0; the (-180, 180] convention maps it to 180 - ...
    a = (-z).arg() * 180 / arb.pi()
    return a + 180 if a < 0 else a - 180 if a > 0 else 180 + a


def _report(x: arb, final: bool) -> tuple[float, float] | None:
    """``(float, error bound)``: the correctly rounded value, or the midpoint when ``final``."""
    value = round_ball(x)
    if value is None:
        if not final:
            return None
        value = float(x.mid()) + 0.0
    return value, float((x - value).abs_upper())


def _posture(
    values: list[acb], legs: Sequence[Fraction], geometry: Geometry, root: CertifiedRoot, final: bool
) -> Posture | None:
    """The posture at one circle root, or ``None`` if a number does not round yet."""
    reported: list[float] = []
    error = 0.0
    degrees = [_degrees(values[k]) for k in range(4)]
    joints = [qi_to_acb(k) + arb(fraction_to_fmpq(s)) * values[i] for i, (k, s) in enumerate(zip(geometry.base, legs))]
    for x in degrees + [part for j in joints for part in (j.real, j.imag)]:
        r = _report(x, final)
        if r is None:
            return None
        reported.append(r[0])
        error = max(error, r[1])
    theta_a, theta_b, theta_c, alpha = (normalize_degrees(a) for a in reported[:4])
    o_a, o_b, o_c = (complex(reported[4 + 2 * i], reported[5 + 2 * i]) for i in range(3))
    # float() of the exact upper bound may round down by half an ulp: step up once.
    radius = math.nextafter(error, math.inf) if error else 0.0
    point = tuple(midpoint(v) for v in values)
    return Posture(
        theta_a,
        theta_b,
        theta_c,
        alpha,
        platform=(o_a, o_b, o_c),
        point=point,
        singular=root.multiplicity > 1,
        multiplicity=root.multiplicity,
        enclosure_radius=radius,
    )


def solve(legs: Sequence[object], *, geometry: object = PAPER_GEOMETRY, method: str = "fast") -> Solution:
    """Solve the forward position problem exactly, and certify every posture.

    Parameters
    ----------
    legs : three positive rationals ``(s_a, s_b, s_c)``
        Anything :func:`rpr3.core.geometry.parse_legs` reads (strings such as
        ``"7/2"``, ints, floats by their decimal ``repr``, Fractions, numpy
        scalars or a numpy array).
    geometry : Geometry, a name of :data:`rpr3.core.geometry.GEOMETRIES`, or the JSON-file dict
    method : {"fast", "sympy"}
        ``"fast"``: the closed-form basis when it applies; ``"sympy"``:
        Buchberger throughout (a cross-check; slower).

    Returns
    -------
    Solution

    Raises
    ------
    InputError
        For invalid legs or geometry.
    CertificationError
        If a proof could not be completed below the precision cap (never seen).

    Examples
    --------
    >>> sol = solve([2, "7/2", "5/2"])
    >>> [f"{p.alpha:.2f}" for p in sol.postures], sol.certified
    (['19.18', '-19.18'], True)
    >>> [p.multiplicity for p in sol.postures], sol.postures[0].enclosure_radius < 1e-13
    ([1, 1], True)
    """
    legs = parse_legs(legs)
    geometry = as_geometry(geometry)
    shape = separating_shape(legs, geometry, method)
    solution = Solution(legs=legs, geometry=geometry, shape=shape)
    if shape.status != "finite":
        return solution
    assert shape.eliminant is not None
    saved = ctx.prec
    try:
        # 128 bits usually settle every double at once; the loop doubles on demand.
        prec = 128
        while True:
            final = prec >= MAX_PREC
            roots = certified_roots(shape.eliminant, prec=prec)
            ctx.prec = prec
            coords = [to_acb_poly(h) for h in shape.coordinates]
            variety: list[tuple[complex, ...]] = []
            postures: list[Posture | None] = []
            for root in roots:
                values = (
                    [qi_to_acb(h.at(root.exact)) for h in shape.coordinates]
                    if root.exact
                    else [h(root.ball) for h in coords]
                )
                variety.append(tuple(midpoint(v) for v in values))
                if root.on_circle:
                    postures.append(_posture(values, legs, geometry, root, final))
            if all(p is not None for p in postures):
                break
            prec *= 2
    finally:
        ctx.prec = saved
    solution.roots_certified = roots
    solution.variety = variety
    # the loop above only ends when every posture is settled (none is None)
    solution.postures = sorted((p for p in postures if p is not None), key=lambda p: p.angles)
    return solution


def pose_legs(
    position: complex, orientation: complex, *, geometry: object = PAPER_GEOMETRY
) -> tuple[float, float, float]:
    """Leg lengths for the platform pose ``O_a = position``, ``cis_alpha = orientation`` (numeric).

    The inverse position problem, used to check that the forward solver
    returns a known pose.

    Examples
    --------
    >>> import cmath
    >>> [round(s, 6) for s in pose_legs(2 * cmath.exp(1j * math.radians(60.75)),
    ...                                 cmath.exp(1j * math.radians(19.18)))]
    [2.0, 3.49988, 2.49985]
    """
    geometry = as_geometry(geometry)
    c = [complex(k) for k in geometry.base]
    p = [complex(k) for k in geometry.platform]
    joints = [position + (pk - p[0]) * orientation for pk in p]
    return tuple(abs(j - k) for j, k in zip(joints, c))  # type: ignore[return-value]
