"""Real postures from the variety: the forward position problem, solved.

A point of ``V(I)`` is a posture of the real manipulator when every ``cis``
has modulus one and every barred coordinate is the conjugate of its partner.
Angles come from ``theta = arg(cis)`` in degrees, in ``(-180, 180]``; the
platform joints from ``O_k = K + s_k cis_k``.
"""
from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, field
from typing import Sequence

import mpmath
import numpy as np
import sympy

from .groebner import Elimination, eliminate
from ..core.geometry import Geometry, PAPER_GEOMETRY, parse_legs
from ..core.ideal import VARIABLES, PositionIdeal, position_ideal
from ..core.numbers import gaussian_to_complex
from .selfinversive import self_inversive_factor

__all__ = [
    "REAL_TOL",
    "SINGULAR_TOL",
    "Posture",
    "Solution",
    "solve",
    "is_real_point",
    "posture_of_point",
    "jacobian",
    "pose_legs",
]

#: Tolerance on ``| |cis| - 1 |`` and ``|cisbar - conj(cis)|`` for a real posture.
REAL_TOL = 1e-9
#: A solution is singular when the Jacobian's smallest singular value is below
#: this fraction of its largest (the legs then lose control of the platform).
SINGULAR_TOL = 1e-8


@dataclass(frozen=True)
class Posture:
    """One real assembly mode of the manipulator.

    Attributes
    ----------
    theta_a, theta_b, theta_c : float
        Leg directions in degrees, ``(-180, 180]``.
    alpha : float
        Platform orientation in degrees.
    platform : tuple of complex
        ``(O_a, O_b, O_c)`` in the base frame.
    point : tuple of complex
        The point of ``V(I)``, in lex variable order.
    singular : bool
        Whether the Jacobian of ``f1..f8`` is singular there (a double root).
    """

    theta_a: float
    theta_b: float
    theta_c: float
    alpha: float
    platform: tuple[complex, complex, complex]
    point: tuple[complex, ...]
    singular: bool = False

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
        }


def is_real_point(point: Sequence[complex], tol: float = REAL_TOL) -> bool:
    """Whether ``point`` (8 coordinates, lex order) is a real posture.

    Examples
    --------
    >>> is_real_point([1j, 1, -1, 1, -1j, 1, -1, 1])
    True
    >>> is_real_point([2, 1, 1, 1, 0.5, 1, 1, 1])
    False
    """
    cis, cisbar = point[:4], point[4:]
    return all(abs(abs(z) - 1) <= tol and abs(w - z.conjugate()) <= tol for z, w in zip(cis, cisbar))


def _degrees(z: complex) -> float:
    angle = math.degrees(cmath.phase(z))
    if abs(angle) < 1e-12:  # a zero angle computed from rounding noise must not print as -0.00
        return 0.0
    return 180.0 if angle == -180.0 else angle


def posture_of_point(point: Sequence[complex], legs: Sequence[sympy.Rational],
                     geometry: Geometry = PAPER_GEOMETRY, singular: bool = False) -> Posture:
    """The :class:`Posture` of a real point of ``V(I)``."""
    cis = [complex(z) / abs(complex(z)) for z in point[:4]]
    base = [gaussian_to_complex(k) for k in geometry.base]
    joints = tuple(k + float(s) * c for k, s, c in zip(base, legs, cis[:3]))
    return Posture(
        theta_a=_degrees(cis[0]), theta_b=_degrees(cis[1]), theta_c=_degrees(cis[2]),
        alpha=_degrees(cis[3]), platform=joints, point=tuple(complex(z) for z in point),
        singular=singular,
    )


def jacobian(ideal: PositionIdeal, point: Sequence[complex | mpmath.mpc]) -> np.ndarray:
    """The 8 x 8 Jacobian matrix of ``f1..f8`` at ``point`` (complex floats)."""
    subs = dict(zip(VARIABLES, point))
    rows = []
    for g in ideal.generators:
        rows.append([complex(g.diff(x).as_expr().evalf(30, subs=subs)) for x in VARIABLES])
    return np.array(rows, dtype=complex)


def _is_singular(ideal: PositionIdeal, point: Sequence[mpmath.mpc]) -> bool:
    sv = np.linalg.svd(jacobian(ideal, point), compute_uv=False)
    return bool(sv[-1] <= SINGULAR_TOL * sv[0])


@dataclass
class Solution:
    """Everything the solver knows about one forward position problem.

    Attributes
    ----------
    ideal : PositionIdeal
    elimination : Elimination
        The reduced basis and the record of the triangular solve.
    status : str
        ``"finite"``, ``"positive-dimensional"`` or ``"inconsistent"``.
    postures : list of Posture
        The real assembly modes, each once.
    """

    ideal: PositionIdeal
    elimination: Elimination
    postures: list[Posture] = field(default_factory=list)

    @property
    def status(self) -> str:
        return self.elimination.status

    @property
    def eliminant(self) -> sympy.Poly | None:
        return self.elimination.eliminant

    @property
    def self_inversive_factor(self) -> sympy.Expr | None:
        """``u`` with ``E* = u E`` for the eliminant ``E``, or ``None``."""
        e = self.eliminant
        return None if e is None else self_inversive_factor(e)

    @property
    def roots(self) -> list[complex]:
        """``V(I_7)``: the distinct roots of the eliminant."""
        return [p[0] for p in self.elimination.step(7).points] if self.elimination.steps else []

    @property
    def variety(self) -> list[tuple[complex, ...]]:
        """``V(I)``: all complex solutions, each once."""
        return self.elimination.variety

    @property
    def singular(self) -> bool:
        """Whether any real posture is singular."""
        return any(p.singular for p in self.postures)

    def describe(self) -> str:
        """One sentence on what kind of answer this is."""
        if self.status == "positive-dimensional":
            return "infinitely many postures: the position ideal is positive-dimensional"
        if self.status == "inconsistent":
            return "no posture: the position equations have no complex solution"
        n = len(self.postures)
        if n == 0:
            return f"no real posture ({len(self.variety)} complex solutions, none real)"
        extra = "; a singular posture (double root) is flagged" if self.singular else ""
        return f"{n} real posture{'s' if n != 1 else ''} of {len(self.variety)} complex solutions{extra}"


def solve(legs: Sequence[object], geometry: Geometry = PAPER_GEOMETRY, method: str = "fast") -> Solution:
    """Solve the forward position problem exactly, then the roots numerically.

    Parameters
    ----------
    legs : three positive rationals ``(s_a, s_b, s_c)`` (see :func:`rpr3.core.geometry.parse_legs`)
    geometry : Geometry, default the paper's
    method : {"fast", "sympy"}
        Route to the reduced basis, see :func:`rpr3.exact.groebner.reduced_basis`.

    Returns
    -------
    Solution

    Examples
    --------
    >>> sol = solve([2, "7/2", "5/2"])
    >>> [f"{p.alpha:.2f}" for p in sol.postures]
    ['19.18', '-19.18']
    """
    legs = parse_legs(legs)
    ideal = position_ideal(legs, geometry)
    elim = eliminate(ideal, method)
    solution = Solution(ideal=ideal, elimination=elim)
    for point in elim.variety_mp:
        z = [complex(v) for v in point]
        if is_real_point(z):
            solution.postures.append(posture_of_point(z, legs, geometry, _is_singular(ideal, point)))
    solution.postures.sort(key=lambda p: p.angles)
    return solution


def pose_legs(geometry: Geometry, position: complex, orientation: complex) -> tuple[float, float, float]:
    """Leg lengths for the platform pose ``O_a = position``, ``cis_alpha = orientation`` (numeric).

    The inverse position problem, used to check that the forward solver
    returns a known pose.

    Examples
    --------
    >>> [round(s, 6) for s in pose_legs(PAPER_GEOMETRY, 2 * cmath.exp(1j * math.radians(60.75)),
    ...                                 cmath.exp(1j * math.radians(19.18)))]
    [2.0, 3.49988, 2.49985]
    """
    c = [gaussian_to_complex(k) for k in geometry.base]
    p = [gaussian_to_complex(k) for k in geometry.platform]
    joints = [position + (pk - p[0]) * orientation for pk in p]
    return tuple(abs(j - k) for j, k in zip(joints, c))  # type: ignore[return-value]
