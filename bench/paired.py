"""Benchmark: one knotasp command as a whole process, this checkout against a baseline
commit, run in turn (A B A B ...) and paired, start-up included.

    python bench/paired.py e9358f4 -- solve knots/overhand.yaml --manipulators 3
    python bench/paired.py e9358f4 -n 21 -- draw fig2 -o /tmp/fig2.png

The baseline is checked out into a temporary git worktree and run from there as
``python -m knotasp`` with ``PYTHONPATH`` set to it; this checkout runs the same way.
Each run's wall time is measured around the child process and its peak memory is the
kernel's (``os.wait4``).  Printed: the median, minimum and maximum of each, the median
of the paired ratios A/B with their range, and whether the two printed the same bytes
on stdout in every run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from knotasp.lifetime import parent_death_signal  # a child ends with the bench

ROOT = Path(__file__).resolve().parent.parent


def run(cwd: Path, argv: list[str]) -> tuple[float, float, bytes]:
    """One whole process: wall seconds, peak MiB, stdout (a failure stops the bench)."""
    env = {**os.environ, "PYTHONPATH": str(cwd)}
    with tempfile.TemporaryFile() as out:
        t0 = time.perf_counter()
        p = subprocess.Popen([sys.executable, "-m", "knotasp", *argv], cwd=cwd, env=env,
                             stdout=out, stderr=subprocess.DEVNULL, stdin=subprocess.DEVNULL,
                             preexec_fn=parent_death_signal)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        if p.returncode != 0:
            sys.exit(f"knotasp {' '.join(argv)} exited with {p.returncode} in {cwd}")
        out.seek(0)
        return wall, usage.ru_maxrss / 1024, out.read()


def figures(values: list[float]) -> str:
    return (f"median {statistics.median(values):.3f} (min {min(values):.3f}, "
            f"max {max(values):.3f})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("baseline", help="the commit to compare with")
    ap.add_argument("-n", type=int, default=15, help="paired runs (default 15)")
    ap.add_argument("argv", nargs="*", metavar="-- ARG", help="knotasp's arguments, after --")
    own, argv = (sys.argv[1:], []) if "--" not in sys.argv else (
        sys.argv[1:sys.argv.index("--")], sys.argv[sys.argv.index("--") + 1:])
    a = ap.parse_args(own)
    if not argv:
        ap.error("give knotasp's arguments after --")
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "base"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(base),
                        a.baseline], check=True)
        try:
            run(ROOT, argv), run(base, argv)  # warm-up: the file cache, .pyc files
            rows = [(run(ROOT, argv), run(base, argv)) for _ in range(a.n)]
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                            str(base)], check=True)
    same = all(x[2] == y[2] for x, y in rows)
    print(f"knotasp {' '.join(argv)}: {a.n} paired runs, this checkout (A) against "
          f"{a.baseline} (B)")
    print(f"  A wall s  {figures([x[0] for x, _ in rows])}")
    print(f"  B wall s  {figures([y[0] for _, y in rows])}")
    print(f"  A/B wall  {figures([x[0] / y[0] for x, y in rows])}")
    print(f"  A peak MiB {figures([x[1] for x, _ in rows])}")
    print(f"  B peak MiB {figures([y[1] for _, y in rows])}")
    print(f"  stdout byte for byte the same in every run: {'yes' if same else 'NO'}")


if __name__ == "__main__":
    main()
