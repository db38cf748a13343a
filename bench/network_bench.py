"""Benchmark: state transition networks (raveling + arranging), knotasp vs a baseline.

    python bench/network_bench.py            # prints a Markdown table

States: the paper's Fig. 2 state and random states of 6, 8, 10 and 12 crossings
(built from the straight rope by random crossing operations, fixed seeds, so runs are
reproducible).  The baseline, run side by side in the same process, is the simple
pure-Python reference implementation in tests/reference.py (breadth-first search,
faces from networkx).  Times are wall-clock seconds of one run each, best of 3; the
split (knotasp.rules.successors.STATS) is that of the fastest run: ground (parsing and
grounding), solve, python (facts, reading the model, applying the edits) and
network (the rest: identifying states, building the graph).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

import reference as ref  # noqa: E402

from knotasp.rules.encoding import Encoding  # noqa: E402
from knotasp.model.knotfile import load  # noqa: E402
from knotasp.search.networks import network  # noqa: E402
from knotasp.model.state import State  # noqa: E402
from knotasp.rules.successors import STATS  # noqa: E402
from knotasp.rules.sampling import random_state  # noqa: E402,F401  (the benchmarks' states)

ENC = Encoding(("raveling", "arranging"))


def baseline(start: State) -> tuple[int, int]:
    """Breadth-first search with the reference operations: (states, transitions)."""
    seen = {start.key(): start}
    frontier = [start]
    edges = set()
    while frontier:
        nxt = []
        for s in frontier:
            for ty, k in ref.raveling(s) | ref.arranging(s):
                edges.add((s.key(), ty, k))
                if k not in seen:
                    seen[k] = State.from_tuples(k)
                    nxt.append(seen[k])
        frontier = nxt
    return len(seen), len(edges)


def best(f, runs=3):
    """(result, seconds, STATS) of the fastest of ``runs`` runs of ``f``."""
    out, fastest, stats = None, float("inf"), {}
    for _ in range(runs):
        for k in STATS:
            STATS[k] = 0
        t = time.perf_counter()
        out = f()
        t = time.perf_counter() - t
        if t < fastest:
            fastest, stats = t, dict(STATS)
    return out, fastest, stats


def main() -> None:
    cases = [("Fig. 2", load("fig2").initial)]
    cases += [(f"random {n}", random_state(n, seed=n)) for n in (6, 8, 10, 12)]
    # the largest network of the 12-crossing seeds 1..15: 7495 states, 47837
    # transitions, the nearest to the target of about 10^4 states
    cases += [("random 12, seed 3", random_state(12, seed=3))]
    print("| state | crossings | states | transitions | knotasp s | states/s | ground | solve |"
          " python | network | baseline s | knotasp / baseline |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, s in cases:
        g, t, stats = best(lambda: network(s, ENC))
        split = {k: stats[k] for k in ("ground", "solve", "python")}
        (bs, bt), tb, _ = best(lambda: baseline(s), runs=1 if s.n >= 12 else 3)
        assert (bs, bt) == (g.number_of_nodes(), g.number_of_edges()), (name, bs, bt)
        print(f"| {name} | {s.n} | {g.number_of_nodes()} | {g.number_of_edges()} | {t:.3f} | "
              f"{g.number_of_nodes() / t:.0f} | {split['ground']:.3f} | {split['solve']:.3f} | "
              f"{split['python']:.3f} | {max(0.0, t - sum(split.values())):.3f} | {tb:.3f} | "
              f"{t / tb:.2f} |")


if __name__ == "__main__":
    main()
