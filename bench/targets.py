"""Benchmark: the speed targets of docs/bench.md ("Targets"), whole processes, this
checkout side by side with a baseline checkout and with breadth-first search.

    git worktree add /tmp/base 0548cc0     # any older commit
    python bench/targets.py --baseline /tmp/base [--limit 150]

Each row runs a few lines of Python in a fresh process of each checkout (the same
code for both: ``knotasp.search.planner.plan``, ``knotasp.search.networks.network``) and reports
the wall-clock seconds and peak memory of the whole process (``/usr/bin/time``),
start-up included, and the ratio this / baseline.  A baseline row past ``--limit``
seconds is stopped and shown as "> limit".  The breadth-first baseline (BFS) is the
network from the initial state by the same rules of this checkout, then a shortest
path by networkx; "reference lists" is the simple reference implementation of
tests/reference.py listing the state's whole raveling and arranging network.  Both
checkouts must give the same N_t (the script asserts it).  One run each.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

from knotasp.lifetime import parent_death_signal  # noqa: E402  (a child ends with the bench)

#: the code run in a child process: a task, then one JSON line with N_t
PLAN = """
import json, sys
from knotasp import load, parse
try:
    from knotasp.rules.encoding import Encoding, KINDS
except ImportError:  # a baseline from before the stage packages
    from knotasp.encoding import Encoding, KINDS
try:
    from knotasp.search.planner import plan
except ImportError:  # a baseline from before the stage packages
    from knotasp.planner import plan
sys.setrecursionlimit(10000)
a = json.loads(sys.argv[1])
ini = parse(a["initial"]) if a["initial"].startswith("E_l") else load(a["initial"]).initial
goal = parse(a["goal"]) if a["goal"].startswith("E_l") else load(a["goal"]).initial
kinds = KINDS if a["ops"] == "all" else tuple(a["ops"].split(","))
r = plan(ini, goal, encoding=Encoding(kinds), fixed=tuple(a["fixed"]), grasps=a["grasps"],
         rank_time=None, max_steps=30)
print(json.dumps({"N_t": r.horizon}))
"""

SOLVE = """
import json, sys
try:
    from knotasp.search.planner import solve
except ImportError:  # a baseline from before the stage packages
    from knotasp.planner import solve
a = json.loads(sys.argv[1])
r = solve(a["name"], rank_time=None)
print(json.dumps({"N_t": r.horizon}))
"""

NETWORK = """
import json, sys
from knotasp import load
try:
    from knotasp.rules.encoding import Encoding, KINDS
except ImportError:  # a baseline from before the stage packages
    from knotasp.encoding import Encoding, KINDS
try:
    from knotasp.search.networks import network
except ImportError:  # before the stage packages, and before commit 6f9b4d7
    try:
        from knotasp.networks import network
    except ImportError:
        from knotasp.network import network
a = json.loads(sys.argv[1])
t = load(a["name"])
kinds = KINDS if a["ops"] == "all" else tuple(a["ops"].split(","))
g = network(t.goal if a["from"] == "goal" else t.initial, Encoding(kinds), fixed=t.fixed,
            max_crossings=a["max"])
print(json.dumps({"N_t": g.number_of_nodes()}))
"""

BFS = """
import json, sys
import networkx as nx
from knotasp import parse
try:
    from knotasp.rules.encoding import Encoding
except ImportError:  # a baseline from before the stage packages
    from knotasp.encoding import Encoding
try:
    from knotasp.search.networks import network
except ImportError:  # a baseline from before the stage packages
    from knotasp.networks import network
a = json.loads(sys.argv[1])
s, goal = parse(a["initial"]), parse(a["goal"])
g = network(s, Encoding(tuple(a["ops"].split(","))), max_crossings=s.n)
target = [v for v in g if g.nodes[v]["state"].same_as(goal)]
print(json.dumps({"N_t": nx.shortest_path_length(g, 0, target[0]), "states": len(g)}))
"""

LIST = """
import json, sys
sys.path.insert(0, "tests")
import reference as ref
from knotasp import parse
s = parse(json.loads(sys.argv[1])["initial"])
print(json.dumps({"N_t": None, "states": len(ref.raveling_network(s))}))
"""


def run(checkout: Path, code: str, args: dict, limit: float | None):
    """(seconds, peak MiB, output dict) of ``code`` in a fresh process of
    ``checkout``; None past ``limit`` seconds."""
    with tempfile.NamedTemporaryFile("r", suffix=".txt") as rss:
        env = {**os.environ, "PYTHONPATH": str(checkout)}
        t0 = time.perf_counter()
        # a process group of its own, so that a row past the limit is stopped whole
        # (/usr/bin/time and the Python process under it)
        p = subprocess.Popen(["/usr/bin/time", "-f", "%M", "-o", rss.name, sys.executable,
                              "-c", code, json.dumps(args)], cwd=checkout, env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             start_new_session=True, preexec_fn=parent_death_signal)
        try:
            out, err = p.communicate(timeout=limit)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
            return None
        seconds = time.perf_counter() - t0
        if p.returncode != 0:
            raise RuntimeError(f"{checkout}: {err[-2000:]}")
        return seconds, int(rss.read().split()[-1]) / 1024, json.loads(out.splitlines()[-1])


def rows():
    from network_bench import random_state
    straight = "E_l-E_r"
    r11, r12, r16 = (random_state(n, 1).notation() for n in (11, 12, 16))

    def task(initial, goal, ops="all", fixed=(), grasps=True):
        return PLAN, {"initial": initial, "goal": goal, "ops": ops, "fixed": list(fixed),
                      "grasps": grasps}
    ra = "raveling,arranging"
    return [
        ("solve triple-overhand (all kinds, grasps ranked)", (SOLVE, {"name": "triple-overhand"}),
         None),
        ("solve granny", (SOLVE, {"name": "granny"}), None),
        ("solve square", (SOLVE, {"name": "square"}), None),
        ("random12 -> straight, crossing states only", task(r12, straight, ra, grasps=False),
         (BFS, {"initial": r12, "goal": straight, "ops": ra})),
        ("random12 -> straight, grasps ranked", task(r12, straight, ra), None),
        ("random16 -> straight, grasps ranked", task(r16, straight, ra), None),
        ("random11 -> straight, grasps ranked", task(r11, straight, ra),
         (LIST, {"initial": r11})),
        ("stevedore -> overhand, left end fixed", task("stevedore", "overhand", fixed=("left",)),
         None),
        ("overhand-mirror -> granny, left end fixed",
         task("overhand-mirror", "granny", fixed=("left",)), None),
        ("network overhand --from goal --ops crossing --max-crossings 3",
         (NETWORK, {"name": "overhand", "ops": "crossing", "from": "goal", "max": 3}), None),
        ("network fig2 --ops all --max-crossings 5",
         (NETWORK, {"name": "fig2", "ops": "all", "from": "initial", "max": 5}), None),
    ]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", type=Path, required=True, help="a checkout of an older commit")
    ap.add_argument("--limit", type=float, default=150.0,
                    help="seconds after which a baseline row is stopped (default 150)")
    ap.add_argument("--rows", default="", help="only the rows whose task contains this text")
    a = ap.parse_args()
    this = HERE.parent
    print("| task | this s (MiB) | baseline s (MiB) | this / baseline | BFS or listing s |")
    print("|---|---|---|---|---|")
    for name, (code, args), other in rows():
        if a.rows not in name:
            continue
        mine = run(this, code, args, None)
        base = run(a.baseline.resolve(), code, args, a.limit)
        if base is not None:
            assert base[2]["N_t"] == mine[2]["N_t"], (name, mine, base)
        ref = run(this, *other, None) if other else None
        if ref is not None and ref[2]["N_t"] is not None:
            assert ref[2]["N_t"] == mine[2]["N_t"], (name, mine, ref)
        cells = [f"{mine[0]:.2f} ({mine[1]:.0f})",
                 f"> {a.limit:g}" if base is None else f"{base[0]:.2f} ({base[1]:.0f})",
                 "-" if base is None else f"{mine[0] / base[0]:.2f}",
                 "-" if ref is None else f"{ref[0]:.2f} ({ref[2]['states']} states)"]
        print(f"| {name} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
