"""Nodes of the singular curve (rpr3.singular.nodes) and the ``singular`` command.

Checked without rpr3's node code: the pose-space oracle (``tests/pose_reference.py``,
60-digit mpmath from the leg map written out by hand) evaluates ``det J`` and
the legs at the two postures reported for a crunode; the exact crossings of
small circles with the curve (``SingularCurve.circle_crossings``, exact
root isolation of a univariate restriction) and exact posture counts show
the local picture: four branch ends at a crunode, none at an acnode, where the
count does not change.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from fractions import Fraction

import jsonschema
import mpmath
import pose_reference as pr
import pytest

from rpr3.certify.counting import exact_count
from rpr3.core.designs import GENERAL_GEOMETRY, SIX_MODE_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
from rpr3.schemas import schema
from rpr3.singular.curve import singular_curve
from rpr3.singular.nodes import nodes


def _design(g: Geometry) -> pr.Design:
    return pr.Design(*(str(z) for z in (*g.base, *g.platform)))


@pytest.fixture(scope="module")
def six_nodes():
    return nodes(15, geometry=SIX_MODE_GEOMETRY)


def test_crunodes_are_two_singular_postures_with_the_same_legs(six_nodes):
    design = _design(SIX_MODE_GEOMETRY)
    crunodes = [n for n in six_nodes if n.kind == "crunode"]
    assert len(crunodes) == len(six_nodes) == 6
    with mpmath.workdps(40):
        for n in crunodes:
            (a1, t1), (a2, t2) = n.postures
            assert pr.torus_distance((math.radians(t1), math.radians(a1)), (math.radians(t2), math.radians(a2))) > 1e-3
            for alpha, theta in n.postures:
                th, al = mpmath.radians(theta), mpmath.radians(alpha)
                (j11, j12), (j21, j22) = pr.jacobian(design, 15, th, al)
                scale = mpmath.sqrt(j11**2 + j12**2) * mpmath.sqrt(j21**2 + j22**2)
                assert abs(pr.det_j(design, 15, th, al)) < 1e-11 * scale  # singular (angles known to ~1e-14)
                _, sb, sc = pr.leg_lengths(design, 15, th, al)
                assert abs(sb - n.sb) < 1e-11 and abs(sc - n.sc) < 1e-11


def test_four_branch_ends_round_a_crunode(six_nodes):
    curve = singular_curve(15, geometry=SIX_MODE_GEOMETRY)
    for n in six_nodes:
        centre = (Fraction(n.sb).limit_denominator(10**9), Fraction(n.sc).limit_denominator(10**9))
        assert len(curve.circle_crossings(centre, Fraction(1, 10**4))) == 4


def test_an_acnode_is_isolated_and_changes_no_count():
    (acnode,) = nodes(3, geometry=GENERAL_GEOMETRY)
    assert acnode.kind == "acnode" and acnode.postures == ()
    curve = singular_curve(3, geometry=GENERAL_GEOMETRY)
    centre = (Fraction(acnode.sb).limit_denominator(10**9), Fraction(acnode.sc).limit_denominator(10**9))
    for r in (Fraction(1, 10**3), Fraction(1, 10**5)):
        assert curve.circle_crossings(centre, r) == []  # no branch through the point
    counts = {exact_count([3, centre[0] + dx, centre[1] + dy], geometry=GENERAL_GEOMETRY)
              for dx, dy in ((Fraction(1, 1000), 0), (0, Fraction(1, 1000)), (-Fraction(1, 1000), 0), (0, -Fraction(1, 1000)))}
    assert len(counts) == 1
    # the real postures there are all regular: the two singular ones are a complex pair
    design = _design(GENERAL_GEOMETRY)
    for p in pr.solve_legs(design, (3, acnode.sb, acnode.sc)):
        (j11, j12), (j21, j22) = pr.jacobian(design, 3, p.theta, p.alpha)
        assert abs(p.det_j) > 1e-3 * mpmath.sqrt(j11**2 + j12**2) * mpmath.sqrt(j21**2 + j22**2)


def test_the_paper_design_has_no_node_at_s_a_2():
    assert nodes(2, geometry=PAPER_GEOMETRY) == []


def test_singular_command_json_and_table(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "rpr3", "singular", "--sa", "3", "--geometry", "general", "--n", "12",
         "--json", "--out", str(tmp_path / "curve.csv")],
        capture_output=True, text=True, timeout=300,
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    jsonschema.validate(data, schema("singular"))
    assert data["sa"] == "3" and data["degree"] == 12 and [n["kind"] for n in data["nodes"]] == ["acnode"]
    assert len(data["cusps"]) == 4 and data["points"]
    lines = (tmp_path / "curve.csv").read_text().splitlines()
    assert lines[0].startswith("# rpr3 singular: s_a = 3") and lines[2] == "sb,sc,line"
    assert len(lines) - 3 == len(data["points"])


@pytest.mark.parametrize(
    "args",
    [["--sa", "0"], ["--sa", "3", "--n", "0"], ["--sa", "3", "--sb-range", "5", "2"], ["--sa", "3", "--out", "x.txt"]],
)
def test_singular_command_refuses_bad_input(args):
    out = subprocess.run([sys.executable, "-m", "rpr3", "singular", *args], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and out.stderr.splitlines()[-1].startswith("error: ")
