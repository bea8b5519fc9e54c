"""The geometry of a 3-RPR manipulator: base joints, platform joints, legs.

Base joints ``A, B, C`` are fixed in the Gauss plane.  Platform joints
``a, b, c`` are given in the platform's own frame; a pose of the platform is
its orientation ``cis_alpha`` and the position of ``O_a``, so that the
platform joints sit at ``O_k = O_a + (k - a) * cis_alpha``.  Leg ``k`` runs
from base joint ``K`` to ``O_k`` with length ``s_k``.
"""

from __future__ import annotations

import json
import math
import os
import stat
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from typing import Any

from ..errors import InputError
from .numbers import MAX_DIGITS, QI, gaussian, positive_rational

__all__ = [
    "Geometry",
    "PAPER_GEOMETRY",
    "PAPER_EXAMPLES",
    "GEOMETRIES",
    "geometry_from_dict",
    "load_geometry",
    "read_regular_file",
    "parse_legs",
    "read_json",
    "length_spread",
]

_BASE_KEYS = ("A", "B", "C")
_PLATFORM_KEYS = ("a", "b", "c")
#: Refuse geometry files larger than this before parsing them: room for six joints of
#: :data:`~rpr3.core.numbers.MAX_DIGITS` characters each, as strings with two parts.
MAX_GEOMETRY_FILE_BYTES = 12 * MAX_DIGITS + 4096


@dataclass(frozen=True, init=False)
class Geometry:
    """Base joints ``A, B, C`` and platform joints ``a, b, c`` in Q(i).

    Parameters
    ----------
    A, B, C, a, b, c : anything :func:`rpr3.core.numbers.gaussian` reads
        Joint positions; the platform's in its own frame.

    Raises
    ------
    InputError
        If two base joints, or two platform joints, coincide (the position
        equations then lose their meaning).  Collinear joints are a valid
        manipulator and are accepted.

    Examples
    --------
    >>> g = Geometry(0, 6, "8*I", 0, 3, "4*I")
    >>> g.d_ab, g.p_ab
    (QI('6'), QI('3'))
    >>> Geometry(0, 1, 2, 0, 1, 3).is_collinear()
    (True, True)
    """

    A: QI
    B: QI
    C: QI
    a: QI
    b: QI
    c: QI

    # The constructor accepts anything ``gaussian`` reads, while the fields
    # hold the converted ``QI`` values; so ``__init__`` is written out (the
    # dataclass still generates ``__eq__``, ``__hash__`` and ``__repr__``).
    def __init__(self, A: object, B: object, C: object, a: object, b: object, c: object) -> None:
        for name, value in zip(_BASE_KEYS + _PLATFORM_KEYS, (A, B, C, a, b, c)):
            try:
                object.__setattr__(self, name, gaussian(value))
            except InputError as err:
                raise InputError(f"joint {name}: {err}") from None
        for label, (p, q, r) in (("base", (self.A, self.B, self.C)), ("platform", (self.a, self.b, self.c))):
            if p in (q, r) or q == r:
                raise InputError(f"two {label} joints coincide")

    def is_collinear(self) -> tuple[bool, bool]:
        """Whether the base joints, and the platform joints, lie on one line (exactly)."""
        base, platform = (((q - p).conjugate() * (r - p)).im == 0 for p, q, r in (self.base, self.platform))
        return (base, platform)

    @property
    def d_ab(self) -> QI:
        """``B - A``, the paper's ``d_ab``."""
        return self.B - self.A

    @property
    def d_ac(self) -> QI:
        """``C - A``, the paper's ``d_ac``."""
        return self.C - self.A

    @property
    def p_ab(self) -> QI:
        """``b - a``, the paper's ``l_ab`` (times ``cis`` of its direction)."""
        return self.b - self.a

    @property
    def p_ac(self) -> QI:
        """``c - a``, the paper's ``l_ac cis_beta``."""
        return self.c - self.a

    @property
    def base(self) -> tuple[QI, QI, QI]:
        return (self.A, self.B, self.C)

    @property
    def platform(self) -> tuple[QI, QI, QI]:
        return (self.a, self.b, self.c)

    def scaled(self, factor: object) -> Geometry:
        """The same design with every length multiplied by the positive rational ``factor``."""
        k = positive_rational(factor, "scale factor")
        return Geometry(*(z * k for z in self.base + self.platform))

    def is_similar(self) -> bool:
        """Whether platform and base are directly similar triangles.

        This is the paper's case (both right triangles with legs 3:4): the
        ratio ``(c-a)/(b-a)`` equals ``(C-A)/(B-A)``.
        """
        return self.p_ac * self.d_ab - self.d_ac * self.p_ab == 0

    def to_dict(self) -> dict[str, dict[str, str]]:
        """The JSON form read by :func:`geometry_from_dict`."""
        return {
            "base": {k: str(getattr(self, k)) for k in _BASE_KEYS},
            "platform": {k: str(getattr(self, k)) for k in _PLATFORM_KEYS},
        }


#: The paper's manipulator, right triangles A=0, B=6, C=8i and a=0, b=3, c=4i,
#: so l_ab = 3, l_ac = 4, cis_beta = i, d_ab = 6, d_ac = 8i.
PAPER_GEOMETRY = Geometry(A=0, B=6, C=QI(0, 8), a=0, b=3, c=QI(0, 4))

#: The leg lengths (s_a, s_b, s_c) of the paper's two examples.
PAPER_EXAMPLES: dict[str, tuple[Fraction, Fraction, Fraction]] = {
    "example1": (Fraction(2), Fraction(7, 2), Fraction(5, 2)),
    "example2": (Fraction(7, 2), Fraction(6), Fraction(15, 2)),
}

#: The six-mode design of Gosselin, Sefrioui and Richard (1992), as the
#: literature quotes it (metres): base 0, 15.91, 10i; platform 0, 17.04,
#: 13.236375+16.096707i.  With legs 14.98, 15.38, 12 it has six real postures.
GSR_GEOMETRY = Geometry(A=0, B="15.91", C="10*I", a=0, b="17.04", c="13.236375+16.096707*I")

#: The paper's design and the classical six-mode design by name; every named design, and the one
#: resolver of names, dicts, files and geometries, :func:`rpr3.core.designs.as_geometry`, are in
#: :mod:`rpr3.core.designs`.
GEOMETRIES: dict[str, Geometry] = {"paper": PAPER_GEOMETRY, "gsr": GSR_GEOMETRY}


def geometry_from_dict(data: object) -> Geometry:
    """Build a :class:`Geometry` from ``{"base": {...}, "platform": {...}}``.

    Values must be JSON strings or numbers.  Any missing, extra or
    misspelled key is an error, so a typo is never silently replaced by a
    default.

    Examples
    --------
    >>> geometry_from_dict({"base": {"A": "0", "B": "6", "C": "8*I"},
    ...                     "platform": {"a": "0", "b": "3", "c": "4*I"}}).C
    QI('8*I')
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
                raise InputError(f'{part}.{k} must be a number or a string such as "3+7*I"')
            try:
                values[k] = gaussian(v)
            except InputError as err:
                raise InputError(f"{part}.{k}: {err}") from None
    return Geometry(**values)


def read_regular_file(path: str, limit: int, what: str) -> bytes:
    """At most ``limit + 1`` bytes of the regular file ``path``; a FIFO, device or folder is refused.

    The file is opened without blocking (a FIFO with no writer would wait
    forever) and checked to be a regular file before anything is read.

    Examples
    --------
    >>> read_regular_file("/dev/null", 10, "geometry file")
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: geometry file '/dev/null' is not a regular file (a character device)
    """
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as err:
        raise InputError(f"cannot read {what} {path!r}: {err.strerror or err}") from None
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            kinds = [(stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                     (stat.S_ISDIR, "a folder"), (stat.S_ISSOCK, "a socket")]
            kind = next((name for test, name in kinds if test(mode)), "a special file")
            raise InputError(f"{what} {path!r} is not a regular file ({kind})")
        with os.fdopen(fd, "rb", closefd=False) as fh:
            return fh.read(limit + 1)
    except OSError as err:
        raise InputError(f"cannot read {what} {path!r}: {err.strerror or err}") from None
    finally:
        os.close(fd)


def load_geometry(path: str) -> Geometry:
    """Read a geometry JSON file (see :func:`geometry_from_dict`); a FIFO or device is refused."""
    return geometry_from_json(read_regular_file(path, MAX_GEOMETRY_FILE_BYTES, "geometry file"), repr(path))


def geometry_from_json(raw: bytes | str, source: str = "geometry") -> Geometry:
    """Parse the JSON text of a geometry file (at most :data:`MAX_GEOMETRY_FILE_BYTES`)."""
    return geometry_from_dict(read_json(raw, source, MAX_GEOMETRY_FILE_BYTES))


def read_json(raw: bytes | str, source: str, limit: int, *, unique_keys: bool = False) -> Any:
    """JSON text from outside, bounded: at most ``limit`` bytes, no NaN or infinities, no huge integers.

    Floats stay their decimal text (for :func:`rpr3.core.numbers.gaussian`);
    ``unique_keys`` refuses an object with a key twice.

    Examples
    --------
    >>> read_json('{"x": 0.1}', "example", 100)
    {'x': '0.1'}
    """
    if len(raw) > limit:
        raise InputError(f"{source} is larger than {limit} bytes")
    try:
        text = raw.decode("utf-8") if isinstance(raw, bytes) else raw
        return json.loads(
            text,
            parse_int=_bounded_int,
            parse_float=str,
            parse_constant=_no_constant,
            object_pairs_hook=_unique if unique_keys else None,
        )
    except (UnicodeDecodeError, json.JSONDecodeError, InputError) as err:
        raise InputError(f"{source} is not valid JSON: {_one_line(err)}") from None
    except RecursionError:
        raise InputError(f"{source} is nested too deeply") from None


def _unique(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    keys = [k for k, _ in pairs]
    if len(set(keys)) != len(keys):
        raise InputError(f"key {next(k for k in keys if keys.count(k) > 1)!r:.40} appears twice")
    return dict(pairs)


def _one_line(err: Exception) -> str:
    return str(err).encode("unicode_escape").decode("ascii")[:200]


def _no_constant(name: str) -> object:
    raise InputError(f"{name} is not a number")


def _bounded_int(text: str) -> int:
    if len(text) > MAX_DIGITS:
        raise InputError(f"number too long ({len(text)} digits, at most {MAX_DIGITS})")
    return int(Decimal(text))  # exact, past Python's 4300-digit cap on int(str)


def length_spread(legs: Sequence[Fraction], geometry: Geometry) -> float:
    """Decimal orders of magnitude from the shortest to the longest length of a question.

    The lengths are the legs and the sides of the base and platform
    triangles; a scaled design has the same spread.  The certified solve
    isolates roots whose distances shrink with it (its cost grows about as
    its fourth power), so the command line bounds it.

    Examples
    --------
    >>> round(length_spread((Fraction(2), Fraction(7, 2), Fraction(5, 2)), PAPER_GEOMETRY), 3)
    0.699
    """
    squares = [s * s for s in legs]
    for p, q, r in (geometry.base, geometry.platform):
        squares += [(q - p).abs2(), (r - p).abs2(), (r - q).abs2()]
    squares = [x for x in squares if x > 0]
    top, bottom = max(squares), min(squares)
    log10 = math.log10  # of Python ints of any size
    ratio = log10(top.numerator) - log10(top.denominator) - log10(bottom.numerator) + log10(bottom.denominator)
    return ratio / 2


def parse_legs(values: Sequence[object]) -> tuple[Fraction, Fraction, Fraction]:
    """Three positive rational leg lengths ``(s_a, s_b, s_c)``.

    Any ordered sequence of three numbers is accepted (a list, a tuple, a
    numpy array); an unordered collection such as a set is refused.

    Examples
    --------
    >>> parse_legs(["2", "7/2", 2.5])
    (Fraction(2, 1), Fraction(7, 2), Fraction(5, 2))
    """
    if isinstance(values, (str, bytes, set, frozenset, Mapping)) or not hasattr(values, "__len__"):
        raise InputError(f"expected a sequence of three leg lengths s_a s_b s_c, got {type(values).__name__}")
    if getattr(values, "ndim", 1) != 1 or len(values) != 3:
        got = len(values) if getattr(values, "ndim", 1) == 1 else "an array"
        raise InputError(f"expected three leg lengths s_a s_b s_c, got {got}")
    s_a, s_b, s_c = (positive_rational(v, f"leg s_{k}") for v, k in zip(values, "abc"))
    return (s_a, s_b, s_c)
