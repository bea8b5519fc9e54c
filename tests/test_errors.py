"""The one error hierarchy: every exception ``rpr3`` raises on purpose is an ``Rpr3Error``.

The check reads the source (every ``raise`` statement of the package), not the
code paths a test happens to reach, so a new ``raise ValueError`` anywhere
fails here even if no test triggers it.
"""

from __future__ import annotations

import ast
import builtins
import importlib
from pathlib import Path

import pytest

import rpr3
from rpr3.errors import CertificationError, InputError, InvariantError, Rpr3Error

PACKAGE = Path(rpr3.__file__).parent

# Python's own protocols keep Python's exceptions (see the docstring of rpr3.errors)
PROTOCOL = {
    "AttributeError": "a missing module attribute or an immutable value",
    "ZeroDivisionError": "division by zero in Q(i), as in fractions.Fraction",
    "IndexError": "a sequence indexed past its end",
    "OSError": "numba's cache-locator protocol (rpr3.numeric.jit)",
}


def _raises() -> list[tuple[str, int, str]]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts).removesuffix(".__init__")
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Raise) and node.exc is not None:
                exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
                if isinstance(exc, ast.Name):
                    out.append((module, node.lineno, exc.id))
    return out


RAISES = _raises()


def test_the_scan_sees_the_package():
    names = {name for _, _, name in RAISES}
    assert {"InputError", "CertificationError", "InvariantError"} <= names
    assert len(RAISES) > 150


@pytest.mark.parametrize(("module", "line", "name"), RAISES, ids=[f"{m}:{n}" for m, n, _ in RAISES])
def test_every_raise_is_in_the_hierarchy(module, line, name):
    if name in PROTOCOL:
        return
    assert not hasattr(builtins, name), f"{module}:{line} raises the built-in {name}, not an Rpr3Error"
    value = getattr(importlib.import_module(module), name, None)
    if isinstance(value, type):
        assert issubclass(value, Rpr3Error), f"{module}:{line} raises {name}, not an Rpr3Error"
    # otherwise a local variable (a caught error re-raised) or a function building the error


def test_the_protocol_exceptions_stay_where_they_are_documented():
    where = {name: sorted({m for m, _, n in RAISES if n == name}) for name in PROTOCOL}
    assert where["OSError"] == ["rpr3.numeric.jit"]
    assert where["ZeroDivisionError"] == ["rpr3.core.numbers"]


def test_input_errors_are_value_errors_and_invariants_arithmetic():
    assert issubclass(InputError, ValueError)
    assert issubclass(InvariantError, ArithmeticError) and not issubclass(InvariantError, CertificationError)


def test_a_bad_argument_deep_in_the_package_is_an_input_error():
    from rpr3.algebra.cayley import cayley
    from rpr3.paper.figures import example_solution

    with pytest.raises(InputError, match="formal degree"):
        cayley([1, 2, 3], 0, 1)
    with pytest.raises(InputError, match="unknown example"):
        example_solution("no such example")
