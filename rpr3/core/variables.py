"""The names of the eight unknowns, in the paper's lex order (no sympy needed).

``cis_k`` is the unit direction of leg ``k``, ``cis_alpha`` the platform's
orientation, and each barred name the independent unknown that is the
conjugate of its partner on a real posture.

Examples
--------
>>> VARIABLE_NAMES[0], VARIABLE_NAMES[-1]
('cis_a', 'cisbar_alpha')
"""

from __future__ import annotations

__all__ = ["VARIABLE_NAMES"]

#: Variable names in the paper's lex order, highest first.
VARIABLE_NAMES: tuple[str, ...] = (
    "cis_a",
    "cis_b",
    "cis_c",
    "cis_alpha",
    "cisbar_a",
    "cisbar_b",
    "cisbar_c",
    "cisbar_alpha",
)
