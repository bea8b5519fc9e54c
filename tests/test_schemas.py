"""Every ``--json`` output validates against its packaged JSON Schema (draft 2020-12)."""
import json

import jsonschema
import pytest

from rpr3.core.designs import DESIGNS
from rpr3.core.geometry import PAPER_GEOMETRY, Geometry
from rpr3.schemas import COMMANDS, SCHEMA_VERSION, schema

#: (name, geometry, legs, status): the paper, the designs (six modes, singular, non-separating,
#: general), a positive-dimensional and an inconsistent question.
CASES = [
    ("paper", PAPER_GEOMETRY, ("2", "7/2", "5/2"), "finite"),
    *[(name, g, tuple(str(s) for s in legs), "finite") for name, (g, legs) in DESIGNS.items()],
    ("translation", Geometry(0, 6, "8*I", 0, 6, "8*I"), ("5", "5", "5"), "positive-dimensional"),
    ("collinear", Geometry(0, 2, 4, 0, 1, 2), ("1", "1", "1"), "inconsistent"),
]
IDS = [case[0] for case in CASES]


def validate(command, data):
    jsonschema.Draft202012Validator(schema(command)).validate(data)


def geometry_file(geometry, tmp_path):
    path = tmp_path / "g.json"
    path.write_text(json.dumps(geometry.to_dict()))
    return str(path)


@pytest.mark.parametrize("command", COMMANDS)
def test_schemas_are_valid_draft_2020_12(command):
    jsonschema.Draft202012Validator.check_schema(schema(command))
    assert schema(command)["properties"]["schema_version"]["const"] == SCHEMA_VERSION


def test_shared_definitions_agree_across_schemas():
    """Each schema is self-contained; a definition they share is the same in all of them."""
    seen = {}
    for command in COMMANDS:
        for name, definition in schema(command)["$defs"].items():
            assert seen.setdefault(name, definition) == definition, (command, name)


@pytest.mark.parametrize("name, geometry, legs, status", CASES, ids=IDS)
@pytest.mark.parametrize("command", ["solve", "basis", "count"])
def test_output_validates_and_echoes_inputs(cli_json, tmp_path, command, name, geometry, legs, status):
    data = cli_json(command, "--legs", *legs, "--geometry", geometry_file(geometry, tmp_path))
    validate(command, data)
    assert (data["schema_version"], data["command"], data["status"]) == (SCHEMA_VERSION, command, status)
    assert data["legs"] == list(legs) and data["geometry"] == geometry.to_dict()


@pytest.mark.parametrize("name, geometry, legs, status", CASES, ids=IDS)
def test_solve_and_count_agree_on_singular_postures(cli_json, tmp_path, name, geometry, legs, status):
    args = ("--legs", *legs, "--geometry", geometry_file(geometry, tmp_path))
    solved, counted = cli_json("solve", *args), cli_json("count", *args)
    assert solved["singular_count"] == sum(p["singular"] for p in solved["postures"])
    if counted["separating"] and status == "finite":
        assert counted["count"] == len(solved["postures"])
        assert counted["singular_count"] == solved["singular_count"]
        assert [r["singular"] for r in counted["circle_roots"]] == [p["singular"] for p in
                                                                     sorted(solved["postures"], key=lambda p: p["alpha"])]
    if name == "singular":
        assert counted["singular_count"] == solved["singular_count"] == 1
    if name == "non-separating":
        assert not counted["separating"] and counted["singular_count"] is None
        assert all(r["singular"] is None for r in counted["circle_roots"])


def test_map_output_validates_and_echoes_inputs(cli_json, tmp_path):
    out = tmp_path / "map.svg"
    data = cli_json("map", "--sa", "2", "--sb-range", "1", "15/2", "--sc-range", "1.5", "8", "--n", "4",
                    "--out", str(out))
    validate("map", data)
    assert (data["schema_version"], data["command"], data["format"]) == (SCHEMA_VERSION, "map", "svg")
    assert (data["sa"], data["sb_range"], data["sc_range"], data["n"]) == ("2", ["1", "15/2"], ["3/2", "8"], 4)
    assert data["geometry"] == PAPER_GEOMETRY.to_dict() and data["out"] == str(out)
    assert sum(data["counts"].values()) + data["continuum"] == 16


def test_map_counts_a_continuum_apart(cli_json, tmp_path):
    data = cli_json("map", "--geometry", geometry_file(CASES[-2][1], tmp_path), "--sa", "5",
                    "--sb-range", "4", "6", "--sc-range", "4", "6", "--n", "3", "--out", str(tmp_path / "m.svg"))
    validate("map", data)
    assert data["continuum"] >= 1 and sum(data["counts"].values()) + data["continuum"] == 9


def test_schema_rejects_a_wrong_type():
    """The schemas are strict: a count given as a string, or an unknown key, is refused."""
    with pytest.raises(jsonschema.ValidationError):
        validate("count", {"schema_version": SCHEMA_VERSION, "command": "count", "count": "2"})


def test_results_have_short_reprs():
    from rpr3.algebra.shape import shape_basis
    from rpr3.certify.counting import count_real_postures
    from rpr3.certify.postures import solve
    from rpr3.certify.separating import separating_shape
    from rpr3.core.ideal import position_ideal
    from rpr3.numeric.batch import solve_batch

    legs = (2, "7/2", "5/2")
    solution = solve(legs)
    results = [solution, solution.postures[0], solution.shape, count_real_postures(legs),
               shape_basis(position_ideal(legs)), solve_batch([[2, 3.5, 2.5]] * 1000),
               separating_shape(solution.legs, DESIGNS["non-separating"][0])]
    for result in results:
        assert len(repr(result)) < 200, repr(result)[:300]
    assert repr(results[3]) == "ModeCount(status='finite', count=2, method='unit circle')"
    assert repr(results[5]) == "BatchSolution(N=1000, postures=2000, resolved=0, continuum=0)"
