"""Exact numbers in the Gaussian rationals Q(i), and the parsing of user input.

Every geometric datum of a 3-RPR (joint positions, leg lengths) is held as a
sympy expression ``p + q*I`` with ``p, q`` sympy ``Rational``.  Floats never
enter the exact computation: a Python ``float`` is read through its shortest
decimal ``repr`` (so ``0.1`` means ``1/10``, not the binary double nearest to
it), and strings are parsed by a small grammar here rather than by
``sympify``, which would evaluate arbitrary code.
"""
from __future__ import annotations

import math
import re
from fractions import Fraction
from numbers import Rational as _RationalABC

import mpmath
import sympy
from sympy import I, Rational

__all__ = [
    "InputError",
    "MAX_DIGITS",
    "gaussian",
    "positive_rational",
    "gaussian_to_complex",
    "gaussian_to_mpc",
    "format_gaussian",
]

#: Longest number string accepted; longer input is refused, not truncated.
MAX_DIGITS = 120
_MAX_EXPONENT = 60


class InputError(ValueError):
    """A user-supplied value that is not a valid datum of a 3-RPR."""


_NUM = r"(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?"
_REAL = rf"{_NUM}(?:/{_NUM})?"
_TERM = re.compile(
    rf"""\s*(?P<sign>[+-])\s*
        (?:
          [iIjJ]\s*\*\s*(?P<imag2>{_REAL})          # I*3
        | (?P<imag1>{_REAL})?\s*\*?\s*[iIjJ]        # 3*I, 3I, I, 3/4*I
          (?:\s*/\s*(?P<imag_den>{_NUM}))?          # 3*I/4, I/2 (as sympy prints)
        | (?P<real>{_REAL})                          # 3, 7/2, 1.5e3
        )\s*""",
    re.VERBOSE,
)


def _zero_division(text: str) -> Fraction:
    raise InputError(f"division by zero in {text!r}")


def _decimal_to_fraction(text: str) -> Fraction:
    mantissa, _, exponent = text.lower().partition("e")
    if exponent and abs(int(exponent)) > _MAX_EXPONENT:
        raise InputError(f"exponent too large in {text!r}")
    return Fraction(mantissa) * Fraction(10) ** int(exponent or 0)


def _real_to_fraction(text: str) -> Fraction:
    num, _, den = text.partition("/")
    value = _decimal_to_fraction(num)
    if den:
        d = _decimal_to_fraction(den)
        if d == 0:
            raise InputError(f"division by zero in {text!r}")
        value /= d
    return value


def _parse_string(text: str) -> tuple[Fraction, Fraction]:
    s = text.strip()
    if not s:
        raise InputError("empty number")
    if len(s) > MAX_DIGITS:
        raise InputError(f"number too long ({len(s)} characters, at most {MAX_DIGITS})")
    if s[0] not in "+-":
        s = "+" + s
    re_part, im_part, pos = Fraction(0), Fraction(0), 0
    terms = 0
    while pos < len(s):
        m = _TERM.match(s, pos)
        if not m or m.end() == pos:
            raise InputError(f"not a Gaussian rational: {text!r}")
        sign = -1 if m["sign"] == "-" else 1
        if m["real"] is not None:
            re_part += sign * _real_to_fraction(m["real"])
        else:
            coeff = m["imag1"] or m["imag2"]
            value = _real_to_fraction(coeff) if coeff else Fraction(1)
            if m["imag_den"]:
                value /= _real_to_fraction(m["imag_den"]) or _zero_division(text)
            im_part += sign * value
        pos = m.end()
        terms += 1
    if terms > 2:
        raise InputError(f"not a Gaussian rational: {text!r}")
    return re_part, im_part


def _to_fractions(value: object) -> tuple[Fraction, Fraction]:
    if isinstance(value, bool):
        raise InputError(f"not a number: {value!r}")
    if isinstance(value, (int, Fraction, _RationalABC)):
        return Fraction(value), Fraction(0)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise InputError(f"not a finite number: {value!r}")
        return _parse_string(repr(value))
    if isinstance(value, complex):
        return _to_fractions(value.real)[0], _to_fractions(value.imag)[0]
    if isinstance(value, str):
        return _parse_string(value)
    if isinstance(value, sympy.Expr):
        re_part, im_part = value.as_real_imag()
        if re_part.is_Rational and im_part.is_Rational:
            return Fraction(int(re_part.p), int(re_part.q)), Fraction(int(im_part.p), int(im_part.q))
        raise InputError(f"not a Gaussian rational: {value}")
    raise InputError(f"not a number: {value!r}")


def gaussian(value: object) -> sympy.Expr:
    """Read ``value`` as an exact element ``p + q*I`` of Q(i).

    Parameters
    ----------
    value : int, Fraction, float, complex, str or sympy expression
        Strings may be ``"7/2"``, ``"15.91"``, ``"3+7*I"``, ``"-2.5i"`` or
        ``"1e-3 - 4/3*I"``.  A float is read by its decimal ``repr``.

    Returns
    -------
    sympy.Expr
        ``Rational(p) + Rational(q)*I``.

    Raises
    ------
    InputError
        For NaN, infinities, malformed or over-long strings and non-numbers.

    Examples
    --------
    >>> gaussian("3+7*I")
    3 + 7*I
    >>> gaussian(0.1)
    1/10
    """
    p, q = _to_fractions(value)
    return Rational(p.numerator, p.denominator) + Rational(q.numerator, q.denominator) * I


def positive_rational(value: object, name: str = "value") -> sympy.Rational:
    """Read ``value`` as an exact positive rational (a leg length).

    Examples
    --------
    >>> positive_rational("7/2")
    7/2
    """
    try:
        z = gaussian(value)
    except InputError as err:
        raise InputError(f"{name}: {err}") from None
    if not z.is_Rational:
        raise InputError(f"{name} must be real, got {z}")
    if z <= 0:
        raise InputError(f"{name} must be positive, got {z}")
    return z


def gaussian_to_complex(z: sympy.Expr) -> complex:
    """Nearest double-precision complex number of an exact element of Q(i)."""
    return complex(sympy.re(z).evalf(17), sympy.im(z).evalf(17))


def gaussian_to_mpc(z: sympy.Expr) -> "mpmath.mpc":
    """``z`` in Q(i) as an mpmath complex at the current working precision.

    Examples
    --------
    >>> gaussian_to_mpc(gaussian("1/3+I"))
    mpc(real='0.33333333333333331', imag='1.0')
    """
    re_part, im_part = z.as_real_imag()
    return mpmath.mpc(mpmath.mpf(int(re_part.p)) / int(re_part.q), mpmath.mpf(int(im_part.p)) / int(im_part.q))


def format_gaussian(z: sympy.Expr) -> str:
    """String of ``z`` that :func:`gaussian` and ``sympify`` both read back.

    Examples
    --------
    >>> format_gaussian(gaussian("3/2-7*I"))
    '3/2 - 7*I'
    """
    return str(z)
