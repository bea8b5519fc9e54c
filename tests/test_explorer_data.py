"""The explorer's data file is what rpr3 exports (rpr3.display.explorer)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rpr3.algebra.sextic import LEG_MONOMIALS, sextic_parts
from rpr3.display.explorer import EXPLORER_DESIGNS, explorer_data, explorer_script

DATA = Path(__file__).resolve().parents[1] / "book" / "_static" / "explorer-data.js"


def test_committed_data_is_what_the_code_writes():
    assert DATA.read_text(encoding="utf-8") == explorer_script()


def test_tensor_gives_the_exact_sextic():
    data = explorer_data()
    for key, (_, geometry, legs, _) in EXPLORER_DESIGNS.items():
        tensor = np.array([[complex(*c) for c in row] for row in data["designs"][key]["tensor"]])
        u = np.array(legs) ** 2
        mono = np.array([np.prod(u ** np.array(e)) for e in LEG_MONOMIALS])
        exact = sextic_parts(list(legs), geometry).sextic
        want = [complex(float(a), float(b)) for a, b in exact.coeffs()]
        np.testing.assert_allclose(mono @ tensor, want, rtol=1e-12, atol=1e-9 * max(map(abs, want)))
