"""The singular curve against exact posture counts (rpr3.certify.counting)."""
from fractions import Fraction

from rpr3.certify.counting import exact_count
from rpr3.core.geometry import PAPER_GEOMETRY
from rpr3.singular.curve import singular_curve


def test_count_changes_by_two_across_the_curve_only():
    crossings = singular_curve(2, geometry=PAPER_GEOMETRY).crossings(4)
    assert len(crossings) == 2
    step = Fraction(1, 50)
    for x in crossings:
        q = Fraction(x).limit_denominator(1000)
        below, above = exact_count([2, 4, q - step], geometry=PAPER_GEOMETRY), exact_count([2, 4, q + step], geometry=PAPER_GEOMETRY)
        assert abs(below - above) == 2
    # between the crossings, away from the curve, the count does not change
    mid = [Fraction(c).limit_denominator(100) for c in (crossings[0] + 0.5, crossings[1] - 0.5)]
    assert exact_count([2, 4, mid[0]], geometry=PAPER_GEOMETRY) == exact_count([2, 4, mid[1]], geometry=PAPER_GEOMETRY)
