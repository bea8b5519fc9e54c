"""Families of designs: a base design whose joints are affine in up to three named parameters.

A family file is JSON.  This one moves the platform joint ``c`` of the
six-mode design over a 3 x 2 grid (``c = x + y i``) and keeps every other
joint of the base::

    {
      "name": "c-around-six-mode",
      "base": "six-mode",
      "parameters": {
        "x": {"range": ["12", "14"], "steps": 3},
        "y": {"values": ["15", "33/2"]}
      },
      "joints": {"c": {"constant": "0", "x": "1", "y": "I"}}
    }

* ``base``: a design name (``paper``, ``six-mode``, ...; see
  :data:`rpr3.core.designs.NAMED`) or a geometry object
  ``{"base": {"A", "B", "C"}, "platform": {"a", "b", "c"}}``.
* ``parameters``: one to three, each named by an identifier (lower-case
  letters, digits, ``_``; not a joint or a column name) and given either a
  ``range`` ``[lo, hi]`` (``lo < hi``) with ``steps`` equally spaced values,
  ends included, or a list of distinct exact ``values``.  Every value is an
  exact rational.
* ``joints``: for each joint that moves, ``constant + sum(coefficient *
  parameter)`` (a joint not listed is the base's); the constant and the
  coefficients are Gaussian rationals (``"I"``, ``"3/2-2*I"``), each 0 when
  left out.  Every parameter must move some joint.

Numbers are read by the package's grammar (:func:`rpr3.core.numbers.gaussian`);
JSON numbers are read through their decimal text, so ``0.1`` is ``1/10``.
The designs are the Cartesian product of the parameter values, the first
parameter varying fastest; design ``d`` has index ``d`` in that order.  Every
design is exact, and :meth:`Family.designs` refuses a family in which some
design has two coinciding joints.

Examples
--------
>>> fam = family_from_dict({
...     "base": "six-mode",
...     "parameters": {"x": {"range": ["12", "14"], "steps": 3}, "y": {"values": ["15", "33/2"]}},
...     "joints": {"c": {"constant": "0", "x": "1", "y": "I"}},
... })
>>> len(fam), [str(d.geometry.c) for d in fam.designs()][:4]
(6, ['12 + 15*I', '13 + 15*I', '14 + 15*I', '12 + 33*I/2'])
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..core.designs import NAMED
from ..core.geometry import Geometry, geometry_from_dict, read_json
from ..core.numbers import QI, gaussian
from ..errors import InputError

__all__ = [
    "JOINTS",
    "MAX_PARAMETERS",
    "MAX_DESIGNS",
    "MAX_FAMILY_FILE_BYTES",
    "Parameter",
    "Design",
    "Family",
    "family_from_dict",
    "load_family",
    "platform_c_family",
]

#: The six joints, in the order of :class:`rpr3.core.geometry.Geometry`.
JOINTS = ("A", "B", "C", "a", "b", "c")
#: At most this many parameters in a family.
MAX_PARAMETERS = 3
#: At most this many designs in a family (each a row of a few hundred bytes in memory).
MAX_DESIGNS = 100_000
#: Family files larger than this are refused before parsing.
MAX_FAMILY_FILE_BYTES = 65_536
_NAME = re.compile(r"[a-z][a-z0-9_]{0,30}", re.ASCII)
#: Names a parameter may not take: its columns would clash with these.
RESERVED = frozenset({"constant", "design", "chunk", *(j.lower() for j in JOINTS)})


@dataclass(frozen=True)
class Parameter:
    """A named parameter and its exact values, in sweep order.

    Examples
    --------
    >>> [str(v) for v in Parameter.from_range("x", 0, 1, 3).values]
    ['0', '1/2', '1']
    """

    name: str
    values: tuple[Fraction, ...]
    #: ``(lo, hi, steps)`` when given as a range, else ``None`` (the values were listed).
    grid: tuple[Fraction, Fraction, int] | None = None

    @classmethod
    def from_range(cls, name: str, lo: object, hi: object, steps: int) -> Parameter:
        """``steps`` equally spaced exact values from ``lo`` to ``hi`` (``lo < hi``, ``steps >= 2``)."""
        a, b = (_real(v, f"parameter {name!r}: range") for v in (lo, hi))
        if not a < b:
            raise InputError(f"parameter {name!r}: range must be increasing, got {a} {b}")
        if type(steps) is not int or not 2 <= steps <= MAX_DESIGNS:
            raise InputError(f"parameter {name!r}: steps must be an integer from 2 to {MAX_DESIGNS}, got {steps!r:.40}")
        return cls(name, tuple(a + (b - a) * Fraction(k, steps - 1) for k in range(steps)), (a, b, steps))

    def to_dict(self) -> dict[str, Any]:
        """The JSON form of the parameter (exact strings)."""
        if self.grid is not None:
            lo, hi, steps = self.grid
            return {"range": [str(lo), str(hi)], "steps": steps}
        return {"values": [str(v) for v in self.values]}


@dataclass(frozen=True)
class Design:
    """One design of a family: its index, parameter values (and their indices) and geometry."""

    index: int
    values: tuple[Fraction, ...]
    indices: tuple[int, ...]
    geometry: Geometry


@dataclass(frozen=True)
class Family:
    """A base design whose joints are affine in the parameters (see the module docstring).

    ``joints`` holds ``(joint, constant, coefficients)`` for each joint that
    moves, the coefficients one per parameter, in the order of ``parameters``.
    """

    base: Geometry
    parameters: tuple[Parameter, ...]
    joints: tuple[tuple[str, QI, tuple[QI, ...]], ...]
    name: str = ""
    #: How the base was given, a design name or ``None`` for an explicit geometry.
    base_name: str | None = None

    def __len__(self) -> int:
        return math.prod(len(p.values) for p in self.parameters)

    @property
    def names(self) -> tuple[str, ...]:
        """The parameter names, in order."""
        return tuple(p.name for p in self.parameters)

    def design(self, index: int) -> Design:
        """Design number ``index`` (the first parameter varies fastest).

        Raises
        ------
        InputError
            If two of its joints coincide.
        """
        if not 0 <= index < len(self):
            raise IndexError(f"design {index} of a family of {len(self)}")
        indices, rest = [], index
        for p in self.parameters:
            rest, k = divmod(rest, len(p.values))
            indices.append(k)
        values = tuple(p.values[k] for p, k in zip(self.parameters, indices))
        joints = {j: getattr(self.base, j) for j in JOINTS}
        for joint, constant, coefficients in self.joints:
            joints[joint] = constant + sum((c * v for c, v in zip(coefficients, values)), QI(0))
        try:
            geometry = Geometry(**joints)
        except InputError as err:
            point = ", ".join(f"{n} = {v}" for n, v in zip(self.names, values))
            raise InputError(f"design {index} ({point}): {err}") from None
        return Design(index, values, tuple(indices), geometry)

    def designs(self, start: int = 0, stop: int | None = None) -> Iterator[Design]:
        """The designs with index in ``[start, stop)`` (all by default), in order."""
        for index in range(start, len(self) if stop is None else min(stop, len(self))):
            yield self.design(index)

    def check(self) -> None:
        """Raise :class:`~rpr3.errors.InputError` if some design has two coinciding joints (all are built)."""
        for _ in self.designs():
            pass

    def to_dict(self) -> dict[str, Any]:
        """The family file's JSON form, all numbers exact strings (read back by :func:`family_from_dict`).

        Examples
        --------
        >>> fam = platform_c_family("six-mode", (11, 15), (14, 18), 2)
        >>> family_from_dict(fam.to_dict()) == fam
        True
        """
        out: dict[str, Any] = {"name": self.name} if self.name else {}
        out["base"] = self.base_name if self.base_name is not None else self.base.to_dict()
        out["parameters"] = {p.name: p.to_dict() for p in self.parameters}
        out["joints"] = {
            joint: {"constant": str(constant)} | {n: str(c) for n, c in zip(self.names, coefficients) if c != 0}
            for joint, constant, coefficients in self.joints
        }
        return out


def _real(value: object, where: str) -> Fraction:
    z = _number(value, where)
    if not z.is_real:
        raise InputError(f"{where} must be real, got {z}")
    return z.re


def _number(value: object, where: str) -> QI:
    try:
        return gaussian(value)
    except InputError as err:
        raise InputError(f"{where}: {err}") from None


def _object(value: object, where: str, keys: Sequence[str] | None = None) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise InputError(f"{where} must be a JSON object")
    if keys is not None and not set(value) <= set(keys):
        extra = sorted(set(value) - set(keys))
        raise InputError(f"{where}: unknown key(s) {', '.join(map(repr, extra))}; known: {', '.join(keys)}")
    return value


def _parameter(name: object, spec: object) -> Parameter:
    if not isinstance(name, str) or not _NAME.fullmatch(name) or name in RESERVED:
        raise InputError(
            f"parameter name {name!r:.40}: use 1-31 lower-case letters, digits or _, starting with a letter, "
            f"and none of {', '.join(sorted(RESERVED))}"
        )
    where = f"parameter {name!r}"
    block = _object(spec, where, ("range", "steps", "values"))
    if "values" in block:
        if set(block) != {"values"}:
            raise InputError(f"{where}: give either 'values' or 'range' with 'steps', not both")
        raw = block["values"]
        if not isinstance(raw, list) or not 1 <= len(raw) <= MAX_DESIGNS:
            raise InputError(f"{where}: 'values' must be a list of 1 to {MAX_DESIGNS} numbers")
        values = tuple(_real(v, f"{where}: value") for v in raw)
        if len(set(values)) != len(values):
            raise InputError(f"{where}: the values must be distinct")
        return Parameter(name, values)
    if set(block) != {"range", "steps"}:
        raise InputError(f"{where}: give 'range' [lo, hi] and 'steps', or a list of 'values'")
    bounds = block["range"]
    if not isinstance(bounds, list) or len(bounds) != 2:
        raise InputError(f"{where}: 'range' must be [lo, hi]")
    return Parameter.from_range(name, bounds[0], bounds[1], block["steps"])


def _base(spec: object) -> tuple[Geometry, str | None]:
    if isinstance(spec, str):
        if spec not in NAMED:
            raise InputError(f"base: unknown design {spec!r:.40}; known: {', '.join(NAMED)}")
        return NAMED[spec], spec
    try:
        return geometry_from_dict(spec), None
    except InputError as err:
        raise InputError(f"base: {err}") from None


def family_from_dict(data: object) -> Family:
    """A :class:`Family` from the parsed JSON of a family file (see the module docstring).

    Raises
    ------
    InputError
        For a missing, extra or misspelled key, a bad number, a parameter that
        moves no joint, or more than :data:`MAX_DESIGNS` designs.

    Examples
    --------
    >>> family_from_dict({"base": "paper", "parameters": {"t": {"values": [1, 2]}}, "joints": {}})
    Traceback (most recent call last):
        ...
    rpr3.errors.InputError: parameter 't' moves no joint
    """
    top = _object(data, "family", ("name", "base", "parameters", "joints"))
    missing = [k for k in ("base", "parameters", "joints") if k not in top]
    if missing:
        raise InputError(f"family: missing key(s) {', '.join(map(repr, missing))}")
    name = top.get("name", "")
    if not isinstance(name, str) or len(name) > 200 or not name.isprintable():
        raise InputError("family: 'name' must be a printable string of at most 200 characters")
    base, base_name = _base(top["base"])
    params = _object(top["parameters"], "parameters")
    if not 1 <= len(params) <= MAX_PARAMETERS:
        raise InputError(f"family: give 1 to {MAX_PARAMETERS} parameters, got {len(params)}")
    parameters = tuple(_parameter(k, v) for k, v in params.items())
    size = math.prod(len(p.values) for p in parameters)
    if size > MAX_DESIGNS:
        raise InputError(f"family: {size} designs, more than the {MAX_DESIGNS} allowed")
    names = [p.name for p in parameters]
    joints: list[tuple[str, QI, tuple[QI, ...]]] = []
    for joint, spec in _object(top["joints"], "joints", JOINTS).items():
        block = _object(spec, f"joint {joint}", ("constant", *names))
        constant = _number(block.get("constant", 0), f"joint {joint}: constant")
        coefficients = tuple(_number(block[n], f"joint {joint}: {n}") if n in block else QI(0) for n in names)
        joints.append((joint, constant, coefficients))
    for k, n in enumerate(names):
        if all(coefficients[k] == 0 for _, _, coefficients in joints):
            raise InputError(f"parameter {n!r} moves no joint")
    return Family(base, parameters, tuple(joints), name, base_name)


def load_family(path: str) -> Family:
    """Read a family file (at most :data:`MAX_FAMILY_FILE_BYTES`; see :func:`family_from_dict`)."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_FAMILY_FILE_BYTES + 1)
    except OSError as err:
        raise InputError(f"cannot read family file {path!r}: {err.strerror or err}") from None
    data = read_json(raw, f"family file {path!r}", MAX_FAMILY_FILE_BYTES, unique_keys=True)
    return family_from_dict(data)


def platform_c_family(base: str | Geometry, re_range: Sequence[object], im_range: Sequence[object], k: int) -> Family:
    """The shorthand family: the platform joint ``c = re + im i`` on a ``k x k`` grid of a rectangle.

    Examples
    --------
    >>> fam = platform_c_family("six-mode", (11, 15), (14, 18), 3)
    >>> len(fam), str(fam.design(4).geometry.c)
    (9, '13 + 16*I')
    """
    if k * k > MAX_DESIGNS:
        raise InputError(f"--k {k}: {k * k} designs, more than the {MAX_DESIGNS} allowed")
    geometry, name = (base, None) if isinstance(base, Geometry) else _base(base)
    parameters = (
        Parameter.from_range("re", re_range[0], re_range[1], k),
        Parameter.from_range("im", im_range[0], im_range[1], k),
    )
    return Family(geometry, parameters, (("c", QI(0), (QI(1), QI(0, 1))),), "", name)
