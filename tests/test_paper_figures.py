"""The committed figures are what the code draws, from the recomputed solutions."""
from pathlib import Path

import pytest

from rpr3 import PAPER_EXAMPLES, solve
from rpr3.errors import InputError
from rpr3.paper.figures import (
    PAPER_FIGURES,
    PAPER_S,
    example_solution,
    figure_postures,
    postures_in_paper_order,
    write_figures,
)
from rpr3.plot.style import save_svg

FIGURES = Path(__file__).resolve().parent.parent / "book" / "figures"


@pytest.mark.parametrize("name", sorted(PAPER_FIGURES))
def test_committed_figure_is_what_the_code_draws(name, tmp_path):
    committed = FIGURES / name
    if not committed.exists():
        pytest.fail(f"book/figures/{name} is missing: run the chapter that writes it "
                    f"(or rpr3.paper.figures.write_figures('book/figures', [{name!r}]))")
    (fresh,) = write_figures(tmp_path, [name])
    assert fresh.read_bytes() == committed.read_bytes(), (
        f"book/figures/{name} differs from what rpr3.paper.figures draws now; re-run its chapter")


def test_write_figures_writes_every_figure_by_default(tmp_path):
    paths = write_figures(tmp_path / "new")
    assert [p.name for p in paths] == list(PAPER_FIGURES)
    assert all(p.read_bytes().startswith(b"<?xml") for p in paths)


def test_write_figures_rejects_unknown_names(tmp_path):
    with pytest.raises(InputError, match="not a paper figure"):
        write_figures(tmp_path, ["fig9.svg"])


def test_figures_are_reproducible_within_a_process(tmp_path):
    fig = PAPER_FIGURES["fig3-example1-postures.svg"]
    a = save_svg(fig(), tmp_path / "a.svg").read_bytes()
    b = save_svg(fig(), tmp_path / "b.svg").read_bytes()
    assert a == b


@pytest.mark.parametrize("example, panels", [("example1", 2), ("example2", 4)])
def test_one_panel_per_real_posture(example, panels):
    fig = figure_postures(example)
    assert len(fig.axes) == panels == len(solve(PAPER_EXAMPLES[example]).postures)
    captions = [t.get_text() for ax in fig.axes for t in ax.texts if t.get_label() == "_caption"]
    assert len(captions) == panels
    assert captions[0].startswith("(a) ")


def test_fig1_is_the_inversion_chapters_call(tmp_path):
    from rpr3.plot.circle import power_of_a_point_figure

    a = save_svg(power_of_a_point_figure(0.5), tmp_path / "a.svg").read_bytes()
    b = save_svg(PAPER_FIGURES["fig1-power-of-a-point.svg"](), tmp_path / "b.svg").read_bytes()
    assert a == b


def test_fig2_plots_the_roots_of_both_eliminants():
    fig = PAPER_FIGURES["fig2-eliminant-roots.svg"]()
    lines = {ln.get_label(): ln for ln in fig.axes[0].lines if not ln.get_label().startswith("_")}
    assert sorted(lines) == ["Example 1", "Example 2"]
    for label, example in (("Example 1", "example1"), ("Example 2", "example2")):
        xs, ys = lines[label].get_xdata(), lines[label].get_ydata()
        roots = example_solution(example).roots
        assert sorted(zip(xs, ys)) == sorted((r.real, r.imag) for r in roots)


def test_paper_s_is_the_transcription(paper_values):
    for example, rows in PAPER_S.items():
        assert [[float(v) for v in row] for row in paper_values[example]["S"]] == [list(r) for r in rows]


@pytest.mark.parametrize("example", ["example1", "example2"])
def test_postures_follow_the_paper_order(example):
    ordered = postures_in_paper_order(example)
    assert sorted(p.angles for p in ordered) == sorted(p.angles for p in example_solution(example).postures)
    for posture, printed in zip(ordered, PAPER_S[example]):
        assert max(abs(a - b) for a, b in zip(posture.angles, printed)) < 0.02


def test_unknown_example():
    with pytest.raises(InputError, match="unknown example"):
        example_solution("example3")
