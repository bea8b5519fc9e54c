"""Deprecated alias of :mod:`rpr3.singular.curve` (see :mod:`rpr3._moved`)."""

from .._moved import forward

__getattr__ = forward(__name__, "rpr3.singular.curve", {
    "excludes_zero": "rpr3.certify.isolate",
    "refine_root": "rpr3.certify.isolate",
    "circle_alpha": "rpr3.core.angles",
})
