"""The layers of ``rpr3`` are enforced, not stated: import-linter's contracts hold and no import cycle exists.

The contracts live in ``pyproject.toml`` (``[tool.importlinter]``); ``make lint``
runs the same check.  The cycle test walks grimp's import graph of every module
of the package (function-level imports included), which import-linter's layers
contract does not do within one layer.
"""

from __future__ import annotations

from pathlib import Path

import grimp
import pytest
from importlinter.application.use_cases import lint_imports
from importlinter.configuration import configure

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True)
def _at_root(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    configure()  # what the lint-imports command does before it reads the contracts


def test_import_linter_contracts_are_kept() -> None:
    if not (ROOT / "pyproject.toml").is_file():
        pytest.skip("needs the repository's pyproject.toml (an sdist outside a checkout has it too)")
    assert lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_logo=True, cache_dir=None)


def test_no_import_cycle() -> None:
    graph = grimp.build_graph("rpr3", include_external_packages=False, cache_dir=None)
    cycles = sorted(
        (m, n)
        for m in graph.modules
        for n in graph.find_modules_directly_imported_by(m)
        if graph.chain_exists(importer=n, imported=m)
    )
    assert cycles == []


def test_a_wrong_import_is_caught() -> None:
    """The layers contract fails on an upward import (so the first test can fail)."""
    bad = ROOT / "rpr3" / "core" / "_upward_probe.py"
    bad.write_text("from ..cli import main  # an upward import, on purpose\n")
    try:
        assert not lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_logo=True, cache_dir=None)
    finally:
        bad.unlink()


#: A module is one job: past this many lines it is split by job (see the layout in the README).
MODULE_LINES = 500


def test_no_module_is_over_the_line_limit() -> None:
    package = ROOT / "rpr3"
    long = {p.relative_to(ROOT).as_posix(): n for p in package.rglob("*.py")
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > MODULE_LINES}
    assert not long, f"modules over {MODULE_LINES} lines (split each by job): {long}"
