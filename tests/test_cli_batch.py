"""``rpr3 batch`` and ``rpr3 map --out F.csv|.parquet``: tables in and out, exact counts, chunks, SIGINT, progress."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from fractions import Fraction
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
from conftest import sigint_as_in_a_terminal

from rpr3.certify.counting import exact_count
from rpr3.certify.postures import solve
from rpr3.cli import main
from rpr3.core.designs import SIX_MODE_GEOMETRY
from rpr3.core.geometry import PAPER_GEOMETRY
from rpr3.numeric.batch import solve_batch
from rpr3.numeric.limits import CONTINUUM
from rpr3.numeric.modemap import assembly_mode_counts

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "PYTHONPATH": str(ROOT)}


def read_csv(path: Path) -> tuple[dict, list[str], list[list[str]]]:
    """``(metadata, header, rows)`` of a table written by rpr3."""
    lines = path.read_text().splitlines()
    meta = json.loads(lines[0].removeprefix("# rpr3: "))
    body = [line for line in lines if not line.startswith("#")]
    return meta, body[0].split(","), [line.split(",") for line in body[1:]]


def test_counts_are_exact_for_legs_as_given(tmp_path, capsys):
    """Decimals, fractions no double holds, and six-mode legs: each count against exact_count on the legs given."""
    rows = [("2", "7/2", "5/2"), ("1/3", "1/2", "1/2"), ("3.5", "6", "7.5"), ("15", "16", "17"),
            ("15.000000000000000001", "16", "17"), ("7/3", "10/3", "13/3")]
    legs = tmp_path / "legs.csv"
    legs.write_text("s_a,s_b,s_c\n" + "".join(",".join(r) + "\n" for r in rows))
    out = tmp_path / "out.csv"
    assert main(["batch", "--in", str(legs), "--out", str(out), "--geometry", "six-mode"]) == 0
    meta, header, written = read_csv(out)
    assert header == ["s_a", "s_b", "s_c", "count", "resolved"]
    assert [tuple(r[:3]) for r in written] == rows                          # the legs as given
    assert [int(r[3]) for r in written] == [exact_count(list(r), geometry=SIX_MODE_GEOMETRY) for r in rows]
    assert [r[4] for r in written][1] == "true" and written[4][4] == "true"   # no double holds 1/3, 15.0...01
    assert meta["geometry"] == SIX_MODE_GEOMETRY.to_dict() and meta["command"] == "batch"
    assert meta["command_line"][:3] == ["batch", "--in", str(legs)]
    assert "6" in capsys.readouterr().out


def test_postures_to_parquet_are_those_of_solve_batch(tmp_path):
    rng = np.random.default_rng(4)
    legs = np.round(rng.uniform(1, 9, size=(500, 3)), 3)
    source = tmp_path / "legs.csv"
    source.write_text("s_a,s_b,s_c\n" + "".join(",".join(repr(x) for x in row) + "\n" for row in legs.tolist()))
    out = tmp_path / "out.parquet"
    assert main(["batch", "--in", str(source), "--out", str(out), "--postures", "--chunk", "128"]) == 0
    table = pq.read_table(out)
    reference = solve_batch(legs).columns()
    assert table.num_rows == 500 and table.column_names == list(reference)
    for name, values in reference.items():
        if name in ("s_a", "s_b", "s_c"):
            assert [float(x) for x in table[name].to_pylist()] == values.tolist()
        else:
            np.testing.assert_array_equal(table[name].to_numpy(), values)
    meta = json.loads(table.schema.metadata[b"rpr3"])
    assert meta["postures"] is True and meta["geometry"] == PAPER_GEOMETRY.to_dict()
    again = tmp_path / "again.parquet"                                      # parquet in, float legs
    assert main(["batch", "--in", str(out), "--out", str(again), "--postures"]) == 0
    assert pq.read_table(again).to_pandas().equals(table.to_pandas())     # NaN where NaN


def test_a_resolved_row_holds_the_certified_postures(tmp_path):
    source = tmp_path / "legs.csv"
    source.write_text("s_a,s_b,s_c\n7/3,10/3,13/3\n")
    out = tmp_path / "out.csv"
    assert main(["batch", "--in", str(source), "--out", str(out), "--postures"]) == 0
    _, header, (row,) = read_csv(out)
    exact = sorted(solve(["7/3", "10/3", "13/3"]).postures, key=lambda p: p.alpha)
    values = dict(zip(header, row))
    assert values["resolved"] == "true" and int(values["count"]) == len(exact)
    assert [float(values[f"alpha_{k + 1}"]) for k in range(len(exact))] == [p.alpha for p in exact]
    assert values[f"alpha_{len(exact) + 1}"] == ""                         # NaN past count


def test_chunks_do_not_change_the_table(tmp_path):
    rng = np.random.default_rng(9)
    source = tmp_path / "legs.csv"
    source.write_text("s_a,s_b,s_c\n" + "".join(f"{a:.4f},{b:.4f},{c:.4f}\n" for a, b, c in rng.uniform(1, 9, (300, 3))))
    tables = []
    for chunk in ("1", "7", "65536"):
        out = tmp_path / f"out{chunk}.csv"
        assert main(["batch", "--in", str(source), "--out", str(out), "--chunk", chunk, "--postures"]) == 0
        tables.append(read_csv(out)[1:])
    assert tables[0] == tables[1] == tables[2]


def test_map_table_is_the_grid_of_counts(tmp_path, capsys):
    out = tmp_path / "map.parquet"
    assert main(["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "3/2", "8", "--n", "7", "--out", str(out),
                 "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    modes = assembly_mode_counts(2.0, (1.0, 8.0), (1.5, 8.0), 7, geometry=PAPER_GEOMETRY)
    table = pq.read_table(out)
    assert table.column_names == ["s_a", "s_b", "s_c", "count", "resolved"] and table.num_rows == 49
    sb, sc = np.meshgrid(np.linspace(1, 8, 7), np.linspace(1.5, 8, 7))
    np.testing.assert_array_equal(table["s_b"].to_numpy(), sb.ravel())
    np.testing.assert_array_equal(table["s_c"].to_numpy(), sc.ravel())
    np.testing.assert_array_equal(table["count"].to_numpy(), modes.counts.ravel())
    for i in range(0, 49, 6):   # against the exact count of the double counted, independently
        s = [2.0, table["s_b"][i].as_py(), table["s_c"][i].as_py()]
        assert table["count"][i].as_py() == exact_count(s, geometry=PAPER_GEOMETRY)
    meta = json.loads(table.schema.metadata[b"rpr3"])
    assert (meta["sa"], meta["sb_range"], meta["sc_range"], meta["n"]) == ("2", ["1", "8"], ["3/2", "8"], 7)
    assert summary["format"] == "parquet" and sum(summary["counts"].values()) + summary["continuum"] == 49
    csv_out = tmp_path / "map.csv"
    assert main(["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "3/2", "8", "--n", "7",
                 "--out", str(csv_out)]) == 0
    rows = read_csv(csv_out)[2]
    assert [int(r[3]) for r in rows] == table["count"].to_pylist()


def test_to_arrow_and_to_pandas_hold_the_columns_and_the_geometry():
    sol = solve_batch([[2, 3.5, 2.5], [5, 5, 5]], geometry=SIX_MODE_GEOMETRY)
    table, frame = sol.to_arrow(), sol.to_pandas()
    assert table.column_names == list(frame.columns) == list(sol.columns())
    assert table["count"].to_pylist() == frame["count"].tolist() == sol.count.tolist()
    meta = json.loads(table.schema.metadata[b"rpr3"])
    assert meta["geometry"] == SIX_MODE_GEOMETRY.to_dict() == json.loads(frame.attrs["rpr3"])["geometry"]
    assert meta["count_continuum"] == CONTINUUM


def test_missing_pyarrow_is_one_line_naming_the_extra(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    monkeypatch.setitem(sys.modules, "pyarrow.parquet", None)
    source = tmp_path / "legs.csv"
    source.write_text("s_a,s_b,s_c\n2,3,4\n")
    code = main(["batch", "--in", str(source), "--out", str(tmp_path / "r.parquet")])
    err = capsys.readouterr().err
    assert code == 1 and err.count("\n") == 1 and "pip install 'rpr3-gauss[data]'" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["legs.csv"]
    with pytest.raises(ImportError, match=r"rpr3-gauss\[data\]"):
        solve_batch([[2, 3, 4]]).to_arrow()


@pytest.mark.slow
@pytest.mark.parametrize("command", ["batch", "map"])
def test_sigint_exits_130_and_leaves_no_file(tmp_path, command):
    source = tmp_path / "legs.csv"
    rng = np.random.default_rng(1)
    source.write_text("s_a,s_b,s_c\n" + "".join(f"{a:.6f},{b:.6f},{c:.6f}\n" for a, b, c in rng.uniform(1, 9, (400_000, 3))))
    argv = (["batch", "--in", str(source), "--out", str(tmp_path / "r.parquet"), "--postures"] if command == "batch"
            else ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "2000",
                  "--out", str(tmp_path / "m.csv")])
    proc = subprocess.Popen([sys.executable, "-m", "rpr3", *argv], cwd=tmp_path, env=ENV, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, preexec_fn=sigint_as_in_a_terminal)
    time.sleep(4)
    assert proc.poll() is None, proc.communicate()
    proc.send_signal(signal.SIGINT)
    err = proc.communicate(timeout=120)[1]
    assert proc.returncode == 130 and b"Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["legs.csv"]     # no output, no temporary file


def test_progress_on_a_terminal(tmp_path):
    """A progress bar on standard error when it is a terminal (100 columns), nothing when it is not."""
    import fcntl
    import pty
    import struct
    import termios

    source = tmp_path / "legs.csv"
    source.write_text("s_a,s_b,s_c\n" + "2,3.5,2.5\n" * 2000)
    argv = [sys.executable, "-m", "rpr3", "batch", "--in", str(source), "--out", str(tmp_path / "r.csv")]
    leader, follower = pty.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))
    proc = subprocess.Popen(argv, env=ENV, stdout=subprocess.DEVNULL, stderr=follower)
    os.close(follower)
    shown = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:  # the terminal closed with the process
            break
        if not chunk:
            break
        shown += chunk
    os.close(leader)
    assert proc.wait(timeout=300) == 0 and b"batch:" in shown and b"2000/2000" in shown
    quiet = subprocess.run(argv, env=ENV, capture_output=True, timeout=300)
    assert quiet.returncode == 0 and quiet.stderr == b""


def test_exact_fraction_legs_differ_from_their_doubles():
    """The reason for the exact re-solve: 1/3 and the double nearest it are different questions."""
    assert Fraction(repr(float(Fraction(1, 3)))) != Fraction(1, 3)
