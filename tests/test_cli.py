import json
import subprocess
import sys

import pytest
import sympy

from rpr3.cli import main
from rpr3.core.ideal import VARIABLE_NAMES


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_basis_json_contract(capsys):
    code, out, err = run(capsys, "basis", "--legs", "2", "7/2", "5/2", "--json")
    data = json.loads(out)
    assert code == 0 and err == ""
    assert data["variables"] == list(VARIABLE_NAMES)
    names = {n: sympy.Symbol(n) for n in data["variables"]}
    polys = [sympy.sympify(p, locals=names) for p in data["basis"]]
    assert len(polys) == 8
    assert sympy.expand(polys[-1] - (names["cisbar_alpha"] ** 4 - sympy.Rational(213, 50) * names["cisbar_alpha"] ** 3
                                     + sympy.Rational(165857, 25600) * names["cisbar_alpha"] ** 2
                                     - sympy.Rational(213, 50) * names["cisbar_alpha"] + 1)) == 0


def test_solve_json_contract(capsys):
    code, out, _ = run(capsys, "solve", "--legs", "7/2", "6", "15/2", "--json")
    data = json.loads(out)
    assert code == 0
    assert data["eliminant"]["variable"] == "cisbar_alpha"
    assert data["eliminant"]["coefficients"] == ["1", "-131/100", "12409/14400", "-131/100", "1"]
    assert data["self_inversive"] is True
    assert len(data["roots"]) == 4 and all(len(r) == 2 for r in data["roots"])
    assert len(data["postures"]) == 4
    for p in data["postures"]:
        assert {"theta_a", "theta_b", "theta_c", "alpha", "platform"} <= set(p)
        assert len(p["platform"]) == 3
    assert sorted(round(p["alpha"], 2) for p in data["postures"]) == [-107.36, -17.55, 17.55, 107.36]


def test_geometry_file(tmp_path, capsys):
    path = tmp_path / "g.json"
    path.write_text(json.dumps({"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}}))
    code, out, _ = run(capsys, "solve", "--legs", "2", "7/2", "5/2", "--geometry", str(path), "--json")
    assert code == 0 and len(json.loads(out)["postures"]) == 2


def test_readable_table(capsys):
    code, out, _ = run(capsys, "solve", "--legs", "2", "7/2", "5/2")
    assert code == 0 and "2 real postures" in out and "60.75" in out and "19.18" in out
    code, out, _ = run(capsys, "basis", "--legs", "2", "7/2", "5/2")
    assert code == 0 and out.count("g") >= 8


def test_no_real_posture_exits_zero(capsys):
    code, out, _ = run(capsys, "solve", "--legs", "1", "1", "1", "--json")
    data = json.loads(out)
    assert code == 0 and data["postures"] == [] and "no real posture" in data["message"]


def test_positive_dimensional_exits_zero(tmp_path, capsys):
    path = tmp_path / "g.json"
    path.write_text(json.dumps({"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "6", "c": "8*I"}}))
    code, out, _ = run(capsys, "solve", "--legs", "5", "5", "5", "--geometry", str(path), "--json")
    data = json.loads(out)
    assert code == 0 and data["status"] == "positive-dimensional" and data["eliminant"] is None
    assert "infinitely many" in data["message"]


BAD_GEOMETRIES = [
    "not json",
    '{"base": {"A": "0", "B": "6", "C": "8*I"}}',
    '{"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "0", "c": "4*I"}}',
    '{"base": {"A": "0", "B": "os.system(1)", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}}',
    '{"base": {"A": "0", "B": "' + "7" * 10000 + '", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}}',
]


@pytest.mark.parametrize("args", [
    ["solve", "--legs", "0", "1", "1"],
    ["solve", "--legs", "-1", "2", "2"],
    ["solve", "--legs", "nan", "1", "1"],
    ["solve", "--legs", "inf", "1", "1"],
    ["solve", "--legs", "1", "2"],
    ["solve", "--legs", "1", "2", "3", "4"],
    ["solve"],
    ["frobnicate", "--legs", "1", "2", "3"],
    ["solve", "--legs", "1", "2", "3", "--geometry", "/nonexistent.json"],
])
def test_invalid_input_exits_2_with_one_line(capsys, args):
    code, out, err = run(capsys, *args)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("error: ")


@pytest.mark.parametrize("content", BAD_GEOMETRIES)
def test_bad_geometry_files_exit_2(tmp_path, capsys, content):
    path = tmp_path / "g.json"
    path.write_text(content)
    code, out, err = run(capsys, "solve", "--legs", "2", "7/2", "5/2", "--geometry", str(path))
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1


def test_module_entry_point_no_traceback():
    ok = subprocess.run([sys.executable, "-m", "rpr3", "solve", "--legs", "2", "7/2", "5/2", "--json"],
                        capture_output=True, text=True, check=True)
    assert len(json.loads(ok.stdout)["postures"]) == 2
    bad = subprocess.run([sys.executable, "-m", "rpr3", "solve", "--legs", "x", "1", "1"], capture_output=True, text=True)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr and len(bad.stderr.strip().splitlines()) == 1
