"""The one boundary where exact numbers change representation.

The package holds Gaussian rationals as :class:`~rpr3.core.numbers.QI`
(``Fraction`` parts), univariate polynomials over Q(i) as
:class:`~rpr3.algebra.gausspoly.GaussPoly` (two ``flint.fmpq_poly``), and hands
sympy (``QQ_I``, ``Rational``), python-flint (``fmpq``, ``acb``) and mpmath
values to the libraries that need them.  Every conversion between these lives
here, except reading and writing sympy numbers, which belongs to the grammar
of :class:`~rpr3.core.numbers.QI` itself (``qi_from_sympy``, ``qi_to_sympy``
and the ``_sympy_`` protocol, in :mod:`rpr3.core.numbers`); sympy and mpmath are imported only inside the functions that
produce or read their objects, so that importing this module stays cheap.

Examples
--------
>>> from rpr3.core.numbers import QI
>>> qi_to_fmpq(QI(1, -2))
(1, -2)
>>> qi_from_fmpq(*qi_to_fmpq(QI(1, -2)))
QI('1 - 2*I')
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import TYPE_CHECKING, Any

from flint import acb, arb, fmpq, fmpq_poly

from ..errors import InputError
from .numbers import QI, qi_from_sympy

if TYPE_CHECKING:  # pragma: no cover
    pass

__all__ = [
    "fraction_to_fmpq",
    "fmpq_to_fraction",
    "qi_to_fmpq",
    "qi_from_fmpq",
    "qi_to_acb",
    "qi_to_mpc",
    "fmpq_pair_to_qq_i",
    "qq_i_to_fmpq_pair",
    "rational_to_fraction",
    "qq_poly_to_fmpq_poly",
]


def fraction_to_fmpq(x: Fraction | int) -> fmpq:
    """``Fraction`` (or ``int``) to ``flint.fmpq``, exactly."""
    x = Fraction(x)
    return fmpq(x.numerator, x.denominator)


def fmpq_to_fraction(x: fmpq) -> Fraction:
    """``flint.fmpq`` to ``Fraction``, exactly."""
    return Fraction(int(x.p), int(x.q))


def qi_to_fmpq(z: QI) -> tuple[fmpq, fmpq]:
    """Real and imaginary parts of ``z`` as ``fmpq``."""
    return fraction_to_fmpq(z.re), fraction_to_fmpq(z.im)


def qi_from_fmpq(re: fmpq, im: fmpq) -> QI:
    """The :class:`QI` with parts ``re``, ``im`` (``fmpq``)."""
    return QI(fmpq_to_fraction(re), fmpq_to_fraction(im))


def qi_to_acb(z: QI | tuple[fmpq, fmpq]) -> acb:
    """A ball containing ``z`` at the current ``flint.ctx.prec``."""
    re, im = qi_to_fmpq(z) if isinstance(z, QI) else z
    return acb(arb(re), arb(im))


def qi_to_mpc(z: QI) -> Any:
    """``z`` as an mpmath complex at the current working precision."""
    import mpmath

    return mpmath.mpc(mpmath.mpf(z.re.numerator) / z.re.denominator, mpmath.mpf(z.im.numerator) / z.im.denominator)


def fmpq_pair_to_qq_i(pairs: Sequence[tuple[fmpq, fmpq]]) -> list[Any]:
    """``(re, im)`` pairs as sympy ``QQ_I`` elements, in the same order."""
    from sympy import QQ_I

    return [QQ_I.new(a, b) for a, b in pairs]


def qq_i_to_fmpq_pair(value: Any) -> tuple[fmpq, fmpq]:
    """A sympy ``QQ_I`` element (or any Gaussian-rational sympy number) as ``(re, im)``."""
    from sympy import QQ_I

    if hasattr(value, "x") and hasattr(value, "y"):  # a QQ_I element
        re, im = value.x, value.y
        return fmpq(int(re.numerator), int(re.denominator)), fmpq(int(im.numerator), int(im.denominator))
    return qi_to_fmpq(qi_from_sympy(QQ_I.to_sympy(QQ_I.convert(value))))


def rational_to_fraction(value: Any) -> Fraction:
    """A rational number in any form sympy reads (``"3/7"``, ``"0.5"``, ``int``, sympy ``Rational``) as ``Fraction``.

    Examples
    --------
    >>> rational_to_fraction("-254163/8063"), rational_to_fraction("0.5")
    (Fraction(-254163, 8063), Fraction(1, 2))
    """
    z = value if isinstance(value, QI) else qi_from_sympy(value) if type(value).__module__.startswith("sympy") else None
    if z is None:
        from .numbers import gaussian  # the package's grammar, never sympify

        z = gaussian(value)
    if not z.is_real:
        raise InputError(f"not a real fraction: {z}")
    return z.re


def qq_poly_to_fmpq_poly(poly: Any) -> fmpq_poly:
    """A univariate sympy ``Poly`` over ``QQ`` (or ``ZZ``) as ``flint.fmpq_poly``, exactly.

    Examples
    --------
    >>> import sympy
    >>> x = sympy.Symbol("x")
    >>> qq_poly_to_fmpq_poly(sympy.Poly(x**2 / 3 - 2, x))
    1/3*x^2 + (-2)
    """
    return fmpq_poly([fmpq(int(c.p), int(c.q)) for c in reversed(poly.all_coeffs())])
