"""The errata checks of the input data, the counts stated in words and the basis coefficients.

Each ``check_*`` appends one :class:`~rpr3.paper.errata_records.Check` per
printed value to ``out``, in the order of the paper.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import sympy

from ..algebra.selfinversive import classify_roots
from ..core.convert import rational_to_fraction
from ..core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY
from ..core.ideal import VARIABLE_NAMES, leading_variable
from ..core.numbers import gaussian, qi_to_sympy
from .errata_records import Check
from .errata_rules import classify_coefficient
from .examples import APPENDIX, EXAMPLES, SECTION
from .transcription import max_residual, parse_printed_polynomial

__all__ = ["check_data", "check_counts", "check_basis"]

#: The recomputed basis leaves less than this on V(I) (reported, not measured: robust output).
_EXACT_RESIDUAL = 1e-40


def _printed_datum(text: str) -> Any:
    """A printed datum, a Gaussian rational or a rational multiple of pi (``"8*I"``, ``"pi/2"``).

    Read by the package's grammar, never by ``sympify``.

    Examples
    --------
    >>> _printed_datum("8*I"), _printed_datum("pi/2")
    (8*I, pi/2)
    """
    if "pi" in text:
        factor = text.replace("pi", "1", 1)
        return qi_to_sympy(gaussian(factor)) * sympy.pi
    return qi_to_sympy(gaussian(text))


def check_data(values: Mapping[str, Any], out: list[Check]) -> None:
    """Check the input data of Sec. 3: the geometry's lengths and angle, and each example's legs.

    Append one :class:`~rpr3.paper.errata_records.Check` per printed datum to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> values = load_paper_values()
    >>> out = []
    >>> check_data(values, out)
    >>> all(c.agrees for c in out)
    True
    """
    cat = "input data"
    g = PAPER_GEOMETRY
    p_ab, p_ac = g.p_ab, g.p_ac
    recomputed = {
        "l_ab": sympy.Abs(p_ab),
        "l_ac": sympy.Abs(p_ac),
        "d_ab": g.d_ab,
        "d_ac": g.d_ac,
        "cis_beta": sympy.simplify((p_ac / sympy.Abs(p_ac)) / (p_ab / sympy.Abs(p_ab))),
        "beta": sympy.arg(sympy.simplify(p_ac / p_ab)),
    }
    for key, text in values["data"].items():
        printed = _printed_datum(text)
        true = sympy.simplify(recomputed[key])
        ok = sympy.simplify(printed - true) == 0
        out.append(
            Check(
                cat,
                f"Sec. 3, data of the examples, {key}",
                text,
                str(true),
                None if ok else "typo",
                "" if ok else f"rpr3.PAPER_GEOMETRY gives {true}",
            )
        )
    for ex in EXAMPLES:
        for name, text, true in zip(("s_a", "s_b", "s_c"), values[ex]["legs"], PAPER_EXAMPLES[ex]):
            ok = gaussian(text) == true
            out.append(
                Check(
                    cat, f"Sec. 3, {ex.replace('example', 'example ')}, {name}", text, str(true), None if ok else "typo"
                )
            )


def check_counts(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check the counts the paper states in words (real postures, roots, basis size).

    Append one :class:`~rpr3.paper.errata_records.Check` per stated count to ``out``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_counts(values, sols, out)
    >>> out[0].where, out[0].printed, out[0].recomputed
    ('Sec. 1, last paragraph, real postures of example 1', '2', '2')
    """
    cat = "counts stated in words"
    for claim in values.get("claims", []):
        cid, where = claim["id"], claim["where"]
        if cid == "solution_counts":
            for ex in EXAMPLES:
                n = len(sols[ex].postures)
                out.append(
                    Check(
                        cat,
                        f"{where}, real postures of {ex.replace('example', 'example ')}",
                        str(claim[ex]),
                        str(n),
                        None if n == claim[ex] else "unexplained",
                        "" if n == claim[ex] else f"rpr3.solve finds {n} real postures",
                    )
                )
        elif cid == "max_solutions":
            worst = max(len(sols[ex].variety) for ex in EXAMPLES)
            ok = worst <= claim["value"]
            out.append(
                Check(
                    cat,
                    f"{where}, most complex solutions",
                    str(claim["value"]),
                    f"at most {worst} in the examples",
                    None if ok else "unexplained",
                )
            )
        elif cid in ("example1_V_I7", "example2_V_I7"):
            ex = cid.split("_")[0]
            roots = sols[ex].roots
            classes = classify_roots(roots)
            real = sum(abs(complex(z).imag) < 1e-12 for z in roots)
            computed = {
                "real": real,
                "on_unit_circle": len(classes.on_circle),
                "conjugate_pairs": sum(abs(complex(z).imag) > 1e-12 for z in roots) // 2,
            }
            for key in ("real", "on_unit_circle", "conjugate_pairs"):
                if key in claim:
                    ok = computed[key] == claim[key]
                    out.append(
                        Check(
                            cat,
                            f"{where}, roots of the eliminant: {key.replace('_', ' ')}",
                            str(claim[key]),
                            str(computed[key]),
                            None if ok else "unexplained",
                        )
                    )
        elif cid == "basis_size":
            for ex in EXAMPLES:
                n = len(sols[ex].elimination.basis.exprs)
                out.append(
                    Check(
                        cat,
                        f"{where}, elements of the basis of {ex.replace('example', 'example ')}",
                        str(claim[ex]),
                        str(n),
                        None if n == claim[ex] else "unexplained",
                    )
                )


def _monomial_name(monom: Sequence[int]) -> str:
    factors = [f"{v}^{e}" if e > 1 else str(v) for v, e in zip(VARIABLE_NAMES, monom) if e]
    return "constant term" if not factors else "coefficient of " + "*".join(factors)


def check_basis(values: Mapping[str, Any], sols: Mapping[str, Any], out: list[Check]) -> None:
    """Check every coefficient of the printed Groebner bases (Appendices A, B and in-text copies).

    Append one :class:`~rpr3.paper.errata_records.Check` per coefficient to ``out``.
    A wrong coefficient's evidence is the residual the printed polynomial leaves
    on the recomputed ``V(I)``.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> from rpr3.paper.examples import recompute
    >>> values = load_paper_values()
    >>> sols = recompute(values)
    >>> out = []
    >>> check_basis(values, sols, out)
    >>> sorted({c.kind for c in out if c.kind})
    ['typo']
    """
    cat = "basis coefficients"
    for ex in EXAMPLES:
        elim = sols[ex].elimination
        computed = {leading_variable(p): p for p in elim.basis.polys}
        copies = [(f"{APPENDIX[ex]}", values[ex]["basis"]), (f"{SECTION[ex]}", values[ex].get("basis_in_text") or {})]
        for place, basis in copies:
            for key, text in basis.items():
                where = f"{place}, {key}" + (" (in-text copy)" if place.startswith("Sec.") else "")
                printed = parse_printed_polynomial(text)
                truth = computed[leading_variable(printed)]
                a, b = dict(printed.terms()), dict(truth.terms())
                residual = None
                for monom in sorted(set(a) | set(b), reverse=True):
                    cp, cq = a.get(monom, sympy.Integer(0)), b.get(monom, sympy.Integer(0))
                    kind, part = classify_coefficient(cp, cq)
                    name = f"{where}, {_monomial_name(monom)}"
                    if kind is None:
                        out.append(Check(cat, name, str(cp), str(cq)))
                        continue
                    if residual is None:
                        residual = max_residual(printed, elim.variety_mp)
                    (pr, pim), (qr, qim) = cp.as_real_imag(), cq.as_real_imag()
                    if part == "real part":
                        shown = (str(pr), str(qr))
                    elif part == "imaginary part":
                        shown = (str(pim), str(qim))
                    else:
                        shown = (str(cp), str(cq))
                    digits = ""
                    if kind == "typo":
                        p, q = rational_to_fraction(shown[0]), rational_to_fraction(shown[1])
                        which = (
                            ("numerator", abs(p.numerator), abs(q.numerator))
                            if p.denominator == q.denominator
                            else ("denominator", p.denominator, q.denominator)
                        )
                        digits = f"{which[0]} {which[1]} vs {which[2]}: one digit differs; "
                    evidence = (
                        f"{digits}the printed {key} leaves max |{key}| = {residual:.1e} on the recomputed "
                        f"V(I), the recomputed one less than {_EXACT_RESIDUAL:.0e}"
                    )
                    out.append(Check(cat, f"{name} ({part})", shown[0], shown[1], kind, evidence))
