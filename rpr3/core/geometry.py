"""The geometry of a 3-RPR manipulator: base joints, platform joints, legs.

Base joints ``A, B, C`` are fixed in the Gauss plane.  Platform joints
``a, b, c`` are given in the platform's own frame; a pose of the platform is
its orientation ``cis_alpha`` and the position of ``O_a``, so that the
platform joints sit at ``O_k = O_a + (k - a) * cis_alpha``.  Leg ``k`` runs
from base joint ``K`` to ``O_k`` with length ``s_k``.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import sympy
from sympy import I, Rational, conjugate, expand

from .numbers import InputError, MAX_DIGITS, gaussian, positive_rational

__all__ = [
    "Geometry",
    "PAPER_GEOMETRY",
    "PAPER_EXAMPLES",
    "GEOMETRIES",
    "geometry_by_name",
    "geometry_from_dict",
    "load_geometry",
    "parse_legs",
]

_BASE_KEYS = ("A", "B", "C")
_PLATFORM_KEYS = ("a", "b", "c")
#: Refuse geometry files larger than this before parsing them.
MAX_GEOMETRY_FILE_BYTES = 4096


def _cross(u: sympy.Expr, v: sympy.Expr) -> sympy.Expr:
    """Imaginary part of ``conj(u) * v``: zero iff ``u`` and ``v`` are parallel."""
    return sympy.im(expand(conjugate(u) * v))


@dataclass(frozen=True)
class Geometry:
    """Base joints ``A, B, C`` and platform joints ``a, b, c`` in Q(i).

    Parameters
    ----------
    A, B, C, a, b, c : anything :func:`rpr3.core.numbers.gaussian` reads
        Joint positions; the platform's in its own frame.

    Raises
    ------
    InputError
        If the three base joints, or the three platform joints, coincide or
        are collinear (the position equations then lose their meaning).

    Examples
    --------
    >>> g = Geometry(0, 6, "8*I", 0, 3, "4*I")
    >>> g.d_ab, g.p_ab
    (6, 3)
    """

    A: Any
    B: Any
    C: Any
    a: Any
    b: Any
    c: Any

    def __post_init__(self) -> None:
        for name in _BASE_KEYS + _PLATFORM_KEYS:
            object.__setattr__(self, name, gaussian(getattr(self, name)))
        for label, (p, q, r) in (("base", (self.A, self.B, self.C)),
                                 ("platform", (self.a, self.b, self.c))):
            if p == q or q == r or p == r:
                raise InputError(f"two {label} joints coincide")
            if _cross(q - p, r - p) == 0:
                raise InputError(f"the three {label} joints are collinear")

    @property
    def d_ab(self) -> sympy.Expr:
        """``B - A``, the paper's ``d_ab``."""
        return expand(self.B - self.A)

    @property
    def d_ac(self) -> sympy.Expr:
        """``C - A``, the paper's ``d_ac``."""
        return expand(self.C - self.A)

    @property
    def p_ab(self) -> sympy.Expr:
        """``b - a``, the paper's ``l_ab`` (times ``cis`` of its direction)."""
        return expand(self.b - self.a)

    @property
    def p_ac(self) -> sympy.Expr:
        """``c - a``, the paper's ``l_ac cis_beta``."""
        return expand(self.c - self.a)

    @property
    def base(self) -> tuple[sympy.Expr, sympy.Expr, sympy.Expr]:
        return (self.A, self.B, self.C)

    @property
    def platform(self) -> tuple[sympy.Expr, sympy.Expr, sympy.Expr]:
        return (self.a, self.b, self.c)

    def is_similar(self) -> bool:
        """Whether platform and base are directly similar triangles.

        This is the paper's case (both right triangles with legs 3:4): the
        ratio ``(c-a)/(b-a)`` equals ``(C-A)/(B-A)``.
        """
        return expand(self.p_ac * self.d_ab - self.d_ac * self.p_ab) == 0

    def to_dict(self) -> dict[str, dict[str, str]]:
        """The JSON form read by :func:`geometry_from_dict`."""
        return {
            "base": {k: str(getattr(self, k)) for k in _BASE_KEYS},
            "platform": {k: str(getattr(self, k)) for k in _PLATFORM_KEYS},
        }


#: The paper's manipulator, right triangles A=0, B=6, C=8i and a=0, b=3, c=4i,
#: so l_ab = 3, l_ac = 4, cis_beta = i, d_ab = 6, d_ac = 8i.
PAPER_GEOMETRY = Geometry(A=0, B=6, C=8 * I, a=0, b=3, c=4 * I)

#: The leg lengths (s_a, s_b, s_c) of the paper's two examples.
PAPER_EXAMPLES: dict[str, tuple[sympy.Rational, sympy.Rational, sympy.Rational]] = {
    "example1": (Rational(2), Rational(7, 2), Rational(5, 2)),
    "example2": (Rational(7, 2), Rational(6), Rational(15, 2)),
}

#: Named geometries available to the command line and the book.
GEOMETRIES: dict[str, Geometry] = {"paper": PAPER_GEOMETRY}


def geometry_by_name(name: str) -> Geometry:
    """One of :data:`GEOMETRIES`, e.g. ``"paper"``."""
    try:
        return GEOMETRIES[name]
    except KeyError:
        raise InputError(f"unknown geometry {name!r}; known: {', '.join(GEOMETRIES)}") from None


def geometry_from_dict(data: object) -> Geometry:
    """Build a :class:`Geometry` from ``{"base": {...}, "platform": {...}}``.

    Values must be JSON strings or numbers.  Any missing, extra or
    misspelled key is an error, so a typo is never silently replaced by a
    default.

    Examples
    --------
    >>> geometry_from_dict({"base": {"A": "0", "B": "6", "C": "8*I"},
    ...                     "platform": {"a": "0", "b": "3", "c": "4*I"}}).C
    8*I
    """
    if not isinstance(data, Mapping):
        raise InputError("geometry must be a JSON object with keys 'base' and 'platform'")
    if set(data) != {"base", "platform"}:
        raise InputError(f"geometry keys must be exactly 'base' and 'platform', got {sorted(map(str, data))}")
    values: dict[str, Any] = {}
    for part, keys in (("base", _BASE_KEYS), ("platform", _PLATFORM_KEYS)):
        block = data[part]
        if not isinstance(block, Mapping) or set(block) != set(keys):
            raise InputError(f"'{part}' must be an object with exactly the keys {', '.join(keys)}")
        for k in keys:
            v = block[k]
            if isinstance(v, bool) or not isinstance(v, (str, int, float)):
                raise InputError(f"{part}.{k} must be a number or a string such as \"3+7*I\"")
            try:
                values[k] = gaussian(v)
            except InputError as err:
                raise InputError(f"{part}.{k}: {err}") from None
    return Geometry(**values)


def load_geometry(path: str) -> Geometry:
    """Read a geometry JSON file (see :func:`geometry_from_dict`)."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_GEOMETRY_FILE_BYTES + 1)
    except OSError as err:
        raise InputError(f"cannot read geometry file {path!r}: {err.strerror}") from None
    if len(raw) > MAX_GEOMETRY_FILE_BYTES:
        raise InputError(f"geometry file {path!r} is larger than {MAX_GEOMETRY_FILE_BYTES} bytes")
    try:
        data = json.loads(raw.decode("utf-8"), parse_int=_bounded_int, parse_float=str)
    except (UnicodeDecodeError, json.JSONDecodeError, InputError) as err:
        raise InputError(f"geometry file {path!r} is not valid JSON: {err}") from None
    return geometry_from_dict(data)


def _bounded_int(text: str) -> int:
    if len(text) > MAX_DIGITS:
        raise InputError(f"number too long ({len(text)} digits)")
    return int(text)


def parse_legs(values: Sequence[object]) -> tuple[sympy.Rational, sympy.Rational, sympy.Rational]:
    """Three positive rational leg lengths ``(s_a, s_b, s_c)``.

    Examples
    --------
    >>> parse_legs(["2", "7/2", 2.5])
    (2, 7/2, 5/2)
    """
    if isinstance(values, (str, bytes)) or len(values) != 3:
        raise InputError(f"expected three leg lengths s_a s_b s_c, got {len(values) if not isinstance(values, (str, bytes)) else 1}")
    return tuple(positive_rational(v, f"leg s_{k}") for v, k in zip(values, "abc"))  # type: ignore[return-value]
