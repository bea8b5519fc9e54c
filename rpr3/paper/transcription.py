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
from typing import TYPE_CHECKING, Any

import mpmath
import sympy
from sympy import I, Poly

from ..core.convert import qi_to_mpc
from ..core.ideal import VARIABLE_NAMES, VARIABLES, as_poly, leading_variable
from ..core.numbers import qi_from_sympy
from ..errors import InputError

if TYPE_CHECKING:
    from ..algebra.groebner import Elimination

__all__ = [
    "PAPER_VALUES",
    "MAX_POLYNOMIAL_CHARS",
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

_LOCALS = dict(zip(VARIABLE_NAMES, VARIABLES)) | {"I": I}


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


#: A printed polynomial: digits, the variable names, ``I``, ``+ - * / ( ) .`` and blanks.
_POLY_CHARS = re.compile(r"[0-9A-Za-z_+\-*/(). ]*", re.ASCII)
#: Every power is a small literal integer (no ``2**99**99``).
_BAD_POWER = re.compile(r"\*\*(?!\s*[0-9]{1,2}(?![0-9]|\s*\*\*))")
#: Longest printed polynomial parse_printed_polynomial accepts, in characters.
MAX_POLYNOMIAL_CHARS = 20_000


def parse_printed_polynomial(text: str) -> Poly:
    """A polynomial transcribed from the paper, as a Poly over ``QQ_I``.

    ``text`` is checked before sympy sees it: only digits, the variable
    names of :data:`rpr3.core.variables.VARIABLE_NAMES`, ``I``, arithmetic
    operators, parentheses and small literal powers are allowed, so no
    function can be called and no huge power evaluated.

    Raises
    ------
    InputError
        For any other character, name or power, or text longer than
        :data:`~rpr3.paper.transcription.MAX_POLYNOMIAL_CHARS`.

    Examples
    --------
    >>> parse_printed_polynomial("cisbar_alpha**2 - 213/50*cisbar_alpha + 1").coeffs()
    [1, -213/50, 1]
    >>> parse_printed_polynomial("__import__('os')")
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: not a printed polynomial: "__import__('os')"
    """
    names = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text, re.ASCII))
    if (
        len(text) > MAX_POLYNOMIAL_CHARS
        or not _POLY_CHARS.fullmatch(text)
        or not names <= set(_LOCALS)
        or _BAD_POWER.search(text)
    ):
        raise InputError(f"not a printed polynomial: {text[:60]!r}")
    return as_poly(sympy.sympify(text, locals=_LOCALS, rational=True))


_DEC = r"\d+(?:\.\d*)?|\.\d+"
_PRINTED_COMPLEX = re.compile(rf"^(?P<re>[+-]?(?:{_DEC}))?(?:(?P<sign>[+-])(?P<im>{_DEC})?i)?$")


def split_printed_complex(text: str) -> tuple[str, str]:
    """The real and imaginary parts of a printed complex number, as decimal strings.

    The digits are kept as printed (``"0.63"`` stays ``"0.63"``), so that a
    comparison can tell a dropped trailing zero from a changed digit.

    Raises
    ------
    ValueError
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
        raise ValueError(f"not a complex number as printed: {text!r}")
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
    ValueError: not a complex number as printed: '-0.298-0.954'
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
    ValueError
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
        raise ValueError(f"printed leading variables {sorted(parsed)} differ from the recomputed ones")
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
