"""The figures' common style, and deterministic SVG output.

Every builder of :mod:`rpr3.plot` runs inside the matplotlib ``'default'``
style plus :data:`~rpr3.plot.style.PAPER_STYLE` (STIX fonts, the Times look of the paper), by
the decorator :func:`paper_styled`, so a user's matplotlibrc or style does not
change the drawings; :func:`save_svg` writes a figure as an SVG whose bytes
depend only on the figure.

Examples
--------
>>> as_points([1, 2j], "base")
[(1+0j), 2j]
"""

from __future__ import annotations

import functools
import math
import pathlib
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, BinaryIO, TypeVar, cast, overload

import matplotlib as mpl
import matplotlib.style
from matplotlib.figure import Figure

from rpr3.errors import InputError

if TYPE_CHECKING:
    from matplotlib.typing import RcKeyType

__all__ = ["PAPER_STYLE", "INK", "LABEL_FONTSIZE", "paper_styled", "save_svg", "as_points"]

#: rcParams applied (over matplotlib's defaults) while a figure is built.
#: STIX is bundled with matplotlib, so the glyphs never depend on system fonts.
PAPER_STYLE: dict[str, Any] = {
    "font.family": "STIXGeneral",
    "mathtext.fontset": "stix",
    "font.size": 10.0,
    "lines.linewidth": 0.8,
    "patch.linewidth": 0.8,
    "lines.solid_capstyle": "butt",
    "lines.solid_joinstyle": "miter",
}

#: rcParams applied while an SVG is written.  A fixed salt makes the ids of
#: clip paths, markers and glyphs reproducible; glyphs become paths so the file
#: needs no font; 'savefig.bbox' is pinned so a matplotlibrc cannot crop.
_SVG_RC: dict[RcKeyType, Any] = {
    "svg.hashsalt": "rpr3",
    "svg.fonttype": "path",
    "svg.image_inline": True,
    "svg.id": None,
    "savefig.bbox": None,
}
#: None drops the element; the default Date and Creator would carry the
#: current time and the matplotlib version.
_SVG_METADATA: dict[str, Any] = {"Date": None, "Creator": None}

INK = "black"
GRID_COLOR = "#bfbfbf"  # TikZ gray!50
PLATFORM_COLOR = "#cccccc"  # TikZ black!20
GRID_LINEWIDTH = 0.4
LABEL_FONTSIZE = 11.0

_F = TypeVar("_F", bound=Callable[..., Any])


def paper_styled(func: _F) -> _F:
    """Run ``func`` under matplotlib's defaults plus :data:`~rpr3.plot.style.PAPER_STYLE`.

    Text properties (font, math font) are fixed when artists are created, so
    the style must be active while building, not only while saving.
    """

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with mpl.style.context(["default", PAPER_STYLE]):
            result = func(*args, **kwargs)
            if isinstance(result, Figure):
                # Creates tick labels now, with the style's fonts; later ticks
                # copy their properties from these.
                result.draw_without_rendering()
            return result

    return wrapper  # type: ignore[return-value]


# --- saving ------------------------------------------------------------------


@overload
def save_svg(fig: Figure, path: str | pathlib.Path) -> pathlib.Path: ...
@overload
def save_svg(fig: Figure, path: BinaryIO) -> BinaryIO: ...
def save_svg(fig: Figure, path: str | pathlib.Path | BinaryIO) -> pathlib.Path | BinaryIO:
    """Write ``fig`` to ``path`` as an SVG whose bytes depend only on the figure.

    The SVG holds no date and no version string, its internal ids come from a
    fixed salt and text is stored as paths, so the same figure gives the same
    bytes on every call, in every process (whatever ``PYTHONHASHSEED``) and
    without the fonts installed.  Parent directories are created.  The figure
    is not closed, and the global rcParams are left untouched.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str, pathlib.Path or binary stream
        Destination file, conventionally ending in ``.svg``, or an open
        binary stream such as ``sys.stdout.buffer``.

    Returns
    -------
    pathlib.Path or binary stream
        ``path``.

    Examples
    --------
    >>> import tempfile
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "sub" / "fig1.svg"
    >>> from rpr3.plot.circle import power_of_a_point_figure
    >>> fig = power_of_a_point_figure(0.5)
    >>> save_svg(fig, out).read_bytes() == save_svg(fig, out).read_bytes()
    True
    """
    if not hasattr(path, "write"):
        path = pathlib.Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
    else:  # hasattr cannot rule out str for mypy, but a str has no ``write``
        path = cast(BinaryIO, path)
    with mpl.rc_context(_SVG_RC):
        # Explicit arguments, so that savefig.* settings cannot change the file.
        fig.savefig(
            path,
            format="svg",
            metadata=_SVG_METADATA,
            dpi="figure",
            facecolor="auto",
            edgecolor="auto",
            transparent=False,
        )
    return path


def as_points(values: Sequence[complex], name: str, count: int | None = None) -> list[complex]:
    """``values`` as a list of finite complex numbers, ``count`` of them if given.

    Raises
    ------
    InputError
        If a value is not a complex number, is not finite, or the count is wrong.

    Examples
    --------
    >>> as_points([1, 2j], "base")
    [(1+0j), 2j]
    """
    try:
        pts = [complex(v) for v in values]
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be a sequence of complex numbers: {exc}") from None
    if count is not None and len(pts) != count:
        raise InputError(f"{name} must hold exactly {count} points, got {len(pts)}")
    if not all(math.isfinite(p.real) and math.isfinite(p.imag) for p in pts):
        raise InputError(f"{name} must hold finite points, got {pts}")
    return pts
