"""The paper's printed values, read from their transcription, and its printed bases checked.

The values are transcribed by hand, typos included, into a JSON file that
ships with the package (``rpr3/data/paper-values.json``, read through
:mod:`importlib.resources`, so it is found in a wheel as in a checkout).
This module reads that file (:func:`load_paper_values`), parses the printed polynomials and complex
numbers as the paper writes them (:func:`parse_printed_polynomial`,
:func:`parse_printed_complex`), and compares a printed polynomial with the
recomputed one, coefficient by coefficient (:func:`compare_polynomials`) and
by its values on the recomputed variety (:func:`max_residual`).

Every other printed number, and the classification of each disagreement, is
the business of :mod:`rpr3.paper.errata`.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib.resources import files
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

import mpmath
import sympy
from sympy import QQ_I, Poly

from ..core.convert import qi_to_mpc
from ..core.ideal import VARIABLE_NAMES, VARIABLES, leading_variable
from ..core.numbers import QI, gaussian, qi_from_sympy, qi_to_sympy
from ..errors import InputError

if TYPE_CHECKING:
    from ..algebra.groebner import Elimination

__all__ = [
    "PAPER_VALUES",
    "MAX_POLYNOMIAL_CHARS",
    "MAX_POLYNOMIAL_DEGREE",
    "MAX_POLYNOMIAL_TERMS",
    "packaged_data",
    "load_paper_values",
    "printed_solution_sets",
    "parse_printed_polynomial",
    "parse_printed_complex",
    "split_printed_complex",
    "CoefficientMismatch",
    "compare_polynomials",
    "max_residual",
    "BasisComparison",
    "compare_basis",
]

#: The file name of the transcription in the package's data folder ``rpr3/data``.
PAPER_VALUES = "paper-values.json"


def packaged_data(name: str) -> Traversable:
    """The data file ``name`` shipped in ``rpr3/data`` (a wheel's copy or a checkout's).

    Examples
    --------
    >>> packaged_data(PAPER_VALUES).name
    'paper-values.json'
    >>> packaged_data(PAPER_VALUES).is_file()
    True
    """
    return files("rpr3").joinpath("data", name)


def load_paper_values(path: str | Path | None = None) -> dict[str, Any]:
    """Read the transcription of the paper's printed values.

    Parameters
    ----------
    path : str or Path, optional
        Another transcription to read; by default the packaged one
        (:func:`packaged_data` of :data:`PAPER_VALUES`).

    Examples
    --------
    >>> values = load_paper_values()
    >>> values["example1"]["S"][0]
    ['60.75', '128.72', '-97.75', '19.18']
    """
    source = packaged_data(PAPER_VALUES) if path is None else Path(path)
    with source.open(encoding="utf-8") as fh:
        return json.load(fh)


def printed_solution_sets(values: Mapping[str, Any]) -> dict[str, tuple[tuple[float, ...], ...]]:
    """The solution sets ``S`` as the paper prints them, slips included, per example.

    Each posture is ``(theta_a, theta_b, theta_c, alpha)`` in degrees, read
    from the transcription ``values`` (:func:`load_paper_values`).

    Examples
    --------
    >>> printed_solution_sets(load_paper_values())["example1"]
    ((60.75, 128.72, -97.75, 19.18), (95.32, 163.3, -63.16, -19.18))
    """
    return {ex: tuple(tuple(float(a) for a in row) for row in values[ex]["S"]) for ex in ("example1", "example2")}


#: Longest printed polynomial parse_printed_polynomial accepts, in characters.
MAX_POLYNOMIAL_CHARS = 20_000
#: Largest exponent of any variable while a polynomial is read (the paper's reach four).
MAX_POLYNOMIAL_DEGREE = 64
#: Most terms of any intermediate polynomial, and of a product's term pairs, while it is read.
MAX_POLYNOMIAL_TERMS = 10_000

_TOKEN = re.compile(
    r"\s*(?:(?P<number>[0-9]+(?:\.[0-9]*)?|\.[0-9]+)|(?P<name>[A-Za-z_][A-Za-z_0-9]*)|(?P<op>\*\*|[-+*/()]))",
    re.ASCII,
)
_Monomial = tuple[int, ...]
_Polynomial = dict[_Monomial, QI]
_ONE: _Monomial = (0,) * len(VARIABLE_NAMES)


class _Reader:
    """A recursive-descent reader of sums of products of numbers, variables, ``I`` and small powers.

    expr := term (("+" | "-") term)*;  term := unary (("*" | "/") unary)*;
    unary := ("+" | "-") unary | power;  power := atom ["**" integer];
    atom := number | variable | "I" | "(" expr ")"   (Python's precedence: -x**2 is -(x**2)).
    Division is by a nonzero constant only.  Numbers go through :func:`rpr3.core.numbers.gaussian`.
    """

    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens: list[tuple[str, str]] = []
        pos = 0
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if not m or m.end() == pos:
                if text[pos:].strip() == "":
                    break
                self.fail()
            kind = m.lastgroup or ""
            self.tokens.append((kind, m[kind]))
            pos = m.end()
        self.k = 0

    def fail(self) -> NoReturn:
        raise InputError(f"not a printed polynomial: {self.text[:60]!r}")

    def peek(self) -> str:
        return self.tokens[self.k][1] if self.k < len(self.tokens) else ""

    def take(self) -> tuple[str, str]:
        if self.k >= len(self.tokens):
            self.fail()
        self.k += 1
        return self.tokens[self.k - 1]

    def read(self) -> _Polynomial:
        value = self.expr()
        if self.k != len(self.tokens):
            self.fail()
        return value

    def expr(self) -> _Polynomial:
        value = self.term()
        while self.peek() in ("+", "-"):
            op = self.take()[1]
            other = self.term()
            value = _add(value, _scale(other, QI(-1)) if op == "-" else other)
        return value

    def term(self) -> _Polynomial:
        value = self.unary()
        while self.peek() in ("*", "/"):
            op = self.take()[1]
            other = self.unary()
            if op == "*":
                value = _multiply(value, other)
            else:
                if set(other) - {_ONE} or not other.get(_ONE):
                    raise InputError(f"not a printed polynomial (division by a non-constant or 0): {self.text[:60]!r}")
                value = _scale(value, 1 / other[_ONE])
        return value

    def unary(self) -> _Polynomial:
        if self.peek() in ("+", "-"):
            sign = self.take()[1]
            value = self.unary()
            return _scale(value, QI(-1)) if sign == "-" else value
        return self.power()

    def power(self) -> _Polynomial:
        base = self.atom()
        if self.peek() != "**":
            return base
        self.take()
        kind, exponent = self.take()
        if kind != "number" or not exponent.isdigit() or len(exponent) > 2 or self.peek() == "**":
            raise InputError(f"not a printed polynomial (powers are literal integers up to 99): {self.text[:60]!r}")
        value: _Polynomial = {_ONE: QI(1)}
        for _ in range(int(exponent)):
            value = _multiply(value, base)
        return value

    def atom(self) -> _Polynomial:
        kind, token = self.take()
        if kind == "number":
            return {_ONE: gaussian(token)}
        if kind == "name":
            if token == "I":
                return {_ONE: QI(0, 1)}
            if token not in VARIABLE_NAMES:
                self.fail()
            return {tuple(int(n == token) for n in VARIABLE_NAMES): QI(1)}
        if token == "(":
            value = self.expr()
            if self.take()[1] != ")":
                self.fail()
            return value
        self.fail()


def _add(a: _Polynomial, b: _Polynomial) -> _Polynomial:
    out = dict(a)
    for m, c in b.items():
        s = out.get(m, QI(0)) + c
        if s:
            out[m] = s
        else:
            out.pop(m, None)
    if len(out) > MAX_POLYNOMIAL_TERMS:
        raise InputError(f"printed polynomial too large (more than {MAX_POLYNOMIAL_TERMS} terms)")
    return out


def _scale(a: _Polynomial, c: QI) -> _Polynomial:
    return {m: v * c for m, v in a.items()}


def _multiply(a: _Polynomial, b: _Polynomial) -> _Polynomial:
    """``a * b``, refused before the work when it would pass the degree or term bounds."""
    if len(a) * len(b) > MAX_POLYNOMIAL_TERMS:
        raise InputError(f"printed polynomial too large (more than {MAX_POLYNOMIAL_TERMS} terms)")
    top = [max((m[i] for m in a), default=0) + max((m[i] for m in b), default=0) for i in range(len(_ONE))]
    if max(top) > MAX_POLYNOMIAL_DEGREE:
        raise InputError(f"printed polynomial of too high a degree (above {MAX_POLYNOMIAL_DEGREE})")
    out: _Polynomial = {}
    for m1, c1 in a.items():
        for m2, c2 in b.items():
            m = tuple(x + y for x, y in zip(m1, m2))
            s = out.get(m, QI(0)) + c1 * c2
            if s:
                out[m] = s
            else:
                out.pop(m, None)
    return out


def parse_printed_polynomial(text: str) -> Poly:
    """A polynomial transcribed from the paper, as a Poly over ``QQ_I``.

    Read by the package's grammar, never by ``sympify``: numbers (through
    :func:`rpr3.core.numbers.gaussian`), the variable names of
    :data:`rpr3.core.variables.VARIABLE_NAMES`, ``I``, ``+ - * /``,
    parentheses and literal integer powers up to 99; every intermediate
    polynomial stays within :data:`MAX_POLYNOMIAL_DEGREE` and
    :data:`MAX_POLYNOMIAL_TERMS`, so no input can take long or exhaust memory.

    Raises
    ------
    InputError
        For any other character, name or power, a bound passed, or text
        longer than :data:`~rpr3.paper.transcription.MAX_POLYNOMIAL_CHARS`.

    Examples
    --------
    >>> parse_printed_polynomial("cisbar_alpha**2 - 213/50*cisbar_alpha + 1").coeffs()
    [1, -213/50, 1]
    >>> parse_printed_polynomial("__import__('os')")
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: not a printed polynomial: "__import__('os')"
    """
    if len(text) > MAX_POLYNOMIAL_CHARS:
        raise InputError(f"not a printed polynomial: {str(text)[:60]!r}")
    terms = _Reader(text).read()
    return Poly.from_dict({m: qi_to_sympy(c) for m, c in terms.items()} or {_ONE: 0}, *VARIABLES, domain=QQ_I)


_DEC = r"\d+(?:\.\d*)?|\.\d+"
_PRINTED_COMPLEX = re.compile(rf"^(?P<re>[+-]?(?:{_DEC}))?(?:(?P<sign>[+-])(?P<im>{_DEC})?i)?$")


def split_printed_complex(text: str) -> tuple[str, str]:
    """The real and imaginary parts of a printed complex number, as decimal strings.

    The digits are kept as printed (``"0.63"`` stays ``"0.63"``), so that a
    comparison can tell a dropped trailing zero from a changed digit.

    Raises
    ------
    InputError
        If ``text`` is not a complex number in the paper's form ``a``,
        ``a+bi``, ``a-i``.

    Examples
    --------
    >>> split_printed_complex("-0.776+0.63i")
    ('-0.776', '+0.63')
    >>> split_printed_complex("0.01-i"), split_printed_complex("1.822")
    (('0.01', '-1'), ('1.822', '0'))
    """
    m = _PRINTED_COMPLEX.match(text.replace(" ", ""))
    if not m or not (m.group("re") or m.group("sign")):
        raise InputError(f"not a complex number as printed: {text!r}")
    real = m.group("re") or "0"
    imag = "0" if not m.group("sign") else m.group("sign") + (m.group("im") or "1")
    return real, imag


def parse_printed_complex(text: str) -> complex:
    """A complex number as the paper prints it: ``"0.944-0.329i"``, ``"0.01-i"``, ``"1.822"``.

    Examples
    --------
    >>> parse_printed_complex("0.01-i")
    (0.01-1j)
    >>> parse_printed_complex("-0.298-0.954")
    Traceback (most recent call last):
    ...
    rpr3.errors.InputError: not a complex number as printed: '-0.298-0.954'
    """
    real, imag = split_printed_complex(text)
    return complex(float(real), float(imag))


@dataclass(frozen=True)
class CoefficientMismatch:
    """One coefficient where a printed polynomial differs from the recomputed one."""

    monomial: str
    printed: str
    recomputed: str


def compare_polynomials(printed: Poly, computed: Poly) -> list[CoefficientMismatch]:
    """Every monomial whose coefficient differs between ``printed`` and ``computed``.

    Examples
    --------
    >>> p = parse_printed_polynomial("cisbar_alpha + 1/3")
    >>> q = parse_printed_polynomial("cisbar_alpha + 1/4")
    >>> compare_polynomials(p, q)
    [CoefficientMismatch(monomial='1', printed='1/3', recomputed='1/4')]
    """
    a, b = dict(printed.terms()), dict(computed.terms())
    out = []
    for monom in sorted(set(a) | set(b), reverse=True):
        ca, cb = a.get(monom, 0), b.get(monom, 0)
        if sympy.expand(ca - cb) != 0:
            term = sympy.Mul(*[v**e for v, e in zip(VARIABLES, monom)])
            out.append(CoefficientMismatch(str(term), str(ca), str(cb)))
    return out


def max_residual(poly: Poly, points: Sequence[Sequence[Any]]) -> float:
    """Largest ``|poly(point)|`` over ``points`` (coordinates in lex order).

    Evaluated in mpmath, so points from
    :attr:`rpr3.algebra.groebner.Elimination.variety_mp` keep their 60 digits.
    """
    worst = mpmath.mpf(0)
    with mpmath.workdps(60):
        terms = [([int(e) for e in monom], qi_to_mpc(qi_from_sympy(c))) for monom, c in poly.terms()]
        for point in points:
            value = mpmath.mpc(0)
            for exps, c in terms:
                term = c
                for v, e in zip(point, exps):
                    if e:
                        term *= mpmath.mpc(v) ** e
                value += term
            worst = max(worst, abs(value))
    return float(worst)


@dataclass(frozen=True)
class BasisComparison:
    """One printed basis element next to the recomputed element with its leading variable.

    Attributes
    ----------
    name : str
        The paper's name, e.g. ``"g7"``.
    variable : str
        The leading variable shared by both elements.
    printed, recomputed : Poly
    mismatches : list of CoefficientMismatch
        Empty when the paper prints the element correctly.
    printed_residual, recomputed_residual : float
        Largest absolute value of each element on the recomputed ``V(I)``.
    """

    name: str
    variable: str
    printed: Poly
    recomputed: Poly
    mismatches: list[CoefficientMismatch]
    printed_residual: float
    recomputed_residual: float


def compare_basis(printed: Mapping[str, str], elimination: Elimination) -> list[BasisComparison]:
    """Compare a printed basis with the recomputed one, element by element, in lex order.

    Elements are paired by their leading variable, so the paper's numbering
    does not have to follow ours.

    Raises
    ------
    InputError
        If the printed and the recomputed basis do not have the same leading variables.

    Examples
    --------
    >>> from rpr3.algebra.groebner import eliminate
    >>> from rpr3.core.ideal import position_ideal
    >>> e = eliminate(position_ideal([2, "7/2", "5/2"]))
    >>> ours = {f"g{k}": str(g) for k, g in enumerate(e.basis.exprs, 1)}
    >>> [(c.name, len(c.mismatches)) for c in compare_basis(ours, e)][-2:]
    [('g7', 0), ('g8', 0)]
    """
    parsed = {}
    for name, text in printed.items():
        p = parse_printed_polynomial(text)
        parsed[leading_variable(p)] = (name, p)
    computed = {leading_variable(g): g for g in elimination.basis.polys}
    if sorted(parsed) != sorted(computed):
        raise InputError(f"printed leading variables {sorted(parsed)} differ from the recomputed ones")
    points = elimination.variety_mp
    out = []
    for var in (v for v in VARIABLE_NAMES if v in computed):
        name, p = parsed[var]
        g = computed[var]
        out.append(
            BasisComparison(
                name, var, p, g, compare_polynomials(p, g), max_residual(p, points), max_residual(g, points)
            )
        )
    return out
