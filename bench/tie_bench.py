"""Benchmark: tying knots of the table from the straight rope, by knot type.

    python bench/tie_bench.py                  # 30 knots of 9 and 10 crossings (seed 1)
    python bench/tie_bench.py --seed 2 --count 10
    python bench/tie_bench.py --all            # every knot of the table (hours)
    python bench/tie_bench.py --all --crossings 3 4 5 6 7 8   # those of up to 8
    python bench/tie_bench.py --knots 10_97 "10_72 mirror"   # these knots

Each row is ``knotasp solve straight --goal-knot K -q --format json`` in a child
process (every kind of operation, the default limits): N_t proven, the grasps ranked.
Knots are tied one after the other unless --jobs says otherwise (the executor of
knotasp.rules.executor).  The sample is drawn with ``random.Random(seed)`` from the
table's knots of 9 and 10 crossings, each in a chirality drawn the same way (an
amphichiral knot has one); --all ties every knot of the table (of --crossings, if
given) in both chiralities where it is chiral.  A row is stopped at --limit seconds
(60); its wall-clock seconds and the child's peak memory (its own maximum resident
set size, which it prints last) are printed with the plan's N_t, N_c and whether the
ranking was proven.
"""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import time

from knotasp.model.knot_names import table
from knotasp.rules.executor import executor


def sample(seed: int, count: int, everything: bool, crossings=None) -> list[str]:
    """The knots to tie, as --goal-knot names."""
    rng = random.Random(seed)
    knots = [k for k in table()["knots"] if k["name"] != "0_1"]
    if everything:
        out = []
        for k in knots:
            if crossings and k["crossings"] not in crossings:
                continue
            if k["amphicheiral"]:
                out.append(k["name"])
            elif k["name"] == "3_1":
                out += ["3_1 right", "3_1 left"]
            else:
                out += [k["name"], k["name"] + " mirror"]
        return out
    knots = rng.sample([k for k in knots if k["crossings"] in (9, 10)], count)
    out = []
    for k in knots:
        word = "" if k["amphicheiral"] or not rng.random() < 0.5 else " mirror"
        if k["name"] == "3_1":
            word = " left" if word else " right"
        out.append(k["name"] + word)
    return out


#: the child: the command, then its own peak memory on the last line of stderr
CHILD = """
import resource, sys
from knotasp.lifetime import parent_death_signal
parent_death_signal()   # the child (and its pool) ends with the bench, even when killed
from knotasp.launch import main
sys.argv[0] = "knotasp"
try:
    code = main()
except SystemExit as e:
    code = e.code
sys.stderr.write("\\nMaxRSS %d\\n" % resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
sys.exit(code)
"""


def tie(job) -> dict:
    """One knot, ``job = (name, limit)``, in a child process: seconds, peak MiB, and
    the plan's figures."""
    name, limit = job
    t0 = time.perf_counter()
    try:
        p = subprocess.run([sys.executable, "-c", CHILD, "solve", "straight",
                            "--goal-knot", name, "-q", "--format", "json"],
                           capture_output=True, text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return {"seconds": None}
    seconds = time.perf_counter() - t0
    peak = int(p.stderr.strip().splitlines()[-1].split()[-1])
    out = {"seconds": seconds, "MiB": peak // 1024, "code": p.returncode}
    if p.returncode == 0:
        d = json.loads(p.stdout)
        best = d["plans"][0]
        out.update(N_t=d["N_t"], N_c=best["N_c"], proven=best["proven"])
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=30)
    ap.add_argument("--all", action="store_true",
                    help="every knot of the table, in both chiralities where chiral")
    ap.add_argument("--crossings", type=int, nargs="*",
                    help="with --all: only the knots of these crossing numbers")
    ap.add_argument("--knots", nargs="+", metavar="NAME",
                    help="tie these knots (--goal-knot names, e.g. '10_72 mirror'), "
                         "not a sample")
    ap.add_argument("--limit", type=float, default=60.0)
    ap.add_argument("--jobs", type=int, default=1,
                    help="knots tied at once (0: one per core; the times are then those "
                         "of a loaded machine)")
    a = ap.parse_args()
    knots = a.knots or sample(a.seed, a.count, a.all, a.crossings)
    print("| knot | N_t | N_c | ranking | s | peak MiB |")
    print("|---|---|---|---|---|---|")
    done = 0
    ex = executor(jobs=a.jobs)
    for name, r in zip(knots, ex.each(tie, [(k, a.limit) for k in knots])):
        if r["seconds"] is None:
            print(f"| {name} | - | - | - | > {a.limit:g} | - |", flush=True)
            continue
        if r["code"] != 0:
            print(f"| {name} | exit {r['code']} | - | - | {r['seconds']:.1f} | {r['MiB']} |",
                  flush=True)
            continue
        done += 1
        print(f"| {name} | {r['N_t']} | {r['N_c']} | {'proven' if r['proven'] else 'not proven'} "
              f"| {r['seconds']:.1f} | {r['MiB'] or '-'} |", flush=True)
    ex.close()
    print(f"\ntied within {a.limit:g} s: {done} of {len(knots)}")


if __name__ == "__main__":
    main()
