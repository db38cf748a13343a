"""Benchmark: what clingo spends per state of a network, rule file by rule file.

    python bench/network_floor.py           # prints a Markdown table

The states are the first 2000 of the raveling + arranging network of the 12-crossing
random state with seed 3 (bench/network_bench.py's largest case), in breadth-first
order.  Each row gives clingo more of the successor program and times one whole
call (facts written, parsed, grounded and solved, the shown atoms turned into
text), best of 9, in microseconds per state.  A target of about 10^4 states
in 2 s is a budget of 200 microseconds per state for everything.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "tests"))

import clingo  # noqa: E402
from network_bench import ENC, random_state  # noqa: E402

from knotasp.rules.encoding import state_facts  # noqa: E402
from knotasp.search.networks import network  # noqa: E402
from knotasp.resources import encoding_text  # noqa: E402

OPS = [f"ops/{o}.lp" for o in ("ravel_i", "ravel_ii", "ravel_iv", "arrange_iii")]
ROWS = [
    ("the facts only (written, parsed, grounded)", [], ()),
    ("+ `state(t)`: passages, types, crossing positions", ["state.lp"], ("state",)),
    ("+ the rest of `state.lp`: loops, layers of segments, the face relation `next/3`",
     ["state.lp"], ("state", "step")),
    ("+ the four operations, their names, the shown atoms read as text",
     ["state.lp", *OPS, "show.lp"], ("state", "step", "name")),
]


def per_state(states, files, parts, runs=9) -> float:
    texts = [encoding_text(f) for f in files]
    if "show.lp" not in files:
        texts.append("#show.")  # nothing shown (without #show, every atom would be)
    best = float("inf")
    for _ in range(runs):
        t0 = time.perf_counter()
        facts: list[str] = []
        for t, s in enumerate(states):
            state_facts(t, s, facts)
        ctl = clingo.Control(["--warn=none"])
        for text in texts:
            ctl.add("base", [], text)
        ctl.add("base", [], "\n".join(facts))
        ctl.ground([("base", [])] + [(p, [clingo.Number(t)]) for t in range(len(states))
                                     for p in parts])
        with ctl.solve(yield_=True) as handle:
            [str(s) for s in next(iter(handle)).symbols(shown=True)]
        best = min(best, time.perf_counter() - t0)
    return best / len(states) * 1e6


def main() -> None:
    g = network(random_state(12, seed=3), ENC)
    states = [g.nodes[v]["state"] for v in range(min(2000, g.number_of_nodes()))]
    mean = sum(s.n for s in states) / len(states)
    print(f"{len(states)} states, {mean:.1f} crossings on average\n")
    print("| what clingo is given | µs per state |")
    print("|---|---|")
    for label, files, parts in ROWS:
        print(f"| {label} | {per_state(states, files, parts):.0f} |")


if __name__ == "__main__":
    main()
