"""The one error hierarchy of :mod:`rpr3`.

Every exception the package raises on purpose derives from :class:`Rpr3Error`,
so a caller can catch them all in one place::

    Rpr3Error
    ├── InputError            a value from outside is not a valid datum (also a ValueError)
    ├── CertificationError    a proof could not be completed within the precision cap
    │   └── NumericalFailure  (the name the numeric triangular solve has always raised)
    └── NotInShapePosition    internal signal: the closed-form basis does not apply

Examples
--------
>>> from rpr3.errors import InputError, Rpr3Error
>>> issubclass(InputError, Rpr3Error) and issubclass(InputError, ValueError)
True
"""

from __future__ import annotations

__all__ = ["Rpr3Error", "InputError", "CertificationError", "NumericalFailure", "NotInShapePosition"]


class Rpr3Error(Exception):
    """Base class of every error :mod:`rpr3` raises on purpose."""


class InputError(Rpr3Error, ValueError):
    """A user-supplied value that is not a valid datum of a 3-RPR."""


class CertificationError(Rpr3Error, ArithmeticError):
    """Ball arithmetic did not settle a question below the precision cap."""


class NumericalFailure(CertificationError):
    """The numeric root step could not extend a partial solution."""


class NotInShapePosition(Rpr3Error):
    """The closed-form route cannot certify a shape basis; ``str(err)`` says why."""
