"""Benchmark: a plan that does not fit one process's memory, made across two workers.

    python bench/memory_bench.py                       # random24 seed 2, limit 1.25 GiB
    python bench/memory_bench.py --crossings 22 --seed 3 --limit 1.0

The task is a random state raveled to the straight rope (as bench/ranking_bench.py
plans it: raveling and arranging, the grasps ranked and proven).  It is planned
twice, each time in a child process whose address space is limited to --limit GiB
(``resource.setrlimit(RLIMIT_AS)``, which the kernel enforces on that process alone):

* ``one process``: ``--jobs 1``, every clingo call (the successors of the search and
  the grounding of the ranking's weights) in the limited process;
* ``two workers``: ``--executor dask://...`` to a local Dask cluster of two worker
  processes, one thread each, that this script starts (and stops) with no limit of
  their own; the limited process keeps the network and the dynamic program.

Each row gives whether the plan was made, its N_t and N_c, the seconds, the limited
process's peak resident memory, and how it ended otherwise (the last line of its
error).  The workers' peaks are read from the cluster after the run.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

from knotasp.lifetime import parent_death_signal  # a child ends with the bench

ROOT = Path(__file__).resolve().parent

CHILD = """
import json, resource, sys, time
limit = int(float(sys.argv[4]) * 2**30)
resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
sys.path.insert(0, sys.argv[1])
from network_bench import random_state
from knotasp import parse
from knotasp.rules.encoding import Encoding
from knotasp.search import planner
n, seed, where = int(sys.argv[2]), int(sys.argv[3]), sys.argv[5]
t0 = time.perf_counter()
how = dict(jobs=1) if where == "one" else dict(executor=where)
r = planner.plan(random_state(n, seed), parse("E_l-E_r"),
                 encoding=Encoding(("raveling", "arranging")), **how)
p = r.plans[0]
print(json.dumps({"N_t": r.horizon, "N_c": p.N_c, "proven": p.proven,
                  "seconds": time.perf_counter() - t0,
                  "MiB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024}))
"""


def run(n: int, seed: int, limit: float, where: str) -> dict:
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", CHILD, str(ROOT), str(n), str(seed),
                        str(limit), where], capture_output=True, text=True,
                       preexec_fn=parent_death_signal)
    if p.returncode == 0:
        return json.loads(p.stdout.strip().splitlines()[-1])
    last = (p.stderr.strip().splitlines() or [f"exit {p.returncode}"])[-1]
    return {"seconds": time.perf_counter() - t0, "error": last[:120],
            "code": p.returncode}


def worker_peaks(client) -> list[int]:
    """Each worker's peak resident memory (MiB), read in the worker."""
    def peak():
        import resource
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024
    return sorted(client.run(peak).values())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--crossings", type=int, default=24)
    ap.add_argument("--seed", type=int, default=2)
    ap.add_argument("--limit", type=float, default=1.25,
                    help="the planning process's address space (GiB)")
    a = ap.parse_args()
    from distributed import Client, LocalCluster
    print(f"random{a.crossings} seed {a.seed}, the planning process limited to "
          f"{a.limit:g} GiB of address space\n")
    print("| where the clingo calls run | plan | N_t | N_c | s | planning process peak MiB "
          "| workers' peak MiB |")
    print("|---|---|---|---|---|---|---|")
    rows = [("one process (--jobs 1)", "one")]
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        rows.append(("two Dask workers", "dask://" + cluster.scheduler_address.removeprefix("tcp://")))
        for label, where in rows:
            r = run(a.crossings, a.seed, a.limit, where)
            workers = ", ".join(map(str, worker_peaks(client))) if where != "one" else "-"
            if "error" in r:
                print(f"| {label} | no: {r['error']} | - | - | {r['seconds']:.1f} | - "
                      f"| {workers} |", flush=True)
            else:
                print(f"| {label} | yes{'' if r['proven'] else ' (not proven)'} | "
                      f"{r['N_t']} | {r['N_c']} | {r['seconds']:.1f} | {r['MiB']} "
                      f"| {workers} |", flush=True)


if __name__ == "__main__":
    main()
