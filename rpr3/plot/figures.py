"""The figure builders of :mod:`rpr3.plot` in one namespace.

Each builder lives in the module listed here, and new code imports it from there:

- :mod:`rpr3.plot.style`: :data:`.PAPER_STYLE` and :func:`save_svg`;
- :mod:`rpr3.plot.circle`: :func:`power_of_a_point_figure` (Fig. 1) and
  :func:`unit_circle_roots_figure` (Fig. 2);
- :mod:`rpr3.plot.postures`: :func:`posture_axes` and :func:`postures_figure`
  (Figs. 3 and 4);
- :mod:`rpr3.plot.modemap_figure`: :func:`assembly_mode_map_figure`,
  :data:`.COUNT_COLORS`.

Examples
--------
>>> from rpr3.plot import circle
>>> power_of_a_point_figure is circle.power_of_a_point_figure
True
"""

from __future__ import annotations

from .circle import power_of_a_point_figure, unit_circle_roots_figure
from .modemap_figure import COUNT_COLORS, assembly_mode_map_figure
from .postures import posture_axes, postures_figure
from .style import PAPER_STYLE, save_svg

__all__ = [
    "PAPER_STYLE",
    "COUNT_COLORS",
    "save_svg",
    "power_of_a_point_figure",
    "unit_circle_roots_figure",
    "posture_axes",
    "postures_figure",
    "assembly_mode_map_figure",
]
