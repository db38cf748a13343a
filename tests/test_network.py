"""State transition networks from the ASP rules (paper Fig. 5, 6; docs/model.md section 4)."""

import networkx as nx
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from knotasp import parse
from knotasp.rules.encoding import KINDS, Encoding
from test_operations_properties import states
from knotasp.model.knotfile import load
from knotasp.search.networks import find_state, network

FIG2 = load("fig2").initial


def follow(g, names):
    """Walk from node 0 along edges named ``names`` in order; the nodes visited."""
    frontier = {0: [0]}
    for name in names:
        nxt = {}
        for u, path in frontier.items():
            for _, v, d in g.out_edges(u, data=True):
                if name in d["operations"]:
                    nxt.setdefault(v, path + [v])
        frontier = nxt
    return list(frontier.values())


def test_fig6_raveling_network_has_14_states_and_32_transitions(cli):
    r = cli("network", "fig2", "--ops", "raveling")
    assert r.code == 0
    assert r.out.splitlines()[0] == "14 states, 32 transitions"


def test_fig6_example_path_is_in_the_network():
    g = network(FIG2, Encoding(("raveling",)))
    paths = follow(g, ["RO_II(C4,C5)", "RO_IV(C1)", "RO_IV(C1)", "RO_I(C1)"])
    assert paths
    end = g.nodes[paths[0][-1]]["state"]
    assert end.n == 0


def test_every_raveling_transition_lowers_crossings_and_ends_straight():
    g = network(FIG2, Encoding(("raveling",)))
    for u, v in g.edges():
        assert g.nodes[v]["crossings"] < g.nodes[u]["crossings"]
    straight = find_state(g, parse("E_l-E_r"))
    assert straight is not None
    assert all(nx.has_path(g, v, straight) for v in g)


def test_json_format(cli):
    d = cli("network", "fig2", "--format", "json").json()
    assert len(d["states"]) == 14 and len(d["transitions"]) == 32
    t = d["transitions"][0]
    assert set(t) == {"source", "target", "type", "kind", "operations", "flipped"}
    assert {x["type"] for x in d["transitions"]} <= {"I", "II", "III", "IV"}
    # one entry per distinct (source, type, target)
    assert len({(x["source"], x["type"], x["target"]) for x in d["transitions"]}) == 32


def test_dot_and_graphml_formats(cli):
    assert cli("network", "fig2", "--format", "dot").out.startswith("digraph")
    assert "<graphml" in cli("network", "fig2", "--format", "graphml").out


def test_fixed_left_end_forbids_ro_iv_on_the_left():
    s = load("overhand")
    g = network(s.initial, Encoding(("raveling",)), fixed=["left"])
    first = sorted(n for _, _, d in g.out_edges(0, data=True) for n in d["operations"])
    assert first == ["RO_IV(C3)"]


def test_arranging_adds_ao_iii_transitions_that_come_in_pairs():
    g = network(FIG2, Encoding(("raveling", "arranging")))
    iii = [(u, v) for u, v, k in g.edges(keys=True) if k == "III"]
    assert iii
    for u, v in iii:  # AO_III is its own inverse
        assert g.has_edge(v, u, "III")


def test_crossing_ops_need_max_crossings(cli):
    r = cli("network", "fig2", "--ops", "crossing")
    assert r.code == 2 and "--max-crossings" in r.err


def test_unknown_kind_is_a_usage_error(cli):
    r = cli("network", "fig2", "--ops", "twisting")
    assert r.code == 2 and "twisting" in r.err


def test_extension_encoding_adds_an_operation_type(cli):
    r = cli("network", "fig2", "--encoding", "pull_end_two.lp", "--format", "json")
    assert r.code == 0
    d = r.json()
    iv2 = [t for t in d["transitions"] if t["type"] == "IV2"]
    assert iv2 and all(op.startswith("RO_IV2(") for t in iv2 for op in t["operations"])
    assert len(d["transitions"]) > 32
    from knotasp.model.planarity import is_realizable
    from knotasp import parse
    assert all(is_realizable(parse(s["notation"])) for s in d["states"])


def test_extension_from_a_file_path(cli, tmp_path):
    p = tmp_path / "kink_only.lp"
    p.write_text('#program step(t).\nop(t,untwist(C),"U",raveling) :- at(t,P,C,_), '
                 'at(t,P+1,C,_).\ndel(t,untwist(C),C) :- op(t,untwist(C),"U",raveling).\n')
    r = cli("network", "kink", "--ops", "arranging", "--encoding", p)
    assert r.code == 0 and "UNTWIST(C1)" in r.out and r.out.startswith("2 states, 1 transition\n")


def test_missing_extension_file(cli):
    r = cli("network", "fig2", "--encoding", "nope.lp")
    assert r.code == 2 and "no such encoding file" in r.err


@pytest.mark.slow
@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(states(max_ops=2), st.sampled_from([(), ("left",)]), st.integers(2, 3))
def test_a_bounded_crossing_network_is_the_naive_one(s, fixed, bound):
    """The bounded network leaves out crossing operations at the bound and never
    applies a move past it; breadth-first search over every successor, filtered
    afterwards, gives the same states and transitions."""
    from knotasp.rules.successors import successors
    if s.n > bound:
        return
    enc = Encoding(KINDS)
    g = network(s, enc, fixed=fixed, max_crossings=bound)
    seen, frontier, edges = {s.key()}, [s], set()
    while frontier:
        nxt = []
        for u, moves in zip(frontier, successors(frontier, enc, fixed)):
            for m in moves:
                if m.n > bound:
                    continue
                edges.add((u.key(), m.type, m.key, m.name))
                if m.key not in seen:
                    seen.add(m.key)
                    nxt.append(m.target)
        frontier = nxt
    assert {d["state"].key() for _, d in g.nodes(data=True)} == seen
    got = {(g.nodes[u]["state"].key(), d["type"], g.nodes[v]["state"].key(), name)
           for u, v, d in g.edges(data=True) for name in d["operations"]}
    assert got == edges


@pytest.mark.parametrize("name", ["fig2", "straight", "overhand"])
def test_the_streamed_network_output_is_the_whole_one(name):
    """knotasp network writes its JSON and text a state or transition at a time; the
    text is exactly json.dumps(to_json(g), indent=2) and to_text(g)."""
    import io
    import json

    import knotasp
    from knotasp.search.networks import to_json, to_text, write_json, write_text
    g = knotasp.network(name, ops="raveling,arranging")
    out = io.StringIO()
    write_json(g, out)
    assert out.getvalue() == json.dumps(to_json(g), indent=2) + "\n"
    out = io.StringIO()
    write_text(g, out)
    assert out.getvalue() == to_text(g) + "\n"


def test_the_states_one_operation_away(cli):
    import knotasp
    """--depth 1 keeps the states one operation makes; --state starts from any state.
    Each transition of the depth-1 network leaves the start, and the deeper network
    holds it."""
    import json
    fig2 = knotasp.load("fig2").initial.notation()
    one = json.loads(cli("network", "--state", fig2, "--depth", "1", "--format", "json").out)
    assert {t["source"] for t in one["transitions"]} == {1}
    ops = {o for t in one["transitions"] for o in t["operations"]}
    assert "RO_IV(C3)" in ops and "RO_II(C4,C5)" in ops
    full = knotasp.network("fig2")
    first = {n for n in full.successors(0)}
    assert len(one["states"]) == len(first) + 1
    r = cli("network", "--state", fig2, "--ops", "all")
    assert r.code == 2 and "--depth K" in r.err
    r = cli("network", "fig2", "--state", fig2)
    assert r.code == 2 and "one of them" in r.err
