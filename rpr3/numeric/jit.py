"""Compiled code and its on-disk cache, on any installation: a checkout, a wheel, read-only.

numba's own ``cache=True`` keeps compiled code next to the source
(``__pycache__``) or in the user's cache folder, and raises "cannot cache
function ...: no locator available" when neither is writable -- the normal
state of a read-only ``site-packages`` and home (containers, service
accounts).  :func:`jit` compiles the same way but chooses the cache itself.
It writes to the first of

1. ``NUMBA_CACHE_DIR``, when set (numba's own setting);
2. :data:`SHIPPED` beside the source, when writable (a checkout, a user install);
3. ``$XDG_CACHE_HOME/rpr3-gauss`` (by default ``~/.cache/rpr3-gauss``), when writable;

and when none is, it compiles without saving, after one warning
(:class:`JitCacheWarning`).  Whichever it writes to, it also reads
:data:`SHIPPED`: the compiled code a wheel carries (``setup.py`` fills it when
the wheel is built, by a first call of each kernel), so that a fresh
installation loads the kernel instead of compiling it for 12-16 s.  An entry is
used only where it fits: the same numba, the same source (a content hash, not
a file date, so a copied or reinstalled file still matches) and the same
processor (numba's own key); anything else compiles, as without a cache.

Examples
--------
>>> from rpr3.numeric.jit import cache_location
>>> from rpr3.numeric import kernel
>>> cache_location(kernel._solve_kernel) is not None
True
"""

from __future__ import annotations

import hashlib
import inspect
import os
import tempfile
import warnings
from collections.abc import Callable
from functools import cache
from pathlib import Path
from typing import Any

from numba import njit
from numba.core import config
from numba.core.caching import CompileResultCacheImpl, FunctionCache, IndexDataCacheFile, _CacheLocator

__all__ = ["SHIPPED", "JitCacheWarning", "jit", "cache_location"]

#: The cache folder beside each compiled module (filled when a wheel is built, read always).
SHIPPED = "_jitcache"


class JitCacheWarning(RuntimeWarning):
    """No writable place for numba's cache: the kernel compiles in every process."""


_warned = False


def _warn_once(reason: str) -> None:
    global _warned
    if not _warned:
        _warned = True
        # Line 0 of this file: the warning prints as one line, with no source line under it.
        warnings.warn_explicit(
            f"no writable numba cache ({reason}); the batch kernel compiles in every process "
            "(set NUMBA_CACHE_DIR to a writable folder to keep it)",
            JitCacheWarning,
            __file__,
            0,
            module=__name__,
        )


def _writable(folder: Path) -> bool:
    """Whether ``folder`` exists or can be made, and takes a file (the test numba itself makes)."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
    except OSError:
        return False
    return True


@cache
def _content_hash(path: str) -> str:
    with open(path, "rb") as fh:
        return hashlib.sha256(fh.read()).hexdigest()


def _user_folder(source: Path) -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    # One folder per installation, as numba does: two installed versions do not overwrite each other's index.
    tag = hashlib.sha1(str(source.parent).encode()).hexdigest()[:16]
    return Path(base) / "rpr3-gauss" / f"{source.parent.name}_{tag}"


class _Locator(_CacheLocator):
    """Where one compiled function's cache lives; ``writable`` is False when nowhere is."""

    def __init__(self, py_func: Callable[..., Any], py_file: str) -> None:
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        source = Path(py_file).resolve()
        self.shipped = source.parent / SHIPPED
        chosen = getattr(config, "CACHE_DIR", "")  # numba's NUMBA_CACHE_DIR, set at its import
        candidates = [Path(chosen) / self.get_suitable_cache_subpath(py_file)] if chosen else []
        candidates += [self.shipped, _user_folder(source)]
        where = "NUMBA_CACHE_DIR, the installation" if chosen else "the installation"
        self.reason = f"{where} and the home folder are read-only"
        self.path = next((c for c in candidates if _writable(c)), None)
        self.writable = self.path is not None

    def ensure_cache_path(self) -> None:
        if self.path is None:
            raise OSError(f"no writable cache folder for {self._py_file}")
        self.path.mkdir(parents=True, exist_ok=True)

    def get_cache_path(self) -> str:
        return str(self.path if self.path is not None else self.shipped)

    def get_source_stamp(self) -> str:
        return _content_hash(self._py_file)

    def get_disambiguator(self) -> str:
        return str(self._lineno)

    @classmethod
    def from_function(cls, py_func: Callable[..., Any], py_file: str) -> _Locator:
        return cls(py_func, py_file)


class _Impl(CompileResultCacheImpl):
    _locator_classes = [_Locator]  # noqa: RUF012  (numba's own class attribute, read by CacheImpl)


class _Cache(FunctionCache):
    """numba's function cache with :class:`_Locator`, a read-only second source and no failing save."""

    _impl_class = _Impl

    def __init__(self, py_func: Callable[..., Any]) -> None:
        super().__init__(py_func)
        locator = self._impl.locator
        self._shipped = (
            IndexDataCacheFile(str(locator.shipped), self._impl.filename_base, locator.get_source_stamp())
            if locator.writable and locator.path != locator.shipped
            else None
        )

    def _load_overload(self, sig: Any, target_context: Any) -> Any:
        data = super()._load_overload(sig, target_context)
        if data is None and self._shipped is not None and self._enabled:
            found = self._shipped.load(self._index_key(sig, target_context.codegen()))
            data = None if found is None else self._impl.rebuild(target_context, found)
        return data

    def save_overload(self, sig: Any, data: Any) -> None:
        locator = self._impl.locator
        if not locator.writable:
            _warn_once(locator.reason)
            return
        try:
            super().save_overload(sig, data)
        except OSError as err:  # the folder was writable when chosen, and is no longer
            _warn_once(err.strerror or str(err))


def jit(*signature: Any, **options: Any) -> Callable[[Callable[..., Any]], Any]:
    """``numba.njit(*signature, **options)`` with the cache of this module (``cache`` is implied).

    A function with no source file (typed at a prompt) is compiled without a cache.

    Examples
    --------
    >>> @jit()
    ... def twice(x):
    ...     return 2 * x
    >>> twice(21)
    42
    """
    options.pop("cache", None)

    def decorate(func: Callable[..., Any]) -> Any:
        # Compiled lazily (no signature) the cache is attached before the first compilation;
        # with a signature numba compiles at decoration, so the cache must be there first.
        dispatcher = njit(**options)(func)
        if os.path.isfile(inspect.getfile(func)):
            dispatcher._cache = _Cache(func)
        if signature:
            dispatcher.compile(signature[0])
            dispatcher.disable_compile()
        return dispatcher

    return decorate


def cache_location(dispatcher: Any) -> str | None:
    """The folder ``dispatcher``'s compiled code is saved in, or ``None`` when nowhere is writable."""
    cache = getattr(dispatcher, "_cache", None)
    locator = getattr(getattr(cache, "_impl", None), "locator", None)
    return str(locator.path) if isinstance(locator, _Locator) and locator.path is not None else None
