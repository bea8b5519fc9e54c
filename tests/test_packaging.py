"""The distribution: package data found through importlib.resources, and a wheel that works on its own."""
import json
import os
import shutil
import subprocess
import sys
import tomllib
import zipfile
from importlib.resources import files
from pathlib import Path

import pytest

from rpr3.paper.errata import ERRATA, load_errata
from rpr3.paper.transcription import PAPER_VALUES, load_paper_values
from rpr3.schemas import COMMANDS

ROOT = Path(__file__).resolve().parent.parent
PACKAGE_DATA = [f"data/{PAPER_VALUES}", f"data/{ERRATA}", *[f"schemas/{c}.json" for c in COMMANDS], "py.typed"]


def test_package_data_is_declared_and_present():
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]["package-data"]["rpr3"]
    for name in PACKAGE_DATA:
        assert files("rpr3").joinpath(name).is_file(), name
        assert any(Path(name).match(pattern) for pattern in declared), name


def test_packaged_data_is_read_by_default():
    assert load_paper_values() == json.loads((ROOT / "rpr3" / "data" / PAPER_VALUES).read_text(encoding="utf-8"))
    assert load_errata() == load_errata(ROOT / "rpr3" / "data" / ERRATA)


def test_sdist_manifest_ships_the_test_helpers():
    manifest = (ROOT / "MANIFEST.in").read_text(encoding="utf-8").split()
    assert "graft" in manifest and "tests" in manifest
    for helper in ("conftest.py", "geometry_strategies.py", "reference_solver.py"):
        assert (ROOT / "tests" / helper).is_file()


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("git") is None, reason="needs git")
def test_wheel_runs_outside_the_checkout(tmp_path):
    """Build a wheel from a clean clone, unpack it alone on sys.path and run every command and the paper check."""
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    if subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain"], capture_output=True, text=True).stdout:
        pytest.skip("uncommitted changes: the clone would not test them")
    dist = tmp_path / "dist"
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(dist), str(clone)],
                           capture_output=True, text=True)
    if built.returncode:
        pytest.skip(f"cannot build a wheel here (no network for the build backend?): {built.stderr[-300:]}")
    (wheel,) = dist.glob("rpr3_gauss-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    assert {f"rpr3/{name}" for name in PACKAGE_DATA} <= names
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    env = {**os.environ, "PYTHONPATH": str(site), "NUMBA_CACHE_DIR": str(tmp_path / "numba")}

    def rpr3(*args):
        done = subprocess.run([sys.executable, "-m", "rpr3", *args], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        return done.stdout

    assert json.loads(rpr3("solve", "--legs", "2", "7/2", "5/2", "--json"))["schema_version"] == 1
    assert json.loads(rpr3("basis", "--legs", "2", "7/2", "5/2", "--json"))["status"] == "finite"
    assert json.loads(rpr3("count", "--legs", "2", "7/2", "5/2", "--json"))["count"] == 2
    summary = json.loads(rpr3("map", "--sa", "2", "--sb-range", "1", "8", "--sc-range", "1", "8", "--n", "5",
                              "--out", str(tmp_path / "m.svg"), "--json"))
    assert sum(summary["counts"].values()) == 25
    check = ("import rpr3, rpr3.paper.errata as e, rpr3.paper.transcription as t, rpr3.paper.examples as x;"
             "v = t.load_paper_values(); assert e.find_errata(v, x.recompute(v)) == e.load_errata();"
             "print(rpr3.__file__)")
    done = subprocess.run([sys.executable, "-c", check], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(str(site))


def test_each_kernel_function_is_compiled_once():
    """The first call of a fresh install compiles every kernel function once (see rpr3.numeric.kernel):
    a second specialisation, from a literal argument say, would add seconds to it."""
    import numba

    from rpr3.numeric import kernel, trigroots
    from rpr3.numeric.batch import count_batch, solve_batch

    count_batch([[2, 3.5, 2.5]])
    solve_batch([[2, 3.5, 2.5]])
    found = {id(f): f for module in (kernel, trigroots) for f in vars(module).values()
             if isinstance(f, numba.core.registry.CPUDispatcher)}
    dispatchers = list(found.values())
    assert len(dispatchers) == 24                  # every compiled function of the two modules
    assert all(len(f.signatures) <= 1 for f in dispatchers), {f.__name__: f.signatures for f in dispatchers}


def test_threads_split_the_rows_without_changing_a_count():
    import numpy as np

    from rpr3.numeric.batch import count_batch

    rng = np.random.default_rng(7)
    legs = np.column_stack([np.full(5000, 2.0), rng.uniform(1, 8, 5000), rng.uniform(1, 8, 5000)])
    assert np.array_equal(count_batch(legs, threads=1), count_batch(legs, threads=3))
