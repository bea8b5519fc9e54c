"""The build hook: a wheel carries the compiled batch kernel.

Everything else about the package is declared in ``pyproject.toml``.  When a
wheel is built, ``build_py`` runs one call of each batch kernel from the
built tree (:func:`rpr3.numeric.batch.compile_kernels`), which fills
``rpr3/numeric/_jitcache`` (see :mod:`rpr3.numeric.jit`): an installation
from that wheel then loads the kernel in a fraction of a second instead of
compiling it for 12-16 s on its first batch call.  The compiled code fits the
numba version and the processor it was built with; elsewhere it is ignored and
the kernel compiles as usual.  It needs numba and the package's other
dependencies in the building interpreter (``pip wheel --no-build-isolation``,
as ``make wheel`` does); without them the wheel is built without the cache,
with a note.  Editable installs skip it, and ``RPR3_NO_KERNEL_CACHE=1`` does too.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildWithKernelCache(build_py):
    """``build_py``, then the batch kernel compiled into the built package's ``_jitcache``."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False) or os.environ.get("RPR3_NO_KERNEL_CACHE"):
            return
        built = Path(self.build_lib).resolve()
        cache = built / "rpr3" / "numeric" / "_jitcache"
        shutil.rmtree(cache, ignore_errors=True)
        # The built tree first, and nowhere else to write: NUMBA_CACHE_DIR would take the cache elsewhere.
        env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "PYTHONPATH")}
        env["PYTHONPATH"] = str(built)
        done = subprocess.run(
            [sys.executable, "-c", "from rpr3.numeric.batch import compile_kernels; compile_kernels()"],
            cwd=built,
            env=env,
            capture_output=True,
            text=True,
        )
        if done.returncode or not any(cache.glob("*.nbi")):
            shutil.rmtree(cache, ignore_errors=True)
            last = (done.stderr.strip().splitlines() or ["no cache written"])[-1]
            print(f"note: the wheel carries no compiled batch kernel ({last})", file=sys.stderr)


setup(cmdclass={"build_py": BuildWithKernelCache})
