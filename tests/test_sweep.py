"""Design sweeps (rpr3.numeric.sweep): features against an independent computation, chunks, workers."""

import json
from fractions import Fraction

import numpy as np
import pytest

import rpr3
from rpr3.core.designs import SIX_MODE_GEOMETRY
from rpr3.errors import CertificationError, InputError
from rpr3.numeric.family import family_from_dict, platform_c_family
from rpr3.numeric.features import FEATURES, available_features
from rpr3.numeric.sweep import CHUNK_SECONDS, LegGrid, SweepSpec, compute_chunk, sweep, sweep_spec_from_dict

LEGS = LegGrid(15, (14, 18), ("29/2", "39/2"), 4)


def small_family():
    return platform_c_family("six-mode", (12, 14), (15, 17), 2)


def test_counts_agree_with_the_certified_solve():
    """Every leg of every design, counted by rpr3.solve (the certified single solve), gives the same histogram."""
    table = sweep(SweepSpec(small_family(), LEGS, ["shares", "max_modes"]))
    for d, design in enumerate(small_family().designs()):
        counts = [len(rpr3.solve(list(legs), geometry=design.geometry).postures) for legs in LEGS.exact()]
        for k in range(7):
            assert table.columns[f"legs_{k}"][d] == counts.count(k)
        assert table.columns["legs_continuum"][d] == 0
        assert table.columns["share_6"][d] == counts.count(6) / 16
        assert table.columns["max_modes"][d] == max(counts)
        assert table.columns["c"][d] == str(design.geometry.c)
    assert table.columns["design"] == [0, 1, 2, 3] and table.columns["re"] == ["12", "14", "12", "14"]


def test_the_legs_are_exact_rationals():
    exact = LEGS.exact()
    assert len(exact) == 16 and exact[1] == (15, Fraction(46, 3), Fraction(29, 2)) and exact[-1] == (15, 18, Fraction(39, 2))
    assert np.array_equal(LEGS.floats(), [[float(x) for x in row] for row in exact])


def test_scaling_a_family_and_its_legs_changes_no_feature():
    base = {"parameters": {"x": {"values": ["12", "13"]}}, "joints": {"c": {"constant": "16*I", "x": "1"}}}
    one = family_from_dict({"base": "six-mode", **base})
    three = family_from_dict({
        "base": SIX_MODE_GEOMETRY.scaled(3).to_dict(),
        "parameters": {"x": {"values": ["12", "13"]}},
        "joints": {"c": {"constant": "48*I", "x": "3"}},
    })
    a = sweep(SweepSpec(one, LEGS)).columns
    b = sweep(SweepSpec(three, LegGrid(45, (42, 54), ("87/2", "117/2"), 4))).columns
    for name in FEATURES["shares"].columns | FEATURES["max_modes"].columns:
        assert a[name] == b[name], name


def test_chunks_cover_the_family_once_and_depend_on_the_sweep_only():
    spec = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 3), LEGS, ["max_modes"], chunk_size=4)
    assert spec.chunks == 3
    designs = [d for k in range(spec.chunks) for d in compute_chunk(spec, k)["design"]]
    assert designs == list(range(9))
    # the default size: about CHUNK_SECONDS of estimated work, at most an eighth of the family
    auto = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 20), LEGS)
    assert auto.chunk_size == 50 and auto.chunks == 8
    slow = SweepSpec(platform_c_family("six-mode", (12, 14), (15, 17), 20), LEGS, ["cusps", "nodes"])
    assert slow.chunk_size == int(CHUNK_SECONDS / (FEATURES["cusps"].cost(4) + FEATURES["nodes"].cost(4))) < 50


def test_refusals():
    with pytest.raises(InputError, match="unknown feature"):
        SweepSpec(small_family(), LEGS, ["everything"])
    with pytest.raises(InputError, match="chunk-size"):
        SweepSpec(small_family(), LEGS, chunk_size=5)
    clash = family_from_dict({"base": "paper", "parameters": {"cusps": {"values": [1, 2]}}, "joints": {"c": {"cusps": "1"}}})
    with pytest.raises(InputError, match="clash"):
        SweepSpec(clash, LEGS, ["cusps"])
    for bad in ((0, (1, 2), (1, 2), 3), (1, (2, 1), (1, 2), 3), (1, (1, 2), (1, 2), 1), (1, (1, 2), (1, 2), 10**6)):
        with pytest.raises(InputError):
            LegGrid(*bad)


def test_a_feature_without_its_function_is_refused(monkeypatch):
    monkeypatch.setitem(FEATURES, "nodes", FEATURES["nodes"].__class__(FEATURES["nodes"].columns, FEATURES["nodes"].cost, ("rpr3.singular.curve", "no_such_function")))
    assert "nodes" not in available_features()
    with pytest.raises(InputError, match=r"has no rpr3\.singular\.curve\.no_such_function"):
        SweepSpec(small_family(), LEGS, ["nodes"])


def test_an_undecided_proof_is_a_null(monkeypatch):
    import rpr3.singular.cusps

    def undecided(sa, geometry):
        raise CertificationError("a candidate stayed undecided")

    monkeypatch.setattr(rpr3.singular.cusps, "cusps", undecided)
    table = sweep(SweepSpec(small_family(), LEGS, ["cusps"]))
    assert table.columns["cusps"] == [None] * 4


@pytest.mark.slow
def test_cusps_are_the_proven_list():
    from rpr3.singular.cusps import cusps

    fam = family_from_dict({"base": "six-mode", "parameters": {"x": {"values": ["17"]}}, "joints": {"b": {"constant": "0", "x": "1"}}})
    table = sweep(SweepSpec(fam, LEGS, ["cusps"]))
    assert table.columns["cusps"] == [len(cusps(15, geometry=SIX_MODE_GEOMETRY))]


@pytest.mark.slow
def test_two_local_workers_give_the_serial_table():
    spec = SweepSpec(platform_c_family("six-mode", (11, 15), (14, 18), 3), LegGrid(15, (12, 20), (12, 20), 12), chunk_size=2)
    serial = sweep(spec)
    parallel = sweep(spec, workers=2, progress=False)
    assert parallel.columns == serial.columns and parallel.to_csv() == serial.to_csv()


def test_the_table_as_csv_and_arrow():
    table = sweep(SweepSpec(small_family(), LEGS, ["max_modes"]))
    text = table.to_csv().splitlines()
    assert text[0].startswith("# rpr3 sweep {") and text[1].split(",")[:3] == ["design", "re", "im"]
    arrow = table.to_arrow()
    assert arrow.column("max_modes").to_pylist() == table.columns["max_modes"]
    assert str(arrow.schema.field("max_modes").type) == "int64" and str(arrow.schema.field("re").type) == "string"
    assert table.grid("max_modes").shape == (2, 2) and list(table.axis("im")) == [15.0, 17.0]


def test_mode_change_tries_every_other_posture(monkeypatch):
    """The feature's plumbing, with connect replaced by a recorder: found when some other posture is reached."""
    import sys
    import types

    calls = []

    def connect(legs, *, start, end, geometry):
        calls.append((start, end))
        return types.SimpleNamespace(found=end == 3)

    monkeypatch.setitem(sys.modules, "rpr3.singular.connect", types.SimpleNamespace(connect=connect))
    import rpr3.singular

    monkeypatch.setattr(rpr3.singular, "connect", sys.modules["rpr3.singular.connect"], raising=False)
    fam = family_from_dict({"base": "six-mode", "parameters": {"x": {"values": ["17"]}}, "joints": {"b": {"constant": "0", "x": "1"}}})
    with pytest.raises(InputError, match="needs a start"):
        SweepSpec(fam, LEGS, ["mode_change"])
    table = sweep(SweepSpec(fam, LEGS, ["mode_change"], start=((15, 16, 17), 1)))
    assert table.columns["mode_change_found"] == [True] and calls == [(1, 0), (1, 2), (1, 3)]
    calls.clear()
    table = sweep(SweepSpec(fam, LEGS, ["mode_change"], start=((15, 16, 17), 5)))
    assert table.columns["mode_change_found"] == [True] and calls == [(5, 0), (5, 1), (5, 2), (5, 3)]
    calls.clear()
    table = sweep(SweepSpec(fam, LEGS, ["mode_change"], start=((15, 30, 30), 3)))  # two real postures only
    assert table.columns["mode_change_found"] == [None] and calls == []
    assert SweepSpec(fam, LEGS, ["mode_change"], start=((15, 16, 17), 5)).to_dict()["start"] == {"legs": ["15", "16", "17"], "posture": 5}


@pytest.mark.slow
@pytest.mark.skipif("mode_change" not in available_features(), reason="rpr3.singular.connect is not in this version")
def test_mode_change_finds_the_connection_of_the_general_design():
    from rpr3.singular.connect import connect

    fam = family_from_dict({"base": "general", "parameters": {"x": {"values": ["1"]}}, "joints": {"c": {"constant": "0", "x": "1+2*I"}}})
    table = sweep(SweepSpec(fam, LegGrid(3, (7, 8), (7, 8), 2), ["mode_change"], start=((3, "4347/625", "9847/1250"), 1)))
    from rpr3.core.designs import GENERAL_GEOMETRY

    assert table.columns["mode_change_found"] == [connect((3, "4347/625", "9847/1250"), start=1, end=3, geometry=GENERAL_GEOMETRY).found] == [True]


@pytest.mark.slow
def test_nodes_and_shared_orientations_are_the_proven_lists():
    from rpr3.singular.cusps import shared_orientations
    from rpr3.singular.nodes import nodes

    fam = family_from_dict({"base": "six-mode", "parameters": {"x": {"values": ["17", "18"]}}, "joints": {"b": {"x": "1"}}})
    table = sweep(SweepSpec(fam, LEGS, ["nodes", "shared_orientations"]))
    for d, design in enumerate(fam.designs()):
        kinds = [n.kind for n in nodes(15, geometry=design.geometry)]
        assert (table.columns["crunodes"][d], table.columns["acnodes"][d]) == (kinds.count("crunode"), kinds.count("acnode"))
        assert table.columns["nodes"][d] == len(kinds)
        assert table.columns["shared_orientations"][d] == len(shared_orientations(15, geometry=design.geometry))
    assert table.columns["crunodes"][0] == 6  # the six-mode design's six crunodes at s_a = 15


def test_a_spec_comes_back_from_its_description():
    """``sweep_spec_from_dict`` inverts ``to_dict`` (what a dataset stores), start and chunk size included."""
    fam = family_from_dict({"base": "general", "parameters": {"x": {"values": ["1", "3/2"]}},
                            "joints": {"c": {"constant": "0", "x": "1+2*I"}}})
    spec = SweepSpec(fam, LegGrid(3, (7, 8), (7, 8), 2), ["max_modes"], chunk_size=1)
    assert sweep_spec_from_dict(json.loads(json.dumps(spec.to_dict()))) == spec
    if "mode_change" in available_features():
        moving = SweepSpec(fam, LegGrid(3, (7, 8), (7, 8), 2), ["mode_change"], start=((3, "4347/625", 7), 1))
        assert sweep_spec_from_dict(moving.to_dict()) == moving
    with pytest.raises(InputError, match="not the description of a sweep"):
        sweep_spec_from_dict({"family": fam.to_dict(), "features": ["max_modes"], "chunk_size": 1})
