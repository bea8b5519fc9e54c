"""The paper's figures, rebuilt from the solver.

The four figures of the paper are drawn from what :mod:`rpr3` computes, never
from the coordinates the paper prints:

- Fig. 1, :func:`figure_power_of_a_point`: ``Z = 1/2`` and its inverse in the
  unit circle;
- Fig. 2, :func:`figure_eliminant_roots`: the roots of the eliminants ``g8``
  and ``h8`` of both examples against the unit circle;
- Figs. 3 and 4, :func:`figure_postures`: the real postures of example 1 and
  example 2, in the order of the paper's solution sets ``S``
  (:func:`postures_in_paper_order`).

:data:`PAPER_FIGURES` maps the file names committed under ``book/figures/``
to these builders and :func:`write_figures` saves them with
:func:`rpr3.plot.style.save_svg`.

Examples
--------
>>> sorted(PAPER_FIGURES)[:2]
['fig1-power-of-a-point.svg', 'fig2-eliminant-roots.svg']
>>> from rpr3.core.decimals import format_degrees
>>> [format_degrees(a) for a in postures_in_paper_order("example1")[1].angles]
['95.33', '163.30', '-63.17', '-19.18']
"""

from __future__ import annotations

import functools
import pathlib
from collections.abc import Callable, Sequence

from matplotlib.figure import Figure

from ..certify.postures import Posture, Solution, solve
from ..core.decimals import format_degrees
from ..core.geometry import PAPER_EXAMPLES, PAPER_GEOMETRY
from ..core.numbers import gaussian_to_complex
from ..errors import InputError
from ..plot.circle import power_of_a_point_figure, unit_circle_roots_figure
from ..plot.postures import postures_figure
from ..plot.style import save_svg
from .matching import match_printed, posture_distance
from .transcription import load_paper_values, printed_solution_sets

__all__ = [
    "PAPER_S",
    "EXAMPLE_NAMES",
    "example_solution",
    "postures_in_paper_order",
    "posture_caption",
    "figure_power_of_a_point",
    "figure_eliminant_roots",
    "figure_postures",
    "PAPER_FIGURES",
    "write_figures",
]

#: The solution sets ``S`` as the paper prints them, ``(theta_a, theta_b,
#: theta_c, alpha)`` in degrees, slips included (95.32 and -63.16 in example
#: 1), read from the transcription by
#: :func:`rpr3.paper.transcription.printed_solution_sets`.  Used only to put the
#: recomputed postures in the paper's order.
PAPER_S: dict[str, tuple[tuple[float, ...], ...]] = printed_solution_sets(load_paper_values())

#: The legend names of the two examples in Fig. 2.
EXAMPLE_NAMES: dict[str, str] = {"example1": "Example 1", "example2": "Example 2"}

# --- the examples ------------------------------------------------------------------


@functools.cache
def example_solution(example: str) -> Solution:
    """:func:`rpr3.certify.postures.solve` for one of the paper's examples, computed once per process.

    Parameters
    ----------
    example : str
        ``"example1"`` or ``"example2"`` (a key of :data:`rpr3.core.geometry.PAPER_EXAMPLES`).

    Raises
    ------
    InputError
        For any other name.

    Examples
    --------
    >>> len(example_solution("example2").postures)
    4
    """
    if example not in PAPER_EXAMPLES:
        raise InputError(f"unknown example {example!r}; known: {', '.join(PAPER_EXAMPLES)}")
    return solve(PAPER_EXAMPLES[example], PAPER_GEOMETRY)


def postures_in_paper_order(example: str) -> list[Posture]:
    """The real postures of ``example`` in the order of the paper's ``S``.

    The printed tuples of :data:`PAPER_S` are paired with the recomputed
    postures by :func:`rpr3.paper.matching.match_printed`, scored by
    :func:`rpr3.paper.matching.posture_distance`, as the errata check pairs them;
    postures the paper does not list would follow in the solver's order.

    Examples
    --------
    >>> [format_degrees(p.alpha) for p in postures_in_paper_order("example2")]
    ['107.36', '-107.36', '17.55', '-17.55']
    """
    postures = list(example_solution(example).postures)
    printed = PAPER_S[example][: len(postures)]
    order = match_printed(printed, postures, posture_distance)
    return [postures[j] for j in order] + [p for j, p in enumerate(postures) if j not in order]


def posture_caption(posture: Posture) -> str:
    r"""Sub-caption of a posture panel: the four recomputed angles, 2 decimals.

    Examples
    --------
    >>> posture_caption(postures_in_paper_order("example1")[0])
    '$\\theta_a = 60.75°$, $\\theta_b = 128.72°$, $\\theta_c = -97.75°$, $\\alpha = 19.18°$'
    """
    names = (r"\theta_a", r"\theta_b", r"\theta_c", r"\alpha")
    return ", ".join(f"${n} = {format_degrees(a)}°$" for n, a in zip(names, posture.angles))


# --- the figures -------------------------------------------------------------------


def figure_power_of_a_point() -> Figure:
    """Fig. 1: ``Z = 1/2``, its inverse ``Z' = 2`` in the unit circle, and ``X, Y``.

    The same call as the inversion chapter's,
    :func:`rpr3.plot.circle.power_of_a_point_figure` with ``z = 0.5``, so both
    write the same bytes.

    Examples
    --------
    >>> len(figure_power_of_a_point().axes)
    1
    """
    return power_of_a_point_figure(0.5)


def figure_eliminant_roots() -> Figure:
    """Fig. 2: the roots of both eliminants, ``V(I_7)`` of each example, and the unit circle.

    Example 1 (roots of ``g8``) in black circles, example 2 (roots of
    ``h8``) in grey squares, from :attr:`rpr3.certify.postures.Solution.roots`.

    Examples
    --------
    >>> fig = figure_eliminant_roots()
    >>> [(ln.get_label(), len(ln.get_xdata())) for ln in fig.axes[0].lines if not ln.get_label().startswith("_")]
    [('Example 1', 4), ('Example 2', 4)]
    """
    return unit_circle_roots_figure(
        {EXAMPLE_NAMES[name]: example_solution(name).roots for name in ("example1", "example2")}
    )


def figure_postures(example: str, ncols: int | None = None) -> Figure:
    """Figs. 3 and 4: one panel per real posture of ``example``, in the paper's order.

    Drawn by :func:`rpr3.plot.postures.postures_figure` from the recomputed platform
    joints, each panel captioned with the recomputed angles
    (:func:`posture_caption`).

    Parameters
    ----------
    example : str
        ``"example1"`` (Fig. 3, two postures) or ``"example2"`` (Fig. 4, four).
    ncols : int, optional
        Panels per row: two, as in the paper, by default; one for the
        narrow variant a phone shows.

    Examples
    --------
    >>> len(figure_postures("example1").axes)
    2
    """
    postures = postures_in_paper_order(example)
    base = [gaussian_to_complex(k) for k in PAPER_GEOMETRY.base]
    return postures_figure(base, [p.platform for p in postures], [posture_caption(p) for p in postures], ncols=ncols)


#: The paper's figures, each committed file name (under ``book/figures/``) mapped to its builder.
PAPER_FIGURES: dict[str, Callable[[], Figure]] = {
    "fig1-power-of-a-point.svg": figure_power_of_a_point,
    "fig2-eliminant-roots.svg": figure_eliminant_roots,
    "fig3-example1-postures.svg": functools.partial(figure_postures, "example1"),
    "fig4-example2-postures.svg": functools.partial(figure_postures, "example2"),
    "fig4-example2-postures-phone.svg": functools.partial(figure_postures, "example2", ncols=1),
}


def write_figures(directory: str | pathlib.Path, names: Sequence[str] | None = None) -> list[pathlib.Path]:
    """Draw and save figures of :data:`PAPER_FIGURES` as SVG files in ``directory``.

    Parameters
    ----------
    directory : str or pathlib.Path
        Created if missing; the book's is ``book/figures``.
    names : sequence of str, optional
        File names, keys of :data:`PAPER_FIGURES`; all of them by default.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order of ``names``.

    Raises
    ------
    InputError
        For a name that is not in :data:`PAPER_FIGURES`.

    Examples
    --------
    >>> import tempfile
    >>> [p.name for p in write_figures(tempfile.mkdtemp(), ["fig2-eliminant-roots.svg"])]
    ['fig2-eliminant-roots.svg']
    """
    names = list(PAPER_FIGURES) if names is None else list(names)
    unknown = [n for n in names if n not in PAPER_FIGURES]
    if unknown:
        raise InputError(f"not a paper figure: {', '.join(unknown)}; known: {', '.join(PAPER_FIGURES)}")
    directory = pathlib.Path(directory)
    return [save_svg(PAPER_FIGURES[n](), directory / n) for n in names]
