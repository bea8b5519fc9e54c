"""The classification rules: which kind of slip a printed value is.

Each rule compares one printed value with its recomputation and returns the
kind of erratum (one of :data:`~rpr3.paper.errata_rules.ERRATUM_KINDS`), or None when they agree; the
first rule that applies wins.

Exact coefficients (fractions, per real and imaginary part,
:func:`classify_fraction`, :func:`classify_coefficient`):

- ``"sign slip"``: the printed part is minus the recomputed one;
- ``"swapped pair"``: the printed real and imaginary parts are the recomputed
  imaginary and real parts;
- ``"typo"``: the numerator or the denominator differs from the recomputed
  one in one digit (a changed digit, or two neighbours exchanged).

Decimals, printed at the paper's precision
(:data:`rpr3.core.decimals.COMPLEX_DIGITS` decimals for a part of a complex
number, :data:`rpr3.core.decimals.DEGREE_DIGITS` for an angle in degrees;
:func:`classify_decimal`, :func:`classify_complex`, :func:`classify_pair`).  A
value agrees when it equals, as a number, the recomputed value rounded to
that precision by :func:`rpr3.core.decimals.round_decimal` (so ``0.63`` for
``0.630`` and ``0.01-i`` for ``0.010-1.000i`` agree: trailing zeros dropped
are not errata).  Otherwise:

- ``"missing symbol"``: the text does not read as a number of its kind (a
  complex number without its ``i``) but does, and agrees, once the symbol is
  put back;
- ``"sign slip"``: a part equals the rounded recomputed part with its sign
  flipped;
- ``"rounding slip"``: a part is one unit off in the last printed digit, or
  is the truncation of the recomputed value instead of its rounding;
- ``"typo"``: a part differs from the rounded recomputed part in one digit;
- ``"swapped pair"``: a printed pair agrees with a recomputed pair in the
  reverse order.

Drawn angles (:func:`classify_drawn_angle`) agree within what rounding
explains and are otherwise a ``"drawing slip"``.  Anything else is
``"unexplained"``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from decimal import ROUND_DOWN, Decimal
from typing import Any

import mpmath

from ..core.angles import angle_gap
from ..core.convert import rational_to_fraction
from ..core.decimals import COMPLEX_DIGITS, DEGREE_DIGITS, format_fixed, round_decimal, to_decimal
from ..core.numbers import gaussian
from .transcription import split_printed_complex

__all__ = [
    "ERRATUM_KINDS",
    "classify_decimal",
    "classify_complex",
    "classify_pair",
    "classify_fraction",
    "classify_coefficient",
    "classify_drawn_angle",
    "worst_kind",
    "part_note",
    "complex_notes",
]

#: The kinds of erratum, in the order the book tabulates them.  ``"missing
#: symbol"`` is a number whose text lost a symbol (an ``i``, an ``=``);
#: ``"unexplained"`` is a disagreement that fits no rule (none is expected).
ERRATUM_KINDS = ("typo", "sign slip", "swapped pair", "rounding slip", "drawing slip", "missing symbol", "unexplained")


#: Severity used when the parts of one value disagree in different ways.
_SEVERITY = {
    k: n
    for n, k in enumerate(
        ("rounding slip", "missing symbol", "sign slip", "swapped pair", "typo", "drawing slip", "unexplained")
    )
}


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


def worst_kind(kinds: Iterable[str | None]) -> str | None:
    """The most severe of ``kinds`` (None entries ignored); None if all are None.

    Examples
    --------
    >>> worst_kind([None, "rounding slip", "typo"]), worst_kind([None])
    ('typo', None)
    """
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
    return worst_kind([classify_decimal(real, z.real, digits), classify_decimal(imag, z.imag, digits)])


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
    return worst_kind(kinds)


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
    p, q = rational_to_fraction(printed), rational_to_fraction(recomputed)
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
    >>> from rpr3.core.numbers import gaussian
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
    return worst_kind(k for k, _ in wrong), "both parts"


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
    if abs(angle_gap(drawn, true)) <= 0.5 * 10.0**-digits + 1e-9:
        return None
    return "drawing slip"


def part_note(label: str, printed: str, true: Any, digits: int) -> str:
    """Why a printed decimal is a rounding slip, typo or sign slip: the recomputed digits (``""`` otherwise).

    Examples
    --------
    >>> part_note("real part", "95.32", 95.33193, 2)
    'real part 95.33193 rounds to 95.33; 95.32 is one unit off in the last digit'
    """
    r = format_fixed(true, digits)
    kind = classify_decimal(printed, true, digits)
    if kind == "rounding slip":
        how = (
            "its truncation"
            if to_decimal(printed) == round_decimal(true, digits, ROUND_DOWN)
            else "one unit off in the last digit"
        )
        return f"{label} {format_fixed(true, digits + 3)} rounds to {r}; {printed.lstrip('+')} is {how}"
    if kind == "typo":
        return f"{label} {printed.lstrip('+')} differs from {r} in one digit"
    if kind == "sign slip":
        return f"{label} {printed.lstrip('+')} has the wrong sign ({r})"
    return ""


def complex_notes(printed: str, true: Any) -> list[str]:
    """The :func:`part_note` of each part of a printed complex number that disagrees.

    Examples
    --------
    >>> complex_notes("0.954+0.302i", complex(0.95346, 0.30153))
    ['real part 0.953460 rounds to 0.953; 0.954 is one unit off in the last digit']
    """
    z = mpmath.mpc(true)
    try:
        real, imag = split_printed_complex(printed)
    except ValueError:
        return []
    notes = [
        part_note("real part", real, z.real, COMPLEX_DIGITS),
        part_note("imaginary part", imag, z.imag, COMPLEX_DIGITS),
    ]
    return [n for n in notes if n]
