import json

import pytest
from sympy import I, Rational

from rpr3.core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY, Geometry, geometry_from_dict, load_geometry, parse_legs
from rpr3.core.numbers import MAX_DIGITS, InputError

PAPER_JSON = {"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}}


def test_paper_geometry_data():
    g = PAPER_GEOMETRY
    assert (g.d_ab, g.d_ac, g.p_ab, g.p_ac) == (6, 8 * I, 3, 4 * I)
    assert g.is_similar()
    assert PAPER_EXAMPLES["example1"] == (2, Rational(7, 2), Rational(5, 2))


def test_geometry_from_json_equals_the_paper(tmp_path):
    path = tmp_path / "g.json"
    path.write_text(json.dumps(PAPER_JSON))
    assert load_geometry(str(path)) == PAPER_GEOMETRY
    assert geometry_from_dict(PAPER_GEOMETRY.to_dict()) == PAPER_GEOMETRY


def test_json_floats_are_read_from_their_text(tmp_path):
    path = tmp_path / "g.json"
    path.write_text('{"base": {"A": 0, "B": 6.1, "C": "8*I"}, "platform": {"a": 0, "b": 3, "c": "4*I"}}')
    assert Rational(61, 10) == load_geometry(str(path)).B


@pytest.mark.parametrize("points", [(0, 0, "8*I"), ("1+I", 2, "1+I"), (5, "8*I", "8*I")])
def test_coincident_joints_are_refused(points):
    with pytest.raises(InputError, match="coincide"):
        Geometry(*points, 0, 3, 4 * I)
    with pytest.raises(InputError, match="coincide"):
        Geometry(0, 6, 8 * I, *points)


@pytest.mark.parametrize("points", [(0, 6, 12), (1 + I, 2 + 2 * I, 3 + 3 * I), ("-1", "5/2", "1e3")])
def test_collinear_joints_are_a_valid_design(points):
    assert Geometry(*points, 0, 3, 4 * I).is_collinear() == (True, False)
    assert Geometry(0, 6, 8 * I, *points).is_collinear() == (False, True)


@pytest.mark.parametrize("data", [
    [],
    {"base": PAPER_JSON["base"]},
    {"base": PAPER_JSON["base"], "platform": PAPER_JSON["platform"], "extra": 1},
    {"base": {"A": "0", "B": "6"}, "platform": PAPER_JSON["platform"]},
    {"base": {"A": "0", "B": "6", "D": "8*I"}, "platform": PAPER_JSON["platform"]},
    {"base": {"A": "0", "B": "6", "C": [8]}, "platform": PAPER_JSON["platform"]},
    {"base": {"A": "0", "B": "six", "C": "8*I"}, "platform": PAPER_JSON["platform"]},
    {"base": {"A": "0", "B": True, "C": "8*I"}, "platform": PAPER_JSON["platform"]},
    {"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": None}},
    {"base": {"A": "0", "B": "1" * (MAX_DIGITS + 1), "C": "8*I"}, "platform": PAPER_JSON["platform"]},
])
def test_malformed_geometry_is_refused(data):
    with pytest.raises(InputError):
        geometry_from_dict(data)


@pytest.mark.parametrize("content", [
    "not json", "{", '{"base": ' + "[" * 10000 + "]" * 10000 + "}",
    '{"base": {"A": ' + "9" * 5000 + '}}', b"\xff\xfe".decode("latin-1"),
])
def test_hostile_geometry_files(tmp_path, content):
    path = tmp_path / "g.json"
    path.write_text(content)
    with pytest.raises(InputError):
        load_geometry(str(path))


def test_missing_file():
    with pytest.raises(InputError, match="cannot read"):
        load_geometry("/nonexistent/geometry.json")


@pytest.mark.parametrize("legs", [[1, 2], [1, 2, 3, 4], "123", [0, 1, 1], [-1, 2, 2], ["nan", 1, 1], [float("inf"), 1, 1]])
def test_bad_legs(legs):
    with pytest.raises(InputError):
        parse_legs(legs)
