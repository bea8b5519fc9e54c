"""The assembly-mode map as a figure: :mod:`rpr3.numeric.modemap`'s exact counts, drawn."""

from __future__ import annotations

from matplotlib.figure import Figure

from ..core.geometry import PAPER_GEOMETRY, Geometry
from ..numeric.modemap import assembly_mode_counts
from .modemap_figure import assembly_mode_map_figure

__all__ = ["assembly_mode_map"]


def assembly_mode_map(
    geometry: Geometry = PAPER_GEOMETRY,
    sa: float = 2.0,
    sb_range: tuple[float, float] = (1.0, 8.0),
    sc_range: tuple[float, float] = (1.0, 8.0),
    n: int = 400,
    *,
    title: str | None = None,
    figsize: tuple[float, float] = (5.0, 4.0),
) -> Figure:
    """The assembly-mode map as a figure (save it with :func:`rpr3.plot.figures.save_svg`).

    ``title`` and ``figsize`` as in :func:`rpr3.plot.modemap_figure.assembly_mode_map_figure`.

    Raises
    ------
    InputError
        As :func:`rpr3.numeric.modemap.assembly_mode_counts` does.  Samples with
        infinitely many postures are drawn in their own colour.

    Examples
    --------
    >>> fig = assembly_mode_map(PAPER_GEOMETRY, 2.0, (3.0, 4.0), (2.0, 3.0), 3)
    >>> fig.axes[0].images[0].get_array().shape
    (3, 3)
    """
    modes = assembly_mode_counts(geometry, sa, sb_range, sc_range, n)
    return assembly_mode_map_figure(modes.counts, sb_range, sc_range, sa, title=title, figsize=figsize)
