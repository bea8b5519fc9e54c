"""Exact Gaussian rationals Q(i) and the grammar that reads them from outside.

Every geometric datum of a 3-RPR (joint positions, leg lengths) is held exactly:
a Gaussian rational is a :class:`QI`, a pair of :class:`fractions.Fraction`, and
a leg length a positive ``Fraction``.  Floats never enter the exact
computation: a Python ``float`` is read through its shortest decimal ``repr``
(so ``0.1`` means ``1/10``, not the binary double nearest to it), and strings
are parsed by the small grammar here, never by ``eval`` or ``sympify``.  Only
the ASCII digits ``0-9`` count as digits.

This module imports neither sympy nor mpmath: the solve path stays light.
:class:`QI` still works inside sympy expressions through ``_sympy_``.
"""

from __future__ import annotations

import math
import re
from decimal import Decimal
from fractions import Fraction
from numbers import Rational as _RationalABC
from typing import TYPE_CHECKING, Any, SupportsComplex, SupportsFloat, SupportsIndex, Union, cast

if TYPE_CHECKING:  # pragma: no cover
    import sympy

from ..errors import InputError

__all__ = [
    "MAX_DIGITS",
    "QI",
    "rational_text",
    "gaussian",
    "positive_rational",
    "positive_double",
    "gaussian_to_complex",
    "qi_to_sympy",
    "qi_from_sympy",
]

#: Longest number string accepted, in characters; longer input is refused, not truncated.  The
#: bound is on the work: the exact solve's time grows about with the square of the digits of the
#: data (10,000 digits in every leg and joint: about 30 s; 20,000: about two minutes).
MAX_DIGITS = 20_000
#: Largest decimal exponent (``1e-20000``): a number never expands beyond twice MAX_DIGITS digits.
_MAX_EXPONENT = MAX_DIGITS

_Number = Union["QI", int, Fraction]


class QI:
    """An exact element ``re + im*i`` of the Gaussian rationals.

    Immutable and hashable; equal to the ``int`` or ``Fraction`` it equals.

    Examples
    --------
    >>> z = QI(Fraction(3, 2), -7)
    >>> z, str(z), z.conjugate() * z
    (QI('3/2 - 7*I'), '3/2 - 7*I', QI('205/4'))
    >>> QI(1, 2) / QI(0, 1) == QI(2, -1)
    True
    """

    __slots__ = ("im", "re")
    re: Fraction
    im: Fraction

    def __init__(self, re: int | Fraction = 0, im: int | Fraction = 0) -> None:
        object.__setattr__(self, "re", Fraction(re))
        object.__setattr__(self, "im", Fraction(im))

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("QI is immutable")

    @staticmethod
    def _lift(other: object) -> QI | None:
        if isinstance(other, QI):
            return other
        if isinstance(other, (int, Fraction)) and not isinstance(other, bool):
            return QI(other)
        return None

    def __add__(self, other: object) -> QI:
        o = self._lift(other)
        return NotImplemented if o is None else QI(self.re + o.re, self.im + o.im)

    __radd__ = __add__

    def __sub__(self, other: object) -> QI:
        o = self._lift(other)
        return NotImplemented if o is None else QI(self.re - o.re, self.im - o.im)

    def __rsub__(self, other: object) -> QI:
        o = self._lift(other)
        return NotImplemented if o is None else o - self

    def __mul__(self, other: object) -> QI:
        o = self._lift(other)
        if o is None:
            return NotImplemented
        return QI(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> QI:
        o = self._lift(other)
        if o is None:
            return NotImplemented
        n = o.abs2()
        if n == 0:
            raise ZeroDivisionError("division by zero in Q(i)")
        return self * QI(o.re / n, -o.im / n)

    def __rtruediv__(self, other: object) -> QI:
        o = self._lift(other)
        return NotImplemented if o is None else o / self

    def __neg__(self) -> QI:
        return QI(-self.re, -self.im)

    def __pos__(self) -> QI:
        return self

    def __pow__(self, k: object) -> QI:
        if not isinstance(k, int) or isinstance(k, bool):
            return NotImplemented
        base, out = (self, QI(1)) if k >= 0 else (1 / self, QI(1))
        for _ in range(abs(k)):
            out = out * base
        return out

    def conjugate(self) -> QI:
        """``re - im*i``."""
        return QI(self.re, -self.im)

    def abs2(self) -> Fraction:
        """``|z|**2 = re**2 + im**2``, exactly."""
        return self.re * self.re + self.im * self.im

    @property
    def real(self) -> Fraction:
        return self.re

    @property
    def imag(self) -> Fraction:
        return self.im

    @property
    def is_real(self) -> bool:
        return self.im == 0

    def __eq__(self, other: object) -> bool:
        o = self._lift(other)
        if o is None:
            return NotImplemented
        return self.re == o.re and self.im == o.im

    def __hash__(self) -> int:
        return hash(self.re) if self.im == 0 else hash((self.re, self.im))

    def __bool__(self) -> bool:
        return bool(self.re or self.im)

    def __complex__(self) -> complex:
        return complex(float(self.re), float(self.im))

    def __str__(self) -> str:
        # sympy's spelling ("3/2 - 7*I", "3*I/4"), which both sympy and gaussian() read back.
        if self.im == 0:
            return rational_text(self.re)
        b = abs(self.im)
        num, den = _int_text(b.numerator), _int_text(b.denominator)
        imag = (
            "I"
            if b == 1
            else (f"{num}*I" if b.denominator == 1 else (f"I/{den}" if b.numerator == 1 else f"{num}*I/{den}"))
        )
        if self.re == 0:
            return imag if self.im > 0 else "-" + imag
        return f"{rational_text(self.re)} {'+' if self.im > 0 else '-'} {imag}"

    def __repr__(self) -> str:
        return f"QI({str(self)!r})"

    def __reduce__(self) -> tuple[type, tuple[Fraction, Fraction]]:
        return (QI, (self.re, self.im))

    def _sympy_(self):
        return qi_to_sympy(self)


def _int_text(n: int) -> str:
    # Through Decimal, exact: str(int) refuses more than 4300 digits (Python's guard against slow
    # conversions), and an exact datum of the grammar may have more.
    return str(n) if n.bit_length() <= 13_000 else str(Decimal(n))  # 2**13000 < 10**4000


def rational_text(x: Fraction | int) -> str:
    """``str(x)`` of an exact rational (``"7/2"``), for any number of digits.

    Examples
    --------
    >>> rational_text(Fraction(7, 2)), len(rational_text(Fraction(10**5000 + 1, 3)))
    ('7/2', 5003)
    """
    x = Fraction(x)
    return _int_text(x.numerator) if x.denominator == 1 else f"{_int_text(x.numerator)}/{_int_text(x.denominator)}"


_NUM = r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_REAL = rf"{_NUM}(?:/{_NUM})?"
_TERM = re.compile(
    rf"""[ \t]*(?P<sign>[+-])[ \t]*
        (?:
          [iIjJ][ \t]*\*[ \t]*(?P<imag2>{_REAL})          # I*3
        | (?P<imag1>{_REAL})?[ \t]*\*?[ \t]*[iIjJ]        # 3*I, 3I, I, 3/4*I
          (?:[ \t]*/[ \t]*(?P<imag_den>{_NUM}))?          # 3*I/4, I/2 (as sympy prints)
        | (?P<real>{_REAL})                                # 3, 7/2, 1.5e3
        )[ \t]*""",
    re.VERBOSE | re.ASCII,
)


def _decimal_to_fraction(text: str) -> Fraction:
    mantissa, _, exponent = text.lower().partition("e")
    if exponent and abs(int(exponent)) > _MAX_EXPONENT:
        raise InputError(f"exponent too large in {_short(text)} (at most {_MAX_EXPONENT})")
    # Through Decimal: exact, and free of Python's 4300-digit cap on int(str) (the length is bounded above).
    return Fraction(Decimal(mantissa)) * Fraction(10) ** int(exponent or 0)


def _real_to_fraction(text: str, whole: str) -> Fraction:
    num, _, den = text.partition("/")
    value = _decimal_to_fraction(num)
    if den:
        d = _decimal_to_fraction(den)
        if d == 0:
            raise InputError(f"division by zero in {whole!r}")
        value /= d
    return value


#: A real decimal without exponent ("-3.25", "7", ".5"): the common case, read without the general grammar.
_PLAIN = re.compile(r"(?P<sign>[+-]?)(?:(?P<int>[0-9]+)(?:\.(?P<frac>[0-9]*))?|\.(?P<only>[0-9]+))", re.ASCII)


def _parse_string(text: str) -> QI:
    if len(text) > MAX_DIGITS:  # blanks count too: the bound is on what was read, before any work
        _too_long(text)
    s = text.strip(" \t")
    plain = _PLAIN.fullmatch(s) if len(s) <= 4000 else None  # int(str) takes at most 4300 digits
    if plain:
        frac = plain["frac"] or plain["only"] or ""
        value = Fraction(int((plain["int"] or "") + frac or "0"), 10 ** len(frac))
        return QI(-value if plain["sign"] == "-" else value)
    if not s:
        raise InputError("empty number")
    if not s.isascii() or not s.isprintable():
        raise InputError(f"not a Gaussian rational: {text!r}")
    if s[0] not in "+-":
        s = "+" + s
    re_part, im_part, pos, terms = Fraction(0), Fraction(0), 0, 0
    while pos < len(s):
        m = _TERM.match(s, pos)
        if not m or m.end() == pos:
            raise InputError(f"not a Gaussian rational: {text!r}")
        sign = -1 if m["sign"] == "-" else 1
        if m["real"] is not None:
            re_part += sign * _real_to_fraction(m["real"], text)
        else:
            coeff = m["imag1"] or m["imag2"]
            value = _real_to_fraction(coeff, text) if coeff else Fraction(1)
            if m["imag_den"]:
                den = _real_to_fraction(m["imag_den"], text)
                if den == 0:
                    raise InputError(f"division by zero in {text!r}")
                value /= den
            im_part += sign * value
        pos = m.end()
        terms += 1
    if terms > 2:
        raise InputError(f"not a Gaussian rational: {text!r}")
    return QI(re_part, im_part)


def _finite_float(value: float) -> QI:
    if not math.isfinite(value):
        raise InputError(f"not a finite number: {value!r}")
    # The repr of a finite float is always a plain decimal, [-]d.d[e[+-]d], which
    # Fraction reads exactly (and faster than the general grammar).
    return QI(Fraction(repr(float(value))), Fraction(0))


def gaussian(value: object) -> QI:
    """Read ``value`` as an exact element of Q(i).

    Parameters
    ----------
    value : int, Fraction, Decimal, float, complex, str, QI, numpy scalar or sympy number
        Strings may be ``"7/2"``, ``"15.91"``, ``"3+7*I"``, ``"-2.5i"`` or
        ``"1e-3 - 4/3*I"``.  A float is read by its decimal ``repr`` (a numpy
        float by its own shortest ``str``).

    Returns
    -------
    QI

    Raises
    ------
    InputError
        For NaN, infinities, malformed or over-long strings, non-ASCII digits
        and non-numbers (``bool``, containers, ...).

    Examples
    --------
    >>> gaussian("3+7*I")
    QI('3 + 7*I')
    >>> gaussian(0.1)
    QI('1/10')
    >>> gaussian("٣")
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: not a Gaussian rational: '٣'
    """
    if isinstance(value, bool):
        raise InputError(f"not a number: {value!r}")
    if isinstance(value, QI):
        return value
    if isinstance(value, (int, Fraction)):
        return QI(value)
    if isinstance(value, float):
        return _finite_float(value)
    if isinstance(value, complex):
        return QI(_finite_float(value.real).re, _finite_float(value.imag).re)
    if isinstance(value, str):
        return _parse_string(value)
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise InputError(f"not a finite number: {value!r}")
        return _parse_string(str(value)) if len(str(value)) <= MAX_DIGITS else _too_long(value)
    module = type(value).__module__.split(".")[0]
    if module == "numpy":
        return _numpy_scalar(value)
    if module == "sympy":
        return qi_from_sympy(value)
    if isinstance(value, _RationalABC):
        return QI(Fraction(int(value.numerator), int(value.denominator)))
    raise InputError(f"not a number: {_short(value)}")


def _too_long(value: object) -> QI:
    raise InputError(
        f"number too long ({len(str(value))} characters, at most {MAX_DIGITS}: "
        "the exact solve's time grows with the square of the digits)"
    )


def _numpy_scalar(value: object) -> QI:
    kind = getattr(getattr(value, "dtype", None), "kind", None)
    if getattr(value, "ndim", 1) != 0 or kind is None:
        raise InputError(f"not a number: {_short(value)}")
    # ``value`` is a numpy scalar (numpy is not imported here): its dtype kind
    # says which conversion protocol it supports.
    if kind in "iu":
        return QI(int(cast(SupportsIndex, value)))
    if kind == "f":
        if not math.isfinite(float(cast(SupportsFloat, value))):
            raise InputError(f"not a finite number: {value}")
        return _parse_string(str(value))
    if kind == "c":
        return gaussian(complex(cast(SupportsComplex, value)))
    raise InputError(f"not a number: {_short(value)}")


def _short(value: object) -> str:
    """A bounded, escaped rendering of foreign input for an error message."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def positive_rational(value: object, name: str = "value") -> Fraction:
    """Read ``value`` as an exact positive rational (a leg length).

    Examples
    --------
    >>> positive_rational("7/2")
    Fraction(7, 2)
    """
    try:
        z = gaussian(value)
    except InputError as err:
        raise InputError(f"{name}: {err}") from None
    if not z.is_real:
        raise InputError(f"{name} must be real, got {z}")
    if z.re <= 0:
        raise InputError(f"{name} must be positive, got {z}")
    return z.re


#: Decimals with at most this many significant digits come back from their double by ``repr``
#: (DBL_DIG: the double nearest to such a decimal is nearer to it than to any other of that length).
_ROUND_TRIP_DIGITS = 15


def positive_double(value: object, name: str = "value") -> tuple[float, Fraction | None]:
    """``value`` read as a positive rational (:func:`positive_rational`), as the nearest double.

    Returns ``(x, exact)``: ``exact`` is ``None`` when ``x``'s decimal ``repr``
    is the value itself (the double-precision solvers re-solve a doubtful row
    from that ``repr``), else the exact value the double only approximates.

    Raises
    ------
    InputError
        As :func:`positive_rational`, and when the nearest double is zero or infinite.

    Examples
    --------
    >>> positive_double("3.25"), positive_double("1/3")
    ((3.25, None), (0.3333333333333333, Fraction(1, 3)))
    """
    if isinstance(value, str) and len(value) <= 40 and (plain := _PLAIN.fullmatch(value)) and plain["sign"] != "-":
        digits = ((plain["int"] or "") + (plain["frac"] or plain["only"] or "")).lstrip("0")
        if 0 < len(digits) <= _ROUND_TRIP_DIGITS:
            # A validated plain decimal of at most 15 digits: its double's repr is the same number.
            return float(value), None
    exact = positive_rational(value, name)
    x = float(exact) if exact < 1e308 else math.inf
    if not 0 < x < math.inf:
        raise InputError(f"{name}: {_short(value)} has no double-precision value (it under- or overflows)")
    return x, None if Fraction(repr(x)) == exact else exact


def gaussian_to_complex(z: object) -> complex:
    """Nearest double-precision complex number of an exact element of Q(i).

    Each part is rounded correctly (``Fraction.__float__``).

    Examples
    --------
    >>> gaussian_to_complex(QI(Fraction(1, 3), 2))
    (0.3333333333333333+2j)
    """
    q = gaussian(z)
    return complex(float(q.re), float(q.im))


def qi_to_sympy(z: QI) -> sympy.Expr:
    """``z`` as the sympy number ``Rational(re) + Rational(im)*I``."""
    from sympy import I, Rational

    return Rational(z.re.numerator, z.re.denominator) + Rational(z.im.numerator, z.im.denominator) * I


def qi_from_sympy(value: Any) -> QI:
    """A sympy number ``p + q*I`` with rational ``p, q`` as :class:`QI`.

    Raises
    ------
    InputError
        If ``value`` is not a Gaussian rational (a symbol, ``sqrt(2)``, a
        string: strings are read by :func:`rpr3.core.numbers.gaussian`).

    Examples
    --------
    >>> import sympy
    >>> qi_from_sympy(sympy.Rational(1, 2) - 3 * sympy.I)
    QI('1/2 - 3*I')
    """
    import sympy

    if isinstance(value, (str, bytes)):  # text is read by the package's grammar, never by sympy
        raise InputError(f"not a Gaussian rational: {type(value).__name__} (read text with rpr3.core.numbers.gaussian)")
    try:  # strict: numbers only (int, Fraction, ...), nothing parsed
        expr = value if isinstance(value, sympy.Basic) else sympy.sympify(value, strict=True)
    except sympy.SympifyError:
        raise InputError(f"not a Gaussian rational: {type(value).__name__}") from None
    if not isinstance(expr, sympy.Expr) or expr.free_symbols:
        raise InputError(f"not a Gaussian rational: {value}")
    re_part, im_part = expr.as_real_imag()
    if not (re_part.is_Rational and im_part.is_Rational):
        raise InputError(f"not a Gaussian rational: {value}")
    return QI(Fraction(int(re_part.p), int(re_part.q)), Fraction(int(im_part.p), int(im_part.q)))
