"""How the book shows polynomials and tables (numbers are rounded by :mod:`rpr3.core.decimals`).

Polynomials in the eight variables of :mod:`rpr3.core.ideal` are typeset in lex
order with :data:`VARIABLE_LATEX` (:func:`latex`, :func:`latex_terms`,
:func:`latex_aligned`); :func:`markdown_table` builds the tables of the
chapters and :func:`myst_markup` turns the plain names of the errata
(``cisbar_alpha``, ``V(I_7)``) into inline math.

Examples
--------
>>> print(markdown_table(["a", "b"], [[1, 2]]))
| a | b |
|---|---|
| 1 | 2 |
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import sympy

from .._moved import forward
from ..core.ideal import VARIABLE_NAMES, as_poly

__all__ = [
    "VARIABLE_LATEX",
    "latex_terms",
    "latex",
    "latex_aligned",
    "latex_width",
    "myst_markup",
    "markdown_table",
]

#: LaTeX for the eight variables, in lex order, as the book typesets them.
VARIABLE_LATEX: dict[str, str] = {
    # braces make each variable one atom, so MathJax keeps the spaces around a following sign
    name: (r"{\overline{\operatorname{cis}}_{%s}}" if name.startswith("cisbar") else r"{\operatorname{cis}_{%s}}")
    % (r"\alpha" if name.endswith("alpha") else name[-1])
    for name in VARIABLE_NAMES
}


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


def markdown_table(
    header: Sequence[Any],
    rows: Iterable[Sequence[Any]],
    cell: Callable[[Any], str] = str,
    caption: str | None = None,
) -> str:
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
    caption : str, optional
        A caption (MyST Markdown): the table is then wrapped in a ``{table}``
        directive, which numbers it ("Table 3") like a figure.

    Examples
    --------
    >>> print(markdown_table(["x", "y"], [[1, "$a$"]]))
    | x | y |
    |---|---|
    | 1 | $a$ |
    >>> print(markdown_table(["a", "b"], [["|x|", "cis_a"]], cell=myst_markup).splitlines()[2])
    | \|x\| | $\operatorname{cis}_a$ |
    >>> print(markdown_table(["x"], [[1]], caption="One number"))
    ```{table} One number
    | x |
    |---|
    | 1 |
    ```
    """
    lines = ["| " + " | ".join(map(cell, header)) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(map(cell, row)) + " |" for row in rows]
    if caption is not None:
        lines = ["```{table} " + " ".join(caption.split()), *lines, "```"]
    return "\n".join(lines)


#: Names that moved to :mod:`rpr3.core.decimals`; reading one here warns (for one release).
_MOVED = frozenset(
    ("COMPLEX_DIGITS", "DEGREE_DIGITS", "to_decimal", "round_decimal")
    + ("format_fixed", "format_complex", "format_degrees")
)


def __getattr__(name: str) -> Any:
    if name in _MOVED:
        return forward(__name__, "rpr3.core.decimals")(name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
