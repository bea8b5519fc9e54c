"""Tests of the figure builders of rpr3.plot: what each figure draws, and byte-stable SVG output.

Figures are checked through their artists (labelled as documented in
rpr3.plot.circle, rpr3.plot.postures, rpr3.plot.modemap_figure), never against committed figure files.
"""
from __future__ import annotations

import cmath
import math
import os
import pathlib
import re
import subprocess
import sys

import matplotlib as mpl
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.figure import Figure

from rpr3.plot.circle import power_of_a_point_figure, unit_circle_roots_figure
from rpr3.plot.machine import manipulator_figure
from rpr3.plot.modemap_figure import COUNT_COLORS, assembly_mode_map_figure
from rpr3.plot.postures import posture_axes, postures_figure
from rpr3.plot.style import save_svg

REPO = pathlib.Path(__file__).resolve().parents[1]

BASE = [0j, 6 + 0j, 8j]


def cis(deg: float) -> complex:
    return cmath.exp(1j * math.radians(deg))


def platform(sa: float, theta_a: float, alpha: float) -> list[complex]:
    """O_a, O_b, O_c of the paper's platform (l_ab = 3, l_ac = 4, right angle at O_a)."""
    oa = sa * cis(theta_a)
    return [oa, oa + 3 * cis(alpha), oa + 4j * cis(alpha)]


# Example 1, first posture, and the vertices of the paper's TikZ fill polygon.
EX1_A = platform(2, 60.75, 19.18)
EX1_A_TIKZ = [0.97724248 + 1.744992j, 3.8107158 + 2.7306029j, -0.33690543 + 5.5229564j]
EX1_B = platform(2, 95.32, -19.18)
EX2 = [platform(3.5, 29.7, 107.36), platform(3.5, 74.8, -107.36),
       platform(3.5, -140.94, 17.55), platform(3.5, -108.79, -17.55)]
ROOTS = {
    "Example 1": [0.549, 1.822, 0.944 - 0.329j, 0.944 + 0.329j],
    "Example 2": [-0.298 - 0.954j, -0.298 + 0.954j, 0.953 - 0.302j, 0.953 + 0.302j],
}


def tagged(ax, label: str) -> list:
    return [a for a in ax.get_children() if a.get_label() == label]


def one(ax, label: str):
    (artist,) = tagged(ax, label)
    return artist


def single_posture() -> Figure:
    fig = Figure(figsize=(3, 4))
    posture_axes(fig.add_subplot(), BASE, EX1_A)
    return fig


def count_grid() -> np.ndarray:
    sb, sc = np.meshgrid(np.linspace(2, 8, 7), np.linspace(2, 9, 5))
    return (np.clip((sb + sc - 4) // 3, 0, 3) * 2).astype(int)


#: Every figure builder, as run both here and in a fresh interpreter.
CASES = {
    "power": lambda: power_of_a_point_figure(0.5),
    "roots": lambda: unit_circle_roots_figure(ROOTS),
    "posture": single_posture,
    "example1": lambda: postures_figure(BASE, [EX1_A, EX1_B], ["first", "second"]),
    "example2": lambda: postures_figure(BASE, EX2),
    "map": lambda: assembly_mode_map_figure(count_grid(), (2, 8), (2, 9), sa=2.0),
    "machine": lambda: manipulator_figure(BASE, [0, 3, 4j], EX1_A),
}


def write_all(outdir: pathlib.Path) -> None:
    """Save every case as SVG into ``outdir`` (also run by the subprocess test)."""
    for name, build in CASES.items():
        save_svg(build(), outdir / f"{name}.svg")


# --- save_svg -----------------------------------------------------------------------


@pytest.mark.parametrize("name", CASES)
def test_builder_returns_figure_and_svg_is_stable(name, tmp_path):
    fig = CASES[name]()
    assert isinstance(fig, Figure)
    first = save_svg(fig, tmp_path / "one.svg").read_bytes()
    second = save_svg(fig, tmp_path / "two.svg").read_bytes()
    assert first == second
    # A second, separately built figure gives the same bytes too.
    assert save_svg(CASES[name](), tmp_path / "three.svg").read_bytes() == first
    text = first.decode("utf-8")
    assert text.startswith("<?xml")
    assert not re.search(r"\d{4}-\d{2}-\d{2}", text), "the SVG holds a date"
    assert "dc:date" not in text and "dc:creator" not in text
    assert mpl.__version__ not in text
    assert "<text" not in text, "text must be stored as paths"


def test_svg_is_identical_in_another_process(tmp_path):
    here = tmp_path / "here"
    there = tmp_path / "there"
    write_all(here)
    seed = "12345" if os.environ.get("PYTHONHASHSEED") != "12345" else "54321"
    env = dict(os.environ, PYTHONHASHSEED=seed,
               PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
    script = (
        "import importlib.util, pathlib, sys\n"
        "spec = importlib.util.spec_from_file_location('figure_cases', sys.argv[1])\n"
        "mod = importlib.util.module_from_spec(spec)\n"
        "spec.loader.exec_module(mod)\n"
        "mod.write_all(pathlib.Path(sys.argv[2]))\n"
    )
    subprocess.run([sys.executable, "-c", script, __file__, str(there)], env=env, cwd=REPO,
                   check=True, timeout=300)
    for name in CASES:
        assert (here / f"{name}.svg").read_bytes() == (there / f"{name}.svg").read_bytes(), name


def test_save_svg_makes_parents_and_leaves_rcparams(tmp_path):
    salt, fonttype = mpl.rcParams["svg.hashsalt"], mpl.rcParams["svg.fonttype"]
    fig = power_of_a_point_figure()
    out = save_svg(fig, str(tmp_path / "a" / "b" / "fig.svg"))
    assert out == tmp_path / "a" / "b" / "fig.svg" and out.is_file()
    assert (mpl.rcParams["svg.hashsalt"], mpl.rcParams["svg.fonttype"]) == (salt, fonttype)
    assert fig.axes, "save_svg must not close or clear the figure"


# --- Fig. 1 ---------------------------------------------------------------------------


@pytest.mark.parametrize("z", [0.5, 0.25, 0.8, 2.0, -0.5, 1.0])
def test_power_of_a_point_places_the_inverse(z):
    ax = power_of_a_point_figure(z).axes[0]
    zp = one(ax, "_point:Z'")
    assert zp.get_xdata()[0] == pytest.approx(1 / z, rel=1e-12)
    assert zp.get_ydata()[0] == 0
    assert one(ax, "_point:Z").get_xdata()[0] == z
    for name, x in (("C", 0), ("X", -1), ("Y", 1)):
        assert one(ax, f"_point:{name}").get_xdata()[0] == x
    axis = one(ax, "_real axis").get_xdata()
    assert axis[0] <= min(-1.2, z, 1 / z) and axis[1] >= max(2.2, z, 1 / z)


def test_power_of_a_point_paper_axis_and_labels():
    ax = power_of_a_point_figure(0.5).axes[0]
    assert list(one(ax, "_real axis").get_xdata()) == [-1.2, 2.2]
    texts = {t.get_text() for t in ax.texts}
    assert texts == {"$C$", "$Z$", "$Z'$", "$X$", "$Y$", r"$\omega$"}


@pytest.mark.parametrize("bad", [0, 0.0, 1j, 0.5 + 0.1j, math.inf, math.nan])
def test_power_of_a_point_rejects(bad):
    with pytest.raises(ValueError):
        power_of_a_point_figure(bad)


# --- Fig. 2 ---------------------------------------------------------------------------


def test_roots_markers_per_set():
    ax = unit_circle_roots_figure(ROOTS).axes[0]
    first, second = one(ax, "Example 1"), one(ax, "Example 2")
    assert len(first.get_xdata()) == 4 and len(second.get_xdata()) == 4
    assert (first.get_marker(), first.get_markerfacecolor()) == ("o", "black")
    assert (second.get_marker(), second.get_markerfacecolor(), second.get_markeredgecolor()) == (
        "s", "none", "gray")
    # Nearly coincident roots of the two sets both stay visible: the first set
    # is drawn over the second, whose hollow squares are larger.
    assert first.get_zorder() > second.get_zorder()
    assert second.get_markersize() > first.get_markersize()
    assert first.get_linestyle() == "None"
    np.testing.assert_allclose(first.get_xdata() + 1j * first.get_ydata(), ROOTS["Example 1"])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["Example 1", "Example 2"]
    assert {t.get_text() for t in ax.texts} >= {r"$\mathbb{S}$", r"$\mathrm{Re}$", r"$\mathrm{Im}$"}


def test_roots_more_sets_get_other_markers():
    sets = {f"set {k}": [complex(k, 0.1)] * (k + 1) for k in range(4)}
    ax = unit_circle_roots_figure(sets).axes[0]
    markers = [one(ax, name).get_marker() for name in sets]
    assert len(set(markers)) == 4
    assert [len(one(ax, name).get_xdata()) for name in sets] == [1, 2, 3, 4]
    with pytest.raises(ValueError, match="at most"):
        unit_circle_roots_figure({str(k): [1] for k in range(7)})


def _marker_centres_in_legend(fig: Figure) -> list:
    fig.draw_without_rendering()
    ax = fig.axes[0]
    box = ax.get_legend().get_window_extent()
    inside = []
    for line in ax.lines:
        if line.get_label().startswith("_"):
            continue
        pts = ax.transData.transform(np.column_stack([line.get_xdata(), line.get_ydata()]))
        r = line.get_markersize() / 72 * fig.dpi / 2
        inside += [tuple(p) for p in pts
                   if box.x0 - r < p[0] < box.x1 + r and box.y0 - r < p[1] < box.y1 + r]
    return inside


def test_roots_outside_circle_fit_and_legend_covers_nothing():
    fig = unit_circle_roots_figure(ROOTS)
    ax = fig.axes[0]
    assert ax.get_xlim()[1] > 1.822 and ax.get_xlim()[0] < -1
    assert _marker_centres_in_legend(fig) == []


@settings(max_examples=15, deadline=None, database=None)
@given(st.lists(st.lists(st.complex_numbers(max_magnitude=3.5, allow_nan=False, allow_infinity=False),
                         max_size=6), min_size=1, max_size=3))
def test_roots_legend_never_covers_a_root(sets):
    fig = unit_circle_roots_figure({f"Example {k + 1}": roots for k, roots in enumerate(sets)})
    ax = fig.axes[0]
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    every = [z for roots in sets for z in roots]
    assert all(x0 < z.real < x1 and y0 < z.imag < y1 for z in every)
    assert _marker_centres_in_legend(fig) == []


# --- Figs. 3 and 4 --------------------------------------------------------------------


def test_example_one_posture_matches_the_paper_polygon():
    np.testing.assert_allclose(EX1_A, EX1_A_TIKZ, atol=5e-5)


@pytest.mark.parametrize("joints", [EX1_A, EX1_B, *EX2], ids=lambda j: f"{j[0]:.2f}")
def test_posture_platform_and_legs(joints):
    fig = Figure()
    ax = fig.add_subplot()
    posture_axes(ax, BASE, joints)
    verts = one(ax, "_platform").get_xy()
    np.testing.assert_allclose(verts[:3, 0] + 1j * verts[:3, 1], joints, rtol=0, atol=1e-12)
    for k in range(3):
        rod = one(ax, f"_leg:{k}:rod").get_xydata()
        assert complex(*rod[-1]) == pytest.approx(joints[k], abs=1e-12)
        start = one(ax, f"_leg:{k}:base").get_xydata()
        assert complex(*start[0]) == pytest.approx(BASE[k], abs=1e-12)
        # Every part of the leg lies on the line from the base joint to O_k.
        u = (joints[k] - BASE[k]) / abs(joints[k] - BASE[k])
        for part in ("base", "rod"):
            for x, y in one(ax, f"_leg:{k}:{part}").get_xydata():
                assert ((complex(x, y) - BASE[k]) * u.conjugate()).imag == pytest.approx(0, abs=1e-9)
        # The cylinder is two strokes parallel to the leg, 0.2 either side.
        sleeve = [complex(*p) for p in one(ax, f"_leg:{k}:sleeve").get_xydata()]
        offsets = sorted(((p - BASE[k]) * u.conjugate()).imag for p in sleeve)
        np.testing.assert_allclose(offsets, [-0.2, -0.2, 0.2, 0.2], atol=1e-9)
        centre = one(ax, f"_joint:platform:{k}").center
        assert complex(*centre) == pytest.approx(joints[k])
    edges = [[complex(*p) for p in one(ax, f"_edge:{k}").get_xydata()] for k in (1, 2)]
    assert edges == [[joints[0], joints[1]], [joints[0], joints[2]]]
    assert ax.get_aspect() == 1.0 and not ax.axison


def test_posture_ground_blocks_face_the_base():
    ax = single_posture().axes[0]
    hatchings = tagged(ax, "_hatching")
    assert len(hatchings) == 3
    for base_joint, hatching in zip(BASE, hatchings):
        ys = np.concatenate([seg[:, 1] for seg in hatching.get_segments()])
        assert len(hatching.get_segments()) == 5
        if base_joint.imag < 4:  # A and B: ground below, as in the paper
            assert ys.max() <= base_joint.imag - 0.4 + 1e-9
        else:  # C at the top: block turned by 180 deg, ground above
            assert ys.min() >= base_joint.imag + 0.4 - 1e-9


def test_posture_grid_and_labels():
    ax = single_posture().axes[0]
    segs = one(ax, "_grid").get_segments()
    xs = sorted({s[0, 0] for s in segs if s[0, 0] == s[1, 0]})
    ys = sorted({s[0, 1] for s in segs if s[0, 1] == s[1, 1]})
    assert xs == [0, 2, 4, 6] and ys == [0, 2, 4, 6, 8]  # the paper's (0,0) grid (6,8)
    assert sorted(t.get_text() for t in ax.texts) == sorted(["A", "B", "C", "$O_a$", "$O_b$", "$O_c$"])
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    for p in BASE + EX1_A:
        assert x0 < p.real < x1 and y0 < p.imag < y1


def test_posture_grid_grows_with_the_platform():
    ax = Figure().add_subplot()
    posture_axes(ax, BASE, EX2[2])  # the paper draws (-4,-2) grid (6,8)
    segs = one(ax, "_grid").get_segments()
    xs = sorted({s[0, 0] for s in segs if s[0, 0] == s[1, 0]})
    ys = sorted({s[0, 1] for s in segs if s[0, 1] == s[1, 1]})
    assert (xs[0], xs[-1], ys[0], ys[-1]) == (-4, 6, -2, 8)


@pytest.mark.parametrize("kwargs, match", [
    ({"base": [0, 6], "joints": EX1_A}, "exactly 3"),
    ({"base": BASE, "joints": [0, 1 + 1j, 2j]}, "length zero"),
    ({"base": BASE, "joints": [math.nan, 1, 2]}, "finite"),
    ({"base": BASE, "joints": EX1_A, "grid_step": 0}, "grid_step"),
])
def test_posture_rejects(kwargs, match):
    with pytest.raises(ValueError, match=match):
        posture_axes(Figure().add_subplot(), **kwargs)


def test_postures_figure_same_scale_and_captions():
    fig = postures_figure(BASE, EX2, ["one", "(b) two", "three", "four"])
    assert len(fig.axes) == 4
    width_in, height_in = fig.get_size_inches()
    scales = set()
    for ax in fig.axes:
        pos = ax.get_position()
        scales.add(round(np.ptp(ax.get_xlim()) / (pos.width * width_in), 9))
        scales.add(round(np.ptp(ax.get_ylim()) / (pos.height * height_in), 9))
    assert len(scales) == 1, "every panel must have the same units per inch"
    captions = [one(ax, "_caption").get_text().replace("\n", " ") for ax in fig.axes]
    assert captions == ["(a) one", "(b) two", "(c) three", "(d) four"]


def test_postures_figure_rejects():
    with pytest.raises(ValueError):
        postures_figure(BASE, [])
    with pytest.raises(ValueError, match="captions"):
        postures_figure(BASE, [EX1_A], ["a", "b"])


# --- assembly-mode map ----------------------------------------------------------------


def test_assembly_map_image_equals_counts():
    counts = count_grid()
    fig = assembly_mode_map_figure(counts, (2, 8), (2, 9), sa=2.0)
    ax = fig.axes[0]
    (im,) = ax.images
    np.testing.assert_array_equal(np.asarray(im.get_array()), counts)
    assert im.origin == "lower"
    # Samples np.linspace(*range, n) are the pixel centres.
    np.testing.assert_allclose(im.get_extent(), [1.5, 8.5, 1.125, 9.875])
    assert "s_a = 2" in ax.get_title()
    assert "s_b" in ax.get_xlabel() and "s_c" in ax.get_ylabel()
    bar = fig.axes[1]
    assert list(bar.get_yticks()) == list(range(7))
    for k in range(7):
        assert mpl.colors.to_hex(im.cmap(im.norm(k))) == COUNT_COLORS[k]


def test_assembly_map_accepts_integral_floats_and_title():
    fig = assembly_mode_map_figure(np.array([[0.0, 2.0], [4.0, 6.0]]), (1, 2), (1, 2), 3.5, title="custom")
    assert fig.axes[0].get_title() == "custom"
    assert np.asarray(fig.axes[0].images[0].get_array()).dtype.kind == "i"


@pytest.mark.parametrize("counts, match", [
    (np.array([[0, 2.5], [4, 6]]), "integers"),
    (np.array([[0, np.nan], [4, 6]]), "integers"),
    (np.array([[0, -2], [4, 6]]), "or -1 for a continuum"),
    (np.array([[0, 2], [4, 8]]), "at most 6"),
    (np.array([[True, False], [False, True]]), "integers"),
    (np.array(["0", "2"]), "2-D"),
    (np.array([0, 2, 4]), "2-D"),
])
def test_assembly_map_rejects_bad_counts(counts, match):
    with pytest.raises(ValueError, match=match):
        assembly_mode_map_figure(counts, (2, 8), (2, 9), sa=2.0)


def test_assembly_map_rejects_bad_ranges():
    with pytest.raises(ValueError, match="sb_range"):
        assembly_mode_map_figure(np.zeros((2, 2), int), (8, 2), (2, 9), sa=2.0)


# --- the machine -------------------------------------------------------------------------


@pytest.mark.parametrize("legs_alpha", [(60.75, 19.18), (95.32, -19.18), (-140.94, 17.55), (29.7, 107.36)])
def test_machine_marks_the_angles_it_is_given(legs_alpha):
    """Each arc spans the angle between the horizontal and the leg (the side b - a and O_a O_b for alpha)."""
    theta_a, alpha = legs_alpha
    joints = platform(2, theta_a, alpha)
    fig = manipulator_figure(BASE, [0, 3, 4j], joints)
    ax, circle = fig.axes
    thetas = [math.degrees(cmath.phase(j - b)) for b, j in zip(BASE, joints)]
    for k, theta in enumerate(thetas):
        arc = one(ax, f"_theta:{k}")
        assert arc.center == pytest.approx((BASE[k].real, BASE[k].imag))
        assert arc.theta2 - arc.theta1 == pytest.approx(abs(theta), abs=1e-9)
        assert min(arc.theta1, arc.theta2) == pytest.approx(min(0.0, theta), abs=1e-9)
    arc = one(ax, "_alpha")
    assert arc.center == pytest.approx((joints[0].real, joints[0].imag))
    assert arc.theta2 - arc.theta1 == pytest.approx(abs(alpha), abs=1e-9)
    # the points of the unit circle: cis theta_a, cis theta_b, cis theta_c, cis alpha
    for k, angle in enumerate([*thetas, alpha]):
        centre = one(circle, f"_cis:{k}").center
        assert complex(*centre) == pytest.approx(cis(angle), abs=1e-12)
    assert {t.get_text() for t in ax.texts} >= {"$s_a$", "$s_b$", "$s_c$", r"$\theta_a$", r"$\alpha$"}


def test_machine_layouts():
    wide = manipulator_figure(BASE, [0, 3, 4j], EX1_A)
    tall = manipulator_figure(BASE, [0, 3, 4j], EX1_A, layout="tall")
    (w1, h1), (w2, h2) = wide.get_size_inches(), tall.get_size_inches()
    assert w2 < w1 and h2 > h1
    with pytest.raises(ValueError, match="layout"):
        manipulator_figure(BASE, [0, 3, 4j], EX1_A, layout="round")
    with pytest.raises(ValueError):
        manipulator_figure(BASE, [0, 3, 4j], [BASE[0], EX1_A[1], EX1_A[2]])


def test_map_figsize():
    fig = assembly_mode_map_figure(count_grid(), (2, 8), (2, 9), sa=2.0, figsize=(3.6, 3.0))
    assert tuple(fig.get_size_inches()) == pytest.approx((3.6, 3.0))
    for bad in [(0, 3), (3, -1), (math.nan, 2), (1, 2, 3)]:
        with pytest.raises(ValueError, match="figsize"):
            assembly_mode_map_figure(count_grid(), (2, 8), (2, 9), sa=2.0, figsize=bad)
