"""The design-plane figure of a sweep (:mod:`rpr3.numeric.sweep`)."""

from __future__ import annotations

from matplotlib.figure import Figure

from ..numeric.sweep import SweepResult

__all__ = ["sweep_figure"]


def sweep_figure(result: SweepResult, field: str = "six_share", *, label: str | None = None) -> Figure:
    """``field`` over the plane of the platform joint ``c`` (save with ``rpr3.plot.style.save_svg``).

    Examples
    --------
    >>> from rpr3.numeric.sweep import SweepResult
    >>> rows = [{"i": i, "j": j, "c_re": str(i), "c_im": str(j), "six_share": 0.5, "max_modes": 6, "cusps": ""}
    ...         for j in range(2) for i in range(2)]
    >>> sweep_figure(SweepResult(rows, 2)).axes[0].images[0].get_array().shape
    (2, 2)
    """
    from fractions import Fraction

    values = result.grid(field)
    re = [float(Fraction(r["c_re"])) for r in result.rows]
    im = [float(Fraction(r["c_im"])) for r in result.rows]
    dx = (max(re) - min(re)) / (2 * (result.k - 1))
    dy = (max(im) - min(im)) / (2 * (result.k - 1))
    fig = Figure(figsize=(4.8, 3.8))
    ax = fig.add_subplot(1, 1, 1)
    image = ax.imshow(
        values,
        origin="lower",
        aspect="auto",
        cmap="viridis",
        interpolation="nearest",
        extent=(min(re) - dx, max(re) + dx, min(im) - dy, max(im) + dy),
    )
    fig.colorbar(image, ax=ax, label=label or field.replace("_", " "))
    ax.set_xlabel(r"$\mathrm{Re}\, c$")
    ax.set_ylabel(r"$\mathrm{Im}\, c$")
    fig.tight_layout()
    return fig
