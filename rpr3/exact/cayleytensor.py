"""Deprecated alias of :mod:`rpr3.certify.cayleytensor` (see :mod:`rpr3._moved`)."""

from .._moved import forward

__getattr__ = forward(__name__, "rpr3.certify.cayleytensor")
