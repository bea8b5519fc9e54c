"""Postures carried around a loop of legs (rpr3.singular.track) and the cusps/track command lines."""

import json
import subprocess
import sys

from rpr3.certify.counting import exact_count
from rpr3.core.designs import GENERAL_GEOMETRY
from rpr3.singular.track import track_loop

LOOP = {"sa": 3, "center": ("7.0752", "8.0376"), "radius": "0.2", "geometry": GENERAL_GEOMETRY, "samples": 48}


def test_loop_around_a_cusp_changes_the_assembly_mode():
    loop = track_loop(**LOOP)
    # the counts at the samples are the exact posture counts (an independent exact path)
    for k in (0, 1, 2, 24):
        assert len(loop.alphas[k]) == exact_count([3, *loop.legs[k]], GENERAL_GEOMETRY)
    assert {len(a) for a in loop.alphas} == {2, 4}  # the loop crosses the two branches at the cusp
    assert loop.mode_changed
    moved = [(a, b) for a, b in loop.permutation.items() if a != b]
    assert len(moved) == 1
    start, end = moved[0]
    assert abs(loop.alphas[0][start] - loop.alphas[0][end]) > 10  # a really different posture
    # every carried posture has a path through all samples, back to sample 0
    for path in loop.paths:
        assert path is None or len(path) == len(loop.legs) + 1


def test_a_loop_away_from_the_curve_changes_nothing():
    loop = track_loop(3, ("5", "3"), "0.1", GENERAL_GEOMETRY, samples=12)
    assert len({len(a) for a in loop.alphas}) == 1
    assert all(p is not None for p in loop.paths) and not loop.mode_changed
    assert all(a == b for a, b in loop.permutation.items())


def _rpr3(*args):
    return subprocess.run(
        [sys.executable, "-m", "rpr3", *args], capture_output=True, text=True, timeout=120
    )


def test_track_and_cusps_json_contracts():
    out = _rpr3(
        "track",
        "--sa",
        "3",
        "--center",
        "7.0752",
        "8.0376",
        "--radius",
        "0.2",
        "--geometry",
        "general",
        "--json",
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["mode_changed"] is True and data["samples"] == 48 and len(data["alphas"]) == 48
    out = _rpr3("cusps", "--sa", "2", "--json")
    assert out.returncode == 0 and json.loads(out.stdout) == {"sa": 2.0, "count": 0, "cusps": []}
    bad = _rpr3("track", "--sa", "3", "--center", "1", "1", "--radius", "2")
    assert bad.returncode == 2 and bad.stderr.splitlines()[-1].startswith("error: ")
