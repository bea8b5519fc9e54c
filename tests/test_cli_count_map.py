"""The command line's ``count`` and ``map`` subcommands."""
from __future__ import annotations

import json

import pytest

from rpr3.cli import main
from rpr3.core.geometry import PAPER_GEOMETRY
from rpr3.numeric.modemap import assembly_mode_counts


def run(capsys, *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_count_json(capsys, tmp_path) -> None:
    geometry = tmp_path / "g.json"
    geometry.write_text(json.dumps({"base": {"A": "-3", "B": "-3-4*I", "C": "-4*I"},
                                    "platform": {"a": "1", "b": "6/5+8/5*I", "c": "2*I"}}))
    code, out, _ = run(capsys, "count", "--legs", "4", "7", "6", "--geometry", str(geometry), "--json")
    data = json.loads(out)
    assert code == 0 and data["count"] == 3 and data["multiplicities"] == [1, 2, 1]
    assert data["separating"] and data["circle_roots_equal_postures"] and data["singular"] == 1


def test_count_table(capsys) -> None:
    code, out, _ = run(capsys, "count", "--legs", "2", "7/2", "5/2")
    assert code == 0 and out.startswith("2 real assembly modes") and out.count("unit-circle root") == 2


def test_map_writes_svg(capsys, tmp_path) -> None:
    svg = tmp_path / "map.svg"
    code, out, _ = run(capsys, "map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8",
                       "--n", "30", "--svg", str(svg), "--json")
    summary = json.loads(out)
    assert code == 0 and svg.read_text().startswith("<?xml")
    assert sum(summary["counts"].values()) == 900
    assert summary["continuum"] == 0
    assert summary["resolved"] == assembly_mode_counts(PAPER_GEOMETRY, 2.0, (1.0, 8.0), (1.0, 8.0), 30).resolved


@pytest.mark.parametrize("args", [
    ["map", "--sa", "2", "--sb-range", "8", "1", "--sc-range", "1", "8", "--n", "30", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "1", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "100000", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "ten", "--svg", "x.svg"],
    ["map", "--sa", "-1", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "--sc-range", "1", "8", "--n", "30", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30"],
    ["count", "--legs", "1", "2", "x"],
])
def test_invalid_input_exits_2_with_one_line(capsys, tmp_path, monkeypatch, args) -> None:
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, *args)
    assert code == 2 and out == "" and err.count("\n") == 1 and err.startswith("error:")
    assert not (tmp_path / "x.svg").exists()


def test_unwritable_svg_exits_2(capsys, tmp_path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, _, err = run(capsys, "map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8",
                       "--n", "5", "--svg", str(blocker / "m.svg"))
    assert code == 2 and err.startswith("error: cannot write")
