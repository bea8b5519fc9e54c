"""The Parquet dataset of a sweep (rpr3.numeric.dataset): written chunk by chunk, resumable after a kill."""

import json
import os
import signal
import subprocess
import sys
import time

import pyarrow.parquet as pq
import pytest
from conftest import sigint_as_in_a_terminal

from rpr3.errors import InputError
from rpr3.numeric.dataset import MANIFEST, METADATA_KEY, Dataset, part_name, read_dataset
from rpr3.numeric.family import platform_c_family
from rpr3.numeric.sweep import LegGrid, SweepSpec, sweep
from rpr3.numeric.table import read_sweep

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ENV = {**os.environ, "PYTHONPATH": ROOT}
SPEC = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 2), LegGrid(15, (14, 18), (15, 19), 5), chunk_size=1)


def parts(folder):
    return {p: (folder / p).read_bytes() for p in sorted(os.listdir(folder)) if p.startswith("part-")}


def test_every_chunk_is_a_self_describing_part(tmp_path):
    out = tmp_path / "ds"
    table = sweep(SPEC, str(out), argv=["rpr3", "sweep", "--test"])
    assert sorted(os.listdir(out)) == [MANIFEST, *(part_name(k) for k in range(4))]
    part = pq.read_table(out / part_name(2))
    description = json.loads(part.schema.metadata[METADATA_KEY])
    assert description == SPEC.to_dict() | {"family": json.loads(json.dumps(SPEC.family.to_dict()))}
    assert description["rpr3"] and description["legs"]["n"] == 5 and description["features"] == ["shares", "max_modes"]
    assert part.column("design").to_pylist() == [2] and part.column("c").to_pylist() == ["12 + 17*I"]
    manifest = json.loads((out / MANIFEST).read_text())
    assert manifest["sweep"] == description and manifest["runs"] == [{"argv": ["rpr3", "sweep", "--test"]}]
    # pyarrow reads the folder as one table (the manifest is skipped), and so does read_sweep
    assert sorted(pq.read_table(out).column("design").to_pylist()) == [0, 1, 2, 3]
    assert read_sweep(str(out)).columns == table.columns == sweep(SPEC).columns


def test_resume_keeps_the_parts_and_refuses_another_sweep(tmp_path):
    out = tmp_path / "ds"
    sweep(SPEC, str(out))
    first = parts(out)
    os.unlink(out / part_name(1))
    (out / ".part-00003.parquet.tmp").write_bytes(b"cut short")
    computed = []
    sweep(SPEC, str(out), resume=True, on_chunk=computed.append)
    assert computed == [1] and parts(out) == first and not (out / ".part-00003.parquet.tmp").exists()
    with pytest.raises(InputError, match="already holds a sweep"):
        sweep(SPEC, str(out))
    other = SweepSpec(SPEC.family, LegGrid(15, (14, 18), (15, 19), 6), chunk_size=1)
    with pytest.raises(InputError, match=r"holds a different sweep \(it differs in legs\)"):
        sweep(other, str(out), resume=True)
    assert len(json.loads((out / MANIFEST).read_text())["runs"]) == 2


def test_targets_are_checked_first(tmp_path):
    store = Dataset(str(tmp_path / "no" / "ds"), {}, {})
    with pytest.raises(InputError, match="does not exist"):
        store.check(False)
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError, match="is not a folder"):
        Dataset(str(tmp_path / "file"), {}, {}).check(True)
    with pytest.raises(InputError, match="not a sweep dataset"):
        read_dataset(str(tmp_path))


@pytest.mark.slow
def test_a_run_killed_with_sigkill_and_resumed_gives_the_one_shot_dataset(tmp_path):
    """SIGKILL to the whole process group (the command and its two workers) part-way, then --resume."""
    args = [sys.executable, "-m", "rpr3", "sweep", "--re", "11", "15", "--im", "14", "18", "--k", "4", "--geometry",
            "six-mode", "--sa", "15", "--sb-range", "12", "20", "--sc-range", "12", "20", "--n", "300", "--chunk-size", "1"]
    killed = tmp_path / "killed"
    proc = subprocess.Popen([*args, "--workers", "2", "--out", str(killed)], env=ENV, cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        for _ in range(1200):
            if killed.exists() and len(parts(killed)) >= 3:
                break
            assert proc.poll() is None, "the run ended before it could be killed"
            time.sleep(0.1)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    before = parts(killed)
    assert 3 <= len(before) < 16
    resumed = subprocess.run([*args, "--workers", "2", "--resume", "--out", str(killed), "--json"], env=ENV, cwd=ROOT,
                             capture_output=True, text=True, timeout=600)
    assert resumed.returncode == 0, resumed.stderr
    summary = json.loads(resumed.stdout)
    assert summary["chunks_resumed"] == len(before) and summary["chunks_computed"] == 16 - len(before)
    one_shot = tmp_path / "one-shot"
    done = subprocess.run([*args, "--workers", "0", "--out", str(one_shot)], env=ENV, cwd=ROOT, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    after = parts(killed)
    assert after == parts(one_shot) and len(after) == 16
    assert all(after[p] == data for p, data in before.items())  # the parts written before the kill were kept
    assert read_sweep(str(killed)).columns == read_sweep(str(one_shot)).columns


@pytest.mark.slow
def test_sigint_exits_130_and_leaves_whole_parts(tmp_path):
    out = tmp_path / "ds"
    proc = subprocess.Popen([sys.executable, "-m", "rpr3", "sweep", "--re", "11", "15", "--im", "14", "18", "--k", "4",
                             "--geometry", "six-mode", "--sa", "15", "--sb-range", "12", "20", "--sc-range", "12", "20",
                             "--n", "300", "--chunk-size", "1", "--workers", "0", "--out", str(out)],
                            env=ENV, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=sigint_as_in_a_terminal)
    for _ in range(1200):
        if out.exists() and parts(out):
            break
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "Traceback" not in err
    names = os.listdir(out)
    assert all(n == MANIFEST or (n.startswith("part-") and n.endswith(".parquet")) for n in names), names
    for name in names:
        if name.startswith("part-"):
            assert pq.read_table(out / name).num_rows == 1
