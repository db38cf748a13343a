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


@pytest.mark.parametrize("name", ["overhand", "fig2"])
def test_a_storyboards_labels_are_clear_of_the_rope_and_inside_their_panel(name):
    """In a storyboard's small panels the labels are large against the rope: they are
    made smaller where crossings lie close on the page, and wherever that leaves them
    above the least size, each crossing's and end's label lies off every strand (its
    box, the rope's half width around, holds no point of the rope); every one lies
    inside its panel (a label outside would not be drawn).  (Not every drawing has
    room: the square knot's first panels, drawn at the scale of the whole plan, have
    strands too close for a label between them.)"""
    from knotasp.drawing.picture import LABEL_LEAST
    import numpy as np
    result = solve(name, plans=1)
    p = result.plans[0]
    fig = draw_plan(p.states, p.steps, fixed=load(name).fixed)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    checked = clear = 0
    for ax, state in zip(fig.axes, p.states):
        rope = ax.lines[0]
        xy = ax.transData.transform(np.column_stack(rope.get_data()))
        # the rope's curve between its points, finely: a strand between two far points
        dense = np.concatenate([np.linspace(a, b, 8) for a, b in zip(xy, xy[1:])])
        half = rope.get_linewidth() * fig.dpi / 72 / 2
        frame = ax.get_window_extent(renderer)
        for t in ax.texts:
            text = t.get_text()
            if not (text[:1] == "C" and text[1:2].isdigit()) and text not in ("E_l", "E_r"):
                continue
            box = t.get_window_extent(renderer)
            assert frame.x0 <= box.x0 and box.x1 <= frame.x1 + 1 and \
                frame.y0 - 1 <= box.y0 and box.y1 <= frame.y1 + 1, (name, text)
            checked += 1
            if t.get_fontsize() <= LABEL_LEAST:
                continue   # no room for the labels: at the least size, as near as it goes
            inside = ((dense[:, 0] > box.x0 - half) & (dense[:, 0] < box.x1 + half)
                      & (dense[:, 1] > box.y0 - half) & (dense[:, 1] < box.y1 + half))
            assert not inside.any(), (name, state.notation(), text)
            clear += 1
    assert checked >= len(p.states) * 2 and clear >= len(p.states)
