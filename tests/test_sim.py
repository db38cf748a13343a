"""The physical rope (knotasp simulate, docs/simulation.md): plans executed on MuJoCo's
cable and every step read back from the rope's shape."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import knotasp

mujoco = pytest.importorskip("mujoco")

from knotasp.drawing.layout import geometry  # noqa: E402
from knotasp.sim.rope import Rope, RopeParameters  # noqa: E402
from knotasp.sim.run import simulate  # noqa: E402
from knotasp.sim.shape import Shape  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
LOOP = "E_l-C1+a-C1+b-E_r"


def _loop_plans(fixed=()):
    r = knotasp.plan(knotasp.parse(LOOP), knotasp.parse("E_l-E_r"), plans=5,
                     method="horizon", fixed=fixed)
    return {str(p.steps[0].grasps[0]): p for p in r.plans}


def test_the_mujoco_release_is_the_pinned_one():
    from knotasp.sim import MUJOCO_VERSION
    assert mujoco.__version__ == MUJOCO_VERSION


def test_a_rope_settles_as_drawn():
    """The rope built from a state's drawing reads back, once settled, as that state."""
    for s in (knotasp.parse(LOOP), knotasp.load("fig2").initial):
        rope = Rope(geometry(s).points, hands=1)
        rope.settle(2.0)
        assert Shape.of(rope.curve()).state.same_as(s)


@pytest.mark.slow
def test_a_hundred_random_drawn_states_settle_as_themselves():
    """Every drawn state of 3 to 8 crossings is the rope a plan starts from: 100 random
    ones (seeded), each built from its drawing and settled, read back as themselves
    (spherogram's orthogonal layout, which the sim extra brings)."""
    import sys
    pytest.importorskip("spherogram")
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
    from network_bench import random_state
    states = [random_state(n, seed) for n in range(3, 9)
              for seed in range(17 if n < 8 else 15)]
    assert len(states) == 100
    wrong = []
    for s in states:
        rope = Rope(geometry(s).points, hands=1)
        rope.settle(2.0)
        got = Shape.of(rope.curve()).state
        if got is None or not got.same_as(s):
            wrong.append((s.notation(), got.notation() if got is not None else None))
    assert wrong == []


def test_a_loop_pulled_open_reads_back_straight():
    """RO_I by Table 2's T_c+ of the segment after, the left end held by a fixture: the
    loop is pulled out, and the rope's shape reads back as the straight rope."""
    p = _loop_plans(("left",))["T_c+ of L_{1b,r}"]
    run = simulate(p.states, p.steps, ("left",))
    (step,) = run.steps
    assert step.ok and step.reached.notation() == "E_l-E_r"
    assert step.tension > 0 and step.hands[0].poses[-1][0] > 0


def test_turning_a_loop_against_its_helix_undoes_it_and_with_it_does_not():
    """The paper's R_p- of the loop (realizability 1) undoes a + loop on the physical
    rope; the same turn the other way (R_p+, realizability 0) does not."""
    p = _loop_plans()["R_p- of L_{1a,1b}"]
    assert simulate(p.states, p.steps).steps[0].ok
    g = p.steps[0].grasps[0]
    wrong = replace(p.steps[0], grasps=(replace(g, motion="R_p+"),))
    step = simulate(p.states, [wrong]).steps[0]
    assert not step.ok and step.reached is not None and step.reached.n >= 1


def _lift_under_strand(params: RopeParameters):
    """Lift the under strand of the overhand's first crossing by eight radii and read
    the rope while the hand still holds it; with the readings every 0.05 s on the
    way."""
    s = knotasp.load("overhand").initial
    rope = Rope(geometry(s).points, hands=1, params=params)
    rope.settle(2.0)
    shape = Shape.of(rope.curve())
    k = next(i for i, q in enumerate(shape.state.passages) if q.crossing == 1 and q.layer == "b")
    rope.grasp(0, rope.body_at(shape.passages[k]))
    start, quat = rope.hand_pose(0)
    n = int(1.0 / params.timestep)
    look = int(0.05 / params.timestep)
    readings = [shape]
    for i in range(1, n + 1):
        rope.set_hand(0, start + [0, 0, 8 * params.radius * i / n], quat)
        rope.step()
        if i % look == 0:
            readings.append(Shape.of(rope.curve()))
    rope.step(int(0.3 / params.timestep))
    readings.append(Shape.of(rope.curve()))
    return s, readings


def _through(readings):
    from knotasp.sim.shape import passed_through
    return [passed_through(a, b) for a, b in zip(readings, readings[1:])
            if passed_through(a, b) is not None]


def test_a_strand_cannot_be_pushed_through_another():
    """With self-contact (the default) the under strand carries the over strand up with
    it: the crossing state is unchanged, and no reading on the way shows a crossing
    change.  Without it, the same motion passes one strand through the other: the
    reading shows it, and a pass-through is caught between two readings at the crossing
    whose under strand the hand lifted (the soft rope lifted there may pass through
    another strand on the way too)."""
    s, readings = _lift_under_strand(RopeParameters())
    assert readings[-1].state.same_as(s) and not _through(readings)
    s, readings = _lift_under_strand(RopeParameters(self_contact=False))
    assert not readings[-1].state.same_as(s)
    caught = _through(readings)
    start = readings[0]
    k = next(i for i, q in enumerate(start.state.passages) if q.crossing == 1)
    assert any(min(abs(over - start.passages[k]), abs(under - start.passages[k])) < 0.02
               for over, under in caught)


def test_simulate_writes_waypoints_of_the_documented_schema(cli, tmp_path):
    jsonschema = pytest.importorskip("jsonschema")
    task = tmp_path / "loop.yaml"
    task.write_text(f"initial: {LOOP}\ngoal: E_l-E_r\n", encoding="utf-8")
    out = tmp_path / "run.json"
    r = cli("simulate", str(task), "-o", str(out), "-q")
    assert r.code == 0, r.err
    doc = json.loads(out.read_text(encoding="utf-8"))
    schema = json.loads((ROOT / "docs" / "waypoints.schema.json").read_text(encoding="utf-8"))
    jsonschema.validate(doc, schema)
    assert doc["reached"] and doc["steps"][-1]["reached"] == "E_l-E_r"
    assert "every step reached" in r.out
    # the same run again: deterministic
    r2 = cli("simulate", str(task), "--format", "json", "-q")

    def timeless(steps):  # the motion search's seconds are the machine's
        return [{**s, "search": {**s["search"], "seconds": None}} for s in steps]
    assert timeless(json.loads(r2.out)["steps"]) == timeless(doc["steps"])


def test_a_plan_of_another_file_is_bad_input(cli, tmp_path):
    task = tmp_path / "loop.yaml"
    task.write_text(f"initial: {LOOP}\ngoal: E_l-E_r\n", encoding="utf-8")
    plan = tmp_path / "plan.json"
    r = cli("solve", "fig2", "--format", "json")
    plan.write_text(r.out, encoding="utf-8")
    r = cli("simulate", str(task), str(plan), "-q")
    assert r.code == 2 and "not a plan of loop" in r.err and "Traceback" not in r.err
    plan.write_text(json.dumps({"operations": ["RO_I(C1)"], "states": [LOOP, "E_l-E_r"]}),
                    encoding="utf-8")
    r = cli("simulate", str(task), str(plan), "-q")
    assert r.code == 2 and '"region" and "grasps"' in r.err


def test_the_loop_of_a_run_is_chosen_and_reported(cli, tmp_path):
    """--loop model runs the plan open on the rope and closed on the model, and the run
    says which loop it was; it needs the motion search, whose refusals it plans from."""
    task = tmp_path / "loop.yaml"
    task.write_text(f"initial: {LOOP}\ngoal: E_l-E_r\n", encoding="utf-8")
    r = cli("simulate", str(task), "--loop", "model", "--format", "json", "-q")
    assert r.code == 0, r.err
    doc = json.loads(r.out)
    assert doc["loop"] == "model" and doc["goal_reached"] and doc["replans"] == 0
    assert not any(s["search"]["corners"] for s in doc["steps"])
    r = cli("simulate", str(task), "--loop", "model", "--corners", "--format", "json", "-q")
    assert r.code == 0, r.err
    assert all(s["search"]["corners"] for s in json.loads(r.out)["steps"])
    r = cli("simulate", str(task), "--motion", "rule", "--replans", "0", "--format", "json",
            "-q")
    assert json.loads(r.out)["loop"] == "open"
    r = cli("simulate", str(task), "--loop", "model", "--motion", "rule")
    assert r.code == 2 and "--loop model" in r.err and "needs --motion search" in r.err
    assert "Traceback" not in r.err


def test_a_movie_and_a_storyboard_of_a_run(cli, tmp_path):
    """--movie writes a GIF of the run, frame by frame, and nothing beside it; the
    storyboard draws the settled rope at the start and after each step."""
    from PIL import Image
    task = tmp_path / "loop.yaml"
    task.write_text(f"initial: {LOOP}\ngoal: E_l-E_r\n", encoding="utf-8")
    out = tmp_path / "run.gif"
    r = cli("simulate", str(task), "--movie", str(out), "-q")
    assert r.code == 0, r.err
    with Image.open(out) as im:
        assert im.format == "GIF" and im.n_frames > 5
    assert sorted(p.name for p in tmp_path.iterdir()) == ["loop.yaml", "run.gif"]
    r = cli("simulate", str(task), "--movie", str(tmp_path / "run.avi"), "-q")
    assert r.code == 2 and "expected a .gif or .mp4 file" in r.err
    from knotasp.sim.movie import storyboard
    p = _loop_plans()["R_p- of L_{1a,1b}"]
    fig = storyboard(simulate(p.states, p.steps))
    assert len([a for a in fig.axes if a.lines]) == 2


def _table_2_plan(i: int):
    """Plan i of the paper's Table 2 (the overhand raveled, left end fixed, three
    manipulators), found among the plans knotasp ranks by their grasps."""
    rows = (("T_c- of L_{3b,r}", "T_c- of L_{2a,r}", "T_c+ of L_{1b,r}"),
            ("T_c- of L_{2a,3b}", "T_c- of L_{2a,r}", "T_c+ of L_{1b,r}"),
            ("T_c- of L_{3b,r}", "T_c- of L_{1b,2a}", "T_c+ of L_{1b,r}"))
    ranked = knotasp.solve("overhand", plans=12, manipulators=3).plans
    return next(p for p in ranked
                if tuple(" + ".join(map(str, s.grasps)) for s in p.steps) == rows[i - 1])


@pytest.mark.slow
def test_the_case_study_on_the_physical_rope():
    """The paper's case study (section 6): plans 1, 2 and 3 of Table 2, with the rope
    as drawn, each followed to the straight rope with every step reached
    (docs/simulation.md, "Coverage")."""
    fixed = knotasp.load("overhand").fixed
    for i in (1, 2, 3):
        p = _table_2_plan(i)
        run = simulate(p.states, p.steps, fixed)
        assert run.reached and len(run.steps) == 3, (i, [s.reason for s in run.steps])
        assert run.steps[-1].reached.notation() == "E_l-E_r"


@pytest.mark.slow
def test_the_fig2_state_is_raveled_on_the_physical_rope():
    """The two best plans for the Fig. 2 state (RO_II, RO_II, RO_I), equally good ones
    ordered by the table measured on the rope as simulate orders them, are followed to
    the straight rope as drawn, each step's motion found by the motion search (without
    its time limit, so that how busy the machine is changes nothing)."""
    from knotasp.check.ties import order_ties
    from knotasp.search.replan import RANKED
    from knotasp.sim.search import MotionSearch
    t = knotasp.load("fig2")
    ranked = order_ties(knotasp.solve(t, plans=RANKED).plans, "measured", t.fixed,
                        t.grasped, t.manipulators)
    for p in ranked[:2]:
        run = simulate(p.states, p.steps,
                       search=MotionSearch(free_hands=1, seconds=float("inf")))
        assert run.reached and len(run.steps) == 3, (p.operations, run.failures)
        assert all(s.search.found for s in run.steps)


@pytest.mark.slow
def test_the_first_crossing_of_the_overhand_is_laid_on_the_physical_rope():
    """Tying the overhand from the straight rope (the left end fixed): its first step,
    CO_IV, lays the tail across the rope, and the loop reads back with the planned
    crossing.  (Its second step pulls that loop out: docs/simulation.md, "Coverage".)"""
    t = knotasp.load("tie-overhand")
    # the first step is CO_I(C1) or CO_IV(C1), the same edit, in plans that tie on
    # every criterion; the ranking puts CO_I first, #minimize's solver orders them as
    # it finds them, CO_IV among its first two: this is CO_IV's motion rule
    p = next(q for q in knotasp.solve(t, plans=2, ranking="minimize").plans
             if q.steps[0].type == "IV")
    run = simulate(p.states[:2], p.steps[:1], t.fixed)
    assert run.steps[0].ok and run.steps[0].reached.same_as(p.states[1])
    assert Shape.of(run.initial_curve).length > 0.5   # as long as the knot it ties


def test_co_i_lays_a_loop_by_swinging_the_free_end():
    """CO_I of the straight rope by R_p+ (the tie-overhand's plan 1, its first step)
    has its own rule: the free end swung across the rope behind it lays the loop, and
    the rope reads back as the planned state; the end is taken near its tip."""
    t = knotasp.load("tie-overhand")
    p = next(q for q in knotasp.solve(t, plans=2).plans if q.steps[0].type == "I")
    assert str(p.steps[0].grasps[0]).startswith("R_p+")
    run = simulate(p.states[:2], p.steps[:1], t.fixed)
    assert run.steps[0].ok, run.steps[0].reason
    hand = run.steps[0].hands[0]
    assert Shape.of(run.initial_curve).length - hand.s < 0.06
    assert max(x[2] for _, x, _ in hand.poses) > 0.05   # carried over, not dragged


@pytest.mark.slow
@pytest.mark.parametrize("direction", ["+", "-"])
def test_the_fig10_loop(direction):
    """The paper's Fig. 10: a clamped rope, its ends brought nearer and one end twisted,
    makes a loop of one crossing whose type is the twist's direction.  The twist needed
    is past Greenhill's critical twist of a straight clamped rod."""
    from knotasp.sim.twist import twisted_loop
    r = twisted_loop(direction)
    assert r.state is not None and r.state.n == 1
    assert {p.sign for p in r.state.passages} == {direction}
    assert r.twist > r.greenhill


@pytest.mark.slow
def test_greenhill_s_clamped_rod_buckles_near_his_critical_twist():
    """Greenhill's own case: a straight rope clamped at both ends, no slack, no
    gravity, twisted slowly.  Its centre line leaves the axis within 15 % of
    2.86 pi EI / GJ, and not at a smaller twist: below it the rod stays straight."""
    from knotasp.sim.twist import greenhill_onset
    b = greenhill_onset()
    assert b.twist is not None
    assert abs(b.twist / b.greenhill - 1) <= 0.15, b.twist / b.greenhill
    below = [off for phi, off in b.trace if phi < 0.8 * b.greenhill]
    assert max(below) <= 1.5 * b.trace[0][1]  # straight, as it started, up to then


def test_a_step_that_changes_the_knot_type_is_a_simulation_fault():
    """A type I-III step cannot change the knot type of the rope's closure; a rope that
    reads as another knot after one is a simulation fault: a strand passed through
    another or an end slipped through a loop.  After a type IV step it is not."""
    from knotasp.manipulation.plans import Step
    from knotasp.sim.run import knot_type_fault
    loop, trefoil = knotasp.parse(LOOP), knotasp.load("overhand").initial
    why = knot_type_fault(loop, trefoil, Step("RO_II(C1,C2)", "II", "raveling"))
    assert why.startswith("simulation fault") and "another knot" in why
    assert "passed through" in why
    assert knot_type_fault(loop, trefoil, Step("RO_IV(C1)", "IV", "raveling")) is None
    assert knot_type_fault(loop, knotasp.parse("E_l-E_r"),
                           Step("RO_I(C1)", "I", "raveling")) is None


def test_simulate_without_the_sim_extra_says_how_to_install_it(cli, monkeypatch):
    import knotasp.sim
    monkeypatch.setattr(knotasp.sim, "available", lambda: False)
    r = cli("simulate", "kink")
    assert r.code == 2 and "pip install 'knotasp[sim]'" in r.err and "Traceback" not in r.err


def test_a_storyboard_of_the_simulated_rope_from_the_command_line(cli, tmp_path):
    """draw-plan draws the simulated rope with the sim extra (--rope simulated); where the
    rope stops short of the plan, the states it did not reach follow, drawn."""
    two = "E_l-C1+a-C1+b-C2+a-C2+b-E_r"
    task = tmp_path / "two.yaml"
    task.write_text(f"initial: {two}\ngoal: E_l-E_r\n", encoding="utf-8")
    r = cli("solve", str(task), "--method", "horizon", "--plans", "8", "--format", "json")
    doc = json.loads(r.out)
    plan = next(p for p in doc["plans"]
                if p["steps"][0]["grasps"][0]["motion"] == "T_c-")
    plan["steps"][0]["grasps"][0]["motion"] = "T_p-"  # a sideways move, not a pull
    doc["plans"] = [plan]
    (tmp_path / "plan.json").write_text(json.dumps(doc), encoding="utf-8")
    from knotasp.sim.movie import storyboard
    from knotasp.manipulation.plans import Step
    from knotasp.model.notation import parse
    states = [parse(x) for x in plan["states"]]
    run = simulate(states, [Step.from_json(st) for st in plan["steps"]])
    fig = storyboard(run, planned=states)
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert len(run.steps) == 1 and not run.steps[0].ok
    assert len(titles) == len(states) == 3
    assert "NOT reached" in titles[1] and "as planned: not simulated" in titles[2]
    out = tmp_path / "sb.png"
    r = cli("draw-plan", str(task), str(tmp_path / "plan.json"), "-o", str(out), "-q",
            "--rope", "simulated")
    assert r.code == 0 and out.read_bytes().startswith(b"\x89PNG"), r.err


# -- the motion search, the executed rope, the closed loop (docs/simulation.md) --------

def test_the_rope_of_a_seed_differs_from_the_model_within_the_variation():
    """Seed 0 runs the model itself; any other seed runs a rope whose friction,
    stiffness and damping are each drawn within 25 % of the model's, the same for the
    same seed, and unknown to the motion search (which draws its variants from its own
    generator)."""
    from knotasp.sim.rope import VARIATION
    from knotasp.sim.run import executed_parameters
    from knotasp.sim.search import variants
    import numpy as np
    model = RopeParameters()
    assert executed_parameters(model, 0) == model
    keys = ("friction", "self_friction", "bend", "twist", "damping")
    ropes = [executed_parameters(model, seed) for seed in range(1, 21)]
    for rope in ropes:
        ratios = [getattr(rope, k) / getattr(model, k) for k in keys]
        assert all(abs(r - 1) <= VARIATION for r in ratios) and any(r != 1 for r in ratios)
        assert replace(rope, **{k: getattr(model, k) for k in keys}) == model
    assert executed_parameters(model, 7) == ropes[6]
    searched = variants(model, 3, np.random.default_rng([0, 1]))
    assert searched[0] == model and not set(searched[1:]) & set(ropes)


def _loop_context(segment: str, motion: str):
    """What a rule sees for RO_I of the loop LOOP, laid as drawn, by ``motion`` of
    ``segment``."""
    from knotasp.manipulation.plans import Grasp, Step
    from knotasp.sim.motion import Context
    s = knotasp.parse(LOOP)
    shape = Shape.of(Rope(geometry(s).points, hands=1).curve())
    step = Step("RO_I(C1)", "I", "raveling", region=(("before", "L_{l,1a}"),
                ("loop", "L_{1a,1b}"), ("after", "L_{1b,r}")),
                grasps=(Grasp(segment, motion, 1.0),))
    return Context(shape, s, knotasp.parse("E_l-E_r"), step, 0.003)


def test_a_tuning_changes_the_rule_s_trajectory_as_documented():
    """Tuning() is the rule itself; ``reach`` scales the hand's way in the table's plane,
    ``lift`` its height, ``angle`` turns it, and the hand keeps its speed."""
    from knotasp.sim.motion import Tuning, path
    ctx = _loop_context("L_{1b,r}", "T_c+")
    q = np.array([1.0, 0, 0, 0])
    rule = path(ctx, "L_{1b,r}", "T_c+", q)
    same = path(ctx, "L_{1b,r}", "T_c+", q, Tuning())
    assert [(t, list(p)) for t, p, _ in rule.poses] == [(t, list(p)) for t, p, _ in same.poses]
    far = path(ctx, "L_{1b,r}", "T_c+", q, Tuning(reach=2.0, lift=0.5, angle=np.pi / 2))
    d_rule, d_far = rule.poses[-1][1] - rule.point, far.poses[-1][1] - far.point
    turned = np.array([-d_rule[1], d_rule[0]])   # a quarter turn anticlockwise
    assert np.allclose(d_far[:2], 2.0 * turned) and np.isclose(d_far[2], 0.5 * d_rule[2])
    speed = [np.linalg.norm(b[1] - a[1]) / (b[0] - a[0])
             for a, b in zip(far.poses, far.poses[1:]) if b[0] > a[0]]
    assert max(speed) <= 0.15 + 1e-9


def _rotation(q, q0):
    """The rotation from ``q0`` to ``q`` (unit quaternions) as (angle, axis), the
    angle in [0, pi]."""
    from knotasp.sim.motion import qmul
    rel = qmul(q, q0 * np.array([1, -1, -1, -1]))
    rel = rel if rel[0] >= 0 else -rel
    n = np.linalg.norm(rel[1:])
    return 2 * np.arctan2(n, rel[0]), rel[1:] / (n or 1.0)


def test_a_twist_turns_the_hand_about_the_rope_s_axis():
    """``R_c``'s full turn of torsion is about the rope's tangent at the grasp, all the
    way round: each quarter of it is a quarter turn about that axis, and it ends as it
    began.  (The axis had been read back from the end pose, where a full turn leaves
    none, and so was made of rounding errors.)"""
    from knotasp.sim.motion import axis_angle, path
    ctx = _loop_context("L_{1b,r}", "R_c+")
    q0 = axis_angle([0.2, 0.5, 0.7], 0.9)   # any grip
    hp = path(ctx, "L_{1b,r}", "R_c+", q0)
    t = ctx.shape.tangent(hp.s)
    turn = [q for _, _, q in hp.poses[2:]]   # after the lift: 16 pieces
    assert len(turn) == 16
    for k in (4, 8, 12):
        angle, axis = _rotation(turn[k - 1], q0)
        assert np.isclose(angle, min(k, 16 - k) * np.pi / 8)
        assert np.isclose(abs(np.dot(axis, t)), 1.0)
    assert np.isclose(_rotation(turn[-1], q0)[0], 0.0, atol=1e-6)
    assert all(np.all(np.isfinite(q)) for _, _, q in hp.poses)


def test_an_in_place_turn_is_tuned_by_its_angle_and_its_axis():
    """``R_p`` has no way in the table's plane: its tuning's ``reach`` scales the turn
    (the rule's half turn) and its ``angle`` turns the axis about the vertical."""
    from knotasp.sim.motion import Tuning, path
    ctx = _loop_context("L_{1a,1b}", "R_p+")
    q0 = np.array([1.0, 0, 0, 0])

    def turned(tuning):   # the pose at the turn's end, before the hand goes down
        hp = path(ctx, "L_{1a,1b}", "R_p+", q0, tuning)
        return _rotation(hp.poses[-2][2], q0)

    angle, axis = turned(Tuning())
    assert np.isclose(angle, np.pi) and np.isclose(axis[2], 0.0)
    assert np.isclose(turned(Tuning(reach=0.5))[0], np.pi / 2)
    assert np.isclose(turned(Tuning(reach=2.0))[0], 0.0, atol=1e-6)   # all the way round
    a, b = turned(Tuning(reach=0.5))[1], turned(Tuning(reach=0.5, angle=np.pi / 2))[1]
    assert np.allclose(b, [-a[1], a[0], 0.0]) or np.allclose(b, [a[1], -a[0], 0.0])


def test_a_helper_lifts_the_strand_that_ro_iv_s_tail_is_drawn_out_from_under():
    """RO_IV's tail that passes under a strand at its crossing may have a second hand
    lift that strand at the crossing while the tail is drawn out, and lower it after;
    a tail that passes over has no such helper."""
    from knotasp.sim.motion import LIFT_STRAND, Context, Tuning, has_helper, path
    t = knotasp.load("overhand")
    p = knotasp.solve(t).plans[0]
    q = np.array([1.0, 0, 0, 0])
    seen = set()
    for k, step in enumerate(p.steps[:2]):
        s = p.states[k]
        shape = Shape.of(Rope(geometry(s).points, hands=1).curve())
        ctx = Context(shape, s, p.states[k + 1], step, 0.003, t.fixed)
        tail = dict(step.region)["tail"]
        under = ctx.ends(tail)[0].layer == "b"
        seen.add(under)
        assert has_helper(ctx) == under
        hp = path(ctx, tail, step.grasps[0].motion, q, Tuning(helper=True))
        if not under:
            assert hp.helper is None
            continue
        h = hp.helper
        crossing = ctx.ends(tail)[0].crossing
        over = [j for j, x in enumerate(s.passages) if x.crossing == crossing and x.layer == "a"]
        assert np.isclose(h.s, shape.passages[over[0]])     # the strand above the tail
        heights = [x[2] - h.point[2] for _, x, _ in h.poses]
        assert np.isclose(max(heights), LIFT_STRAND) and np.isclose(heights[-1], 0.0)
        assert h.duration == pytest.approx(hp.duration)
    assert seen == {True, False}


@pytest.mark.slow
def test_the_motion_search_finds_a_motion_where_the_rule_fails():
    """A random state's first step (RO_II by T_p+ of a side, in #minimize's best plan)
    is not reached by its rule on the model; the motion search finds a tuning that reaches it on every model
    variant, and the step run with it on a copy of the model is reached."""
    from knotasp.rules.encoding import Encoding
    from knotasp.sim.motion import Tuning
    from knotasp.sim.run import SETTLE, do_step, initial_points
    from knotasp.sim.search import MotionSearch, find
    s = knotasp.parse("E_l-C1-a-C2+a-C3+b-C3+a-C2+b-C1-b-C4-b-C5+b-C4-a-C5+a-E_r")
    # the best plan as #minimize ranks it (the dynamic program's, equally good,
    # starts with a step its rule reaches)
    p = knotasp.plan(s, knotasp.parse("E_l-E_r"), encoding=Encoding(("raveling",)),
                     rank_time=10, ranking="minimize").plans[0]
    before, after, step = p.states[0], p.states[1], p.steps[0]
    rope = Rope(initial_points(p.states), hands=4)
    rope.settle(SETTLE)
    snap, shape = rope.snapshot(), Shape.of(rope.curve())
    model = RopeParameters()
    by_rule = do_step(Rope.restore(snap, 4, model), shape, before, after, step, 1, None)
    assert not by_rule.ok
    found = find(snap, 4, model, before, after, step, 1,
                 MotionSearch(free_hands=1, seconds=float("inf")))   # not the machine's
    assert found.found and found.score == found.variants == 3
    assert found.tuning != Tuning() and found.log[0][1] == 0   # the rule was tried first
    again = do_step(Rope.restore(snap, 4, model), shape, before, after, step, 1, None,
                    found.tuning)
    assert again.ok and again.reached.same_as(after)


@pytest.mark.slow
def test_the_closed_loop_replans_past_a_step_that_failed(cli, tmp_path):
    """Open loop, a step the rope does not execute ends the run.  Closed loop, knotasp
    plans again from the state the rope reached, and the new plan does not start with
    the step that already failed from there; the run reports the replans and every
    failure with its reason."""
    task = tmp_path / "five.yaml"
    task.write_text("initial: E_l-C1-a-C2+a-C3+b-C3+a-C2+b-C1-b-C4-b-C5+b-C4-a-C5+a-E_r\n"
                    "goal: E_l-E_r\n", encoding="utf-8")
    # the plan run is #minimize's best, whose first step its rule does not reach (the
    # dynamic program's, equally good, starts with one it reaches); replans are the
    # default ranking's
    r = cli("solve", str(task), "--ranking", "minimize", "--format", "json", "-q")
    assert r.code == 0, r.err
    planned = tmp_path / "plan.json"
    planned.write_text(r.out, encoding="utf-8")
    r = cli("simulate", str(task), str(planned), "--motion", "rule", "--replans", "0",
            "--format", "json", "-q")
    open_loop = json.loads(r.out)
    assert r.code == 1 and not open_loop["steps"][0]["ok"] and len(open_loop["steps"]) == 1
    r = cli("simulate", str(task), str(planned), "--motion", "rule", "--replans", "2",
            "--format", "json", "-q")
    doc = json.loads(r.out)
    assert doc["replans"] >= 1 and doc["failures"][0]["step"] == 1
    assert doc["failures"][0]["reason"].startswith("the rope reached")
    first, second = doc["steps"][0], doc["steps"][1]

    def how(step):
        return step["operation"], [(h["segment"], h["motion"]) for h in step["hands"]]
    # the rule carried nothing across: the rope is where it was, and the new plan
    # takes another step from there
    assert knotasp.parse(first["reached"]).same_as(knotasp.parse(open_loop["initial"]))
    assert how(second) != how(first)
    assert doc["steps_run"] == len(doc["steps"])
    assert r.code == (0 if doc["goal_reached"] else 1)


@pytest.mark.slow
def test_a_hand_lifting_the_strand_lets_the_tail_pass_under_it():
    """The tie-overhand's second step, CO_IV: its tail must pass under the loop the first
    step laid.  With a hand anchoring the rope before the loop and the reach shortened,
    the tail alone drags the loop along and no crossing is made; with a second free
    hand lifting the loop's middle while the tail goes under, the step is reached."""
    from knotasp.sim.motion import Context, Tuning
    from knotasp.sim.run import initial_rope
    from knotasp.sim.search import anchors
    from knotasp.sim.step import do_step
    t = knotasp.load("tie-overhand")
    p = knotasp.solve(t).plans[0]
    assert [s.operation.split("(")[0] for s in p.steps] == ["CO_I", "CO_IV", "CO_IV"]
    rope, shape = initial_rope(p.states, t.fixed, 4, RopeParameters())
    first = do_step(rope, shape, p.states[0], p.states[1], p.steps[0], 1, None)
    assert first.ok
    snap = rope.snapshot()
    ctx = Context(first.shape, p.states[1], p.states[2], p.steps[1], rope.params.radius,
                  t.fixed)
    anchor = anchors(ctx)[0]
    got = {}
    for helper in (False, True):
        r = Rope.restore(snap, 4, rope.params)
        rec = do_step(r, first.shape, p.states[1], p.states[2], p.steps[1], 2, None,
                      Tuning(anchor=anchor, helper=helper, reach=0.6))
        got[helper] = rec
    assert not got[False].ok and got[True].ok, (got[False].reason, got[True].reason)
    lifted = [h for h in got[True].hands if h.anchor and h.segment == "L_{1a,1b}"]
    assert lifted and max(x[2] for _, x, _ in lifted[0].poses) > 0.05


def test_a_fold_lays_a_loop_and_the_tail_across_it_with_a_hand_pinning_the_crossing():
    """Tying the figure-eight from the straight rope starts with CO_II, the rope folded
    over itself.  Its rule lays a loop by the free end, as CO_I's does, and then, from
    the rope's reading, the tail across the loop beside the loop's crossing.  A second
    hand pins that crossing meanwhile: the fold is reached with it, and without it the
    tail drags its crossing off the rope's bend and the fold is not reached."""
    from knotasp.model.knot_names import openings
    from knotasp.sim.motion import Tuning
    from knotasp.sim.run import initial_rope
    from knotasp.sim.step import do_step
    r = knotasp.plan(knotasp.parse("E_l-E_r"), tuple(openings("4_1")), fixed=("left",),
                     manipulators=3, plans=4)
    p = next(q for q in r.plans if q.steps[0].operation.startswith("CO_II"))
    got = {}
    for pin in (False, True):
        rope, shape = initial_rope(p.states[:2], ("left",), 2, RopeParameters())
        got[pin] = do_step(rope, shape, p.states[0], p.states[1], p.steps[0], 1, None,
                           Tuning(helper=pin))
    assert got[True].ok and not got[False].ok, (got[True].reason, got[False].reason)
    hand, pin = got[True].hands
    assert Shape.of(got[True].curve).length - hand.s < 0.06   # the end led, near its tip
    # the pin joins once the loop is laid, at the tail's passage of its crossing, and
    # stays where it took the rope
    assert pin.anchor and pin.poses[0][0] > 1.0
    assert np.allclose(pin.poses[0][1], pin.poses[-1][1])


def test_an_unstable_simulation_is_a_fault_not_a_reset_rope():
    """A hand yanked a few metres in one long time step makes MuJoCo's accelerations
    not finite; MuJoCo then resets the rope to its model's state and goes on, its
    positions finite again.  The rope reports it as a simulation fault instead."""
    import numpy as np

    from knotasp.sim.rope import SimulationFault
    points = np.array([[x, 0.0, 0.0] for x in np.linspace(0.0, 0.4, 21)])
    rope = Rope(points, hands=1, params=replace(RopeParameters(), timestep=0.05))
    rope.grasp(0, 5)
    rope.set_hand(0, np.array([5.0, 5.0, 5.0]), rope.data.xquat[rope.bodies[5]].copy())
    with pytest.raises(SimulationFault, match="became unstable"):
        for _ in range(200):
            rope.step()
    assert np.isfinite(rope.data.qpos).all()   # what a check of finite values alone sees


class _Readings:
    """An executor that gives, for each candidate's job, the reading it is told (and
    the pull, 1 N unless told): the motion search's choice among readings, apart from
    the physics that makes them."""

    jobs = 1

    def __init__(self, read):
        self.read, self.asked = read, []

    def each(self, fn, jobs):
        for job in jobs:
            self.asked.append(job[2])   # the variant's parameters
            got = self.read(job[7])
            yield got if len(got) == 3 else (*got, 1.0)


def _two_kinks_first_step():
    from knotasp.rules.encoding import Encoding
    from knotasp.sim.run import initial_points
    start = knotasp.parse("E_l-C1+a-C1+b-C2-a-C2-b-E_r")
    p = knotasp.plan(start, knotasp.parse("E_l-E_r"), encoding=Encoding(("raveling",))
                     ).plans[0]
    return p, Shape.of(initial_points(p.states))


def test_a_copy_of_the_rope_steps_bit_for_bit_as_the_rope():
    """A snapshot holds MuJoCo's whole integration state (the constraint solver's warm
    start among it): a copy restored on the rope's own parameters, grasped and moved
    as the rope is, ends exactly where the rope does.  (Positions and velocities
    alone leave the copy some 1e-16 m away, and a motion search on the model would
    then not be the run.)"""
    import numpy as np
    points = np.array([[x, 0.1 * np.sin(6 * x), 0.0] for x in np.linspace(0, 0.5, 30)])
    rope = Rope(points, hands=2)
    rope.settle(0.3)
    snap = rope.snapshot()
    copy = Rope.restore(snap, 2, RopeParameters())
    for r in (rope, copy):
        r.grasp(0, r.body_at(0.2))
        start = r.hand_pose(0)[0]
        for n in range(300):
            r.set_hand(0, start + np.array([0.0, 0.0, 2e-4 * n]))
            r.step()
        r.release(0)
        r.settle(0.5)
    assert np.array_equal(rope.curve(), copy.curve())
    with pytest.raises(ValueError, match="hands"):
        Rope.restore(snap, 3, RopeParameters())


def test_the_motion_search_refuses_a_motion_that_pulls_too_hard():
    """The rule reaches the planned state but its hands pull harder than
    ``max_pull`` times the force that drags the rope across the table (a knot pulled
    through itself); the next candidate, which reaches it gently, is kept."""
    from knotasp.sim.motion import Tuning
    from knotasp.sim.search import MotionSearch, find
    p, shape = _two_kinks_first_step()
    after = p.states[1].notation()
    limit = MotionSearch().max_pull * RopeParameters().drag(shape.length)
    ex = _Readings(lambda t: (True, after, 2 * limit if t == Tuning() else limit / 2))
    how = MotionSearch(executor=ex, seconds=float("inf"))
    got = find(SimpleNamespace(fixed=()), 2, RopeParameters(), p.states[0], p.states[1],
               p.steps[0], 1, how, shape)
    assert got.found and got.tuning != Tuning() and got.tried == 2
    assert got.log[0][1] == 1 and got.log[0][3] == 2 * limit   # reached, but refused


def test_a_loop_closed_on_the_model_replans_where_a_variant_fails_and_never_reads():
    """``read=False``: the model's search finds the step's motion on two of its three
    variants; the step is not run, and the plan is made again from the plan's own
    state (the replanner finds none, with the step avoided and then, as
    :func:`~knotasp.sim.run.replan_past` does, without).  Given a search that finds the
    motion on every variant, a step the rope run does not reach stops the run: its
    reading is not planned from."""
    from knotasp.sim.search import MotionSearch
    p, _ = _two_kinks_first_step()
    asked = []

    def replan(now, avoid):
        asked.append((now, avoid))
        return None
    calls = iter([True, True, False])   # the model, then its two variants
    ex = _Readings(lambda t: (next(calls, False), p.states[1].notation()))
    run = simulate(p.states, p.steps, (), search=MotionSearch(executor=ex, candidates=1),
                   replan=replan, budget=6, read=False)
    assert [s.refused for s in run.steps] == [True] and run.replans == 1
    assert run.loop == "model"
    assert "every variant" in run.steps[0].reason
    assert [now for now, _ in asked] == [p.states[0]] * 2 and asked[0][0] is p.states[0]
    assert [set(avoid) for _, avoid in asked] == [
        {(p.states[0].notation(), p.steps[0].signature)}, set()]
    assert run.stopped == f"no plan from {p.states[0].notation()} to the goal"
    # the next state planned is two steps on, which the rule's one step cannot reach
    states = [p.states[0], p.states[2], *p.states[2:]]
    ex = _Readings(lambda t: (True, states[1].notation()))
    asked.clear()
    run = simulate(states, p.steps[1:], (), search=MotionSearch(executor=ex, candidates=1),
                   replan=replan, budget=6, read=False)
    assert len(run.steps) == 1 and not run.steps[0].ok and not run.steps[0].refused
    assert asked == [] and run.replans == 0 and not run.goal_reached


def test_the_search_confirms_a_found_motion_on_further_variants():
    """With ``confirm=2``, the rule succeeds on the three variants and fails on one of
    the two further ones; the search goes on, and keeps the next candidate, which
    succeeds on all five.  Without ``confirm``, the rule is kept, as before."""
    from knotasp.sim.motion import Tuning
    from knotasp.sim.search import MotionSearch, find, variants
    p, shape = _two_kinks_first_step()
    after = p.states[1].notation()

    class Varied(_Readings):   # the reading of a candidate on a variant's parameters
        def each(self, fn, jobs):
            for job in jobs:
                self.asked.append((job[7], job[2]))
                yield self.read(job[7], job[2]), after, 1.0
    # the further variants of step 1, as the search draws them (its seed 0)
    second = variants(RopeParameters(), 3, np.random.default_rng([0, 1, 1]))[2]

    def read(t, params):   # the rule fails the second further variant
        return not (t == Tuning() and params == second)
    how = MotionSearch(executor=Varied(read), seconds=float("inf"), confirm=2)
    got = find(SimpleNamespace(fixed=()), 2, RopeParameters(), p.states[0], p.states[1],
               p.steps[0], 1, how, shape)
    assert got.found and got.tuning != Tuning() and got.confirmed == 2
    assert got.to_json()["confirmed"] == 2 and got.tried == 2
    assert [t for t, _ in how.executor.asked].count(Tuning()) == 5
    plain = MotionSearch(executor=Varied(read), seconds=float("inf"))
    got = find(SimpleNamespace(fixed=()), 2, RopeParameters(), p.states[0], p.states[1],
               p.steps[0], 1, plain, shape)
    assert got.found and got.tuning == Tuning() and got.confirmed is None
    assert len(plain.executor.asked) == 3


def test_the_search_s_corners_are_the_ends_of_the_executed_rope_s_box():
    """``corners=True``: the variants after the model are the springiest rope (least
    friction and damping, stiffest) and the stickiest, at the ends of the box the
    executed ropes are drawn from, and every executed rope lies between them; what the
    generator draws after them is the same as without corners.  The search simulates
    its candidates on them."""
    from knotasp.sim.rope import VARIATION
    from knotasp.sim.run import executed_parameters
    from knotasp.sim.search import MotionSearch, find, variants
    model = RopeParameters()
    springy, sticky = model.corners()
    assert springy.friction == pytest.approx(model.friction * (1 - VARIATION))
    assert springy.bend == pytest.approx(model.bend * (1 + VARIATION))
    assert sticky.twist == pytest.approx(model.twist * (1 - VARIATION))
    assert sticky.damping == pytest.approx(model.damping * (1 + VARIATION))
    for seed in range(1, 11):
        rope = executed_parameters(model, seed)
        for k in ("friction", "self_friction", "bend", "twist", "damping"):
            ends = sorted((getattr(springy, k), getattr(sticky, k)))
            assert ends[0] <= getattr(rope, k) <= ends[1]
    rng, plain = np.random.default_rng([0, 1]), np.random.default_rng([0, 1])
    assert variants(model, 4, rng, corners=True)[:3] == [model, springy, sticky]
    assert variants(model, 4, plain)[3] != springy and rng.random() == plain.random()
    p, shape = _two_kinks_first_step()
    after = p.states[1].notation()

    class Seen(_Readings):   # every candidate succeeds: the rule, on the three ropes
        def each(self, fn, jobs):
            for job in jobs:
                self.asked.append(job[2])
                yield True, after, 1.0
    how = MotionSearch(executor=Seen(None), seconds=float("inf"), corners=True)
    got = find(SimpleNamespace(fixed=()), 2, model, p.states[0], p.states[1],
               p.steps[0], 1, how, shape)
    assert got.found and how.executor.asked == [model, springy, sticky]


def test_a_motion_that_leaves_the_rope_as_it_was_is_no_detour():
    """Every candidate's rope reads as the step's start state; a ``near`` that accepts
    any reading does not make that a detour."""
    from knotasp.sim.search import MotionSearch, find
    p, shape = _two_kinks_first_step()
    ex = _Readings(lambda t: (False, p.states[0].notation()))
    how = MotionSearch(executor=ex, seconds=float("inf"))
    got = find(SimpleNamespace(fixed=()), 2, RopeParameters(), p.states[0], p.states[1],
               p.steps[0], 1, how, shape, near=lambda read: True)
    assert got.score == 0 and not got.detour and got.tried == how.candidates


@pytest.mark.parametrize("near, found", [(None, False), ("E_l-E_r", True),
                                         ("E_l-C1+a-C1+b-E_r", False)])
def test_the_motion_search_takes_a_detour_only_to_a_state_as_near_the_goal(near, found):
    """Every candidate's rope reads as the straight rope, not as the planned next state
    (two kinks to one).  Without ``near`` (open loop) no candidate succeeds; with a
    ``near`` that accepts the straight rope, the rule itself succeeds on all three
    variants and is a detour; a ``near`` that accepts only another reading takes no
    candidate either."""
    from knotasp.sim.motion import Tuning
    from knotasp.sim.run import initial_points
    from knotasp.sim.search import MotionSearch, find
    from knotasp.rules.encoding import Encoding
    start = knotasp.parse("E_l-C1+a-C1+b-C2-a-C2-b-E_r")
    p = knotasp.plan(start, knotasp.parse("E_l-E_r"), encoding=Encoding(("raveling",))
                     ).plans[0]
    shape = Shape.of(initial_points(p.states))
    ex = _Readings(lambda tuning: (False, "E_l-E_r"))
    how = MotionSearch(executor=ex, seconds=float("inf"))
    snap = SimpleNamespace(fixed=())   # the rope's state goes only to the executor
    got = find(snap, 2, RopeParameters(), p.states[0], p.states[1], p.steps[0], 1, how,
               shape, near=None if near is None else (lambda read: read == near))
    assert got.found is found and got.detour is found
    if found:
        assert got.tuning == Tuning() and got.tried == 1 and len(ex.asked) == 3
    else:
        assert got.score == 0 and got.tried == how.candidates


@pytest.mark.slow
def test_a_closed_loop_takes_a_detour_to_a_state_as_near_the_goal():
    """Random task 38 of bench/sim_coverage.py on the rope of seed 1, closed loop: the
    rule of its first step (RO_II) does not make the planned state, but its rope reads
    on every model variant as a state as near the straight rope, with fewer crossings;
    the step is run as a detour, reported as a failure, and the loop plans again from
    where the rope is and reaches the straight rope.  (The search has no time limit
    here, so that the run does not depend on the machine's speed.)"""
    from knotasp.check.ties import order_ties
    from knotasp.rules.encoding import Encoding
    from knotasp.search.options import Limits
    from knotasp.search.replan import replanner
    from knotasp.sim.motion import Tuning
    from knotasp.sim.search import MotionSearch
    s = knotasp.parse("E_l-C1-b-C1-a-C2+b-C3-b-C4-b-C4-a-C2+a-C3-a-C5+b-C5+a-E_r")
    goal, kinds = knotasp.parse("E_l-E_r"), ("raveling",)
    def order(plans):
        return order_ties(plans, "measured", (), (), None, kinds)
    p = order(knotasp.plan(s, goal, encoding=Encoding(kinds), rank_time=10,
                           plans=20).plans)[0]
    replan = replanner(goal, (), encoding=Encoding(kinds),
                       limits=Limits(rank_time=10), order=order)
    run = simulate(p.states, p.steps, (), seed=1,
                   search=MotionSearch(free_hands=1, seconds=float("inf")),
                   replan=replan, budget=6)
    first = run.steps[0]
    assert first.detour and not first.ok and first.search.detour
    assert first.search.tuning == Tuning()   # the rule itself, the first candidate
    assert first.reason.startswith("a detour: the rope reached")
    assert first.reached.n < first.planned.n
    assert replan.within(first.reached, len(p.steps) - 1)
    assert run.goal_reached and run.replans >= 1
