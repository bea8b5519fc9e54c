"""numba's cache on a read-only installation: a user folder, then no cache with one warning, and a shipped cache.

Each case runs the batch solver in a fresh process on a copy of the package,
made read-only with its home folder; as root the process runs as the user
``nobody`` (``setpriv``), for whom the permission bits hold.
"""
import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from conftest import AS_NOBODY, NOBODY, require_nobody_can_run_python

import rpr3
from rpr3.numeric.jit import SHIPPED

PACKAGE = Path(rpr3.__file__).resolve().parent
AS_OTHER_USER = os.geteuid() == 0
PROBE = (
    "import json; from rpr3.numeric.batch import count_batch, solve_batch; from rpr3.numeric import kernel\n"
    "counts = [count_batch([[2, 3.5, 2.5]]).tolist(), solve_batch([[3.5, 6, 7.5]]).count.tolist()]\n"
    "stats = kernel._solve_kernel.stats\n"
    "print(json.dumps({'counts': counts, 'hits': sum(stats.cache_hits.values()),"
    " 'misses': sum(stats.cache_misses.values())}))"
)

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(AS_OTHER_USER and shutil.which("setpriv") is None, reason="as root this needs setpriv"),
]


def _read_only(path: Path) -> None:
    for folder, _, names in os.walk(path):
        for name in names:
            os.chmod(os.path.join(folder, name), stat.S_IRUSR | stat.S_IRGRP | stat.S_IROTH)
        os.chmod(folder, stat.S_IRUSR | stat.S_IXUSR | stat.S_IRGRP | stat.S_IXGRP | stat.S_IROTH | stat.S_IXOTH)


def _writable(path: Path) -> None:
    for folder, _, names in os.walk(path):
        os.chmod(folder, 0o777)
        for name in names:
            os.chmod(os.path.join(folder, name), 0o666)


@pytest.fixture
def install():
    """``(site, home)``: a copy of the package without any compiled cache, in a folder every user can enter."""
    if AS_OTHER_USER:
        require_nobody_can_run_python()
    root = Path(tempfile.mkdtemp(prefix="rpr3-readonly-"))
    root.chmod(0o755)
    site, home = root / "site", root / "home"
    shutil.copytree(PACKAGE, site / "rpr3", ignore=shutil.ignore_patterns("__pycache__", SHIPPED))
    home.mkdir()
    yield site, home
    _writable(root)
    shutil.rmtree(root)


def _run(site: Path, home: Path) -> tuple[dict, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "XDG_CACHE_HOME", "PYTHONPATH")}
    env.update(HOME=str(home), PYTHONPATH=str(site), PYTHONDONTWRITEBYTECODE="1")
    user = AS_NOBODY if AS_OTHER_USER else []
    done = subprocess.run([*user, sys.executable, "-c", PROBE], cwd=site.parent, env=env, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr[-2000:]
    return json.loads(done.stdout), done.stderr


def test_read_only_install_and_home_compile_with_one_warning_line(install):
    site, home = install
    _read_only(site)
    _read_only(home)
    result, err = _run(site, home)
    assert result["counts"] == [[2], [4]] and result["hits"] == 0
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "JitCacheWarning: no writable numba cache" in lines[0], err


def test_read_only_install_caches_in_the_home_folder_then_ships_it(install):
    site, home = install
    _read_only(site)
    if AS_OTHER_USER:
        os.chown(home, NOBODY, NOBODY)
    first, err = _run(site, home)
    assert first["counts"] == [[2], [4]] and first["misses"] == 1 and err == ""
    saved = home / ".cache" / "rpr3-gauss"
    assert any(saved.rglob("kernel._solve_kernel-*.nbi"))
    second, err = _run(site, home)
    assert second == {**first, "hits": 1, "misses": 0} and err == ""
    # The files the home folder holds, put where a wheel ships them: read from a read-only tree.
    _writable(site)
    (folder,) = [p for p in saved.iterdir() if p.name.startswith("numeric_")]
    shutil.copytree(folder, site / "rpr3" / "numeric" / SHIPPED)
    _read_only(site)
    _writable(home)
    shutil.rmtree(saved)
    _read_only(home)
    shipped, err = _run(site, home)
    assert shipped == second and err == ""
