"""The best plans of a known network by their grasps, proven by a dynamic program
over (state, grasps held), each checked by clingo's ``#minimize``.

plan/criteria.lp defines the best plan: after N_t, the fewest new grasps (N_c), then
the highest realizability (the product of the steps' values, rounded down at each
step), then the fewest manipulators at once (max N_m).  Over the shortest-path network
(:mod:`.over_network`) every plan is a path through layers, N_c a sum of new grasps
along it, the realizability a product, max N_m a maximum; so the lexicographic best is
a best path in the product of the network with the grasps held, and is found layer by
layer in time linear in that product, where clasp sees a combinatorial search
(docs/bench.md, "Ranking").  A large network is ranked in rounds of at most 0, 1,
2, ... new grasps, and only the states a round reaches have their weights read
(:class:`Reached`, :func:`rank_by_paths`).

Every weight comes from a ground program (plan/edges.lp): each transition's grasp
sets and values (grasp/options.lp), its crossing region, the pieces of rope a grasp
goes to (plan/grasps.lp's ``piece/3``), the operations outranked for the same edit
(criteria.lp's tie-break), all of them facts.  What the dynamic program adds is how
grasps.lp and criteria.lp combine them, and each plan it gives is then graded by
clingo over that plan's states alone (plan/network.lp, the same criteria): clingo's
cost must be the dynamic program's, so a plan is printed exactly as the
``#minimize`` ranking prints it.  A differential test holds the optima equal to the
``#minimize`` ranking's on random networks (tests/test_grasp_paths.py).

The method follows from the built-in rule files only: with an extension file that
defines any predicate of the ranking (or adds a criterion), or a weight that is not a
fact, :func:`rank_by_paths` answers ``None`` with the reason, and the ranking is
clingo's ``#minimize`` over the whole network (:func:`.over_network.rank`).
"""

from __future__ import annotations

import bisect
import itertools
import time
from collections import defaultdict
from dataclasses import dataclass, field
from functools import lru_cache

import clingo

from ..manipulation.plans import GraspModel
from ..rules.control import control, ground
from ..rules.encoding import Encoding
from ..rules.encoding import fixed_facts, state_facts
from ..rules.executor import SERIAL, Executor
from ..rules.reading import atom_texts
from .over_network import Network, network_program
from .over_network import rank as rank_by_minimize
from .problem import grasped_segments

__all__ = ["RANKINGS", "Weights", "best_paths", "follows", "rank", "rank_by_paths",
           "read_weights"]

#: how the best plans over a known network are proven: ``auto``, by the dynamic
#: program where it follows from the rule files, else by clingo's ``#minimize`` over
#: the whole network; ``minimize``, by ``#minimize`` always
RANKINGS = ("auto", "minimize")

#: the predicates the dynamic program reads (each must be a fact)
READ = {("option", 3), ("graded", 1), ("role", 3), ("edge_piece", 3), ("outranked", 2),
        ("realizability_unit", 1)}


#: the rule files whose rules the dynamic program follows, each with a digest of its
#: rules (comments and layout aside, :func:`rules_digest`): an edited file (a
#: priority changed in criteria.lp, docs/criteria.md) is ranked by #minimize
FOLLOWED = {
    "plan/network.lp": "7fcbef1be9e61389",
    "plan/effects.lp": "22e6191a90a129fb",
    "plan/grasps.lp": "5330d5edbab9d0a4",
    "plan/criteria.lp": "f8ff12c5694cf5b8",
    "plan/edges.lp": "140eb42287385f29",
    "grasp/options.lp": "62b4ac4a4ee2410b",
}


def rules_digest(text: str) -> str:
    """A digest of the rules of ``text`` as clingo reads them (not its comments)."""
    import hashlib
    from clingo import ast
    rules: list = []
    comment = getattr(ast.ASTType, "Comment", None)  # clingo 5.8 parses comments too
    ast.parse_string(text, lambda stm: rules.append(str(stm))
                     if stm.ast_type != comment else None)
    return hashlib.sha256("\n".join(rules).encode()).hexdigest()[:16]


@lru_cache(maxsize=None)
def _edited() -> str | None:
    """The first built-in rule file of :data:`FOLLOWED` whose rules differ."""
    from ..resources import encoding_text
    for name, digest in FOLLOWED.items():
        if rules_digest(encoding_text(name)) != digest:
            return name
    return None


@lru_cache(maxsize=None)
def _ranking_predicates() -> frozenset:
    """Every predicate that a head of the ranking's own rule files defines (plan/
    network.lp, grasps.lp, criteria.lp, grasp/options.lp): an extension that
    defines one of them, or constrains one, changes the ranking."""
    from ..resources import encoding_text
    names: set = set()
    for f in ("plan/network.lp", "plan/grasps.lp", "plan/criteria.lp", "grasp/options.lp"):
        for head, _, _ in _rules(encoding_text(f)):
            names |= head
    return frozenset(names)


def _rules(text: str, minimize: list | None = None) -> list[tuple[set, set, bool]]:
    """``(head predicates, body predicates, whether it is a constraint)`` of each rule
    of ``text``; each optimization statement or weak constraint is added to
    ``minimize``."""
    from clingo import ast
    out = []

    def visit(stm):
        if stm.ast_type == ast.ASTType.Rule:
            head, body = set(), set()
            _names_in(stm.head, head)
            _names_in(stm.body, body)
            out.append((head, body, not head))
        elif stm.ast_type == ast.ASTType.Minimize and minimize is not None:
            minimize.append(str(stm))
    ast.parse_string(text, visit)
    return out


def _names_in(node, out: set) -> None:
    from clingo import ast
    if isinstance(node, ast.AST):
        if node.ast_type == ast.ASTType.SymbolicAtom:
            sym = node.symbol
            if sym.ast_type == ast.ASTType.Function:
                out.add(sym.name)
            return
        for key in node.child_keys:
            _names_in(getattr(node, key), out)
    elif isinstance(node, (list, tuple)) or type(node).__name__ == "ASTSequence":
        for x in node:
            _names_in(x, out)


def follows(encoding: Encoding) -> str | None:
    """Why the dynamic program does not follow from ``encoding``'s rule files, or
    ``None`` when it does: an extension that adds a criterion, defines a predicate of
    the ranking, or constrains one (or one it derives from them).  An extension that
    adds operations, with their regions and realizability entries, is followed."""
    from pathlib import Path
    from ..errors import KnotaspInputError
    edited = _edited()
    if edited is not None:
        return f"{edited} is not the rules the dynamic program follows"
    ranking = _ranking_predicates()
    try:
        extensions = encoding.extension_files()
    except KnotaspInputError as e:
        return f"{e.source} cannot be read"
    for name, text, file in extensions:
        path = Path(name)
        if text is None:
            text = file.read_text(encoding="utf-8")
        minimize: list = []
        try:
            rules = _rules(text, minimize)
        except RuntimeError:
            return f"{path.name} cannot be parsed"
        if minimize:
            return f"{path.name} adds a criterion: {minimize[0].strip()[:60]}"
        defined = sorted(set().union(*(h for h, _, _ in rules)) & ranking)
        if defined:
            return f"{path.name} defines {', '.join(defined[:3])}, as the ranking does"
        derived = set(ranking)
        grew = True
        while grew:  # what the extension derives from the ranking's predicates
            grew = False
            for head, body, _ in rules:
                if body & derived and not head <= derived:
                    derived |= head
                    grew = True
        for head, body, constraint in rules:
            if constraint and body & derived:
                return (f"{path.name} constrains {', '.join(sorted(body & derived)[:3])}, "
                        "which the ranking chooses")
    return None


@dataclass
class Weights:
    """What the dynamic program reads, by transition ``e`` (an index of
    ``Network.edges``): ``options[e]`` the grasp sets of e's operation as ``(use term,
    value in percent, segments moved)``, ``None`` when the table does not grade it;
    ``region[e]`` the segments of its crossing region; ``pieces[e][K]`` the segments
    of the next state that segment K's rope lies in; ``out[e]`` whether the operation
    is outranked for its edit; and ``unit``, the realizability's fixed point."""

    options: list = field(default_factory=list)
    region: list = field(default_factory=list)
    pieces: list = field(default_factory=list)
    out: list = field(default_factory=list)
    unit: int = 1


class Late(Exception):
    """The dynamic program ran past its deadline."""


#: why a ranking by the dynamic program gave no plan: the command's time limit
LATE = "the dynamic program ran past the time limit (--time-limit)"


#: the transitions grounded in one program by :func:`read_weights`: the network's
#: weights are read part by part, so that its memory stays that of one part
CHUNK_EDGES = 1000

#: where the weights' parts may be ground by other processes (``executor``), a step
#: of at least this many transitions is cut into parts ground at once
SPLIT_EDGES = 200

#: ... if the network has at least this many transitions, or the executor's
#: processes are already at work (starting them costs about a second)
SEND_EDGES = 3000

#: a network of more transitions than this is ranked round by round of new grasps,
#: its weights read only where a round's plans reach (:class:`Reached`); a smaller
#: one is read whole at once (:func:`read_weights`), one program where the rounds
#: would ground one a step
LAZY_EDGES = 1000


def read_weights(net: Network, encoding: Encoding, fixed, max_crossings: int,
                 grasped=(), deadline: float | None = None, executor: Executor = SERIAL):
    """The :class:`Weights` of ``net`` with the segments ``grasped`` of its initial
    state held, from ground programs of at most :data:`CHUNK_EDGES` transitions each
    (in the order of the steps, the segments a grasp may be held on carried from one
    to the next as ``may_hold/2`` facts); or a string saying why they cannot be read
    (a weight that is not a fact).  The transitions leaving the states of one step
    need only what the steps before it carried, so where ``executor`` runs calls
    elsewhere a large step's parts are ground at once, one a process
    (:func:`_waves`).  Past ``deadline``, checked between parts, it raises
    :class:`Late`."""
    E = len(net.edges)
    w = Weights([None] * E, [set() for _ in range(E)], [{} for _ in range(E)],
                [False] * E)
    graded = [False] * E
    options: list = [[] for _ in range(E)]
    outranked: set = set()
    #: the may_hold/2 facts of each state, as the parts ground so far derived them
    may_hold: dict[int, set] = {}
    start = [f"grasped({k})." for k in grasped]
    send = executor.parallel and (E >= SEND_EDGES or executor.started)
    run = executor.each if send else SERIAL.each
    for wave in _waves(net, executor.jobs if send else 1):
        if deadline is not None and time.perf_counter() > deadline:
            raise Late
        jobs = [_part_job(net, part, encoding, fixed, max_crossings, start, may_hold)
                for part in wave]
        for texts in run(weigh_part, jobs):
            fault = _read_part(texts, may_hold, w, graded, options, outranked)
            if fault is not None:
                return fault
    _settle(net, w, range(E), graded, options, outranked)
    return w


def _settle(net: Network, w: Weights, es, graded, options, outranked: set) -> None:
    """Set ``w.out`` and ``w.options`` of the transitions ``es`` from what
    :func:`_read_part` read: whether each is outranked, and its grasp sets, highest
    value first, if the table grades it."""
    for e in es:
        u, m, _ = net.edges[e]
        w.out[e] = (u, m.term) in outranked
        if graded[e]:
            w.options[e] = sorted(options[e], key=lambda o: (-o[1], o[0]))


def _waves(net: Network, jobs: int) -> list[list[list[int]]]:
    """The transitions in the order of their steps, as waves of parts: the parts of
    one wave are independent (each leaves states of one step, whose ``may_hold`` the
    waves before it gave), so they may be ground at once.  With ``jobs`` > 1 a step
    of at least :data:`SPLIT_EDGES` transitions is a wave of a multiple of ``jobs``
    parts; the other steps join the steps beside them in parts of at most
    :data:`CHUNK_EDGES`, each a wave of its own (a part that holds two steps derives
    the later one's ``may_hold`` itself)."""
    by_step: dict[int, list] = {}
    for e, (u, _, _) in enumerate(net.edges):
        by_step.setdefault(net.nodes[u][1], []).append(e)
    waves: list = []
    joined: list = []
    for step in sorted(by_step):
        es = by_step[step]
        if jobs > 1 and len(es) >= SPLIT_EDGES:
            if joined:
                waves.append([joined])
                joined = []
            k = jobs * -(-len(es) // CHUNK_EDGES)
            size = -(-len(es) // k)
            waves.append([es[i:i + size] for i in range(0, len(es), size)])
            continue
        if joined and len(joined) + len(es) > CHUNK_EDGES:
            waves.append([joined])
            joined = []
        joined = joined + es
        while len(joined) > CHUNK_EDGES:
            waves.append([joined[:CHUNK_EDGES]])
            joined = joined[CHUNK_EDGES:]
    if joined:
        waves.append([joined])
    return waves


@dataclass(frozen=True)
class PartJob:
    """One part of a network's weights to ground (:func:`weigh_part`), small to send:
    its facts as text, the states it leaves, its transitions and the states they
    reach."""

    encoding: Encoding
    facts: str
    sources: tuple
    edges: tuple
    targets: frozenset


def _part_job(net: Network, part: list, encoding: Encoding, fixed, max_crossings,
              start: list, may_hold: dict) -> PartJob:
    """The :class:`PartJob` of the transitions ``part``, with the ``may_hold/2`` facts
    known for the states they leave."""
    facts = fixed_facts(fixed) + [f"max_len({2 * max_crossings}).", f"query({net.N_t})."]
    facts += start
    sources = sorted({net.edges[e][0] for e in part})
    for i in sources:
        facts.extend(may_hold.get(i, ()))
        state_facts(i, net.nodes[i][0], facts)
        facts.append(f"node({i},{net.nodes[i][1]}).")
    for e in part:
        u, m, v = net.edges[e]
        facts.append(f"transition({e},{u},{v}).")
        facts.append(f"applied({e},{m.term}).")
    return PartJob(encoding, "\n".join(facts), tuple(sources), tuple(part),
                   frozenset(net.edges[e][2] for e in part))


def weigh_part(job: PartJob) -> dict:
    """Ground one part of a network's weights (plan/edges.lp and the files it reads)
    and give the text of its atoms of each of :data:`READ`, the first that is not a
    fact, and the ``may_hold/2`` atoms of the states its transitions reach.  This is
    what a worker runs."""
    ctl = control()
    job.encoding.add_to(ctl, plan="network")
    ctl.add("base", [], job.facts)
    n = clingo.Number
    parts = [("base", [])]
    for i in job.sources:
        parts += [(p, [n(i)]) for p in ("state", "step", "region", "tiebreak")]
    for e in job.edges:
        parts += [("edit", [n(e)]), ("grasps", [n(e)]), ("edge_options", [n(e)]),
                  ("options", [clingo.Function("x", [n(e)])])]
    ground(ctl, parts)
    out: dict = {"loose": None}
    for name, arity in READ:
        out[name], loose = atom_texts(ctl, name, arity)
        if loose is not None and out["loose"] is None:
            out["loose"] = f"{name}/{arity} is not a fact: {loose}"
    out["may_hold"] = [text for text in atom_texts(ctl, "may_hold", 2)[0]  # may_hold(S,K)
                       if int(text[9:text.index(",")]) in job.targets]
    return out


def _read_part(texts: dict, may_hold: dict, w: Weights, graded, options,
               outranked) -> str | None:
    """Read the weights of one part's transitions from their atoms' ``texts``
    (:func:`weigh_part`) into ``w``, ``graded``, ``options`` and ``outranked``, and the
    ``may_hold/2`` facts of the states they reach into ``may_hold``."""
    if texts["loose"] is not None:
        return texts["loose"]
    for name, arity in READ:
        for text in texts[name]:
            text = text[len(name) + 1:-1]
            if name == "edge_piece":
                e, k_, j = text.split(",")
                w.pieces[int(e)].setdefault(int(k_), []).append(int(j))
            elif name == "realizability_unit":
                w.unit = int(text)
            elif name == "outranked":
                u, op = text.split(",", 1)
                outranked.add((int(u), op))
            elif text.startswith("x("):  # a state's own options(s) part is not ground
                e_text, rest = text[2:].split(")", 1)
                e = int(e_text)
                if name == "graded":
                    graded[e] = True
                elif name == "role":
                    w.region[e].add(int(rest[1:].split(",", 1)[0]))
                else:
                    term, value = rest[1:].rsplit(",", 1)
                    args = term[term.index("(") + 1:-1].split(",")
                    moved = frozenset(int(x) for x in args[0::3])
                    options[e].append((term, int(value), moved))
    for text in texts["may_hold"]:
        may_hold.setdefault(int(text[9:text.index(",")]), set()).add(f"{text}.")
    return None


class Unread(Exception):
    """A weight that is not a fact (its reason as the message)."""


class Reached:
    """The weights of a network, read as the dynamic program reaches its states.

    The transitions out of a network state are ground (:func:`weigh_part`) when a
    layer of the dynamic program first holds a product state of it, all of that
    layer's new states at once (in parts, on ``executor`` where there are many).  A
    grasp may then be held on any segment of the state it leaves: ``may_hold/2`` is
    given for every segment, so a transition's weights do not depend on which other
    transitions were read (edges.lp), and the pieces of every segment are read.
    ``edges`` is :func:`_edges`'s table of the states read; ``w`` their weights."""

    def __init__(self, net: Network, encoding: Encoding, fixed, max_crossings: int,
                 grasped=(), k: int = 1, deadline: float | None = None,
                 executor: Executor = SERIAL):
        E = len(net.edges)
        self.net, self.k, self.deadline, self.executor = net, k, deadline, executor
        self.encoding, self.fixed, self.max_crossings = encoding, fixed, max_crossings
        self.start = [f"grasped({k_})." for k_ in grasped]
        self.w = Weights([None] * E, [set() for _ in range(E)], [{} for _ in range(E)],
                         [False] * E)
        self.out_of: dict = {}
        for e, (u, _, _) in enumerate(net.edges):
            self.out_of.setdefault(u, []).append(e)
        self.read: set = set()
        self.edges: dict = {}
        self.prepare({0})  # the realizability's unit comes with the first part

    def prepare(self, states) -> None:
        """Read the weights of the transitions out of ``states`` not read yet.
        Raises :class:`Unread` on a weight that is not a fact, :class:`Late` past
        the deadline."""
        new = sorted(u for u in states if u not in self.read)
        self.read.update(new)
        es = [e for u in new for e in self.out_of.get(u, ())]
        if not es:
            return
        if self.deadline is not None and time.perf_counter() > self.deadline:
            raise Late
        net, ex = self.net, self.executor
        send = ex.parallel and (len(es) >= SPLIT_EDGES or ex.started)
        parts = ex.jobs * -(-len(es) // CHUNK_EDGES) if send else -(-len(es) // CHUNK_EDGES)
        size = -(-len(es) // parts)
        every = {u: {f"may_hold({u},{j})." for j in range(len(net.nodes[u][0]) + 1)}
                 for u in new}
        jobs = [_part_job(net, es[i:i + size], self.encoding, self.fixed,
                          self.max_crossings, self.start, every)
                for i in range(0, len(es), size)]
        # what _read_part reads, of these transitions only
        graded: dict = defaultdict(bool)
        options: dict = defaultdict(list)
        outranked: set = set()
        for texts in (ex.each if send else SERIAL.each)(weigh_part, jobs):
            fault = _read_part(texts, {}, self.w, graded, options, outranked)
            if fault is not None:
                raise Unread(fault)
        _settle(net, self.w, es, graded, options, outranked)
        self.edges.update(_edges(net, self.w, self.k, es))


def best_paths(net: Network, w: Weights, grasped=(), manipulators: int | None = None,
               k: int = 1, deadline: float | None = None, reached: "Reached | None" = None,
               most: int | None = None) -> list[tuple[tuple, list]]:
    """The ``k`` best plans of ``net`` by plan/criteria.lp's levels, each as ``(cost,
    steps)``: ``cost`` as clingo gives it (N_t, N_c, unit minus the realizability,
    max N_m less one) and ``steps`` the ``(transition, grasp set or None)`` of each
    step.  Plans are told apart by their operations and grasp sets, as
    :func:`.horizon.ranked` excludes them; of the ways to hold grasps, each plan has
    its best.

    max N_m is a maximum, so it is found as a bound: for each number of manipulators
    M, the best plans by (N_c, realizability) with at most M at once
    (:func:`_capped_paths`); a plan's cost is its best over M of (N_c, realizability, M).
    M grows until its ``k`` best are as good as with the most manipulators allowed
    (the limit; without one, every grasp that can be held still is held, which
    never costs a new grasp).  Past ``deadline`` (a :func:`time.perf_counter` time),
    checked at every step, it raises :class:`Late`.

    With ``most``, only plans of at most ``most`` new grasps (N_c) are looked for: a
    label past it is dropped.  With ``reached`` (:class:`Reached`), the weights of the
    transitions out of a network state are read when a product state first reaches
    it, so that the states no plan of at most ``most`` new grasps passes through are
    never ground."""
    edges = reached.edges if reached is not None else _edges(net, w, k)
    prepare = reached.prepare if reached is not None else None
    within = None if most is None else (most, 0)  # at most ``most`` new grasps
    # one manipulator first: it holds nothing still beyond a step's own grasps, so its
    # product states stay few, and its k-th best bounds the k-th best of the most
    # allowed (its k plans are plans there too, each at no more cost), whose product
    # states (every grasp held still, carried along) would otherwise grow by the step
    one = _capped_paths(net, w, edges, grasped, 1, k, deadline, within, prepare) \
        if manipulators is None or manipulators > 1 else None
    top = _capped_paths(net, w, edges, grasped, manipulators, k, deadline,
                        _tighter(_kth_cost(one, k), within), prepare)
    # with fewer manipulators a plan is no better: one worse than the k-th best of
    # the most allowed is never among the k best
    bound = _tighter(_kth_cost(top, k), within)
    best: dict = {}  # by plan: its (transition, grasp set) steps
    for cap in itertools.count(1):
        if manipulators is not None and cap > manipulators:
            break
        at = top if cap == manipulators else one if cap == 1 else \
            _capped_paths(net, w, edges, grasped, cap, k, deadline, bound, prepare)
        for lab in at:
            cost = (net.N_t, lab[0], w.unit + lab[1], max(0, cap - 1))
            steps = _steps(lab)
            if steps not in best or cost < best[steps]:
                best[steps] = cost
        if [x[:2] for x in at] == [x[:2] for x in top]:
            break  # every plan of the k best is as good as it gets with M = cap
    plans = [(cost, [_step_key(net, e, j) for e, j in steps], steps)
             for steps, cost in best.items()]
    plans.sort(key=lambda p: p[:2])  # equally good: the first by operations, step by step
    return [(cost, [(e, None if j is None else clingo.parse_term(w.options[e][j][0]))
                    for e, j in steps]) for cost, _, steps in plans[:k]]


def _tighter(a: tuple | None, b: tuple | None) -> tuple | None:
    """The tighter of two bounds on (N_c, -realizability) (None: no bound)."""
    return b if a is None else a if b is None else min(a, b)


def _kth_cost(labels: list | None, k: int) -> tuple | None:
    """The (N_c, -realizability) of the ``k``-th best of :func:`_capped_paths`'s
    ``labels``, a bound on what the ``k`` best may cost; None with fewer than ``k``."""
    return labels[-1][:2] if labels is not None and len(labels) == k else None


def _steps(lab: tuple) -> tuple:
    """The ``(transition, grasp set index)`` of each step of a label's plan."""
    steps = []
    while lab[4] is not None:
        lab, e, j = lab[4]
        steps.append((e, j))
    return tuple(reversed(steps))


def _step_key(net: Network, e: int, j) -> tuple:
    """How a step is ordered among equally good ones: its operation's type rank and
    name (as :func:`.over_network.simplest_plan` orders them), then its grasp set's
    place in the table (highest value first)."""
    m = net.edges[e][1]
    return (m.rank, m.name, -1 if j is None else j)


def _edges(net: Network, w: Weights, k: int, es=None) -> dict:
    """The transitions out of each network state that a plan may take (not
    outranked, and performed by some grasp set if graded), each as ``(e, target,
    whether the target is a last state, crossing region, grasp sets as (index,
    value, segments moved), pieces, whether every segment has one piece, the
    operation's order)``.  Of the grasp sets that move the same segments, the ``k``
    of the highest values: any other is a plan that ``k`` others
    beat or tie, whatever follows.  ``es``: those transitions only (default all)."""
    step_of = [t for _, t in net.nodes]
    out: dict = {}
    for e in range(len(net.edges)) if es is None else es:
        u, _, v = net.edges[e]
        opts = w.options[e]
        if w.out[e] or (opts is not None and not opts):
            continue  # outranked, or graded with no grasp set that performs it
        if opts is None:
            choices = [(None, None, frozenset())]
        else:
            per: dict = {}
            choices = []
            for j, (_, value, moved) in enumerate(opts):  # highest value first
                per[moved] = per.get(moved, 0) + 1
                if per[moved] <= k:
                    choices.append((j, value, moved))
        pieces = w.pieces[e]
        out.setdefault(u, []).append((e, v, step_of[v] == net.N_t, frozenset(w.region[e]),
                                      choices, pieces,
                                      all(len(p) == 1 for p in pieces.values()),
                                      _step_key(net, e, None)[:2]))
    return out


def _capped_paths(net: Network, w: Weights, edges: dict, grasped, cap: int | None,
                  k: int, deadline: float | None = None, bound: tuple | None = None,
                  prepare=None) -> list:
    """The ``k`` best plans by (N_c, realizability) with at most ``cap`` manipulators
    at once (``None``: no bound; every grasp that can be held still is), as labels
    ``(N_c, -realizability, order, plan, back)``, best first, one per plan: ``order``
    places its path among equally good ones (:func:`_ordered`), ``plan`` names its
    operations and grasp sets (a number, the same for the same plan within a step),
    ``back`` is ``(label before,
    transition, grasp set index)``.

    A product state is the network state with the segments held; it keeps its ``k``
    best labels of different plans.  A grasp held still during a step need not be
    used at the next (grasps.lp's rule that it is only removes plans that tie with
    the same plan letting go at once), so holding more never costs a new grasp, and
    a product state is dropped when another of the same network state holds a
    superset with ``k`` labels of other plans at least as good (:func:`_undominated`).
    A label worse than ``bound`` (N_c, -realizability) is dropped: N_c only grows
    along a plan and the realizability only falls.  ``prepare(states)``, if given,
    is called with the network states of each layer before ``edges`` is read for
    them (:meth:`Reached.prepare`)."""
    layer = {(0, frozenset(grasped)): [(0, -w.unit, 0, 0, None)]}
    if cap is not None and len(grasped) > cap:
        layer = {}
    keep = _keep_one if k == 1 else _keep_all
    numbers = itertools.count(1)
    for t in range(net.N_t):
        if deadline is not None and time.perf_counter() > deadline:
            raise Late
        if prepare is not None:
            prepare({u for u, _ in layer})
        nxt: dict = {}
        intern: dict = {}  # plans by (plan at the step before, transition, grasp set)
        for (u, held), labels in layer.items():
            for e, v, last, region, choices, pieces, single, order in edges.get(u, ()):
                for j, value, moved in choices:
                    if cap is not None and len(moved) > cap:
                        continue
                    new = len(moved - held)
                    step_labels = []
                    for lab in labels:
                        R = lab[1] if value is None else -((-lab[1]) * value // 100)
                        if bound is not None and (lab[0] + new, R) > bound:
                            continue
                        key = (lab[3], e, j)
                        sig = intern.get(key)
                        if sig is None:
                            sig = intern[key] = next(numbers)
                        ok = (lab[2], *order, -1 if j is None else j)
                        step_labels.append((lab[0] + new, R, ok, sig, (lab, e, j)))
                    if not step_labels:
                        continue
                    if last:  # nothing is held still into the last state
                        keep(nxt, (v, _NONE), step_labels, k)
                        continue
                    free = held - moved - region
                    if cap is None:
                        holds = (free,)
                    elif not free or cap == len(moved):
                        holds = ((),)   # nothing to hold still, or no hand to spare
                    else:
                        holds = _subsets(sorted(free), cap - len(moved))
                    for extra in holds:
                        grasping = moved.union(extra)
                        if single and grasping <= pieces.keys():
                            targets = [frozenset(pieces[x][0] for x in grasping)]
                        else:
                            targets = _carries(grasping, pieces)
                        for after in targets:
                            keep(nxt, (v, after), step_labels, k)
        layer = _undominated(_ordered(nxt), k)
    return _distinct(layer, k)


def _ordered(layer: dict) -> dict:
    """``layer`` with each label's order (its path's, step by step: the order before
    and the step's) replaced by its place among the layer's, so that orders compare
    as numbers at the next step."""
    oks = sorted({lab[2] for labels in layer.values() for lab in labels})
    place = {ok: i for i, ok in enumerate(oks)}
    return {key: [(lab[0], lab[1], place[lab[2]], lab[3], lab[4]) for lab in labels]
            for key, labels in layer.items()}


def _distinct(layer: dict, k: int) -> list:
    """The ``k`` best labels of different plans among a layer's."""
    seen, out = set(), []
    for lab in sorted((lab for labels in layer.values() for lab in labels), key=_rank):
        if lab[3] not in seen:
            seen.add(lab[3])
            out.append(lab)
            if len(out) == k:
                break
    return out


_NONE: frozenset = frozenset()


def _subsets(xs: list, most: int):
    """The subsets of ``xs`` of at most ``most`` elements."""
    for r in range(min(len(xs), most) + 1):
        yield from itertools.combinations(xs, r)


def _carries(grasping: frozenset, pieces: dict):
    """Every set of segments the grasps on ``grasping`` can go to with their rope
    (one piece each; none if one of them has no piece)."""
    ks = sorted(grasping)
    seen = set()
    for combo in itertools.product(*(pieces.get(x, ()) for x in ks)):
        after = frozenset(combo)
        if after not in seen:
            seen.add(after)
            yield after


def _keep_one(layer: dict, key: tuple, labels: list, k: int) -> None:
    """:func:`_keep_all` for ``k`` = 1: the best label."""
    lab = labels[0]
    old = layer.get(key)
    if old is None or lab[:3] < old[0][:3]:
        layer[key] = [lab]


def _keep_all(layer: dict, key: tuple, labels: list, k: int) -> None:
    """Keep in ``layer[key]`` the ``k`` best labels of a product state, one per plan,
    best first."""
    bucket = layer.setdefault(key, [])
    for lab in labels:
        key = lab[:3]
        same = next((i for i, old in enumerate(bucket) if old[3] == lab[3]), None)
        if same is not None:
            if bucket[same][:3] <= key:
                continue
            del bucket[same]
        elif len(bucket) >= k and bucket[-1][:3] <= key:
            continue
        bisect.insort(bucket, lab, key=_rank)
        del bucket[k:]


def _rank(lab: tuple) -> tuple:
    """A label's place: N_c, then realizability, then the order of its path."""
    return lab[:3]


def _undominated(layer: dict, k: int) -> dict:
    """``layer`` without what another product state of the same network state
    dominates: one that holds a superset holds, for each label dropped, ``k`` labels
    of other plans at least as good (whatever
    follows the one follows the other, at no more cost).

    A network state can have thousands of product states (one per set of segments
    held), so the supersets are not looked for pair by pair: the labels of a network
    state are numbered in the order of their rank, and for each segment a bit mask
    says which labels' product states hold it; the labels of the supersets of a
    held set, at least as good as a label, are then an AND of masks."""
    by_node: dict = {}
    for key in layer:
        by_node.setdefault(key[0], []).append(key)
    out = {}
    for keys in by_node.values():
        if len(keys) == 1:
            out[keys[0]] = layer[keys[0]]
            continue
        out.update(_undominated_at(keys, layer, k))
    return out


def _undominated_at(keys: list, layer: dict, k: int) -> dict:
    """:func:`_undominated` for the product states ``keys`` of one network state."""
    labels = [(lab, i) for i, key in enumerate(keys) for lab in layer[key]]
    order = sorted(range(len(labels)), key=lambda j: _rank(labels[j][0]))
    place = [0] * len(labels)  # a label's place in the rank order
    holding: dict = {}  # segment -> the labels (bits by place) whose state holds it
    own = [0] * len(keys)  # a product state's own labels
    of_plan: dict = {}  # plan -> its labels (one plan holds many sets of segments)
    for p, j in enumerate(order):
        place[j] = p
        lab, i = labels[j]
        own[i] |= 1 << p
        of_plan[lab[3]] = of_plan.get(lab[3], 0) | 1 << p
        for x in keys[i][1]:
            holding[x] = holding.get(x, 0) | 1 << p
    # upto[p]: the labels ranked no worse than the one at place p
    upto = [0] * len(order)
    last = len(order) - 1
    for p in range(last, -1, -1):
        if p < last and _rank(labels[order[p]][0]) == _rank(labels[order[p + 1]][0]):
            upto[p] = upto[p + 1]
        else:
            upto[p] = (1 << (p + 1)) - 1
    every = (1 << len(labels)) - 1
    out = {}
    j = 0
    for i, b in enumerate(keys):
        supers = every & ~own[i]  # labels of the other states holding all b holds
        for x in b[1]:
            supers &= holding.get(x, 0)
        kept = []
        for lab in layer[b]:
            # the labels of other plans, as good, in the states holding a superset
            better = supers & upto[place[j]] & ~of_plan[lab[3]]
            j += 1
            plans = 0
            while better and plans < k:  # one plan at a time, all its labels at once
                low = better & -better
                better &= ~of_plan[labels[order[low.bit_length() - 1]][0][3]]
                plans += 1
            if plans < k:
                kept.append(lab)
        if kept:
            out[b] = kept
    return out


def rank_by_paths(net: Network, encoding: Encoding, fixed, max_crossings: int,
                  grasped=(), manipulators: int | None = None, plans: int = 1,
                  deadline: float | None = None, executor: Executor = SERIAL):
    """Up to ``plans`` best plans of ``net``, each checked by clingo over its own
    states, as :func:`.horizon.ranked` gives them: ``(states, Plan, GraspModel,
    cost)``.  ``(None, reason)`` when the method does not follow from the rule files.
    ``executor`` may ground the network's weights in parts (:func:`read_weights`)."""
    why = follows(encoding)
    if why is not None:
        return None, why
    # a large network by rounds of the fewest new grasps: the plans of at most n new
    # grasps (N_c) pass through few of its states, and only theirs are ground
    # (Reached); a plan beyond n is worse than any within it, so the first n with
    # ``plans`` plans gives the best.  A step takes at most two new grasps (a grasp
    # set moves one segment or two), and the last round bounds nothing: it comes
    # once a round has reached half the network's states (with no plan within the
    # manipulators, a round after another would go through them all).
    found = []
    try:
        if len(net.edges) <= LAZY_EDGES:
            w = read_weights(net, encoding, fixed, max_crossings, grasped,
                             executor=executor)
            if isinstance(w, str):
                return None, w
            best = best_paths(net, w, grasped, manipulators, plans, deadline)
        else:
            reached = Reached(net, encoding, fixed, max_crossings, grasped, plans,
                              deadline, executor)
            most, n = 2 * net.N_t, 0
            while True:
                best = best_paths(net, reached.w, grasped, manipulators, plans, deadline,
                                  reached, None if n >= most else n)
                if len(best) >= plans or n >= most:
                    break
                # once a round has reached half the states, the next bounds nothing
                n = most if 2 * len(reached.read) >= len(net.nodes) else n + 1
    except Late:
        return None, LATE
    except Unread as e:
        return None, str(e)
    for cost, steps in best:
        checked = _check(net, steps, encoding, fixed, max_crossings, grasped,
                         manipulators)
        if checked is None or checked[3] != cost:
            got = "no model" if checked is None else f"cost {checked[3]}"
            return None, (f"the dynamic program's plan of cost {cost} was graded {got} "
                          "by clingo")
        found.append(checked)
    return found, None


def _check(net: Network, steps: list, encoding: Encoding, fixed, max_crossings: int,
           grasped, manipulators):
    """The plan of ``steps`` graded by plan/network.lp over its own states (every
    operation between two of its states kept, so that a step names the others making
    it), its operations and grasp sets assumed: clingo's optimum, as
    ``(states, Plan, GraspModel, cost)``, or ``None`` with no model."""
    path = [0] + [net.edges[e][2] for e, _ in steps]
    index = {u: i for i, u in enumerate(path)}
    nodes = [(net.nodes[u][0], i) for i, u in enumerate(path)]
    edges = [(index[a], m, index[b]) for a, m, b in net.edges
             if a in index and b in index and index[b] == index[a] + 1]
    sub = Network(nodes, edges, net.N_t)
    ctl, read, query = network_program(sub, encoding, fixed, max_crossings, grasped,
                                       manipulators)
    n = clingo.Number
    assume = []
    for i, (e, use) in enumerate(steps):
        assume.append(clingo.Function("do", [n(i), clingo.parse_term(net.edges[e][1].term)]))
        if use is not None:
            assume.append(clingo.Function("use", [n(i), use]))
    lits = []
    for sym in assume:
        atom = ctl.symbolic_atoms[sym]
        if atom is None:
            return None
        lits.append(atom.literal)
    ctl.configuration.solve.opt_mode = "opt"
    best: list = []
    ctl.solve(assumptions=lits,
              on_model=lambda m: best.append((m.symbols(shown=True), tuple(m.cost))))
    if not best:
        return None
    symbols, cost = best[-1]
    gm = GraspModel(proven=True)
    states, plan = read(symbols, gm)
    return states, plan, gm, cost


def rank(net: Network, encoding: Encoding, task, limits, *, plans: int,
         deadline: float | None = None, tick=None, ranking: str = "auto",
         executor: Executor = SERIAL):
    """Up to ``plans`` plans of ``task`` through ``net``, best first, as
    :func:`.over_network.rank` gives them (plans, whether a time limit stopped the
    ranking, seconds), the seconds with ``"ranking"``: how the plans were proven,
    ``"dynamic program"`` or ``"#minimize"``, and ``"why"`` the dynamic program was
    not used, when it was not asked for (``ranking="minimize"``) or does not follow.

    ``deadline`` bounds ``#minimize`` (``--rank-time``, and the command's limit).  The
    dynamic program, whose time grows with the network and not with its plans, is
    bounded by the command's limit alone (``limits.until``, ``--time-limit``): past
    it, no plan is ranked (the planner gives the plan of crossing states alone),
    rather than ground ``#minimize``'s program of the whole network with no time left
    to solve it.  ``executor`` may ground the dynamic program's weights in parts."""
    why = "--ranking minimize"
    if ranking != "minimize":
        t0 = time.perf_counter()
        grasped = grasped_segments(task.initial.renumbered(), task.grasped)
        found, why = rank_by_paths(net, encoding, task.fixed, limits.max_crossings,
                                   grasped, limits.manipulators, plans, limits.until,
                                   executor)
        seconds = {"ground": 0.0, "solve": time.perf_counter() - t0,
                   "ranking": "dynamic program"}
        if found is not None:
            return [(p, gm, cost) for (_, p, gm, cost) in found], False, seconds
        if why == LATE:
            return [], True, {**seconds, "why": why}
    found, stopped, times = rank_by_minimize(net, encoding, task, limits, plans=plans,
                                             deadline=deadline, tick=tick)
    return found, stopped, {**times, "ranking": "#minimize", "why": why}
