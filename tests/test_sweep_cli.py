"""The sweep command (rpr3.cli.sweep): its refusals, its JSON, external clusters, lost workers."""

import csv
import json
import operator
import os
import shutil
import subprocess
import sys
import threading
import time

import jsonschema
import pytest

from rpr3.cli import main
from rpr3.schemas import schema

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENV = {**os.environ, "PYTHONPATH": ROOT}
LEGS = ["--sa", "15", "--sb-range", "14", "18", "--sc-range", "15", "19", "--n", "6"]
SHORT = ["--re", "12", "14", "--im", "15", "17", "--k", "2", "--geometry", "six-mode"]


def run(capsys, *args):
    code = main(["sweep", *args])
    out, err = capsys.readouterr()
    return code, out, err


def args_with(tmp_path, **change):
    """The command line of a small valid sweep, with options replaced (a value None drops the option)."""
    options = {"--re": ["12", "14"], "--im": ["15", "17"], "--k": ["2"], "--geometry": ["six-mode"], "--sa": ["15"],
               "--sb-range": ["14", "18"], "--sc-range": ["15", "19"], "--n": ["6"], "--out": [str(tmp_path / "ds")],
               "--workers": ["0"]}
    for key, value in change.items():
        options["--" + key.replace("_", "-")] = value
    return [x for key, value in options.items() if value is not None for x in (key, *value)]


BAD = {
    # the numbers, in the package's grammar
    "sa zero": ({"sa": ["0"]}, "--sa must be positive"),
    "sa nan": ({"sa": ["nan"]}, "--sa: not a Gaussian rational"),
    "sa inf": ({"sa": ["inf"]}, "--sa: not a Gaussian rational"),
    "sa 1e400": ({"sa": ["1e400"]}, r"--sa must lie within 1e-75 \.\. 1e\+75"),
    "sa tiny": ({"sa": ["1e-300"]}, r"--sa must lie within 1e-75 \.\. 1e\+75"),
    "sa arabic-indic": ({"sa": ["\u0661\u0665"]}, "--sa: not a Gaussian rational"),
    "sa underscore": ({"sa": ["1_000"]}, "--sa: not a Gaussian rational"),
    "sa complex": ({"sa": ["3+I"]}, "--sa must be real"),
    "sb decreasing": ({"sb_range": ["18", "14"]}, "--sb-range must be increasing"),
    "sc equal": ({"sc_range": ["15", "15"]}, "--sc-range must be increasing"),
    "sc nan": ({"sc_range": ["15", "nan"]}, "--sc-range: not a Gaussian rational"),
    "re nan": ({"re": ["nan", "14"]}, "not a Gaussian rational"),
    "im inf": ({"im": ["15", "inf"]}, "not a Gaussian rational"),
    "re decreasing": ({"re": ["14", "12"]}, "range must be increasing"),
    "re complex": ({"re": ["12", "14+I"]}, "must be real"),
    "n huge": ({"n": ["1000000"]}, "--n must be from 2 to 1000"),
    "n one": ({"n": ["1"]}, "--n must be from 2 to 1000"),
    "n float": ({"n": ["6.0"]}, "--n must be an integer written in the digits 0-9"),
    "n arabic-indic": ({"n": ["\u0666"]}, "--n must be an integer written in the digits 0-9"),
    "n underscore": ({"n": ["1_0"]}, "--n must be an integer written in the digits 0-9"),
    "k huge": ({"k": ["1000000"]}, "--k must be from 2 to 316"),
    "k one": ({"k": ["1"]}, "--k must be from 2"),
    "k negative": ({"k": ["-3"]}, "--k must be an integer written"),
    "workers huge": ({"workers": ["1000000"]}, "--workers must be from 0 to"),
    "workers negative": ({"workers": ["-1"]}, "--workers must be an integer written"),
    "chunk zero": ({"chunk_size": ["0"]}, "--chunk-size must be from 1 to 4"),
    "chunk big": ({"chunk_size": ["5"]}, "--chunk-size must be from 1 to 4"),
    "timeout zero": ({"connect_timeout": ["0"]}, "--connect-timeout must be positive"),
    "timeout nan": ({"worker_timeout": ["nan"]}, "--worker-timeout: not a Gaussian rational"),
    "timeout long": ({"worker_timeout": ["1e5"]}, "--worker-timeout must be at most 3600"),
    # the family
    "no family": ({"re": None, "im": None, "k": None}, "give --family FILE, or all of"),
    "half shorthand": ({"im": None}, "give --family FILE, or all of"),
    "family and shorthand": ({"family": ["f.json"]}, "--family names the whole family: drop"),
    "unknown geometry": ({"geometry": ["nowhere"]}, "unknown geometry .nowhere."),
    "coinciding joints": ({"re": ["0", "1"], "im": ["0", "1"]}, r"design 0 \(re = 0, im = 0\): two platform joints coincide"),
    # the features
    "unknown feature": ({"features": ["shares,everything"]}, "unknown feature"),
    # the outputs
    "missing folder": ({"out": ["/nonexistent/folder/ds"]}, "folder '/nonexistent/folder' does not exist"),
    "missing csv folder": ({"out": ["/nonexistent/t.csv"]}, "folder '/nonexistent' does not exist"),
    "csv resume": ({"out": ["t.csv"], "resume": []}, "--resume needs a dataset folder"),
    "svg extension": ({"svg": ["f.png"]}, "must end in .svg"),
    "svg folder": ({"svg": ["/nonexistent/f.svg"]}, "does not exist"),
    # where it runs
    "scheduler and workers": ({"scheduler": ["tcp://127.0.0.1:1"]}, "--scheduler uses that cluster's workers"),
    "garbage scheduler": ({"scheduler": ["garbage"], "workers": None, "connect_timeout": ["2"]}, "--scheduler 'garbage': not an address such as tcp://host:8786 \\(missing port number"),
}


@pytest.mark.parametrize("change, message", BAD.values(), ids=BAD.keys())
def test_bad_input_is_one_error_line_before_any_work(capsys, tmp_path, monkeypatch, change, message):
    monkeypatch.chdir(tmp_path)
    started = time.monotonic()
    code, out, err = run(capsys, *args_with(tmp_path, **change))
    assert code == 2 and out == "", err
    lines = err.strip().splitlines()
    assert lines[0].startswith("usage:") and sum(line.startswith("error: ") for line in lines) == 1, err
    assert "Traceback" not in err
    import re

    assert re.search(message, lines[-1]), lines[-1]
    assert not (tmp_path / "ds").exists()  # nothing was written
    assert time.monotonic() - started < 30


def test_an_unwritable_or_foreign_output_is_refused(capsys, tmp_path):
    (tmp_path / "ds").mkdir()
    (tmp_path / "ds" / "notes.txt").write_text("mine")
    code, _, err = run(capsys, *args_with(tmp_path))
    assert code == 2 and "holds no sweep" in err
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    code, _, err = run(capsys, *args_with(tmp_path, out=[str(fifo)]))
    assert code == 2 and "is not a regular file" in err
    assert (tmp_path / "ds" / "notes.txt").read_text() == "mine"


def test_an_unreachable_scheduler_is_refused_within_the_timeout(capsys, tmp_path):
    started = time.monotonic()
    code, _, err = run(capsys, *args_with(tmp_path, workers=None, scheduler=["tcp://127.0.0.1:9"], connect_timeout=["3"]))
    assert code == 2 and "no scheduler answered within 3 s" in err
    assert time.monotonic() - started < 20


def test_json_validates_and_echoes_the_inputs(capsys, tmp_path):
    code, out, err = run(capsys, *args_with(tmp_path, features=["shares,max_modes"]), "--json")
    assert code == 0, err
    data = json.loads(out)
    jsonschema.Draft202012Validator(schema("sweep")).validate(data)
    assert data["legs"] == {"sa": "15", "sb_range": ["14", "18"], "sc_range": ["15", "19"], "n": 6}
    assert data["family"]["parameters"]["re"] == {"range": ["12", "14"], "steps": 2}
    assert (data["designs"], data["format"], data["chunks_computed"] + data["chunks_resumed"]) == (4, "parquet", data["chunks"])
    # resumed: nothing left to compute
    code, out, _ = run(capsys, *args_with(tmp_path, features=["shares,max_modes"]), "--json", "--resume")
    again = json.loads(out)
    assert code == 0 and again["chunks_computed"] == 0 and again["chunks_resumed"] == data["chunks"]


def test_csv_and_figure(capsys, tmp_path):
    csv_path, svg_path = tmp_path / "t.csv", tmp_path / "t.svg"
    code, out, err = run(capsys, *args_with(tmp_path, out=[str(csv_path)], svg=[str(svg_path)]))
    assert code == 0, err
    assert out == f"wrote {csv_path}: 4 designs in 4 chunk(s)\n"
    lines = csv_path.read_text().splitlines()
    assert lines[0].startswith("# rpr3 sweep ") and json.loads(lines[0][len("# rpr3 sweep "):])["designs"] == 4
    assert lines[1].startswith("design,re,im,re_index,im_index,A,B,C,a,b,c,legs_0") and len(lines) == 6
    assert svg_path.read_text().startswith("<?xml")


def test_a_family_file(capsys, tmp_path):
    family = {"base": "six-mode", "parameters": {"t": {"values": ["0", "1/2", "1"]}}, "joints": {"b": {"constant": "17", "t": "1"}}}
    path = tmp_path / "family.json"
    path.write_text(json.dumps(family))
    code, _, err = run(capsys, "--family", str(path), *LEGS, "--out", str(tmp_path / "t.csv"), "--workers", "0")
    assert code == 0, err
    rows = list(csv.DictReader((tmp_path / "t.csv").read_text().splitlines()[1:]))
    assert [r["b"] for r in rows] == ["17", "35/2", "18"] and [r["t"] for r in rows] == ["0", "1/2", "1"]


def dask_cli(*args, **kw):
    return [shutil.which("dask") or os.path.join(os.path.dirname(sys.executable), "dask"), *args]


@pytest.fixture
def cluster(tmp_path):
    """A scheduler and two worker processes started as separate commands, as on a cluster."""
    file = tmp_path / "scheduler.json"
    procs = [subprocess.Popen(dask_cli("scheduler", "--port", "0", "--no-dashboard", "--scheduler-file", str(file)),
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)]
    try:
        for _ in range(300):
            if file.exists() and file.stat().st_size:
                break
            time.sleep(0.1)
        address = json.loads(file.read_text())["address"]
        for _ in range(2):
            procs.append(subprocess.Popen(
                dask_cli("worker", address, "--nworkers", "1", "--nthreads", "1", "--no-dashboard"),
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV, cwd=ROOT))
        yield address, procs
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()


def sweep_process(*args):
    return subprocess.run([sys.executable, "-m", "rpr3", "sweep", *args], capture_output=True, text=True, env=ENV, cwd=ROOT, timeout=600)


def parts(folder):
    return {p: (folder / p).read_bytes() for p in sorted(os.listdir(folder)) if p.startswith("part-")}


@pytest.mark.slow
def test_an_external_scheduler_with_two_worker_processes(cluster, tmp_path):
    address, _ = cluster
    done = sweep_process(*SHORT, *LEGS, "--chunk-size", "1", "--scheduler", address, "--out", str(tmp_path / "remote"))
    assert done.returncode == 0, done.stderr
    serial = sweep_process(*SHORT, *LEGS, "--chunk-size", "1", "--workers", "0", "--out", str(tmp_path / "serial"))
    assert serial.returncode == 0, serial.stderr
    assert parts(tmp_path / "remote") == parts(tmp_path / "serial") and len(parts(tmp_path / "serial")) == 4


@pytest.mark.slow
def test_losing_every_worker_is_one_line_and_keeps_the_chunks(cluster, tmp_path):
    """Workers killed mid-run: exit 1 within the worker timeout, one error line, the finished chunks on disk."""
    address, procs = cluster
    out = tmp_path / "ds"
    # 250,000 legs a design, 16 designs: the run is still going when the workers die
    proc = subprocess.Popen(
        [sys.executable, "-m", "rpr3", "sweep", "--re", "12", "14", "--im", "15", "17", "--k", "4", "--geometry", "six-mode",
         "--sa", "15", "--sb-range", "14", "18", "--sc-range", "15", "19", "--n", "500", "--features", "max_modes",
         "--chunk-size", "1", "--scheduler", address, "--worker-timeout", "5", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV, cwd=ROOT)
    for _ in range(600):
        if len(parts(out) if out.exists() else {}) >= 1:
            break
        time.sleep(0.2)
    for p in procs[1:]:
        p.kill()
    try:
        _, stderr = proc.communicate(timeout=120)
    finally:
        proc.kill()
        proc.communicate()
    assert proc.returncode == 1, stderr
    assert stderr.count("error:") == 1 and "Traceback" not in stderr
    assert "no worker for 5 s" in stderr and "finish with --resume" in stderr
    assert 1 <= len(parts(out)) < 16


@pytest.mark.slow
def test_results_left_on_workers_that_died_end_the_run_not_hang_it(cluster):
    """Chunks finished on workers killed before their results are fetched: SweepAborted within the timeout.

    The client computes such a result again, which without a worker never happens: waiting for it
    without a bound would hang the sweep (seen as a run that outlived its workers by minutes).
    """
    import distributed

    from rpr3.numeric.cluster import SweepAborted, run_chunks

    address, procs = cluster
    kept: list[int] = []
    outcome: list[BaseException] = []

    def keep(chunk, value):
        assert value == chunk
        kept.append(chunk)
        if len(kept) == 1:
            time.sleep(1)  # by now every other chunk has finished, its result still on its worker
            for p in procs[1:]:
                p.kill()
                p.wait()

    def work(client):
        try:
            run_chunks(operator.add, 0, range(6), client, keep=keep, worker_timeout=3)
        except BaseException as err:  # handed to the test's thread
            outcome.append(err)

    with distributed.Client(address, timeout=30) as client:
        client.wait_for_workers(2, timeout=60)
        runner = threading.Thread(target=work, args=(client,), daemon=True)
        runner.start()
        runner.join(90)
        assert not runner.is_alive(), "run_chunks still waits for results no worker holds"
    assert len(outcome) == 1 and isinstance(outcome[0], SweepAborted), outcome
    assert "no worker for 3 s" in str(outcome[0]) and len(kept) < 6


def test_without_dask_or_pyarrow_the_message_names_the_extra(capsys, tmp_path, monkeypatch):
    """dask and pyarrow are the optional `sweep` extra: a serial run into a CSV file needs neither."""
    for name in ("distributed", "pyarrow", "pyarrow.parquet"):
        monkeypatch.setitem(sys.modules, name, None)  # import fails as if not installed
    code, _, err = run(capsys, *args_with(tmp_path, workers=["1"], out=[str(tmp_path / "t.csv")]))
    assert code == 2 and "--workers and --scheduler need dask.distributed: pip install 'rpr3-gauss[sweep]'" in err
    code, _, err = run(capsys, *args_with(tmp_path))
    assert code == 2 and "a Parquet dataset needs pyarrow: pip install 'rpr3-gauss[sweep]'" in err
    code, _, err = run(capsys, *args_with(tmp_path, out=[str(tmp_path / "t.csv")]))
    assert code == 0, err
