"""The assembly-mode map: the number of real postures over a grid of ``(s_b, s_c)``.

:func:`assembly_mode_map_figure` draws counts computed elsewhere (e.g. by
:mod:`rpr3.numeric.modemap`) in the fixed colours :data:`.COUNT_COLORS`.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure

from rpr3.errors import InputError

from .style import paper_styled

__all__ = ["MAX_REAL_POSTURES", "COUNT_COLORS", "CONTINUUM_COLOR", "CONTINUUM", "assembly_mode_map_figure"]

#: Largest number of real postures (assembly modes) of a 3-RPR.
MAX_REAL_POSTURES = 6
#: Colour of count 0, 1, ..., 6 in the assembly-mode map, from matplotlib's
#: qualitative 'tab20' palette: light grey for "no real posture", strong
#: blue, orange, green for the generic counts 2, 4, 6 and their light shades
#: for the odd counts 1, 3, 5, which only occur where two postures merge (a
#: singularity).  Fixed, so maps for different ``s_a`` compare directly.
COUNT_COLORS: tuple[str, ...] = (
    "#dddddd",
    "#aec7e8",
    "#1f77b4",
    "#ffbb78",
    "#ff7f0e",
    "#98df8a",
    "#2ca02c",
)


#: Colour of the samples with infinitely many postures (count -1).
CONTINUUM_COLOR = "#404040"
#: The count that stands for a continuum (as :data:`rpr3.numeric.batch.CONTINUUM`).
CONTINUUM = -1

# --- assembly-mode map ---------------------------------------------------------------


def _validated_counts(counts: np.ndarray) -> np.ndarray:
    arr = np.asarray(counts)
    if arr.ndim != 2 or min(arr.shape) < 2:
        raise InputError(f"counts must be a 2-D array with at least 2 samples per axis, got shape {arr.shape}")
    if arr.dtype.kind not in "iuf":
        raise InputError(f"counts must be integers (numbers of real postures), got dtype {arr.dtype}")
    if arr.dtype.kind == "f":
        bad = ~np.isfinite(arr) | (arr != np.round(arr))
        if bad.any():
            idx = tuple(int(i) for i in np.argwhere(bad)[0])
            raise InputError(f"counts must be integers (numbers of real postures), got {arr[idx]} at index {idx}")
    if (arr < CONTINUUM).any():
        idx = tuple(int(i) for i in np.argwhere(arr < CONTINUUM)[0])
        raise InputError(f"counts must be 0 to 6, or -1 for a continuum, got {arr[idx]} at index {idx}")
    if (arr > MAX_REAL_POSTURES).any():
        idx = tuple(int(i) for i in np.argwhere(arr > MAX_REAL_POSTURES)[0])
        raise InputError(f"a 3-RPR has at most {MAX_REAL_POSTURES} real postures, got {arr[idx]} at index {idx}")
    return arr.astype(int)


def _validated_range(rng: tuple[float, float], name: str) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in rng)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a pair of numbers (first, last), got {rng!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise InputError(f"{name} must be finite with first < last, got {rng!r}")
    return lo, hi


@paper_styled
def assembly_mode_map_figure(
    counts: np.ndarray,
    sb_range: tuple[float, float],
    sc_range: tuple[float, float],
    sa: float,
    *,
    title: str | None = None,
    figsize: tuple[float, float] = (5.0, 4.0),
) -> Figure:
    """Map of the number of real postures over a grid of leg lengths ``(s_b, s_c)``.

    ``counts[i, j]`` is the number of real postures for
    ``s_b = np.linspace(*sb_range, counts.shape[1])[j]`` and
    ``s_c = np.linspace(*sc_range, counts.shape[0])[i]`` (the layout of
    ``np.meshgrid(sb, sc)``); each sample is the centre of its pixel.  The
    colour legend is a discrete colour bar listing every count 0 to 6, in the
    fixed colours :data:`.COUNT_COLORS`, whether or not a count occurs, so that
    maps for different ``s_a`` read alike.

    Parameters
    ----------
    counts : array_like of int, shape (n_sc, n_sb)
        Integers 0 to 6, or -1 for a continuum of postures (drawn in
        :data:`.CONTINUUM_COLOR`, labelled infinity), at least 2 samples per
        axis; integer-valued floats are accepted.
    sb_range, sc_range : (float, float)
        First and last sampled ``s_b`` and ``s_c``, first < last.
    sa : float
        The fixed length of leg ``a``, named in the default title.
    title : str, optional
        Replaces the default title ``"Real postures, $s_a = ...$"``.
    figsize : (float, float), optional
        Width and height in inches (default 5 x 4). The text keeps its size in
        points, so a smaller figure shown at the same width has larger labels.

    Returns
    -------
    matplotlib.figure.Figure
        Of size ``figsize``; ``fig.axes[0]`` holds the image, ``fig.axes[1]``
        the colour bar.

    Raises
    ------
    InputError
        If ``counts`` is not 2-D, holds non-integers, counts below -1 or
        above 6, a range is not increasing, or ``figsize`` is not positive.

    Examples
    --------
    >>> fig = assembly_mode_map_figure(np.array([[0, 2], [4, 6]]), (2.0, 7.0), (2.0, 8.0), sa=2.0)
    >>> fig.axes[0].images[0].get_array().tolist()
    [[0, 2], [4, 6]]
    """
    data = _validated_counts(counts)
    b0, b1 = _validated_range(sb_range, "sb_range")
    c0, c1 = _validated_range(sc_range, "sc_range")
    if not math.isfinite(float(sa)):
        raise InputError(f"sa must be a finite number, got {sa!r}")
    # Samples are pixel centres: widen the extent by half a step on each side.
    hb = (b1 - b0) / (data.shape[1] - 1) / 2
    hc = (c1 - c0) / (data.shape[0] - 1) / 2

    if not all(math.isfinite(v) and v > 0 for v in figsize) or len(figsize) != 2:
        raise InputError(f"figsize must be two positive numbers, got {figsize!r}")
    fig = Figure(figsize=figsize, layout="constrained")
    ax = fig.add_subplot()
    # A continuum (count -1, infinitely many postures) gets its own colour and
    # legend entry, added only when one occurs so that other maps are unchanged.
    first = CONTINUUM if (data == CONTINUUM).any() else 0
    colours = ((CONTINUUM_COLOR,) if first == CONTINUUM else ()) + COUNT_COLORS
    n = len(colours)
    cmap = ListedColormap(colours, name="rpr3_counts")
    norm = BoundaryNorm(np.arange(first, first + n + 1) - 0.5, n)
    # 'none' keeps the pixels unresampled (crisp in SVG, exact in the file).
    im = ax.imshow(
        data,
        origin="lower",
        extent=(b0 - hb, b1 + hb, c0 - hc, c1 + hc),
        cmap=cmap,
        norm=norm,
        interpolation="none",
        aspect="auto",
    )
    bar = fig.colorbar(im, ax=ax, ticks=range(first, MAX_REAL_POSTURES + 1), drawedges=True)
    if first == CONTINUUM:
        bar.ax.set_yticklabels([r"$\infty$", *map(str, range(MAX_REAL_POSTURES + 1))])
    bar.set_label("number of real postures")
    bar.ax.tick_params(which="both", length=0)
    ax.set_xlabel(r"$s_b$")
    ax.set_ylabel(r"$s_c$")
    ax.set_title(title if title is not None else f"Real postures, $s_a = {float(sa):g}$")
    # Constrained layout moves the axes a little on every draw, and the tick
    # locator and formatter read rcParams at draw time: run them once, under
    # the paper style, and freeze the result so every save gives the same bytes.
    fig.draw_without_rendering()
    for axis in (ax.xaxis, ax.yaxis, bar.ax.yaxis):
        lo, hi = sorted(axis.get_view_interval())
        ticks = [
            (t, lab.get_text())
            for t, lab in zip(axis.get_majorticklocs(), axis.get_majorticklabels())
            if lo - 1e-9 <= t <= hi + 1e-9
        ]
        axis.set_ticks([t for t, _ in ticks], labels=[lab for _, lab in ticks])
    fig.draw_without_rendering()
    fig.set_layout_engine("none")
    return fig
