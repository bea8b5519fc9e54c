"""The errata checks of the drawings: Fig. 1, the markers of Fig. 2, the TikZ of Figs. 3 and 4.

Each leg's drawn direction (:func:`rpr3.paper.tikz.direction_of`), and each
platform edge angle, is compared with the recomputed angle rounded to
:data:`~rpr3.core.decimals.DEGREE_DIGITS` decimals (a ``"rounding slip"``
if it is one, as a decimal).  Otherwise it is a ``"drawing slip"``: a stroke
that does not run along its leg's drawn direction (plus its offset of 0 or
+-90 degrees) exactly; a leg direction or edge angle wrong by more than a
rounding slip; a drawn length that is not the leg or edge length; a platform
vertex farther from the recomputed joint than rounding the angles explains
(:func:`rpr3.paper.tikz.vertex_tolerance`); a point of Fig. 1 or a marker of
Fig. 2 that is not where the mathematics puts it.
"""

from __future__ import annotations

from collections.abc import Mapping
from decimal import Decimal
from fractions import Fraction
from typing import Any

import sympy
from sympy import I

from ..algebra.inversion import invert_unit
from ..core.angles import angle_gap, degrees_of
from ..core.convert import rational_to_fraction
from ..core.decimals import COMPLEX_DIGITS, DEGREE_DIGITS, format_complex, format_degrees, format_fixed
from ..core.geometry import PAPER_GEOMETRY
from ..core.numbers import gaussian, gaussian_to_complex
from .errata_records import Check
from .errata_rules import classify_decimal, part_note, worst_kind
from .examples import EXAMPLES, FIGURE, LEGS
from .matching import match_printed
from .tikz import LEG_STROKES, direction_of, mod360_degrees, polar, same_angle, subfigure_posture, vertex_tolerance

__all__ = ["check_figure1", "check_figure2", "check_tikz"]


def check_figure1(values: Mapping[str, Any], out: list[Check]) -> None:
    """Check the points and the circle of Fig. 1 against the inversion in the unit circle.

    Append one :class:`~rpr3.paper.errata_records.Check` per point to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> out = []
    >>> check_figure1(load_paper_values(), out)
    >>> out[-1].where, out[-1].agrees
    ("Fig. 1, point Z'", True)
    """
    cat = "Fig. 1 points"
    fig = values["figure1"]
    pts = {k: sympy.Rational(x) + sympy.Rational(y) * I for k, (x, y) in fig["points"].items()}
    center = sympy.Rational(fig["circle_center"][0]) + sympy.Rational(fig["circle_center"][1]) * I
    radius = sympy.Rational(fig["circle_radius"])

    def show(z: sympy.Expr) -> str:
        re_part, im_part = z.as_real_imag()
        return f"({re_part}, {im_part})"

    def add(where: str, printed: sympy.Expr, true: sympy.Expr, why: str, text: str | None = None) -> None:
        ok = sympy.simplify(printed - true) == 0
        out.append(
            Check(
                cat,
                f"Fig. 1, {where}",
                text or show(printed),
                show(true) if text is None else str(true),
                None if ok else "drawing slip",
                "" if ok else why,
            )
        )

    add("circle radius", radius, sympy.Integer(1), "the caption's circle is the unit circle", fig["circle_radius"])
    add("circle centre", center, sympy.Integer(0), "the unit circle is centred at the origin")
    add("point C", pts["C"], center, "C is the centre of the drawn circle")
    add("point X", pts["X"], center - radius, "X is where the circle meets the real axis on the left")
    add("point Y", pts["Y"], center + radius, "Y is where the circle meets the real axis on the right")
    add("point Z'", pts["Z'"], invert_unit(pts["Z"]), f"Z' must be 1/conj(Z) = {invert_unit(pts['Z'])}")


def check_figure2(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the root markers of Fig. 2 against the roots of the eliminants.

    Append one :class:`~rpr3.paper.errata_records.Check` per marker to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_figure2(values, sols, out)
    >>> len(out)
    8
    """
    cat = "Fig. 2 markers"
    for n, ex in enumerate(EXAMPLES, start=1):
        markers = values[ex]["roots_figure"]
        roots = sols[ex].roots
        texts = [f"{x}{'+' if not y.startswith('-') else ''}{y}i" for x, y in markers]
        assign = match_printed([[t] for t in texts], [[r] for r in roots])
        for k, ((x, y), j) in enumerate(zip(markers, assign)):
            z = complex(roots[j])
            kind = worst_kind(
                [classify_decimal(x, z.real, COMPLEX_DIGITS), classify_decimal(y, z.imag, COMPLEX_DIGITS)]
            )
            r = format_complex(z)
            rx, ry = format_fixed(z.real, COMPLEX_DIGITS), format_fixed(z.imag, COMPLEX_DIGITS)
            out.append(
                Check(
                    cat,
                    f"Fig. 2, example {n}, marker {k + 1}",
                    f"({x}, {y})",
                    f"({rx}, {ry})",
                    None if kind is None else "drawing slip",
                    "" if kind is None else f"the root of the eliminant is {r}",
                )
            )


def check_tikz(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the TikZ of Figs. 3 and 4: leg directions and strokes, lengths and joints, platforms.

    Appends :class:`~rpr3.paper.errata_records.Check` records of the five ``"TikZ ..."``
    categories to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_tikz(values, sols, out)
    >>> sorted({c.kind for c in out if c.kind})
    ['drawing slip', 'rounding slip']
    """
    g = PAPER_GEOMETRY
    base = [gaussian_to_complex(k) for k in g.base]
    for ex in EXAMPLES:
        sol = sols[ex]
        legs = [sympy.Rational(gaussian(s)) for s in values[ex]["legs"]]
        tol = vertex_tolerance(legs, g)
        for fig in values[ex]["figure_tikz"]:
            j = subfigure_posture(fig, sol.postures)
            posture = sol.postures[j]
            sub = f"Fig. {FIGURE[ex]}({fig['subfigure']}) TikZ"
            directions = {}
            # each leg: its drawn direction against the recomputation, its 13 strokes against that direction
            for k, leg in enumerate(LEGS):
                theta = posture.angles[k]
                drawn = fig["leg_angles"][leg]
                direction = directions[leg] = direction_of(drawn)
                kind = classify_decimal(direction, mod360_degrees(direction, theta), DEGREE_DIGITS)
                if kind not in (None, "rounding slip"):
                    kind = "drawing slip"
                evidence = ""
                if kind is not None:
                    evidence = part_note(f"recomputed theta_{leg}", direction, theta, DEGREE_DIGITS)
                    caption = values[ex]["figure_captions"][values[ex]["figure_tikz"].index(fig)][k]
                    if Decimal(caption) == Decimal(direction):
                        evidence += f"; the caption prints the same {caption}"
                out.append(
                    Check(
                        "TikZ leg directions",
                        f"{sub}, leg {leg}, direction",
                        direction,
                        format_degrees(theta),
                        kind,
                        evidence,
                    )
                )
                good = [same_angle(d, Decimal(direction) + off) for d, (_, off) in zip(drawn, LEG_STROKES)]
                for (stroke, off), d, ok in zip(LEG_STROKES, drawn, good):
                    expected = Decimal(direction) + off
                    expected += 360 * round((Decimal(d) - expected) / 360)
                    evidence = ""
                    if not ok:
                        should = f"at {direction} {off:+d} = {format_fixed(expected)}" if off else "along it too"
                        evidence = (
                            f"the other {sum(good)} strokes draw leg {leg} at {direction}, so this one runs "
                            f"{should}; drawn {d}, off by "
                            f"{angle_gap(d, expected):.2f} degrees (recomputed theta_{leg} = {theta:.4f})"
                        )
                    out.append(
                        Check(
                            "TikZ leg strokes",
                            f"{sub}, leg {leg}, {stroke}",
                            d,
                            format_fixed(expected),
                            None if ok else "drawing slip",
                            evidence,
                        )
                    )
            # leg lengths, joint circles, base positions
            cat = "TikZ leg lengths and joints"
            for k, leg in enumerate(LEGS):
                info = fig["leg_lengths"][leg]
                total = sum(Fraction(Decimal(t.strip())) for t in info["drawn_total"].split("+"))
                s = rational_to_fraction(legs[k])
                out.append(
                    Check(
                        cat,
                        f"{sub}, leg {leg}, drawn length",
                        info["drawn_total"],
                        str(s),
                        None if total == s else "drawing slip",
                        "" if total == s else f"the leg is {s} long; the drawing adds up to {total}",
                    )
                )
                angle, radius, shift = polar(info["circle"])
                ok = same_angle(angle, Decimal(directions[leg]))
                out.append(
                    Check(
                        cat,
                        f"{sub}, joint O_{leg}, angle",
                        angle,
                        directions[leg],
                        None if ok else "drawing slip",
                        "" if ok else f"leg {leg} is drawn at {directions[leg]}",
                    )
                )
                ok = Fraction(Decimal(radius)) == s
                out.append(
                    Check(
                        cat,
                        f"{sub}, joint O_{leg}, radius",
                        radius,
                        str(s),
                        None if ok else "drawing slip",
                        "" if ok else f"the leg is {s} long",
                    )
                )
                if shift is not None:
                    x, y = (Decimal(t) for t in shift.strip("()").split(","))
                    ok = complex(float(x), float(y)) == base[k]
                    out.append(
                        Check(
                            cat,
                            f"{sub}, base joint {leg.upper()} (scope shift)",
                            shift,
                            f"({base[k].real:g},{base[k].imag:g})",
                            None if ok else "drawing slip",
                            "" if ok else f"the base joint is at {base[k]}",
                        )
                    )
            # platform polygon against the recomputed joints
            cat = "TikZ platform polygons"
            joints = list(posture.platform)
            for v, (x, y) in enumerate(fig["platform_polygon"]):
                w = complex(float(x), float(y))
                k = min(range(3), key=lambda i: abs(joints[i] - w))
                dist = abs(joints[k] - w)
                ok = dist <= tol[k]
                out.append(
                    Check(
                        cat,
                        f"{sub}, platform polygon, vertex {v + 1} (O_{LEGS[k]})",
                        f"({x}, {y})",
                        f"({joints[k].real:.7f}, {joints[k].imag:.7f})",
                        None if ok else "drawing slip",
                        ""
                        if ok
                        else f"|drawn - recomputed| = {dist:.1e} > {tol[k]:.1e}, more than "
                        f"rounding the angles explains",
                    )
                )
            # platform edges from O_a
            cat = "TikZ platform edges"
            angle, radius, _ = polar(fig["platform_edges_from"])
            ok = same_angle(angle, Decimal(directions["a"]))
            out.append(
                Check(
                    cat,
                    f"{sub}, edges start at O_a, angle",
                    angle,
                    directions["a"],
                    None if ok else "drawing slip",
                    "" if ok else f"leg a is drawn at {directions['a']}",
                )
            )
            s = rational_to_fraction(legs[0])
            ok = Fraction(Decimal(radius)) == s
            out.append(
                Check(
                    cat,
                    f"{sub}, edges start at O_a, radius",
                    radius,
                    str(s),
                    None if ok else "drawing slip",
                    "" if ok else f"leg a is {s} long",
                )
            )
            for (edge_angle, length), (name, p) in zip(fig["platform_edges"], (("b", g.p_ab), ("c", g.p_ac))):
                edge_direction = mod360_degrees(edge_angle, posture.alpha + degrees_of(gaussian_to_complex(p)))
                kind = classify_decimal(edge_angle, edge_direction, DEGREE_DIGITS)
                kind = None if kind is None else "drawing slip"
                out.append(
                    Check(
                        cat,
                        f"{sub}, edge O_a O_{name}, angle",
                        edge_angle,
                        format_degrees(edge_direction),
                        kind,
                        "" if kind is None else f"recomputed alpha = {posture.alpha:.4f}",
                    )
                )
                true_len = sympy.Abs(p)
                ok = Fraction(Decimal(length)) == rational_to_fraction(true_len)
                out.append(
                    Check(
                        cat,
                        f"{sub}, edge O_a O_{name}, length",
                        length,
                        str(true_len),
                        None if ok else "drawing slip",
                        "" if ok else f"|{name} - a| = {true_len}",
                    )
                )
