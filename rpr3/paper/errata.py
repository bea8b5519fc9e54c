"""The paper, checked: every printed number against the recomputation, and its errata.

The printed values are read by :mod:`rpr3.paper.transcription` from their transcription
(``book/data/paper-values.json``).

:func:`check_paper` solves the paper's two examples with
:func:`rpr3.exact.postures.solve` (it never solves anything itself) and compares
every printed number with the recomputed value: the Groebner basis
coefficients of Appendices A and B and their in-text copies, ``V(I_7)``,
``V(I_6)``, ``V(I)``, the sets ``S``, the subfigure captions, the points of
Fig. 1, the markers of Fig. 2, the TikZ coordinates of Figs. 3 and 4, the
input data and the counts stated in words.  Each comparison is a
:class:`Check`; a disagreement carries an :class:`Erratum`, classified by the
rules below (the first rule that applies wins).

Exact coefficients (fractions, per real and imaginary part):

- ``"sign slip"``: the printed part is minus the recomputed one;
- ``"swapped pair"``: the printed real and imaginary parts are the recomputed
  imaginary and real parts;
- ``"typo"``: the numerator or the denominator differs from the recomputed
  one in one digit (a changed digit, or two neighbours exchanged).

Decimals, printed at the paper's precision
(:data:`rpr3.display.formatting.COMPLEX_DIGITS` decimals for a part of a complex
number, :data:`rpr3.display.formatting.DEGREE_DIGITS` for an angle in degrees).  A
value agrees when it equals, as a number, the recomputed value rounded to
that precision by :func:`rpr3.display.formatting.round_decimal` (so ``0.63`` for
``0.630`` and ``0.01-i`` for ``0.010-1.000i`` agree: trailing zeros dropped
are not errata).  Otherwise:

- ``"missing symbol"``: the text does not read as a number of its kind (a
  complex number without its ``i``, a caption ``alpha-107.36`` without its
  ``=``) but does, and agrees, once the symbol is put back;
- ``"sign slip"``: a part equals the rounded recomputed part with its sign
  flipped;
- ``"rounding slip"``: a part is one unit off in the last printed digit, or
  is the truncation of the recomputed value instead of its rounding;
- ``"typo"``: a part differs from the rounded recomputed part in one digit;
- ``"swapped pair"``: a printed pair agrees with a recomputed pair in the
  reverse order (``V(I_6)``).

Drawings (TikZ).  Each leg is drawn at one direction, the value most of its
strokes along the leg use; that direction, and each platform edge angle, is
compared with the recomputed angle rounded to
:data:`~rpr3.display.formatting.DEGREE_DIGITS` decimals (a ``"rounding slip"`` if it
is one, as a decimal).  Otherwise:

- ``"drawing slip"``: a stroke that does not run along its leg's drawn
  direction (plus its offset of 0 or +-90 degrees) exactly; a leg direction
  or edge angle wrong by more than a rounding slip; a drawn length that is
  not the leg or edge length; a platform vertex farther from the recomputed
  joint than rounding the angles to :data:`~rpr3.display.formatting.DEGREE_DIGITS`
  decimals explains (see :func:`vertex_tolerance`); a point of Fig. 1 or a
  marker of Fig. 2 that is not where the mathematics puts it.

Anything else is ``"unexplained"`` (none is expected; the book asserts so).
Printed points are paired with the recomputed ones they stand for by
:func:`match_printed`, whatever order either lists them in.
:func:`write_errata` stores the errata, byte-stable, as JSON; and
:func:`check_conclusions` checks the paper's qualitative claims.
"""
from __future__ import annotations

import cmath
import json
import math
import re
from collections.abc import Callable
from dataclasses import asdict, dataclass
from decimal import ROUND_DOWN, Decimal
from fractions import Fraction
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import mpmath
import sympy
from sympy import I, Poly, QQ_I

from ..exact.groebner import elimination_basis
from ..display.formatting import COMPLEX_DIGITS, DEGREE_DIGITS, format_complex, format_degrees, format_fixed, round_decimal, to_decimal
from ..core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY, Geometry
from ..core.ideal import VARIABLES, VARIABLE_NAMES, leading_variable
from ..exact.inversion import are_harmonic_conjugates, invert_unit
from ..core.numbers import gaussian, gaussian_to_complex
from ..errors import InputError
from .transcription import max_residual, parse_printed_complex, parse_printed_polynomial, split_printed_complex
from ..exact.selfinversive import classify_roots, is_self_inversive, is_self_reciprocal
from ..exact.postures import is_real_point, solve

__all__ = [
    "ERRATUM_KINDS",
    "CATEGORIES",
    "Erratum",
    "Check",
    "PaperCheck",
    "Conclusion",
    "classify_decimal",
    "classify_complex",
    "classify_pair",
    "classify_fraction",
    "classify_coefficient",
    "classify_drawn_angle",
    "match_printed",
    "posture_distance",
    "vertex_tolerance",
    "drawn_platform",
    "check_paper",
    "find_errata",
    "write_errata",
    "load_errata",
    "errata_to_json",
    "check_conclusions",
]

# --------------------------------------------------------------------------
# Kinds and records
# --------------------------------------------------------------------------

#: The kinds of erratum, in the order the book tabulates them.  ``"missing
#: symbol"`` is a number whose text lost a symbol (an ``i``, an ``=``);
#: ``"unexplained"`` is a disagreement that fits no rule (none is expected).
ERRATUM_KINDS = ("typo", "sign slip", "swapped pair", "rounding slip", "drawing slip",
                 "missing symbol", "unexplained")
#: The categories of printed values, in the order :func:`check_paper` checks them.
CATEGORIES = (
    "input data",
    "counts stated in words",
    "basis coefficients",
    "V(I_7)",
    "V(I_6)",
    "V(I)",
    "S",
    "subfigure captions",
    "Fig. 1 points",
    "Fig. 2 markers",
    "TikZ leg directions",
    "TikZ leg strokes",
    "TikZ leg lengths and joints",
    "TikZ platform polygons",
    "TikZ platform edges",
)
#: Severity used when the parts of one value disagree in different ways.
_SEVERITY = {k: n for n, k in enumerate(("rounding slip", "missing symbol", "sign slip", "swapped pair",
                                         "typo", "drawing slip", "unexplained"))}


@dataclass(frozen=True)
class Erratum:
    """One printed value that disagrees with the recomputation.

    Attributes
    ----------
    where : str
        Where the paper prints it (section, equation or figure, entry).
    printed : str
        The value as the paper prints it.
    recomputed : str
        The recomputed value at the paper's precision (exact for coefficients).
    kind : str
        One of :data:`ERRATUM_KINDS`.
    evidence : str
        A short sentence, built from numbers, that supports the verdict.
    category : str
        One of :data:`CATEGORIES`.
    """

    where: str
    printed: str
    recomputed: str
    kind: str
    evidence: str
    category: str = ""

    def to_dict(self) -> dict[str, str]:
        """The JSON form written by :func:`write_errata`."""
        return asdict(self)


@dataclass(frozen=True)
class Check:
    """One printed value compared with its recomputation (``kind`` is None when they agree)."""

    category: str
    where: str
    printed: str
    recomputed: str
    kind: str | None = None
    evidence: str = ""

    @property
    def agrees(self) -> bool:
        return self.kind is None

    def erratum(self) -> Erratum | None:
        if self.kind is None:
            return None
        return Erratum(self.where, self.printed, self.recomputed, self.kind, self.evidence, self.category)


@dataclass
class PaperCheck:
    """Every comparison :func:`check_paper` made, and the solutions it used.

    Attributes
    ----------
    checks : list of Check
        In the order of :data:`CATEGORIES`, then of the paper.
    solutions : dict
        ``{"example1": Solution, "example2": Solution}`` from :func:`rpr3.exact.postures.solve`.
    """

    checks: list[Check]
    solutions: dict[str, Any]

    @property
    def errata(self) -> list[Erratum]:
        return [c.erratum() for c in self.checks if c.kind is not None]

    def counts(self) -> list[tuple[str, int, int]]:
        """``(category, values checked, values that agree)`` for each category."""
        out = []
        for cat in CATEGORIES:
            mine = [c for c in self.checks if c.category == cat]
            out.append((cat, len(mine), sum(c.agrees for c in mine)))
        return out

    def kinds(self) -> dict[str, int]:
        """Number of errata of each kind, every kind of :data:`ERRATUM_KINDS` listed."""
        return {k: sum(e.kind == k for e in self.errata) for k in ERRATUM_KINDS}


# --------------------------------------------------------------------------
# Classification rules
# --------------------------------------------------------------------------

def _one_digit_apart(a: str, b: str) -> bool:
    """Same length, and one digit changed or two neighbouring digits exchanged."""
    if len(a) != len(b) or a == b:
        return False
    diff = [k for k, (x, y) in enumerate(zip(a, b)) if x != y]
    if len(diff) == 1:
        return True
    return len(diff) == 2 and diff[1] == diff[0] + 1 and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]]


def classify_decimal(printed: str, true: Any, digits: int) -> str | None:
    """The kind of slip of one printed decimal, or None if it agrees.

    ``true`` is the recomputed value (any real number type), ``digits`` the
    paper's precision for it.

    Examples
    --------
    >>> classify_decimal("95.33", 95.33193, 2) is None
    True
    >>> classify_decimal("0.63", 0.63021, 3) is None    # a dropped trailing zero
    True
    >>> classify_decimal("95.32", 95.33193, 2), classify_decimal("-63.16", -63.16513, 2)
    ('rounding slip', 'rounding slip')
    >>> classify_decimal("-0.086", 0.0857, 3), classify_decimal("-0.830", -0.63021, 3)
    ('sign slip', 'typo')
    """
    p = to_decimal(printed)
    r = round_decimal(true, digits)
    if p == r:
        return None
    if p == -r:
        return "sign slip"
    if p == round_decimal(true, digits, ROUND_DOWN) or abs(p - r) == Decimal(1).scaleb(-digits):
        return "rounding slip"
    if (p < 0) == (r < 0) and _one_digit_apart(format_fixed(abs(p), digits), format_fixed(abs(r))):
        return "typo"
    return "unexplained"


def _worst(kinds: Iterable[str | None]) -> str | None:
    found = [k for k in kinds if k is not None]
    return max(found, key=_SEVERITY.__getitem__) if found else None


def classify_complex(printed: str, true: Any, digits: int = COMPLEX_DIGITS) -> str | None:
    """The kind of slip of one printed complex number, or None if it agrees.

    Each part is classified by :func:`classify_decimal`; a text that is not a
    complex number in the paper's form but agrees once an ``i`` is appended
    is a ``"missing symbol"``.

    Examples
    --------
    >>> classify_complex("-0.776+0.63i", complex(-0.7765, 0.63021)) is None
    True
    >>> classify_complex("-0.996-0.086i", complex(-0.99632, 0.08573))
    'sign slip'
    >>> classify_complex("-0.298-0.954", complex(-0.29846, -0.95442))
    'missing symbol'
    >>> classify_complex("0.954+0.301i", complex(0.95346, 0.30153))
    'rounding slip'
    """
    z = mpmath.mpc(true)
    try:
        real, imag = split_printed_complex(printed)
    except ValueError:
        try:
            real, imag = split_printed_complex(printed + "i")
        except ValueError:
            return "unexplained"
        fixed = [classify_decimal(real, z.real, digits), classify_decimal(imag, z.imag, digits)]
        return "missing symbol" if fixed == [None, None] else "unexplained"
    return _worst([classify_decimal(real, z.real, digits), classify_decimal(imag, z.imag, digits)])


def classify_pair(printed: Sequence[str], true: Sequence[Any], digits: int = COMPLEX_DIGITS) -> str | None:
    """A printed pair of complex numbers against a recomputed pair.

    ``"swapped pair"`` when the pair agrees only in the reverse order;
    otherwise the worst kind of its two entries (None if both agree).

    Examples
    --------
    >>> classify_pair(["0.944+0.329i", "0.451+0.892i"], [0.45142 + 0.89232j, 0.94447 + 0.3286j])
    'swapped pair'
    >>> classify_pair(["0.451+0.892i", "0.944+0.329i"], [0.45142 + 0.89232j, 0.94447 + 0.3286j]) is None
    True
    """
    kinds = [classify_complex(p, t, digits) for p, t in zip(printed, true)]
    if all(k is None for k in kinds):
        return None
    if all(classify_complex(p, t, digits) is None for p, t in zip(printed, reversed(list(true)))):
        return "swapped pair"
    return _worst(kinds)


def _fraction(x: Any) -> Fraction:
    z = gaussian(x)
    if not z.is_real:
        raise InputError(f"not a real fraction: {z}")
    return z.re


def classify_fraction(printed: Any, recomputed: Any) -> str | None:
    """The kind of slip of one printed exact fraction, or None if it is right.

    Examples
    --------
    >>> classify_fraction("13606769/6454400", "13600769/6454400")
    'typo'
    >>> classify_fraction("-254163/8063", "-254163/8068"), classify_fraction("3/7", "-3/7")
    ('typo', 'sign slip')
    >>> classify_fraction("1/2", "2/4") is None
    True
    """
    p, q = _fraction(printed), _fraction(recomputed)
    if p == q:
        return None
    if p == -q:
        return "sign slip"
    if (p < 0) == (q < 0):
        same_num, same_den = abs(p.numerator) == abs(q.numerator), p.denominator == q.denominator
        if same_den and _one_digit_apart(str(abs(p.numerator)), str(abs(q.numerator))):
            return "typo"
        if same_num and _one_digit_apart(str(p.denominator), str(q.denominator)):
            return "typo"
    return "unexplained"


def classify_coefficient(printed: Any, recomputed: Any) -> tuple[str | None, str]:
    """A printed coefficient in Q(i) against the recomputed one.

    Returns ``(kind, part)`` with ``part`` one of ``"real part"``,
    ``"imaginary part"``, ``"both parts"`` (``""`` when they agree).  Real
    and imaginary parts exchanged is a ``"swapped pair"``; otherwise each part
    is classified by :func:`classify_fraction`.

    Examples
    --------
    >>> classify_coefficient(gaussian("1/3 + 2/5*I"), gaussian("2/5 + 1/3*I"))
    ('swapped pair', 'both parts')
    >>> classify_coefficient(gaussian("1/3 - 2/5*I"), gaussian("1/3 + 2/5*I"))
    ('sign slip', 'imaginary part')
    """
    (pr, pi), (qr, qi) = ((z.re, z.im) for z in (gaussian(printed), gaussian(recomputed)))
    parts = [(pr, qr, "real part"), (pi, qi, "imaginary part")]
    wrong = [(classify_fraction(p, q), name) for p, q, name in parts if p != q]
    if not wrong:
        return None, ""
    if len(wrong) == 2 and pr == qi and pi == qr:
        return "swapped pair", "both parts"
    if len(wrong) == 1:
        return wrong[0]
    return _worst(k for k, _ in wrong), "both parts"


def _angle_gap(a: Any, b: Any) -> float:
    """``a - b`` in degrees, reduced to ``(-180, 180]``."""
    d = math.fmod(float(a) - float(b), 360.0)
    if d <= -180:
        d += 360
    elif d > 180:
        d -= 360
    return d


def classify_drawn_angle(drawn: str, true: Any, digits: int = DEGREE_DIGITS) -> str | None:
    """A TikZ angle against the recomputed angle (both in degrees, equal modulo 360).

    It agrees when the difference is what rounding to ``digits`` decimals
    explains (at most half a unit of the last digit).

    Examples
    --------
    >>> classify_drawn_angle("-187.75", -97.74923 - 90) is None
    True
    >>> classify_drawn_angle("-30.75", 60.74783 - 90)
    'drawing slip'
    """
    if abs(_angle_gap(drawn, true)) <= 0.5 * 10.0**-digits + 1e-9:
        return None
    return "drawing slip"


def vertex_tolerance(legs: Sequence[Any], geometry: Geometry = PAPER_GEOMETRY,
                     digits: int = DEGREE_DIGITS) -> tuple[float, float, float]:
    """How far a drawn platform joint may be from the recomputed one.

    The paper draws ``O_a = s_a cis(theta_a)``, ``O_k = O_a + (k - a)
    cis(alpha)`` from angles rounded to ``digits`` decimals, i.e. wrong by at
    most ``e = 0.5 * 10**-digits`` degrees each.  A rotation by ``e`` moves a
    point at distance ``l`` by at most ``l * e * pi / 180``, so the drawn joint
    ``O_k`` is within ``(s_a + |k - a|) * e * pi / 180`` of the true one; the
    bound adds ``1e-6`` for the 8 significant digits the paper prints.

    Examples
    --------
    >>> [f"{t:.2e}" for t in vertex_tolerance([2, "7/2", "5/2"])]
    ['1.76e-04', '4.37e-04', '5.25e-04']
    """
    e = 0.5 * 10.0**-digits * math.pi / 180
    s_a = float(sympy.Rational(gaussian(legs[0])))
    offsets = [abs(gaussian_to_complex(p - geometry.a)) for p in geometry.platform]
    return tuple((s_a + d) * e + 1e-6 for d in offsets)  # type: ignore[return-value]


def drawn_platform(theta_a: Any, alpha: Any, legs: Sequence[Any],
                   geometry: Geometry = PAPER_GEOMETRY) -> tuple[complex, complex, complex]:
    """The platform joints as the paper's TikZ places them, from two angles in degrees.

    ``O_a = A + s_a cis(theta_a)`` and ``O_k = O_a + (k - a) cis(alpha)``:
    the construction that reproduces the printed polygons of Figs. 3 and 4
    from the printed, rounded, angles.

    Examples
    --------
    >>> [f"{z.real:.7f},{z.imag:.7f}" for z in drawn_platform("60.75", "19.18", [2, "7/2", "5/2"])]
    ['0.9772425,1.7449920', '3.8107158,2.7306029', '-0.3369054,5.5229564']
    """
    s_a = float(sympy.Rational(gaussian(legs[0])))
    o_a = gaussian_to_complex(geometry.A) + s_a * cmath.exp(1j * math.radians(float(theta_a)))
    turn = cmath.exp(1j * math.radians(float(alpha)))
    return tuple(o_a + gaussian_to_complex(p - geometry.a) * turn for p in geometry.platform)  # type: ignore[return-value]


# --------------------------------------------------------------------------
# Pairing printed values with recomputed ones
# --------------------------------------------------------------------------

def _lenient(text: str) -> complex | None:
    """A printed complex number, read with its ``i`` put back if it lost it; None if unreadable."""
    for t in (text, text + "i"):
        try:
            return parse_printed_complex(t)
        except ValueError:
            continue
    return None


def _point_score(printed: Sequence[str], point: Sequence[Any]) -> tuple[int, float]:
    """Fewer disagreeing coordinates first, then the smaller distance."""
    bad, dist = 0, 0.0
    for text, z in zip(printed, point):
        bad += classify_complex(text, z) is not None
        w = _lenient(text)
        dist += abs(w - complex(z)) if w is not None else 0.0
    return (bad, dist)


def posture_distance(printed: Sequence[Any], posture: Any) -> float:
    """Sum of the gaps, in degrees modulo 360, between printed angles and ``posture.angles``.

    The score :func:`match_printed` uses to pair the paper's ``S`` (or the
    angles of a drawing) with the recomputed postures.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> posture = SimpleNamespace(angles=(95.33, 163.30, -63.17, -19.18))
    >>> round(posture_distance(["95.32", "163.3", "-63.16", "-379.18"], posture), 6)
    0.02
    """
    return sum(abs(_angle_gap(p, a)) for p, a in zip(printed, posture.angles))


def match_printed(printed: Sequence[Any], candidates: Sequence[Any],
                  score: Callable[[Any, Any], Any] | None = None) -> list[int]:
    """For each printed point, the index of the recomputed one it stands for.

    Every (printed, candidate) pair is scored, and pairs are taken best score
    first, each printed point and each candidate at most once; so the paper's
    solutions are paired with ours whatever order either lists them in, and a
    misprinted coordinate cannot pull a point to the wrong partner.

    Parameters
    ----------
    printed : sequence
        The printed points, e.g. the rows of the paper's ``V(I)``.
    candidates : sequence
        The recomputed points, at least as many.
    score : callable, optional
        ``score(printed_point, candidate)``, smaller is better.  By default
        points are sequences of printed complex numbers and of recomputed
        ones: the fewer coordinates that disagree at the paper's rounding
        (:func:`classify_complex`), then the smaller distance, wins.  For
        angles use :func:`posture_distance`.

    Returns
    -------
    list of int
        ``candidates`` indices, one per printed point, all different.

    Raises
    ------
    ValueError
        If there are more printed points than candidates.

    Examples
    --------
    >>> match_printed([["1.000"], ["-1.000"]], [[-1 + 0j], [1 + 0j], [1j]])
    [1, 0]
    >>> match_printed([["0.01-i", "0.6"]], [[1j, 0.6], [-1j, 0.6]])
    [1]
    """
    if len(printed) > len(candidates):
        raise ValueError(f"{len(printed)} printed points but only {len(candidates)} recomputed ones")
    score = _point_score if score is None else score
    pairs = sorted(((score(p, c), i, j) for i, p in enumerate(printed) for j, c in enumerate(candidates)),
                   key=lambda t: (t[0], t[1], t[2]))
    chosen: dict[int, int] = {}
    used: set[int] = set()
    for _, i, j in pairs:
        if i not in chosen and j not in used:
            chosen[i] = j
            used.add(j)
    return [chosen[i] for i in range(len(printed))]


# --------------------------------------------------------------------------
# The comparison, category by category
# --------------------------------------------------------------------------

_EXAMPLES = ("example1", "example2")
_SECTION = {"example1": "Sec. 3.1.1", "example2": "Sec. 3.1.2"}
_APPENDIX = {"example1": "Appendix A", "example2": "Appendix B"}
_V_I_EQ = {"example1": "Eq. (10)", "example2": "Eq. (13)"}
_S_EQ = {"example1": "Eq. (11)", "example2": "Eq. (14)"}
_V_I7_EQ = {"example1": "", "example2": "Eq. (12), "}
_FIGURE = {"example1": 3, "example2": 4}
_ANGLE_NAMES = ("theta_a", "theta_b", "theta_c", "alpha")
_LEGS = "abc"
#: The 13 angles of a leg drawing, in the transcription's order, with their
#: offset from the leg direction: cylinder line, two cylinder sides (start,
#: perpendicular step, side), piston rod (start, end), two piston-head ticks.
_LEG_STROKES = (
    ("cylinder line", 0),
    ("cylinder side +90, start", 0), ("cylinder side +90, step", 90), ("cylinder side +90, side", 0),
    ("cylinder side -90, start", 0), ("cylinder side -90, step", -90), ("cylinder side -90, side", 0),
    ("piston rod, start", 0), ("piston rod, direction", 0),
    ("piston head +90, start", 0), ("piston head +90, tick", 90),
    ("piston head -90, start", 0), ("piston head -90, tick", -90),
)
#: The recomputed basis leaves less than this on V(I) (reported, not measured: robust output).
_EXACT_RESIDUAL = 1e-40


def _mp_angle(z: Any) -> float:
    return math.degrees(cmath.phase(complex(z)))


def _part_note(label: str, printed: str, true: Any, digits: int) -> str:
    """Why a printed decimal is a rounding slip / typo: the recomputed digits."""
    r = format_fixed(true, digits)
    kind = classify_decimal(printed, true, digits)
    if kind == "rounding slip":
        how = "its truncation" if to_decimal(printed) == round_decimal(true, digits, ROUND_DOWN) \
            else "one unit off in the last digit"
        return f"{label} {format_fixed(true, digits + 3)} rounds to {r}; {printed.lstrip('+')} is {how}"
    if kind == "typo":
        return f"{label} {printed.lstrip('+')} differs from {r} in one digit"
    if kind == "sign slip":
        return f"{label} {printed.lstrip('+')} has the wrong sign ({r})"
    return ""


def _complex_notes(printed: str, true: Any) -> list[str]:
    z = mpmath.mpc(true)
    try:
        real, imag = split_printed_complex(printed)
    except ValueError:
        return []
    notes = [_part_note("real part", real, z.real, COMPLEX_DIGITS),
             _part_note("imaginary part", imag, z.imag, COMPLEX_DIGITS)]
    return [n for n in notes if n]


def _recompute(values: Mapping[str, Any]) -> dict[str, Any]:
    """The paper's two examples, solved by :func:`rpr3.exact.postures.solve` with the transcribed legs."""
    return {ex: solve(values[ex]["legs"], PAPER_GEOMETRY) for ex in _EXAMPLES}


def _check_data(values: Mapping[str, Any], out: list[Check]) -> None:
    cat = "input data"
    g = PAPER_GEOMETRY
    p_ab, p_ac = g.p_ab, g.p_ac
    recomputed = {
        "l_ab": sympy.Abs(p_ab), "l_ac": sympy.Abs(p_ac), "d_ab": g.d_ab, "d_ac": g.d_ac,
        "cis_beta": sympy.simplify((p_ac / sympy.Abs(p_ac)) / (p_ab / sympy.Abs(p_ab))),
        "beta": sympy.arg(sympy.simplify(p_ac / p_ab)),
    }
    for key, text in values["data"].items():
        printed = sympy.sympify(text, locals={"I": I, "pi": sympy.pi})
        true = sympy.simplify(recomputed[key])
        ok = sympy.simplify(printed - true) == 0
        out.append(Check(cat, f"Sec. 3, data of the examples, {key}", text, str(true),
                         None if ok else "typo", "" if ok else f"rpr3.PAPER_GEOMETRY gives {true}"))
    for ex in _EXAMPLES:
        for name, text, true in zip(("s_a", "s_b", "s_c"), values[ex]["legs"], PAPER_EXAMPLES[ex]):
            ok = gaussian(text) == true
            out.append(Check(cat, f"Sec. 3, {ex.replace('example', 'example ')}, {name}", text, str(true),
                             None if ok else "typo"))


def _check_counts(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "counts stated in words"
    for claim in values.get("claims", []):
        cid, where = claim["id"], claim["where"]
        if cid == "solution_counts":
            for ex in _EXAMPLES:
                n = len(sols[ex].postures)
                out.append(Check(cat, f"{where}, real postures of {ex.replace('example', 'example ')}",
                                 str(claim[ex]), str(n), None if n == claim[ex] else "unexplained",
                                 "" if n == claim[ex] else f"rpr3.solve finds {n} real postures"))
        elif cid == "max_solutions":
            worst = max(len(sols[ex].variety) for ex in _EXAMPLES)
            ok = worst <= claim["value"]
            out.append(Check(cat, f"{where}, most complex solutions", str(claim["value"]),
                             f"at most {worst} in the examples", None if ok else "unexplained"))
        elif cid in ("example1_V_I7", "example2_V_I7"):
            ex = cid.split("_")[0]
            roots = sols[ex].roots
            classes = classify_roots(roots)
            real = sum(abs(complex(z).imag) < 1e-12 for z in roots)
            computed = {"real": real, "on_unit_circle": len(classes.on_circle),
                        "conjugate_pairs": sum(abs(complex(z).imag) > 1e-12 for z in roots) // 2}
            for key in ("real", "on_unit_circle", "conjugate_pairs"):
                if key in claim:
                    ok = computed[key] == claim[key]
                    out.append(Check(cat, f"{where}, roots of the eliminant: {key.replace('_', ' ')}",
                                     str(claim[key]), str(computed[key]), None if ok else "unexplained"))
        elif cid == "basis_size":
            for ex in _EXAMPLES:
                n = len(sols[ex].elimination.basis.exprs)
                out.append(Check(cat, f"{where}, elements of the basis of {ex.replace('example', 'example ')}",
                                 str(claim[ex]), str(n), None if n == claim[ex] else "unexplained"))


def _monomial_name(monom: Sequence[int]) -> str:
    factors = [f"{v}^{e}" if e > 1 else str(v) for v, e in zip(VARIABLE_NAMES, monom) if e]
    return "constant term" if not factors else "coefficient of " + "*".join(factors)


def _check_basis(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "basis coefficients"
    for ex in _EXAMPLES:
        elim = sols[ex].elimination
        computed = {leading_variable(p): p for p in elim.basis.polys}
        copies = [(f"{_APPENDIX[ex]}", values[ex]["basis"]),
                  (f"{_SECTION[ex]}", values[ex].get("basis_in_text") or {})]
        for place, basis in copies:
            for key, text in basis.items():
                where = f"{place}, {key}" + (" (in-text copy)" if place.startswith("Sec.") else "")
                printed = parse_printed_polynomial(text)
                truth = computed[leading_variable(printed)]
                a, b = dict(printed.terms()), dict(truth.terms())
                residual = None
                for monom in sorted(set(a) | set(b), reverse=True):
                    cp, cq = a.get(monom, sympy.Integer(0)), b.get(monom, sympy.Integer(0))
                    kind, part = classify_coefficient(cp, cq)
                    name = f"{where}, {_monomial_name(monom)}"
                    if kind is None:
                        out.append(Check(cat, name, str(cp), str(cq)))
                        continue
                    if residual is None:
                        residual = max_residual(printed, elim.variety_mp)
                    (pr, pim), (qr, qim) = cp.as_real_imag(), cq.as_real_imag()
                    if part == "real part":
                        shown = (str(pr), str(qr))
                    elif part == "imaginary part":
                        shown = (str(pim), str(qim))
                    else:
                        shown = (str(cp), str(cq))
                    digits = ""
                    if kind == "typo":
                        p, q = _fraction(shown[0]), _fraction(shown[1])
                        which = ("numerator", abs(p.numerator), abs(q.numerator)) if p.denominator == q.denominator \
                            else ("denominator", p.denominator, q.denominator)
                        digits = f"{which[0]} {which[1]} vs {which[2]}: one digit differs; "
                    evidence = (f"{digits}the printed {key} leaves max |{key}| = {residual:.1e} on the recomputed "
                                f"V(I), the recomputed one less than {_EXACT_RESIDUAL:.0e}")
                    out.append(Check(cat, f"{name} ({part})", shown[0], shown[1], kind, evidence))


def _unit_evidence(printed: str, true: Any) -> str:
    w = _lenient(printed)
    if w is None:
        return ""
    note = f"|printed| = {abs(w):.3f}"
    if abs(abs(w) - 1) > 0.002:
        note += ", not on the unit circle"
    return note + f"; arg(printed) = {_mp_angle(w):.2f}, arg(recomputed) = {_mp_angle(true):.2f}"


def _check_V_I7(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "V(I_7)"
    for ex in _EXAMPLES:
        printed = values[ex]["V_I7"]
        roots = sols[ex].roots
        assign = match_printed([[t] for t in printed], [[r] for r in roots])
        for k, (text, j) in enumerate(zip(printed, assign)):
            z = roots[j]
            kind = classify_complex(text, z)
            evidence = "" if kind is None else "; ".join(_complex_notes(text, z) + [_unit_evidence(text, z)])
            out.append(Check(cat, f"{_SECTION[ex]}, {_V_I7_EQ[ex]}V(I_7), root {k + 1}", text,
                             format_complex(z), kind, evidence))


def _check_V_I6(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "V(I_6)"
    for ex in _EXAMPLES:
        printed = values[ex].get("V_I6")
        if not printed:
            continue
        points = sols[ex].elimination.step(6).points

        def score(p: Sequence[str], c: Sequence[Any]) -> tuple[int, float]:
            return min(_point_score(p, c), _point_score(p, list(reversed(c))))

        assign = match_printed(printed, points, score)
        for k, (pair, j) in enumerate(zip(printed, assign)):
            truth = points[j]
            kind = classify_pair(pair, truth)
            evidence = ""
            if kind == "swapped pair":
                evidence = (f"the recomputed V(I_6) holds ({format_complex(truth[0])}, {format_complex(truth[1])}) "
                            f"as (cisbar_c, cisbar_alpha): the printed entries are in reverse order")
                own = [row for row in values[ex]["V_I"]
                       if classify_complex(row[6], truth[0]) is None and classify_complex(row[7], truth[1]) is None]
                if own:
                    evidence += (f"; the paper's own V(I), {_V_I_EQ[ex]}, has cisbar_c = {own[0][6]} and "
                                 f"cisbar_alpha = {own[0][7]}")
            out.append(Check(cat, f"{_SECTION[ex]}, V(I_6), pair {k + 1}", f"({pair[0]}, {pair[1]})",
                             f"({format_complex(truth[0])}, {format_complex(truth[1])})", kind, evidence))


def _real_points(sol: Any) -> list[tuple[Any, ...]]:
    """The 60-digit points of V(I) of the real postures, in the order of ``sol.postures``."""
    out = []
    for p in sol.postures:
        out.append(min(sol.elimination.variety_mp, key=lambda q: abs(complex(q[0]) - p.point[0])
                       + abs(complex(q[3]) - p.point[3])))
    return out


def _check_V_I(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "V(I)"
    for ex in _EXAMPLES:
        printed = values[ex]["V_I"]
        points = _real_points(sols[ex])
        assign = match_printed(printed, points)
        for k, (row, j) in enumerate(zip(printed, assign)):
            truth = points[j]
            for v, (text, z) in enumerate(zip(row, truth)):
                kind = classify_complex(text, z)
                notes: list[str] = []
                if kind is not None:
                    partner_var = VARIABLE_NAMES[(v + 4) % 8]
                    partner = row[(v + 4) % 8]
                    pw = _lenient(partner)
                    if kind == "missing symbol":
                        notes.append(f"read as {text}i it is the recomputed value, the conjugate of "
                                     f"{partner_var} = {partner}")
                    else:
                        notes += _complex_notes(text, z)
                        if pw is not None and classify_complex(format_complex(pw.conjugate()), z) is None:
                            notes.append(f"its partner {partner_var} is printed {partner}, whose conjugate is the "
                                         f"recomputed value")
                        elif pw is not None:
                            notes.append(f"its partner {partner_var} is printed {partner}")
                        notes.append(_unit_evidence(text, z))
                out.append(Check(cat, f"{_SECTION[ex]}, {_V_I_EQ[ex]}, V(I), solution {k + 1}, {VARIABLE_NAMES[v]}",
                                 text, format_complex(z), kind, "; ".join(n for n in notes if n)))


def _printed_V_I_for(values: Mapping[str, Any], ex: str, posture_index: int, sols: Mapping[str, Any]) -> list[str]:
    points = _real_points(sols[ex])
    assign = match_printed(values[ex]["V_I"], points)
    return values[ex]["V_I"][assign.index(posture_index)] if posture_index in assign else []


def _angle_evidence(values: Mapping[str, Any], ex: str, j: int, a: int, text: str, true: float,
                    sols: Mapping[str, Any]) -> str:
    notes = [_part_note(f"recomputed {_ANGLE_NAMES[a]}", text, true, DEGREE_DIGITS)]
    row = _printed_V_I_for(values, ex, j, sols)
    if row:
        w = _lenient(row[a])
        if w is not None:
            notes.append(f"the angle of the paper's own V(I) value {row[a]} is {_mp_angle(w):.2f}")
    return "; ".join(n for n in notes if n)


def _check_S(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "S"
    for ex in _EXAMPLES:
        postures = sols[ex].postures
        printed = values[ex]["S"]
        assign = match_printed(printed, postures, posture_distance)
        for k, (row, j) in enumerate(zip(printed, assign)):
            for a, (text, true) in enumerate(zip(row, postures[j].angles)):
                kind = classify_decimal(text, true, DEGREE_DIGITS)
                evidence = "" if kind is None else _angle_evidence(values, ex, j, a, text, true, sols)
                out.append(Check(cat, f"{_SECTION[ex]}, {_S_EQ[ex]}, S, posture {k + 1}, {_ANGLE_NAMES[a]}",
                                 text, format_degrees(true), kind, evidence))


_CAPTION_ENTRY = re.compile(r"\$\\(theta_[abc]|alpha)\s*(=?)\s*([+-]?\d+(?:\.\d+)?)\$")


def _caption_entries(text: str) -> list[tuple[str, bool, str]]:
    """``(name, has '=', number as printed)`` for each angle of a subfigure caption."""
    return [(m.group(1), m.group(2) == "=", m.group(3)) for m in _CAPTION_ENTRY.finditer(text)]


def _subfigure_posture(fig: Mapping[str, Any], postures: Sequence[Any]) -> int:
    """The recomputed posture a TikZ subfigure draws, by its drawn leg and edge angles."""
    drawn = [fig["leg_angles"][k][0] for k in _LEGS] + [fig["platform_edges"][0][0]]
    return min(range(len(postures)), key=lambda j: posture_distance(drawn, postures[j]))


def _check_captions(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "subfigure captions"
    for ex in _EXAMPLES:
        postures = sols[ex].postures
        texts = values[ex].get("figure_caption_texts") or [None] * len(values[ex]["figure_captions"])
        for caption, text, fig in zip(values[ex]["figure_captions"], texts, values[ex]["figure_tikz"]):
            j = _subfigure_posture(fig, postures)
            entries = _caption_entries(text) if text else [(n, True, c) for n, c in zip(_ANGLE_NAMES, caption)]
            sub = f"Fig. {_FIGURE[ex]}({fig['subfigure']}) caption"
            for a, (number, true, (name, has_eq, printed_number)) in enumerate(zip(caption, postures[j].angles,
                                                                                  entries)):
                shown = number
                kind = classify_decimal(number, true, DEGREE_DIGITS)
                evidence = ""
                if not has_eq:
                    shown = f"{name}{printed_number}"
                    as_equal = printed_number.lstrip("-") if printed_number.startswith("-") else printed_number
                    if classify_decimal(printed_number, true, DEGREE_DIGITS) is None:
                        kind, evidence = "missing symbol", f"the '=' after {name} is missing; the value is right"
                    elif classify_decimal(as_equal, true, DEGREE_DIGITS) is None:
                        kind = "missing symbol"
                        evidence = (f"no '=' after {name}: read with '=' for '-', {name} = {as_equal} is the "
                                    f"recomputed value, as in {_S_EQ[ex]} and the drawn edge at "
                                    f"{fig['platform_edges'][0][0]}")
                elif kind is not None:
                    evidence = _angle_evidence(values, ex, j, a, number, true, sols)
                    drawn = _direction_of(fig["leg_angles"][_LEGS[a]]) if a < 3 else fig["platform_edges"][0][0]
                    if classify_drawn_angle(drawn, true) is None:
                        evidence += f"; the TikZ of this subfigure draws {name} at {drawn}, the recomputed value"
                    elif Decimal(drawn) == Decimal(number):
                        evidence += f"; the TikZ of this subfigure draws the same {drawn}"
                out.append(Check(cat, f"{sub}, {name}", shown,
                                 f"{name}={format_degrees(true)}" if not has_eq else format_degrees(true),
                                 kind, evidence))


def _check_figure1(values: Mapping[str, Any], out: list[Check]) -> None:
    cat = "Fig. 1 points"
    fig = values["figure1"]
    pts = {k: sympy.Rational(x) + sympy.Rational(y) * I for k, (x, y) in fig["points"].items()}
    center = sympy.Rational(fig["circle_center"][0]) + sympy.Rational(fig["circle_center"][1]) * I
    radius = sympy.Rational(fig["circle_radius"])

    def show(z: sympy.Expr) -> str:
        re_part, im_part = z.as_real_imag()
        return f"({re_part}, {im_part})"

    def add(where: str, printed: sympy.Expr, true: sympy.Expr, why: str, text: str | None = None) -> None:
        ok = sympy.simplify(printed - true) == 0
        out.append(Check(cat, f"Fig. 1, {where}", text or show(printed), show(true) if text is None else str(true),
                         None if ok else "drawing slip", "" if ok else why))

    add("circle radius", radius, sympy.Integer(1), "the caption's circle is the unit circle", fig["circle_radius"])
    add("circle centre", center, sympy.Integer(0), "the unit circle is centred at the origin")
    add("point C", pts["C"], center, "C is the centre of the drawn circle")
    add("point X", pts["X"], center - radius, "X is where the circle meets the real axis on the left")
    add("point Y", pts["Y"], center + radius, "Y is where the circle meets the real axis on the right")
    add("point Z'", pts["Z'"], invert_unit(pts["Z"]), f"Z' must be 1/conj(Z) = {invert_unit(pts['Z'])}")


def _check_figure2(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    cat = "Fig. 2 markers"
    for n, ex in enumerate(_EXAMPLES, start=1):
        markers = values[ex]["roots_figure"]
        roots = sols[ex].roots
        texts = [f"{x}{'+' if not y.startswith('-') else ''}{y}i" for x, y in markers]
        assign = match_printed([[t] for t in texts], [[r] for r in roots])
        for k, ((x, y), j) in enumerate(zip(markers, assign)):
            z = complex(roots[j])
            kind = _worst([classify_decimal(x, z.real, COMPLEX_DIGITS), classify_decimal(y, z.imag, COMPLEX_DIGITS)])
            r = format_complex(z)
            rx, ry = format_fixed(z.real, COMPLEX_DIGITS), format_fixed(z.imag, COMPLEX_DIGITS)
            out.append(Check(cat, f"Fig. 2, example {n}, marker {k + 1}", f"({x}, {y})", f"({rx}, {ry})",
                             None if kind is None else "drawing slip",
                             "" if kind is None else f"the root of the eliminant is {r}"))


def _polar(text: str) -> tuple[str, str, str | None]:
    """``"(128.72:3.5) shifted (6,0)"`` -> ``("128.72", "3.5", "(6,0)")``."""
    m = re.match(r"^\((-?[\d.]+):([\d.]+)\)(?:\s+shifted\s+(\(-?[\d.]+,-?[\d.]+\)))?$", text.strip())
    if not m:
        raise ValueError(f"not a TikZ polar point: {text!r}")
    return m.group(1), m.group(2), m.group(3)


def _mod360_degrees(printed: str, true: float) -> float:
    """``true`` moved by a multiple of 360 to the branch of ``printed``."""
    return true + 360 * round((float(printed) - true) / 360)


def _same_angle(a: str, b: Decimal) -> bool:
    return (Decimal(a) - b) % 360 == 0


def _direction_of(drawn: Sequence[str]) -> str:
    """The direction a leg is drawn at: the most common of its strokes along the leg."""
    along = [d for d, (_, off) in zip(drawn, _LEG_STROKES) if off == 0]
    return max(dict.fromkeys(along), key=lambda d: sum(Decimal(x) == Decimal(d) for x in along))


def _check_tikz(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    g = PAPER_GEOMETRY
    base = [gaussian_to_complex(k) for k in g.base]
    for ex in _EXAMPLES:
        sol = sols[ex]
        legs = [sympy.Rational(gaussian(s)) for s in values[ex]["legs"]]
        tol = vertex_tolerance(legs, g)
        for fig in values[ex]["figure_tikz"]:
            j = _subfigure_posture(fig, sol.postures)
            posture = sol.postures[j]
            sub = f"Fig. {_FIGURE[ex]}({fig['subfigure']}) TikZ"
            directions = {}
            # each leg: its drawn direction against the recomputation, its 13 strokes against that direction
            for k, leg in enumerate(_LEGS):
                theta = posture.angles[k]
                drawn = fig["leg_angles"][leg]
                direction = directions[leg] = _direction_of(drawn)
                kind = classify_decimal(direction, _mod360_degrees(direction, theta), DEGREE_DIGITS)
                if kind not in (None, "rounding slip"):
                    kind = "drawing slip"
                evidence = ""
                if kind is not None:
                    evidence = _part_note(f"recomputed theta_{leg}", direction, theta, DEGREE_DIGITS)
                    caption = values[ex]["figure_captions"][values[ex]["figure_tikz"].index(fig)][k]
                    if Decimal(caption) == Decimal(direction):
                        evidence += f"; the caption prints the same {caption}"
                out.append(Check("TikZ leg directions", f"{sub}, leg {leg}, direction", direction,
                                 format_degrees(theta), kind, evidence))
                good = [_same_angle(d, Decimal(direction) + off) for d, (_, off) in zip(drawn, _LEG_STROKES)]
                for (stroke, off), d, ok in zip(_LEG_STROKES, drawn, good):
                    expected = Decimal(direction) + off
                    expected += 360 * round((Decimal(d) - expected) / 360)
                    evidence = ""
                    if not ok:
                        should = f"at {direction} {off:+d} = {format_fixed(expected)}" if off else "along it too"
                        evidence = (f"the other {sum(good)} strokes draw leg {leg} at {direction}, so this one runs "
                                    f"{should}; drawn {d}, off by "
                                    f"{_angle_gap(d, expected):.2f} degrees (recomputed theta_{leg} = {theta:.4f})")
                    out.append(Check("TikZ leg strokes", f"{sub}, leg {leg}, {stroke}", d, format_fixed(expected),
                                     None if ok else "drawing slip", evidence))
            # leg lengths, joint circles, base positions
            cat = "TikZ leg lengths and joints"
            for k, leg in enumerate(_LEGS):
                info = fig["leg_lengths"][leg]
                total = sum(Fraction(Decimal(t.strip())) for t in info["drawn_total"].split("+"))
                s = Fraction(int(legs[k].p), int(legs[k].q))
                out.append(Check(cat, f"{sub}, leg {leg}, drawn length", info["drawn_total"], str(s),
                                 None if total == s else "drawing slip",
                                 "" if total == s else f"the leg is {s} long; the drawing adds up to {total}"))
                angle, radius, shift = _polar(info["circle"])
                ok = _same_angle(angle, Decimal(directions[leg]))
                out.append(Check(cat, f"{sub}, joint O_{leg}, angle", angle, directions[leg],
                                 None if ok else "drawing slip",
                                 "" if ok else f"leg {leg} is drawn at {directions[leg]}"))
                ok = Fraction(Decimal(radius)) == s
                out.append(Check(cat, f"{sub}, joint O_{leg}, radius", radius, str(s), None if ok else "drawing slip",
                                 "" if ok else f"the leg is {s} long"))
                if shift is not None:
                    x, y = (Decimal(t) for t in shift.strip("()").split(","))
                    ok = complex(float(x), float(y)) == base[k]
                    out.append(Check(cat, f"{sub}, base joint {leg.upper()} (scope shift)", shift,
                                     f"({base[k].real:g},{base[k].imag:g})", None if ok else "drawing slip",
                                     "" if ok else f"the base joint is at {base[k]}"))
            # platform polygon against the recomputed joints
            cat = "TikZ platform polygons"
            joints = list(posture.platform)
            for v, (x, y) in enumerate(fig["platform_polygon"]):
                w = complex(float(x), float(y))
                k = min(range(3), key=lambda i: abs(joints[i] - w))
                dist = abs(joints[k] - w)
                ok = dist <= tol[k]
                out.append(Check(cat, f"{sub}, platform polygon, vertex {v + 1} (O_{_LEGS[k]})", f"({x}, {y})",
                                 f"({joints[k].real:.7f}, {joints[k].imag:.7f})", None if ok else "drawing slip",
                                 "" if ok else f"|drawn - recomputed| = {dist:.1e} > {tol[k]:.1e}, more than "
                                               f"rounding the angles explains"))
            # platform edges from O_a
            cat = "TikZ platform edges"
            angle, radius, _ = _polar(fig["platform_edges_from"])
            ok = _same_angle(angle, Decimal(directions["a"]))
            out.append(Check(cat, f"{sub}, edges start at O_a, angle", angle, directions["a"],
                             None if ok else "drawing slip", "" if ok else f"leg a is drawn at {directions['a']}"))
            s = Fraction(int(legs[0].p), int(legs[0].q))
            ok = Fraction(Decimal(radius)) == s
            out.append(Check(cat, f"{sub}, edges start at O_a, radius", radius, str(s), None if ok else "drawing slip",
                             "" if ok else f"leg a is {s} long"))
            for (edge_angle, length), (name, p) in zip(fig["platform_edges"], (("b", g.p_ab), ("c", g.p_ac))):
                direction = _mod360_degrees(edge_angle, posture.alpha + math.degrees(cmath.phase(gaussian_to_complex(p))))
                kind = classify_decimal(edge_angle, direction, DEGREE_DIGITS)
                kind = None if kind is None else "drawing slip"
                out.append(Check(cat, f"{sub}, edge O_a O_{name}, angle", edge_angle, format_degrees(direction), kind,
                                 "" if kind is None else f"recomputed alpha = {posture.alpha:.4f}"))
                true_len = sympy.Abs(p)
                ok = Fraction(Decimal(length)) == Fraction(int(true_len.p), int(true_len.q))
                out.append(Check(cat, f"{sub}, edge O_a O_{name}, length", length, str(true_len),
                                 None if ok else "drawing slip", "" if ok else f"|{name} - a| = {true_len}"))


def check_paper(values: Mapping[str, Any], solutions: Mapping[str, Any] | None = None) -> PaperCheck:
    """Compare every printed value of the paper with the recomputation.

    Parameters
    ----------
    values : the transcription, as :func:`rpr3.paper.transcription.load_paper_values` reads it
    solutions : optional ``{"example1": Solution, "example2": Solution}``
        From :func:`rpr3.exact.postures.solve` on the paper's legs; solved here if
        not given.

    Returns
    -------
    PaperCheck
        Every :class:`Check` in the order of :data:`CATEGORIES`.
    """
    sols = dict(solutions) if solutions is not None else _recompute(values)
    out: list[Check] = []
    _check_data(values, out)
    _check_counts(values, sols, out)
    _check_basis(values, sols, out)
    _check_V_I7(values, sols, out)
    _check_V_I6(values, sols, out)
    _check_V_I(values, sols, out)
    _check_S(values, sols, out)
    _check_captions(values, sols, out)
    _check_figure1(values, out)
    _check_figure2(values, sols, out)
    _check_tikz(values, sols, out)
    assert all(c.category in CATEGORIES and (c.kind is None or c.kind in ERRATUM_KINDS) for c in out)
    return PaperCheck(out, sols)


def find_errata(values: Mapping[str, Any], solutions: Mapping[str, Any] | None = None) -> list[Erratum]:
    """Every printed value that disagrees with the recomputation (see :func:`check_paper`)."""
    return check_paper(values, solutions).errata


def errata_to_json(errata: Sequence[Erratum]) -> str:
    """The byte-stable JSON text of ``errata``: a list of objects, keys sorted, indent 2, final newline."""
    return json.dumps([e.to_dict() for e in errata], indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def write_errata(errata: Sequence[Erratum], path: str | Path) -> Path:
    """Write ``errata`` to ``path`` (UTF-8) as :func:`errata_to_json` formats them."""
    path = Path(path)
    path.write_text(errata_to_json(errata), encoding="utf-8")
    return path


def load_errata(path: str | Path) -> list[Erratum]:
    """Read back a file written by :func:`write_errata`."""
    with open(path, encoding="utf-8") as fh:
        return [Erratum(**item) for item in json.load(fh)]


# --------------------------------------------------------------------------
# The paper's conclusions
# --------------------------------------------------------------------------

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
    """
    sols = dict(solutions) if solutions is not None else _recompute(values)
    x = VARIABLES[-1]
    out: list[Conclusion] = []
    counts = next((c for c in values.get("claims", []) if c["id"] == "solution_counts"), None)
    for n, ex in enumerate(_EXAMPLES, start=1):
        sol = sols[ex]
        letter = "g" if ex == "example1" else "h"
        want = counts[ex] if counts else None
        out.append(Conclusion(f"Example {n} has {want} real postures", "Sec. 1; " + _S_EQ[ex],
                              len(sol.postures) == want,
                              f"rpr3.solve: {sol.describe()}"))
        e = sol.eliminant
        printed = Poly(parse_printed_polynomial(values[ex]["basis"][f"{letter}8"]).as_expr(), x, domain=QQ_I)
        out.append(Conclusion(f"{letter}8 is the eliminant, I_7 = <{letter}8>", f"{_SECTION[ex]}; {_APPENDIX[ex]}",
                              e == printed and len(elimination_basis(sol.elimination.basis, 7)) == 1,
                              f"the recomputed generator of I_7 has the printed coefficients "
                              f"{', '.join(str(c) for c in printed.all_coeffs())}"))
        out.append(Conclusion(f"{letter}8 is self reciprocal (and self inversive)", _SECTION[ex],
                              bool(is_self_reciprocal(e) and is_self_inversive(e)),
                              f"its coefficients {', '.join(str(c) for c in e.all_coeffs())} read the same "
                              f"both ways and are real"))
        classes = classify_roots(sol.roots)
        if ex == "example1":
            g6 = elimination_basis(sol.elimination.basis, 6)
            leads = sorted(leading_variable(p) for p in g6)
            out.append(Conclusion("I_6 = <g7, g8>", _SECTION[ex], leads == ["cisbar_alpha", "cisbar_c"],
                                  f"G_6 has {len(g6)} elements, with leading variables {' and '.join(leads)}"))
            pairs = classes.inversive_pairs
            harmonic = all(are_harmonic_conjugates(complex(a).real, complex(b).real) for a, b in pairs)
            real = all(abs(complex(z).imag) < 1e-12 for pr in pairs for z in pr)
            out.append(Conclusion("the two real roots of g8 are an inversive pair, harmonic conjugates "
                                  "with respect to -1 and 1", _SECTION[ex],
                                  len(pairs) == 1 and real and harmonic,
                                  "pair " + ", ".join(f"({complex(a).real:.3f}, {complex(b).real:.3f}), product "
                                                      f"{complex(a).real * complex(b).real:.6f}" for a, b in pairs)))
            out.append(Conclusion("the other two roots of g8 are complex conjugates on the unit circle", _SECTION[ex],
                                  len(classes.on_circle) == 2 and abs(complex(classes.on_circle[0])
                                                                      - complex(classes.on_circle[1]).conjugate()) < 1e-12,
                                  ", ".join(f"|{format_complex(z)}| = {abs(complex(z)):.6f}" for z in classes.on_circle)))
            from_real = [p for p in sol.elimination.variety if abs(complex(p[-1]).imag) < 1e-12]
            worst = min(max(abs(abs(complex(z)) - 1) for z in p[:4]) for p in from_real)
            out.append(Conclusion("the real roots of g8 give no real posture (they are discarded)", _SECTION[ex],
                                  len(from_real) == 2 and not any(is_real_point(p) for p in from_real),
                                  f"{len(from_real)} complex solutions over the real roots; in each some |cis| "
                                  f"differs from 1 by {worst:.3f} or more"))
        else:
            out.append(Conclusion("all four roots of h8 lie on the unit circle, in two conjugate pairs", _SECTION[ex],
                                  len(classes.on_circle) == 4 and not classes.inversive_pairs,
                                  ", ".join(f"|{format_complex(z)}| = {abs(complex(z)):.6f}" for z in classes.on_circle)))
    fig = values["figure1"]["points"]
    z, zp = (sympy.Rational(fig[k][0]) for k in ("Z", "Z'"))
    out.append(Conclusion("in Fig. 1, Z' is the inverse of Z and the two are harmonic conjugates with respect to "
                          "X and Y (Proposition 1)", "Sec. 2, Fig. 1",
                          invert_unit(z) == zp and bool(are_harmonic_conjugates(z, zp)),
                          f"1/conj({z}) = {invert_unit(z)}"))
    return out
