"""The paper's two examples: where the paper prints their values, and their recomputation.

Examples
--------
>>> [SECTION[ex] for ex in EXAMPLES]
['Sec. 3.1.1', 'Sec. 3.1.2']
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ..certify.postures import solve
from ..core.geometry import PAPER_GEOMETRY

__all__ = ["EXAMPLES", "SECTION", "APPENDIX", "V_I_EQ", "S_EQ", "V_I7_EQ", "FIGURE", "ANGLE_NAMES", "LEGS", "recompute"]

EXAMPLES = ("example1", "example2")


SECTION = {"example1": "Sec. 3.1.1", "example2": "Sec. 3.1.2"}


APPENDIX = {"example1": "Appendix A", "example2": "Appendix B"}


V_I_EQ = {"example1": "Eq. (10)", "example2": "Eq. (13)"}


S_EQ = {"example1": "Eq. (11)", "example2": "Eq. (14)"}


V_I7_EQ = {"example1": "", "example2": "Eq. (12), "}


FIGURE = {"example1": 3, "example2": 4}


ANGLE_NAMES = ("theta_a", "theta_b", "theta_c", "alpha")


LEGS = "abc"


def recompute(values: Mapping[str, Any]) -> dict[str, Any]:
    """The paper's two examples, solved by :func:`rpr3.certify.postures.solve` with the transcribed legs.

    Examples
    --------
    >>> from rpr3.paper.transcription import load_paper_values
    >>> [len(s.postures) for s in recompute(load_paper_values()).values()]
    [2, 4]
    """
    return {ex: solve(values[ex]["legs"], geometry=PAPER_GEOMETRY) for ex in EXAMPLES}
