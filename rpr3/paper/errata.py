"""The paper, checked: every printed number against the recomputation, and its errata.

The printed values are read by :mod:`rpr3.paper.transcription` from their transcription
(``rpr3/data/paper-values.json``); the errata it finds are kept next to it, in
``rpr3/data/errata.json`` (:data:`ERRATA`, read by :func:`load_errata`).

:func:`check_paper` solves the paper's two examples with
:func:`rpr3.certify.postures.solve` (it never solves anything itself) and compares
every printed number with the recomputed value, one category after the other
(:data:`.CATEGORIES`):

- :mod:`rpr3.paper.errata_basis`: the input data, the counts stated in words,
  the Groebner basis coefficients of Appendices A and B and their in-text copies;
- :mod:`rpr3.paper.errata_variety`: ``V(I_7)``, ``V(I_6)``, ``V(I)``;
- :mod:`rpr3.paper.errata_angles`: the sets ``S`` and the subfigure captions;
- :mod:`rpr3.paper.errata_figures`: the points of Fig. 1, the markers of
  Fig. 2, the TikZ coordinates of Figs. 3 and 4 (read by :mod:`rpr3.paper.tikz`).

Each comparison is a :class:`~rpr3.paper.errata_records.Check`; a disagreement
carries an :class:`~rpr3.paper.errata_records.Erratum`, classified by the rules
of :mod:`rpr3.paper.errata_rules` (the first rule that applies wins).  Anything
that fits no rule is ``"unexplained"`` (none is expected; the book asserts so).
Printed points are paired with the recomputed ones they stand for by
:func:`rpr3.paper.matching.match_printed`, whatever order either lists them in.
:func:`write_errata` stores the errata, byte-stable, as JSON; and
:func:`rpr3.paper.conclusions.check_conclusions` checks the paper's qualitative
claims.

This module is the entry point; it also re-exports the names the book's chapters
import from it (:data:`.ERRATUM_KINDS`, :func:`classify_decimal`,
:func:`classify_complex`, :func:`classify_pair`, :func:`match_printed`,
:func:`vertex_tolerance`, :func:`drawn_platform`, :func:`check_conclusions`).

Examples
--------
>>> import pathlib, tempfile
>>> e = Erratum("Eq. (11), S", "95.32", "95.33", "rounding slip", "", "S")
>>> path = pathlib.Path(tempfile.mkdtemp()) / "errata.json"
>>> load_errata(write_errata([e], path)) == [e]
True
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .conclusions import check_conclusions
from .errata_angles import check_captions, check_S
from .errata_basis import check_basis, check_counts, check_data
from .errata_figures import check_figure1, check_figure2, check_tikz
from .errata_records import CATEGORIES, Check, Erratum, PaperCheck
from .errata_rules import ERRATUM_KINDS, classify_complex, classify_decimal, classify_pair
from .errata_variety import check_V_I, check_V_I6, check_V_I7
from .examples import recompute
from .matching import match_printed
from .tikz import drawn_platform, vertex_tolerance
from .transcription import packaged_data

__all__ = [
    "ERRATUM_KINDS",
    "RANKED_KINDS",
    "CATEGORIES",
    "Erratum",
    "Check",
    "PaperCheck",
    "classify_decimal",
    "classify_complex",
    "classify_pair",
    "match_printed",
    "vertex_tolerance",
    "drawn_platform",
    "check_paper",
    "find_errata",
    "ERRATA",
    "write_errata",
    "load_errata",
    "ranked",
    "errata_to_json",
    "check_conclusions",
]


def check_paper(values: Mapping[str, Any], solutions: Mapping[str, Any] | None = None) -> PaperCheck:
    """Compare every printed value of the paper with the recomputation.

    Parameters
    ----------
    values : the transcription, as :func:`rpr3.paper.transcription.load_paper_values` reads it
    solutions : optional ``{"example1": Solution, "example2": Solution}``
        From :func:`rpr3.certify.postures.solve` on the paper's legs; solved here if
        not given.

    Returns
    -------
    PaperCheck
        Every :class:`Check` in the order of :data:`.CATEGORIES`.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> report = check_paper(values, sols)
    >>> len(report.checks), len(report.errata), report.kinds()["unexplained"]
    (613, 22, 0)
    """
    sols = dict(solutions) if solutions is not None else recompute(values)
    out: list[Check] = []
    check_data(values, out)
    check_counts(values, sols, out)
    check_basis(values, sols, out)
    check_V_I7(values, sols, out)
    check_V_I6(values, sols, out)
    check_V_I(values, sols, out)
    check_S(values, sols, out)
    check_captions(values, sols, out)
    check_figure1(values, out)
    check_figure2(values, sols, out)
    check_tikz(values, sols, out)
    assert all(c.category in CATEGORIES and (c.kind is None or c.kind in ERRATUM_KINDS) for c in out)
    return PaperCheck(out, sols)


def find_errata(values: Mapping[str, Any], solutions: Mapping[str, Any] | None = None) -> list[Erratum]:
    """Every printed value that disagrees with the recomputation (see :func:`check_paper`).

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> len(find_errata(values, sols))
    22
    """
    return check_paper(values, solutions).errata


def errata_to_json(errata: Sequence[Erratum]) -> str:
    """The byte-stable JSON text of ``errata``: a list of objects, keys sorted, indent 2, final newline.

    Examples
    --------
    >>> print(errata_to_json([Erratum("Eq. (11)", "95.32", "95.33", "rounding slip", "", "S")]), end="")
    [
      {
        "category": "S",
        "evidence": "",
        "kind": "rounding slip",
        "printed": "95.32",
        "recomputed": "95.33",
        "where": "Eq. (11)"
      }
    ]
    """
    return json.dumps([e.to_dict() for e in errata], indent=2, sort_keys=True, ensure_ascii=False) + "\n"


#: The file name of the packaged errata in ``rpr3/data`` (see :func:`~rpr3.paper.transcription.packaged_data`).
ERRATA = "errata.json"


#: The order of the book's errata table; slips that change a value's digits or
#: structure first (a typo, a sign, a swapped pair, a lost symbol), then the
#: noise: rounding in the last digit, then strokes of a drawing.
RANKED_KINDS = ("unexplained", "typo", "sign slip", "swapped pair", "missing symbol", "rounding slip", "drawing slip")


def ranked(errata: Sequence[Erratum]) -> list[Erratum]:
    """``errata`` in the order of :data:`RANKED_KINDS`, the paper's order within a kind.

    Examples
    --------
    >>> errata = ranked(load_errata())
    >>> errata[0].kind, errata[-1].kind
    ('typo', 'drawing slip')
    """
    return sorted(errata, key=lambda e: RANKED_KINDS.index(e.kind))


def write_errata(errata: Sequence[Erratum], path: str | Path) -> Path:
    """Write ``errata`` to ``path`` (UTF-8) as :func:`errata_to_json` formats them.

    There is no default: an installed package may be read-only, so the caller
    names the file (in a checkout, ``rpr3/data/errata.json`` is the packaged copy).
    """
    path = Path(path)
    path.write_text(errata_to_json(errata), encoding="utf-8")
    return path


def load_errata(path: str | Path | None = None) -> list[Erratum]:
    """Read back a file written by :func:`write_errata`; by default the packaged errata.

    Examples
    --------
    >>> errata = load_errata()
    >>> len(errata), errata[0].kind in ERRATUM_KINDS
    (22, True)
    """
    source = packaged_data(ERRATA) if path is None else Path(path)
    with source.open(encoding="utf-8") as fh:
        return [Erratum(**item) for item in json.load(fh)]
