"""knotasp draw: the drawing of a state is its diagram.  The test of it is the round
trip: the drawn rope, as 3-D points, read back by from-curve is the same state, in
the same numbering, orientation and layers."""

import json
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("numpy")
pytest.importorskip("matplotlib")

import knotasp  # noqa: E402
from conftest import ROOT  # noqa: E402
from knotasp.drawing.curve import state_from_curve  # noqa: E402
from knotasp.drawing.layout import geometry  # noqa: E402
from knotasp.resources import bundled_knots  # noqa: E402
from test_operations_properties import states  # noqa: E402

sys.path.insert(0, str(ROOT / "bench"))
from network_bench import random_state  # noqa: E402


def round_trip(s, layout="auto"):
    g = geometry(s, layout=layout)
    # through the JSON of `knotasp draw --format json`
    points = json.loads(json.dumps(g.to_json()))["points"]
    assert state_from_curve(points).passages == s.renumbered().passages
    return g


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(1, 12), st.integers(1, 10 ** 6))
def test_a_random_state_of_up_to_12_crossings_draws_as_itself(n, seed):
    round_trip(random_state(n, seed))


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(max_ops=3))
def test_small_states_with_loops_draw_as_themselves(s):
    round_trip(s)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(1, 9), st.integers(1, 10 ** 6))
def test_tutte_s_layout_still_draws_a_state_as_itself(n, seed):
    """The layout used without spherogram, or where the orthogonal one does not fit."""
    assert round_trip(random_state(n, seed), layout="tutte").method in ("tutte+", "tutte",
                                                                         "grid")


@pytest.mark.skipif(not __import__("knotasp.drawing.orthogonal").drawing.orthogonal.available(),
                    reason="spherogram is not installed")
def test_the_orthogonal_layout_crosses_at_right_angles_the_same_way_every_run():
    """With spherogram every crossing is at a right angle, up to 16 crossings, and a
    state is drawn alike in separate processes (spherogram's own choices follow the
    order of its objects, not their addresses)."""
    import subprocess
    for n in (4, 12, 16):
        for seed in (1, 2, 3):
            g = round_trip(random_state(n, seed))
            assert g.method == "orthogonal" and g.min_angle > 89.9, (n, seed)
    code = ("import sys; sys.path.insert(0, 'bench'); from network_bench import "
            "random_state; from knotasp.drawing.layout import geometry; "
            "print(geometry(random_state(12, 3)).points.round(9).tobytes().hex())")
    runs = {subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                           text=True, check=True).stdout for _ in range(2)}
    assert len(runs) == 1


@pytest.mark.parametrize("name", bundled_knots())
def test_every_bundled_state_draws_as_itself(cli, tmp_path, name):
    task = knotasp.load(name)
    for s in [task.initial, *task.via, task.goal]:
        round_trip(s)
    r = cli("draw", name, "--format", "json")
    assert r.code == 0
    f = tmp_path / "points.json"
    f.write_text(json.dumps(r.json()["points"]))
    back = cli("from-curve", f)
    assert back.out.strip() == task.initial.renumbered().notation()


def test_draw_writes_svg_png_and_pdf(cli, tmp_path):
    for ext, magic in (("svg", b"<?xml"), ("png", b"\x89PNG"), ("pdf", b"%PDF")):
        out = tmp_path / f"overhand.{ext}"
        r = cli("draw", "overhand", "-o", out, "--segments", "--grasp", "L_{3b,r}")
        assert r.code == 0 and out.read_bytes().startswith(magic)
    a, b = tmp_path / "a.svg", tmp_path / "b.svg"
    cli("draw", "fig2", "-o", a)
    cli("draw", "fig2", "-o", b)
    assert a.read_bytes() == b.read_bytes()  # no date, no random ids
    r = cli("draw", "overhand", "-o", tmp_path / "x.gif")
    assert r.code == 2 and ".svg, .png or .pdf" in r.err
    r = cli("draw", "overhand", "--grasp", "L_{9a,r}")
    assert r.code == 2 and "not a segment" in r.err
    r = cli("draw")
    assert r.code == 2


def test_a_state_shows_its_picture_in_a_notebook():
    s = knotasp.parse("E_l-C1+a-C1+b-E_r")
    assert s._repr_svg_().lstrip().startswith("<?xml")
    fig = knotasp.draw("E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r")
    assert fig.axes
    assert knotasp.geometry(s).points.shape[1] == 3


def test_plans_and_networks_draw(cli, tmp_path):
    sb = tmp_path / "plan.png"
    r = cli("solve", "overhand", "-q", "--draw", sb, "--rope", "drawn")
    assert r.code == 0 and sb.read_bytes().startswith(b"\x89PNG")
    doc = tmp_path / "plan.json"
    doc.write_text(cli("solve", "fig2-via", "--ops", "raveling", "--plans", "2",
                       "--format", "json").out)
    out = tmp_path / "plan2.svg"
    r = cli("draw-plan", "fig2-via", doc, "-o", out, "--plan", "2", "--rope", "drawn")
    assert r.code == 0 and out.read_bytes().startswith(b"<?xml")
    r = cli("draw-plan", "fig2-via", doc, "-o", out, "--plan", "3")
    assert r.code == 2 and "holds 2 plans" in r.err
    net = tmp_path / "net.pdf"
    r = cli("network", "fig2", "-q", "--draw", net)
    assert r.code == 0 and net.read_bytes().startswith(b"%PDF")
    big = tmp_path / "big.png"  # past 40 states: numbers, not pictures
    r = cli("network", "overhand", "--from", "goal", "--ops", "crossing", "--max-crossings",
            "3", "-q", "--draw", big)
    assert r.code == 0 and big.stat().st_size > 1000
    r = cli("solve", "overhand", "--draw", tmp_path / "x.txt")
    assert r.code == 2 and ".svg, .png or .pdf" in r.err


def test_a_storyboard_keeps_the_rope_in_place():
    """Each state of a plan is drawn as close as it can lie to the one before: the
    fixed end stays exactly where it was, the ends move less than when every state is
    laid out on its own, and every drawing still reads back as its state."""
    import numpy as np
    from knotasp.drawing.align import in_place
    from knotasp.drawing.curve import state_from_curve
    from knotasp.drawing.layout import geometry
    for name in ("overhand", "figure-eight", "fig2"):
        task = knotasp.load(name)
        best = knotasp.solve(task).plans[0]
        kept = in_place(best.states, task.fixed)
        alone = [geometry(s) for s in best.states]
        for g, s in zip(kept, best.states):
            assert state_from_curve(g.points).same_as(s)
        if "left" in task.fixed:
            assert all(np.allclose(g.points[0, :2], kept[0].points[0, :2]) for g in kept)

        def jumps(gs):
            size = np.ptp(gs[0].points[:, :2], axis=0).max()
            return sum(np.linalg.norm(a.points[k, :2] - b.points[k, :2]) / size
                       for a, b in zip(gs, gs[1:]) for k in (0, -1))
        assert jumps(kept) < jumps(alone), name


def test_plans_draw_themselves():
    best = knotasp.solve("overhand").plans[0]
    fig = knotasp.draw(best, fixed=("left",))
    assert len([a for a in fig.axes if a.has_data()]) == len(best.states)
    assert best._repr_svg_().lstrip().startswith("<?xml")


def test_without_the_draw_extra_draw_says_which_extra(cli, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    r = cli("draw", "overhand", "-o", "never.png")
    assert r.code == 2 and "pip install 'knotasp[draw]'" in r.err
    monkeypatch.setitem(sys.modules, "numpy", None)
    r = cli("from-curve", ROOT / "docs" / "examples" / "trefoil-open.csv")
    assert r.code == 2 and "pip install 'knotasp[draw]'" in r.err
