"""Both ways of proving N_t -- the explicit search (breadth-first from both ends,
search/explicit.py) and the horizon search (iterative deepening in clingo) -- against
the breadth-first search of the simple reference implementation (tests/reference.py),
on random tasks of every operation kind; and the two methods rank grasps alike."""

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import reference as ref
from knotasp import load
from knotasp.rules.encoding import KINDS, Encoding
from knotasp.errors import NoPlanError
from knotasp.search.planner import plan
from knotasp.model.state import State
from knotasp.check.validate import check_plan
from test_operations_properties import states

KIND_SETS = [("raveling",), ("raveling", "arranging"), ("crossing",),
             ("crossing", "arranging"), KINDS]
MAX_STEPS = 4


def reference_moves(s: State, kinds, fixed) -> set:
    out = set()
    if "raveling" in kinds:
        out |= ref.raveling(s, fixed)
    if "arranging" in kinds:
        out |= ref.arranging(s)
    if "crossing" in kinds:
        out |= ref.crossing(s, fixed)
    return {key for _, key in out}


def reference_distance(s: State, goal: State, kinds, fixed, bound: int,
                       max_steps: int = MAX_STEPS):
    """The fewest transitions from ``s`` to ``goal`` by breadth-first search over the
    reference's states of at most ``bound`` crossings; None beyond ``max_steps``."""
    seen, frontier = {s.key()}, [s.key()]
    for d in range(max_steps + 1):
        if goal.key() in frontier:
            return d
        nxt = []
        for k in frontier:
            for t in reference_moves(State.from_tuples(k), kinds, fixed):
                if t not in seen and len(t) // 2 <= bound:
                    seen.add(t)
                    nxt.append(t)
        frontier = nxt
    return None


@st.composite
def tasks(draw):
    """An initial state, a goal a few reference moves away (or any state), fixed ends
    and the kinds."""
    s = draw(states(max_ops=2))
    fixed = draw(st.sampled_from([(), ("left",), ("right",)]))
    kinds = draw(st.sampled_from(KIND_SETS))
    goal = s
    for _ in range(draw(st.integers(0, 3))):
        moves = sorted(k for k in reference_moves(goal, KINDS, fixed) if len(k) // 2 <= 3)
        if not moves:
            break
        goal = State.from_tuples(moves[draw(st.integers(0, len(moves) - 1))])
    return s, goal, fixed, kinds


#: with crossing operations, the most crossings of a task here and the most steps: the
#: reference's breadth-first search over every state up to that many crossings grows
#: quickly (45 s for 2 crossings, 3 steps and every kind; a 4-crossing task took
#: minutes of the slow tier)
CROSSING_BOUND, CROSSING_STEPS = 2, 2


@pytest.mark.slow
@settings(max_examples=30, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(tasks())
def test_every_method_finds_the_reference_N_t(task):
    s, goal, fixed, kinds = task
    bound = max(s.n, goal.n)
    crossing = "crossing" in kinds
    assume(not crossing or bound <= CROSSING_BOUND)
    steps = CROSSING_STEPS if crossing else MAX_STEPS
    expected = reference_distance(s, goal, kinds, fixed, bound, steps)
    enc = Encoding(kinds)
    for method in ("explicit", "horizon"):
        try:
            r = plan(s, goal, encoding=enc, fixed=fixed, max_steps=steps, grasps=False,
                     method=method)
        except NoPlanError:
            assert expected is None, (method, s, goal, fixed, kinds)
            continue
        assert r.method == method and r.horizon == expected, (method, s, goal, fixed, kinds)
        p = r.plans[0]
        assert p.states[0].same_as(s) and p.states[-1].same_as(goal)
        task_text = f"initial: {s.notation()}\ngoal: {goal.notation()}\nfixed: {list(fixed)}\n"
        from knotasp import loads
        v = check_plan(loads(task_text), p.operations, [x.notation() for x in p.states], enc)
        assert v.valid, (method, v.message)


@pytest.mark.parametrize("name", ["overhand", "fig2", "figure-eight", "double-overhand",
                                  "stevedore", "tie-overhand", "overhand-mirror"])
def test_both_methods_rank_the_bundled_tasks_alike(name):
    """The same criteria vector, plan by plan, for the four best plans."""
    t = load(name)
    got = {}
    for method in ("explicit", "horizon"):
        r = plan(t.initial, t.goal, fixed=t.fixed, grasped=t.grasped,
                 manipulators=t.manipulators, plans=4, method=method)
        assert r.method == method
        got[method] = [(p.N_t, p.N_c, p.N_m, p.realizability) for p in r.plans]
    assert got["explicit"] == got["horizon"]


def test_via_states_are_planned_leg_by_leg_alike():
    t = load("fig2-via")
    got = {}
    for method in ("explicit", "horizon"):
        r = plan(t.initial, t.goal, via=t.via, encoding=Encoding(("raveling",)),
                 grasped=t.grasped, manipulators=1, plans=3, method=method)
        assert r.method == method and r.horizon == 4
        got[method] = [(p.N_t, p.N_c, p.N_m, p.realizability) for p in r.plans]
        assert all(any(s.same_as(v) for s in p.states) for p in r.plans for v in t.via)
    assert got["explicit"] == got["horizon"]


def test_past_the_state_limit_auto_takes_the_horizon_search():
    t = load("figure-eight-to-overhand")
    r = plan(t.initial, t.goal, fixed=t.fixed, state_limit=5, grasps=False)
    assert r.method == "horizon" and r.horizon == 5


def test_the_explicit_search_grows_the_same_balls_on_every_run():
    """The side to grow is chosen by counted work (ground and shown atoms), not by
    measured time: two runs of one task expand as many states at every length, and
    give the same plan."""
    from knotasp.rules.encoding import KINDS, Encoding
    task = (load("figure-eight").initial, load("overhand").initial)
    runs = [plan(*task, encoding=Encoding(KINDS), fixed=("left",), grasps=False,
                 method="explicit") for _ in range(2)]
    logs = [[(e["horizon"], e["expanded"]) for e in r.log] for r in runs]
    assert logs[0] == logs[1]
    assert runs[0].horizon == runs[1].horizon == 5
    assert [p.operations for p in runs[0].plans] == [p.operations for p in runs[1].plans]


def test_past_the_state_limit_the_horizon_search_starts_where_the_explicit_one_stopped():
    """The lengths the explicit search refuted before it passed its state limit are
    not searched again: the horizon search only grounds them (result "bound")."""
    t = load("figure-eight-to-overhand")
    full = plan(t.initial, t.goal, fixed=t.fixed, grasps=False, method="explicit")
    refuted = [e["horizon"] for e in full.log if e["result"] == "none"]
    r = plan(t.initial, t.goal, fixed=t.fixed, state_limit=100, grasps=False)
    assert r.method == "horizon" and r.horizon == full.horizon == 5
    solved = [e["horizon"] for e in r.log if e["result"] != "bound"]
    assert solved == [5] and max(refuted) == 4


def test_a_knot_type_goal_past_the_state_limit_is_not_handed_to_the_horizon_search():
    from knotasp.model.knot_names import openings
    goals = tuple(openings("4_1"))
    with pytest.raises(NoPlanError) as e:
        plan(load("straight").initial, goals, state_limit=3)
    assert e.value.kind == "state-limit" and "--state-limit" in str(e.value)
    r = plan(load("straight").initial, goals, grasps=False)
    assert r.method == "explicit" and r.horizon == 3


def test_the_state_limit_is_a_whole_number():
    from knotasp.errors import KnotaspInputError
    with pytest.raises(KnotaspInputError, match="state limit"):
        plan(load("kink").initial, load("kink").goal, state_limit=0)


def test_the_bound_of_crossings_and_writhe_counts_the_changes_one_step_makes():
    """The split writhe sums the types of the crossings met first above and below;
    with every kind loaded, one step changes the crossing count by 1 and the split
    writhe by at most 1 (types I and IV), or the count by 2 and the writhe by 0 (type
    II), so the fewest steps are the fewest unit changes u >= w of the parity of the
    count's change, then type II steps for the rest: a closed form the breadth-first
    table must equal.  Raveling alone cannot add a crossing."""
    from knotasp.rules.bound import DEPTH, transition_bound, writhes
    overhand = load("overhand").initial
    assert writhes(overhand.passages) == (2, 1)
    assert writhes(overhand.flipped().passages) == (1, 2)
    b = transition_bound(Encoding(KINDS))
    for dn in range(-12, 13):
        for w in range(0, 12):
            u = w if (w - dn) % 2 == 0 else w + 1
            assert b._table(dn, w) == u + max(0, (abs(dn) - u) // 2), (dn, w)
    straight = load("straight").initial
    assert b.between(overhand, straight) == 3 == b.between(straight, overhand)
    assert transition_bound(Encoding(("raveling",))).between(straight, overhand) \
        == DEPTH + 1
    assert transition_bound(Encoding(KINDS, ("pull_end_two.lp",))) is None


@pytest.mark.parametrize("name", ["overhand", "square", "granny", "figure-eight",
                                  "figure-eight-to-overhand", "tie-overhand"])
def test_the_bound_of_crossings_and_writhe_keeps_the_shortest_path_network(name):
    """The explicit search with the bound of crossings and writhe finds the same N_t
    and the same shortest-path network, state for state, as without it."""
    from knotasp.rules.bound import change_bound, transition_bound
    from knotasp.search.explicit import fewest_transitions
    from knotasp.search.problem import default_max_crossings
    t = load(name)
    enc = Encoding(KINDS)
    start, goal = t.initial, t.goal
    n = default_max_crossings(t.initial, [t.goal])
    step = -(-change_bound(enc, t.fixed, 2 * n).passages // 2)
    got = [fewest_transitions(start, goal, enc, t.fixed, max_crossings=n, step=step,
                              shortest=0, max_steps=8, writhe=w)
           for w in (None, transition_bound(enc))]
    assert got[0].N_t == got[1].N_t and got[0].layers == got[1].layers
    assert got[1].stats["expanded"] <= got[0].stats["expanded"]
    if name == "square":   # 6 crossings of writhe 0: the bound prunes, not skips
        assert got[1].stats["expanded"] < got[0].stats["expanded"]
