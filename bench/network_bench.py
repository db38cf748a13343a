"""Benchmark: state transition networks (raveling + arranging), knotasp vs a baseline.

    python bench/network_bench.py            # prints a Markdown table

States: the paper's Fig. 2 state and random states of 6, 8, 10 and 12 crossings
(built from the straight rope by random crossing operations, fixed seeds, so runs are
reproducible).  The baseline, run side by side in the same process, is the simple
pure-Python reference implementation in tests/reference.py (breadth-first search,
faces from networkx).  Times are wall-clock seconds of one run each, best of 3.
"""

from __future__ import annotations

import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

import reference as ref  # noqa: E402

from knotasp import parse  # noqa: E402
from knotasp.encoding import Encoding  # noqa: E402
from knotasp.knotfile import load  # noqa: E402
from knotasp.network import network  # noqa: E402
from knotasp.state import State  # noqa: E402
from knotasp.successors import STATS, successors  # noqa: E402

ENC = Encoding(("raveling", "arranging"))


def random_state(n: int, seed: int) -> State:
    rng = random.Random(seed)
    s = parse("E_l-E_r")
    enc = Encoding(("crossing",))
    while s.n < n:
        moves = [m for m in successors([s], enc)[0] if m.target.n <= n]
        s = rng.choice(moves).target
    return s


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
    out, times = None, []
    for _ in range(runs):
        t = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t)
    return out, min(times)


def main() -> None:
    cases = [("Fig. 2", load("fig2").initial)]
    cases += [(f"random {n}", random_state(n, seed=n)) for n in (6, 8, 10, 12)]
    print("| state | crossings | states | transitions | knotasp s | states/s | ground | solve |"
          " python | baseline s | knotasp / baseline |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, s in cases:
        for k in STATS:
            STATS[k] = 0
        g, t = best(lambda: network(s, ENC))
        split = {k: STATS[k] / 3 for k in ("ground", "solve", "python")}
        (bs, bt), tb = best(lambda: baseline(s), runs=1 if s.n >= 12 else 3)
        assert (bs, bt) == (g.number_of_nodes(), g.number_of_edges()), (name, bs, bt)
        print(f"| {name} | {s.n} | {g.number_of_nodes()} | {g.number_of_edges()} | {t:.3f} | "
              f"{g.number_of_nodes() / t:.0f} | {split['ground']:.3f} | {split['solve']:.3f} | "
              f"{split['python']:.3f} | {tb:.3f} | {t / tb:.2f} |")


if __name__ == "__main__":
    main()
