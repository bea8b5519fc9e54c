"""The book's Sphinx extension: build facts, data downloads, readable signatures.

The page must say what built it (Python, the direct dependencies, the machine,
the commit) without storing any of that in a notebook, where it would change
from run to run. The directive ``rpr3-build-info`` writes those facts when the
book is built, and ``rpr3-data-downloads`` lists the package's data files as
download links (read from wherever :mod:`rpr3.paper.transcription` keeps
them). It also tidies the API reference's signatures
(:func:`readable_signature`). Enabled by naming this module in the book's
``extensions``.

Examples
--------
>>> facts = build_facts(".")
>>> [name for name, _ in facts][:2]
['Python', 'Platform']
"""

from __future__ import annotations

import dataclasses
import os
import platform
import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path
from typing import Any

__all__ = [
    "BOOK_TOOLS",
    "build_facts",
    "direct_dependencies",
    "git_commit",
    "installed_version",
    "readable_signature",
    "setup",
]

#: The distribution that installs the package ``rpr3``.
DISTRIBUTION = "rpr3-gauss"
#: The tools that build the book (not dependencies of the package).
BOOK_TOOLS = ("jupyter-book", "myst-nb", "Sphinx", "sphinx-book-theme", "sphinx-proof", "sphinx-mathjax-offline")


def installed_version(name: str) -> str:
    """The installed version of distribution ``name``, or ``'not installed'``.

    Examples
    --------
    >>> installed_version("no-such-distribution-here")
    'not installed'
    """
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def direct_dependencies(distribution: str = DISTRIBUTION) -> list[tuple[str, str]]:
    """The runtime requirements of ``distribution`` with their installed versions.

    Examples
    --------
    >>> names = [name for name, _ in direct_dependencies()]
    >>> "sympy" in names
    True
    """
    try:
        requires = metadata.requires(distribution) or []
    except metadata.PackageNotFoundError:
        return []
    names = {re.split(r"[\s;<>=!~\[]", req, maxsplit=1)[0] for req in requires if "extra ==" not in req}
    return [(name, installed_version(name)) for name in sorted(names, key=str.lower)]


def git_commit(directory: str | os.PathLike[str]) -> str:
    """``HEAD`` of the checkout at ``directory``, with ``(modified)`` if dirty, or a note.

    Examples
    --------
    >>> isinstance(git_commit("."), str)
    True
    """

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", "-C", str(directory), *args], capture_output=True, text=True, check=True, timeout=30
        ).stdout.strip()

    try:
        commit = git("rev-parse", "HEAD")
        dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    except (OSError, subprocess.SubprocessError):
        return "not available (no git checkout)"
    return commit + (" (modified)" if dirty else "")


def build_facts(directory: str | os.PathLike[str]) -> list[tuple[str, str]]:
    """What built the book: Python, platform, processor and cores, commit."""
    return [
        ("Python", sys.version.split()[0] + f" ({platform.python_implementation()})"),
        ("Platform", platform.platform()),
        ("Processor", platform.processor() or platform.machine()),
        ("Cores", str(os.cpu_count())),
        ("Commit", git_commit(directory)),
    ]


_TILDE = re.compile(r"~(?=\w+\.)")


def readable_signature(obj: Any, signature: str) -> str:
    """``signature`` without ``<factory>`` defaults or stray ``~`` before type names.

    A dataclass field made by ``default_factory`` shows as ``= list()`` (or
    whatever the factory is) instead of ``= <factory>``; a type that the
    signature writes ``~package.module.Name`` (which the page would show
    with its ``~``) is written out in full, and still links.

    Examples
    --------
    >>> @dataclasses.dataclass
    ... class Box:
    ...     items: list = dataclasses.field(default_factory=list)
    >>> readable_signature(Box, "(items: ~typing.List = <factory>)")
    '(items: typing.List = list())'
    """
    if dataclasses.is_dataclass(obj):
        for f in dataclasses.fields(obj):
            if f.default_factory is not dataclasses.MISSING and "<factory>" in signature:
                name = getattr(f.default_factory, "__name__", "factory")
                signature = signature.replace("<factory>", f"{name}()", 1)
    return _TILDE.sub("", signature)


def _signature(
    app: Any, what: str, name: str, obj: Any, options: Any, signature: str | None, return_annotation: str | None
) -> tuple[str | None, str | None]:
    if signature:
        signature = readable_signature(obj, signature)
    if return_annotation:
        return_annotation = _TILDE.sub("", return_annotation)
    return signature, return_annotation


def _table(header: tuple[str, str], rows: list[tuple[str, str]]) -> list[str]:
    """A Markdown (MyST) table; the directives are used from MyST pages."""
    lines = [f"| {header[0]} | {header[1]} |", "|---|---|"]
    lines += [f"| {a} | `{b}` |" for a, b in rows]
    return lines + [""]


def setup(app: Any) -> dict[str, Any]:
    """Register the directives ``rpr3-build-info`` and ``rpr3-data-downloads``."""
    from docutils.statemachine import StringList
    from sphinx.util.docutils import SphinxDirective

    class BuildInfo(SphinxDirective):
        def run(self) -> list[Any]:
            lines = _table(("", "this build"), build_facts(self.env.srcdir))
            lines += _table(("dependency of rpr3", "version"), direct_dependencies())
            lines += _table(("book tool", "version"), [(name, installed_version(name)) for name in BOOK_TOOLS])
            return self._parse(lines)

        def _parse(self, lines: list[str]) -> list[Any]:
            from docutils import nodes

            box = nodes.container()
            self.state.nested_parse(StringList(lines, source="rpr3-build-info"), 0, box)
            return box.children

    class DataDownloads(BuildInfo):
        def run(self) -> list[Any]:
            from rpr3.paper.transcription import PAPER_VALUES, packaged_data

            src = Path(self.env.srcdir).resolve()
            lines = []
            for path in sorted(Path(str(packaged_data(PAPER_VALUES))).resolve().parent.glob("*.json")):
                self.env.note_dependency(str(path))
                rel = "/" + path.relative_to(src).as_posix()
                lines.append(f"- {{download}}`{path.name} <{rel}>`")
            return self._parse(lines + [""])

    app.connect("autodoc-process-signature", _signature)
    app.add_directive("rpr3-build-info", BuildInfo)
    app.add_directive("rpr3-data-downloads", DataDownloads)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
