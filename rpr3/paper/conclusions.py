"""The paper's qualitative claims about its examples, checked on the recomputation."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import sympy
from sympy import QQ_I, Poly

from ..algebra.groebner import elimination_basis
from ..algebra.inversion import are_harmonic_conjugates, invert_unit
from ..algebra.selfinversive import classify_roots, is_self_inversive, is_self_reciprocal
from ..algebra.sextic import unimodular_factor
from ..certify.postures import is_real_point, solve
from ..core.decimals import format_complex
from ..core.designs import GENERAL_GEOMETRY, GENERAL_LEGS, SIX_MODE_GEOMETRY, SIX_MODE_LEGS
from ..core.ideal import VARIABLES, leading_variable
from .examples import APPENDIX, EXAMPLES, S_EQ, SECTION, recompute
from .transcription import parse_printed_polynomial

__all__ = ["Conclusion", "check_conclusions", "check_general_claims"]


@dataclass(frozen=True)
class Conclusion:
    """One qualitative claim of the paper and whether the recomputation confirms it."""

    claim: str
    where: str
    confirmed: bool
    evidence: str


def check_conclusions(values: Mapping[str, Any], solutions: Mapping[str, Any] | None = None) -> list[Conclusion]:
    """The paper's claims about its examples, checked on the recomputation.

    Returns
    -------
    list of Conclusion
        The number of real postures, the eliminants (equal to the printed
        ``g8``, ``h8``; self reciprocal), the roots of ``V(I_7)`` (on the
        unit circle, or a real inversive pair that is harmonic with respect
        to -1 and 1), the elimination ideals ``I_7``, ``I_6``, and Fig. 1.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> claims = check_conclusions(values, sols)
    >>> len(claims), all(c.confirmed for c in claims)
    (12, True)
    """
    sols = dict(solutions) if solutions is not None else recompute(values)
    x = VARIABLES[-1]
    out: list[Conclusion] = []
    counts = next((c for c in values.get("claims", []) if c["id"] == "solution_counts"), None)
    for n, ex in enumerate(EXAMPLES, start=1):
        sol = sols[ex]
        letter = "g" if ex == "example1" else "h"
        want = counts[ex] if counts else None
        out.append(
            Conclusion(
                f"Example {n} has {want} real postures",
                "Sec. 1; " + S_EQ[ex],
                len(sol.postures) == want,
                f"rpr3.solve: {sol.describe()}",
            )
        )
        e = sol.eliminant
        printed = Poly(parse_printed_polynomial(values[ex]["basis"][f"{letter}8"]).as_expr(), x, domain=QQ_I)
        out.append(
            Conclusion(
                f"{letter}8 is the eliminant, I_7 = <{letter}8>",
                f"{SECTION[ex]}; {APPENDIX[ex]}",
                e == printed and len(elimination_basis(sol.elimination.basis, 7)) == 1,
                f"the recomputed generator of I_7 has the printed coefficients "
                f"{', '.join(str(c) for c in printed.all_coeffs())}",
            )
        )
        out.append(
            Conclusion(
                f"{letter}8 is self reciprocal (and self inversive)",
                SECTION[ex],
                bool(is_self_reciprocal(e) and is_self_inversive(e)),
                f"its coefficients {', '.join(str(c) for c in e.all_coeffs())} read the same both ways and are real",
            )
        )
        classes = classify_roots(sol.roots)
        if ex == "example1":
            g6 = elimination_basis(sol.elimination.basis, 6)
            leads = sorted(leading_variable(p) for p in g6)
            out.append(
                Conclusion(
                    "I_6 = <g7, g8>",
                    SECTION[ex],
                    leads == ["cisbar_alpha", "cisbar_c"],
                    f"G_6 has {len(g6)} elements, with leading variables {' and '.join(leads)}",
                )
            )
            pairs = classes.inversive_pairs
            harmonic = all(are_harmonic_conjugates(complex(a).real, complex(b).real) for a, b in pairs)
            real = all(abs(complex(z).imag) < 1e-12 for pr in pairs for z in pr)
            out.append(
                Conclusion(
                    "the two real roots of g8 are an inversive pair, harmonic conjugates with respect to -1 and 1",
                    SECTION[ex],
                    len(pairs) == 1 and real and harmonic,
                    "pair "
                    + ", ".join(
                        f"({complex(a).real:.3f}, {complex(b).real:.3f}), product "
                        f"{complex(a).real * complex(b).real:.6f}"
                        for a, b in pairs
                    ),
                )
            )
            out.append(
                Conclusion(
                    "the other two roots of g8 are complex conjugates on the unit circle",
                    SECTION[ex],
                    len(classes.on_circle) == 2
                    and abs(complex(classes.on_circle[0]) - complex(classes.on_circle[1]).conjugate()) < 1e-12,
                    ", ".join(f"|{format_complex(z)}| = {abs(complex(z)):.6f}" for z in classes.on_circle),
                )
            )
            from_real = [p for p in sol.elimination.variety if abs(complex(p[-1]).imag) < 1e-12]
            worst = min(max(abs(abs(complex(z)) - 1) for z in p[:4]) for p in from_real)
            out.append(
                Conclusion(
                    "the real roots of g8 give no real posture (they are discarded)",
                    SECTION[ex],
                    len(from_real) == 2 and not any(is_real_point(p) for p in from_real),
                    f"{len(from_real)} complex solutions over the real roots; in each some |cis| "
                    f"differs from 1 by {worst:.3f} or more",
                )
            )
        else:
            out.append(
                Conclusion(
                    "all four roots of h8 lie on the unit circle, in two conjugate pairs",
                    SECTION[ex],
                    len(classes.on_circle) == 4 and not classes.inversive_pairs,
                    ", ".join(f"|{format_complex(z)}| = {abs(complex(z)):.6f}" for z in classes.on_circle),
                )
            )
    fig = values["figure1"]["points"]
    z, zp = (sympy.Rational(fig[k][0]) for k in ("Z", "Z'"))
    out.append(
        Conclusion(
            "in Fig. 1, Z' is the inverse of Z and the two are harmonic conjugates with respect to "
            "X and Y (Proposition 1)",
            "Sec. 2, Fig. 1",
            invert_unit(z) == zp and bool(are_harmonic_conjugates(z, zp)),
            f"1/conj({z}) = {invert_unit(z)}",
        )
    )
    return out


def check_general_claims() -> list[Conclusion]:
    """The paper's claims about 3-RPR manipulators in general, each tested on one design.

    The paper's conclusion says that the single-variable polynomials are self
    reciprocal, so that their roots lie on the unit circle or on the real
    axis (complex conjugates on the circle, harmonic conjugates on the line).
    Its two examples share a geometry (similar right triangles) for which
    the eliminant is real. On :data:`~rpr3.core.designs.GENERAL_GEOMETRY` the
    eliminant is self-inversive, ``E* = u E`` with ``u != 1``, not self
    reciprocal, and two of its inverse pairs lie off the real axis: the
    claim does not hold in general. The introduction's "up to six
    solutions" is met by :data:`~rpr3.core.designs.SIX_MODE_GEOMETRY`.

    Returns
    -------
    list of Conclusion
        The conclusion's claim (not confirmed), and the six-solution bound
        (confirmed: six real postures).

    Examples
    --------
    >>> [c.confirmed for c in check_general_claims()]
    [False, True]
    """
    sol = solve(GENERAL_LEGS, geometry=GENERAL_GEOMETRY)
    e = sol.eliminant
    u = unimodular_factor(GENERAL_GEOMETRY)
    classes = classify_roots(sol.roots)
    off_axis = [(a, b) for a, b in classes.inversive_pairs if abs(complex(a).imag) > 1e-9]
    holds = bool(is_self_reciprocal(e)) and not off_axis
    pairs = "; ".join(f"{format_complex(a)} and {format_complex(b)}" for a, b in off_axis)
    out = [
        Conclusion(
            "the single-variable polynomials are self reciprocal, with roots on the unit circle or on the real axis",
            "Sec. 4 (Conclusion)",
            holds,
            f"base {', '.join(str(k) for k in GENERAL_GEOMETRY.base)}, platform "
            f"{', '.join(str(k) for k in GENERAL_GEOMETRY.platform)}, legs "
            f"{', '.join(str(s) for s in GENERAL_LEGS)}: the eliminant of degree {e.degree()} has "
            f"non-real coefficients and satisfies E* = u E with u = {u} (self-inversive, not self "
            f"reciprocal); {len(classes.on_circle)} roots on the circle, and the inverse pairs {pairs} "
            f"off the real axis",
        )
    ]
    six = solve(SIX_MODE_LEGS, geometry=SIX_MODE_GEOMETRY)
    out.append(
        Conclusion(
            "a 3-RPR may have up to six solutions",
            "Sec. 1",
            len(six.postures) == 6,
            f"base {', '.join(str(k) for k in SIX_MODE_GEOMETRY.base)}, platform "
            f"{', '.join(str(k) for k in SIX_MODE_GEOMETRY.platform)}, legs "
            f"{', '.join(str(s) for s in SIX_MODE_LEGS)}: {six.describe()}",
        )
    )
    return out
