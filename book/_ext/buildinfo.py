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
import datetime
import json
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
    "proof_title",
    "stored_execution",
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


def _stamp(text: str) -> datetime.datetime:
    return datetime.datetime.fromisoformat(text.replace("Z", "+00:00"))


def stored_execution(path: str | os.PathLike[str]) -> dict[str, Any]:
    """What a notebook's stored metadata says of its last execution.

    The kernel's Python, the number of code cells, and, from the cells'
    ``execution`` timestamps (kept by Jupyter with the outputs), when the
    first cell started and the summed run time of the cells; ``None`` for
    these two when no cell carries timestamps.

    Examples
    --------
    >>> import json, tempfile
    >>> cell = {"cell_type": "code", "source": "", "outputs": [], "execution_count": 1, "metadata": {"execution": {
    ...     "iopub.execute_input": "2026-01-01T00:00:00Z", "shell.execute_reply": "2026-01-01T00:00:02.5Z"}}}
    >>> nb = {"cells": [cell], "metadata": {"language_info": {"version": "3.11.7"}}, "nbformat": 4, "nbformat_minor": 5}
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = Path(folder) / "chapter.ipynb"
    ...     _ = path.write_text(json.dumps(nb), encoding="utf-8")
    ...     stored_execution(path)
    {'python': '3.11.7', 'code_cells': 1, 'started': '2026-01-01 00:00:00 UTC', 'seconds': 2.5}
    """
    nb = json.loads(Path(path).read_text(encoding="utf-8"))
    code = [c for c in nb.get("cells", []) if c.get("cell_type") == "code"]
    spans = []
    for cell in code:
        stamps = cell.get("metadata", {}).get("execution", {})
        if "iopub.execute_input" in stamps and "shell.execute_reply" in stamps:
            spans.append((_stamp(stamps["iopub.execute_input"]), _stamp(stamps["shell.execute_reply"])))
    return {
        "python": nb.get("metadata", {}).get("language_info", {}).get("version", "not recorded"),
        "code_cells": len(code),
        "started": min(a for a, _ in spans).strftime("%Y-%m-%d %H:%M:%S UTC") if spans else None,
        "seconds": round(sum((b - a).total_seconds() for a, b in spans), 1) if spans else None,
    }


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


def _table(header: tuple[str, str], rows: list[tuple[str, str]], caption: str) -> list[str]:
    """A Markdown (MyST) table with a caption; the directives are used from MyST pages."""
    lines = [f"```{{table}} {caption}", f"| {header[0]} | {header[1]} |", "|---|---|"]
    lines += [f"| {a} | `{b}` |" for a, b in rows]
    return lines + ["```", ""]


def proof_title(title: str) -> str:
    """A sphinx-proof title as the index shows it: without the parentheses around it.

    Examples
    --------
    >>> proof_title(" (R2 of this book: elimination)")
    'R2 of this book: elimination'
    """
    title = title.strip()
    return title[1:-1].strip() if title.startswith("(") and title.endswith(")") else title


def _record_proof_titles(app: Any, doctree: Any) -> None:
    """Keep each result's title next to its label, for the index of results."""
    from docutils import nodes

    proofs = getattr(app.env, "proof_list", None) or {}
    for node in doctree.findall(nodes.Element):
        label = node.get("label") if node.get("realtype") else None
        if label in proofs and node.get("title"):
            proofs[label]["title"] = proof_title(node["title"])


def _proof_index() -> Any:
    """sphinx-proof's index, listing each result by its title under its kind, not by its label."""
    from collections import defaultdict

    from sphinx.domains import Index

    class ProofIndex(Index):
        name = "prf"
        localname = "Index of definitions and results"
        shortname = "results"

        def generate(self, docnames: Any = None) -> tuple[list[tuple[str, list[Any]]], bool]:
            env = self.domain.env
            content: dict[str, list[Any]] = defaultdict(list)
            for label, entry in getattr(env, "proof_list", {}).items():
                docname = entry["docname"]
                chapter = env.titles[docname].astext() if docname in env.titles else docname
                title = entry.get("title") or label
                content[entry["realtype"].capitalize()].append((title, 0, docname, label, chapter, "", ""))
            return sorted((kind, sorted(rows)) for kind, rows in content.items()), False

    return ProofIndex


def setup(app: Any) -> dict[str, Any]:
    """Register the directives ``rpr3-build-info`` and ``rpr3-data-downloads``, and the titled index of results."""
    from docutils.statemachine import StringList
    from sphinx.util.docutils import SphinxDirective
    from sphinx_proof.domain import ProofDomain

    ProofDomain.indices = [_proof_index()]
    app.connect("doctree-read", _record_proof_titles)

    class BuildInfo(SphinxDirective):
        def run(self) -> list[Any]:
            lines = _table(("", "this build"), build_facts(self.env.srcdir), "The machine and the commit of this build")
            lines += _table(("dependency of rpr3", "version"), direct_dependencies(), "The package's dependencies")
            lines += _table(
                ("book tool", "version"),
                [(name, installed_version(name)) for name in BOOK_TOOLS],
                "The tools that built the book",
            )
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

    class ExecutionTable(BuildInfo):
        def run(self) -> list[Any]:
            env = self.env
            notebooks = []
            for docname in sorted(env.found_docs):
                path = Path(env.doc2path(docname))
                if path.suffix == ".ipynb":
                    env.note_dependency(str(path))
                    notebooks.append((docname, stored_execution(path)))
            mode = getattr(env.config, "nb_execution_mode", "off")
            lines: list[str] = []
            if mode != "off":
                lines += [
                    f"This build executed every chapter (`execute_notebooks: {mode}`); myst-nb's record of "
                    "each execution in this build:",
                    "",
                    "```{nb-exec-table}",
                    "```",
                    "",
                    "The outputs stored in the notebooks come from the last `make notebooks`; "
                    "their own record, from the cells' metadata:",
                    "",
                ]
            else:
                lines += [
                    "This build did not execute the notebooks (`execute_notebooks: 'off'`, as `make test` "
                    "builds it): the pages show the outputs stored in them, which strict nbval re-ran and "
                    "compared in the same `make test`. The table is the record stored in each notebook: "
                    "the kernel's Python and, from the cells' execution timestamps, when the stored outputs "
                    "were computed and how long the cells ran.",
                    "",
                ]
            lines += [
                "```{list-table} Execution of each chapter, as stored in its notebook",
                ":header-rows: 1",
                ":name: table-execution",
                "",
                "* - chapter",
                "  - code cells",
                "  - stored outputs computed",
                "  - cell run time (s)",
                "  - kernel Python",
            ]
            for docname, run in notebooks:
                started = run["started"] or "not recorded"
                seconds = "not recorded" if run["seconds"] is None else f"{run['seconds']:.1f}"
                lines += [
                    f"* - {{doc}}`/{docname}`",
                    f"  - {run['code_cells']}",
                    f"  - {started}",
                    f"  - {seconds}",
                    f"  - {run['python']}",
                ]
            return self._parse(lines + ["```", ""])

    app.connect("autodoc-process-signature", _signature)
    app.add_directive("rpr3-build-info", BuildInfo)
    app.add_directive("rpr3-data-downloads", DataDownloads)
    app.add_directive("rpr3-execution-table", ExecutionTable)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
