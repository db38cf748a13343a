"""What checking an extension's atoms and results costs (knotasp/rules/extension_check.py).

Lists a network with an extension file loaded twice in one process, side by side:
with the checks (as knotasp runs) and with them switched off (the atoms read as for
the built-in operations, no planarity test), and prints the seconds of each, their
ratio and the number of states.  Usage::

    python bench/extension_check_bench.py [--task fig2] [--ops raveling,arranging]
        [--encoding pull_end_two.lp] [--max-crossings N] [--repeat 3]
"""

from __future__ import annotations

import argparse
import time

import knotasp.rules.successors as successors
from knotasp import load
from knotasp.rules.encoding import Encoding, parse_kinds
from knotasp.search.networks import network


class _Unchecked:
    """A checker that checks nothing: every atom read as for the built-in operations,
    no result tested."""

    def __init__(self, encoding, states):
        pass

    def wants(self, text) -> bool:
        return False

    def mine(self, term) -> bool:
        return False


def _time(task, enc, max_crossings, checked: bool) -> tuple[float, int]:
    saved = successors._Checker
    if not checked:
        successors._Checker = _Unchecked
    try:
        successors._REALIZABLE.clear()
        t0 = time.perf_counter()
        g = network(task.initial, enc, fixed=task.fixed, max_crossings=max_crossings)
        return time.perf_counter() - t0, g.number_of_nodes()
    finally:
        successors._Checker = saved


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--task", default="fig2")
    ap.add_argument("--ops", default="raveling,arranging")
    ap.add_argument("--encoding", default="pull_end_two.lp")
    ap.add_argument("--max-crossings", type=int)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    task = load(a.task)
    enc = Encoding(parse_kinds(a.ops), (a.encoding,))
    rows = {True: [], False: []}
    for _ in range(a.repeat):  # alternate, so that load affects both alike
        for checked in (False, True):
            rows[checked].append(_time(task, enc, a.max_crossings, checked))
    off, on = min(r[0] for r in rows[False]), min(r[0] for r in rows[True])
    states = rows[True][0][1]
    print(f"{a.task} --ops {a.ops} --encoding {a.encoding}: {states} states")
    print(f"  unchecked {off:.3f} s, checked {on:.3f} s, ratio {on / off:.2f} "
          f"(best of {a.repeat})")


if __name__ == "__main__":
    main()
