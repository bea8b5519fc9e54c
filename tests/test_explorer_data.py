"""The explorer's data file is what rpr3 exports (rpr3.display.explorer)."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

from rpr3.certify.postures import solve
from rpr3.core.designs import DESIGNS, NAMED
from rpr3.core.geometry import GEOMETRIES, Geometry
from rpr3.core.numbers import QI
from rpr3.display.explorer import EXPLORER_DESIGNS, explorer_data, explorer_script

DATA = Path(__file__).resolve().parents[1] / "book" / "_static" / "explorer-data.js"


def test_committed_data_is_what_the_code_writes():
    assert DATA.read_text(encoding="utf-8") == explorer_script()


def test_every_named_design_is_offered():
    assert set(EXPLORER_DESIGNS) == set(GEOMETRIES) | set(DESIGNS) == set(NAMED)
    for name, (_, geometry, legs) in EXPLORER_DESIGNS.items():
        expected = GEOMETRIES.get(name) or DESIGNS[name][0]
        assert geometry == expected
        if name in DESIGNS:
            assert legs == tuple(Fraction(s) for s in DESIGNS[name][1])


def test_joints_are_exact():
    """The joints in the file are the geometry's, read back as exact rationals."""
    for name, entry in explorer_data()["designs"].items():
        joints = [QI(Fraction(re), Fraction(im)) for re, im in entry["base"] + entry["platform"]]
        assert Geometry(*joints) == EXPLORER_DESIGNS[name][1], name


def test_ranges_hold_the_starting_legs():
    for name, entry in explorer_data()["designs"].items():
        lo, hi = entry["range"]
        assert 0 < lo < hi
        assert all(lo <= float(Fraction(s)) <= hi for s in entry["legs"]), name


def test_table_holds_exactly_the_legs_the_closed_form_cannot_separate():
    for name, entry in explorer_data()["designs"].items():
        _, geometry, legs = EXPLORER_DESIGNS[name]
        solution = solve(legs, geometry=geometry)
        if solution.shape.method == "closed form":
            assert entry["table"] == [], name
            continue
        (row,) = entry["table"]
        assert row["legs"] == entry["legs"]
        assert row["result"]["count"] == len(solution.postures)
        assert [p["multiplicity"] for p in row["result"]["postures"]] == [p.multiplicity for p in solution.postures]
