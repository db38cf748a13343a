"""Benchmark: the successor rules in one process against two (``--jobs``), side by side.

    python bench/parallel_bench.py             # the table of docs/parallel.md
    python bench/parallel_bench.py --jobs 4    # against four processes

Rows: the explicit search proving N_t (crossing states, no grasps) for random states
of 16, 18 and 20 crossings raveled to the straight rope (seeds 1 to 3, the states of
bench/network_bench.py), and two network listings.  Each row runs with one job and
then with ``--jobs`` jobs, in this process, wall-clock seconds of one run each, the
pool's start included; the script asserts that both give the same answer (N_t and the
plan; the network's states in order and its transitions).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from network_bench import random_state  # noqa: E402

from knotasp import load, parse  # noqa: E402
from knotasp.rules.encoding import KINDS, Encoding  # noqa: E402
from knotasp.rules.executor import executor  # noqa: E402
from knotasp.search.networks import network  # noqa: E402
from knotasp.search.planner import plan  # noqa: E402

RA = Encoding(("raveling", "arranging"))


def explicit(n: int, seed: int, jobs: int):
    s = random_state(n, seed)
    t0 = time.perf_counter()
    r = plan(s, parse("E_l-E_r"), encoding=RA, grasps=False, method="explicit", jobs=jobs)
    return time.perf_counter() - t0, (r.horizon, tuple(r.plans[0].operations))


def listing(start, enc, max_crossings, jobs: int):
    t0 = time.perf_counter()
    with executor(jobs=jobs) as ex:
        g = network(start, enc, max_crossings=max_crossings, executor=ex)
    seconds = time.perf_counter() - t0
    answer = ([d["state"].key() for _, d in g.nodes(data=True)],
              sorted((u, v, k, tuple(d["operations"])) for u, v, k, d in
                     g.edges(keys=True, data=True)))
    return seconds, answer, g.number_of_nodes()


def main(jobs: int) -> None:
    print(f"| row | answer | 1 job s | {jobs} jobs s | speed-up |")
    print("|---|---|---|---|---|")
    for n in (16, 18, 20):
        for seed in (1, 2, 3):
            a, x = explicit(n, seed, 1)
            b, y = explicit(n, seed, jobs)
            assert x == y, (n, seed)
            print(f"| explicit search, random{n} seed {seed} | N_t = {x[0]} | {a:.2f} | "
                  f"{b:.2f} | {a / b:.2f} |", flush=True)
    for name, start, enc, bound in (
            ("network, random12 seed 3, raveling + arranging", random_state(12, 3), RA, None),
            ("network, overhand, every kind, within 4 crossings", load("overhand").initial,
             Encoding(KINDS), 4)):
        a, x, states = listing(start, enc, bound, 1)
        b, y, _ = listing(start, enc, bound, jobs)
        assert x == y, name
        print(f"| {name} | {states} states | {a:.2f} | {b:.2f} | {a / b:.2f} |", flush=True)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--jobs", type=int, default=2)
    main(ap.parse_args().jobs)
