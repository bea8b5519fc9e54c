"""Deprecated alias of :mod:`rpr3.cli.singular` (see :mod:`rpr3._moved`)."""

from ._moved import forward

__getattr__ = forward(__name__, "rpr3.cli.singular")
