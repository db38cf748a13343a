"""State transition networks (MODEL.md section 4, paper Fig. 5 and 6).

Breadth-first from a state: each level is one batch for clingo
(:func:`knotasp.successors.successors`).  Nodes are states up to identity
(renumbering and flip); a transition is a distinct (source, type, target), so the
graph is a :class:`networkx.MultiDiGraph` keyed by the operation type, and each
edge lists the operations that make it.
"""

from __future__ import annotations

from collections.abc import Callable

import networkx as nx

from .encoding import Encoding
from .errors import KnotaspInputError
from .state import State
from .successors import successors

#: states per clingo call; large levels are split so memory stays flat
BATCH = 2000


def network(start: State, encoding: Encoding, *, fixed=(), max_crossings: int | None = None,
            progress: Callable[[int, int], None] | None = None) -> nx.MultiDiGraph:
    """The network of states reachable from ``start``.

    Node ``i`` (0 = ``start``) has attributes ``state`` (in the orientation it was
    first reached in) and ``crossings``; edge ``(u, v, type)`` has ``kind`` and
    ``operations`` (names in the source's numbering).  With crossing operations,
    ``max_crossings`` bounds the states kept.
    """
    if "crossing" in encoding.kinds and max_crossings is None:
        raise KnotaspInputError("crossing operations make the network infinite: give "
                                "--max-crossings N", kind="usage")
    g = nx.MultiDiGraph()
    ids: dict[tuple, int] = {start.key(): 0}
    g.add_node(0, state=start, crossings=start.n)
    frontier = [0]
    while frontier:
        nxt = []
        for i in range(0, len(frontier), BATCH):
            chunk = frontier[i:i + BATCH]
            for u, moves in zip(chunk, successors([g.nodes[u]["state"] for u in chunk],
                                                  encoding, fixed)):
                for m in moves:
                    if max_crossings is not None and m.n > max_crossings:
                        continue
                    k = m.key
                    v = ids.get(k)
                    if v is None:
                        v = ids[k] = len(ids)
                        g.add_node(v, state=m.target, crossings=m.n)
                        nxt.append(v)
                    if g.has_edge(u, v, m.type):
                        ops = g.edges[u, v, m.type]["operations"]
                        if m.name not in ops:
                            ops.append(m.name)
                    else:
                        g.add_edge(u, v, key=m.type, type=m.type, kind=m.kind,
                                   operations=[m.name])
        if progress:
            progress(g.number_of_nodes(), g.number_of_edges())
        frontier = nxt
    return g


def find_state(g: nx.MultiDiGraph, state: State) -> int | None:
    """The node of ``state`` in ``g``, or None."""
    k = state.key()
    for v, s in g.nodes(data="state"):
        if s.key() == k:
            return v
    return None


def to_json(g: nx.MultiDiGraph) -> dict:
    """``{"states": [...], "transitions": [...]}`` as the issue specifies."""
    return {
        "states": [{"id": v, "notation": d["state"].notation(), "crossings": d["crossings"]}
                   for v, d in g.nodes(data=True)],
        "transitions": [{"source": u, "target": v, "type": d["type"], "kind": d["kind"],
                         "operations": d["operations"]} for u, v, d in g.edges(data=True)],
    }


def to_text(g: nx.MultiDiGraph) -> str:
    """The text report: a count line, states by crossings (as Fig. 6), transitions."""
    lines = [f"{g.number_of_nodes()} states, {g.number_of_edges()} transitions"]
    by_n: dict[int, list[int]] = {}
    for v, n in g.nodes(data="crossings"):
        by_n.setdefault(n, []).append(v)
    lines.append("")
    lines.append("states by number of crossings:")
    for n in sorted(by_n, reverse=True):
        lines.append(f"  {n} crossings:")
        for v in by_n[n]:
            lines.append(f"    S{v + 1:<4} {g.nodes[v]['state'].notation()}")
    lines.append("")
    lines.append("transitions:")
    for u, v, d in g.edges(data=True):
        lines.append(f"  S{u + 1} -> S{v + 1}  {d['kind']:<9} {' / '.join(d['operations'])}")
    return "\n".join(lines)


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
