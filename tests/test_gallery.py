"""The gallery's claims, checked exactly."""
from __future__ import annotations

from rpr3.algebra.groebner import eliminate
from rpr3.certify.counting import count_real_postures
from rpr3.core.designs import (
    GENERAL_GEOMETRY,
    GENERAL_LEGS,
    NON_SEPARATING_GEOMETRY,
    NON_SEPARATING_LEGS,
    SINGULAR_GEOMETRY,
    SINGULAR_LEGS,
    SIX_MODE_GEOMETRY,
    SIX_MODE_LEGS,
    TRANSLATION_GEOMETRY,
    TRANSLATION_LEGS,
)
from rpr3.core.ideal import VARIABLES, position_ideal


def test_claims() -> None:
    assert count_real_postures(SIX_MODE_LEGS, geometry=SIX_MODE_GEOMETRY).count == 6
    singular = count_real_postures(SINGULAR_LEGS, geometry=SINGULAR_GEOMETRY)
    assert singular.count == 3 and singular.multiplicities[singular.alphas.index(0.0)] == 2
    shared = eliminate(position_ideal(NON_SEPARATING_LEGS, geometry=NON_SEPARATING_GEOMETRY))
    assert shared.eliminant.degree() == 5 and len(shared.variety) == 6
    assert shared.eliminant.eval(VARIABLES[-1], 1) == 0
    general = eliminate(position_ideal(GENERAL_LEGS, geometry=GENERAL_GEOMETRY))
    assert len(general.variety) == 6 and count_real_postures(GENERAL_LEGS, geometry=GENERAL_GEOMETRY).count == 2
    assert eliminate(position_ideal(TRANSLATION_LEGS, geometry=TRANSLATION_GEOMETRY)).status == "positive-dimensional"
