"""How the book shows numbers, polynomials and tables.

Numbers are shown at the paper's precision: :data:`COMPLEX_DIGITS` decimals
for each part of a complex number, :data:`DEGREE_DIGITS` for an angle in
degrees.  Rounding is decimal and exact: a value (a float, a 60-digit mpmath
number, an exact sympy number, a decimal string) is read as a
:class:`~decimal.Decimal` of 30 significant digits, then rounded half to even
(:func:`round_decimal`).  So a value computed to 60 digits is rounded as
itself, not as the nearest double, and a tie such as ``"0.125"`` goes to the
even digit; ``-0.000`` is never shown.  A complex number whose imaginary part
rounds to zero is shown as a real number, as the paper prints ``0.549``.

Polynomials in the eight variables of :mod:`rpr3.core.ideal` are typeset in lex
order with :data:`VARIABLE_LATEX` (:func:`latex`, :func:`latex_terms`,
:func:`latex_aligned`); :func:`markdown_table` builds the tables of the
chapters and :func:`myst_markup` turns the plain names of the errata
(``cisbar_alpha``, ``V(I_7)``) into inline math.

Examples
--------
>>> format_complex(0.94446895 - 0.32860068j), format_degrees(-63.1651269251)
('0.944-0.329i', '-63.17')
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from decimal import ROUND_HALF_EVEN, Decimal
from fractions import Fraction
from typing import Any

import mpmath
import sympy

from ..core.ideal import VARIABLE_NAMES, as_poly

__all__ = [
    "COMPLEX_DIGITS",
    "DEGREE_DIGITS",
    "VARIABLE_LATEX",
    "to_decimal",
    "round_decimal",
    "format_fixed",
    "format_complex",
    "format_degrees",
    "latex_terms",
    "latex",
    "latex_aligned",
    "latex_width",
    "myst_markup",
    "markdown_table",
]

#: Decimals the paper prints for each part of a complex number.
COMPLEX_DIGITS = 3
#: Decimals the paper prints for an angle in degrees.
DEGREE_DIGITS = 2

#: LaTeX for the eight variables, in lex order, as the book typesets them.
VARIABLE_LATEX: dict[str, str] = {
    # braces make each variable one atom, so MathJax keeps the spaces around a following sign
    name: (r"{\overline{\operatorname{cis}}_{%s}}" if name.startswith("cisbar") else r"{\operatorname{cis}_{%s}}")
    % (r"\alpha" if name.endswith("alpha") else name[-1])
    for name in VARIABLE_NAMES
}


# --- numbers ---------------------------------------------------------------------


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


# --- polynomials -------------------------------------------------------------------


def latex_terms(poly: sympy.Expr | sympy.Poly) -> list[str]:
    r"""LaTeX of each term of ``poly``, in lex order, signs included (the first without ``+``).

    A coefficient that is a sum (a Gaussian rational with both parts) is put
    in parentheses before its monomial, as in the paper's appendices;
    variables are written with ``\operatorname{cis}`` (:data:`VARIABLE_LATEX`)
    and ``i`` upright.

    Examples
    --------
    >>> from rpr3.core.ideal import VARIABLES
    >>> terms = latex_terms(VARIABLES[0] + (1 - sympy.I / 2) * VARIABLES[-1] - 3)
    >>> terms[0], terms[2]
    ('{\\operatorname{cis}_{a}}', '-3')
    >>> terms[1]
    '+\\left(1 - \\frac{\\mathrm{i}}{2}\\right) {\\overline{\\operatorname{cis}}_{\\alpha}}'
    """
    out: list[str] = []
    for monom, coeff in as_poly(poly).terms():
        mono = " ".join(
            VARIABLE_LATEX[name] + (f"^{{{e}}}" if e > 1 else "") for name, e in zip(VARIABLE_NAMES, monom) if e
        )
        c = coeff
        if not mono:
            term = sympy.latex(c, imaginary_unit="ri")
        elif c == 1:
            term = mono
        elif c == -1:
            term = "-" + mono
        elif isinstance(c, sympy.Add):
            term = r"\left(" + sympy.latex(c, imaginary_unit="ri") + r"\right) " + mono
        else:
            term = sympy.latex(c, imaginary_unit="ri") + " " + mono
        out.append(term if not out or term.startswith("-") else "+" + term)
    return out or ["0"]


def _spaced(term: str) -> str:
    """``'+x'`` -> ``'+ x'``, ``'- \\frac..'`` -> ``'- \\frac..'``."""
    return term[0] + " " + term[1:].lstrip()


def latex(poly: sympy.Expr | sympy.Poly) -> str:
    r"""LaTeX of a polynomial in the eight variables, terms in lex order (:func:`latex_terms`).

    Examples
    --------
    >>> from rpr3.core.ideal import VARIABLES
    >>> latex(VARIABLES[-1] ** 2 - sympy.Rational(213, 50) * VARIABLES[-1] + 1)
    '{\\overline{\\operatorname{cis}}_{\\alpha}}^{2} - \\frac{213}{50} {\\overline{\\operatorname{cis}}_{\\alpha}} + 1'
    """
    terms = latex_terms(poly)
    return terms[0] + "".join(" " + _spaced(t) for t in terms[1:])


_FRAC = re.compile(r"\\frac\{([^{}]*)\}\{([^{}]*)\}")
_SCRIPT = re.compile(r"\^\{?[0-9]+\}?")
_COMMAND = re.compile(r"\\(left|right|operatorname|overline|mathrm|quad)\b")
_GREEK = re.compile(r"\\[a-zA-Z]+")


def latex_width(term: str) -> int:
    r"""Rough rendered width of a LaTeX term, in characters of body text.

    A fraction counts as its wider part, an exponent as one character, a
    Greek letter as one; spacing, braces and layout commands count nothing.
    Good enough to break polynomials into lines of similar length.

    Examples
    --------
    >>> latex_width(r"+\left(-\frac{14080}{2017} + \frac{2880}{2017} \mathrm{i}\right) x^{3}")
    17
    >>> latex_width(r"{\overline{\operatorname{cis}}_{\alpha}}")
    4
    """
    while _FRAC.search(term):
        term = _FRAC.sub(lambda m: max(m.group(1), m.group(2), key=len), term)
    term = _SCRIPT.sub("^", _COMMAND.sub("", term))
    term = _GREEK.sub("a", term)
    return sum(1 for ch in term if not ch.isspace() and ch not in "{}_&")


def latex_aligned(lhs: str, poly: sympy.Expr | sympy.Poly, max_width: int = 40) -> str:
    r"""``lhs = poly`` as a LaTeX ``aligned`` block, lines about ``max_width`` wide.

    Terms fill a line while its :func:`latex_width` stays within
    ``max_width`` (a line holds at least one term), so every polynomial of a
    basis is laid out alike: short ones on one line, long Gaussian-rational
    coefficients a few terms to a line.

    Examples
    --------
    >>> from rpr3.core.ideal import VARIABLES
    >>> print(latex_aligned("g", VARIABLES[0] + VARIABLES[-1]))
    \begin{aligned}g &= {\operatorname{cis}_{a}} + {\overline{\operatorname{cis}}_{\alpha}}\end{aligned}
    >>> print(latex_aligned("g", VARIABLES[0] + VARIABLES[-1], max_width=4))
    \begin{aligned}g &= {\operatorname{cis}_{a}}\\
      &\quad + {\overline{\operatorname{cis}}_{\alpha}}\end{aligned}
    """
    lines: list[list[str]] = []
    width = 0
    for term in latex_terms(poly):
        w = latex_width(term)
        if lines and width + w <= max_width:
            lines[-1].append(term)
            width += w
        else:
            lines.append([term])
            width = w
    text = [lines[0][0] + "".join(" " + _spaced(t) for t in lines[0][1:])]
    text += [r"&\quad " + " ".join(_spaced(t) for t in line) for line in lines[1:]]
    return r"\begin{aligned}" + f"{lhs} &= " + "\\\\\n  ".join(text) + r"\end{aligned}"


# --- tables and plain text ---------------------------------------------------------

_MARKUP = [
    (
        re.compile(r"\bcisbar_(alpha|a|b|c)(?:\^(\d))?"),
        lambda m: (
            r"\overline{\operatorname{cis}}_"
            + ("\\alpha" if m.group(1) == "alpha" else m.group(1))
            + (f"^{m.group(2)}" if m.group(2) else "")
        ),
    ),
    (
        re.compile(r"\bcis_(alpha|a|b|c)\b"),
        lambda m: r"\operatorname{cis}_" + ("\\alpha" if m.group(1) == "alpha" else m.group(1)),
    ),
    (re.compile(r"\btheta_([abc])\b"), lambda m: rf"\theta_{m.group(1)}"),
    (re.compile(r"\balpha\b"), lambda m: r"\alpha"),
    (re.compile(r"\bV\(I(?:_(\d))?\)"), lambda m: r"\mathbf{V}(I" + (f"_{m.group(1)}" if m.group(1) else "") + ")"),
    (
        re.compile(r"<([gh]\d(?:, [gh]\d)*)>"),
        lambda m: r"\langle " + re.sub(r"([gh])(\d)", r"\1_\2", m.group(1)) + r"\rangle",
    ),
    (re.compile(r"\b([IG])_(\d)\b"), lambda m: f"{m.group(1)}_{m.group(2)}"),
    (re.compile(r"\b([gh])(\d)\b"), lambda m: f"{m.group(1)}_{m.group(2)}"),
    (re.compile(r"\b([Os])_([abc])\b"), lambda m: f"{m.group(1)}_{m.group(2)}"),
    (re.compile(r"\b([ld])_(ab|ac)\b"), lambda m: f"{m.group(1)}_{{{m.group(2)}}}"),
]


def _escape_markdown(text: str) -> str:
    for ch in "\\|*_<>[]`$":
        text = text.replace(ch, "\\" + ch)
    return text


def myst_markup(text: Any) -> str:
    r"""Plain text as MyST with inline math.

    The text is written like :mod:`rpr3.paper.errata` writes it (``cisbar_alpha``, ``V(I_7)``, ``g1``).

    The names of the paper become ``$...$`` math; every other Markdown
    special character is escaped, so the result is safe in a table cell.

    Examples
    --------
    >>> print(myst_markup("g7, coefficient of cisbar_alpha^3"))
    $g_7$, coefficient of $\overline{\operatorname{cis}}_\alpha^3$
    >>> print(myst_markup("max |g1| on V(I), <g7, g8>"))
    max \|$g_1$\| on $\mathbf{V}(I)$, $\langle g_7, g_8\rangle$
    """
    text = str(text)
    spans: list[tuple[int, int, str]] = []
    for pattern, repl in _MARKUP:
        for m in pattern.finditer(text):
            if not any(a < m.end() and m.start() < b for a, b, _ in spans):
                spans.append((m.start(), m.end(), repl(m)))
    out, pos = [], 0
    for a, b, math_text in sorted(spans):
        out.append(_escape_markdown(text[pos:a]))
        out.append(f"${math_text}$")
        pos = b
    out.append(_escape_markdown(text[pos:]))
    return "".join(out)


def markdown_table(header: Sequence[Any], rows: Iterable[Sequence[Any]], cell: Callable[[Any], str] = str) -> str:
    r"""A Markdown (MyST) table; the header and every cell are converted by ``cell``.

    Parameters
    ----------
    header : sequence
        The column titles.
    rows : iterable of sequences
        One sequence of cells a row.
    cell : callable, default :class:`str`
        Turns a cell into Markdown: :class:`str` for cells that already are
        Markdown (math, bold), :func:`myst_markup` for plain text.

    Examples
    --------
    >>> print(markdown_table(["x", "y"], [[1, "$a$"]]))
    | x | y |
    |---|---|
    | 1 | $a$ |
    >>> print(markdown_table(["a", "b"], [["|x|", "cis_a"]], cell=myst_markup).splitlines()[2])
    | \|x\| | $\operatorname{cis}_a$ |
    """
    lines = ["| " + " | ".join(map(cell, header)) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(map(cell, row)) + " |" for row in rows]
    return "\n".join(lines)
