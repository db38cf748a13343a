"""Benchmark: ``knotasp check-plan`` on plans with their grasps, this checkout against a
baseline commit, as whole processes run in turn and paired (bench/paired.py).

    python bench/check_bench.py aa04e07              # the table of docs/bench.md
    python bench/check_bench.py aa04e07 --sizes 12 -n 5

Rows: random states (bench/network_bench.py, seed 1) raveled to the straight rope
under raveling and arranging, three manipulators.  Each state's knot file and its
best plan (``knotasp solve --format json``, this checkout) are written to a
temporary folder; then ``check-plan`` checks that plan, grasps included, in both
checkouts.  Printed per row: the plan's steps, the median wall seconds and peak MiB
of each, the median of the paired ratios, and whether both printed the same verdict.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from network_bench import random_state  # noqa: E402
from paired import ROOT, run  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("baseline", help="the commit to compare with")
    ap.add_argument("--sizes", type=int, nargs="+", default=[12, 14, 16])
    ap.add_argument("-n", type=int, default=3, help="paired runs per row (default 3)")
    a = ap.parse_args()
    med = statistics.median
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        base = tmp / "base"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q",
                        str(base), a.baseline], check=True)
        print(f"check-plan of the best plan, this checkout (A) against {a.baseline} (B), "
              f"{a.n} paired runs")
        print("| state | steps | A s | B s | A/B | A peak MiB | B peak MiB | same verdict |")
        print("|---|---|---|---|---|---|---|---|")
        try:
            for n in a.sizes:
                knot, plan = tmp / f"random{n}.yaml", tmp / f"random{n}.json"
                knot.write_text(f"initial: {random_state(n, 1).notation()}\n"
                                "goal: E_l-E_r\nmanipulators: 3\n")
                ops = ["--ops", "raveling,arranging"]
                _, _, out = run(ROOT, ["solve", str(knot), *ops, "--format", "json"])
                plan.write_bytes(out)
                steps = out.count(b'"operation":')
                argv = ["check-plan", str(knot), str(plan), *ops]
                rows = [(run(ROOT, argv), run(base, argv)) for _ in range(a.n)]
                print(f"| random{n} seed 1 | {steps} | {med(x[0] for x, _ in rows):.2f} | "
                      f"{med(y[0] for _, y in rows):.2f} | "
                      f"{med(x[0] / y[0] for x, y in rows):.3f} | "
                      f"{med(x[1] for x, _ in rows):.0f} | {med(y[1] for _, y in rows):.0f} | "
                      f"{'yes' if all(x[2] == y[2] for x, y in rows) else 'NO'} |", flush=True)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                            str(base)], check=True)


if __name__ == "__main__":
    main()
