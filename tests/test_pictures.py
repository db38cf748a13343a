"""What a person sees in the pictures: a fixture beside its own end, segment labels
clear of the crossing labels, a large network about as wide as tall, and a storyboard
that says what its two grasp colours mean."""

from __future__ import annotations

import pytest

pytest.importorskip("matplotlib")

from knotasp import load, solve  # noqa: E402
from knotasp.rules.encoding import Encoding  # noqa: E402
from knotasp.drawing.layout import geometry  # noqa: E402
from knotasp.search.networks import network  # noqa: E402
from knotasp.drawing.picture import draw_network, draw_plan, draw_state  # noqa: E402


def test_a_fixture_sits_beside_its_own_end_not_on_the_other():
    """The square knot's two ends lie side by side: the fixture of E_l must not cover
    E_r."""
    import matplotlib.patches
    task = load("square")
    g = geometry(task.initial)
    fig = draw_state(g, fixed=task.fixed)
    ax = fig.axes[0]
    boxes = [p for p in ax.patches if isinstance(p, matplotlib.patches.Rectangle)]
    assert len(boxes) == 1
    box = boxes[0]
    x0, y0 = box.get_xy()
    x1, y1 = x0 + box.get_width(), y0 + box.get_height()
    e_l, e_r = g.points[0, :2], g.points[-1, :2]
    assert not (x0 <= e_r[0] <= x1 and y0 <= e_r[1] <= y1)
    # and it touches its own end
    assert min(abs(e_l[0] - x0), abs(e_l[0] - x1), abs(e_l[1] - y0), abs(e_l[1] - y1)) \
        <= 0.2 * box.get_width() or (x0 <= e_l[0] <= x1 and y0 <= e_l[1] <= y1)


@pytest.mark.parametrize("name", ["fig2", "triple-overhand", "overhand", "stevedore"])
def test_segment_labels_do_not_cover_crossing_labels(name):
    fig = draw_state(load(name).initial, segments=True)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    texts = [t for t in fig.axes[0].texts if t.get_text()]
    crossings = [t.get_window_extent(renderer) for t in texts if t.get_text()[:1] == "C"]
    segments = [t.get_window_extent(renderer) for t in texts if t.get_text().startswith("$L")]
    assert crossings and segments
    for s in segments:
        for c in crossings:
            assert not s.overlaps(c), (name, s, c)


def test_a_large_network_is_not_drawn_as_a_strip():
    """287 states, most of them of 3 crossings: the rows are folded into lines."""
    task = load("overhand")
    g = network(task.initial, Encoding(("raveling", "arranging", "crossing")),
                fixed=task.fixed, max_crossings=3)
    assert g.number_of_nodes() == 287
    fig = draw_network(g)
    w, h = fig.get_size_inches()
    assert w / h < 4, (w, h)


def test_a_storyboard_has_a_legend_for_its_grasp_colours():
    result = solve("fig2-via", "raveling", plans=1)
    fig = draw_plan(result.plans[0].states, result.plans[0].steps)
    labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert any("new grasp" in x for x in labels) and any("carried over" in x for x in labels)


def test_a_dense_network_picture_comes_with_a_warning(cli, tmp_path):
    r = cli("network", "overhand", "--ops", "all", "--max-crossings", "3", "-q",
            "--draw", tmp_path / "n.png")
    assert r.code == 0 and "warning: a network of 287 states" in r.err
    assert (tmp_path / "n.png").stat().st_size > 1000
    r = cli("network", "fig2", "--draw", tmp_path / "f.png")
    assert r.code == 0 and "warning" not in r.err


@pytest.mark.parametrize("name", ["fig2", "triple-overhand", "stevedore", "square"])
def test_every_label_lies_inside_the_picture(name):
    """A label placed beyond the axes' limits is cut off: none is."""
    fig = draw_state(load(name).initial, segments=True)
    ax = fig.axes[0]
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    outside = [t.get_text() for t in ax.texts
               if not (x0 <= t.xyann[0] <= x1 and y0 <= t.xyann[1] <= y1)]
    assert outside == [], outside
