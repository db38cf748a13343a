"""Benchmark: ranking the grasps over the shortest-path network, at 8 to 24 crossings,
by the dynamic program beside clingo's #minimize, and beside the naive way.

    python bench/ranking_bench.py                 # the tables of docs/bench.md, "Ranking"
    python bench/ranking_bench.py --sizes 14 16   # some rows only

Rows: random states (bench/network_bench.py, seeds 1 to 3) raveled to the straight
rope under raveling and arranging, planned as ``knotasp solve`` plans them (explicit
search with the default --jobs, one process per core, and --rank-time of 60 s).
Each row runs
twice, one child process after the other: ranked by the dynamic program
(knotasp/search/grasp_paths.py, the default) and by clingo's #minimize over the whole
network (``--ranking minimize``): the network's states and transitions, N_t, the
seconds to prove N_t and to rank, the whole run and its peak memory (the largest of
the process and its pool's) each way, whether
#minimize proved its best plan (else its bound), and the best plan's N_c, max N_m and
realizability (asserted equal where both are proven).  One run each, wall-clock
seconds.

The second table runs, for the same rows, each in a child process of its own and in
process (start-up not counted): knotasp's N_t alone (the explicit search, crossing
states only), the pure-Python bidirectional search of bench/naive.py (the same
method and pruning, the rules transcribed by hand), the naive listing of the whole
raveling + arranging network (bench/naive.py, stopped past LISTING_CAP states), and
the whole grasp-ranked plan again; bench/naive.py's transcription is first checked
against knotasp's successors.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

from knotasp.lifetime import parent_death_signal  # a child ends with the bench

ROOT = Path(__file__).resolve().parent

CHILD = """
import json, resource, sys, time
sys.path.insert(0, sys.argv[1])
from network_bench import random_state
from knotasp import parse
from knotasp.rules.encoding import Encoding
from knotasp.search import grasp_paths, planner
sizes = {}
def rank(net, *a, **k):
    sizes["states"], sizes["transitions"] = len(net.nodes), len(net.edges)
    return grasp_paths.rank(net, *a, **k)
planner.rank = rank
n, seed, ranking = int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
t0 = time.perf_counter()
r = planner.plan(random_state(n, seed), parse("E_l-E_r"),
                 encoding=Encoding(("raveling", "arranging")), ranking=ranking)
total = time.perf_counter() - t0
p, last = r.plans[0], r.log[-1]
print(json.dumps({"N_t": r.horizon, **sizes, "total": total, "ground": last["ground"],
                  "solve": last["solve"], "graded": p.graded, "proven": p.proven,
                  "bound": p.bound, "N_c": p.N_c, "N_m": p.N_m,
                  "realizability": p.realizability, "ranking": r.ranking,
                  "MiB": max(resource.getrusage(w).ru_maxrss for w in
                             (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)) // 1024}))
"""


NAIVE = """
import json, sys, time
sys.path.insert(0, sys.argv[1])
from network_bench import random_state
from knotasp import parse
from knotasp.rules.encoding import Encoding
from knotasp.search import planner
import naive
what, n, seed = sys.argv[4], int(sys.argv[2]), int(sys.argv[3])
s = random_state(n, seed)
walk = tuple(s.passages)
t0 = time.perf_counter()
if what == "bidirectional":
    out = naive.bidirectional(walk, ())[0]
elif what == "listing":
    out = naive.listing(walk, cap=int(sys.argv[5]))
elif what == "N_t":
    out = planner.plan(s, parse("E_l-E_r"), encoding=Encoding(("raveling", "arranging")),
                       grasps=False, method="explicit", jobs=1).horizon
else:
    r = planner.plan(s, parse("E_l-E_r"), encoding=Encoding(("raveling", "arranging")),
                     jobs=1)
    out = [r.horizon, r.plans[0].proven]
print(json.dumps([time.perf_counter() - t0, out]))
"""

#: the naive listing stops past this many states
LISTING_CAP = 100_000


def row(n: int, seed: int, ranking: str = "auto") -> dict:
    out = subprocess.run([sys.executable, "-c", CHILD, str(ROOT), str(n), str(seed), ranking],
                         capture_output=True, text=True, check=True,
                         preexec_fn=parent_death_signal).stdout
    return json.loads(out.strip().splitlines()[-1])


def naive_row(n: int, seed: int, what: str):
    """(seconds, result) of one of NAIVE's measures, in a child process."""
    out = subprocess.run([sys.executable, "-c", NAIVE, str(ROOT), str(n), str(seed), what,
                          str(LISTING_CAP)], capture_output=True, text=True, check=True,
                         preexec_fn=parent_death_signal).stdout
    return json.loads(out.strip().splitlines()[-1])


def naive_table(sizes) -> None:
    sys.path.insert(0, str(ROOT))
    import naive
    naive.check()
    print("\n| state | N_t | knotasp N_t s | bidirectional (Python) s | N_t / bidirectional "
          "| network listed: states | listing (Python) s | knotasp, grasps ranked s "
          "| ranked / listing |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        for seed in (1, 2, 3):
            k, nt = naive_row(n, seed, "N_t")
            b, nb = naive_row(n, seed, "bidirectional")
            assert nt == nb, (n, seed, nt, nb)
            li, states = naive_row(n, seed, "listing")
            r, (nr, proven) = naive_row(n, seed, "ranked")
            assert nr == nt
            listed = f"{states}" if states <= LISTING_CAP else f"> {LISTING_CAP}"
            ratio = f"{r / li:.1f}" if states <= LISTING_CAP else "-"
            print(f"| random{n} seed {seed} | {nt} | {k:.2f} | {b:.3f} | {k / b:.1f} "
                  f"| {listed} | {li:.3f} | {r:.2f}{'' if proven else ' (not proven)'} "
                  f"| {ratio} |", flush=True)


def main(sizes) -> None:
    """Each row planned twice, one after the other, each in a child process: ranked by
    the dynamic program (the default) and by clingo's #minimize over the whole network
    (``--ranking minimize``, stopped at the default 60 s)."""
    print("| state | network states (transitions) | N_t | N_t proven s | dynamic program: "
          "ranking s | total s | peak MiB | #minimize: ranking s | total s | peak MiB "
          "| #minimize: best plan | N_c, max N_m, realizability |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        for seed in (1, 2, 3):
            d = row(n, seed, "auto")
            m = row(n, seed, "minimize")
            assert d["N_t"] == m["N_t"]
            if not (d["ranking"]["method"] == "dynamic program" and d["proven"]):
                print(f"| random{n} seed {seed} | dynamic program: not proven "
                      f"({d['ranking']}) |", flush=True)
                continue
            if m["proven"]:  # both proven: the same optimum
                assert (d["N_c"], d["N_m"], d["realizability"]) == \
                    (m["N_c"], m["N_m"], m["realizability"]), (d, m)
            how = "proven" if m["proven"] else (
                f"not proven; N_c >= {m['bound']['N_c']}" if m["bound"] else "not proven")
            values = (f"{d['N_c']}, {d['N_m']}, {d['realizability']:g}" if m["proven"] else
                      f"{d['N_c']}, {d['N_m']}, {d['realizability']:g} (#minimize: "
                      f"{m['N_c']}, {m['N_m']}, {m['realizability']:g})")
            dr, mr = d["ground"] + d["solve"], m["ground"] + m["solve"]
            print(f"| random{n} seed {seed} | {d.get('states', '-')} "
                  f"({d.get('transitions', '-')}) | {d['N_t']} | {d['total'] - dr:.2f} "
                  f"| {dr:.2f} | {d['total']:.2f} | {d['MiB']} | {mr:.2f} | {m['total']:.2f} "
                  f"| {m['MiB']} | {how} | {values} |", flush=True)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="*",
                    default=[8, 10, 12, 14, 16, 18, 20, 22, 24])
    ap.add_argument("--naive", action="store_true", help="only the table beside the naive way")
    ap.add_argument("--ranking", action="store_true",
                    help="only the table of the two rankings")
    a = ap.parse_args()
    if not a.naive:
        main(a.sizes)
    if not a.ranking:
        naive_table(a.sizes)
