"""Benchmark: ranking the grasps over the shortest-path network, at 8 to 20 crossings.

    python bench/ranking_bench.py                 # the table of docs/bench.md, "Ranking"
    python bench/ranking_bench.py --sizes 14 16   # some rows only

Rows: random states (bench/network_bench.py, seeds 1 to 3) raveled to the straight
rope under raveling and arranging, planned as ``knotasp solve`` plans them (explicit
search, default --rank-time of 60 s).  Each row runs in a child process: the network's
states and transitions, N_t, the seconds to prove N_t, to ground the ranking and to
solve it, whether the best plan was proven (else its bound), its N_c, max N_m and
realizability, and the child's peak memory.  One run each, wall-clock seconds.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent

CHILD = """
import json, resource, sys, time
sys.path.insert(0, sys.argv[1])
from network_bench import random_state
from knotasp import parse
from knotasp.rules.encoding import Encoding
from knotasp.search import over_network, planner
sizes = {}
def rank(net, *a, **k):
    sizes["states"], sizes["transitions"] = len(net.nodes), len(net.edges)
    return over_network.rank(net, *a, **k)
planner.rank = rank
n, seed = int(sys.argv[2]), int(sys.argv[3])
t0 = time.perf_counter()
r = planner.plan(random_state(n, seed), parse("E_l-E_r"),
                 encoding=Encoding(("raveling", "arranging")))
total = time.perf_counter() - t0
p, last = r.plans[0], r.log[-1]
print(json.dumps({"N_t": r.horizon, **sizes, "total": total, "ground": last["ground"],
                  "solve": last["solve"], "graded": p.graded, "proven": p.proven,
                  "bound": p.bound, "N_c": p.N_c, "N_m": p.N_m,
                  "realizability": p.realizability,
                  "MiB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024}))
"""


def row(n: int, seed: int) -> dict:
    out = subprocess.run([sys.executable, "-c", CHILD, str(ROOT), str(n), str(seed)],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main(sizes) -> None:
    print("| state | network states (transitions) | N_t | N_t proven s | ranking: ground s "
          "| ranking: solve s | best plan | N_c, max N_m, realizability | peak MiB |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        for seed in (1, 2, 3):
            r = row(n, seed)
            rank = r["ground"] + r["solve"]
            how = "proven" if r["proven"] else (
                f"not proven; N_c >= {r['bound']['N_c']}" if r["bound"] else "not proven")
            print(f"| random{n} seed {seed} | {r.get('states', '-')} ({r.get('transitions', '-')}) "
                  f"| {r['N_t']} | {r['total'] - rank:.2f} | {r['ground']:.2f} "
                  f"| {r['solve']:.2f} | {how} | {r['N_c']}, {r['N_m']}, "
                  f"{r['realizability']:g} | {r['MiB']} |", flush=True)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="*", default=[8, 10, 12, 14, 16, 18, 20])
    main(ap.parse_args().sizes)
