"""The records of the errata check: one :class:`Check` per printed value, its :class:`Erratum`."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from .errata_rules import ERRATUM_KINDS

__all__ = ["CATEGORIES", "Erratum", "Check", "PaperCheck"]

#: The categories of printed values, in the order :func:`.check_paper` checks them.
CATEGORIES = (
    "input data",
    "counts stated in words",
    "basis coefficients",
    "V(I_7)",
    "V(I_6)",
    "V(I)",
    "S",
    "subfigure captions",
    "Fig. 1 points",
    "Fig. 2 markers",
    "TikZ leg directions",
    "TikZ leg strokes",
    "TikZ leg lengths and joints",
    "TikZ platform polygons",
    "TikZ platform edges",
)


@dataclass(frozen=True)
class Erratum:
    """One printed value that disagrees with the recomputation.

    Attributes
    ----------
    where : str
        Where the paper prints it (section, equation or figure, entry).
    printed : str
        The value as the paper prints it.
    recomputed : str
        The recomputed value at the paper's precision (exact for coefficients).
    kind : str
        One of :data:`.ERRATUM_KINDS`.
    evidence : str
        A short sentence, built from numbers, that supports the verdict.
    category : str
        One of :data:`.CATEGORIES`.
    """

    where: str
    printed: str
    recomputed: str
    kind: str
    evidence: str
    category: str = ""

    def to_dict(self) -> dict[str, str]:
        """The JSON form written by :func:`.write_errata`."""
        return asdict(self)


@dataclass(frozen=True)
class Check:
    """One printed value compared with its recomputation (``kind`` is None when they agree).

    Examples
    --------
    >>> c = Check("S", "Eq. (11), theta_a", "95.32", "95.33", "rounding slip")
    >>> c.agrees, c.erratum().kind
    (False, 'rounding slip')
    """

    category: str
    where: str
    printed: str
    recomputed: str
    kind: str | None = None
    evidence: str = ""

    @property
    def agrees(self) -> bool:
        return self.kind is None

    def erratum(self) -> Erratum | None:
        if self.kind is None:
            return None
        return Erratum(self.where, self.printed, self.recomputed, self.kind, self.evidence, self.category)


@dataclass
class PaperCheck:
    """Every comparison :func:`.check_paper` made, and the solutions it used.

    Attributes
    ----------
    checks : list of Check
        In the order of :data:`.CATEGORIES`, then of the paper.
    solutions : dict
        ``{"example1": Solution, "example2": Solution}`` from :func:`rpr3.certify.postures.solve`.
    """

    checks: list[Check]
    solutions: dict[str, Any]

    @property
    def errata(self) -> list[Erratum]:
        return [e for c in self.checks if (e := c.erratum()) is not None]  # None exactly when kind is None

    def counts(self) -> list[tuple[str, int, int]]:
        """``(category, values checked, values that agree)`` for each category."""
        out = []
        for cat in CATEGORIES:
            mine = [c for c in self.checks if c.category == cat]
            out.append((cat, len(mine), sum(c.agrees for c in mine)))
        return out

    def kinds(self) -> dict[str, int]:
        """Number of errata of each kind, every kind of :data:`.ERRATUM_KINDS` listed."""
        return {k: sum(e.kind == k for e in self.errata) for k in ERRATUM_KINDS}
