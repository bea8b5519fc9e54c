"""The one error hierarchy of :mod:`rpr3`.

Every exception the package raises on purpose derives from :class:`Rpr3Error`,
so a caller can catch them all in one place::

    Rpr3Error
    ├── InputError            not a valid datum (also a ValueError)
    ├── MissingDependency     an optional library is missing (an ImportError)
    ├── CertificationError    a proof not completed within the precision cap
    │   └── NumericalFailure  the numeric triangular solve could not go on
    ├── InvariantError        an identity that holds by construction failed
    └── NotInShapePosition    internal: the closed-form basis does not apply

Python's own protocols keep Python's exceptions: ``AttributeError`` for a
missing attribute or an immutable value, ``ZeroDivisionError`` for a division
by zero in Q(i), ``IndexError`` past the end of a sequence.

Examples
--------
>>> from rpr3.errors import InputError, Rpr3Error
>>> issubclass(InputError, Rpr3Error) and issubclass(InputError, ValueError)
True
"""

from __future__ import annotations

__all__ = [
    "Rpr3Error",
    "InputError",
    "MissingDependency",
    "CertificationError",
    "NumericalFailure",
    "InvariantError",
    "NotInShapePosition",
    "require",
]


class Rpr3Error(Exception):
    """Base class of every error :mod:`rpr3` raises on purpose."""


class InputError(Rpr3Error, ValueError):
    """A user-supplied value that is not a valid datum of a 3-RPR."""


class MissingDependency(Rpr3Error, ImportError):
    """An optional library is not installed; ``str(err)`` names it and the extra that installs it."""


def require(module: str, purpose: str, extra: str) -> object:
    """Import the optional ``module``, or raise :class:`MissingDependency` saying how to install it.

    Examples
    --------
    >>> require("json", "reading JSON", "data").__name__
    'json'
    >>> require("no_such_module_xyz", "Parquet files", "data")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    rpr3.errors.MissingDependency: Parquet files need no_such_module_xyz, ...
    """
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise MissingDependency(
            f"{purpose} need {module}, not installed: pip install 'rpr3-gauss[{extra}]'"
        ) from None


class CertificationError(Rpr3Error, ArithmeticError):
    """Ball arithmetic did not settle a question below the precision cap."""


class NumericalFailure(CertificationError):
    """The numeric root step could not extend a partial solution."""


class InvariantError(Rpr3Error, ArithmeticError):
    """An exact identity that holds by construction failed (never rounded away: reported as a bug)."""


class NotInShapePosition(Rpr3Error):
    """The closed-form route cannot certify a shape basis; ``str(err)`` says why."""
