"""A corpus of hostile inputs, walked through every command: each is answered (exit 0) or refused (exit 2).

The contract of every command (rpr3.cli): a refusal is the usage line and one
``error:`` line on standard error naming the option, nothing on standard
output, exit 2, no traceback and no file left behind; an answer exits 0 and its
``--json`` validates against the command's schema.  The corpus is a table,
:data:`CASES`: one row per input, ``(id, argv, expected exit status)``, where
``argv`` may name the fixtures ``{tmp}`` (an empty folder), ``{legs}`` (a
table of legs) and the special files below; a command added to the package
adds its rows (see :func:`hostile_numbers`).
"""
from __future__ import annotations

import json
import os
import shutil
import stat
from pathlib import Path

import jsonschema
import pytest
from conftest import AS_NOBODY, require_nobody_can_run_python

from rpr3.cli import main
from rpr3.core.numbers import MAX_DIGITS
from rpr3.schemas import COMMANDS, schema

#: Numbers the grammar must refuse wherever a positive rational is asked for.
BAD_NUMBERS = {
    "empty": "", "blank": " ", "word": "abc", "nan": "nan", "NaN": "NaN", "inf": "inf", "minus-inf": "-inf",
    "zero": "0", "negative": "-1", "div-zero": "1/0", "underscore": "1_000", "arabic-indic": "٣",
    "fullwidth": "３", "superscript": "2²", "exponent-too-large": f"1e{MAX_DIGITS + 1}",  # noqa: RUF001
    "too-long": "1" * (MAX_DIGITS + 1), "nul": "1\x00", "newline": "1\n", "escape": "\x1b[31m1",
    "zero-width": "1\u200b", "plus-only": "+", "slash-end": "1/", "slash-start": "/1", "double-slash": "1//2",
    "hex": "0x10", "two-dots": "1.5.5", "comma": "1,5", "complex": "3+4*I", "imaginary": "2*I", "python": "True",
    "call": "__import__('os')", "power": "2**8", "percent": "50%", "tiny-exponent": f"1e-{MAX_DIGITS + 1}",
}
#: Numbers that are valid positive rationals, however odd.  "many-digits" is past Python's
#: 4300-digit cap on int(str) and str(int), the limit a conversion could trip over; the work
#: grows with the square of the digits, so it stays well below MAX_DIGITS (test_numbers reads that).
ODD_NUMBERS = {
    "decimal": "2.5", "fraction": "7/2", "exponent": "2.5e0", "leading-dot": ".5e1", "padded": " 2.5 ",
    "long-fraction": "7" * 100 + "/" + "2" * 100, "tiny": "1e-20", "many-digits": "2." + "5" * 5_000,
}

LEG_COMMANDS = ("solve", "basis", "count")
MAP = ["map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "4"]


def hostile_numbers(command: list[str], position: int, good: str) -> list[tuple[str, list[str], int]]:
    """Rows: ``command`` with its argument at ``position`` replaced by every bad and odd number."""
    rows = []
    for name, value in BAD_NUMBERS.items():
        argv = list(command)
        argv[position] = value
        rows.append((f"{argv[0]}-arg{position}-{name}", argv, 2))
    for name, value in ODD_NUMBERS.items():
        argv = list(command)
        argv[position] = value
        rows.append((f"{argv[0]}-arg{position}-{name}", argv, 0))
    return rows


def _leg_rows() -> list[tuple[str, list[str], int]]:
    rows = []
    for command in LEG_COMMANDS:
        rows += hostile_numbers([command, "--legs", "2", "7/2", "5/2"], 2, "2")
        rows += hostile_numbers([command, "--legs", "2", "7/2", "5/2"], 4, "5/2")
    # a leg 10**400 times the design: solve refuses it (the estimate), count and basis answer
    rows += [("solve-spread", ["solve", "--legs", "2", "3", "1" + "0" * 400], 2),
             ("count-spread", ["count", "--legs", "2", "3", "1" + "0" * 400], 0),
             ("basis-spread", ["basis", "--legs", "2", "3", "1" + "0" * 400], 0)]
    return rows


def _map_rows() -> list[tuple[str, list[str], int]]:
    rows = []
    for position in (2, 4, 5, 7, 8):
        rows += [(i, [*a, "--out", "{tmp}/m.svg"], c) for i, a, c in hostile_numbers(MAP, position, MAP[position])
                 if i.split("-", 2)[-1] not in ("many-digits", "tiny", "long-fraction")]
    bad_n = {"zero": "0", "one": "1", "too-many": "2001", "decimal": "2.5", "exponent": "1e3", "negative": "-5",
             "fullwidth": "３０", "underscore": "1_0", "huge": "9" * 40, "empty": ""}  # noqa: RUF001
    rows += [(f"map-n-{k}", [*MAP[:-1], v, "--out", "{tmp}/m.svg"], 2) for k, v in bad_n.items()]
    rows += [
        ("map-decreasing", ["map", "--sa", "2", "--sb-range", "8", "1", "--sc-range", "1", "8", "--n", "4",
                            "--out", "{tmp}/m.svg"], 2),
        ("map-one-double", ["map", "--sa", "2", "--sb-range", "1", "1." + "0" * 59 + "1", "--sc-range", "1", "8",
                            "--n", "4", "--out", "{tmp}/m.svg"], 2),
        ("map-tiny-leg", [*MAP[:2], "1e-300", *MAP[3:], "--out", "{tmp}/m.svg"], 2),
        ("map-huge-leg", [*MAP[:2], "1e300", *MAP[3:], "--out", "{tmp}/m.svg"], 2),
        ("map-tiny-range", [*MAP[:4], "1e-9", "2e-9", *MAP[6:], "--out", "{tmp}/m.svg"], 0),
    ]
    return rows


#: Output paths that cannot be written (checked before any work).
BAD_OUTPUTS = {
    "missing-folder": "{tmp}/no/such/out", "folder-is-a-file": "{legs}/out", "is-a-folder": "{tmp}/folder",
    "fifo": "{tmp}/fifo", "device": "/dev/full", "proc": "/proc/rpr3-out", "no-extension": "{tmp}/out",
    "wrong-extension": "{tmp}/out.txt",
}


def _output_rows() -> list[tuple[str, list[str], int]]:
    rows = []
    for name, path in BAD_OUTPUTS.items():
        ext = "" if name.endswith("extension") or name in ("is-a-folder", "fifo", "device") else ".csv"
        rows.append((f"map-out-{name}", [*MAP, "--out", path + ext], 2))
        rows.append((f"batch-out-{name}", ["batch", "--in", "{legs}", "--out", path + ext], 2))
    return rows


#: Geometry files: degenerate designs, special files, malformed and oversized JSON.
BAD_GEOMETRIES = {
    "missing": "{tmp}/no-such.json", "folder": "{tmp}/folder", "fifo": "{tmp}/fifo", "dev-null": "/dev/null",
    "dev-zero": "/dev/zero", "empty": "{tmp}/empty.json", "not-json": "{tmp}/not.json",
    "deep": "{tmp}/deep.json", "oversized": "{tmp}/big.json", "coincident": "{tmp}/coincident.json",
    "nan": "{tmp}/nan.json", "unknown-name": "no-such-design",
}


def _geometry_rows() -> list[tuple[str, list[str], int]]:
    rows = []
    for name, path in BAD_GEOMETRIES.items():
        for command in ("solve", "count"):
            rows.append((f"{command}-geometry-{name}", [command, "--legs", "2", "3", "4", "--geometry", path], 2))
        rows.append((f"map-geometry-{name}", [*MAP, "--out", "{tmp}/m.svg", "--geometry", path], 2))
    rows += [("solve-geometry-collinear", ["solve", "--legs", "1", "1", "1", "--geometry", "{tmp}/collinear.json"], 0),
             ("solve-geometry-huge-joint", ["solve", "--legs", "2", "3", "4", "--geometry", "{tmp}/far.json"], 2),
             ("count-geometry-huge-joint", ["count", "--legs", "2", "3", "4", "--geometry", "{tmp}/far.json"], 0)]
    return rows


#: Leg tables for batch: each a file in the fixture, with its expected exit status.
BATCH_TABLES = {
    "ok.csv": ("s_a,s_b,s_c\n2,7/2,5/2\n1/3,1/2,1/2\n2.5e0,6,7.5\n", 0),
    "comments.csv": ("# a comment\ns_a,s_b,s_c,label\n2,3.5,2.5,x\n", 0),
    "header-only.csv": ("s_a,s_b,s_c\n", 0),
    "no-header.csv": ("2,3.5,2.5\n", 2),
    "bad-value.csv": ("s_a,s_b,s_c\n2,3.5,2.5\n2,nan,2.5\n", 2),
    "unicode-digit.csv": ("s_a,s_b,s_c\n2,٣,2.5\n", 2),
    "zero.csv": ("s_a,s_b,s_c\n0,3.5,2.5\n", 2),
    "short-row.csv": ("s_a,s_b,s_c\n2,3.5\n", 2),
    "empty.csv": ("", 2),
    "binary.csv": (b"\xff\xfe\x00\x01", 2),
    "huge-leg.csv": ("s_a,s_b,s_c\n1e300,3.5,2.5\n", 2),
    "no-double.csv": ("s_a,s_b,s_c\n1e-400,3.5,2.5\n", 2),
}


def _batch_rows() -> list[tuple[str, list[str], int]]:
    rows = [(f"batch-in-{name}", ["batch", "--in", "{tmp}/" + name, "--out", "{tmp}/out.csv"], code)
            for name, (_, code) in BATCH_TABLES.items()]
    rows += [(f"batch-in-{k}", ["batch", "--in", v, "--out", "{tmp}/out.csv"], 2)
             for k, v in {"missing": "{tmp}/none.csv", "fifo": "{tmp}/fifo.csv", "device": "/dev/zero",
                          "txt": "{tmp}/legs.txt", "folder": "{tmp}/folder.csv"}.items()]
    for option, bad in (("--threads", ["0", "-1", "1000000", "1.5", "x", "٢"]),
                        ("--chunk", ["0", "1000001", "1e3", ""])):
        rows += [(f"batch{option}-{v!r}", ["batch", "--in", "{legs}", "--out", "{tmp}/out.csv", option, v], 2)
                 for v in bad]
    rows += [("batch-postures-parquet", ["batch", "--in", "{legs}", "--out", "{tmp}/out.parquet", "--postures"], 0)]
    return rows


def refused_numbers(command: list[str], position: int) -> list[tuple[str, list[str], int]]:
    """Rows: ``command`` with its argument at ``position`` replaced by every bad number (all refused)."""
    rows = []
    for name, value in BAD_NUMBERS.items():
        argv = list(command)
        argv[position] = value
        rows.append((f"{argv[0]}-arg{position}-{name}", argv, 2))
    return rows


SWEEP = ["sweep", "--sa", "15", "--sb-range", "12", "20", "--sc-range", "12", "20", "--n", "4",
         "--re", "12", "14", "--im", "15", "17", "--k", "2", "--geometry", "six-mode", "--workers", "0",
         "--out", "{tmp}/sweep.csv"]


def _singular_rows() -> list[tuple[str, list[str], int]]:
    """The singularity commands and the sweep: every refusal comes before the (long) work.

    Odd but valid numbers are not run through them: an exact singular analysis
    of a 10,000-digit length is long work by design; one small valid run each
    shows the JSON of an answer.
    """
    track = ["track", "--sa", "15", "--center", "14", "6.2", "--radius", "1/50", "--geometry", "six-mode"]
    connect = ["connect", "--legs", "15", "16", "17", "--from", "0", "--to", "4", "--geometry", "six-mode"]
    singular = ["singular", "--sa", "5", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "20"]
    rows = refused_numbers(["cusps", "--sa", "5"], 2)
    rows += refused_numbers(track, 2) + refused_numbers(track, 4) + refused_numbers(track, 7)
    rows += refused_numbers(connect, 3)
    rows += refused_numbers(singular, 2) + refused_numbers(singular, 5)
    rows += refused_numbers(SWEEP, 2) + refused_numbers(SWEEP, 5)
    for option, bad in (("--samples", ["0", "-1", "10" * 9, "1.5", "x"]), ("--turns", ["0", "9", "-9", "x", "1.5"])):
        rows += [(f"track{option}-{v!r}", [*track, option, v], 2) for v in bad]
    for option, bad in (("--from", ["-1", "x", "1.5", "99"]), ("--to", ["-1", "x", "99"])):
        i = connect.index(option) + 1
        rows += [(f"connect{option}-{v!r}", [*connect[:i], v, *connect[i + 1:]], 2) for v in bad]
    rows += [(f"singular--n-{v!r}", [*singular[:-1], v], 2) for v in ("0", "-1", "x", "2001")]
    rows += [(f"sweep--workers-{v!r}", [*SWEEP[:-4], "--workers", v, *SWEEP[-2:]], 2) for v in ("-1", "x", "1000000")]
    rows += [(f"sweep--n-{v!r}", [*SWEEP[:10], v, *SWEEP[11:]], 2) for v in ("0", "1", "x", "10" * 9)]
    rows += [(f"{name}-geometry-{g}", [*argv, "--geometry", "{tmp}/" + g], 2)
             for name, argv in (("cusps", ["cusps", "--sa", "5"]), ("singular", singular))
             for g in ("not.json", "fifo", "coincident.json")]
    rows += [("sweep-out-missing-folder", [*SWEEP[:-1], "{tmp}/no/such/folder.csv"], 2)]
    rows += [("cusps-paper", ["cusps", "--sa", "5"], 0), ("sweep-small", SWEEP, 0)]
    return rows


CASES = _leg_rows() + _map_rows() + _output_rows() + _geometry_rows() + _batch_rows() + _singular_rows()


@pytest.fixture
def corpus(tmp_path):
    """The files the rows name, in a fresh folder (``{tmp}``)."""
    (tmp_path / "folder").mkdir()
    (tmp_path / "folder.csv").mkdir()
    os.mkfifo(tmp_path / "fifo")
    os.mkfifo(tmp_path / "fifo.csv")
    (tmp_path / "empty.json").write_text("")
    (tmp_path / "not.json").write_text("not json")
    (tmp_path / "deep.json").write_text("[" * 5000 + "]" * 5000)
    (tmp_path / "big.json").write_text(" " * 400_000 + "{}")
    paper = {"base": {"A": "0", "B": "6", "C": "8*I"}, "platform": {"a": "0", "b": "3", "c": "4*I"}}
    (tmp_path / "coincident.json").write_text(json.dumps({**paper, "platform": {"a": "0", "b": "0", "c": "4*I"}}))
    (tmp_path / "nan.json").write_text('{"base": {"A": NaN, "B": "6", "C": "8*I"}, "platform": {"a": 0, "b": 3, "c": 1}}')
    (tmp_path / "collinear.json").write_text(json.dumps({"base": {"A": "0", "B": "2", "C": "4"},
                                                         "platform": {"a": "0", "b": "1", "c": "2"}}))
    (tmp_path / "far.json").write_text(json.dumps({**paper, "base": {"A": "0", "B": "1" + "0" * 400, "C": "8*I"}}))
    (tmp_path / "legs.txt").write_text("s_a,s_b,s_c\n2,3,4\n")
    for name, (content, _) in BATCH_TABLES.items():
        target = tmp_path / name
        target.write_bytes(content) if isinstance(content, bytes) else target.write_text(content, encoding="utf-8")
    legs = tmp_path / "legs.csv"
    legs.write_text("s_a,s_b,s_c\n2,7/2,5/2\n15,16,17\n")
    yield tmp_path
    for path in tmp_path.iterdir():
        if path.is_dir() and not path.is_symlink():
            path.chmod(stat.S_IRWXU)
            shutil.rmtree(path)


@pytest.mark.parametrize("case, argv, expected", CASES, ids=[case for case, _, _ in CASES])
def test_every_input_is_answered_or_refused_in_one_line(corpus, capsys, case, argv, expected):
    args = [a.replace("{tmp}", str(corpus)).replace("{legs}", str(corpus / "legs.csv")) for a in argv]
    before = sorted(p.name for p in corpus.iterdir())
    command = args[0]
    with_json = command in COMMANDS and "-" not in args
    code = main([*args, "--json"] if with_json else args)
    out, err = capsys.readouterr()
    assert code == expected, (case, err[-500:])
    assert "Traceback" not in err
    if code == 2:
        lines = err.rstrip("\n").splitlines()
        assert out == "" and lines[0].startswith("usage: ") and lines[-1].startswith("error: ")
        assert sum(line.startswith("error:") for line in lines) == 1 and len(lines[-1]) < 400
        assert "\x1b" not in err and "\x00" not in err
        assert sorted(p.name for p in corpus.iterdir()) == before    # nothing written, nothing left over
    else:
        assert code == 0
        if with_json:
            jsonschema.Draft202012Validator(schema(command)).validate(json.loads(out))


def test_the_corpus_is_large_and_covers_every_command_with_json():
    assert len(CASES) >= 400
    assert {argv[0] for _, argv, _ in CASES} >= set(COMMANDS)
    assert len({case for case, _, _ in CASES}) == len(CASES)


@pytest.mark.skipif(os.geteuid() == 0 and shutil.which("setpriv") is None, reason="as root this needs setpriv")
def test_a_read_only_folder_is_refused_before_the_work():
    """A folder the user may not write to (as root, the command runs as ``nobody``, for whom permissions hold)."""
    import subprocess
    import sys
    import tempfile

    if os.geteuid() == 0:
        require_nobody_can_run_python()
    folder = Path(tempfile.mkdtemp(prefix="rpr3-ro-"))
    (folder / "legs.csv").write_text("s_a,s_b,s_c\n2,3,4\n")
    try:
        folder.chmod(0o555)
        user = AS_NOBODY if os.geteuid() == 0 else []
        env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1])}
        for argv in ([*MAP, "--out", str(folder / "m.csv")], ["batch", "--in", str(folder / "legs.csv"), "--out", str(folder / "r.csv")]):
            done = subprocess.run([*user, sys.executable, "-m", "rpr3", *argv], capture_output=True, text=True,
                                  cwd="/", env=env, timeout=120)
            last = done.stderr.strip().splitlines()[-1]
            assert done.returncode == 2 and "--out: folder" in last and "does not take new files" in last, done.stderr
        assert [p.name for p in folder.iterdir()] == ["legs.csv"]
    finally:
        folder.chmod(0o700)
        shutil.rmtree(folder)


def test_corpus_paths_exist_as_described():
    assert Path("/dev/full").exists() and Path("/dev/zero").exists() and Path("/proc").is_dir()
