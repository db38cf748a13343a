"""Benchmark: the explicit search against the horizon search, side by side.

    python bench/method_bench.py              # the tables of docs/bench.md, "Methods"
    python bench/method_bench.py --quick      # without the horizon search's slow rows
    python bench/method_bench.py --pairs      # the knot -> knot conversion table
    python bench/method_bench.py --listing    # planning against listing the network

Every row is the whole of `knotasp solve` in process: N_t proven, the grasps ranked
and the best plan proven (rank time unlimited unless marked), with
--method explicit, --method horizon (the planner's only method before the explicit
search), and the breadth-first baseline (the network from the initial state, built
by the same rules, then a shortest path by networkx; crossing states only).  Both
methods must give the same criteria vector (the script asserts it).  Wall-clock
seconds of one run each, in a child process, start-up included; the crossing-state
columns (explicit search without grasps, and the BFS baseline) run in this process,
best of 3.  Peak memory is not measured here (see docs/bench.md).
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import sys
import time
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))

from network_bench import random_state  # noqa: E402

from knotasp import load, parse  # noqa: E402
from knotasp.rules.encoding import KINDS, Encoding  # noqa: E402
from knotasp.errors import NoPlanError  # noqa: E402
from knotasp.search.networks import network  # noqa: E402
from knotasp.search.planner import plan  # noqa: E402

ALL = Encoding(KINDS)
RA = Encoding(("raveling", "arranging"))
STRAIGHT = parse("E_l-E_r")
BUNDLED = ("kink", "overhand", "overhand-mirror", "figure-eight", "fig2", "tie-overhand",
           "double-overhand", "stevedore", "figure-eight-to-overhand", "granny", "square",
           "triple-overhand")
RANDOM = (8, 10, 12, 14, 16)
KNOTS = ("overhand", "overhand-mirror", "figure-eight", "double-overhand", "stevedore",
         "granny", "square")


def _run(q, initial, goal, enc, fixed, grasped, manipulators, method, rank_time):
    t0 = time.perf_counter()
    try:
        r = plan(initial, goal, encoding=enc, fixed=fixed, grasped=grasped,
                 manipulators=manipulators, method=method, rank_time=rank_time,
                 max_steps=30)
        p = r.plans[0]
        q.put((time.perf_counter() - t0, r.horizon, (p.N_c, p.N_m, p.realizability),
               p.proven if p.graded else False))
    except NoPlanError as e:
        q.put((time.perf_counter() - t0, None, e.kind, False))


def timed(initial, goal, enc, fixed=(), grasped=(), manipulators=None, method="auto",
          rank_time=None, limit=None):
    """(seconds, N_t, criteria, proven) in a child process, None past ``limit`` s."""
    q = mp.Queue()
    p = mp.Process(target=_run, args=(q, initial, goal, enc, fixed, grasped, manipulators,
                                      method, rank_time))
    p.start()
    p.join(limit)
    if p.is_alive():
        p.kill()
        p.join()
        return None
    return q.get()


def crossing_states(s):
    """(seconds, N_t) of the explicit search for the crossing states alone, in this
    process (as the BFS baseline runs)."""
    t0 = time.perf_counter()
    r = plan(s, STRAIGHT, encoding=RA, grasps=False, method="explicit")
    return time.perf_counter() - t0, r.horizon


def bfs(initial, goal, enc, fixed, max_crossings):
    t0 = time.perf_counter()
    g = network(initial, enc, fixed=fixed, max_crossings=max_crossings)
    target = [v for v in g if g.nodes[v]["state"].same_as(goal)]
    d = nx.shortest_path_length(g, 0, target[0]) if target else None
    return time.perf_counter() - t0, d, g.number_of_nodes()


def fmt(x):
    return "-" if x is None else f"{x[0]:.2f}"


def main_table(quick: bool):
    print("| task | crossings | N_t | explicit s | horizon s | horizon / explicit |")
    print("|---|---|---|---|---|---|")
    total = 0.0
    rows = [(n, load(n)) for n in BUNDLED]
    for name, t in rows:
        e = timed(t.initial, t.goal, ALL, t.fixed, t.grasped, t.manipulators, "explicit")
        total += e[0]
        slow = name in ("triple-overhand", "granny", "square", "figure-eight-to-overhand")
        h = None if quick and slow else timed(t.initial, t.goal, ALL, t.fixed, t.grasped,
                                              t.manipulators, "horizon", limit=300)
        if h is not None:
            assert (h[1], h[2]) == (e[1], e[2]), (name, e, h)
        ratio = f"{h[0] / e[0]:.0f}" if h else "-"
        print(f"| {name} | {t.initial.n} -> {t.goal.n} | {e[1]} | {e[0]:.2f} | {fmt(h)} "
              f"| {ratio} |", flush=True)
    print(f"\nbundled tasks, explicit search, total: {total:.2f} s\n")
    print("| random state -> straight | N_t | BFS s (states) | explicit s, crossing states "
          "| explicit / BFS | explicit s, grasps ranked | horizon s, grasps ranked |")
    print("|---|---|---|---|---|---|---|")
    for n in RANDOM:
        s = random_state(n, 1)
        b = min((bfs(s, STRAIGHT, RA, (), n) for _ in range(3)), key=lambda x: x[0])
        c = min(crossing_states(s) for _ in range(3))
        e = timed(s, STRAIGHT, RA, method="explicit")
        h = None if quick or n > 12 else timed(s, STRAIGHT, RA, method="horizon", limit=300)
        if h is not None:
            assert (h[1], h[2]) == (e[1], e[2]), (n, e, h)
        assert c[1] == b[1] == e[1], (n, c, b, e)
        print(f"| random{n} | {e[1]} | {b[0]:.3f} ({b[2]}) | {c[0]:.3f} | {c[0] / b[0]:.2f} "
              f"| {fmt(e)} | {fmt(h)} |", flush=True)


def listing_table():
    """A proven, grasp-ranked plan against the reference implementation
    (tests/reference.py) listing the state's whole raveling + arranging network."""
    sys.path.insert(0, str(ROOT.parent / "tests"))
    import reference as ref
    print("| state | network states | reference lists s | explicit plan, grasps ranked s |")
    print("|---|---|---|---|")
    for n, seed in ((11, 1), (11, 2), (11, 3), (12, 1), (12, 3)):
        s = random_state(n, seed)
        t0 = time.perf_counter()
        seen = ref.raveling_network(s)
        listed = time.perf_counter() - t0
        e = timed(s, STRAIGHT, RA, method="explicit")
        print(f"| random{n}, seed {seed} | {len(seen)} | {listed:.2f} | {e[0]:.2f} |", flush=True)


def pairs_table(limit: float):
    print("| from \\ to | " + " | ".join(KNOTS) + " |")
    print("|---" * (len(KNOTS) + 1) + "|")
    by_nt: dict = {}
    for a in KNOTS:
        cells = []
        for b in KNOTS:
            if a == b:
                cells.append("-")
                continue
            r = timed(load(a).initial, load(b).initial, ALL, ("left",), method="explicit",
                      limit=limit)
            cells.append("> %gs" % limit if r is None else f"{r[1]} ({r[0]:.1f} s)")
            if r is not None:
                by_nt.setdefault(r[1], []).append(r[0])
        print(f"| {a} | " + " | ".join(cells) + " |", flush=True)
    # the growth with N_t: the same runs, by N_t
    print("\n| N_t | pairs | fastest s | median s | slowest s |")
    print("|---|---|---|---|---|")
    for n_t, times in sorted(by_nt.items()):
        times.sort()
        print(f"| {n_t} | {len(times)} | {times[0]:.1f} | {times[len(times) // 2]:.1f} "
              f"| {times[-1]:.1f} |")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--pairs", action="store_true")
    ap.add_argument("--listing", action="store_true")
    ap.add_argument("--limit", type=float, default=60.0)
    a = ap.parse_args()
    if a.pairs:
        pairs_table(a.limit)
    elif a.listing:
        listing_table()
    else:
        main_table(a.quick)
