"""The ranking by a dynamic program over (state, grasps held) against clingo's
``#minimize`` over the whole network (docs/criteria.md, "How the best plan is
proven"), with the weights read whole and read round by round of new grasps: on
random networks, with and without fixed ends and grasped ends, with 1 to
3 manipulators or none, with an extension loaded and with either realizability table,
both give the same costs, level by level, for each of the ``--plans K`` plans; an
extension that changes the ranking's rules is ranked by ``#minimize``, and says so."""

from __future__ import annotations

from dataclasses import replace

import pytest

from knotasp import parse, plan
from knotasp.errors import NoPlanError
from knotasp.rules.encoding import Encoding
from knotasp.rules.executor import SERIAL
from knotasp.rules.sampling import random_state
from knotasp.search import grasp_paths, planner

KINDS = ("raveling", "arranging")


@pytest.fixture
def both(monkeypatch):
    """Every network the planner ranks is ranked both ways (``#minimize`` with no time
    limit, so that it is proven); the pairs of answers are recorded, and the
    planner goes on with the dynamic program's."""
    seen = []
    rank = grasp_paths.rank

    def ranked_both(net, encoding, task, limits, *, plans, deadline=None, tick=None,
                    ranking="auto", executor=SERIAL):
        by_paths = rank(net, encoding, task, limits, plans=plans, executor=executor)
        by_minimize = rank(net, encoding, task, replace(limits, rank_time=None),
                           plans=plans, ranking="minimize")
        seen.append((by_paths, by_minimize))
        # and by rounds of new grasps, the weights read where the rounds reach (the
        # way of large networks): the same plans, in the same order
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(grasp_paths, "LAZY_EDGES", -1)
            by_rounds = rank(net, encoding, task, limits, plans=plans, executor=executor)
        assert [(p, c) for p, _, c in by_rounds[0]] == [(p, c) for p, _, c in by_paths[0]]
        seen.append((by_rounds, by_minimize))
        return by_paths

    monkeypatch.setattr(planner, "rank", ranked_both)
    return seen


def case(i: int) -> dict:
    """The ``i``-th random case: its state, ends, manipulators, plans and rules."""
    fixed, grasped = [((), ()), (("left",), ()), (("left",), ("right",)),
                      ((), ("left",)), (("right",), ("left",))][i % 5]
    return dict(n=3 + i % 5, seed=1000 + i, fixed=fixed, grasped=grasped,
                manipulators=[None, 1, 2, 3][i % 4], plans=1 + i % 3,
                extra=("pull_end_two.lp",) if i % 6 == 5 else (),
                realizability="measured" if i % 7 == 3 else "paper")


def run_case(both, i: int) -> int:
    """Plan case ``i``; assert that both rankings agree on every network ranked;
    the number of networks ranked."""
    c = case(i)
    before = len(both)
    encoding = Encoding(KINDS, extra=c["extra"], realizability=c["realizability"])
    try:
        plan(random_state(c["n"], c["seed"]), parse("E_l-E_r"), encoding=encoding,
             fixed=c["fixed"], grasped=c["grasped"], manipulators=c["manipulators"],
             plans=c["plans"], method="explicit", jobs=1)
    except NoPlanError:
        pass  # no plan within the manipulators: both rankings found none (below)
    for (paths, _, how), (minimize, stopped, _) in both[before:]:
        assert how["ranking"] == "dynamic program", (c, how)
        assert not stopped
        assert [cost for _, _, cost in paths] == [cost for _, _, cost in minimize], c
        for p, gm, cost in paths:
            assert gm.proven and p.N_t == cost[0]
    return len(both) - before


def test_the_case_study_is_ranked_by_the_dynamic_program(both):
    from knotasp import load
    result = plan(load("overhand").task, plans=3, method="explicit", jobs=1)
    assert result.ranking == {"method": "dynamic program"}
    (paths, _, _), (minimize, _, _) = both[0]
    assert [c for _, _, c in paths] == [c for _, _, c in minimize]
    assert len(result.plans) == 3 and all(p.proven for p in result.plans)


@pytest.mark.parametrize("part", range(4))
def test_equal_to_minimize_on_random_networks(both, part):
    """40 cases here (the slow tier runs 300)."""
    assert sum(run_case(both, i) for i in range(part, 40, 4)) >= 10


@pytest.mark.slow
@pytest.mark.parametrize("part", range(10))
def test_equal_to_minimize_on_300_random_networks(both, part):
    assert sum(run_case(both, i) for i in range(40 + part, 340, 10)) >= 20


def test_an_edited_realizability_table_changes_both_the_same_way(both, tmp_path):
    """A table where every RO_IV entry of the paper's has a tenth of its value: the
    rankings still agree, and the best plan's realizability falls."""
    from knotasp.resources import encoding_text
    lines = []
    for line in encoding_text("grasp/realizability.lp").splitlines():
        if line.startswith('realizability("IV"'):
            head, value = line.split(")", 1)[0].rsplit(",", 1)
            line = f"{head},{int(value) // 10})."
        lines.append(line)
    table = tmp_path / "tenth.lp"
    table.write_text("\n".join(lines) + "\n")
    from knotasp import load
    task = load("overhand").task
    paper = plan(task, method="explicit", jobs=1).plans[0]
    tenth = plan(task, encoding=Encoding(task_kinds(), realizability=str(table)),
                 method="explicit", jobs=1).plans[0]
    for (paths, _, _), (minimize, _, _) in both:
        assert [c for _, _, c in paths] == [c for _, _, c in minimize]
    assert tenth.realizability < paper.realizability


def task_kinds():
    from knotasp.rules.encoding import KINDS as ALL
    return ALL


def test_an_extension_that_changes_the_ranking_is_ranked_by_minimize(tmp_path):
    rule = tmp_path / "no_first.lp"
    rule.write_text("% never grasp the first segment\n:- use(S,one(0,_,_)).\n")
    result = plan(parse("E_l-C1+a-C2+b-C1+b-C2+a-E_r"), parse("E_l-E_r"),
                  encoding=Encoding(KINDS, extra=(str(rule),)), method="explicit", jobs=1)
    assert result.ranking["method"] == "#minimize"
    assert "no_first.lp constrains use" in result.ranking["why"]
    extension = tmp_path / "criterion.lp"
    extension.write_text("#minimize { 1@5,S : use(S,_) }.\n")
    assert "adds a criterion" in grasp_paths.follows(Encoding(KINDS,
                                                             extra=(str(extension),)))
    assert grasp_paths.follows(Encoding(KINDS, extra=("pull_end_two.lp",))) is None


def test_the_command_line_says_how_the_grasps_were_ranked(cli):
    r = cli("solve", "knots/overhand.yaml", "--manipulators", "3", "-q")
    assert "grasps ranked by a dynamic program" in r.out
    r = cli("solve", "knots/overhand.yaml", "--manipulators", "3", "-q",
            "--ranking", "minimize")
    assert "grasps ranked by clingo's #minimize over the network (--ranking minimize)" \
        in r.out
    r = cli("solve", "knots/overhand.yaml", "--format", "json", "-q")
    import json
    assert json.loads(r.out)["ranking"] == {"method": "dynamic program"}


def test_an_edited_criteria_file_is_ranked_by_minimize(monkeypatch):
    """The priorities swapped in plan/criteria.lp (docs/criteria.md, "Changing the
    priority"): the dynamic program does not follow, #minimize ranks, and says so;
    a comment changed is still followed."""
    from knotasp import resources
    from knotasp.rules import encoding as enc_module
    text = resources.encoding_text("plan/criteria.lp")
    swapped = text.replace("1@3,s,K : take(s,K)", "1@2,s,K : take(s,K)").replace(
        "U-R@2,h", "U-R@3,h")
    assert swapped != text
    real = resources.encoding_text

    def edited(name, new=swapped):
        return new if name == "plan/criteria.lp" else real(name)
    for module in (resources, enc_module):
        monkeypatch.setattr(module, "encoding_text", edited, raising=False)
    monkeypatch.setattr(enc_module, "_builtin", edited)
    grasp_paths._edited.cache_clear()
    try:
        why = grasp_paths.follows(Encoding(KINDS))
        assert why == "plan/criteria.lp is not the rules the dynamic program follows"
        result = plan(parse("E_l-C1+a-C1+b-E_r"), parse("E_l-E_r"), method="explicit",
                      jobs=1)
        assert result.ranking["method"] == "#minimize"
        grasp_paths._edited.cache_clear()
        monkeypatch.setattr(resources, "encoding_text",
                            lambda name: "% a comment\n" + real(name))
        assert grasp_paths.follows(Encoding(KINDS)) is None
    finally:
        grasp_paths._edited.cache_clear()


def test_the_followed_digests_are_the_shipped_files():
    from knotasp.resources import encoding_text
    for name, digest in grasp_paths.FOLLOWED.items():
        assert grasp_paths.rules_digest(encoding_text(name)) == digest, name


def test_read_part_by_part_the_same(both, monkeypatch):
    """The weights read five transitions at a time (a network of thousands is read
    a thousand at a time): the same rankings."""
    monkeypatch.setattr(grasp_paths, "CHUNK_EDGES", 5)
    assert sum(run_case(both, i) for i in range(12)) >= 8


def test_the_weights_ground_by_two_processes_are_the_weights_ground_here(monkeypatch):
    """read_weights with a pool of two processes (each large step cut into parts
    ground at once, one a process) reads the weights read here one part after
    another, transition by transition; and the plans ranked from them are the same."""
    from knotasp.rules.executor import executor
    captured = []
    rank = grasp_paths.rank

    def keep(net, *a, **k):
        captured.append(net)
        return rank(net, *a, **k)

    monkeypatch.setattr(planner, "rank", keep)
    plan(random_state(10, 2), parse("E_l-E_r"), encoding=Encoding(KINDS),
         method="explicit", jobs=1)
    net, enc = captured[0], Encoding(KINDS)
    most = max(s.n for s, _ in net.nodes) + 2

    def canonical(w):
        return (w.unit, [sorted((k, sorted(js)) for k, js in p.items()) for p in w.pieces],
                [sorted(r) for r in w.region], w.options, w.out)

    here = grasp_paths.read_weights(net, enc, (), most)
    monkeypatch.setattr(grasp_paths, "CHUNK_EDGES", 40)
    monkeypatch.setattr(grasp_paths, "SPLIT_EDGES", 10)
    monkeypatch.setattr(grasp_paths, "SEND_EDGES", 0)
    waves = grasp_paths._waves(net, 2)
    assert any(len(wave) >= 2 for wave in waves)  # some step is ground in parts at once
    assert sorted(e for wave in waves for part in wave for e in part) == \
        list(range(len(net.edges)))
    with executor(jobs=2) as ex:
        sent = grasp_paths.read_weights(net, enc, (), most, executor=ex)
        assert ex.parallel
        by_pool = grasp_paths.rank_by_paths(net, enc, (), most, plans=3, executor=ex)
    assert canonical(sent) == canonical(here)
    by_here = grasp_paths.rank_by_paths(net, enc, (), most, plans=3)
    assert [c for *_, c in by_pool[0]] == [c for *_, c in by_here[0]]


def test_past_the_command_limit_the_crossing_states_are_given_alone(cli):
    """The dynamic program is bounded by the command's limit (--time-limit), not by
    --rank-time: with no time left it ranks nothing, and the plan of crossing states
    is given, saying so; with --rank-time 0 alone it still proves the best plan."""
    import time
    from knotasp.search.options import Limits
    s = random_state(10, 2)
    gone = plan(s, parse("E_l-E_r"), encoding=Encoding(KINDS), method="explicit",
                limits=Limits(until=time.perf_counter()))
    assert not gone.plans[0].graded and gone.ranking_stopped
    assert gone.ranking == {"method": "dynamic program", "why": grasp_paths.LATE}
    r = cli("solve", "--state", s.notation(), "--goal", "E_l-E_r", "--ops",
            "raveling,arranging", "--rank-time", "0", "-q")
    assert r.code == 0 and "grasps ranked by a dynamic program" in r.out, r.out
    assert "not proven" not in r.out


def _undominated_pairwise(layer: dict, k: int) -> dict:
    """The definition of grasp_paths._undominated, pair by pair."""
    out = {}
    for b, labels in layer.items():
        doms = [layer[a] for a in layer if a != b and a[0] == b[0] and a[1] >= b[1]]
        kept = [lab for lab in labels
                if len({x[3] for d in doms for x in d if x[:3] <= lab[:3]} - {lab[3]}) < k]
        if kept:
            out[b] = kept
    return out


@pytest.mark.parametrize("seed", range(30))
def test_undominated_by_masks_is_undominated_pair_by_pair(seed):
    """The product states a layer keeps, found by bit masks over its labels, are
    those that no superset dominates, compared pair by pair; in the same order."""
    import random
    rng = random.Random(seed)
    k = 1 + seed % 3
    layer = {}
    for node in range(rng.randint(1, 4)):
        for _ in range(rng.randint(1, 40)):
            held = frozenset(rng.sample(range(7), rng.randint(0, 4)))
            labels = sorted({(rng.randint(0, 3), -rng.choice([25, 50, 100]), rng.randint(0, 3),
                              rng.randint(1, 6), None) for _ in range(rng.randint(1, k))},
                            key=lambda lab: lab[:3])
            layer[(node, held)] = labels[:k]
    want = _undominated_pairwise(layer, k)
    got = grasp_paths._undominated(layer, k)
    assert list(got.items()) == [(key, want[key]) for key in layer if key in want]


@pytest.mark.parametrize("knot, manipulators, plans", [
    ("3_1 any", None, 3), ("4_1", None, 2), ("4_1", 2, 1), ("5_2", None, 1),
    ("5_2", 3, 2), ("5_1", 1, 1)])
def test_tying_networks_equal_to_minimize(both, knot, manipulators, plans):
    """Tying from the straight rope (crossing operations): grasps held still are
    carried into segments the crossings split, so the product states of a tying
    network are many; both rankings still agree, and the run with the most
    manipulators allowed is bounded by one manipulator's k-th best."""
    from knotasp.model.knot_names import openings
    calls = []
    capped = grasp_paths._capped_paths

    def recorded(net, w, edges, grasped, cap, k, deadline=None, bound=None, prepare=None):
        out = capped(net, w, edges, grasped, cap, k, deadline, bound, prepare)
        calls.append((cap, bound, out))
        return out

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(grasp_paths, "_capped_paths", recorded)
        plan(parse("E_l-E_r"), tuple(openings(knot)), fixed=("left",),
             manipulators=manipulators, plans=plans, encoding=None, method="explicit",
             jobs=1)
    assert both
    for (paths, _, how), (minimize, stopped, _) in both:
        assert how["ranking"] == "dynamic program" and not stopped
        assert [cost for _, _, cost in paths] == [cost for _, _, cost in minimize]
    if manipulators != 1:
        # every ranking, and every round of new grasps of one (rank_by_paths), starts
        # with one manipulator, and the most allowed are bounded by its k-th best,
        # within the round's own bound on new grasps (none when read whole)
        starts = [i for i, (cap, _, _) in enumerate(calls) if cap == 1]
        assert starts and starts[0] == 0
        for i in starts:
            (_, within, one), (top_cap, top_bound, _) = calls[i:i + 2]
            assert top_cap == manipulators
            kth = one[-1][:2] if len(one) == plans else None
            assert top_bound == (within if kth is None else kth if within is None
                                 else min(kth, within))
