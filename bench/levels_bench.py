"""Benchmark: the ranking's criteria level by level, as bounded satisfiability
questions, beside clingo's core-guided #minimize (docs/bench.md, "Level by level").

    python bench/levels_bench.py 14 2          # random14 seed 2
    python bench/levels_bench.py 16 2 --time 300

The row's shortest-path network is made as ``knotasp solve`` makes it (one process).
Then the ranking program of plan/network.lp is ground once with the rules below
added as an extension file: N_c counted along the plan, state by state, and, for
each level, an external that bounds it there (N_c <= B; realizability above or at
least R; max N_m below M).  From any plan, a better one at the highest open level is
asked for until clasp answers that there is none; that level is then fixed at its
best and the next one opened.  Each question is printed with its seconds; at the end
the plan's cost, which matches the #minimize levels of plan/criteria.lp.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import clingo

sys.path.insert(0, str(Path(__file__).resolve().parent))
from network_bench import random_state  # noqa: E402

from knotasp import parse  # noqa: E402
from knotasp.rules.encoding import Encoding  # noqa: E402
from knotasp.search import over_network, planner  # noqa: E402

LEVELS = """
% the bounds of the criteria, counted along the plan (see bench/levels_bench.py)
#program base.
% n_c(S,C): C new grasps before the state S on the plan
n_c(0,0).
#external nc_le(B) : B = 0..64.
#program hands(s).
n_take(s,N) :- do(s,_), N = #count{ K : take(s,K) }.
#program grasps(e).
n_c(T,C) :- taken(e), transition(e,S,T), n_c(S,C0), n_take(S,N), C = C0+N, C <= 64.
:- n_c(T,C), transition(e,_,T), nc_le(B), C > B.
#external rv_gt(R) : plan_value(_,R).
#external rv_ge(R) : plan_value(_,R).
:- plan_value(T,R), transition(e,_,T), taken(e), rv_gt(R0), R <= R0.
:- plan_value(T,R), transition(e,_,T), taken(e), rv_ge(R0), R < R0.
#program criteria(h).
#external nm_lt(N) : N = 2..64.
:- n_m_reaches(h,N), nm_lt(M), N >= M.
"""


def shortest_path_network(n: int, seed: int, enc: Encoding):
    """The network, task and limits that ``solve`` ranks for the row."""
    got = {}

    def keep(net, encoding, task, limits, **_):
        got["x"] = (net, task, limits)
        return [], False, {"ground": 0.0, "solve": 0.0}
    planner.rank, rank = keep, planner.rank
    try:
        planner.plan(random_state(n, seed), parse("E_l-E_r"), encoding=enc, jobs=1)
    finally:
        planner.rank = rank
    return got["x"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("n", type=int)
    ap.add_argument("seed", type=int)
    ap.add_argument("--time", type=float, default=600, help="stop after (seconds)")
    a = ap.parse_args()
    kinds = ("raveling", "arranging")
    net, task, limits = shortest_path_network(a.n, a.seed, Encoding(kinds))
    print(f"random{a.n} seed {a.seed}: {len(net.nodes)} states, {len(net.edges)} "
          f"transitions, N_t {net.N_t}", flush=True)
    last = {i for i, (_, t) in enumerate(net.nodes) if t == net.N_t}
    with tempfile.NamedTemporaryFile("w", suffix=".lp") as f:
        f.write(LEVELS)
        f.flush()
        t0 = time.perf_counter()
        ctl, _, _ = over_network.ranking_program(net, Encoding(kinds, (f.name,)), task,
                                                 limits)
    ctl.configuration.solve.opt_mode = "enum"  # models with their costs, no bound
    ctl.configuration.solve.models = 1
    print(f"ground {time.perf_counter() - t0:.2f} s", flush=True)
    F, N = clingo.Function, clingo.Number
    unit = next(ctl.symbolic_atoms.by_signature("realizability_unit", 1)).symbol.arguments[0].number
    t1 = time.perf_counter()

    def better(bounds):
        """A plan within ``bounds`` (externals set true): (cost, realizability)."""
        t, got = time.perf_counter(), []

        def on_model(m):
            pv = [s.arguments[1].number for s in m.symbols(atoms=True)
                  if s.name == "plan_value" and s.arguments[0].number in last]
            got.append((tuple(m.cost), pv[0]))
        for b in bounds:
            ctl.assign_external(b, True)
        with ctl.solve(on_model=on_model, async_=True) as h:
            if not h.wait(max(0.0, a.time - (time.perf_counter() - t1))):
                h.cancel()
                sys.exit(f"  {', '.join(map(str, bounds))}: stopped at --time")
        for b in bounds:
            ctl.assign_external(b, False)
        print(f"  {', '.join(map(str, bounds)) or 'any plan'}: "
              f"{time.perf_counter() - t:.2f} s, "
              f"{'cost ' + str(got[-1][0]) if got else 'none'}", flush=True)
        return got[-1] if got else None

    best = better([])
    c = best[0][1]
    while c > 0 and (m := better([F("nc_le", [N(c - 1)])])):
        best, c = m, m[0][1]
    fixed = [F("nc_le", [N(c)])]
    r = best[1]
    while m := better(fixed + [F("rv_gt", [N(r)])]):
        best, r = m, m[1]
    fixed.append(F("rv_ge", [N(r)]))
    nm = best[0][3] if len(best[0]) > 3 else 0
    while nm > 0 and (m := better(fixed + [F("nm_lt", [N(nm + 1)])])):
        best, nm = m, m[0][3]
    print(f"proven in {time.perf_counter() - t1:.2f} s: cost {best[0]} "
          f"(N_t, N_c, realizability level, N_m level), realizability "
          f"{best[1] / unit:g}")


if __name__ == "__main__":
    main()
