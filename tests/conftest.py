from pathlib import Path

import pytest

from rpr3.paper.transcription import load_paper_values

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def paper_values():
    return load_paper_values(ROOT / "book" / "data" / "paper-values.json")
