"""State transition networks (docs/model.md section 4, paper Fig. 5 and 6).

Breadth-first from a state: each level is one batch for clingo
(:func:`knotasp.rules.successors.successors`).  Nodes are states up to identity
(renumbering and flip); a transition is a distinct (source, type, target), so the
graph is a :class:`networkx.MultiDiGraph` keyed by the operation type, and each
edge lists the operations that make it.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from json.encoder import encode_basestring_ascii

import networkx as nx

from ..errors import KnotaspInputError
from ..model.state import State
from ..rules.bound import ops_for
from ..rules.encoding import Encoding
from ..rules.executor import SERIAL, Call, Executor, target
from ..rules.successors import CallSizer, no_cyclic_gc
from ..words import count

#: most states per clingo call (fewer when their ground atoms add up to a call's,
#: successors.CALL_ATOMS); large levels are split so memory stays flat
BATCH = 2000


def network(start: State, encoding: Encoding, *, fixed=(), max_crossings: int | None = None,
            depth: int | None = None,
            progress: Callable[[int, int], None] | None = None,
            executor: Executor = SERIAL) -> nx.MultiDiGraph:
    """The network of states reachable from ``start``.

    Node ``i`` (0 = ``start``) has attributes ``state`` (in the orientation it was
    first reached in) and ``crossings``; edge ``(u, v, type)`` has ``kind``,
    ``operations`` (names in the source's numbering) and ``flipped``: for each
    operation, whether its result is the stored state ``v`` turned over (the same
    state, every layer the other way), as happens when ``v`` was first reached in the
    other orientation.  With crossing operations, ``max_crossings`` or ``depth`` (the
    most operations from ``start``) bounds the states kept.  ``executor``
    (:mod:`knotasp.rules.executor`) runs the rules' calls: the network is the same
    wherever they run.
    """
    if "crossing" in encoding.kinds and max_crossings is None and depth is None:
        raise KnotaspInputError("crossing operations make the network infinite: give "
                                "--max-crossings N or --depth K", kind="usage")
    with no_cyclic_gc():
        return _breadth_first(start, encoding, fixed, max_crossings, progress, depth,
                              executor)




def _breadth_first(start, encoding, fixed, max_crossings, progress, depth=None,
                   executor: Executor = SERIAL) -> nx.MultiDiGraph:
    ids: dict[tuple, int] = {start.key(): 0}
    states = [start]
    # first[v]: the first layer of state v as stored (its orientation)
    first = [start.passages[0].layer if start.passages else None]
    # the transitions go into the graph as they are found (node attributes at the
    # end): edge (u, v, type) holds the names of its operations and, for each one,
    # whether its result is the stored state v flipped.  Names are interned: the
    # same name recurs on many edges of a large network.
    g = nx.MultiDiGraph()
    g.add_node(0)
    names: dict[str, str] = {}
    frontier = [0]
    sizer = CallSizer()
    level = 0
    while frontier and (depth is None or level < depth):
        level += 1
        nxt = []
        # the chunks' calls go to the executor as it takes them (one at a time in
        # this process, so that each chunk is sized by what the calls before it
        # grounded; in parallel, a level goes out in at least two chunks per job),
        # and each chunk's moves are taken in order once its calls are back
        most = executor.share(len(frontier), BATCH)
        chunks = _chunks(frontier, states, encoding, fixed, max_crossings, sizer,
                         min(BATCH, most))
        items = ((call, (chunk, us, k == len(calls) - 1))
                 for chunk, calls in chunks for k, (call, us) in enumerate(calls))
        found: dict = {}
        for (call, (chunk, us, last)), (moves, work) in executor.imap(items):
            sizer.record(call.encoding, len(us), work["atoms"])
            found.update(zip(us, moves))
            if last:
                for u in chunk:
                    for m in found.pop(u):
                        key, name, ty, kind, layer = m
                        v = ids.get(key)
                        if v is None:
                            v = ids[key] = len(states)
                            states.append(target(m))
                            first.append(layer)
                            nxt.append(v)
                        # the result is the stored state turned over when its first
                        # layer differs (both are numbered by first appearance)
                        flipped = layer is not None and layer != first[v]
                        name = names.setdefault(name, name)
                        ty = names.setdefault(ty, ty)
                        e = g.succ[u].get(v, {}).get(ty)
                        if e is None:
                            g.add_edge(u, v, ty, type=ty, kind=names.setdefault(kind, kind),
                                       operations=[name], flipped=[flipped])
                        elif name not in e["operations"]:
                            e["operations"].append(name)
                            e["flipped"].append(flipped)
        if progress:
            progress(len(states), g.number_of_edges())
        frontier = nxt
    g.add_nodes_from((v, {"state": s, "crossings": s.n}) for v, s in enumerate(states))
    return g


def _chunks(frontier, states, encoding, fixed, max_crossings, sizer: CallSizer,
            most: int = BATCH):
    """A level's states in chunks of about one clingo call's worth of ground atoms
    each (so that memory stays flat), in breadth-first order, so that states keep
    their numbers; each sized when it is asked for, of at most ``most`` states.  Each chunk is ``(states,
    [(Call, states), ...])``: one call per set of operation files.  With a crossing
    bound, a state at the bound needs no crossing operation, and no operation whose
    result is past the bound is read back (the rules still match it): both only save
    work, the network is the same."""
    c = 0
    while c < len(frontier):
        chunk, budget = [], sizer.atoms
        groups: dict = {}
        while c < len(frontier) and budget > 0 and len(chunk) < most:
            u = frontier[c]
            enc, test = encoding, False
            if max_crossings is not None:
                enc, test = ops_for(encoding, states[u].n, 0, max_crossings)
            per = sizer.per_state(enc)
            budget -= sizer.atoms / sizer.first if per is None else per
            groups.setdefault((enc, test), []).append(u)
            chunk.append(u)
            c += 1
        calls = []
        for (enc, test), us in groups.items():
            options = (("window", tuple([(0, max_crossings)] * len(us))),) if test else ()
            calls.append((Call(tuple(states[u] for u in us), enc, tuple(fixed), options,
                                want="edges"), us))
        yield chunk, calls


def find_state(g: nx.MultiDiGraph, state: State) -> int | None:
    """The node of ``state`` in ``g``, or None."""
    k = state.key()
    for v, s in g.nodes(data="state"):
        if s.key() == k:
            return v
    return None


def _json_states(g):
    for v, d in g.nodes(data=True):
        yield {"id": v + 1, "notation": d["state"].notation(), "crossings": d["crossings"]}


def _json_transitions(g):
    for u, v, d in g.edges(data=True):
        yield {"source": u + 1, "target": v + 1, "type": d["type"], "kind": d["kind"],
               "operations": d["operations"], "flipped": d["flipped"]}


def write_json(g: nx.MultiDiGraph, out) -> None:
    """Write :func:`to_json` of ``g`` to the text stream ``out`` as ``json.dumps(...,
    indent=2)`` would, one state or transition at a time: a network of 600 000
    transitions is not held as text (or as dicts) all at once."""
    out.write("{")
    for i, (key, items) in enumerate((("states", _json_states(g)),
                                      ("transitions", _json_transitions(g)))):
        out.write(("," if i else "") + f'\n  "{key}": [')
        first = True
        for item in items:
            out.write(("\n    " if first else ",\n    ") + _indented(item, "    "))
            first = False
        out.write("]" if first else "\n  ]")
    out.write("\n}\n")


def _indented(value, pad: str) -> str:
    """``json.dumps(value, indent=2)`` of a dict or list, its lines after the first
    indented by ``pad``.  json formats with an indent in pure Python, several times
    slower than this for the flat items of a network (a test checks that both are
    the same text)."""
    if isinstance(value, dict):
        if not value:
            return "{}"
        inner = pad + "  "
        return ("{\n" + ",\n".join(f"{inner}{_scalar(k)}: {_indented(v, inner)}"
                                    for k, v in value.items()) + "\n" + pad + "}")
    if isinstance(value, list):
        if not value:
            return "[]"
        inner = pad + "  "
        return "[\n" + ",\n".join(inner + _indented(v, inner) for v in value) + "\n" + pad + "]"
    return _scalar(value)


def _scalar(value) -> str:
    if value is True:
        return "true"
    if value is False:
        return "false"
    if isinstance(value, str):
        return encode_basestring_ascii(value)
    if type(value) is int:
        return int.__repr__(value)
    return json.dumps(value)


def to_json(g: nx.MultiDiGraph) -> dict:
    """``{"states": [...], "transitions": [...]}``.  States are numbered from 1, as
    in the paper's Fig. 6 and in every other output (``"id": 1`` is the start, S1);
    ``source`` and ``target`` are these numbers (graph node ``v`` is ``v + 1``)."""
    return {"states": list(_json_states(g)), "transitions": list(_json_transitions(g))}


def to_text(g: nx.MultiDiGraph) -> str:
    """The text report: a count line, states by crossings (as Fig. 6), transitions."""
    return "\n".join(_text_lines(g))


def write_text(g: nx.MultiDiGraph, out) -> None:
    """Write :func:`to_text` of ``g`` and a newline to ``out``, a line at a time."""
    for line in _text_lines(g):
        out.write(line + "\n")


def _text_lines(g: nx.MultiDiGraph):
    lines = [f"{count(g.number_of_nodes(), 'state')}, "
             f"{count(g.number_of_edges(), 'transition')}"]
    by_n: dict[int, list[int]] = {}
    for v, n in g.nodes(data="crossings"):
        by_n.setdefault(n, []).append(v)
    lines.append("")
    lines.append("states by number of crossings:")
    for n in sorted(by_n, reverse=True):
        lines.append(f"  {count(n, 'crossing')}:")
        for v in by_n[n]:
            lines.append(f"    S{v + 1:<4} {g.nodes[v]['state'].notation()}")
    lines.append("")
    lines.append("transitions:")
    yield from lines
    for u, v, d in g.edges(data=True):
        yield f"  S{u + 1} -> S{v + 1}  {d['kind']:<9} {' / '.join(d['operations'])}"


def to_dot(g: nx.MultiDiGraph) -> str:
    """Graphviz text, states ranked by number of crossings."""
    out = ["digraph network {", "  rankdir=TB; node [shape=box, fontname=monospace];"]
    for v, d in g.nodes(data=True):
        out.append(f'  S{v + 1} [label="S{v + 1}\\n{d["state"].notation()}"];')
    by_n: dict[int, list[int]] = {}
    for v, n in g.nodes(data="crossings"):
        by_n.setdefault(n, []).append(v)
    for n, vs in sorted(by_n.items()):
        out.append("  { rank=same; " + " ".join(f"S{v + 1};" for v in vs) + " }")
    style = {"raveling": "solid", "arranging": "dashed", "crossing": "dotted"}
    for u, v, d in g.edges(data=True):
        out.append(f'  S{u + 1} -> S{v + 1} [label="{" / ".join(d["operations"])}", '
                   f'style={style.get(d["kind"], "solid")}];')
    out.append("}")
    return "\n".join(out)


def to_graphml(g: nx.MultiDiGraph) -> str:
    """GraphML with string attributes only (states as notation)."""
    h = nx.MultiDiGraph()
    for v, d in g.nodes(data=True):
        h.add_node(f"S{v + 1}", notation=d["state"].notation(), crossings=d["crossings"])
    for u, v, k, d in g.edges(keys=True, data=True):
        h.add_edge(f"S{u + 1}", f"S{v + 1}", key=k, type=d["type"], kind=d["kind"],
                   operations=" / ".join(d["operations"]))
    return "\n".join(nx.generate_graphml(h))
