import pytest

from rpr3.paper.transcription import load_paper_values


@pytest.fixture(scope="session")
def paper_values():
    return load_paper_values()
