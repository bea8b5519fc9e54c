"""Postures carried along loops of legs (rpr3.singular.track), against a pose-space continuation that shares no code.

The reference (``tests/pose_reference.py``) continues one posture at a time
in float64 along a polyline that follows the same circle of legs, with
predictor-corrector steps and no proof: it neither uses interval arithmetic
nor the eliminant nor rpr3's start postures' boxes.  The permutations, the
meetings and the sign of ``det J`` along each path must agree.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from fractions import Fraction

import jsonschema
import pose_reference as pr
import pytest

from rpr3.core.designs import GENERAL_GEOMETRY, SIX_MODE_GEOMETRY
from rpr3.core.geometry import Geometry
from rpr3.errors import InputError
from rpr3.schemas import schema
from rpr3.singular.curve import singular_curve
from rpr3.singular.track import track_loop

SIX_LOOP = {"sa": 15, "center": ("14.00296", "6.19513"), "radius": "1/50", "geometry": SIX_MODE_GEOMETRY}
GENERAL_LOOP = {"sa": 3, "center": ("7.0752", "8.0376"), "radius": "1/5", "geometry": GENERAL_GEOMETRY}


def _design(g: Geometry) -> pr.Design:
    return pr.Design(*(str(z) for z in (*g.base, *g.platform)))


def _polyline(track, points: int = 4000) -> list[tuple[float, float]]:
    n = len(track.path.pieces)
    return [track.path.point(n * k / points) for k in range(points + 1)]


def _reference(track):
    """The oracle's continuation of each start posture of ``track`` along the same loop.

    Returns ``(result, end)`` per start posture of ``track``, ``end`` the index (in
    ``track.start_postures``) of the posture the oracle comes back to, None if lost.
    """
    design = _design(track.geometry)
    starts = pr.solve_legs(design, (track.sa, *track.path.start))
    ours = [(math.radians(theta), math.radians(alpha)) for alpha, theta in track.start_postures]
    assert len(starts) == len(ours)
    assert all(min(pr.torus_distance((s.theta, s.alpha), p) for p in ours) < 1e-9 for s in starts)
    path = _polyline(track)
    out = []
    for pose in ours:
        res = pr.continue_posture(design, track.sa, path, starts[pr.match_posture(starts, pose)])
        out.append((res, None if res.lost else min(range(len(ours)), key=lambda j: pr.torus_distance(res.end, ours[j]))))
    return out


@pytest.fixture(scope="module")
def six_loop():
    return track_loop(**SIX_LOOP, samples=48)


@pytest.fixture(scope="module")
def general_loop():
    return track_loop(**GENERAL_LOOP, samples=48)


@pytest.mark.parametrize("name", ["six_loop", "general_loop"])
def test_permutation_and_meetings_match_a_pose_space_continuation(name, request):
    track = request.getfixturevalue(name)
    reference = _reference(track)  # the oracle finds the same start postures, independently
    for carried, (res, end) in zip(track.carried, reference):
        if carried.met is None:
            assert not res.lost and end == carried.end
            assert not res.det_sign_changed  # and it stayed on one side of the singular curve
        else:
            assert res.lost
            assert math.dist(res.lost_at, (carried.met.sb, carried.met.sc)) < 1e-4


def test_the_cusp_loop_is_a_non_singular_mode_change(six_loop):
    """Round the six-mode cusp, one posture comes back as another with |det J| bounded away from zero."""
    assert len(six_loop.carried) == 6 and six_loop.mode_changed
    moved = [c for c in six_loop.carried if c.end is not None and c.end != c.start]
    assert len(moved) == 1 and moved[0].min_abs_det > 1
    a0, a1 = six_loop.start_postures[moved[0].start][0], six_loop.start_postures[moved[0].end][0]
    assert abs(a0 - a1) > 4  # a different posture, not the same one a little moved
    met = [c for c in six_loop.carried if c.met is not None]
    assert sorted(c.start for c in met) == sorted(c.met.partner for c in met)  # they met each other


def test_meetings_lie_on_the_singular_curve(six_loop, general_loop):
    for track in (six_loop, general_loop):
        curve = singular_curve(track.sa, geometry=track.geometry)
        for c in track.carried:
            if c.met is None:
                continue
            crossings = curve.crossings(Fraction(c.met.sb).limit_denominator(10**12))
            assert min(abs(x - c.met.sc) for x in crossings) < 1e-6


def test_the_loop_crosses_a_line_of_shared_orientations_without_losing_a_posture(six_loop):
    """Two postures share an orientation on the line alpha = 1.70496 deg through the loop: both are carried."""
    alphas = [(c.start, [s[0] for s in c.samples if s is not None]) for c in six_loop.carried]
    lost = [c.start for c in six_loop.carried if c.met is not None]
    assert len(lost) == 2  # only the two that really meet at a fold
    assert sum(min(a) < 1.70496 < max(a) for _, a in alphas) >= 2  # the twins cross the line together


def test_a_loop_away_from_the_curve_changes_nothing():
    loop = track_loop(3, ("5", "3"), "1/10", geometry=GENERAL_GEOMETRY, samples=12)
    assert all(c.met is None and c.end == c.start for c in loop.carried) and not loop.mode_changed
    assert all(len(c.samples) == 13 and None not in c.samples for c in loop.carried)


def test_samples_are_output_points_not_steps(general_loop):
    coarse = track_loop(**GENERAL_LOOP, samples=4)
    assert coarse.permutation == general_loop.permutation
    assert len(coarse.sample_points) == 5


@pytest.mark.parametrize(
    "kwargs",
    [{"samples": 0}, {"samples": 10**6}, {"turns": 0}, {"radius": "-1"}, {"center": ("0.001", "0.001")}],
)
def test_bad_loops_are_refused(kwargs):
    with pytest.raises(InputError):
        track_loop(**{**GENERAL_LOOP, "samples": 8, **kwargs})


def _rpr3(*args):
    return subprocess.run([sys.executable, "-m", "rpr3", *args], capture_output=True, text=True, timeout=300)


def test_track_command_json_validates(tmp_path):
    out = _rpr3("track", "--sa", "3", "--center", "7.0752", "8.0376", "--radius", "1/5", "--geometry", "general",
                "--samples", "12", "--json", "--out", str(tmp_path / "loop.csv"))
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    jsonschema.validate(data, schema("track"))
    assert data["mode_changed"] is True and data["sa"] == "3" and data["radius"] == "1/5"
    table = (tmp_path / "loop.csv").read_text().splitlines()
    assert table[0] == "s,sb,sc,posture,alpha,theta_a" and len(table) > 13


@pytest.mark.parametrize(
    "args",
    [
        ["--sa", "3", "--center", "1", "1", "--radius", "2"],  # leaves s > 0
        ["--sa", "nan", "--center", "1", "1", "--radius", "1/2"],
        ["--sa", "3", "--center", "7", "8", "--radius", "1/5", "--samples", "12x"],
        ["--sa", "3", "--center", "7", "8", "--radius", "1/5", "--out", "/no/such/folder/x.csv"],
        ["--sa", "3", "--center", "7", "8", "--radius", "1/5", "--out", "loop.txt"],
    ],
)
def test_track_command_refuses_bad_input_in_one_line(args):
    out = _rpr3("track", "--geometry", "general", *args)
    assert out.returncode == 2 and out.stderr.splitlines()[-1].startswith("error: ") and "Traceback" not in out.stderr
