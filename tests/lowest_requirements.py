"""Print the lowest versions pyproject.toml allows, one requirement a line (``make lowest`` installs them).

Every ``name>=x`` of the runtime dependencies and of the ``data`` and ``sweep``
extras becomes ``name==x``; the test tools are left to pip (their bounds are
not the package's).  Run as ``python tests/lowest_requirements.py``.
"""
from __future__ import annotations

import re
import tomllib
from pathlib import Path

PYPROJECT = Path(__file__).resolve().parents[1] / "pyproject.toml"


def lowest() -> list[str]:
    project = tomllib.loads(PYPROJECT.read_text(encoding="utf-8"))["project"]
    extras = project["optional-dependencies"]
    out = []
    for requirement in [*project["dependencies"], *extras["data"], *extras["sweep"]]:
        name, bound = re.fullmatch(r"([A-Za-z0-9_.\-\[\]]+)>=([0-9.]+)", requirement).groups()
        out.append(f"{name}=={bound}")
    return out


if __name__ == "__main__":
    print("\n".join(lowest()))
