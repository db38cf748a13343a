"""Plans over the shortest-path network of the explicit search, ranked by their
grasps with clingo (plan/network.lp).

The explicit search (:mod:`.explicit`) gives the states of every plan of N_t
transitions, up to renumbering and flip, layer by layer.  Here they are followed in
the plan's own orientation: from the initial state, layer by layer, the successor
rules give each state's operations, and those leading into the next layer are the
transitions (in the orientation reached: a flipped state is a different state to a
manipulator).  The operations come with their names, types and crossing regions,
so the plans need no replay check afterwards.

Then one clingo program grounds the grasps over these known states only: every
state's operations and regions, every transition's edit, and the choice of a path
and of its grasps; the criteria of plan/criteria.lp rank the paths.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import clingo

from ..manipulation.plans import GraspModel, Plan, Step
from ..model.state import State
from ..model.task import Task
from ..rules.bound import ops_for
from ..rules.control import control, ground
from ..rules.encoding import Encoding, fixed_facts, state_facts
from ..rules.executor import SERIAL, Call, Executor
from ..rules.successors import Move
from .explicit import Layers
from .horizon import ranked
from .options import Limits
from .problem import grasped_segments

#: clingo options for ranking over a known network: core-guided optimization
#: (unsatisfiable cores) proves the best plan of a small network far sooner than the
#: default branch-and-bound (docs/bench.md: 25 times on a 12-crossing state), and
#: its K variant with bound 1 (``usc,k,1``) sooner again on large ones (4 times on an
#: 18-crossing state, docs/bench.md "Ranking the grasps")
SOLVER_OPTIONS = ("--opt-strategy=usc,k,1",)


@dataclass
class Network:
    """The shortest-path network in the plans' orientation: ``nodes[i]`` is a state
    with its step; ``edges`` are ``(source node, move, target node)``."""

    nodes: list  # (State, step)
    edges: list  # (int, Move, int)
    N_t: int


def oriented(layers: Layers, initial: State, encoding: Encoding, fixed,
             regions: bool, executor: Executor = SERIAL) -> Network:
    """Follow the layers from ``initial`` in the orientation of each move;
    ``executor`` runs the successor rules' calls."""
    start = initial.renumbered()
    nodes = [(start, 0)]
    index = {(0, start.passages): 0}  # by step: with via states a state may recur
    edges = []
    current = [0]
    for i in range(layers.N_t):
        allowed = set(layers.layers[i + 1])
        counts = [layers.states[k].n for k in allowed]
        lo, hi = min(counts), max(counts)
        groups: dict = {}
        for u in current:
            s = nodes[u][0]
            groups.setdefault(ops_for(encoding, s.n, lo, hi), []).append(u)
        nxt = []
        calls = []
        # one call per group here; in parallel, two per job
        size = executor.share(len(current), len(current))
        for (enc, test), us in groups.items():
            if not enc.applies():
                continue
            for j in range(0, len(us), size):
                part = us[j:j + size]
                options = [("regions", regions)]
                if test:
                    options.append(("window", tuple([(lo, hi)] * len(part))))
                calls.append((Call(tuple(nodes[u][0] for u in part), enc, tuple(fixed),
                                   tuple(options)), part))
        for (_, us), (moves, _) in executor.imap(calls):
            for u, here in zip(us, moves):
                for m in here:
                    if m.key not in allowed:
                        continue
                    target = m.target
                    v = index.get((i + 1, target.passages))
                    if v is None:
                        v = index[i + 1, target.passages] = len(nodes)
                        nodes.append((target, i + 1))
                        nxt.append(v)
                    edges.append((u, m, v))
        current = nxt
    return Network(nodes, edges, layers.N_t)


def _step(net: Network, u: int, m: Move, v: int) -> Step:
    """The step ``u -> v`` by ``m``, with the other operations making it."""
    others = dict.fromkeys(e.name for a, e, b in net.edges
                           if a == u and b == v and e.name != m.name)
    return Step(m.name, m.type, m.kind, tuple(others), m.region)


def simplest_plan(net: Network) -> Plan:
    """One plan through the network, without grasps: at each step the operation of
    lowest type rank, then name (as the paper names a step), towards the goal."""
    # states that reach the last step
    alive = {i for i, (_, t) in enumerate(net.nodes) if t == net.N_t}
    for t in range(net.N_t - 1, -1, -1):
        alive |= {u for u, _, v in net.edges if v in alive and net.nodes[u][1] == t}
    u, states, steps = 0, [net.nodes[0][0]], []
    for _ in range(net.N_t):
        u2, m, v = min(((a, e, b) for a, e, b in net.edges if a == u and b in alive),
                       key=lambda x: (x[1].rank, x[1].name, x[2]))
        steps.append(_step(net, u, m, v))
        states.append(net.nodes[v][0])
        u = v
    return Plan(states, steps)


def network_facts(net: Network, fixed, max_crossings: int, grasped=(),
                  manipulators: int | None = None) -> list[str]:
    """The facts of plan/network.lp: the states, their steps and the transitions."""
    facts = fixed_facts(fixed)
    facts.append(f"max_len({2 * max_crossings}).")
    facts.append(f"query({net.N_t}).")
    for i, (s, t) in enumerate(net.nodes):
        state_facts(i, s, facts)
        facts.append(f"node({i},{t}).")
    for e, (u, m, v) in enumerate(net.edges):
        facts.append(f"transition({e},{u},{v}).")
        facts.append(f"applied({e},{m.term}).")
    facts.extend(f"grasped({k})." for k in grasped)
    if manipulators is not None:
        facts.append(f"manipulators({manipulators}).")
    return facts


def rank(net: Network, encoding: Encoding, task: Task, limits: Limits, *, plans: int,
         deadline: float | None = None, tick=None) -> tuple[list, bool, dict]:
    """Up to ``plans`` plans of ``task`` through ``net``, best first by
    plan/criteria.lp, as ``(Plan, GraspModel, cost)``; whether the deadline stopped the
    ranking; and the seconds spent grounding and solving."""
    t0 = time.perf_counter()
    ctl, read, query = ranking_program(net, encoding, task, limits)
    t1 = time.perf_counter()
    found, stopped = ranked(ctl, net.N_t, query, plans, deadline, tick, read=read)
    t2 = time.perf_counter()
    return ([(p, gm, cost) for (_, p, gm, cost) in found], stopped,
            {"ground": t1 - t0, "solve": t2 - t1})


def ranking_program(net: Network, encoding: Encoding, task: Task, limits: Limits):
    """The ranking of plan/network.lp over ``net``, ground: ``(ctl, read, query)``,
    the Control, ``read(symbols, gm)`` turning a model's shown atoms into its states
    and :class:`Plan` (its grasps added to ``gm``), and the atom that asks for
    plans of ``net.N_t`` transitions."""
    grasped = grasped_segments(task.initial.renumbered(), task.grasped)
    return network_program(net, encoding, task.fixed, limits.max_crossings, grasped,
                           limits.manipulators)


@dataclass(frozen=True)
class Applied:
    """An operation known by its term alone (:attr:`Move.term`): a step of a plan
    read from a file, whose states are known."""

    term: str


def path_network(states: list[State], terms: list[list[str]]) -> Network:
    """The network of one plan: ``states[t]`` at step t and, from it to the next
    state, one transition per operation term that may stand for step t
    (``terms[t]``, as :class:`Applied`)."""
    return Network([(s, t) for t, s in enumerate(states)],
                   [(t, Applied(term), t + 1) for t, ts in enumerate(terms) for term in ts],
                   len(terms))


def network_program(net: Network, encoding: Encoding, fixed, max_crossings: int,
                    grasped=(), manipulators: int | None = None):
    """plan/network.lp over ``net``, ground, for a task with the ends ``fixed``, no
    state above ``max_crossings``, the segments ``grasped`` of the initial state held
    and at most ``manipulators``: ``(ctl, read, query)`` as :func:`ranking_program`
    gives them."""
    ctl = control(SOLVER_OPTIONS)
    encoding.add_to(ctl, plan="network")
    ctl.add("base", [], "\n".join(network_facts(net, fixed, max_crossings, grasped,
                                                manipulators)))
    n = clingo.Number
    parts = [("base", []), ("criteria", [n(net.N_t)])]
    for i, (_, t) in enumerate(net.nodes):
        parts.append(("state", [n(i)]))
        if t < net.N_t:
            parts += [(p, [n(i)]) for p in ("step", "region", "options", "hands",
                                            "tiebreak")]
    for e in range(len(net.edges)):
        parts += [("edit", [n(e)]), ("grasps", [n(e)])]
    ground(ctl, parts)
    step_of = {i: t for i, (_, t) in enumerate(net.nodes)}
    by_term = {(u, m.term): (m, v) for u, m, v in net.edges}

    def read(symbols, gm: GraspModel):
        done = {}
        for sym in symbols:
            a = sym.arguments
            if sym.name == "do":
                done[a[0].number] = str(a[1])
            elif a and a[0].type == clingo.SymbolType.Number and sym.name != "realizability_unit":
                gm.add(clingo.Function(sym.name, [n(step_of[a[0].number]), *a[1:]]))
            else:
                gm.add(sym)
        u, states, steps = 0, [net.nodes[0][0]], []
        while u in done:
            m, v = by_term[(u, done[u])]
            steps.append(_step(net, u, m, v))
            states.append(net.nodes[v][0])
            u = v
        return states, Plan(states, steps)

    return ctl, read, clingo.Function("query", [n(net.N_t)])
