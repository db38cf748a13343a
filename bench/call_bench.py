"""Benchmark: one clingo call of the successor rules against the same successors
transcribed into plain Python (bench/naive.py), this checkout beside a baseline.

    python bench/call_bench.py 802b9ac       # the table of docs/bench.md
    python bench/call_bench.py 802b9ac -n 20

The call is the one an explicit search makes most: the crossing successors of one
8-crossing state (random8 seed 3, bench/network_bench.py), 332 moves, without names
(a search needs the states only).  Each checkout runs in a child process of its own
(the baseline from a temporary git worktree, with ``PYTHONPATH`` set to it), one
after the other, A B A B: the best of ``-n`` calls, split as
knotasp.rules.successors.STATS splits it (facts written, parsed and ground; solved;
the model read and the walks edited in Python), the shown atoms read, and the best
of ``-n`` runs of the transcription on the same state in the same process (its
moves checked against the call's first).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from knotasp.lifetime import parent_death_signal  # a child ends with the bench

ROOT = Path(__file__).resolve().parent.parent

CHILD = """
import json, sys, time
sys.path.insert(0, sys.argv[1])
from network_bench import random_state
import naive
from knotasp.rules.encoding import Encoding
from knotasp.rules import successors as S
runs = int(sys.argv[2])
s, enc = random_state(8, 3), Encoding(("crossing",))
best, split = float("inf"), None
for _ in range(runs):
    before = dict(S.STATS)
    t0 = time.perf_counter()
    moves = S.successors([s], enc, names=False)[0]
    t = time.perf_counter() - t0
    if t < best:
        best, split = t, {k: S.STATS[k] - before[k] for k in ("ground", "solve", "python",
                                                                 "shown")}
walk = tuple(s.passages)
assert naive.moves(walk, ("crossing",)) == {(m.type, m.target.key()) for m in moves}
naive_best = float("inf")
for _ in range(runs):
    t0 = time.perf_counter()
    naive.moves(walk, ("crossing",))
    naive_best = min(naive_best, time.perf_counter() - t0)
print(json.dumps({"moves": len(moves), "call": best, **split, "naive": naive_best}))
"""


def measure(checkout: Path, runs: int) -> dict:
    out = subprocess.run([sys.executable, "-c", CHILD, str(ROOT / "bench"), str(runs)],
                         cwd=checkout, env={**os.environ, "PYTHONPATH": str(checkout)},
                         capture_output=True, text=True, check=True,
                         preexec_fn=parent_death_signal)
    return json.loads(out.stdout)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("baseline", help="the commit to compare with")
    ap.add_argument("-n", type=int, default=20, help="calls per measurement (best of)")
    ap.add_argument("--pairs", type=int, default=3, help="A B runs, one after the other")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q",
                        str(base), a.baseline], check=True)
        try:
            rows = {"this checkout": [], a.baseline: []}
            for _ in range(a.pairs):
                rows["this checkout"].append(measure(ROOT, a.n))
                rows[a.baseline].append(measure(base, a.n))
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                            str(base)], check=True)
    print("| checkout | moves | call ms | ground ms | solve ms | Python ms | shown atoms "
          "| transcription ms | call / transcription |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, ms in rows.items():
        m = min(ms, key=lambda r: r["call"])  # the best pair's run of each
        naive = min(r["naive"] for r in ms)
        print(f"| {name} | {m['moves']} | {1e3 * m['call']:.1f} | {1e3 * m['ground']:.1f} "
              f"| {1e3 * m['solve']:.1f} | {1e3 * m['python']:.1f} | {m['shown']} "
              f"| {1e3 * naive:.1f} | {m['call'] / naive:.1f} |")


if __name__ == "__main__":
    main()
