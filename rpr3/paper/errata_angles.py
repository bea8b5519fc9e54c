"""The errata checks of the printed angles: the sets ``S`` and the subfigure captions.

A caption entry that lost its ``=`` (``alpha-107.36``) is a ``"missing
symbol"`` when it agrees once the ``=`` is put back.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from decimal import Decimal
from typing import Any

from ..core.angles import degrees_of
from ..core.decimals import DEGREE_DIGITS, format_degrees
from .errata_records import Check
from .errata_rules import classify_decimal, classify_drawn_angle, part_note
from .errata_variety import real_points
from .examples import ANGLE_NAMES, EXAMPLES, FIGURE, LEGS, S_EQ, SECTION
from .matching import lenient_complex, match_printed, posture_distance
from .tikz import direction_of, subfigure_posture

__all__ = ["check_S", "check_captions"]


def _printed_V_I_for(values: Mapping[str, Any], ex: str, posture_index: int, sols: Mapping[str, Any]) -> list[str]:
    points = real_points(sols[ex])
    assign = match_printed(values[ex]["V_I"], points)
    return values[ex]["V_I"][assign.index(posture_index)] if posture_index in assign else []


def _angle_evidence(
    values: Mapping[str, Any], ex: str, j: int, a: int, text: str, true: float, sols: Mapping[str, Any]
) -> str:
    notes = [part_note(f"recomputed {ANGLE_NAMES[a]}", text, true, DEGREE_DIGITS)]
    row = _printed_V_I_for(values, ex, j, sols)
    if row:
        w = lenient_complex(row[a])
        if w is not None:
            notes.append(f"the angle of the paper's own V(I) value {row[a]} is {degrees_of(w):.2f}")
    return "; ".join(n for n in notes if n)


def check_S(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the printed solution sets ``S``, angle by angle.

    Append one :class:`~rpr3.paper.errata_records.Check` per angle to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_S(values, sols, out)
    >>> [c.printed for c in out if c.kind]
    ['95.32', '-63.16']
    """
    cat = "S"
    for ex in EXAMPLES:
        postures = sols[ex].postures
        printed = values[ex]["S"]
        assign = match_printed(printed, postures, posture_distance)
        for k, (row, j) in enumerate(zip(printed, assign)):
            for a, (text, true) in enumerate(zip(row, postures[j].angles)):
                kind = classify_decimal(text, true, DEGREE_DIGITS)
                evidence = "" if kind is None else _angle_evidence(values, ex, j, a, text, true, sols)
                out.append(
                    Check(
                        cat,
                        f"{SECTION[ex]}, {S_EQ[ex]}, S, posture {k + 1}, {ANGLE_NAMES[a]}",
                        text,
                        format_degrees(true),
                        kind,
                        evidence,
                    )
                )


_CAPTION_ENTRY = re.compile(r"\$\\(theta_[abc]|alpha)\s*(=?)\s*([+-]?\d+(?:\.\d+)?)\$")


def _caption_entries(text: str) -> list[tuple[str, bool, str]]:
    """``(name, has '=', number as printed)`` for each angle of a subfigure caption."""
    return [(m.group(1), m.group(2) == "=", m.group(3)) for m in _CAPTION_ENTRY.finditer(text)]


def check_captions(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the angles printed in the captions of the subfigures of Figs. 3 and 4.

    Append one :class:`~rpr3.paper.errata_records.Check` per caption angle to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_captions(values, sols, out)
    >>> len(out)
    24
    """
    cat = "subfigure captions"
    for ex in EXAMPLES:
        postures = sols[ex].postures
        texts = values[ex].get("figure_caption_texts") or [None] * len(values[ex]["figure_captions"])
        for caption, text, fig in zip(values[ex]["figure_captions"], texts, values[ex]["figure_tikz"]):
            j = subfigure_posture(fig, postures)
            entries = _caption_entries(text) if text else [(n, True, c) for n, c in zip(ANGLE_NAMES, caption)]
            sub = f"Fig. {FIGURE[ex]}({fig['subfigure']}) caption"
            for a, (number, true, (name, has_eq, printed_number)) in enumerate(
                zip(caption, postures[j].angles, entries)
            ):
                shown = number
                kind = classify_decimal(number, true, DEGREE_DIGITS)
                evidence = ""
                if not has_eq:
                    shown = f"{name}{printed_number}"
                    as_equal = printed_number.lstrip("-") if printed_number.startswith("-") else printed_number
                    if classify_decimal(printed_number, true, DEGREE_DIGITS) is None:
                        kind, evidence = "missing symbol", f"the '=' after {name} is missing; the value is right"
                    elif classify_decimal(as_equal, true, DEGREE_DIGITS) is None:
                        kind = "missing symbol"
                        evidence = (
                            f"no '=' after {name}: read with '=' for '-', {name} = {as_equal} is the "
                            f"recomputed value, as in {S_EQ[ex]} and the drawn edge at "
                            f"{fig['platform_edges'][0][0]}"
                        )
                elif kind is not None:
                    evidence = _angle_evidence(values, ex, j, a, number, true, sols)
                    drawn = direction_of(fig["leg_angles"][LEGS[a]]) if a < 3 else fig["platform_edges"][0][0]
                    if classify_drawn_angle(drawn, true) is None:
                        evidence += f"; the TikZ of this subfigure draws {name} at {drawn}, the recomputed value"
                    elif Decimal(drawn) == Decimal(number):
                        evidence += f"; the TikZ of this subfigure draws the same {drawn}"
                out.append(
                    Check(
                        cat,
                        f"{sub}, {name}",
                        shown,
                        f"{name}={format_degrees(true)}" if not has_eq else format_degrees(true),
                        kind,
                        evidence,
                    )
                )
