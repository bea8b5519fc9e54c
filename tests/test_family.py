"""Families of designs (rpr3.numeric.family): exact affine joints, the file grammar, its refusals."""

import itertools
import json
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rpr3.core.designs import SIX_MODE_GEOMETRY
from rpr3.core.numbers import MAX_DIGITS, QI
from rpr3.errors import InputError
from rpr3.numeric.family import MAX_DESIGNS, Parameter, family_from_dict, load_family, platform_c_family

FAMILY = {
    "name": "two joints move",
    "base": "six-mode",
    "parameters": {"s": {"range": ["-1/2", "1/2"], "steps": 3}, "t": {"values": ["0", "2", "7/3"]}},
    "joints": {"c": {"constant": "13+16*I", "s": "1", "t": "I"}, "B": {"constant": "16", "s": "-2+I", "t": "1/3"}},
}


def test_designs_are_the_affine_joints_exactly():
    fam = family_from_dict(FAMILY)
    assert len(fam) == 9 and fam.names == ("s", "t")
    s_values = [Fraction(-1, 2), Fraction(0), Fraction(1, 2)]
    t_values = [Fraction(0), Fraction(2), Fraction(7, 3)]
    designs = list(fam.designs())
    for d in designs:
        # the first parameter varies fastest
        s, t = s_values[d.index % 3], t_values[d.index // 3]
        assert d.values == (s, t) and d.indices == (d.index % 3, d.index // 3)
        g = d.geometry
        assert g.c == QI(13, 16) + s + QI(0, 1) * t
        assert QI(16) + QI(-2, 1) * s + QI(Fraction(1, 3)) * t == g.B
        assert (g.A, g.C, g.a, g.b) == (SIX_MODE_GEOMETRY.A, SIX_MODE_GEOMETRY.C, SIX_MODE_GEOMETRY.a, SIX_MODE_GEOMETRY.b)
    assert list(fam.designs(4, 6)) == designs[4:6]


def test_the_shorthand_is_the_family_of_c():
    short = platform_c_family("six-mode", (11, 15), (14, 18), 3)
    long = family_from_dict({
        "base": "six-mode",
        "parameters": {"re": {"range": [11, 15], "steps": 3}, "im": {"range": ["14", "18"], "steps": 3}},
        "joints": {"c": {"constant": "0", "re": "1", "im": "I"}},
    })
    assert short == long
    assert [str(d.geometry.c) for d in short.designs()][:4] == ["11 + 14*I", "13 + 14*I", "15 + 14*I", "11 + 16*I"]


def test_a_file_round_trips(tmp_path):
    path = tmp_path / "family.json"
    path.write_text(json.dumps(FAMILY))
    fam = load_family(str(path))
    assert family_from_dict(json.loads(json.dumps(fam.to_dict()))) == fam
    # a JSON float is read by its decimal text
    path.write_text(json.dumps({**FAMILY, "parameters": {"s": {"values": [0.1, 0.25]}}, "joints": {"c": {"s": "I"}}}))
    assert load_family(str(path)).parameters[0].values == (Fraction(1, 10), Fraction(1, 4))


def test_a_joint_left_out_is_the_base_s_and_a_constant_left_out_is_zero():
    fam = family_from_dict({"base": "six-mode", "parameters": {"s": {"values": ["5", "6"]}}, "joints": {"b": {"s": "3"}}})
    assert [d.geometry for d in fam.designs()] == [SIX_MODE_GEOMETRY.__class__(0, 16, "10*I", 0, 15, "13+16*I"), SIX_MODE_GEOMETRY.__class__(0, 16, "10*I", 0, 18, "13+16*I")]


def test_an_explicit_base_geometry():
    fam = family_from_dict({**FAMILY, "base": SIX_MODE_GEOMETRY.to_dict()})
    assert fam.base == SIX_MODE_GEOMETRY and fam.to_dict()["base"] == SIX_MODE_GEOMETRY.to_dict()


BAD = [
    ({"parameters": {}}, "give 1 to 3 parameters"),
    ({"parameters": {"a": {"values": [1]}}}, "parameter name 'a'"),
    ({"parameters": {"Bad": {"values": [1]}}}, "parameter name 'Bad'"),
    ({"parameters": {f"p{k}": {"values": [1, 2]} for k in range(4)}}, "give 1 to 3 parameters"),
    ({"parameters": {"s": {"range": [1, 0], "steps": 3}}}, "range must be increasing"),
    ({"parameters": {"s": {"range": [0, 1], "steps": 1}}}, "steps must be an integer from 2"),
    ({"parameters": {"s": {"range": [0, 1], "steps": True}}}, "steps must be an integer from 2"),
    ({"parameters": {"s": {"range": [0, 1], "steps": 3, "values": [1]}}}, "not both"),
    ({"parameters": {"s": {"values": [1, 1]}}}, "distinct"),
    ({"parameters": {"s": {"values": ["nan"]}}}, "not a Gaussian rational"),
    ({"parameters": {"s": {"values": [f"1e{MAX_DIGITS + 1}"]}}}, "exponent too large"),
    ({"parameters": {"s": {"values": ["\u0663"]}}}, "not a Gaussian rational"),
    ({"parameters": {"s": {"values": ["1_000"]}}}, "not a Gaussian rational"),
    ({"parameters": {"s": {"values": ["I"]}}}, "must be real"),
    ({"parameters": {"s": {"range": [0, 1], "steps": 400}, "t": {"values": list(range(400))}}}, "more than the"),
    ({"joints": {"d": {"s": "1"}}}, "unknown key"),
    ({"joints": {"c": {"u": "1"}}}, "unknown key"),
    ({"joints": {"c": {"t": "1"}}}, "parameter 's' moves no joint"),
    ({"base": "nowhere"}, "unknown design"),
    ({"extra": 1}, "unknown key"),
]


@pytest.mark.parametrize("change, message", BAD, ids=[m for _, m in BAD])
def test_bad_families_are_refused(change, message):
    data = {**FAMILY, "parameters": {"s": {"values": ["0", "1"]}, "t": {"values": [0, 1]}}} | change
    if "joints" not in change and "parameters" in change:
        names = list(change["parameters"])
        data["joints"] = {"c": dict.fromkeys(names, "1")} if names and names[0] not in ("a", "Bad") else {}
    with pytest.raises(InputError, match=message):
        family_from_dict(data)


def test_coinciding_joints_are_named():
    # c = s moves onto a = 0 at s = 0
    fam = family_from_dict({"base": "six-mode", "parameters": {"s": {"values": [1, 0]}}, "joints": {"c": {"s": 1}}})
    fam.design(0)
    with pytest.raises(InputError, match=r"design 1 \(s = 0\): two platform joints coincide"):
        fam.check()


def test_files_are_bounded_and_strict(tmp_path):
    path = tmp_path / "f.json"
    path.write_text(" " * 70_000)
    with pytest.raises(InputError, match="larger than"):
        load_family(str(path))
    path.write_text('{"base": "paper", "base": "six-mode"}')
    with pytest.raises(InputError, match="appears twice"):
        load_family(str(path))
    path.write_text('{"base": NaN}')
    with pytest.raises(InputError, match="not valid JSON"):
        load_family(str(path))
    with pytest.raises(InputError, match="cannot read"):
        load_family(str(tmp_path / "missing.json"))
    with pytest.raises(InputError, match="more than the"):
        platform_c_family("paper", (0, 1), (0, 1), 1000)
    assert MAX_DESIGNS >= 1000


exact = st.fractions(min_value=-20, max_value=20, max_denominator=12)


@settings(max_examples=60, deadline=None)
@given(lo=exact, width=st.fractions(min_value=Fraction(1, 10), max_value=10, max_denominator=12), steps=st.integers(2, 40))
def test_a_range_is_equally_spaced_and_exact(lo, width, steps):
    values = Parameter.from_range("x", lo, lo + width, steps).values
    assert values[0] == lo and values[-1] == lo + width and len(values) == steps
    assert len({b - a for a, b in itertools.pairwise(values)}) == 1


@settings(max_examples=40, deadline=None)
@given(coefficients=st.lists(st.tuples(exact, exact), min_size=2, max_size=2), factor=st.fractions(min_value=Fraction(1, 5), max_value=7, max_denominator=9).filter(bool))
def test_scaling_the_family_scales_every_design(coefficients, factor):
    """Constants and coefficients times k give every design times k (the family is linear in them)."""
    (p, q), (r, s) = coefficients
    if (p, q) == (0, 0):
        p = Fraction(1)
    data = {"base": "six-mode", "parameters": {"u": {"values": [1, 2]}}, "joints": {"c": {"constant": "30+30*I", "u": str(QI(p, q))}, "B": {"constant": "16", "u": str(QI(r, s))}}}
    scaled = {
        "base": SIX_MODE_GEOMETRY.scaled(factor).to_dict(),
        "parameters": data["parameters"],
        "joints": {"c": {"constant": str(QI(30, 30) * factor), "u": str(QI(p, q) * factor)}, "B": {"constant": str(SIX_MODE_GEOMETRY.B * factor), "u": str(QI(r, s) * factor)}},
    }
    try:
        one = [d.geometry for d in family_from_dict(data).designs()]
    except InputError:  # a design with coinciding joints: its scaled family has it too
        with pytest.raises(InputError):
            family_from_dict(scaled).check()
        return
    assert [d.geometry for d in family_from_dict(scaled).designs()] == [g.scaled(factor) for g in one]
