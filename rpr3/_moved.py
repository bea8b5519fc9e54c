"""Old module paths that still import, for one release: each name is looked up in its new module, with a warning.

The layout of 0.2 splits ``rpr3.exact`` into :mod:`rpr3.algebra`,
:mod:`rpr3.certify` and :mod:`rpr3.singular`, and ``rpr3.cli_singular`` into
the :mod:`rpr3.cli` package.  A module left at an old path holds only
``__getattr__ = forward(...)``: reading a name from it gives the object of the
new module and a :class:`DeprecationWarning` that names the new path.  These
aliases go away in 0.3.

Examples
--------
>>> import warnings
>>> with warnings.catch_warnings(record=True) as caught:
...     warnings.simplefilter("always")
...     from rpr3.exact.sextic import sextic_parts
>>> sextic_parts.__module__, caught[0].category.__name__
('rpr3.algebra.sextic', 'DeprecationWarning')
"""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Callable, Mapping
from typing import Any

__all__ = ["forward"]


def forward(old: str, new: str, elsewhere: Mapping[str, str] | None = None) -> Callable[[str], Any]:
    """A module ``__getattr__`` for the old path ``old``: names come from ``new`` (or ``elsewhere[name]``)."""

    def __getattr__(name: str) -> Any:
        target = (elsewhere or {}).get(name, new)
        module = importlib.import_module(target)
        if name.startswith("__") or name not in getattr(module, "__all__", ()):
            # only the public names moved; a probe (pytest's, a typo) is simply absent
            raise AttributeError(f"module {old!r} has no attribute {name!r}")
        warnings.warn(
            f"{old} is deprecated: import {name} from {target} (the old path goes away in rpr3 0.3)",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(module, name)

    return __getattr__
