"""The quoted LaTeX source lines of the paper's slips (rpr3.paper.source)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from rpr3.paper.errata import load_errata
from rpr3.paper.source import check_source_lines, source_line
from rpr3.paper.transcription import load_paper_values

# The paper's source is not part of the repository; the check runs where it is.
TEX = Path(os.environ.get("RPR3_PAPER_TEX", "/work/shared/paper/gauss-plane-3rpr.tex"))


@pytest.fixture(scope="module")
def values():
    return load_paper_values()


def test_every_erratum_and_text_slip_has_a_quoted_line(values):
    errata = load_errata()
    wheres = {e.where for e in errata} | {s["where"] for s in values["text_slips"]}
    assert wheres == set(values["source_lines"])
    for where in wheres:
        assert source_line(values, where).text.strip()


@pytest.mark.skipif(not TEX.is_file(), reason=f"the paper's LaTeX source is not at {TEX}")
def test_quoted_lines_are_the_paper_s(values):
    assert check_source_lines(values, TEX) == []


def test_no_raw_labels_in_the_prose_slips(values):
    for slip in values["text_slips"]:
        for field in ("where", "printed", "note"):
            assert "\\ref" not in slip[field] and "fig:" not in slip[field], slip
