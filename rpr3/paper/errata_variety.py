"""The errata checks of the printed varieties ``V(I_7)``, ``V(I_6)`` and ``V(I)``.

Each ``check_*`` appends one :class:`~rpr3.paper.errata_records.Check` per
printed coordinate to ``out``; printed points are paired with the recomputed
ones by :func:`rpr3.paper.matching.match_printed`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from ..core.angles import degrees_of
from ..core.decimals import format_complex
from ..core.ideal import VARIABLE_NAMES
from .errata_records import Check
from .errata_rules import classify_complex, classify_pair, complex_notes
from .examples import EXAMPLES, SECTION, V_I7_EQ, V_I_EQ
from .matching import lenient_complex, match_printed, point_score

__all__ = ["unit_evidence", "real_points", "check_V_I7", "check_V_I6", "check_V_I"]


def unit_evidence(printed: str, true: Any) -> str:
    """Modulus and argument of a printed coordinate against the recomputed one (both cis values).

    Examples
    --------
    >>> unit_evidence("-0.298-0.954", complex(-0.29846, -0.95442))
    '|printed| = 0.999; arg(printed) = -107.35, arg(recomputed) = -107.37'
    """
    w = lenient_complex(printed)
    if w is None:
        return ""
    note = f"|printed| = {abs(w):.3f}"
    if abs(abs(w) - 1) > 0.002:
        note += ", not on the unit circle"
    return note + f"; arg(printed) = {degrees_of(w):.2f}, arg(recomputed) = {degrees_of(true):.2f}"


def check_V_I7(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the printed roots of the eliminant, ``V(I_7)``.

    Append one :class:`~rpr3.paper.errata_records.Check` per root to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_V_I7(values, sols, out)
    >>> len(out), all(c.agrees for c in out)
    (8, True)
    """
    cat = "V(I_7)"
    for ex in EXAMPLES:
        printed = values[ex]["V_I7"]
        roots = sols[ex].roots
        assign = match_printed([[t] for t in printed], [[r] for r in roots])
        for k, (text, j) in enumerate(zip(printed, assign)):
            z = roots[j]
            kind = classify_complex(text, z)
            evidence = "" if kind is None else "; ".join(complex_notes(text, z) + [unit_evidence(text, z)])
            out.append(
                Check(cat, f"{SECTION[ex]}, {V_I7_EQ[ex]}V(I_7), root {k + 1}", text, format_complex(z), kind, evidence)
            )


def check_V_I6(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the printed pairs ``(cisbar_c, cisbar_alpha)`` of ``V(I_6)``.

    Append one :class:`~rpr3.paper.errata_records.Check` per pair to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_V_I6(values, sols, out)
    >>> sorted({c.kind for c in out if c.kind})
    ['swapped pair']
    """
    cat = "V(I_6)"
    for ex in EXAMPLES:
        printed = values[ex].get("V_I6")
        if not printed:
            continue
        points = sols[ex].elimination.step(6).points

        def score(p: Sequence[str], c: Sequence[Any]) -> tuple[int, float]:
            return min(point_score(p, c), point_score(p, list(reversed(c))))

        assign = match_printed(printed, points, score)
        for k, (pair, j) in enumerate(zip(printed, assign)):
            truth = points[j]
            kind = classify_pair(pair, truth)
            evidence = ""
            if kind == "swapped pair":
                evidence = (
                    f"the recomputed V(I_6) holds ({format_complex(truth[0])}, {format_complex(truth[1])}) "
                    f"as (cisbar_c, cisbar_alpha): the printed entries are in reverse order"
                )
                own = [
                    row
                    for row in values[ex]["V_I"]
                    if classify_complex(row[6], truth[0]) is None and classify_complex(row[7], truth[1]) is None
                ]
                if own:
                    evidence += (
                        f"; the paper's own V(I), {V_I_EQ[ex]}, has cisbar_c = {own[0][6]} and "
                        f"cisbar_alpha = {own[0][7]}"
                    )
            out.append(
                Check(
                    cat,
                    f"{SECTION[ex]}, V(I_6), pair {k + 1}",
                    f"({pair[0]}, {pair[1]})",
                    f"({format_complex(truth[0])}, {format_complex(truth[1])})",
                    kind,
                    evidence,
                )
            )


def real_points(sol: Any) -> list[tuple[Any, ...]]:
    """The 60-digit points of V(I) of the real postures, in the order of ``sol.postures``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> len(real_points(sols["example2"]))
    4
    """
    out = []
    for p in sol.postures:
        out.append(
            min(
                sol.elimination.variety_mp,
                key=lambda q: abs(complex(q[0]) - p.point[0]) + abs(complex(q[3]) - p.point[3]),
            )
        )
    return out


def check_V_I(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the 8 printed coordinates of each real solution in ``V(I)``.

    Append one :class:`~rpr3.paper.errata_records.Check` per coordinate to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_V_I(values, sols, out)
    >>> len(out)
    48
    """
    cat = "V(I)"
    for ex in EXAMPLES:
        printed = values[ex]["V_I"]
        points = real_points(sols[ex])
        assign = match_printed(printed, points)
        for k, (row, j) in enumerate(zip(printed, assign)):
            truth = points[j]
            for v, (text, z) in enumerate(zip(row, truth)):
                kind = classify_complex(text, z)
                notes: list[str] = []
                if kind is not None:
                    partner_var = VARIABLE_NAMES[(v + 4) % 8]
                    partner = row[(v + 4) % 8]
                    pw = lenient_complex(partner)
                    if kind == "missing symbol":
                        notes.append(
                            f"read as {text}i it is the recomputed value, the conjugate of {partner_var} = {partner}"
                        )
                    else:
                        notes += complex_notes(text, z)
                        if pw is not None and classify_complex(format_complex(pw.conjugate()), z) is None:
                            notes.append(
                                f"its partner {partner_var} is printed {partner}, whose conjugate is the "
                                f"recomputed value"
                            )
                        elif pw is not None:
                            notes.append(f"its partner {partner_var} is printed {partner}")
                        notes.append(unit_evidence(text, z))
                out.append(
                    Check(
                        cat,
                        f"{SECTION[ex]}, {V_I_EQ[ex]}, V(I), solution {k + 1}, {VARIABLE_NAMES[v]}",
                        text,
                        format_complex(z),
                        kind,
                        "; ".join(n for n in notes if n),
                    )
                )
