import functools
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import settings

from rpr3.cli import main
from rpr3.paper.transcription import load_paper_values

ROOT = Path(__file__).resolve().parents[1]
#: Test modules that read the book's sources (book/), which the sdist does not carry.
NEED_THE_BOOK = {"test_browser.py", "test_built_book.py", "test_explorer_data.py", "test_paper_figures.py"}

def sigint_as_in_a_terminal() -> None:
    """``preexec_fn`` of a command a test interrupts: SIGINT handled by default, as in a terminal.

    pytest-xdist's workers ignore SIGINT, and an ignored signal stays ignored
    across ``exec``: the command would run on as if never interrupted.
    """
    signal.signal(signal.SIGINT, signal.SIG_DFL)


#: The user a root test runs commands as, so that permission bits hold.
NOBODY = 65534
AS_NOBODY = ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups"]


@functools.cache
def _nobody_cannot_run_python() -> str | None:
    done = subprocess.run([*AS_NOBODY, sys.executable, "-c", "import numpy, rpr3"], cwd="/", capture_output=True,
                          text=True, timeout=120)
    return done.stderr.strip().splitlines()[-1] if done.returncode else None


def require_nobody_can_run_python() -> None:
    """Fail (in CI) or skip when the user ``nobody`` cannot run this interpreter with rpr3 and numpy.

    A test run as root runs its commands as ``nobody``; a checkout or venv below
    a private folder (``mktemp -d`` makes them 0700) is out of that user's
    reach, and the command would fail on its imports, not on what is tested.
    """
    reason = _nobody_cannot_run_python()
    if reason:
        message = f"user nobody cannot import rpr3 with {sys.executable} ({reason}): clone into a folder every user can enter"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)


# Tests do not time things: no hypothesis example fails for being slow on a shared machine.
settings.register_profile("rpr3", deadline=None)
settings.load_profile("rpr3")


def pytest_collection_modifyitems(config, items):
    """Outside a checkout (the sdist's tests), skip what needs book/, saying so."""
    if (ROOT / "book").is_dir():
        return
    skip = pytest.mark.skip(reason="needs book/ from a checkout of the repository (not in the sdist)")
    for item in items:
        if item.path.name in NEED_THE_BOOK:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def paper_values():
    return load_paper_values()


@pytest.fixture
def cli_json(capsys):
    """Run ``rpr3 <args> --json`` in-process: its exit status 0 is asserted, its output parsed."""
    def run(*args):
        code = main([*args, "--json"])
        out, err = capsys.readouterr()
        assert code == 0, err
        return json.loads(out)
    return run
