import json

import pytest

from rpr3.cli import main
from rpr3.paper.transcription import load_paper_values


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
