"""Re-execute the book's notebooks in place, so that their stored outputs are a fresh run.

Strict nbval compares the stored outputs with a new run, and ``make test``
builds the book from them: after a change to :mod:`rpr3` that shows in a
chapter, run ``make notebooks`` (``python book/_ext/notebooks.py
book/*.ipynb``).  Cells run in ``book/`` as in the build, and no timing
metadata is written and stream outputs are merged, so an unchanged chapter
gives unchanged bytes.

Examples
--------
>>> import nbformat
>>> nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("print(6 * 7)")])
>>> execute(nb, "book").cells[0].outputs[0]["text"]
'42\\n'
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import Any

__all__ = ["execute", "main"]


def execute(nb: Any, cwd: str, timeout: int = 600) -> Any:
    """Run every cell of the notebook ``nb`` with ``cwd`` as working directory, in place."""
    from nbclient import NotebookClient

    # coalesce_streams: how a cell's printing is split into stream chunks depends on
    # timing; merged, the stored outputs are the same bytes run after run.
    NotebookClient(
        nb,
        timeout=timeout,
        kernel_name="python3",
        record_timing=False,
        coalesce_streams=True,
        resources={"metadata": {"path": cwd}},
    ).execute()
    return nb


def main(argv: Sequence[str] | None = None) -> int:
    """Execute the notebooks named on the command line and write them back."""
    import nbformat

    parser = argparse.ArgumentParser(prog="python book/_ext/notebooks.py", description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="+", help="the .ipynb files to re-execute")
    args = parser.parse_args(argv)
    for path in args.notebooks:
        nb = nbformat.read(path, as_version=4)
        execute(nb, "book")
        nbformat.write(nb, path)
        print(f"executed {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
