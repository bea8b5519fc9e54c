"""Planned non-singular assembly-mode changes (rpr3.singular.connect), checked by a continuation that shares no code.

The path ``connect`` returns is followed by ``tests/pose_reference.py``'s
float64 predictor-corrector continuation (no interval arithmetic, no proof,
its own start postures from the loop equations): the posture must arrive at
the target posture without ``det J`` changing sign or coming near zero.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import jsonschema
import pose_reference as pr
import pytest

from rpr3.core.designs import GENERAL_GEOMETRY, SIX_MODE_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
from rpr3.errors import InputError
from rpr3.schemas import schema
from rpr3.singular.connect import connect

GENERAL_LEGS = (3, "4347/625", "9847/1250")  # inside the wedge of a cusp of the general design


def _design(g: Geometry) -> pr.Design:
    return pr.Design(*(str(z) for z in (*g.base, *g.platform)))


def _check_with_the_oracle(found) -> None:
    track = found.track
    design = _design(found.geometry)
    starts = pr.solve_legs(design, found.legs)
    ours = [(math.radians(theta), math.radians(alpha)) for alpha, theta in track.start_postures]
    n = len(track.path.pieces)
    path = [track.path.point(n * k / 6000) for k in range(6001)]
    start = starts[pr.match_posture(starts, ours[found.start])]
    res = pr.continue_posture(design, found.legs[0], path, start)
    assert not res.lost and not res.det_sign_changed
    assert min(range(len(ours)), key=lambda j: pr.torus_distance(res.end, ours[j])) == found.end
    assert res.min_abs_det_j > 0.5 * found.track.carried[0].min_abs_det  # the proven bound is a true lower bound


@pytest.mark.parametrize(
    "legs, geometry, start, end",
    [(GENERAL_LEGS, GENERAL_GEOMETRY, 1, 3), (GENERAL_LEGS, GENERAL_GEOMETRY, 3, 1), ((15, 16, 17), SIX_MODE_GEOMETRY, 0, 4)],
    ids=["general-1-3", "general-3-1", "six-mode-0-4"],
)
def test_found_paths_are_non_singular_mode_changes(legs, geometry, start, end):
    found = connect(legs, start=start, end=end, geometry=geometry)
    assert found.found and found.chain and found.track.carried[0].met is None
    assert found.track.carried[0].end == end and found.track.path.closed
    _check_with_the_oracle(found)


def test_no_cusp_no_path():
    found = connect((2, "7/2", "5/2"), start=0, end=1, geometry=PAPER_GEOMETRY)
    assert not found.found and found.track is None and "no cusp" in found.reason


def test_unreachable_posture_says_why():
    found = connect(GENERAL_LEGS, start=0, end=2, geometry=GENERAL_GEOMETRY, max_excursions=4)
    assert not found.found and "postures reached" in found.reason and len(found.tried) == 4


@pytest.mark.parametrize("kwargs", [{"start": 9, "end": 1}, {"start": 1, "end": 1}, {"start": 1, "end": 3, "max_excursions": 0}])
def test_bad_requests_are_refused(kwargs):
    with pytest.raises(InputError):
        connect(GENERAL_LEGS, geometry=GENERAL_GEOMETRY, **kwargs)


def test_connect_command_json_validates(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "rpr3", "connect", "--legs", "3", "4347/625", "9847/1250", "--from", "1",
         "--to", "3", "--geometry", "general", "--json", "--out", str(tmp_path / "path.svg")],
        capture_output=True, text=True, timeout=300,
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    jsonschema.validate(data, schema("connect"))
    assert data["found"] and data["legs"] == ["3", "4347/625", "9847/1250"] and data["min_abs_det"] > 0
    assert (tmp_path / "path.svg").read_bytes().startswith(b"<?xml")
