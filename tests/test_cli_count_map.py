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
    assert code == 0 and data["count"] == 3 and [r["multiplicity"] for r in data["circle_roots"]] == [1, 2, 1]
    assert [r["singular"] for r in data["circle_roots"]] == [False, True, False]
    assert data["separating"] and data["circle_roots_equal_postures"] and data["singular_count"] == 1
    assert data["legs"] == ["4", "7", "6"] and data["geometry"]["platform"]["b"] == "6/5 + 8*I/5"


def test_count_table(capsys) -> None:
    code, out, _ = run(capsys, "count", "--legs", "2", "7/2", "5/2")
    assert code == 0 and out.startswith("2 real postures") and "alpha (deg)" in out
    # one precision across commands: count's orientations are printed as solve prints alpha
    _, solved, _ = run(capsys, "solve", "--legs", "2", "7/2", "5/2")
    assert "19.1839" in out and "-19.1839" in out and "19.1839" in solved


def test_map_writes_svg(capsys, tmp_path) -> None:
    svg = tmp_path / "map.svg"
    code, out, _ = run(capsys, "map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8",
                       "--n", "30", "--svg", str(svg), "--json")
    summary = json.loads(out)
    assert code == 0 and svg.read_text().startswith("<?xml")
    assert sum(summary["counts"].values()) == 900
    assert summary["continuum"] == 0
    assert summary["resolved"] == assembly_mode_counts(2.0, (1.0, 8.0), (1.0, 8.0), 30, geometry=PAPER_GEOMETRY).resolved.sum()


@pytest.mark.parametrize("args", [
    ["map", "--sa", "2", "--sb-range", "8", "1", "--sc-range", "1", "8", "--n", "30", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "1", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "100000", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "ten", "--svg", "x.svg"],
    ["map", "--sa", "-1", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "--sc-range", "1", "8", "--n", "30", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "²", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "٣٠", "--svg", "x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "３０", "--svg", "x.svg"],  # noqa: RUF001 (fullwidth digits, refused)
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30", "--svg", "x.txt"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30", "--svg", "x"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30", "--svg", "no/such/x.svg"],
    ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "30", "--svg", "-", "--json"],
    ["count", "--legs", "1", "2", "x"],
    ["count", "--legs", "1", "2", "3", "--geometry", "no-such-design"],
])
def test_invalid_input_exits_2_with_usage_and_one_error_line(capsys, tmp_path, monkeypatch, args) -> None:
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, *args)
    lines = err.rstrip("\n").splitlines()
    assert code == 2 and out == "" and lines[0].startswith("usage: ") and lines[-1].startswith("error: ")
    assert sum(line.startswith("error:") for line in lines) == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # nothing written, no folder created


def test_unwritable_svg_exits_2(capsys, tmp_path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, _, err = run(capsys, "map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8",
                       "--n", "5", "--svg", str(blocker / "m.svg"))
    assert code == 2 and "does not exist" in err.splitlines()[-1] and blocker.is_file()
    (tmp_path / "dir.svg").mkdir()
    code, _, err = run(capsys, "map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8",
                       "--n", "5", "--svg", str(tmp_path / "dir.svg"))
    assert code == 2 and "not a regular file" in err.splitlines()[-1]


@pytest.mark.parametrize("suffix, magic", [("png", b"\x89PNG"), ("pdf", b"%PDF"), ("SVG", b"<?xml")])
def test_map_format_from_extension(capsys, tmp_path, suffix, magic) -> None:
    out_file = tmp_path / f"map.{suffix}"
    code, out, _ = run(capsys, "map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8",
                       "--n", "4", "--out", str(out_file), "--json")
    assert code == 0 and out_file.read_bytes().startswith(magic) and json.loads(out)["format"] == suffix.lower()


def test_map_svg_to_stdout() -> None:
    import os
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    done = subprocess.run([sys.executable, "-m", "rpr3", "map", "--sa", "2", "--sb-range", "1", "8",
                           "--sc-range", "1", "8", "--n", "4", "--svg", "-"], capture_output=True, cwd=root,
                          env={**os.environ, "PYTHONPATH": str(root)})
    assert done.returncode == 0 and done.stdout.startswith(b"<?xml") and done.stdout.rstrip().endswith(b"</svg>")
    assert done.stderr == b""
