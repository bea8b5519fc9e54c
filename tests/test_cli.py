import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

from rpr3._version import __version__
from rpr3.cli import build_parser, main
from rpr3.core.ideal import VARIABLE_NAMES
from rpr3.core.numbers import MAX_DIGITS


def assert_usage_error(code, out, err):
    """Exit 2, nothing on stdout, the usage, then exactly one ``error:`` line, last."""
    lines = err.rstrip("\n").splitlines()
    assert code == 2 and out == "" and "Traceback" not in err
    assert lines[0].startswith("usage: ") and lines[-1].startswith("error: ")
    assert sum(line.startswith("error:") for line in lines) == 1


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
    assert len(data["roots"]) == 4 and all(len(r["value"]) == 2 and r["on_unit_circle"] for r in data["roots"])
    # each posture's alpha is -arg of a root cisbar_alpha of the printed eliminant, to the printed accuracy
    arguments = [-math.degrees(math.atan2(r["value"][1], r["value"][0])) for r in data["roots"]]
    for p in data["postures"]:
        assert min(abs((p["alpha"] - a + 180) % 360 - 180) for a in arguments) < 1e-9
    assert len(data["postures"]) == 4
    for p in data["postures"]:
        assert {"theta_a", "theta_b", "theta_c", "alpha", "platform", "multiplicity", "enclosure_radius"} <= set(p)
        assert p["multiplicity"] == 1 and 0 < p["enclosure_radius"] < 1e-12
        assert len(p["platform"]) == 3
    assert sorted(round(p["alpha"], 2) for p in data["postures"]) == [-107.36, -17.55, 17.55, 107.36]


def test_geometry_file(tmp_path, capsys):
    path = tmp_path / "g.json"
    path.write_text(json.dumps({"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}}))
    code, out, _ = run(capsys, "solve", "--legs", "2", "7/2", "5/2", "--geometry", str(path), "--json")
    assert code == 0 and len(json.loads(out)["postures"]) == 2


def test_readable_table(capsys):
    code, out, _ = run(capsys, "solve", "--legs", "2", "7/2", "5/2")
    assert code == 0 and "2 real postures" in out and "60.7478" in out and "19.1839" in out
    assert "theta_a (deg)" in out and "alpha (deg)" in out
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
    '{"base": {"A": "0", "B": "' + "7" * (MAX_DIGITS + 1) + '", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}}',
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
def test_invalid_input_exits_2_with_usage_and_one_error_line(capsys, args):
    code, out, err = run(capsys, *args)
    assert_usage_error(code, out, err)


@pytest.mark.parametrize("content", BAD_GEOMETRIES)
def test_bad_geometry_files_exit_2(tmp_path, capsys, content):
    path = tmp_path / "g.json"
    path.write_text(content)
    code, out, err = run(capsys, "solve", "--legs", "2", "7/2", "5/2", "--geometry", str(path))
    assert_usage_error(code, out, err)


def test_module_entry_point_no_traceback():
    ok = subprocess.run([sys.executable, "-m", "rpr3", "solve", "--legs", "2", "7/2", "5/2", "--json"],
                        capture_output=True, text=True, check=True)
    assert len(json.loads(ok.stdout)["postures"]) == 2
    bad = subprocess.run([sys.executable, "-m", "rpr3", "solve", "--legs", "x", "1", "1"], capture_output=True, text=True)
    assert_usage_error(bad.returncode, bad.stdout, bad.stderr)
    assert bad.stderr.startswith("usage: python -m rpr3 solve ")


ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "PYTHONPATH": str(ROOT)}
SOLVE = ["solve", "--legs", "2", "7/2", "5/2", "--json"]


def rpr3(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "rpr3", *args], capture_output=True, text=True, env=ENV,
                          cwd=ROOT, **kwargs)


def _modules_loaded_by(*args):
    probe = ("import sys, runpy; sys.argv = ['rpr3', *sys.argv[1:]]\n"
             "try:\n    runpy.run_module('rpr3', run_name='__main__')\nexcept SystemExit:\n    pass\n"
             "print(sorted({m.split('.')[0] for m in sys.modules}), file=sys.stderr)")
    done = subprocess.run([sys.executable, "-c", probe, *args], capture_output=True, text=True, env=ENV, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return done.stderr.splitlines()[-1]


def test_solve_loads_neither_numba_nor_matplotlib():
    loaded = _modules_loaded_by(*SOLVE)
    assert "'numba'" not in loaded and "'matplotlib'" not in loaded


def test_solve_does_not_load_sympy():
    assert "'sympy'" not in _modules_loaded_by(*SOLVE)


def test_help_and_version_load_no_heavy_library():
    for args in (["--help"], ["solve", "--help"], ["--version"]):
        loaded = _modules_loaded_by(*args)
        assert not any(f"'{m}'" in loaded for m in ("sympy", "numba", "matplotlib", "numpy")), (args, loaded)


def test_prog_name_follows_the_invocation():
    assert build_parser("rpr3").format_usage().startswith("usage: rpr3 ")
    assert rpr3("--help").stdout.startswith("usage: python -m rpr3 ")
    script = subprocess.run([sys.executable, "-c", "import sys; sys.argv[0] = '/usr/bin/rpr3'; "
                             "from rpr3.cli import main; sys.exit(main(['--help']))"],
                            capture_output=True, text=True, env=ENV)
    assert script.stdout.startswith("usage: rpr3 ")


def test_help_lists_every_subcommand_in_plain_text(capsys):
    code, out, _ = run(capsys, "--help")
    assert code == 0 and "``" not in out and ":mod:" not in out
    for command in ("solve", "basis", "count", "map", "batch"):
        assert command in out
        sub_code, sub_out, _ = run(capsys, command, "--help")
        assert sub_code == 0 and sub_out.startswith("usage: ") and f" {command} " in sub_out and "``" not in sub_out


def test_version(capsys):
    code, out, _ = run(capsys, "--version")
    assert code == 0 and out == f"rpr3 {__version__}\n"


@pytest.mark.parametrize("name", ["paper", "gsr", "six-mode", "singular", "non-separating", "general"])
def test_geometry_by_name(capsys, name):
    code, out, _ = run(capsys, "count", "--legs", "2", "7/2", "5/2", "--geometry", name, "--json")
    assert code == 0 and json.loads(out)["status"] in ("finite", "inconsistent")


def test_six_mode_design_by_name(capsys):
    code, out, _ = run(capsys, "count", "--legs", "15", "16", "17", "--geometry", "six-mode", "--json")
    assert code == 0 and json.loads(out)["count"] == 6


def test_geometry_from_stdin():
    paper = json.dumps({"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}})
    done = rpr3(*SOLVE, "--geometry", "-", input=paper)
    assert done.returncode == 0 and len(json.loads(done.stdout)["postures"]) == 2


@pytest.mark.parametrize("payload", ["[" * 3000 + "]" * 3000, "[" * 900 + "]" * 900, " " * 5000 + "{}",
                                     '{"base": 1, "platform": 2}\x1b[2J'])
def test_hostile_geometry_on_stdin_is_one_error_line(payload):
    done = rpr3(*SOLVE, "--geometry", "-", input=payload)
    assert_usage_error(done.returncode, done.stdout, done.stderr)
    assert "\x1b" not in done.stderr


def test_control_characters_in_echoed_input_are_escaped(capsys):
    code, out, err = run(capsys, "solve", "--legs", "2", "7/2", "5\x1b[31m")
    assert_usage_error(code, out, err)
    assert "\x1b" not in err and "\\x1b" in err


def test_closed_pipe_exits_quietly():
    proc = subprocess.Popen([sys.executable, "-m", "rpr3", *SOLVE], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            env=ENV, cwd=ROOT)
    proc.stdout.close()  # the reader leaves before anything is written
    with proc.stderr:
        err = proc.stderr.read().decode()
    assert proc.wait() == 1 and err == ""


def test_full_disk_is_one_error_line():
    with open("/dev/full", "w") as full:
        done = subprocess.run([sys.executable, "-m", "rpr3", *SOLVE], stdout=full, stderr=subprocess.PIPE,
                              text=True, env=ENV, cwd=ROOT)
    assert done.returncode == 1 and done.stderr == "error: cannot write to standard output: No space left on device\n"


def test_closed_stdout_is_one_error_line():
    done = subprocess.run(f"exec {sys.executable} -m rpr3 {' '.join(SOLVE)} >&-", shell=True,
                          stderr=subprocess.PIPE, text=True, env=ENV, cwd=ROOT)
    assert done.returncode == 1 and done.stderr == "error: standard output is closed\n"


def test_basis_does_not_solve(capsys, monkeypatch):
    import rpr3.certify.postures as postures
    monkeypatch.setattr(postures, "solve", lambda *a, **k: pytest.fail("basis ran the posture solve"))
    code, out, _ = run(capsys, "basis", "--legs", "2", "7/2", "5/2", "--json")
    assert code == 0 and json.loads(out)["status"] == "finite"


def test_count_does_not_load_sympy():
    """count takes the certified FLINT route of solve: sympy only where the closed form cannot decide."""
    assert "'sympy'" not in _modules_loaded_by("count", "--legs", "2", "7/2", "5/2", "--json")


def test_a_missing_optional_library_names_its_extra(capsys, monkeypatch):
    """A command that imports a missing optional library (dask: the sweep extra) says how to install it, in one line."""
    import rpr3.cli

    def needs_dask(args):
        import dask.distributed  # noqa: F401

    for name in ("dask", "dask.distributed", "distributed"):
        monkeypatch.setitem(sys.modules, name, None)
    monkeypatch.setitem(rpr3.cli._COMMANDS, "solve", needs_dask)
    code = main(["solve", "--legs", "2", "3", "4"])
    err = capsys.readouterr().err
    assert code == 1 and err.count("\n") == 1 and "pip install 'rpr3-gauss[sweep]'" in err, err
