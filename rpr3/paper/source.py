"""The LaTeX source behind each slip: quoted lines of the paper's ``.tex``.

The book cannot read the paper's source when it is built elsewhere, so the
transcription stores, for every erratum and every slip in the prose (keyed
by its ``where``), the line number and an excerpt of that line
(``source_lines`` in the paper values). :func:`source_line` reads one back;
:func:`check_source_lines` compares them all with the ``.tex`` when it is at
hand (the tests do, when it is present).

Examples
--------
>>> from rpr3.paper.transcription import load_paper_values
>>> values = load_paper_values()
>>> line = source_line(values, "Appendix A, g7, coefficient of cisbar_alpha (real part)")
>>> line.number, line.text
(715, '-\\\\frac{254163}{8063}')
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["SourceLine", "check_source_lines", "source_line"]


@dataclass(frozen=True)
class SourceLine:
    """An excerpt of one line of the paper's LaTeX source.

    Attributes
    ----------
    number : int
        The line number in the ``.tex`` file, from 1.
    text : str
        The excerpt, character for character as in the source.
    """

    number: int
    text: str

    def markdown(self) -> str:
        r"""The excerpt as inline code with its line number, for a table cell.

        Examples
        --------
        >>> SourceLine(67, r"\caption{Power of a point}").markdown()
        'l. 67: `\\caption{Power of a point}`'
        """
        return f"l. {self.number}: `{self.text}`"


def source_line(values: Mapping[str, Any], where: str) -> SourceLine:
    """The quoted source line of the slip at ``where``.

    Raises
    ------
    KeyError
        If the transcription quotes no line for ``where``.
    """
    entry = values["source_lines"][where]
    return SourceLine(int(entry["line"]), str(entry["text"]))


def check_source_lines(values: Mapping[str, Any], tex: str | Path) -> list[str]:
    """Every stored excerpt that is not part of its line in ``tex``; empty when all are.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> tex = pathlib.Path(tempfile.mkdtemp()) / "paper.tex"
    >>> _ = tex.write_text("a\\nx = 1\\n")
    >>> check_source_lines({"source_lines": {"eq": {"line": 2, "text": "x = 1"}}}, tex)
    []
    >>> check_source_lines({"source_lines": {"eq": {"line": 1, "text": "x = 1"}}}, tex)
    ["eq: line 1 does not contain 'x = 1'"]
    """
    lines = Path(tex).read_text(encoding="utf-8").splitlines()
    problems = []
    for where in values["source_lines"]:
        quoted = source_line(values, where)
        if not (1 <= quoted.number <= len(lines)) or quoted.text not in lines[quoted.number - 1]:
            problems.append(f"{where}: line {quoted.number} does not contain {quoted.text!r}")
    return problems
