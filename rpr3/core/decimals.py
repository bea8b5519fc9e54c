"""Decimal numbers at the paper's precision: exact decimal rounding, fixed-point text.

Numbers are shown at the paper's precision: :data:`COMPLEX_DIGITS` decimals
for each part of a complex number, :data:`DEGREE_DIGITS` for an angle in
degrees.  Rounding is decimal and exact: a value (a float, a 60-digit mpmath
number, an exact sympy number, a decimal string) is read as a
:class:`~decimal.Decimal` of 30 significant digits, then rounded half to even
(:func:`round_decimal`).  So a value computed to 60 digits is rounded as
itself, not as the nearest double, and a tie such as ``"0.125"`` goes to the
even digit; ``-0.000`` is never shown.  A complex number whose imaginary part
rounds to zero is shown as a real number, as the paper prints ``0.549``.

Examples
--------
>>> format_complex(0.94446895 - 0.32860068j), format_degrees(-63.1651269251)
('0.944-0.329i', '-63.17')
"""

from __future__ import annotations

from decimal import ROUND_HALF_EVEN, Decimal
from fractions import Fraction
from typing import Any

import mpmath
import sympy

__all__ = [
    "COMPLEX_DIGITS",
    "DEGREE_DIGITS",
    "to_decimal",
    "round_decimal",
    "format_fixed",
    "format_complex",
    "format_degrees",
]

#: Decimals the paper prints for each part of a complex number.
COMPLEX_DIGITS = 3
#: Decimals the paper prints for an angle in degrees.
DEGREE_DIGITS = 2


def to_decimal(x: Any) -> Decimal:
    """A real number as a :class:`~decimal.Decimal`, exact or to 30 significant digits.

    Parameters
    ----------
    x : Decimal, str, int, Fraction, float, sympy or mpmath real
        A decimal string (as printed) and an int are read exactly; a
        :class:`~fractions.Fraction` is divided in the decimal context; a
        float, an mpmath or a sympy number is written with 30 significant
        digits first, so an mpmath value keeps more digits than a double.

    Examples
    --------
    >>> to_decimal("0.63"), to_decimal(Fraction(1, 8)), to_decimal(sympy.Rational(1, 3))
    (Decimal('0.63'), Decimal('0.125'), Decimal('0.333333333333333333333333333333'))
    >>> to_decimal(0.1)      # the double nearest 0.1, as it is
    Decimal('0.100000000000000005551115123126')
    """
    if isinstance(x, Decimal):
        return x
    if isinstance(x, str):
        return Decimal(x)
    if isinstance(x, Fraction):
        return Decimal(x.numerator) / Decimal(x.denominator)
    if isinstance(x, int):
        return Decimal(x)
    if isinstance(x, sympy.Basic):
        return Decimal(str(sympy.N(x, 30)))
    return Decimal(mpmath.nstr(mpmath.mpf(x), 30))


def round_decimal(x: Any, digits: int, rounding: str = ROUND_HALF_EVEN) -> Decimal:
    """``x`` (read by :func:`to_decimal`) rounded to ``digits`` decimals; a zero has no sign.

    Parameters
    ----------
    x : any real number :func:`to_decimal` reads
    digits : int
        Decimals kept.
    rounding : str
        A rounding mode of :mod:`decimal`: half to even by default,
        ``decimal.ROUND_DOWN`` truncates.

    Examples
    --------
    >>> round_decimal(95.3319282268, 2), round_decimal("0.125", 2), round_decimal("0.135", 2)
    (Decimal('95.33'), Decimal('0.12'), Decimal('0.14'))
    >>> from decimal import ROUND_DOWN
    >>> round_decimal(-63.1651269251, 2, ROUND_DOWN), round_decimal(-0.0004, 3)
    (Decimal('-63.16'), Decimal('0.000'))
    """
    r = to_decimal(x).quantize(Decimal(1).scaleb(-digits), rounding)
    return r.copy_abs() if r == 0 else r


def format_fixed(x: Any, digits: int | None = None) -> str:
    """``x`` in fixed-point notation, rounded by :func:`round_decimal` when ``digits`` is given.

    Examples
    --------
    >>> format_fixed(0.54875489, 3), format_fixed(-0.0001, 3), format_fixed("-209.25")
    ('0.549', '0.000', '-209.25')
    """
    return format(to_decimal(x) if digits is None else round_decimal(x, digits), "f")


def _real_and_imaginary(z: Any) -> tuple[Any, Any]:
    if isinstance(z, sympy.Basic):
        return z.as_real_imag()
    z = mpmath.mpc(z)
    return z.real, z.imag


def format_complex(z: Any, digits: int = COMPLEX_DIGITS) -> str:
    """``z`` in the paper's form ``a+bi``, each part rounded to ``digits`` decimals.

    An imaginary part that rounds to zero is left out, as the paper prints a
    real root ``0.549``.

    Parameters
    ----------
    z : complex, mpmath or sympy number, or a real number
    digits : int
        Decimals of each part; the paper uses :data:`COMPLEX_DIGITS`.

    Examples
    --------
    >>> format_complex(-0.7765 - 0.63021j), format_complex(-1e-17 + 1j)
    ('-0.776-0.630i', '0.000+1.000i')
    >>> format_complex(complex(0.54875, -1e-70)), format_complex(sympy.sqrt(2) * sympy.I, 6)
    ('0.549', '0.000000+1.414214i')
    """
    re_part, im_part = (round_decimal(p, digits) for p in _real_and_imaginary(z))
    if im_part == 0:
        return format(re_part, "f")
    sign = "-" if im_part < 0 else "+"
    return f"{re_part:f}{sign}{im_part.copy_abs():f}i"


def format_degrees(angle: Any, digits: int = DEGREE_DIGITS) -> str:
    """An angle in degrees at the paper's precision, :data:`DEGREE_DIGITS` decimals.

    Examples
    --------
    >>> format_degrees(95.3319282268), format_degrees(-63.1651269251), format_degrees(-0.001)
    ('95.33', '-63.17', '0.00')
    """
    return format_fixed(angle, digits)
